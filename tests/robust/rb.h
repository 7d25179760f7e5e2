/* Shared harness of the robustness tests (tests/robust/) and of the raster fuzzer (tests/fuzz/):
 * a lux context whose every buffer (context storage, colour, depth, work) sits between guard bytes,
 * so a write outside the buffers lux was given is caught by rb_guards_ok() after the fact (and by
 * AddressSanitizer at the moment it happens, since each region is its own malloc block).
 *
 * No cmocka here: the fuzzers use it too. */
#ifndef LUX_TESTS_ROBUST_RB_H
#define LUX_TESTS_ROBUST_RB_H

#include <stddef.h>
#include <stdint.h>

#include <lux/lux.h>

#define RB_GUARD 4096          /* guard bytes before and after each region (room for a long overrun) */
#define RB_GUARD_BYTE 0xA5u    /* what the guards hold; lux never has a reason to write it there */

/* One guarded region: [guard][size bytes][guard] in one malloc block. */
typedef struct rb_region {
    unsigned char *block;      /* the malloc block */
    unsigned char *p;          /* block + RB_GUARD, aligned to 8 */
    size_t size;
} rb_region;

/* A guarded context: what to make it with, and what it owns. */
typedef struct rb_config {
    lux_numeric numeric;
    lux_format format;
    lux_depth_format depth_format;
    int width, height;
    int band_rows;             /* 0: immediate (or threaded, if jobs.threads > 1) */
    size_t work_triangles;     /* deferred modes: work memory for this many triangles */
    lux_jobs jobs;
    int band_buffers;          /* desc.band_buffers (0: lux's default, one) */
} rb_config;

typedef struct rb_fb {
    rb_config cfg;
    lux_desc desc;
    rb_region mem, color, depth, work;
    unsigned char *frame;      /* band modes: the whole frame assembled by the flush callback */
    size_t frame_size;
    int flushes;
    lux_context *ctx;
} rb_fb;

/* Make the context (buffers filled with 0x3C before lux_init, guards with RB_GUARD_BYTE). Returns
 * lux_init's status; on anything but LUX_OK fb->ctx is NULL and every region is still freed by
 * rb_close. */
lux_status rb_open(rb_fb *fb, const rb_config *cfg);
/* 1 if every guard byte of every region is intact (else prints which one to stderr, returns 0). */
int rb_guards_ok(const rb_fb *fb, const char *what);
void rb_close(rb_fb *fb);
/* The whole frame's colour bytes (packed rows of desc.color_stride): the colour buffer in immediate
 * and threaded modes, the assembled frame in band mode (valid after lux_finish). */
const unsigned char *rb_frame(const rb_fb *fb);
size_t rb_frame_bytes(const rb_fb *fb);
/* Bytes of the frame that differ from `v` (for "nothing was drawn"). */
size_t rb_count_not(const rb_fb *fb, unsigned char v);
/* Pixels of the frame whose colour (expanded to RGBA8888) is not black. */
size_t rb_count_lit(const rb_fb *fb);

/* A hang fails the test instead of stopping the suite: rb_watchdog(name, seconds) arms SIGALRM
 * (after `seconds` it prints "NAME: a test ran longer than its bound (a hang?)" and exits 1);
 * rb_watchdog(name, 0) disarms it. For cmocka setup and teardown functions. */
void rb_watchdog(const char *name, unsigned seconds);

/* A sequential job runner (for threads > 1 without real threads): run() calls fn in index order. */
void rb_run_serial(void *runner, lux_job_fn fn, void *arg, int count);

/* Ortho window coordinates: object (x, y) = GL window (x, y), z in -1..1. */
void rb_window_coords(lux_context *ctx, int w, int h);

#endif
