/* The guarded-context harness: see rb.h. */
#define _POSIX_C_SOURCE 200809L /* sigaction, alarm */
#include "rb.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char watchdog_msg[128];
static size_t watchdog_len;

static void on_alarm(int sig)
{
    (void)sig;
    if (write(2, watchdog_msg, watchdog_len) < 0) { /* nothing more to do */ }
    _exit(1);
}

void rb_watchdog(const char *name, unsigned seconds)
{
    if (seconds == 0) {
        alarm(0);
        return;
    }
    int n = snprintf(watchdog_msg, sizeof watchdog_msg, "%s: a test ran longer than its bound (a hang?)\n", name);
    watchdog_len = n > 0 && (size_t)n < sizeof watchdog_msg ? (size_t)n : 0;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_alarm;
    sigaction(SIGALRM, &sa, NULL);
    alarm(seconds);
}

static int region_alloc(rb_region *r, size_t size)
{
    memset(r, 0, sizeof *r);
    r->block = (unsigned char *)malloc(size + 2 * RB_GUARD + 8);
    if (!r->block) return 0;
    uintptr_t a = ((uintptr_t)r->block + RB_GUARD + 7u) & ~(uintptr_t)7u;
    r->p = (unsigned char *)a;
    r->size = size;
    memset(r->block, RB_GUARD_BYTE, size + 2 * RB_GUARD + 8);
    memset(r->p, 0x3C, size);
    return 1;
}

static int region_ok(const rb_region *r, const char *what, const char *name)
{
    if (!r->block) return 1;
    size_t total = r->size + 2 * RB_GUARD + 8, lo = (size_t)(r->p - r->block);
    for (size_t i = 0; i < total; i++) {
        if (i >= lo && i < lo + r->size) continue;
        if (r->block[i] != RB_GUARD_BYTE) {
            fprintf(stderr, "%s: guard byte %s %zu bytes %s the %s buffer was overwritten (0x%02x)\n",
                    what ? what : "rb", "at", i < lo ? lo - i : i - (lo + r->size) + 1,
                    i < lo ? "before" : "after", name, r->block[i]);
            return 0;
        }
    }
    return 1;
}

static void band_flush(void *user, const lux_band *b)
{
    rb_fb *fb = (rb_fb *)user;
    fb->flushes++;
    if (!fb->frame || !b || !b->color) return;
    size_t stride = (size_t)fb->desc.color_stride;
    if (b->y < 0 || b->rows <= 0 || (size_t)(b->y + b->rows) * stride > fb->frame_size) {
        fprintf(stderr, "rb: flush of a band outside the frame (y %d, rows %d)\n", b->y, b->rows);
        abort();
    }
    memcpy(fb->frame + (size_t)b->y * stride, b->color, (size_t)b->rows * stride);
}

void rb_run_serial(void *runner, lux_job_fn fn, void *arg, int count)
{
    (void)runner;
    for (int i = 0; i < count; i++) fn(arg, i);
}

lux_status rb_open(rb_fb *fb, const rb_config *cfg)
{
    memset(fb, 0, sizeof *fb);
    fb->cfg = *cfg;
    lux_desc *d = &fb->desc;
    d->width = cfg->width;
    d->height = cfg->height;
    d->numeric = cfg->numeric;
    d->format = cfg->format;
    d->depth_format = cfg->depth_format;
    d->band_rows = cfg->band_rows;
    d->band_buffers = cfg->band_buffers;
    d->jobs = cfg->jobs;
    size_t csize = lux_color_buffer_size(d), zsize = lux_depth_buffer_size(d);
    if (!region_alloc(&fb->mem, lux_context_size()) || !region_alloc(&fb->color, csize ? csize : 1))
        return LUX_ERR_STORAGE;
    d->color = fb->color.p;
    if (zsize) {
        if (!region_alloc(&fb->depth, zsize)) return LUX_ERR_STORAGE;
        d->depth = fb->depth.p;
    }
    if (cfg->band_rows > 0 || cfg->jobs.threads > 1) {
        size_t ws = lux_work_size(d, cfg->work_triangles);
        if (!region_alloc(&fb->work, ws)) return LUX_ERR_STORAGE;
        d->work = fb->work.p;
        d->work_size = ws;
    }
    if (cfg->band_rows > 0 && cfg->band_rows < cfg->height) {
        lux_format f = cfg->format ? cfg->format : LUX_RGBA8888;
        fb->frame_size = lux_format_row_bytes(f, cfg->width) * (size_t)cfg->height;
        fb->frame = (unsigned char *)calloc(1, fb->frame_size);
        d->flush = band_flush;
        d->user = fb;
    }
    lux_status st = lux_init(&fb->ctx, fb->mem.p, fb->mem.size, d);
    if (st != LUX_OK) fb->ctx = NULL;
    else fb->desc = *lux_get_desc(fb->ctx); /* the defaults filled in (strides) */
    return st;
}

int rb_guards_ok(const rb_fb *fb, const char *what)
{
    return region_ok(&fb->mem, what, "context") & region_ok(&fb->color, what, "colour") &
           region_ok(&fb->depth, what, "depth") & region_ok(&fb->work, what, "work");
}

void rb_close(rb_fb *fb)
{
    free(fb->mem.block);
    free(fb->color.block);
    free(fb->depth.block);
    free(fb->work.block);
    free(fb->frame);
    memset(fb, 0, sizeof *fb);
}

const unsigned char *rb_frame(const rb_fb *fb)
{
    return fb->frame ? fb->frame : fb->color.p;
}

size_t rb_frame_bytes(const rb_fb *fb)
{
    return fb->frame ? fb->frame_size : fb->color.size;
}

size_t rb_count_not(const rb_fb *fb, unsigned char v)
{
    const unsigned char *p = rb_frame(fb);
    size_t n = rb_frame_bytes(fb), c = 0;
    for (size_t i = 0; i < n; i++) c += p[i] != v;
    return c;
}

size_t rb_count_lit(const rb_fb *fb)
{
    int w = fb->desc.width, h = fb->desc.height;
    unsigned char *rgba = (unsigned char *)malloc((size_t)w * 4);
    size_t c = 0;
    if (!rgba) return 0;
    for (int y = 0; y < h; y++) {
        lux_format_to_rgba8(fb->desc.format, rb_frame(fb) + (size_t)y * (size_t)fb->desc.color_stride,
                            fb->desc.color_stride, w, 1, rgba, w * 4);
        for (int x = 0; x < w; x++) c += (rgba[4 * x] | rgba[4 * x + 1] | rgba[4 * x + 2]) != 0;
    }
    free(rgba);
    return c;
}

void rb_window_coords(lux_context *ctx, int w, int h)
{
    lux_viewport(ctx, 0, 0, w, h);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_orthof(ctx, 0.0f, (float)w, 0.0f, (float)h, -1.0f, 1.0f);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
}
