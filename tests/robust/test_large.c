/* Large and odd frame sizes (up to LUX_MAX_SIZE on a side), where the integer ranges are tightest:
 * window coordinates in 1/256 pixel, edge functions, attribute planes modulo 2^32, guard-band
 * clipping at |x|, |y| <= 2w, 16- and 32-bit depth, tiles and bands, 2 and 3 threads.
 *
 * For float and fixed contexts:
 *   - the same scenes (begin/end, an indexed mesh of 5000 triangles, flat and culled strips, clipped,
 *     huge and sliver triangles, perspective through the near plane) rendered immediately, in bands
 *     (1, 2, 5, 7, 11, 13, 17, 61, 64, 67 rows), tiled on the pthreads pool (extra/threads) with 2
 *     and 3 threads, and in bands rendered in parallel (band_buffers 2, 3, 5) must give the same
 *     bytes (lux.h promises it for a frame that starts with a clear): 8192 x 64, 8192 x 17,
 *     8192 x 1, 4097 x 3, 1 x 8192, 3 x 8191, 8191 x 4097, every format, dithered and not;
 *   - coverage against an independent reference (the top-left rule as lux.h states it, evaluated
 *     here in 64-bit integers): a jittered grid of triangles tiling more than the frame (every pixel
 *     centre covered exactly once: drawn in both orders, begin/end and lux_draw_arrays, each pixel
 *     must hold its one owner's grey) at 8192 x 8192 and odd sizes, axis-aligned edges through
 *     pixel centres, slivers (and the documented drop of those under a sub-pixel), random wide,
 *     nearly horizontal and nearly vertical triangles, huge triangles clipped at the guard band,
 *     viewports reaching past the frame (nothing drawn outside them);
 *   - colour and depth interpolation within derived tolerances: linear ramps across 8192 pixels
 *     (16- and 32-bit depth), perspective-correct colour across 8192 pixels, and colour and depth of
 *     triangles clipped by the near and far planes and the guard band (also per-pixel shaded).
 *
 * Exact window coordinates in both number types: a projection with clip w = 4096 and clip x, y in
 * pixels (x_c = X - 4096, y_c = 4096 - Y, z_c = 8192 Z - 4096) and a viewport of 8192 x 8192 whose
 * top-left corner is the frame's: object (X, Y) is window (X, Y) (y down, pixels) exactly when X, Y
 * are multiples of 1/256, in float (every product exact) and in fixed point (S15.16 clip
 * coordinates hold 1/65536 pixel; the ortho -1..1 projection would keep only 1/16 pixel at 8192). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <lux/threads.h>

#include "rb.h"

#define TEST_SECONDS 120
#define SUBPX 256

static lux_thread_pool *pools[4]; /* pools[2], pools[3] */

static int setup(void **state) { (void)state; rb_watchdog("test_large", TEST_SECONDS); return 0; }
static int teardown(void **state) { (void)state; rb_watchdog("test_large", 0); return 0; }

static int group_setup(void **state)
{
    (void)state;
    char err[128];
    for (int t = 2; t <= 3; t++) {
        pools[t] = lux_thread_pool_create(t, err, sizeof err);
        if (!pools[t]) { fprintf(stderr, "test_large: pool of %d: %s\n", t, err); return -1; }
    }
    return 0;
}

static int group_teardown(void **state)
{
    (void)state;
    for (int t = 2; t <= 3; t++) lux_thread_pool_destroy(pools[t]);
    return 0;
}

/* ---- contexts ------------------------------------------------------------------------------- */

typedef struct mode {
    int band;    /* band rows, 0 = whole frame */
    int threads; /* 1, 2 or 3 (the pthreads pool) */
    int buffers; /* desc.band_buffers (bands rendered in parallel), 0 or 1: one */
} mode;

static const char *mode_name(mode m, char *buf, size_t n)
{
    snprintf(buf, n, "band %d threads %d buffers %d", m.band, m.threads, m.buffers ? m.buffers : 1);
    return buf;
}

/* A guarded context of rb.h in mode m, with work memory for tris triangles */
static void open_fb(rb_fb *fb, lux_numeric num, lux_format fmt, lux_depth_format df, int w, int h, mode m,
                    size_t tris)
{
    rb_config c;
    memset(&c, 0, sizeof c);
    c.numeric = num;
    c.format = fmt;
    c.depth_format = df;
    c.width = w;
    c.height = h;
    c.band_rows = m.band;
    c.band_buffers = m.buffers;
    c.work_triangles = tris;
    if (m.threads > 1) c.jobs = lux_thread_pool_jobs(pools[m.threads]);
    lux_status st = rb_open(fb, &c);
    if (st != LUX_OK) fprintf(stderr, "rb_open %dx%d: %s\n", w, h, lux_status_string(st));
    assert_int_equal(st, LUX_OK);
}

static int is_fixed(lux_context *ctx) { return lux_get_desc(ctx)->numeric == LUX_FIXED; }

/* a vertex through the context's own entry points (S15.16 on a fixed context) */
static void vtx(lux_context *ctx, double x, double y, double z)
{
    if (is_fixed(ctx)) {
        double s[3] = {x, y, z};
        lux_fixed f[3];
        for (int k = 0; k < 3; k++) {
            double v = s[k] * 65536.0;
            f[k] = v >= 2147483647.0 ? INT32_MAX : v <= -2147483648.0 ? INT32_MIN : (lux_fixed)llround(v);
        }
        lux_vertex3x(ctx, f[0], f[1], f[2]);
    } else {
        lux_vertex3f(ctx, (float)x, (float)y, (float)z);
    }
}

/* window (X, Y) pixels, y down from the frame's top-left corner, Z = depth 0..1 (see the top) */
static void exact_window(lux_context *ctx)
{
    int h = lux_get_desc(ctx)->height;
    lux_viewport(ctx, 0, h - LUX_MAX_SIZE, LUX_MAX_SIZE, LUX_MAX_SIZE);
    static const float m[16] = {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 8192, 0, -4096, 4096, -4096, 4096};
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_matrixf(ctx, m);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
}

static void clear_black(lux_context *ctx)
{
    lux_clear_color(ctx, 0, 0, 0, 0);
    lux_clear_depth(ctx, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
}

/* ---- the reference: the top-left rule of lux.h in 64-bit integers ----------------------------- */

typedef struct rtri { int64_t x[3], y[3]; } rtri; /* sub-pixels, y down */

static rtri rtri_of(const double v[3][2])
{
    rtri t;
    for (int i = 0; i < 3; i++) { t.x[i] = llround(v[i][0] * SUBPX); t.y[i] = llround(v[i][1] * SUBPX); }
    return t;
}

static int64_t area2_of(const rtri *t)
{
    return (t->x[1] - t->x[0]) * (t->y[2] - t->y[0]) - (t->y[1] - t->y[0]) * (t->x[2] - t->x[0]);
}

/* Orders the vertices so that E_ij >= 0 inside (E = a (x - xi) + b (y - yi), a = yi - yj,
 * b = xj - xi); 0 for a degenerate triangle. */
static int rtri_orient(rtri *t)
{
    int64_t a = area2_of(t);
    if (a == 0) return 0;
    /* E_01 at v2 = (y0 - y1)(x2 - x0) + (x1 - x0)(y2 - y0) = area2_of */
    if (a < 0) {
        int64_t sx = t->x[1], sy = t->y[1];
        t->x[1] = t->x[2]; t->y[1] = t->y[2]; t->x[2] = sx; t->y[2] = sy;
    }
    return 1;
}

/* Whether pixel (i, r) is covered: E >= 0 on left (a > 0) and top (a == 0, b > 0) edges, E >= 1 on
 * the others. margin > 0: -1 when the centre lies within `margin` sub-pixels of an edge (unknown). */
static int ref_covered(const rtri *t, int64_t i, int64_t r, double margin)
{
    int64_t px = i * SUBPX + SUBPX / 2, py = r * SUBPX + SUBPX / 2;
    int unsure = 0;
    for (int e = 0; e < 3; e++) {
        int j = e == 2 ? 0 : e + 1;
        int64_t a = t->y[e] - t->y[j], b = t->x[j] - t->x[e];
        int64_t E = a * (px - t->x[e]) + b * (py - t->y[e]);
        if (margin > 0 && fabs((double)E) <= margin * sqrt((double)a * (double)a + (double)b * (double)b)) {
            unsure = 1;
            continue;
        }
        int64_t need = (a > 0 || (a == 0 && b > 0)) ? 0 : 1;
        if (E < need) return 0;
    }
    return unsure ? -1 : 1;
}

/* design.md: "triangles thinner than a sub-pixel unit are dropped": twice the area under the longest
 * side's larger coordinate difference (the height is at most area2 / that) */
static int ref_sliver(const rtri *t)
{
    int64_t len = 0;
    for (int e = 0; e < 3; e++) {
        int j = e == 2 ? 0 : e + 1;
        int64_t dx = llabs(t->x[j] - t->x[e]), dy = llabs(t->y[j] - t->y[e]);
        if (dx > len) len = dx;
        if (dy > len) len = dy;
    }
    return llabs(area2_of(t)) < len;
}

/* the pixel box of a triangle, cut to w x h */
static void ref_box(const rtri *t, int w, int h, int64_t box[4])
{
    int64_t x0 = t->x[0], x1 = x0, y0 = t->y[0], y1 = y0;
    for (int k = 1; k < 3; k++) {
        if (t->x[k] < x0) x0 = t->x[k];
        if (t->x[k] > x1) x1 = t->x[k];
        if (t->y[k] < y0) y0 = t->y[k];
        if (t->y[k] > y1) y1 = t->y[k];
    }
    box[0] = x0 / SUBPX - 1; box[1] = y0 / SUBPX - 1; box[2] = x1 / SUBPX + 2; box[3] = y1 / SUBPX + 2;
    if (box[0] < 0) box[0] = 0;
    if (box[1] < 0) box[1] = 0;
    if (box[2] > w) box[2] = w;
    if (box[3] > h) box[3] = h;
}

/* one row of the frame as 8-bit grey (GRAY8 frames are that already) */
static const unsigned char *frame_row(const rb_fb *fb, int r)
{
    return rb_frame(fb) + (size_t)r * (size_t)fb->desc.color_stride;
}

/* ---- 1. the same bytes in every mode ---------------------------------------------------------- */

static uint32_t rng_state;
static uint32_t rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return rng_state;
}
static double urand(double lo, double hi) { return lo + (hi - lo) * (double)(rnd() >> 8) / 16777216.0; }
static double snap(double v) { return floor(v * SUBPX) / SUBPX; } /* a multiple of 1/256 */

static void random_color(lux_context *ctx)
{
    uint32_t c = rnd();
    lux_color4ub(ctx, (uint8_t)c, (uint8_t)(c >> 8), (uint8_t)(c >> 16), 255);
}

/* A mixed scene: random smooth triangles inside and far outside the frame (guard band, near and far
 * planes), slivers, a fan, huge triangles, then a perspective view with triangles through the near
 * plane and behind the eye; depth tested. */
static int scene_dither; /* LUX_DITHER on for the scene (clears and triangles) */

static void scene_mix(lux_context *ctx, uint32_t seed)
{
    const lux_desc *d = lux_get_desc(ctx);
    int w = d->width, h = d->height;
    rng_state = seed;
    if (scene_dither) lux_enable(ctx, LUX_DITHER);
    lux_clear_color(ctx, 0.1f, 0.2f, 0.3f, 1);
    lux_clear_depth(ctx, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_depth_func(ctx, LUX_LEQUAL);
    exact_window(ctx);
    lux_begin(ctx, LUX_TRIANGLES);
    for (int i = 0; i < 40; i++) { /* around the frame, some past the guard band (X < -4096 or > 12288) */
        for (int k = 0; k < 3; k++) {
            random_color(ctx);
            vtx(ctx, snap(urand(-0.6 * 8192, 1.6 * 8192) * (w < 64 ? (double)w / 8192 + 0.002 : 1)),
                snap(urand(-0.6, 1.6) * h), urand(-0.2, 1.2));
        }
    }
    for (int i = 0; i < 12; i++) { /* slivers: long, a few sub-pixels thick */
        double x0 = snap(urand(-10, w + 10)), y0 = snap(urand(-10, h + 10));
        double x1 = snap(urand(-10, w + 10)), y1 = snap(urand(-10, h + 10));
        double t = urand(0.1, 0.9), off = (double)(1 + (int)(rnd() % 6)) / SUBPX;
        random_color(ctx); vtx(ctx, x0, y0, urand(0, 1));
        random_color(ctx); vtx(ctx, x1, y1, urand(0, 1));
        random_color(ctx); vtx(ctx, snap(x0 + t * (x1 - x0)) + off, snap(y0 + t * (y1 - y0)) - off, urand(0, 1));
    }
    /* huge, fixed-range limits (saturating in fixed point: must still be safe and mode-independent) */
    random_color(ctx); vtx(ctx, -20000, -20000, 0.9);
    random_color(ctx); vtx(ctx, 28000, -20000, 0.95);
    random_color(ctx); vtx(ctx, 4000, 28000, 0.99);
    random_color(ctx); vtx(ctx, -32767, -32767, 0.5);
    random_color(ctx); vtx(ctx, 32767, 100, 0.5);
    random_color(ctx); vtx(ctx, 100, 32767, 0.5);
    lux_end(ctx);
    /* a fan around a centre inside the frame */
    lux_begin(ctx, LUX_TRIANGLE_FAN);
    random_color(ctx); vtx(ctx, snap(w * 0.37) + 0.5, snap(h * 0.61) + 0.5, 0.3);
    for (int k = 0; k <= 24; k++) {
        double a = 2 * 3.14159265358979 * (k % 24) / 24;
        random_color(ctx);
        vtx(ctx, snap(w * 0.37 + cos(a) * (w * 0.3 + 3)), snap(h * 0.61 + sin(a) * (h * 0.3 + 3)), 0.3);
    }
    lux_end(ctx);
    /* flat shading (the provoking vertex's colour) and back faces culled: a strip across the frame */
    lux_shade_model(ctx, LUX_FLAT);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_begin(ctx, LUX_TRIANGLE_STRIP);
    for (int k = 0; k < 30; k++) {
        random_color(ctx);
        vtx(ctx, snap(urand(-0.05, 1.05) * w), snap((k % 2 ? urand(0.5, 1.1) : urand(-0.1, 0.5)) * h), urand(0, 1));
    }
    lux_end(ctx);
    lux_disable(ctx, LUX_CULL_FACE);
    lux_shade_model(ctx, LUX_SMOOTH);
    /* an indexed mesh (5000 triangles: the parallel draw path on threads), a wavy sheet in depth */
    {
        enum { MX = 64, MY = 41 };
        static float pos[MX * MY * 3];
        static uint8_t col[MX * MY * 4];
        static uint16_t idx[(MX - 1) * (MY - 1) * 6];
        int k = 0;
        for (int j = 0; j < MY; j++)
            for (int i = 0; i < MX; i++) {
                float *p = pos + 3 * (j * MX + i);
                p[0] = (float)snap(-0.1 * w + 1.2 * w * i / (MX - 1) + urand(-0.2, 0.2) * w / MX);
                p[1] = (float)snap(-0.1 * h + 1.2 * h * j / (MY - 1) + urand(-0.2, 0.2) * h / MY);
                p[2] = (float)(0.5 + 0.4 * sin(0.3 * i + 0.2 * j));
                uint32_t c = rnd();
                memcpy(col + 4 * (j * MX + i), &c, 4);
            }
        for (int j = 0; j + 1 < MY; j++)
            for (int i = 0; i + 1 < MX; i++) {
                uint16_t a = (uint16_t)(j * MX + i), b = (uint16_t)(a + 1), c = (uint16_t)(a + MX), e = (uint16_t)(c + 1);
                idx[k++] = a; idx[k++] = b; idx[k++] = e;
                idx[k++] = a; idx[k++] = e; idx[k++] = c;
            }
        lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
        lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
        lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, pos);
        lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, col);
        lux_draw_elements(ctx, LUX_TRIANGLES, k, LUX_UNSIGNED_SHORT, idx);
        lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
        lux_disable_client_state(ctx, LUX_COLOR_ARRAY);
    }
    /* perspective: through the near plane, behind the eye */
    lux_viewport(ctx, 0, 0, w, h);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 60, (float)w / (float)h, 0.5f, 100);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_begin(ctx, LUX_TRIANGLES);
    for (int i = 0; i < 16; i++) {
        for (int k = 0; k < 3; k++) {
            random_color(ctx);
            vtx(ctx, urand(-30, 30), urand(-30, 30), urand(-60, 5));
        }
    }
    lux_end(ctx);
    lux_disable(ctx, LUX_DEPTH_TEST);
}

static void render_mix(rb_fb *fb, uint32_t seed)
{
    scene_mix(fb->ctx, seed);
    assert_int_equal(lux_finish(fb->ctx), LUX_OK);
    assert_int_equal(lux_get_error(fb->ctx), LUX_NO_ERROR);
    assert_true(rb_guards_ok(fb, "scene_mix"));
}

static void compare_modes(lux_numeric num, lux_format fmt, lux_depth_format df, int w, int h, const mode *modes,
                          int nmodes, uint32_t seed)
{
    rb_fb ref;
    mode imm = {0, 1, 0};
    open_fb(&ref, num, fmt, df, w, h, imm, 0);
    render_mix(&ref, seed);
    size_t bytes = lux_format_row_bytes(fmt, w) * (size_t)h;
    assert_true(rb_count_lit(&ref) > 0);
    for (int m = 0; m < nmodes; m++) {
        rb_fb fb;
        char mn[64];
        open_fb(&fb, num, fmt, df, w, h, modes[m], 16384);
        render_mix(&fb, seed);
        const unsigned char *a = rb_frame(&ref), *b = rb_frame(&fb);
        size_t diff = 0, first = 0;
        for (size_t i = 0; i < bytes; i++)
            if (a[i] != b[i]) { if (!diff) first = i; diff++; }
        if (diff) {
            size_t row = lux_format_row_bytes(fmt, w);
            fprintf(stderr, "%s %s %dx%d %s: %zu bytes differ from immediate mode, first at row %zu byte %zu\n",
                    num == LUX_FIXED ? "fixed" : "float", lux_format_name(fmt), w, h, mode_name(modes[m], mn, sizeof mn),
                    diff, first / row, first % row);
        }
        assert_int_equal(diff, 0);
        rb_close(&fb);
    }
    rb_close(&ref);
}

static const mode thin_modes[] = {{1, 1, 0}, {7, 1, 0}, {61, 1, 0}, {64, 1, 0}, {0, 2, 0}, {0, 3, 0}, {13, 2, 0},
                                  {1, 3, 0}, {5, 2, 2}, {11, 3, 3}, {2, 3, 5}};
#define NTHIN ((int)(sizeof thin_modes / sizeof thin_modes[0]))

static void test_modes_thin(void **state)
{
    (void)state;
    for (int n = 0; n < 2; n++) {
        lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
        compare_modes(num, LUX_RGB565, LUX_DEPTH16, 8192, 64, thin_modes, NTHIN, 11u + (uint32_t)n);
        compare_modes(num, LUX_RGBA8888, LUX_DEPTH32, 8192, 17, thin_modes, NTHIN, 12u);
        compare_modes(num, LUX_GRAY8, LUX_DEPTH16, 8192, 1, thin_modes, NTHIN, 13u);
        compare_modes(num, LUX_RGB565, LUX_DEPTH32, 4097, 3, thin_modes, NTHIN, 14u);
    }
}

/* every other format (MONO1 packs 8 pixels a byte, odd widths leave a partial byte), dithered:
 * the Bayer pattern must follow the frame's rows and columns, not the band's or the tile's */
static void test_modes_formats(void **state)
{
    (void)state;
    static const mode ms[] = {{1, 1, 0}, {7, 1, 0}, {61, 1, 0}, {0, 2, 0}, {0, 3, 0}, {5, 3, 3}, {6, 2, 2}};
    static const lux_format fmts[] = {LUX_MONO1, LUX_RGB888, LUX_RGB332, LUX_RGB565BE, LUX_RGB565, LUX_RGBA8888};
    for (int dither = 0; dither < 2; dither++)
        for (int n = 0; n < 2; n++)
            for (int f = 0; f < 6; f++) {
                scene_dither = dither;
                lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
                compare_modes(num, fmts[f], f % 2 ? LUX_DEPTH16 : LUX_DEPTH32, 8191, 37, ms, 7, 41u + (uint32_t)f);
                compare_modes(num, fmts[f], f % 2 ? LUX_DEPTH32 : LUX_DEPTH_NONE, 13, 8191, ms, 7, 51u + (uint32_t)f);
            }
    scene_dither = 0;
}

static void test_modes_tall(void **state)
{
    (void)state;
    static const mode tall[] = {{1, 1, 0}, {61, 1, 0}, {0, 2, 0}, {0, 3, 0}, {17, 3, 0}, {1, 3, 3}, {67, 2, 2}};
    for (int n = 0; n < 2; n++) {
        lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
        compare_modes(num, LUX_GRAY8, LUX_DEPTH16, 1, 8192, tall, 7, 21u);
        compare_modes(num, LUX_RGB565, LUX_DEPTH32, 3, 8191, tall, 7, 22u + (uint32_t)n);
    }
}

static void test_modes_big(void **state)
{
    (void)state;
    static const mode big[] = {{61, 1, 0}, {0, 3, 0}, {31, 2, 2}};
    compare_modes(LUX_FLOAT, LUX_GRAY8, LUX_DEPTH16, 8191, 4097, big, 3, 31u);
    compare_modes(LUX_FIXED, LUX_GRAY8, LUX_DEPTH16, 8191, 4097, big, 3, 32u);
}

/* ---- 2. coverage: a grid of triangles tiling more than the frame ------------------------------ */

/* Grid lines: from far outside the guard band on one side to far past it on the other, jittered
 * inside; vertex (i, j) of the grid is at (gx[i] + jitter, gy[j] + jitter). */
#define GN 26
typedef struct grid {
    double x[GN + 1][GN + 1], y[GN + 1][GN + 1];
    int nx, ny;
} grid;

static void grid_lines(double *g, int n, int size)
{
    g[0] = -6000.25;                 /* past the guard band (-4096) */
    g[n] = 15000.5;                  /* past it (12288) */
    for (int i = 1; i < n; i++) g[i] = snap(-37.3 + (size + 80.0) * (i - 1) / (n - 2));
}

static void make_grid(grid *gr, int w, int h, uint32_t seed)
{
    double gx[GN + 1], gy[GN + 1];
    int nx = w < 64 ? 4 : GN, ny = h < 64 ? 4 : GN;
    grid_lines(gx, nx, w);
    grid_lines(gy, ny, h);
    rng_state = seed;
    gr->nx = nx; gr->ny = ny;
    for (int i = 0; i <= nx; i++)
        for (int j = 0; j <= ny; j++) {
            double x = gx[i], y = gy[j];
            int kind = (int)(rnd() % 4);
            /* the first and last lines inside the guard band stay put, outside the frame: the
             * triangles past the guard band (clipped, their clip points rounded) keep off it */
            if (i > 1 && i < nx - 1 && j > 1 && j < ny - 1) {
                if (kind == 0) { x = floor(x) + 0.5; y = floor(y) + 0.5; }           /* on a pixel centre */
                else if (kind == 1) { x = floor(x); y = floor(y); }                  /* on a pixel corner */
                else if (kind == 2) {                                                /* jittered */
                    double cw = fmin(gx[i + 1] - gx[i], gx[i] - gx[i - 1]) / 6;
                    double ch = fmin(gy[j + 1] - gy[j], gy[j] - gy[j - 1]) / 6;
                    x = snap(x + urand(-cw, cw)); y = snap(y + urand(-ch, ch));
                }
                /* kind 3: on the grid line (rows and columns of those give axis-aligned edges) */
            }
            gr->x[i][j] = x; gr->y[i][j] = y;
        }
    /* whole grid rows and columns through pixel centres: axis-aligned edges on pixel centres */
    for (int j = 0; j <= ny; j++) { gr->x[2][j] = floor(gx[2]) + 0.5; gr->x[3][j] = floor(gx[3]); }
    for (int i = 0; i <= nx; i++) { gr->y[i][2] = floor(gy[2]) + 0.5; gr->y[i][3] = floor(gy[3]); }
}

/* triangle t of the grid (cell c = t / 2, half t % 2) and its grey: distinct among all triangles of
 * any 3 x 3 block of cells, so a triangle drawn over its neighbour's pixel shows */
static void grid_tri(const grid *gr, int t, double v[3][2], int *grey)
{
    int c = t / 2, half = t % 2, i = c % gr->nx, j = c / gr->nx;
    int diag = (i + j) % 2; /* alternate the diagonal */
    double p[4][2] = {{gr->x[i][j], gr->y[i][j]}, {gr->x[i + 1][j], gr->y[i + 1][j]},
                      {gr->x[i + 1][j + 1], gr->y[i + 1][j + 1]}, {gr->x[i][j + 1], gr->y[i][j + 1]}};
    static const int tri[2][2][3] = {{{0, 1, 2}, {0, 2, 3}}, {{0, 1, 3}, {1, 2, 3}}};
    for (int k = 0; k < 3; k++) { v[k][0] = p[tri[diag][half][k]][0]; v[k][1] = p[tri[diag][half][k]][1]; }
    *grey = 8 + 6 * (((i % 3) * 3 + (j % 3)) * 2 + half); /* 8 .. 110 */
    if (half && (t & 2)) *grey += 128;                    /* more spread: 8 .. 238 */
}

/* forward: begin/end; reverse: one lux_draw_arrays (the parallel assembly path on threads) */
static void draw_grid(lux_context *ctx, const grid *gr, int reverse)
{
    int n = 2 * gr->nx * gr->ny;
    if (reverse) {
        int fx = is_fixed(ctx);
        float *pf = (float *)malloc(sizeof(float) * 9 * (size_t)n);
        lux_fixed *px = (lux_fixed *)malloc(sizeof(lux_fixed) * 9 * (size_t)n);
        uint8_t *col = (uint8_t *)malloc(12 * (size_t)n);
        assert_true(pf && px && col);
        for (int k = 0; k < n; k++) {
            int t = n - 1 - k, g;
            double v[3][2];
            grid_tri(gr, t, v, &g);
            for (int q = 0; q < 3; q++) {
                size_t o = 9 * (size_t)k + 3 * (size_t)q;
                pf[o] = (float)v[q][0]; pf[o + 1] = (float)v[q][1]; pf[o + 2] = 0.5f;
                px[o] = (lux_fixed)llround(v[q][0] * 65536); px[o + 1] = (lux_fixed)llround(v[q][1] * 65536);
                px[o + 2] = LUX_FIXED_ONE / 2;
                uint8_t *c = col + 12 * (size_t)k + 4 * (size_t)q;
                c[0] = c[1] = c[2] = (uint8_t)g; c[3] = 255;
            }
        }
        lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
        lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
        if (fx) lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, px);
        else lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, pf);
        lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, col);
        lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3 * n);
        lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
        lux_disable_client_state(ctx, LUX_COLOR_ARRAY);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        /* lux_finish reads no array: the draw took what it needed */
        free(pf); free(px); free(col);
        return;
    }
    lux_begin(ctx, LUX_TRIANGLES);
    for (int k = 0; k < n; k++) {
        int t = reverse ? n - 1 - k : k, g;
        double v[3][2];
        grid_tri(gr, t, v, &g);
        lux_color4ub(ctx, (uint8_t)g, (uint8_t)g, (uint8_t)g, 255);
        for (int q = 0; q < 3; q++) vtx(ctx, v[q][0], v[q][1], 0.5);
    }
    lux_end(ctx);
}

/* The expected grey of every pixel: the one triangle whose reference coverage holds its centre
 * (255 if two do, 0 if none: the reference itself must find exactly one). Triangles past the guard
 * band are clipped by lux, so their clip points are rounded: pixels within 2 sub-pixels of such a
 * triangle's edge (none inside the frame here) would be unknown; the grid keeps them outside. */
static unsigned char *grid_reference(const grid *gr, int w, int h)
{
    unsigned char *ex = (unsigned char *)calloc((size_t)w * (size_t)h, 1);
    assert_non_null(ex);
    int n = 2 * gr->nx * gr->ny;
    for (int t = 0; t < n; t++) {
        double v[3][2];
        int g;
        grid_tri(gr, t, v, &g);
        rtri rt = rtri_of((const double (*)[2])v);
        if (!rtri_orient(&rt)) continue;
        int64_t box[4];
        ref_box(&rt, w, h, box);
        for (int64_t r = box[1]; r < box[3]; r++)
            for (int64_t i = box[0]; i < box[2]; i++)
                if (ref_covered(&rt, i, r, 0)) {
                    unsigned char *p = &ex[(size_t)r * (size_t)w + (size_t)i];
                    *p = *p ? 255 : (unsigned char)g;
                }
    }
    size_t bad = 0;
    for (size_t k = 0; k < (size_t)w * (size_t)h; k++) bad += ex[k] == 0 || ex[k] == 255;
    assert_int_equal(bad, 0); /* the reference tiles the frame exactly */
    return ex;
}

static size_t compare_grey(const rb_fb *fb, const unsigned char *ex, const char *what)
{
    int w = fb->desc.width, h = fb->desc.height;
    size_t bad = 0;
    for (int r = 0; r < h; r++) {
        const unsigned char *row = frame_row(fb, r), *e = ex + (size_t)r * (size_t)w;
        for (int i = 0; i < w; i++)
            if (row[i] != e[i]) {
                if (bad < 5) fprintf(stderr, "%s %dx%d: pixel (%d, %d) is %d, expected %d\n", what, w, h, i, r, row[i], e[i]);
                bad++;
            }
    }
    if (bad) fprintf(stderr, "%s %dx%d: %zu pixels differ from the reference\n", what, w, h, bad);
    return bad;
}

static void grid_case(int w, int h, const mode *modes, int nmodes, uint32_t seed)
{
    grid gr;
    make_grid(&gr, w, h, seed);
    unsigned char *ex = grid_reference(&gr, w, h);
    for (int n = 0; n < 2; n++)
        for (int m = 0; m < nmodes; m++)
            for (int rev = 0; rev < 2; rev++) {
                rb_fb fb;
                char what[96], mn[48];
                open_fb(&fb, n ? LUX_FIXED : LUX_FLOAT, LUX_GRAY8, LUX_DEPTH_NONE, w, h, modes[m],
                        (size_t)(40 * gr.nx * gr.ny));
                clear_black(fb.ctx);
                exact_window(fb.ctx);
                draw_grid(fb.ctx, &gr, rev);
                assert_int_equal(lux_finish(fb.ctx), LUX_OK);
                assert_true(rb_guards_ok(&fb, "grid"));
                snprintf(what, sizeof what, "grid %s %s%s", n ? "fixed" : "float", mode_name(modes[m], mn, sizeof mn),
                         rev ? " reversed" : "");
                assert_int_equal(compare_grey(&fb, ex, what), 0);
                rb_close(&fb);
            }
    free(ex);
}

static void test_grid_full(void **state)
{
    (void)state;
    static const mode imm[] = {{0, 1, 0}};
    grid_case(8192, 8192, imm, 1, 101u);
}

static void test_grid_odd(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {7, 1, 0}, {0, 3, 0}, {3, 2, 2}};
    grid_case(8191, 4097, ms, 1, 102u);
    grid_case(8191, 64, ms, 4, 103u);
    grid_case(4097, 3, ms, 4, 104u);
    grid_case(1, 8192, ms, 4, 105u);
    grid_case(8192, 1, ms, 4, 106u);
}

/* ---- 3. single triangles against the reference ------------------------------------------------ */

/* Draws triangles (window pixels) one per frame and compares coverage with the reference; margin
 * > 0 for triangles lux clips (their clip points are rounded). */
static void tri_case(lux_numeric num, int w, int h, mode m, const double v[3][2], double margin, const char *what)
{
    rb_fb fb;
    open_fb(&fb, num, LUX_GRAY8, LUX_DEPTH_NONE, w, h, m, 64);
    clear_black(fb.ctx);
    exact_window(fb.ctx);
    lux_color4ub(fb.ctx, 200, 200, 200, 255);
    lux_begin(fb.ctx, LUX_TRIANGLES);
    for (int k = 0; k < 3; k++) vtx(fb.ctx, v[k][0], v[k][1], 0.5);
    lux_end(fb.ctx);
    assert_int_equal(lux_finish(fb.ctx), LUX_OK);
    assert_true(rb_guards_ok(&fb, what));
    rtri rt = rtri_of(v);
    int ok = !ref_sliver(&rt) && rtri_orient(&rt);
    size_t bad = 0, lit = 0, want = 0;
    for (int r = 0; r < h; r++) {
        const unsigned char *row = frame_row(&fb, r);
        for (int i = 0; i < w; i++) {
            int e = ok ? ref_covered(&rt, i, r, margin) : 0;
            int got = row[i] == 200;
            lit += (size_t)got;
            want += (size_t)(e == 1);
            if (e >= 0 && got != e) {
                if (bad < 4) fprintf(stderr, "%s %s %dx%d band %d threads %d: pixel (%d, %d) %s, expected %s\n", what,
                                     num == LUX_FIXED ? "fixed" : "float", w, h, m.band, m.threads, i, r,
                                     got ? "covered" : "not covered", e ? "covered" : "not");
                bad++;
            }
            if (row[i] != 0 && row[i] != 200) bad++;
        }
    }
    if (bad) fprintf(stderr, "%s: %zu pixels wrong (%zu lit, %zu expected)\n", what, bad, lit, want);
    assert_int_equal(bad, 0);
    rb_close(&fb);
}

static void test_triangles(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {1, 1, 0}, {0, 2, 0}, {3, 3, 3}};
    for (int n = 0; n < 2; n++) {
        lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
        for (int m = 0; m < 4; m++) {
            /* axis-aligned rectangle halves with every edge on pixel centres, 8192 wide */
            const double r1[3][2] = {{0.5, 0.5}, {8191.5, 0.5}, {8191.5, 40.5}};
            const double r2[3][2] = {{0.5, 0.5}, {8191.5, 40.5}, {0.5, 40.5}};
            tri_case(num, 8192, 48, ms[m], r1, 0, "rect upper");
            tri_case(num, 8192, 48, ms[m], r2, 0, "rect lower");
            /* a diagonal through pixel centres across the whole width (slope 1/128) */
            const double d1[3][2] = {{0.5, 0.5}, {8192.5, 64.5}, {0.5, 64.5}};
            tri_case(num, 8192, 66, ms[m], d1, 0, "diagonal");
            /* slivers the length of the frame, 2 and 5 sub-pixels thick */
            const double s1[3][2] = {{-3.25, 10.5}, {8195.75, 11.5 + 2.0 / SUBPX}, {4096.0, 11.0 - 2.0 / SUBPX}};
            const double s2[3][2] = {{0.5, 1000.5}, {0.5 + 5.0 / SUBPX, 0.5}, {0.5 + 2.0 / SUBPX, 8191.5}};
            tri_case(num, 8192, 24, ms[m], s1, 0, "sliver long");
            /* thinner than a sub-pixel unit (0.99): dropped, though its line holds a pixel centre */
            const double s0[3][2] = {{-3.25, 10.5}, {8195.75, 11.5 + 2.0 / SUBPX}, {4096.0, 11.0}};
            tri_case(num, 8192, 24, ms[m], s0, 0, "sliver dropped");
            tri_case(num, 4, 8192, ms[m], s2, 0, "sliver tall");
            /* the whole frame, from far past the guard band (clipped) */
            const double hg[3][2] = {{-20000, -20000}, {28000, -20000}, {4000, 28000}};
            tri_case(num, 8192, 40, ms[m], hg, 2, "huge");
            tri_case(num, 8191, 37, ms[m], hg, 2, "huge odd");
            /* clipped by the guard band with an edge through the frame */
            const double cl[3][2] = {{-9000.25, 3.5}, {15000.75, 30.25}, {-5000, 9000}};
            tri_case(num, 8192, 40, ms[m], cl, 2, "clipped edge");
            const double c2[3][2] = {{12000.5, -30000}, {-1000.5, 100.75}, {8191.5, 20000}};
            tri_case(num, 8192, 64, ms[m], c2, 2, "clipped steep");
            /* entirely outside the frame (left and below), near the guard band */
            const double out[3][2] = {{-4000, 10}, {-0.6, 20}, {-100, 8000}};
            tri_case(num, 8192, 40, ms[m], out, 0, "outside");
        }
    }
}

/* Random triangles inside the guard band (so not clipped: exact), one per frame, against the
 * reference: wide ones across 16000 pixels, nearly horizontal and nearly vertical edges (1 to 3
 * sub-pixels of rise over the whole run: the row stepping's quotients at their largest), slivers. */
static void test_random_coverage(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {5, 1, 0}, {0, 3, 0}};
    const int w = 8192, h = 48;
    for (int n = 0; n < 2; n++) {
        lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
        rng_state = 301u + (uint32_t)n;
        for (int k = 0; k < 90; k++) {
            double v[3][2];
            int kind = k % 6;
            for (int q = 0; q < 3; q++) {
                v[q][0] = snap(urand(-4095, 12287));
                v[q][1] = snap(kind < 2 ? urand(-60, 110) : urand(-4095, 12287));
            }
            if (kind == 2) { /* nearly horizontal edge through the frame */
                v[0][1] = snap(urand(0, h)); v[1][1] = v[0][1] + (double)(1 + rnd() % 3) / SUBPX;
            } else if (kind == 3) { /* nearly vertical edge, the frame's height and far more */
                v[0][1] = -4000; v[1][1] = 12000;
                v[0][0] = snap(urand(0, w)); v[1][0] = v[0][0] + (double)(1 + rnd() % 3) / SUBPX;
            } else if (kind == 4) { /* a sliver 2 to 9 sub-pixels thick along a long line */
                double t = urand(0.2, 0.8);
                v[0][1] = snap(urand(0, h)); v[1][1] = snap(urand(0, h));
                v[2][0] = snap(v[0][0] + t * (v[1][0] - v[0][0]));
                v[2][1] = snap(v[0][1] + t * (v[1][1] - v[0][1])) + (double)(2 + rnd() % 8) / SUBPX;
            }
            char what[48];
            snprintf(what, sizeof what, "random %d (kind %d)", k, kind);
            tri_case(num, w, h, ms[k % 3], (const double (*)[2])v, 0, what);
        }
    }
}

/* ---- 4. colour and depth interpolation -------------------------------------------------------- */

/* A quad over the whole w x h frame (window coordinates), red 0 at x = 0 to 1 at x = W (and green
 * the same along y over H), depth z0 + zx X / W + zy Y / H. Checks every pixel:
 *   colour: vertex colours are exact (0 and 255 levels); the x gradient (2^-16 level per pixel) is
 *   rounded once, so after n pixels it is off by at most n / 2 units plus a few units of the basis
 *   (2^-30 relative): 8192 / 2 / 65536 = 1/16 level, and the output rounds to the nearest level:
 *   |got - exact| <= 0.5 + 1/16 + 1/64 = 0.58;
 *   depth32: gradients off by at most 1.5 units of 2^-30 per pixel (design.md), vertices snapped
 *   within 0.5: 1.5 (W + H) + 1 units, 2^-30 each; depth16 the same scaled by 65535 / 2^30, and 1 below
 *   for its truncation.
 * Depth is read from the depth buffer, so immediate mode only. */
static void ramp_case(lux_numeric num, lux_depth_format df, int w, int h)
{
    rb_fb fb;
    mode imm = {0, 1, 0};
    open_fb(&fb, num, LUX_RGBA8888, df, w, h, imm, 0);
    lux_context *ctx = fb.ctx;
    clear_black(ctx);
    exact_window(ctx);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_depth_func(ctx, LUX_ALWAYS);
    /* z multiples of 2^-16 (exact in S15.16): the plane z0 + zx X/W + zy Y/H at the corners */
    const double z0 = 0.125, zx = 0.5, zy = 0.25;
    const double cx[4] = {0, (double)w, (double)w, 0}, cy[4] = {0, 0, (double)h, (double)h};
    lux_begin(ctx, LUX_QUADS);
    for (int k = 0; k < 4; k++) {
        lux_color4ub(ctx, cx[k] > 0 ? 255 : 0, cy[k] > 0 ? 255 : 0, 0, 255);
        vtx(ctx, cx[k], cy[k], z0 + zx * (cx[k] > 0) + zy * (cy[k] > 0));
    }
    lux_end(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_true(rb_guards_ok(&fb, "ramp"));
    const double ctol = 0.5 + 1.0 / 16 + 1.0 / 64;
    const double ztol = 1.5 * (w + h) + 1;
    double cmax = 0, zmax = 0;
    size_t bad = 0;
    for (int r = 0; r < h; r++) {
        const unsigned char *row = frame_row(&fb, r);
        const unsigned char *zrow = (const unsigned char *)lux_get_desc(ctx)->depth + (size_t)r * (size_t)fb.desc.depth_stride;
        for (int i = 0; i < w; i++) {
            double er = 255.0 * (i + 0.5) / w, eg = 255.0 * (r + 0.5) / h;
            double dr = fabs(row[4 * i] - er), dg = fabs(row[4 * i + 1] - eg);
            double z = z0 + zx * (i + 0.5) / w + zy * (r + 0.5) / h, dz;
            if (df == LUX_DEPTH32) {
                uint32_t got;
                memcpy(&got, zrow + 4 * (size_t)i, 4);
                dz = fabs((double)got - z * 1073741824.0);
                if (dz > ztol) bad++;
            } else {
                uint16_t got;
                memcpy(&got, zrow + 2 * (size_t)i, 2);
                /* depth16 is z 65535 / 2^30 truncated (raster.c depth16_of): within [-1, 0] of the
                 * exact, plus the 32-bit depth's error scaled */
                double e16 = ztol * 65535.0 / 1073741824.0, d = (double)got - z * 65535.0;
                dz = fabs(d);
                if (d < -1 - e16 || d > e16) bad++;
            }
            if (dr > cmax) cmax = dr;
            if (dg > cmax) cmax = dg;
            if (dz > zmax) zmax = dz;
            if (dr > ctol || dg > ctol) {
                if (bad < 4) fprintf(stderr, "ramp %dx%d: pixel (%d, %d) r %d g %d, expected %.3f %.3f\n", w, h, i, r,
                                     row[4 * i], row[4 * i + 1], er, eg);
                bad++;
            }
        }
    }
    if (bad)
        fprintf(stderr, "ramp %s %dx%d depth%d: %zu bad, colour error up to %.3f levels, depth up to %.0f units\n",
                num == LUX_FIXED ? "fixed" : "float", w, h, df == LUX_DEPTH32 ? 32 : 16, bad, cmax, zmax);
    assert_int_equal(bad, 0);
    rb_close(&fb);
}

static void test_ramps(void **state)
{
    (void)state;
    for (int n = 0; n < 2; n++) {
        lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
        ramp_case(num, LUX_DEPTH32, 8192, 8);
        ramp_case(num, LUX_DEPTH16, 8192, 8);
        ramp_case(num, LUX_DEPTH32, 8, 8192);
        ramp_case(num, LUX_DEPTH16, 8191, 5);
        ramp_case(num, LUX_DEPTH32, 3, 8191);
        ramp_case(num, LUX_DEPTH32, 1, 8192);
        ramp_case(num, LUX_DEPTH32, 8192, 1);
    }
}

/* Perspective-correct colour over 8192 pixels: the quad of ramp_case sent as (X w, Y w, Z w, w),
 * which projects to the same window coordinates (exactly) but with clip w = 4096 w: w = wl on the
 * left side, wr on the right. Red (0 left, 255 right) is then, at screen fraction t = (i + 0.5) / W,
 * 255 (t / wr) / ((1 - t) / wl + t / wr) (GL 1.5, 3.5.1); green is 128 at every corner (a colour
 * varying along y would not be one plane in clip space over this quad: each half has its own). The weights are exact to 2^-30 and their sum is scaled to 16 bits (design.md): 255 2^-15
 * of a level, plus the gradient rounding of the affine case and the output rounding: 0.6 levels. */
static void vtx4(lux_context *ctx, double x, double y, double z, double w)
{
    if (is_fixed(ctx))
        lux_vertex4x(ctx, (lux_fixed)llround(x * w * 65536), (lux_fixed)llround(y * w * 65536),
                     (lux_fixed)llround(z * w * 65536), (lux_fixed)llround(w * 65536));
    else
        lux_vertex4f(ctx, (float)(x * w), (float)(y * w), (float)(z * w), (float)w);
}

static void persp_case(lux_numeric num, int w, int h, double wl, double wr, mode m)
{
    rb_fb fb;
    open_fb(&fb, num, LUX_RGBA8888, LUX_DEPTH_NONE, w, h, m, 64);
    lux_context *ctx = fb.ctx;
    clear_black(ctx);
    exact_window(ctx);
    const double cx[4] = {0, (double)w, (double)w, 0}, cy[4] = {0, 0, (double)h, (double)h};
    lux_begin(ctx, LUX_QUADS);
    for (int k = 0; k < 4; k++) {
        lux_color4ub(ctx, cx[k] > 0 ? 255 : 0, 128, 0, 255);
        vtx4(ctx, cx[k], cy[k], 0.5, cx[k] > 0 ? wr : wl);
    }
    lux_end(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_true(rb_guards_ok(&fb, "perspective"));
    const double tol = 0.6;
    double emax = 0;
    size_t bad = 0;
    for (int r = 0; r < h; r++) {
        const unsigned char *row = frame_row(&fb, r);
        for (int i = 0; i < w; i++) {
            double t = (i + 0.5) / w;
            double er = 255.0 * (t / wr) / ((1 - t) / wl + t / wr), eg = 128;
            double dr = fabs(row[4 * i] - er), dg = fabs(row[4 * i + 1] - eg);
            if (dr > emax) emax = dr;
            if (dg > emax) emax = dg;
            if (dr > tol || dg > tol) {
                if (bad < 4) fprintf(stderr, "perspective %dx%d: pixel (%d, %d) r %d g %d, expected %.3f %.3f\n", w, h, i,
                                     r, row[4 * i], row[4 * i + 1], er, eg);
                bad++;
            }
        }
    }
    if (bad)
        fprintf(stderr, "perspective %s %dx%d w %g..%g band %d threads %d: %zu bad, error up to %.3f levels\n",
                num == LUX_FIXED ? "fixed" : "float", w, h, wl, wr, m.band, m.threads, bad, emax);
    assert_int_equal(bad, 0);
    rb_close(&fb);
}

/* One triangle of vertices (X, Y, Z, w, RGB) sent as (X w, Y w, Z w, w): window (X, Y) exactly, clip
 * w = 4096 w, depth Z (affine in the window, as GL), colours perspective-correct:
 *   c = sum(b_i c_i / w_i) / sum(b_i / w_i), b the window barycentrics of the pixel centre.
 * Parts with Z < 0 (before the near plane) or Z > 1 (past the far plane) and past the guard band are
 * clipped away by lux: the pixel is expected covered when the reference covers it and 0 <= Z <= 1 at
 * its centre; within 2 sub-pixels of an edge or 1e-6 of a clip depth it is not checked (clip points
 * are rounded). Colour within 0.5 + 1/8 (the affine choice's bound, lux.h) + 1/8 (the perspective
 * weights' rounding) levels; depth (immediate mode, DEPTH32) within 1.5 units of 2^-30 per pixel of
 * distance from a vertex of the clipped polygon (up to the guard band, 12288 + the frame) plus 64. */
typedef struct pvert { double x, y, z, w; uint8_t c[3]; } pvert;

static int ptri_phong; /* LUX_PHONG shading of a lit colour equal to the vertex colour */

static void ptri_case(lux_numeric num, int w, int h, mode m, const pvert p[3], const char *what)
{
    rb_fb fb;
    int imm = m.band == 0 && m.threads == 1;
    open_fb(&fb, num, LUX_RGBA8888, imm ? LUX_DEPTH32 : LUX_DEPTH_NONE, w, h, m, 64);
    lux_context *ctx = fb.ctx;
    clear_black(ctx);
    exact_window(ctx);
    if (imm) { lux_enable(ctx, LUX_DEPTH_TEST); lux_depth_func(ctx, LUX_ALWAYS); }
    if (ptri_phong) {
        /* lit = emission 0 + colour x model ambient 1, no light: the vertex colour again */
        static const float one[4] = {1, 1, 1, 1};
        lux_shade_model(ctx, LUX_PHONG);
        lux_enable(ctx, LUX_LIGHTING);
        lux_enable(ctx, LUX_COLOR_MATERIAL);
        lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, one);
    }
    lux_begin(ctx, LUX_TRIANGLES);
    for (int k = 0; k < 3; k++) {
        lux_color4ub(ctx, p[k].c[0], p[k].c[1], p[k].c[2], 255);
        vtx4(ctx, p[k].x, p[k].y, p[k].z, p[k].w);
    }
    lux_end(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_true(rb_guards_ok(&fb, what));
    double v[3][2] = {{p[0].x, p[0].y}, {p[1].x, p[1].y}, {p[2].x, p[2].y}};
    rtri rt = rtri_of((const double (*)[2])v);
    assert_true(rtri_orient(&rt));
    double ax = p[0].x, ay = p[0].y;
    double e1x = p[1].x - ax, e1y = p[1].y - ay, e2x = p[2].x - ax, e2y = p[2].y - ay;
    double det = e1x * e2y - e1y * e2x;
    const double ctol = 0.75, ztol = 1.5 * (12288.0 + w + h) + 64;
    size_t bad = 0, lit = 0, checked = 0;
    double cmax = 0, zmax = 0;
    for (int r = 0; r < h; r++) {
        const unsigned char *row = frame_row(&fb, r);
        const unsigned char *zrow = imm ? (const unsigned char *)fb.desc.depth + (size_t)r * (size_t)fb.desc.depth_stride : NULL;
        for (int i = 0; i < w; i++) {
            double px = i + 0.5 - ax, py = r + 0.5 - ay;
            double b1 = (px * e2y - py * e2x) / det, b2 = (e1x * py - e1y * px) / det, b0 = 1 - b1 - b2;
            double z = b0 * p[0].z + b1 * p[1].z + b2 * p[2].z;
            int e = ref_covered(&rt, i, r, 2);
            if (e == 1 && (fabs(z) < 1e-6 || fabs(z - 1) < 1e-6)) e = -1;
            else if (e == 1 && (z < 0 || z > 1)) e = 0;
            const unsigned char *px4 = row + 4 * (size_t)i;
            int got = px4[3] != 0; /* alpha 255 where drawn, 0 (the clear) elsewhere */
            lit += (size_t)got;
            if (imm && got) { /* wherever drawn, unchecked pixels too: depth within 0 .. 1 (no wrap at a clip depth) */
                uint32_t gz;
                memcpy(&gz, zrow + 4 * (size_t)i, 4);
                if (gz > (1u << 30)) {
                    if (bad < 4) fprintf(stderr, "%s: pixel (%d, %d) depth %u past 1 (2^30)\n", what, i, r, gz);
                    bad++;
                }
            }
            if (e < 0) continue;
            checked++;
            if (got != e) {
                if (bad < 4) fprintf(stderr, "%s: pixel (%d, %d) %s, expected %s (z %.6f)\n", what, i, r,
                                     got ? "covered" : "not covered", e ? "covered" : "not", z);
                bad++;
                continue;
            }
            if (!got) continue;
            double q0 = b0 / p[0].w, q1 = b1 / p[1].w, q2 = b2 / p[2].w, qs = q0 + q1 + q2;
            for (int k = 0; k < 3; k++) {
                double ec = (q0 * p[0].c[k] + q1 * p[1].c[k] + q2 * p[2].c[k]) / qs, d = fabs(px4[k] - ec);
                if (d > cmax) cmax = d;
                if (d > ctol) {
                    if (bad < 4) fprintf(stderr, "%s: pixel (%d, %d) channel %d is %d, expected %.3f\n", what, i, r, k,
                                         px4[k], ec);
                    bad++;
                }
            }
            if (imm) {
                uint32_t gz;
                memcpy(&gz, zrow + 4 * (size_t)i, 4);
                double d = fabs((double)gz - z * 1073741824.0);
                if (d > zmax) zmax = d;
                if (d > ztol) {
                    if (bad < 4) fprintf(stderr, "%s: pixel (%d, %d) depth %u, expected %.1f\n", what, i, r, gz, z * 1073741824.0);
                    bad++;
                }
            }
        }
    }
    if (bad || !lit)
        fprintf(stderr, "%s %s%s %dx%d band %d threads %d: %zu bad of %zu checked, %zu lit; colour error up to %.3f, "
                "depth %.0f\n", what, num == LUX_FIXED ? "fixed" : "float", ptri_phong ? " phong" : "", w, h, m.band,
                m.threads, bad, checked, lit, cmax, zmax);
    assert_int_equal(bad, 0);
    assert_true(lit > 0);
    rb_close(&fb);
}

/* Huge and clipped triangles with colours and depth checked: through the near plane, the far
 * plane, past the guard band, in perspective (w 0.3 .. 3.9) and not. */
static void test_clipped_attributes(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {7, 1, 0}, {0, 3, 0}};
    static const pvert huge[3] = {{-20000, -20000, 0.25, 1, {0, 0, 255}}, {28000, -20000, 0.5, 1, {255, 0, 0}},
                                  {4000, 28000, 0.75, 1, {0, 255, 0}}};
    static const pvert near[3] = {{-3000, -100, -0.75, 0.5, {255, 0, 0}}, {12000, 30, 0.5, 2.5, {0, 255, 0}},
                                  {3000, 9000, 0.9, 1.25, {0, 0, 255}}};
    static const pvert far[3] = {{100.5, -2000, 0.2, 3.9, {255, 255, 0}}, {8100.25, 10, 1.6, 0.3, {0, 255, 255}},
                                 {-4000, 300, 0.1, 1.0, {255, 0, 255}}};
    static const pvert both[3] = {{-6000, -300, -0.5, 1.5, {255, 0, 0}}, {14000, 10, 1.5, 2, {0, 255, 0}},
                                  {4096, 5000, 0.5, 0.75, {0, 0, 255}}};
    for (int n = 0; n < 2; n++)
        for (int m = 0; m < 3; m++) {
            lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
            ptri_case(num, 8192, 16, ms[m], huge, "huge colours");
            ptri_case(num, 8191, 33, ms[m], near, "near plane");
            ptri_case(num, 8192, 40, ms[m], far, "far plane");
            ptri_case(num, 4097, 3, ms[m], both, "near, far and guard band");
            ptri_case(num, 2, 8192, ms[m], huge, "huge colours tall");
        }
    /* per-pixel shading (immediate mode only) interpolates the colour by its own weights and lights
     * each pixel (here: colour material times a model ambient of 1, no light) */
    ptri_phong = 1;
    for (int n = 0; n < 2; n++) {
        lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
        ptri_case(num, 8192, 16, ms[0], huge, "huge colours");
        ptri_case(num, 8191, 33, ms[0], near, "near plane");
        ptri_case(num, 8192, 40, ms[0], far, "far plane");
        ptri_case(num, 4097, 3, ms[0], both, "near, far and guard band");
    }
    ptri_phong = 0;
}

static void test_perspective(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {3, 1, 0}, {0, 2, 0}};
    for (int n = 0; n < 2; n++)
        for (int m = 0; m < 3; m++) {
            lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
            persp_case(num, 8192, 4, 1, 3.5, ms[m]); /* (X w < 32768 in S15.16) */
            persp_case(num, 8192, 3, 3.5, 0.25, ms[m]);
            persp_case(num, 8191, 2, 1, 1.5, ms[m]);
            persp_case(num, 1, 8192, 1, 3.5, ms[m]);
        }
}

/* ---- viewports away from the frame ----------------------------------------------------------- */

/* Window (X, Y) = (ox + X s / 8192, oy + Y s / 8192), y down, for a viewport of s x s pixels (a power
 * of two) whose top-left corner is (ox, oy): exact for X, Y multiples of 8192 / (256 s). */
static void exact_window_at(lux_context *ctx, int ox, int oy, int size)
{
    int h = lux_get_desc(ctx)->height;
    lux_viewport(ctx, ox, h - oy - size, size, size);
    static const float m[16] = {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 8192, 0, -4096, 4096, -4096, 4096};
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_matrixf(ctx, m);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
}

/* Random triangles in and around a viewport that lies partly outside the frame (origin as far as
 * lux_viewport keeps it, +-8192), each alone in its frame: the pixels lux draws are the reference's
 * within the viewport (GL draws nothing outside it: lux cuts the box of a triangle reaching past
 * it); triangles past the guard band (clipped: rounded clip points) with a 2 sub-pixel margin. */
static void viewport_case(lux_numeric num, int w, int h, int ox, int oy, int size, mode m, uint32_t seed)
{
    rb_fb fb;
    open_fb(&fb, num, LUX_GRAY8, LUX_DEPTH_NONE, w, h, m, 64);
    lux_context *ctx = fb.ctx;
    rng_state = seed;
    double unit = 8192.0 / (256.0 * size); /* object units of one window sub-pixel */
    for (int n = 0; n < 6; n++) {
        double v[3][2], wv[3][2];
        int clipped = 0;
        for (int k = 0; k < 3; k++) {
            /* object coordinates around the part of the frame the viewport covers, some past the
             * guard band (object -4096 .. 12288) */
            for (int c = 0; c < 2; c++) {
                int lo = c ? oy : ox, fs = c ? h : w;
                double a = ((lo > 0 ? lo : 0) - lo) * 8192.0 / size, b = ((lo + size < fs ? lo + size : fs) - lo) * 8192.0 / size;
                double mid = 0.5 * (a + b), half = 0.5 * (b - a) + 200.0;
                double x = floor(urand(mid - 1.3 * half, mid + 1.3 * half) / unit) * unit;
                if (rnd() % 5 == 0) x = floor(urand(-9000, 17000) / unit) * unit;
                v[k][c] = x;
                wv[k][c] = (c ? oy : ox) + x * size / 8192.0;
                if (x < -4096 || x > 12288) clipped = 1;
            }
        }
        clear_black(ctx);
        exact_window_at(ctx, ox, oy, size);
        lux_color4ub(ctx, 200, 200, 200, 255);
        lux_begin(ctx, LUX_TRIANGLES);
        for (int k = 0; k < 3; k++) vtx(ctx, v[k][0], v[k][1], 0.5);
        lux_end(ctx);
        assert_int_equal(lux_finish(ctx), LUX_OK);
        assert_true(rb_guards_ok(&fb, "viewport"));
        rtri rt = rtri_of((const double (*)[2])wv);
        int ok = !ref_sliver(&rt) && rtri_orient(&rt);
        size_t bad = 0;
        for (int r = 0; r < h; r++) {
            const unsigned char *row = frame_row(&fb, r);
            for (int i = 0; i < w; i++) {
                int inside = i >= ox && i < ox + size && r >= oy && r < oy + size;
                int e = ok && inside ? ref_covered(&rt, i, r, clipped ? 2 : 0) : 0;
                int got = row[i] == 200;
                if ((e >= 0 && got != e) || (row[i] != 0 && row[i] != 200)) {
                    if (bad < 4)
                        fprintf(stderr, "viewport (%d, %d, %d) %s %dx%d band %d threads %d, triangle %d: pixel (%d, %d) "
                                "%d, expected %s\n", ox, oy, size, num == LUX_FIXED ? "fixed" : "float", w, h, m.band,
                                m.threads, n, i, r, row[i], e ? "covered" : "not");
                    bad++;
                }
            }
        }
        if (bad)
            fprintf(stderr, "  triangle (%.4f, %.4f) (%.4f, %.4f) (%.4f, %.4f) window, %zu pixels wrong\n", wv[0][0],
                    wv[0][1], wv[1][0], wv[1][1], wv[2][0], wv[2][1], bad);
        assert_int_equal(bad, 0);
    }
    rb_close(&fb);
}

static void test_viewports(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {7, 1, 0}, {0, 3, 0}, {9, 3, 2}};
    for (int n = 0; n < 2; n++)
        for (int m = 0; m < 4; m++) {
            lux_numeric num = n ? LUX_FIXED : LUX_FLOAT;
            viewport_case(num, 8192, 40, -8192 + 8200, -8000, 8192, ms[m], 201u);
            viewport_case(num, 8192, 40, 100, -8170, 8192, ms[m], 202u);
            viewport_case(num, 8192, 40, -8192, -8160, 8192, ms[m], 203u);   /* only its right edge: x 0..0 */
            viewport_case(num, 8192, 40, 8191, 0, 8192, ms[m], 204u);        /* one column */
            viewport_case(num, 8192, 40, 2048, 7, 4096, ms[m], 205u);
            viewport_case(num, 4097, 3, -3000, -4094, 4096, ms[m], 206u);
            viewport_case(num, 5, 8191, -8190, 4000, 8192, ms[m], 207u);
            viewport_case(num, 8191, 64, 4095, -1000, 1024, ms[m], 208u);
        }
}

/* ---- 5. extreme geometry ---------------------------------------------------------------------- */

/* Every pixel of an 8192 x 64 frame from one huge triangle, and nothing from triangles entirely
 * past the guard band, behind the eye or past the far plane; in every mode. */
static void test_extremes(void **state)
{
    (void)state;
    static const mode ms[] = {{0, 1, 0}, {7, 1, 0}, {0, 3, 0}, {9, 3, 2}};
    for (int n = 0; n < 2; n++)
        for (int m = 0; m < 4; m++) {
            rb_fb fb;
            open_fb(&fb, n ? LUX_FIXED : LUX_FLOAT, LUX_RGB565, LUX_DEPTH16, 8192, 64, ms[m], 256);
            lux_context *ctx = fb.ctx;
            clear_black(ctx);
            exact_window(ctx);
            lux_color4ub(ctx, 255, 255, 255, 255);
            lux_begin(ctx, LUX_TRIANGLES);
            /* outside: far right, far below, beyond the far plane, in front of the near plane */
            vtx(ctx, 13000, 0, 0.5); vtx(ctx, 30000, 0, 0.5); vtx(ctx, 13000, 60, 0.5);
            vtx(ctx, 0, 5000, 0.5); vtx(ctx, 8000, 5000, 0.5); vtx(ctx, 0, 30000, 0.5);
            vtx(ctx, 0, 0, 1.5); vtx(ctx, 8192, 0, 2.5); vtx(ctx, 0, 64, 1.01);
            vtx(ctx, 0, 0, -0.5); vtx(ctx, 8192, 0, -2.5); vtx(ctx, 0, 64, -0.01);
            lux_end(ctx);
            lux_finish(ctx);
            assert_int_equal(rb_count_lit(&fb), 0);
            clear_black(ctx);
            lux_begin(ctx, LUX_TRIANGLES);
            vtx(ctx, -20000, -20000, 0.5); vtx(ctx, 28000, -20000, 0.5); vtx(ctx, 4000, 28000, 0.5);
            lux_end(ctx);
            lux_finish(ctx);
            assert_int_equal(rb_count_lit(&fb), (size_t)8192 * 64);
            assert_true(rb_guards_ok(&fb, "extremes"));
            rb_close(&fb);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
        T(test_triangles),
        T(test_random_coverage),
        T(test_ramps),
        T(test_perspective),
        T(test_clipped_attributes),
        T(test_extremes),
        T(test_viewports),
        T(test_modes_thin),
        T(test_modes_tall),
        T(test_modes_formats),
        T(test_grid_odd),
        T(test_modes_big),
        T(test_grid_full),
#undef T
    };
    return cmocka_run_group_tests_name("robust large frames", tests, group_setup, group_teardown);
}
