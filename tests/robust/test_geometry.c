/* Extreme and hostile geometry (issue 9): triangles crossing the near plane or behind the eye, huge,
 * tiny, degenerate, NaN and infinite coordinates, normals, colours, matrices and light parameters.
 * Each scenario runs on every configuration below (float and fixed, immediate, banded and threaded,
 * several formats); it must render what GL renders or drop the primitive, never write outside the
 * buffers lux was given (guard bytes around every buffer, see rb.h) and never hang (each test has
 * an alarm). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "rb.h"

#define W 32
#define H 24
#define TEST_SECONDS 30

static const rb_config configs[] = {
    {LUX_FLOAT, LUX_RGBA8888, LUX_DEPTH32, W, H, 0, 0, {0}, 0},
    {LUX_FIXED, LUX_RGBA8888, LUX_DEPTH32, W, H, 0, 0, {0}, 0},
    {LUX_FLOAT, LUX_RGB565, LUX_DEPTH16, W, H, 5, 20000, {0}, 0},
    {LUX_FIXED, LUX_MONO1, LUX_DEPTH_NONE, 29, 17, 0, 0, {0}, 0},
    {LUX_FIXED, LUX_RGB888, LUX_DEPTH16, W, 70, 0, 20000, {rb_run_serial, NULL, 3}, 0},
    {LUX_FLOAT, LUX_GRAY8, LUX_DEPTH32, 31, H, 7, 20000, {0}, 0},
    {LUX_FIXED, LUX_RGB332, LUX_DEPTH32, W, H, 1, 20000, {0}, 0},
};
#define NCONFIG (sizeof configs / sizeof configs[0])

enum expect { ANY, NOTHING, SOMETHING, ALL };

typedef void (*draw_fn)(lux_context *ctx, int w, int h);

static int setup(void **state) { (void)state; rb_watchdog("test_geometry", TEST_SECONDS); return 0; }
static int teardown(void **state) { (void)state; rb_watchdog("test_geometry", 0); return 0; }

static const char *cfg_name(const rb_config *c, char *buf, size_t n)
{
    snprintf(buf, n, "%s %s %s %dx%d band %d threads %d", c->numeric == LUX_FIXED ? "fixed" : "float",
             lux_format_name(c->format), c->depth_format == LUX_DEPTH_NONE ? "nodepth" :
             c->depth_format == LUX_DEPTH16 ? "depth16" : "depth32", c->width, c->height, c->band_rows,
             c->jobs.threads);
    return buf;
}

/* Run `draw` on every configuration: a clear to black first, white unlit colour, then lux_finish. */
static void run(const char *name, draw_fn draw, enum expect e)
{
    for (size_t i = 0; i < NCONFIG; i++) {
        char cn[128];
        cfg_name(&configs[i], cn, sizeof cn);
        rb_fb fb;
        lux_status st = rb_open(&fb, &configs[i]);
        if (st != LUX_OK) { rb_close(&fb); fail_msg("%s [%s]: lux_init = %s", name, cn, lux_status_string(st)); }
        lux_context *ctx = fb.ctx;
        int w = configs[i].width, h = configs[i].height;
        lux_clear_color(ctx, 0, 0, 0, 0);
        lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
        lux_color4f(ctx, 1, 1, 1, 1);
        rb_window_coords(ctx, w, h);
        draw(ctx, w, h);
        /* on a guard failure the heap may be corrupt: leak the blocks rather than free them */
        if (!rb_guards_ok(&fb, name)) fail_msg("%s [%s]: a guard byte was overwritten while drawing", name, cn);
        /* leave any begin/end the scenario left open, as an application would have to */
        st = lux_finish(ctx);
        if (st == LUX_ERR_ARGUMENT) {
            lux_get_error(ctx);
            lux_end(ctx);
            lux_get_error(ctx);
            st = lux_finish(ctx);
        }
        if (st != LUX_OK) { rb_close(&fb); fail_msg("%s [%s]: lux_finish = %s", name, cn, lux_status_string(st)); }
        if (!rb_guards_ok(&fb, name)) fail_msg("%s [%s]: a guard byte was overwritten by lux_finish", name, cn);
        size_t lit = rb_count_lit(&fb), all = (size_t)w * (size_t)h;
        rb_close(&fb);
        switch (e) {
        case NOTHING: if (lit != 0) fail_msg("%s [%s]: %zu pixels drawn, expected none", name, cn, lit); break;
        case SOMETHING: if (lit == 0) fail_msg("%s [%s]: nothing drawn, expected some pixels", name, cn); break;
        case ALL: if (lit != all) fail_msg("%s [%s]: %zu of %zu pixels drawn, expected all", name, cn, lit, all); break;
        default: break;
        }
    }
}

static void tri3f(lux_context *ctx, const float v[9])
{
    lux_begin(ctx, LUX_TRIANGLES);
    for (int i = 0; i < 3; i++) lux_vertex3f(ctx, v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    lux_end(ctx);
}

static void perspective(lux_context *ctx, int w, int h)
{
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 60.0f, (float)w / (float)h, 0.5f, 100.0f);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
}

/* ---- near plane, behind the eye ------------------------------------------------------------- */

static void draw_near_cross(lux_context *ctx, int w, int h)
{
    perspective(ctx, w, h);
    const float t[9] = {-1, -1, -3, 1, -1, -3, 0, 0.5f, 5}; /* the apex is behind the eye */
    tri3f(ctx, t);
    lux_begin(ctx, LUX_QUADS); /* a floor from behind the eye to the distance */
    lux_vertex3f(ctx, -2, -1, 10); lux_vertex3f(ctx, 2, -1, 10); lux_vertex3f(ctx, 2, -1, -50); lux_vertex3f(ctx, -2, -1, -50);
    lux_end(ctx);
}
static void test_near_plane(void **state) { (void)state; run("near plane", draw_near_cross, SOMETHING); }

static void draw_behind(lux_context *ctx, int w, int h)
{
    perspective(ctx, w, h);
    const float t[9] = {-1, -1, 3, 1, -1, 3, 0, 1, 0.25f};
    tri3f(ctx, t);
    const float u[9] = {-100, -100, 0.1f, 100, -100, 0.1f, 0, 100, 0.1f}; /* between eye and near */
    tri3f(ctx, u);
    /* w < 0 everywhere: GL's clip volume -w <= x, y, z <= w is empty */
    rb_window_coords(ctx, w, h);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex4f(ctx, 0, 0, 0, -1); lux_vertex4f(ctx, -30, 0, 0, -1); lux_vertex4f(ctx, 0, -30, 0, -1);
    lux_end(ctx);
    /* w = 0 everywhere */
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex4f(ctx, 0, 0, 0, 0); lux_vertex4f(ctx, 1, 0, 0, 0); lux_vertex4f(ctx, 0, 1, 0, 0);
    lux_end(ctx);
    /* beyond the far plane */
    perspective(ctx, w, h);
    const float f[9] = {-1000, -1000, -1000, 1000, -1000, -1000, 0, 1000, -1000};
    tri3f(ctx, f);
}
static void test_behind_eye(void **state) { (void)state; run("behind the eye", draw_behind, NOTHING); }

/* ---- huge ------------------------------------------------------------------------------------ */

static void draw_huge_float(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    const float t[9] = {-1e30f, -1e30f, 0, 1e30f, -1e30f, 0, 0, 1e30f, 0};
    tri3f(ctx, t);
    const float u[9] = {-3e38f, -3e38f, 0, 3e38f, -3e38f, 0, 0, 3e38f, 0};
    tri3f(ctx, u);
}
static void test_huge_float(void **state) { (void)state; run("huge float", draw_huge_float, ALL); }

/* The same at the sizes where float clipping starts to lose the triangle: 1e8 works, 1e10 did not
 * (found by this test: the clipped polygon's new vertices carry an absolute error of the order of
 * the input coordinates times 2^-24, far larger than the view volume). */
static float huge_s;
static void draw_huge_s(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    float s = huge_s;
    const float t[9] = {-s, -s, 0, s, -s, 0, 0, s, 0};
    tri3f(ctx, t);
}
static void test_huge_float_ladder(void **state)
{
    (void)state;
    static const float sizes[] = {1e4f, 1e6f, 1e8f, 1e10f, 1e15f, 1e20f, 1e25f};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        huge_s = sizes[i];
        char name[64];
        snprintf(name, sizeof name, "screen-covering triangle of size %g", (double)huge_s);
        run(name, draw_huge_s, ALL);
    }
}

static void draw_huge_fixed(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3x(ctx, -INT32_MAX, -INT32_MAX, 0); lux_vertex3x(ctx, INT32_MAX, -INT32_MAX, 0); lux_vertex3x(ctx, 0, INT32_MAX, 0);
    lux_vertex3x(ctx, INT32_MIN, INT32_MIN, 0); lux_vertex3x(ctx, INT32_MAX, INT32_MIN, 0); lux_vertex3x(ctx, 0, INT32_MAX, INT32_MAX);
    lux_end(ctx);
}
static void test_huge_fixed(void **state) { (void)state; run("huge fixed", draw_huge_fixed, ALL); }

static void draw_huge_perspective(lux_context *ctx, int w, int h)
{
    perspective(ctx, w, h);
    const float t[9] = {-1e30f, -1e30f, -1e30f, 1e30f, -1e30f, -1e30f, 0, 1e30f, 1e30f};
    tri3f(ctx, t);
    const float u[9] = {-1e30f, -1, -2, 1e30f, -1, -2, 0, 1, 1e30f};
    tri3f(ctx, u);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex4f(ctx, 1, 1, -2, 1e-30f); lux_vertex4f(ctx, -1, 1, -2, 1e30f); lux_vertex4f(ctx, 0, -1, -2, 1);
    lux_vertex3x(ctx, INT32_MAX, INT32_MAX, -INT32_MAX); lux_vertex3x(ctx, -INT32_MAX, INT32_MAX, -(2 << 16));
    lux_vertex3x(ctx, 0, -INT32_MAX, INT32_MAX);
    lux_end(ctx);
}
static void test_huge_perspective(void **state) { (void)state; run("huge perspective", draw_huge_perspective, ANY); }

/* Matrices whose products overflow: float to infinity, fixed to saturation. */
static void draw_overflow_matrix(lux_context *ctx, int w, int h)
{
    static const float big[16] = {3e38f, 3e38f, 3e38f, 3e38f, -3e38f, 3e38f, 3e38f, 3e38f,
                                  3e38f, -3e38f, 3e38f, 3e38f, 3e38f, 3e38f, -3e38f, 3e38f};
    static const lux_fixed bigx[16] = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX, -INT32_MAX, INT32_MAX,
                                       INT32_MAX, INT32_MAX, INT32_MAX, -INT32_MAX, INT32_MAX, INT32_MAX,
                                       INT32_MAX, INT32_MAX, -INT32_MAX, INT32_MAX};
    const float t[9] = {1, 1, 0, 20, 1, 0, 10, 20, 0};
    for (int pass = 0; pass < 6; pass++) {
        lux_push_matrix(ctx);
        switch (pass) {
        case 0: lux_scalef(ctx, 1e20f, 1e20f, 1e20f); lux_scalef(ctx, 1e20f, 1e20f, 1e20f); break;
        case 1: lux_mult_matrixf(ctx, big); lux_mult_matrixf(ctx, big); break;
        case 2: lux_mult_matrixx(ctx, bigx); lux_mult_matrixx(ctx, bigx); break;
        case 3: lux_scalex(ctx, INT32_MAX, INT32_MAX, INT32_MAX); lux_translatex(ctx, INT32_MAX, -INT32_MAX, INT32_MAX); break;
        case 4: lux_rotatef(ctx, 1e30f, 1, 1, 1); lux_rotatex(ctx, INT32_MAX, INT32_MAX, INT32_MIN, 1); break;
        default:
            lux_matrix_mode(ctx, LUX_PROJECTION);
            lux_mult_matrixf(ctx, big);
            lux_frustumf(ctx, -1e-30f, 1e-30f, -1e-30f, 1e-30f, 1e-30f, 1e30f);
            lux_matrix_mode(ctx, LUX_MODELVIEW);
            break;
        }
        lux_enable(ctx, LUX_LIGHTING);
        lux_enable(ctx, LUX_LIGHT0);
        lux_enable(ctx, pass & 1 ? LUX_NORMALIZE : LUX_RESCALE_NORMAL);
        lux_normal3f(ctx, 0, 0, 1);
        tri3f(ctx, t);
        lux_begin(ctx, LUX_TRIANGLE_FAN);
        lux_vertex3x(ctx, INT32_MAX, 0, 0); lux_vertex3x(ctx, 0, INT32_MAX, 0); lux_vertex3x(ctx, 0, 0, INT32_MAX);
        lux_vertex3x(ctx, -INT32_MAX, 0, 0);
        lux_end(ctx);
        lux_disable(ctx, LUX_LIGHTING);
        lux_pop_matrix(ctx);
        rb_window_coords(ctx, w, h);
        lux_get_error(ctx);
    }
}
static void test_overflow_matrix(void **state) { (void)state; run("overflowing matrices", draw_overflow_matrix, ANY); }

/* ---- tiny ------------------------------------------------------------------------------------ */

static uint32_t rng_state = 12345;
static uint32_t rng(void)
{
    rng_state ^= rng_state << 13; rng_state ^= rng_state >> 17; rng_state ^= rng_state << 5;
    return rng_state;
}
static float rngf(float lo, float hi) { return lo + (hi - lo) * (float)(rng() & 0xffffff) / (float)0x1000000; }

/* A sub-pixel triangle (all sides < 1 pixel) covers at most one pixel centre. */
static void draw_tiny(lux_context *ctx, int w, int h)
{
    rng_state = 12345;
    lux_begin(ctx, LUX_TRIANGLES);
    for (int i = 0; i < 50; i++) {
        float x = rngf(0, (float)w), y = rngf(0, (float)h), s = rngf(1e-6f, 0.4f);
        lux_vertex2f(ctx, x, y); lux_vertex2f(ctx, x + s, y); lux_vertex2f(ctx, x, y + s);
    }
    lux_end(ctx);
}
static void test_tiny(void **state)
{
    (void)state;
    run("tiny triangles", draw_tiny, ANY);
    /* and at most 50 pixels: checked on one configuration by hand */
    rb_fb fb;
    assert_int_equal(rb_open(&fb, &configs[0]), LUX_OK);
    lux_clear(fb.ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_color4f(fb.ctx, 1, 1, 1, 1);
    rb_window_coords(fb.ctx, W, H);
    draw_tiny(fb.ctx, W, H);
    lux_finish(fb.ctx);
    size_t lit = rb_count_lit(&fb);
    assert_true(rb_guards_ok(&fb, "tiny"));
    rb_close(&fb);
    assert_in_range(lit, 0, 50);
}

/* Around a pixel centre: exactly that pixel; away from every centre: nothing. */
static void draw_tiny_centre(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 5.3f, 5.3f); lux_vertex2f(ctx, 5.8f, 5.4f); lux_vertex2f(ctx, 5.4f, 5.8f);
    lux_end(ctx);
}
static void draw_tiny_between(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 5.55f, 5.55f); lux_vertex2f(ctx, 5.95f, 5.6f); lux_vertex2f(ctx, 5.6f, 5.95f);
    lux_vertex2f(ctx, 7.01f, 7.01f); lux_vertex2f(ctx, 7.02f, 7.01f); lux_vertex2f(ctx, 7.01f, 7.02f);
    lux_end(ctx);
}
static void test_tiny_exact(void **state)
{
    (void)state;
    run("sub-pixel away from centres", draw_tiny_between, NOTHING);
    for (size_t i = 0; i < NCONFIG; i++) {
        rb_fb fb;
        assert_int_equal(rb_open(&fb, &configs[i]), LUX_OK);
        lux_clear(fb.ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
        lux_color4f(fb.ctx, 1, 1, 1, 1);
        rb_window_coords(fb.ctx, configs[i].width, configs[i].height);
        draw_tiny_centre(fb.ctx, configs[i].width, configs[i].height);
        lux_finish(fb.ctx);
        size_t lit = rb_count_lit(&fb);
        int ok = rb_guards_ok(&fb, "tiny centre");
        rb_close(&fb);
        assert_true(ok);
        if (lit != 1) fail_msg("sub-pixel triangle around a centre [config %zu]: %zu pixels, expected 1", i, lit);
    }
}

/* ---- degenerate ------------------------------------------------------------------------------ */

static void draw_degenerate(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 1, 1); lux_vertex2f(ctx, 10, 10.5f); lux_vertex2f(ctx, 19, 20);   /* collinear */
    lux_vertex2f(ctx, 3, 4); lux_vertex2f(ctx, 3, 4); lux_vertex2f(ctx, 20, 9);      /* repeated */
    lux_vertex2f(ctx, 7, 7); lux_vertex2f(ctx, 7, 7); lux_vertex2f(ctx, 7, 7);       /* a point */
    lux_vertex2f(ctx, 0, 5); lux_vertex2f(ctx, 30, 5); lux_vertex2f(ctx, 15, 5);     /* horizontal */
    lux_vertex2f(ctx, 4, 0); lux_vertex2f(ctx, 4, 20); lux_vertex2f(ctx, 4, 9);      /* vertical */
    lux_vertex2f(ctx, 1, 1); lux_vertex2f(ctx, 1.000001f, 1.000001f); lux_vertex2f(ctx, 30, 30.00001f);
    lux_end(ctx);
    lux_begin(ctx, LUX_TRIANGLE_STRIP);
    for (int i = 0; i < 10; i++) lux_vertex2f(ctx, (float)i, (float)i);
    lux_end(ctx);
    lux_begin(ctx, LUX_QUADS);
    for (int i = 0; i < 4; i++) lux_vertex2f(ctx, 9, 9);
    lux_vertex2f(ctx, 1, 1.25f); lux_vertex2f(ctx, 5, 5.25f); lux_vertex2f(ctx, 9, 9.25f); lux_vertex2f(ctx, 13, 13.25f);
    lux_end(ctx);
    lux_begin(ctx, LUX_POLYGON);
    for (int i = 0; i < 12; i++) lux_vertex2f(ctx, 2.0f + (float)i, 3.0f + 0.5f * (float)i);
    lux_end(ctx);
    lux_begin(ctx, LUX_QUAD_STRIP);
    for (int i = 0; i < 8; i++) lux_vertex2f(ctx, 6, (float)i);
    lux_end(ctx);
    /* fewer vertices than one primitive: discarded */
    lux_begin(ctx, LUX_TRIANGLES); lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 30, 0); lux_end(ctx);
    lux_begin(ctx, LUX_QUADS); lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 30, 0); lux_vertex2f(ctx, 30, 20); lux_end(ctx);
    lux_begin(ctx, LUX_POLYGON); lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 30, 20); lux_end(ctx);
    lux_begin(ctx, LUX_TRIANGLE_FAN); lux_end(ctx);
    /* zero-sized viewport */
    lux_viewport(ctx, 0, 0, 0, 0);
    lux_begin(ctx, LUX_TRIANGLES); lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 30, 0); lux_vertex2f(ctx, 0, 20); lux_end(ctx);
    lux_viewport(ctx, 3, 3, 0, 10);
    lux_begin(ctx, LUX_TRIANGLES); lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 30, 0); lux_vertex2f(ctx, 0, 20); lux_end(ctx);
}
static void test_degenerate(void **state) { (void)state; run("degenerate", draw_degenerate, NOTHING); }

/* Collinear vertices whose line runs exactly through pixel centres (the diagonal x = y): zero area in
 * object space, so GL draws nothing. The fixed pipeline's window coordinates are rounded
 * independently per vertex (1/256 pixel) and can make a sliver of non-zero area whose inside holds
 * the centres on the line: found by this test, reported (kept failing until fixed). */
static void draw_collinear_centres(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 1, 1); lux_vertex2f(ctx, 10, 10); lux_vertex2f(ctx, 20, 20);
    lux_vertex2f(ctx, 20, 20); lux_vertex2f(ctx, 10, 10); lux_vertex2f(ctx, 1, 1);
    lux_end(ctx);
    lux_begin(ctx, LUX_QUADS);
    lux_vertex2f(ctx, 1, 1); lux_vertex2f(ctx, 5, 5); lux_vertex2f(ctx, 9, 9); lux_vertex2f(ctx, 13, 13);
    lux_end(ctx);
}
static void test_degenerate_collinear_centres(void **state)
{
    (void)state;
    run("collinear through pixel centres", draw_collinear_centres, NOTHING);
}

/* Viewports partly or wholly outside the framebuffer, and larger than LUX_MAX_SIZE. */
static void draw_viewports(lux_context *ctx, int w, int h)
{
    static const int vps[][4] = {
        {5000, 5000, 8192, 8192}, {-8192, -8192, 8192, 8192}, {-100000, -100000, 1000000, 1000000},
        {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX}, {INT32_MIN, INT32_MIN, 1, 1}, {-10, -10, 20, 20},
        {20, 10, 8192, 3}, {-3, 0, 4, 8192},
        /* wholly below the frame: window rows past the last tile of the threaded mode */
        {0, -200, 40, 100}, {0, -1000, 8192, 500}, {-5, -300, 20, 250},
    };
    for (size_t i = 0; i < sizeof vps / sizeof vps[0]; i++) {
        lux_viewport(ctx, vps[i][0], vps[i][1], vps[i][2], vps[i][3]);
        lux_begin(ctx, LUX_QUADS);
        lux_vertex2f(ctx, -1e9f, -1e9f); lux_vertex2f(ctx, 1e9f, -1e9f); lux_vertex2f(ctx, 1e9f, 1e9f); lux_vertex2f(ctx, -1e9f, 1e9f);
        lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, (float)w, 0); lux_vertex2f(ctx, (float)w, (float)h); lux_vertex2f(ctx, 0, (float)h);
        lux_end(ctx);
        lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT); /* the clear is not clipped by the viewport */
    }
    lux_viewport(ctx, 0, 0, w, h);
}
static void test_viewports(void **state) { (void)state; run("viewports outside the frame", draw_viewports, NOTHING); }

/* A triangle wholly below the frame (its viewport is) after triangles that are on it: the tiled mode
 * must not count its rows past the last tile (found by test_random_prims under AddressSanitizer:
 * lux_finish's binning wrote past desc.work). */
static void draw_below_frame(lux_context *ctx, int w, int h)
{
    lux_begin(ctx, LUX_QUADS);
    lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, (float)w, 0); lux_vertex2f(ctx, (float)w, (float)h); lux_vertex2f(ctx, 0, (float)h);
    lux_end(ctx);
    for (int k = 1; k <= 3; k++) {
        lux_viewport(ctx, 0, -100 - 150 * k, w, h);
        lux_begin(ctx, LUX_TRIANGLES);
        lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, (float)w, 0); lux_vertex2f(ctx, 0, (float)h);
        lux_end(ctx);
        lux_viewport(ctx, 0, 0, w, h);
        lux_begin(ctx, LUX_QUADS);
        lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, (float)w, 0); lux_vertex2f(ctx, (float)w, (float)h); lux_vertex2f(ctx, 0, (float)h);
        lux_end(ctx);
    }
}
static void test_below_frame(void **state) { (void)state; run("a triangle below the frame", draw_below_frame, ALL); }

/* ---- NaN and infinity ------------------------------------------------------------------------ */

static const float specials[] = {NAN, -NAN, INFINITY, -INFINITY, 0.0f, -0.0f, 1e-45f, 1e30f, -1e30f, 3.4e38f, 5.0f, 1.0f};
#define NSPECIAL (sizeof specials / sizeof specials[0])

static void draw_nan_coords(lux_context *ctx, int w, int h)
{
    for (int persp = 0; persp < 2; persp++) {
        if (persp) perspective(ctx, w, h);
        for (size_t s = 0; s < NSPECIAL; s++) {
            float v = specials[s];
            lux_begin(ctx, LUX_TRIANGLES);
            for (int comp = 0; comp < 4; comp++) {
                float p[4] = {2, 2, persp ? -3.0f : 0.0f, 1};
                p[comp] = v;
                lux_vertex4f(ctx, p[0], p[1], p[2], p[3]);
                lux_vertex4f(ctx, 20, 3, persp ? -3.0f : 0.0f, 1);
                lux_vertex4f(ctx, 5, 15, persp ? -3.0f : 0.0f, 1);
            }
            for (int k = 0; k < 3; k++) lux_vertex4f(ctx, v, v, v, v);
            lux_end(ctx);
        }
    }
}
static void test_nan_coords(void **state) { (void)state; run("NaN and infinite coordinates", draw_nan_coords, ANY); }

/* NaN coordinates (float API) on a float context: the triangle is dropped. */
static void draw_nan_only(lux_context *ctx, int w, int h)
{
    (void)w; (void)h;
    static const float bad[] = {NAN, INFINITY, -INFINITY};
    for (size_t s = 0; s < 3; s++) {
        lux_begin(ctx, LUX_TRIANGLES);
        lux_vertex3f(ctx, bad[s], 2, 0); lux_vertex3f(ctx, 20, 3, 0); lux_vertex3f(ctx, 5, 15, 0);
        lux_vertex3f(ctx, 2, bad[s], 0); lux_vertex3f(ctx, 20, 3, 0); lux_vertex3f(ctx, 5, 15, 0);
        lux_vertex4f(ctx, 2, 2, 0, bad[s]); lux_vertex3f(ctx, 20, 3, 0); lux_vertex3f(ctx, 5, 15, 0);
        lux_end(ctx);
    }
}
static void test_nan_dropped_float(void **state)
{
    (void)state;
    for (size_t i = 0; i < NCONFIG; i++) {
        if (configs[i].numeric != LUX_FLOAT) continue;
        rb_fb fb;
        assert_int_equal(rb_open(&fb, &configs[i]), LUX_OK);
        lux_clear(fb.ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
        lux_color4f(fb.ctx, 1, 1, 1, 1);
        rb_window_coords(fb.ctx, configs[i].width, configs[i].height);
        draw_nan_only(fb.ctx, configs[i].width, configs[i].height);
        lux_finish(fb.ctx);
        size_t lit = rb_count_lit(&fb);
        int ok = rb_guards_ok(&fb, "nan dropped");
        rb_close(&fb);
        assert_true(ok);
        if (lit != 0) fail_msg("NaN/inf vertex on a float context [config %zu]: %zu pixels drawn, expected none", i, lit);
    }
}

/* NaN and infinite normals and colours on geometry that is fine: it still covers the pixels it covers
 * (colours are whatever the clamp makes of them, but depth is written: a second pass with
 * LUX_EQUAL... is not needed: coverage is tested by ALL with a valid colour drawn under LUX_LEQUAL
 * afterwards). */
static void draw_nan_attribs(lux_context *ctx, int w, int h)
{
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_LIGHT1);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, 1);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    const float pos[4] = {3, 4, 5, 1};
    lux_lightfv(ctx, LUX_LIGHT1, LUX_POSITION, pos);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, 45);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 128);
    for (int mode = 0; mode < 4; mode++) {
        if (mode == 1) lux_enable(ctx, LUX_NORMALIZE);
        if (mode == 2) { lux_disable(ctx, LUX_NORMALIZE); lux_enable(ctx, LUX_RESCALE_NORMAL); }
        if (mode == 3) { lux_enable(ctx, LUX_PHONG_SPECULAR); lux_shade_model(ctx, LUX_FLAT); }
        for (size_t s = 0; s < NSPECIAL; s++) {
            float v = specials[s];
            lux_begin(ctx, LUX_TRIANGLE_STRIP);
            lux_normal3f(ctx, v, 0, 1); lux_color4f(ctx, v, 1, 0.5f, v);
            lux_vertex2f(ctx, 0, 0);
            lux_normal3f(ctx, 0, v, v); lux_color4f(ctx, 1, v, v, 1);
            lux_vertex2f(ctx, (float)w, 0);
            lux_normal3f(ctx, v, v, v); lux_color4f(ctx, v, v, v, v);
            lux_vertex2f(ctx, 0, (float)h);
            lux_vertex2f(ctx, (float)w, (float)h);
            lux_end(ctx);
        }
    }
    lux_disable(ctx, LUX_LIGHTING);
    lux_shade_model(ctx, LUX_SMOOTH);
    lux_color4f(ctx, 1, 1, 1, 1);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_depth_func(ctx, LUX_LEQUAL);
    lux_begin(ctx, LUX_QUADS);
    lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, (float)w, 0); lux_vertex2f(ctx, (float)w, (float)h); lux_vertex2f(ctx, 0, (float)h);
    lux_end(ctx);
}
static void test_nan_attribs(void **state) { (void)state; run("NaN normals and colours", draw_nan_attribs, ALL); }

/* Extreme (finite) light and material parameters: the sum is clamped, nothing overflows into a crash. */
static void draw_extreme_lights(lux_context *ctx, int w, int h)
{
    static const float vals[] = {1e30f, -1e30f, 3e38f, 32767.0f, -32767.0f, 1e-30f, 0.0f};
    lux_enable(ctx, LUX_LIGHTING);
    for (int i = 0; i < LUX_MAX_LIGHTS; i++) lux_enable(ctx, LUX_LIGHT0 + (lux_enum)i);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1);
    for (size_t s = 0; s < sizeof vals / sizeof vals[0]; s++) {
        float v = vals[s], c4[4] = {v, v, -v, v}, p4[4] = {v, -v, v, (s & 1) ? 1.0f : 0.0f};
        for (int i = 0; i < LUX_MAX_LIGHTS; i++) {
            lux_enum L = LUX_LIGHT0 + (lux_enum)i;
            lux_lightfv(ctx, L, LUX_AMBIENT, c4);
            lux_lightfv(ctx, L, LUX_DIFFUSE, c4);
            lux_lightfv(ctx, L, LUX_SPECULAR, c4);
            lux_lightfv(ctx, L, LUX_POSITION, p4);
            lux_lightfv(ctx, L, LUX_SPOT_DIRECTION, c4);
            lux_lightf(ctx, L, LUX_SPOT_EXPONENT, (float)(s * 20));
            lux_lightf(ctx, L, LUX_SPOT_CUTOFF, i & 1 ? 180.0f : (float)(i * 11));
            lux_lightf(ctx, L, LUX_CONSTANT_ATTENUATION, fabsf(v));
            lux_lightf(ctx, L, LUX_LINEAR_ATTENUATION, i & 2 ? fabsf(v) : 0.0f);
            lux_lightf(ctx, L, LUX_QUADRATIC_ATTENUATION, i & 4 ? fabsf(v) : 0.0f);
        }
        lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, c4);
        lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, c4);
        lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE, c4);
        lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, c4);
        lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, (float)(s * 21));
        lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, (float)(s & 1));
        if (s == 3) lux_enable(ctx, LUX_PHONG_SPECULAR);
        lux_get_error(ctx);
        lux_begin(ctx, LUX_TRIANGLES);
        lux_normal3f(ctx, v, v, 1); lux_vertex3f(ctx, 0, 0, 0.5f);
        lux_normal3f(ctx, 0, 0, v); lux_vertex3f(ctx, (float)w, 0, -0.5f);
        lux_normal3f(ctx, -v, 1, 0); lux_vertex3f(ctx, 0, (float)h, 0);
        lux_end(ctx);
        float lp[4] = {1e30f, 1e30f, 1e30f, 1}, n3[3] = {1e30f, 0, 0}, fr[4], bk[4];
        lux_lit_colorf(ctx, lp, n3, fr, bk);
        lux_fixed lpx[4] = {INT32_MAX, INT32_MIN, INT32_MAX, 1}, nx[3] = {INT32_MIN, INT32_MAX, 0}, frx[4], bkx[4];
        lux_lit_colorx(ctx, lpx, nx, frx, bkx);
    }
}
static void test_extreme_lights(void **state) { (void)state; run("extreme light parameters", draw_extreme_lights, ANY); }

/* Every primitive type with coordinates, normals and colours drawn from a set of extreme values. */
static float pick(void)
{
    static const float vals[] = {0, 0.5f, -0.5f, 1, -1, 16, -16, 31.9f, 1e-30f, -1e-30f, 1e30f, -1e30f,
                                 3e38f, -3e38f, 32767.9f, -32767.9f, 65536.0f, NAN, INFINITY, -INFINITY};
    uint32_t r = rng();
    if (r & 1) return rngf(-40.0f, 40.0f);
    return vals[(r >> 1) % (sizeof vals / sizeof vals[0])];
}
static lux_fixed pickx(void)
{
    static const lux_fixed vals[] = {0, 1, -1, 0x8000, LUX_FIXED_ONE, -LUX_FIXED_ONE, 16 << 16, INT32_MAX,
                                     INT32_MIN, -INT32_MAX, 0x7fff0000, (lux_fixed)0x80010000};
    uint32_t r = rng();
    if (r & 1) return (lux_fixed)((int32_t)(rng() % (80u << 16)) - (40 << 16));
    return vals[(r >> 1) % (sizeof vals / sizeof vals[0])];
}

static void draw_random_prims(lux_context *ctx, int w, int h)
{
    static const lux_enum prims[] = {LUX_TRIANGLES, LUX_TRIANGLE_STRIP, LUX_TRIANGLE_FAN, LUX_QUADS, LUX_QUAD_STRIP, LUX_POLYGON};
    rng_state = 987654321u;
    lux_enable(ctx, LUX_DEPTH_TEST);
    for (int round = 0; round < 24; round++) {
        if (round % 3 == 1) perspective(ctx, w, h);
        else rb_window_coords(ctx, w, h);
        if (round & 4) lux_enable(ctx, LUX_LIGHTING); else lux_disable(ctx, LUX_LIGHTING);
        lux_enable(ctx, LUX_LIGHT0);
        if (round & 8) { lux_enable(ctx, LUX_CULL_FACE); lux_cull_face(ctx, round & 16 ? LUX_FRONT : LUX_BACK); }
        else lux_disable(ctx, LUX_CULL_FACE);
        lux_shade_model(ctx, round & 2 ? LUX_FLAT : LUX_SMOOTH);
        if (round & 1) lux_enable(ctx, LUX_DITHER); else lux_disable(ctx, LUX_DITHER);
        lux_depth_func(ctx, LUX_NEVER + (lux_enum)(round % 8));
        lux_begin(ctx, prims[round % 6]);
        for (int i = 0; i < 60; i++) {
            if (rng() & 1) lux_normal3f(ctx, pick(), pick(), pick());
            else lux_normal3x(ctx, pickx(), pickx(), pickx());
            if (rng() & 1) lux_color4f(ctx, pick(), pick(), pick(), pick());
            else lux_color4x(ctx, pickx(), pickx(), pickx(), pickx());
            switch (rng() % 4) {
            case 0: lux_vertex2f(ctx, pick(), pick()); break;
            case 1: lux_vertex3f(ctx, pick(), pick(), pick()); break;
            case 2: lux_vertex4f(ctx, pick(), pick(), pick(), pick()); break;
            default: lux_vertex4x(ctx, pickx(), pickx(), pickx(), rng() & 1 ? LUX_FIXED_ONE : pickx()); break;
            }
        }
        lux_end(ctx);
    }
}
static void test_random_prims(void **state) { (void)state; run("random extreme primitives", draw_random_prims, ANY); }

/* The same through the client arrays, float and fixed, with draw_arrays and draw_elements. */
static void draw_random_arrays(lux_context *ctx, int w, int h)
{
    static const lux_enum prims[] = {LUX_TRIANGLES, LUX_TRIANGLE_STRIP, LUX_TRIANGLE_FAN, LUX_QUADS, LUX_QUAD_STRIP, LUX_POLYGON};
    enum { N = 64 };
    float vf[N * 4], nf[N * 3], cf[N * 4];
    lux_fixed vx[N * 4], nx[N * 3], cx[N * 4];
    uint8_t cb[N * 4], ib[N];
    uint16_t is[N];
    uint32_t ii[N];
    rng_state = 4242;
    for (int i = 0; i < N * 4; i++) { vf[i] = pick(); vx[i] = pickx(); cf[i] = pick(); cx[i] = pickx(); cb[i] = (uint8_t)rng(); }
    for (int i = 0; i < N * 3; i++) { nf[i] = pick(); nx[i] = pickx(); }
    for (int i = 0; i < N; i++) { ib[i] = (uint8_t)(rng() % N); is[i] = (uint16_t)(rng() % N); ii[i] = rng() % N; }
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
    for (int round = 0; round < 36; round++) {
        if (round % 2) perspective(ctx, w, h); else rb_window_coords(ctx, w, h);
        int size = 2 + round % 3;
        if (round & 1) {
            lux_vertex_pointer(ctx, size, LUX_FLOAT_TYPE, 16, vf);
            lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, nf);
        } else {
            lux_vertex_pointer(ctx, size, LUX_FIXED_TYPE, 16, vx);
            lux_normal_pointer(ctx, LUX_FIXED_TYPE, 0, nx);
        }
        switch (round % 3) {
        case 0: lux_color_pointer(ctx, 4, LUX_FLOAT_TYPE, 0, cf); break;
        case 1: lux_color_pointer(ctx, 4, LUX_FIXED_TYPE, 0, cx); break;
        default: lux_color_pointer(ctx, 3, LUX_UNSIGNED_BYTE, 4, cb); break;
        }
        lux_enum mode = prims[round % 6];
        switch ((round / 6) % 5) {
        case 0: lux_draw_arrays(ctx, mode, 0, N); break;
        case 1: lux_draw_elements(ctx, mode, N, LUX_UNSIGNED_BYTE, ib); break;
        case 2: lux_draw_elements(ctx, mode, N, LUX_UNSIGNED_SHORT, is); break;
        case 3: lux_draw_elements(ctx, mode, N, LUX_UNSIGNED_INT, ii); break;
        default: { /* a range the indices leave: those triangles left out, nothing read past it */
            unsigned lo = rng() % N, hi = lo + rng() % (N - lo);
            static const lux_enum types[3] = {LUX_UNSIGNED_BYTE, LUX_UNSIGNED_SHORT, LUX_UNSIGNED_INT};
            const void *lists[3] = {ib, is, ii};
            lux_draw_range_elements(ctx, mode, lo, hi, N, types[round % 3], lists[round % 3]);
            break;
        }
        }
        if (lux_get_error(ctx) != LUX_NO_ERROR) fail_msg("random arrays: round %d raised an error", round);
    }
    lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_disable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_disable_client_state(ctx, LUX_COLOR_ARRAY);
}
static void test_random_arrays(void **state) { (void)state; run("random extreme arrays", draw_random_arrays, ANY); }

/* Many triangles: a long strip and a fan, each vertex on the screen, in every mode. */
static void draw_many(lux_context *ctx, int w, int h)
{
    lux_begin(ctx, LUX_TRIANGLE_STRIP);
    for (int i = 0; i < 20000; i++) lux_vertex2f(ctx, (float)(i % (w + 1)), (float)((i * 7) % (h + 1)));
    lux_end(ctx);
}
static void test_many(void **state) { (void)state; run("many triangles", draw_many, SOMETHING); }

#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
int main(void)
{
    const struct CMUnitTest tests[] = {
        T(test_near_plane), T(test_behind_eye), T(test_huge_float), T(test_huge_float_ladder), T(test_huge_fixed),
        T(test_huge_perspective), T(test_overflow_matrix), T(test_tiny), T(test_tiny_exact),
        T(test_degenerate), T(test_degenerate_collinear_centres), T(test_viewports), T(test_below_frame), T(test_nan_coords), T(test_nan_dropped_float),
        T(test_nan_attribs), T(test_extreme_lights), T(test_random_prims), T(test_random_arrays),
        T(test_many),
    };
    return cmocka_run_group_tests_name("robust geometry", tests, NULL, NULL);
}
