/* API misuse (issue 9): a NULL or uninitialised context given to every entry point, NULL pointers,
 * zero and huge sizes to lux_init (each status code), bad enums, begin/end misuse, calls inside
 * begin/end, matrix stack overflow and underflow, NaN arguments (LUX_INVALID_VALUE, state unchanged),
 * and overflow of the work memory (LUX_ERR_WORK). Float and fixed contexts. */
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

#include "rb.h"

#define TEST_SECONDS 30


static lux_numeric numeric = LUX_FLOAT;

static int setup_float(void **state) { (void)state; numeric = LUX_FLOAT; rb_watchdog("test_api", TEST_SECONDS); return 0; }
static int setup_fixed(void **state) { (void)state; numeric = LUX_FIXED; rb_watchdog("test_api", TEST_SECONDS); return 0; }
static int teardown(void **state) { (void)state; rb_watchdog("test_api", 0); return 0; }

static rb_fb fb;

static lux_context *open_ctx(int band_rows, size_t work_triangles)
{
    rb_config c;
    memset(&c, 0, sizeof c);
    c.numeric = numeric;
    c.width = 16;
    c.height = 12;
    c.band_rows = band_rows;
    c.work_triangles = work_triangles;
    lux_status st = rb_open(&fb, &c);
    if (st != LUX_OK) fail_msg("lux_init: %s", lux_status_string(st));
    return fb.ctx;
}

static void close_ctx(void)
{
    int ok = rb_guards_ok(&fb, "test_api");
    rb_close(&fb);
    assert_true(ok);
}

#define EXPECT_ERR(ctx, e) do { lux_enum got_ = lux_get_error(ctx); \
    if (got_ != (lux_enum)(e)) fail_msg("line %d: error 0x%04x (%s), expected 0x%04x (%s)", __LINE__, got_, \
        lux_error_string(got_), (unsigned)(e), lux_error_string(e)); } while (0)

/* ---- every entry point with a NULL and with an uninitialised context ---------------------- */

static void call_everything(lux_context *ctx)
{
    float f16[16] = {0}, f4[4] = {0}, f3[3] = {0};
    lux_fixed x16[16] = {0}, x4[4] = {0}, x3[3] = {0};
    uint16_t idx[3] = {0, 1, 2};
    assert_int_equal(lux_get_desc(ctx) == NULL, 1);
    assert_string_equal(lux_numeric_name(ctx), "none");
    assert_int_equal(lux_finish(ctx), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_get_error(ctx), LUX_INVALID_OPERATION);
    lux_viewport(ctx, 0, 0, 1, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    lux_clear_colorx(ctx, 0, 0, 0, 0);
    lux_clear_depthx(ctx, 0);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_push_matrix(ctx);
    lux_pop_matrix(ctx);
    lux_load_matrixx(ctx, x16);
    lux_mult_matrixx(ctx, x16);
    lux_translatex(ctx, 0, 0, 0);
    lux_rotatex(ctx, 0, 0, 0, 1);
    lux_scalex(ctx, 1, 1, 1);
    lux_frustumx(ctx, -1, 1, -1, 1, 1, 2);
    lux_orthox(ctx, -1, 1, -1, 1, 1, 2);
    lux_perspectivex(ctx, 1, 1, 1, 2);
    lux_look_atx(ctx, 0, 0, 0, 0, 0, -1, 0, 1, 0);
    lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, x16);
    lux_enable(ctx, LUX_LIGHTING);
    lux_disable(ctx, LUX_LIGHTING);
    assert_int_equal(lux_is_enabled(ctx, LUX_LIGHTING), 0);
    lux_shade_model(ctx, LUX_FLAT);
    lux_front_face(ctx, LUX_CW);
    lux_cull_face(ctx, LUX_FRONT);
    lux_depth_func(ctx, LUX_LESS);
    lux_depth_mask(ctx, 0);
    lux_lightx(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, 0);
    lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, x4);
    lux_light_modelx(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 0);
    lux_light_modelxv(ctx, LUX_LIGHT_MODEL_AMBIENT, x4);
    lux_materialx(ctx, LUX_FRONT, LUX_SHININESS, 0);
    lux_materialxv(ctx, LUX_FRONT, LUX_DIFFUSE, x4);
    lux_color_material(ctx, LUX_FRONT, LUX_DIFFUSE);
    lux_get_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, x4);
    lux_get_materialxv(ctx, LUX_FRONT, LUX_DIFFUSE, x4);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_normal3x(ctx, 0, 0, 1);
    lux_color4x(ctx, 0, 0, 0, 0);
    lux_color4ub(ctx, 0, 0, 0, 0);
    lux_vertex3x(ctx, 0, 0, 0);
    lux_vertex4x(ctx, 0, 0, 0, 1);
    lux_end(ctx);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, f16);
    lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, f16);
    lux_color_pointer(ctx, 4, LUX_FLOAT_TYPE, 0, f16);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3);
    lux_draw_elements(ctx, LUX_TRIANGLES, 3, LUX_UNSIGNED_SHORT, idx);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 2, 3, LUX_UNSIGNED_SHORT, idx);
    {
        const int counts[1] = {3};
        const void *lists[1] = {idx};
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_SHORT, lists, 1);
    }
    lux_lit_colorx(ctx, x4, x3, x4, x4);
    lux_clear_color(ctx, 0, 0, 0, 0);
    lux_clear_depth(ctx, 0);
    lux_load_matrixf(ctx, f16);
    lux_mult_matrixf(ctx, f16);
    lux_translatef(ctx, 0, 0, 0);
    lux_rotatef(ctx, 0, 0, 0, 1);
    lux_scalef(ctx, 1, 1, 1);
    lux_frustumf(ctx, -1, 1, -1, 1, 1, 2);
    lux_orthof(ctx, -1, 1, -1, 1, 1, 2);
    lux_perspectivef(ctx, 45, 1, 1, 2);
    lux_look_atf(ctx, 0, 0, 0, 0, 0, -1, 0, 1, 0);
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, f16);
    lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, 0);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, f4);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 0);
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, f4);
    lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 0);
    lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, f4);
    lux_get_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, f4);
    lux_get_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, f4);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_normal3f(ctx, 0, 0, 1);
    lux_normal3fv(ctx, f3);
    lux_normal3fv(ctx, NULL);
    lux_color3f(ctx, 0, 0, 0);
    lux_color4f(ctx, 0, 0, 0, 0);
    lux_color3fv(ctx, f3);
    lux_color4fv(ctx, f4);
    lux_color3fv(ctx, NULL);
    lux_color4fv(ctx, NULL);
    lux_vertex2f(ctx, 0, 0);
    lux_vertex3f(ctx, 0, 0, 0);
    lux_vertex4f(ctx, 0, 0, 0, 1);
    lux_vertex3fv(ctx, f3);
    lux_vertex4fv(ctx, f4);
    lux_vertex3fv(ctx, NULL);
    lux_vertex4fv(ctx, NULL);
    lux_end(ctx);
    lux_lit_colorf(ctx, f4, f3, f4, f4);
    (void)x3;
}

static void test_null_context(void **state)
{
    (void)state;
    call_everything(NULL);
}

static void test_uninitialised_context(void **state)
{
    (void)state;
    /* zeroed and garbage storage never given to lux_init, and storage whose lux_init failed */
    static const unsigned char fills[] = {0x00, 0xFF, 0x5A, 0x21};
    for (size_t i = 0; i < sizeof fills; i++) {
        union { uint64_t align; unsigned char b[LUX_CONTEXT_SIZE_MAX]; } *mem = malloc(sizeof *mem);
        assert_non_null(mem);
        memset(mem->b, fills[i], sizeof mem->b);
        call_everything((lux_context *)mem->b);
        lux_context *ctx = (lux_context *)&mem->b[0];
        lux_desc bad;
        memset(&bad, 0, sizeof bad); /* width 0 */
        assert_int_equal(lux_init(&ctx, mem->b, sizeof mem->b, &bad), LUX_ERR_ARGUMENT);
        assert_null(ctx);
        call_everything((lux_context *)mem->b);
        free(mem);
    }
}

/* ---- lux_init's status codes ------------------------------------------------------------- */

static void test_init_status(void **state)
{
    (void)state;
    static union { uint64_t align; unsigned char b[LUX_CONTEXT_SIZE_MAX + 16]; } mem;
    static uint32_t color[64 * 64], depth[64 * 64], work[4096];
    lux_context *ctx = (lux_context *)(void *)&mem; /* not NULL: lux_init must set it to NULL */
    lux_desc d, good;
    memset(&good, 0, sizeof good);
    good.width = 64; good.height = 64; good.color = color; good.depth = depth;
    good.numeric = numeric;

    assert_true(lux_context_size() <= LUX_CONTEXT_SIZE_MAX);
    assert_int_equal(lux_init(NULL, mem.b, sizeof mem.b, &good), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, NULL), LUX_ERR_ARGUMENT);
    assert_null(ctx);
#define BAD(field_expr, status) do { d = good; field_expr; ctx = (lux_context *)(void *)&mem; \
        lux_status s_ = lux_init(&ctx, mem.b, sizeof mem.b, &d); \
        if (s_ != (status)) fail_msg("line %d: lux_init(%s) = %d (%s), expected %d", __LINE__, #field_expr, s_, \
                                     lux_status_string(s_), status); \
        assert_null(ctx); } while (0)
    /* storage */
    ctx = (lux_context *)(void *)&mem;
    assert_int_equal(lux_init(&ctx, NULL, sizeof mem.b, &good), LUX_ERR_STORAGE); assert_null(ctx);
    assert_int_equal(lux_init(&ctx, mem.b, 0, &good), LUX_ERR_STORAGE);
    assert_int_equal(lux_init(&ctx, mem.b, lux_context_size() - 1, &good), LUX_ERR_STORAGE);
    assert_int_equal(lux_init(&ctx, mem.b + 1, sizeof mem.b - 1, &good), LUX_ERR_STORAGE);
    assert_int_equal(lux_init(&ctx, mem.b + 4, sizeof mem.b - 4, &good), LUX_ERR_STORAGE);
    assert_int_equal(lux_init(&ctx, mem.b, SIZE_MAX, &good), LUX_OK); /* a huge size is only an upper bound */
    assert_int_equal(lux_init(&ctx, mem.b, lux_context_size(), &good), LUX_OK);
    /* sizes */
    BAD(d.width = 0, LUX_ERR_ARGUMENT);
    BAD(d.height = 0, LUX_ERR_ARGUMENT);
    BAD(d.width = -1, LUX_ERR_ARGUMENT);
    BAD(d.height = INT32_MIN, LUX_ERR_ARGUMENT);
    BAD(d.width = LUX_MAX_SIZE + 1, LUX_ERR_ARGUMENT);
    BAD(d.height = INT32_MAX, LUX_ERR_ARGUMENT);
    /* pointers, enums, strides */
    BAD(d.color = NULL, LUX_ERR_ARGUMENT);
    BAD(d.depth = NULL, LUX_ERR_ARGUMENT);
    BAD((d.depth = NULL, d.depth_format = LUX_DEPTH16), LUX_ERR_ARGUMENT);
    BAD(d.format = LUX_FORMAT_COUNT, LUX_ERR_ARGUMENT);
    BAD(d.format = (lux_format)-1, LUX_ERR_ARGUMENT);
    BAD(d.format = (lux_format)0x7fffffff, LUX_ERR_ARGUMENT);
    BAD(d.depth_format = (lux_depth_format)4, LUX_ERR_ARGUMENT);
    BAD(d.depth_format = (lux_depth_format)-1, LUX_ERR_ARGUMENT);
    BAD(d.numeric = (lux_numeric)3, LUX_ERR_ARGUMENT);
    BAD(d.numeric = (lux_numeric)-1, LUX_ERR_ARGUMENT);
    BAD(d.color_stride = 64 * 4 - 1, LUX_ERR_ARGUMENT);
    BAD(d.color_stride = -1, LUX_ERR_ARGUMENT);
    BAD(d.color_stride = INT32_MIN, LUX_ERR_ARGUMENT);
    BAD(d.depth_stride = 64 * 4 - 1, LUX_ERR_ARGUMENT);
    BAD(d.depth_stride = -4, LUX_ERR_ARGUMENT);
    BAD(d.band_rows = -1, LUX_ERR_ARGUMENT);
    BAD(d.band_buffers = -1, LUX_ERR_ARGUMENT);
    BAD(d.band_buffers = LUX_MAX_THREADS + 1, LUX_ERR_ARGUMENT);
    BAD(d.jobs.threads = -1, LUX_ERR_ARGUMENT);
    BAD(d.jobs.threads = 2, LUX_ERR_ARGUMENT); /* no run() */
    BAD((d.jobs.threads = LUX_MAX_THREADS + 1, d.jobs.run = rb_run_serial), LUX_ERR_ARGUMENT);
    BAD((d.jobs.threads = INT32_MAX, d.jobs.run = rb_run_serial), LUX_ERR_ARGUMENT); /* (overflowed 4 x threads) */
    /* work memory of the deferred modes */
    BAD(d.band_rows = 8, LUX_ERR_WORK);
    BAD((d.band_rows = 8, d.work = work, d.work_size = 0), LUX_ERR_WORK);
    BAD((d.band_rows = 8, d.work = work, d.work_size = 8), LUX_ERR_WORK);
    BAD((d.band_rows = 8, d.work = NULL, d.work_size = sizeof work), LUX_ERR_WORK);
    BAD((d.jobs.threads = 2, d.jobs.run = rb_run_serial), LUX_ERR_WORK);
    /* and the good ones: defaults, LUX_DEPTH_NONE without depth, band_rows == height (immediate) */
    d = good; d.depth = NULL; d.depth_format = LUX_DEPTH_NONE;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    assert_non_null(ctx);
    d = good; d.band_rows = 64;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    d = good; d.band_rows = 65; /* taller than the frame: one band, the immediate mode */
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    d = good; d.band_rows = 8; d.work = (unsigned char *)work + 1; d.work_size = sizeof work - 1; /* misaligned work */
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    d = good; d.width = LUX_MAX_SIZE; d.height = 1; d.color_stride = 0; d.depth_format = LUX_DEPTH_NONE;
    static uint32_t wide[LUX_MAX_SIZE];
    d.color = wide;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
#undef BAD
    /* the status strings */
    for (int s = LUX_OK; s <= LUX_ERR_UNSUPPORTED; s++) {
        assert_non_null(lux_status_string((lux_status)s));
        for (int t = LUX_OK; t < s; t++) assert_string_not_equal(lux_status_string((lux_status)s), lux_status_string((lux_status)t));
    }
    assert_non_null(lux_status_string((lux_status)999));
    assert_non_null(lux_status_string((lux_status)-1));
    assert_non_null(lux_error_string(0x9999));
    /* the size helpers on bad descs */
    assert_int_equal(lux_color_buffer_size(NULL), 0);
    assert_int_equal(lux_depth_buffer_size(NULL), 0);
    d = good; d.width = 0;
    assert_int_equal(lux_color_buffer_size(&d), 0);
    d = good; d.height = LUX_MAX_SIZE + 1;
    assert_int_equal(lux_depth_buffer_size(&d), 0);
    assert_int_equal(lux_work_size(NULL, SIZE_MAX), SIZE_MAX);
    assert_true(lux_work_size(&good, SIZE_MAX / 2) == SIZE_MAX);
    assert_int_equal(lux_format_bits((lux_format)99), 0);
    assert_int_equal(lux_format_bits((lux_format)-5), 0);
    assert_null(lux_format_name((lux_format)99));
    assert_int_equal(lux_format_row_bytes((lux_format)99, 10), 0);
    assert_int_equal(lux_format_row_bytes(LUX_RGBA8888, 0), 0);
    assert_int_equal(lux_format_row_bytes(LUX_RGBA8888, -3), 0);
    assert_int_equal(lux_format_row_bytes(LUX_RGBA8888, INT32_MAX), (size_t)INT32_MAX * 4);
    uint8_t px[16];
    lux_format_to_rgba8(LUX_RGBA8888, NULL, 0, 1, 1, px, 0);
    lux_format_to_rgba8(LUX_RGBA8888, px, 0, 1, 1, NULL, 0);
    lux_format_to_rgba8((lux_format)99, px, 0, 1, 1, px, 0);
    lux_format_to_rgba8(LUX_RGBA8888, px, 0, -1, 1, px, 0);
}

/* ---- NULL pointers and bad enums: an error, nothing changed ------------------------------- */

static void test_null_pointers(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(0, 0);
    lux_load_matrixf(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_mult_matrixf(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_load_matrixx(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_mult_matrixx(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_light_modelxv(ctx, LUX_LIGHT_MODEL_AMBIENT, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_materialxv(ctx, LUX_FRONT, LUX_DIFFUSE, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_get_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_get_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_get_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_get_materialxv(ctx, LUX_FRONT, LUX_DIFFUSE, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_normal3fv(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_color3fv(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_color4fv(ctx, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    float f4[4] = {0, 0, 0, 1}, n3[3] = {0, 0, 1};
    lux_fixed x4[4] = {0, 0, 0, LUX_FIXED_ONE}, xn[3] = {0, 0, LUX_FIXED_ONE};
    lux_lit_colorf(ctx, NULL, n3, f4, f4); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_lit_colorf(ctx, f4, NULL, f4, f4); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_lit_colorx(ctx, NULL, xn, x4, x4); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_lit_colorx(ctx, x4, NULL, x4, x4); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_lit_colorf(ctx, f4, n3, NULL, NULL); EXPECT_ERR(ctx, LUX_NO_ERROR); /* outputs are optional */
    lux_lit_colorx(ctx, x4, xn, NULL, NULL); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_draw_elements(ctx, LUX_TRIANGLES, 3, LUX_UNSIGNED_SHORT, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, NULL);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    uint8_t ib[3] = {0, 1, 2};
    lux_draw_elements(ctx, LUX_TRIANGLES, 3, LUX_UNSIGNED_BYTE, ib); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, v);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY); /* enabled, pointer still NULL */
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    lux_disable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_draw_arrays(ctx, LUX_TRIANGLES, -1, 3); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, -3); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_arrays(ctx, LUX_TRIANGLES, INT32_MAX, 3); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_elements(ctx, LUX_TRIANGLES, -1, LUX_UNSIGNED_BYTE, ib); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 2, 1, 3, LUX_UNSIGNED_BYTE, ib); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 2, -3, LUX_UNSIGNED_BYTE, ib); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 2, 3, LUX_UNSIGNED_BYTE, NULL); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, UINT32_MAX, 3, LUX_UNSIGNED_BYTE, ib); EXPECT_ERR(ctx, LUX_NO_ERROR);
    {
        /* glMultiDrawElements: every list checked before anything is drawn */
        const int counts[3] = {3, 0, 3}, negative[2] = {3, -3};
        const void *lists[3] = {ib, NULL, ib}, *missing[2] = {ib, NULL};
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_BYTE, lists, 3); EXPECT_ERR(ctx, LUX_NO_ERROR);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_BYTE, lists, 0); EXPECT_ERR(ctx, LUX_NO_ERROR);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, NULL, LUX_UNSIGNED_BYTE, NULL, 0); EXPECT_ERR(ctx, LUX_NO_ERROR);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_BYTE, lists, -1); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, NULL, LUX_UNSIGNED_BYTE, lists, 3); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_BYTE, NULL, 3); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, negative, LUX_UNSIGNED_BYTE, lists, 2); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_BYTE, missing, 2); EXPECT_ERR(ctx, LUX_NO_ERROR); /* count 0 */
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, negative, LUX_UNSIGNED_BYTE, missing, 1); EXPECT_ERR(ctx, LUX_NO_ERROR);
        const int both[2] = {3, 3};
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, both, LUX_UNSIGNED_BYTE, missing, 2); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
        lux_multi_draw_elements(ctx, (lux_enum)0x7777, counts, LUX_UNSIGNED_BYTE, lists, 3); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_FLOAT_TYPE, lists, 3); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_begin(ctx, LUX_TRIANGLES);
        lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_BYTE, lists, 3); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
        lux_end(ctx);
    }
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 0); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_vertex_pointer(ctx, 1, LUX_FLOAT_TYPE, 0, v); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_vertex_pointer(ctx, 5, LUX_FLOAT_TYPE, 0, v); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, -4, v); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_normal_pointer(ctx, LUX_FLOAT_TYPE, -1, v); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_color_pointer(ctx, 2, LUX_FLOAT_TYPE, 0, v); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_color_pointer(ctx, 4, LUX_FLOAT_TYPE, INT32_MIN, v); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
    close_ctx();
}

static void test_bad_enums(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(0, 0);
    static const lux_enum bad[] = {0, 1, 0x0B45, LUX_LIGHT0 + LUX_MAX_LIGHTS, LUX_LIGHT0 - 1, 0xFFFFFFFFu, 0x7FFF0001u};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        lux_enum b = bad[i];
        lux_enable(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_disable(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        assert_int_equal(lux_is_enabled(ctx, b), 0); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_matrix_mode(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_shade_model(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_front_face(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_cull_face(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_depth_func(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_begin(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_vertex3f(ctx, 0, 0, 0); EXPECT_ERR(ctx, LUX_INVALID_OPERATION); /* begin did not start */
        lux_lightf(ctx, b, LUX_SPOT_EXPONENT, 1); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_lightf(ctx, LUX_LIGHT0, b, 1); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        float f4[4] = {1, 1, 1, 1};
        lux_fixed x4[4] = {0};
        lux_lightfv(ctx, LUX_LIGHT0, b, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_lightxv(ctx, b, LUX_DIFFUSE, x4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_get_lightfv(ctx, LUX_LIGHT0, b, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_get_lightxv(ctx, b, LUX_DIFFUSE, x4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_light_modelf(ctx, b, 1); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_light_modelfv(ctx, b, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_materialf(ctx, LUX_FRONT, b, 1); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_materialfv(ctx, b, LUX_DIFFUSE, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_get_materialfv(ctx, b, LUX_DIFFUSE, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_get_materialfv(ctx, LUX_FRONT, b, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_color_material(ctx, b, LUX_DIFFUSE); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_color_material(ctx, LUX_FRONT, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        { float m16[16]; lux_get_matrixf(ctx, b, m16); EXPECT_ERR(ctx, LUX_INVALID_ENUM); }
        lux_enable_client_state(ctx, b); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_vertex_pointer(ctx, 3, b, 0, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_normal_pointer(ctx, b, 0, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_color_pointer(ctx, 4, b, 0, f4); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_draw_arrays(ctx, b, 0, 3); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        uint8_t ib[3] = {0, 1, 2};
        lux_draw_elements(ctx, b, 3, LUX_UNSIGNED_BYTE, ib); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
        lux_draw_elements(ctx, LUX_TRIANGLES, 3, b, ib); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    }
    lux_clear(ctx, 0x1u); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_clear(ctx, 0xFFFFFFFFu); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_viewport(ctx, 0, 0, -1, 5); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    lux_viewport(ctx, 0, 0, 5, INT32_MIN); EXPECT_ERR(ctx, LUX_INVALID_VALUE);
    /* the first error sticks until read */
    lux_enable(ctx, 1); lux_viewport(ctx, 0, 0, -1, -1); lux_pop_matrix(ctx);
    EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    EXPECT_ERR(ctx, LUX_NO_ERROR);
    /* nothing changed: lighting still off, LESS, SMOOTH (a second triangle at the same depth fails LESS) */
    assert_int_equal(lux_is_enabled(ctx, LUX_LIGHTING), 0);
    assert_int_equal(lux_is_enabled(ctx, LUX_CULL_FACE), 0);
    close_ctx();
}

/* ---- begin/end ---------------------------------------------------------------------------- */

static void test_begin_end(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(0, 0);
    lux_end(ctx); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    lux_vertex3f(ctx, 0, 0, 0); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    lux_vertex4x(ctx, 0, 0, 0, LUX_FIXED_ONE); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    lux_begin(ctx, LUX_TRIANGLES); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_begin(ctx, LUX_TRIANGLES); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    /* GL: only vertex attributes and materials between begin and end */
    float m16[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, f4[4] = {1, 1, 1, 1};
    int v[4] = {0};
#define INSIDE(call) do { call; EXPECT_ERR(ctx, LUX_INVALID_OPERATION); } while (0)
    INSIDE(lux_enable(ctx, LUX_LIGHTING));
    INSIDE(lux_disable(ctx, LUX_DEPTH_TEST));
    INSIDE(lux_shade_model(ctx, LUX_FLAT));
    INSIDE(lux_front_face(ctx, LUX_CW));
    INSIDE(lux_cull_face(ctx, LUX_FRONT));
    INSIDE(lux_depth_func(ctx, LUX_ALWAYS));
    INSIDE(lux_depth_mask(ctx, 0));
    INSIDE(lux_viewport(ctx, 0, 0, 1, 1));
    INSIDE(lux_clear(ctx, LUX_COLOR_BUFFER_BIT));
    INSIDE(lux_clear_color(ctx, 1, 0, 0, 1));
    INSIDE(lux_clear_depth(ctx, 0.5f));
    INSIDE(lux_clear_colorx(ctx, 0, 0, 0, 0));
    INSIDE(lux_matrix_mode(ctx, LUX_PROJECTION));
    INSIDE(lux_load_identity(ctx));
    INSIDE(lux_push_matrix(ctx));
    INSIDE(lux_pop_matrix(ctx));
    INSIDE(lux_load_matrixf(ctx, m16));
    INSIDE(lux_mult_matrixf(ctx, m16));
    INSIDE(lux_translatef(ctx, 1, 2, 3));
    INSIDE(lux_rotatef(ctx, 30, 0, 0, 1));
    INSIDE(lux_scalef(ctx, 2, 2, 2));
    INSIDE(lux_frustumf(ctx, -1, 1, -1, 1, 1, 10));
    INSIDE(lux_orthof(ctx, -1, 1, -1, 1, 1, 10));
    INSIDE(lux_perspectivef(ctx, 45, 1, 1, 10));
    INSIDE(lux_look_atf(ctx, 0, 0, 1, 0, 0, 0, 0, 1, 0));
    INSIDE(lux_lightfv(ctx, LUX_LIGHT0, LUX_DIFFUSE, f4));
    INSIDE(lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1));
    INSIDE(lux_color_material(ctx, LUX_FRONT, LUX_DIFFUSE));
    INSIDE(lux_enable_client_state(ctx, LUX_VERTEX_ARRAY));
    INSIDE(lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, m16));
    INSIDE(lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3));
    /* and getters (GL's glGet*, glIsEnabled), which then write nothing */
    {
        float gf[16];
        lux_fixed gx[16];
        memset(gf, 0x5a, sizeof gf);
        memset(gx, 0x5a, sizeof gx);
        INSIDE(lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, gf));
        INSIDE(lux_get_lightfv(ctx, LUX_LIGHT0, LUX_DIFFUSE, gf));
        INSIDE(lux_get_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, gf));
        INSIDE(lux_get_matrixx(ctx, LUX_PROJECTION_MATRIX, gx));
        INSIDE(lux_get_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, gx));
        INSIDE(lux_get_materialxv(ctx, LUX_BACK, LUX_SHININESS, gx));
        INSIDE(assert_int_equal(lux_is_enabled(ctx, LUX_LIGHTING), 0));
        for (int i = 0; i < 16; i++) {
            uint32_t wf, wx;
            memcpy(&wf, &gf[i], 4);
            memcpy(&wx, &gx[i], 4);
            if (wf != 0x5a5a5a5au || wx != 0x5a5a5a5au) fail_msg("a getter refused inside begin/end wrote element %d", i);
        }
    }
    assert_int_equal(lux_finish(ctx), LUX_ERR_ARGUMENT); EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    (void)v;
    /* allowed inside */
    lux_color4f(ctx, 1, 0, 0, 1); lux_normal3f(ctx, 0, 0, 1); lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, f4);
    lux_vertex3f(ctx, 0, 0, 0);
    EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_end(ctx); EXPECT_ERR(ctx, LUX_NO_ERROR);
    /* the refused calls changed nothing */
    assert_int_equal(lux_is_enabled(ctx, LUX_LIGHTING), 0);
    float got[16];
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, got);
    assert_memory_equal(got, m16, sizeof got);
    lux_get_matrixf(ctx, LUX_PROJECTION_MATRIX, got);
    assert_memory_equal(got, m16, sizeof got);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    /* begin without end, then a finish: refused, and the context still works after lux_end */
    lux_begin(ctx, LUX_QUADS);
    for (int i = 0; i < 5; i++) lux_vertex2f(ctx, (float)i, 0);
    assert_int_equal(lux_finish(ctx), LUX_ERR_ARGUMENT);
    EXPECT_ERR(ctx, LUX_INVALID_OPERATION);
    lux_end(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    EXPECT_ERR(ctx, LUX_NO_ERROR);
#undef INSIDE
    close_ctx();
}

/* ---- matrix stacks -------------------------------------------------------------------------- */

static void test_matrix_stacks(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(0, 0);
    float top[16], got[16];
    lux_pop_matrix(ctx); EXPECT_ERR(ctx, LUX_STACK_UNDERFLOW);
    for (int i = 1; i < LUX_MAX_MODELVIEW_STACK_DEPTH; i++) {
        lux_push_matrix(ctx);
        lux_translatef(ctx, 1, 0, 0);
        EXPECT_ERR(ctx, LUX_NO_ERROR);
    }
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, top);
    assert_true(fabsf(top[12] - (float)(LUX_MAX_MODELVIEW_STACK_DEPTH - 1)) < 1e-3f);
    lux_push_matrix(ctx); EXPECT_ERR(ctx, LUX_STACK_OVERFLOW);
    lux_push_matrix(ctx); EXPECT_ERR(ctx, LUX_STACK_OVERFLOW);
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, got);
    assert_memory_equal(got, top, sizeof got);
    for (int i = 1; i < LUX_MAX_MODELVIEW_STACK_DEPTH; i++) { lux_pop_matrix(ctx); EXPECT_ERR(ctx, LUX_NO_ERROR); }
    lux_pop_matrix(ctx); EXPECT_ERR(ctx, LUX_STACK_UNDERFLOW);
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, got);
    assert_true(got[12] == 0.0f && got[0] == 1.0f);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    for (int i = 1; i < LUX_MAX_PROJECTION_STACK_DEPTH; i++) { lux_push_matrix(ctx); EXPECT_ERR(ctx, LUX_NO_ERROR); }
    lux_scalef(ctx, 2, 2, 2);
    lux_push_matrix(ctx); EXPECT_ERR(ctx, LUX_STACK_OVERFLOW);
    lux_get_matrixf(ctx, LUX_PROJECTION_MATRIX, got);
    assert_true(got[0] == 2.0f);
    for (int i = 1; i < LUX_MAX_PROJECTION_STACK_DEPTH; i++) lux_pop_matrix(ctx);
    lux_pop_matrix(ctx); EXPECT_ERR(ctx, LUX_STACK_UNDERFLOW);
    lux_get_matrixf(ctx, LUX_PROJECTION_MATRIX, got);
    assert_true(got[0] == 1.0f);
    /* thousands of pushes and pops never move past the stacks */
    for (int i = 0; i < 5000; i++) lux_push_matrix(ctx);
    for (int i = 0; i < 5000; i++) lux_pop_matrix(ctx);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    for (int i = 0; i < 5000; i++) lux_push_matrix(ctx);
    for (int i = 0; i < 5000; i++) lux_pop_matrix(ctx);
    lux_get_error(ctx);
    close_ctx();
}

/* ---- NaN arguments: LUX_INVALID_VALUE and nothing changed -------------------------------------- */

static void snapshot(lux_context *ctx, float *out)
{
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, out);
    lux_get_matrixf(ctx, LUX_PROJECTION_MATRIX, out + 16);
    static const lux_enum lp[] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_POSITION, LUX_SPOT_DIRECTION,
                                  LUX_SPOT_EXPONENT, LUX_SPOT_CUTOFF, LUX_CONSTANT_ATTENUATION,
                                  LUX_LINEAR_ATTENUATION, LUX_QUADRATIC_ATTENUATION};
    float *p = out + 32;
    for (size_t i = 0; i < sizeof lp / sizeof lp[0]; i++, p += 4) { memset(p, 0, 16); lux_get_lightfv(ctx, LUX_LIGHT1, lp[i], p); }
    static const lux_enum mp[] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_EMISSION, LUX_SHININESS};
    for (int f = 0; f < 2; f++)
        for (size_t i = 0; i < sizeof mp / sizeof mp[0]; i++, p += 4) {
            memset(p, 0, 16);
            lux_get_materialfv(ctx, f ? LUX_BACK : LUX_FRONT, mp[i], p);
        }
    /* the light model ambient has no getter: its effect through lux_lit_colorf (lighting on, no light) */
    float pos[4] = {0, 0, 0, 1}, n[3] = {0, 0, 1};
    int was = lux_is_enabled(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHTING);
    lux_lit_colorf(ctx, pos, n, p, p + 4);
    if (!was) lux_disable(ctx, LUX_LIGHTING);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}
#define SNAP_N (32 + 40 + 40 + 8)

/* The state the NaN test starts from (and returns to when a call changed it). */
static void restore(lux_context *ctx)
{
    static const float amb[4] = {0.2f, 0.2f, 0.2f, 1}, pos[4] = {0, 0, 1, 0}, dir[3] = {0, 0, -1};
    static const float black[4] = {0, 0, 0, 1}, mamb[4] = {0.2f, 0.2f, 0.2f, 1}, mdif[4] = {0.8f, 0.8f, 0.8f, 1};
    static const float lamb[4] = {0, 0, 0, 1};
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_orthof(ctx, -2, 2, -2, 2, -2, 2);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_AMBIENT, lamb);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_DIFFUSE, black);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_SPECULAR, black);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_POSITION, pos);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_SPOT_DIRECTION, dir);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_EXPONENT, 0);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, 180);
    lux_lightf(ctx, LUX_LIGHT1, LUX_CONSTANT_ATTENUATION, 1);
    lux_lightf(ctx, LUX_LIGHT1, LUX_LINEAR_ATTENUATION, 0);
    lux_lightf(ctx, LUX_LIGHT1, LUX_QUADRATIC_ATTENUATION, 0);
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, amb);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, mamb);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, mdif);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, black);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, black);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 0);
    lux_translatef(ctx, 1, 2, 3);
    lux_get_error(ctx);
}

static void test_nan_arguments(void **state)
{
    (void)state;
    static const float bad[] = {NAN, INFINITY, -INFINITY};
    lux_context *ctx = open_ctx(0, 0);
    float before[SNAP_N], after[SNAP_N];
    int failures = 0;
    restore(ctx);
    snapshot(ctx, before);
    for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
        float v = bad[b];
        for (int slot = 0; slot < 16; slot++) {
            float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
            m[slot] = v;
            float a[9] = {0, 0, 5, 0, 0, 0, 0, 1, 0}, p6[6] = {-1, 1, -1, 1, 1, 10}, p4[4] = {1, 1, 1, 1};
            if (slot < 9) a[slot] = v;
            if (slot < 6) p6[slot] = v;
            if (slot < 4) p4[slot] = v;
            char what[64];
            snprintf(what, sizeof what, "value %g in slot %d", (double)v, slot);
#define NAN_CALL(call) do { call; lux_enum e_ = lux_get_error(ctx); \
    snapshot(ctx, after); \
    int changed_ = memcmp(before, after, sizeof before) != 0; \
    if (e_ != LUX_INVALID_VALUE || changed_) { \
        if (++failures <= 12) print_error("%s context: %s with %s: error 0x%04x, expected LUX_INVALID_VALUE%s\n", \
                   numeric == LUX_FIXED ? "fixed" : "float", #call, what, e_, changed_ ? "; the state changed" : ""); \
        if (changed_) { lux_load_identity(ctx); memcpy(after, before, sizeof before); restore(ctx); } } } while (0)
            for (int mode = 0; mode < 2; mode++) {
                lux_matrix_mode(ctx, mode ? LUX_PROJECTION : LUX_MODELVIEW);
                NAN_CALL(lux_load_matrixf(ctx, m));
                NAN_CALL(lux_mult_matrixf(ctx, m));
                if (slot < 3) NAN_CALL(lux_translatef(ctx, p4[0], p4[1], p4[2]));
                if (slot < 3) NAN_CALL(lux_scalef(ctx, p4[0], p4[1], p4[2]));
                if (slot < 4) NAN_CALL(lux_rotatef(ctx, p4[0], p4[1], p4[2], p4[3]));
                if (slot < 6) NAN_CALL(lux_frustumf(ctx, p6[0], p6[1], p6[2], p6[3], p6[4], p6[5]));
                if (slot < 6) NAN_CALL(lux_orthof(ctx, p6[0], p6[1], p6[2], p6[3], p6[4], p6[5]));
                if (slot < 4) NAN_CALL(lux_perspectivef(ctx, p4[0] * 45, p4[1], p4[2], p4[3] * 10));
                if (slot < 9) NAN_CALL(lux_look_atf(ctx, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]));
            }
            lux_matrix_mode(ctx, LUX_MODELVIEW);
            if (slot < 4) {
                NAN_CALL(lux_lightfv(ctx, LUX_LIGHT1, LUX_AMBIENT, p4));
                NAN_CALL(lux_lightfv(ctx, LUX_LIGHT1, LUX_DIFFUSE, p4));
                NAN_CALL(lux_lightfv(ctx, LUX_LIGHT1, LUX_SPECULAR, p4));
                NAN_CALL(lux_lightfv(ctx, LUX_LIGHT1, LUX_POSITION, p4));
                if (slot < 3) NAN_CALL(lux_lightfv(ctx, LUX_LIGHT1, LUX_SPOT_DIRECTION, p4));
                NAN_CALL(lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, p4));
                for (int face = 0; face < 3; face++) {
                    lux_enum fc = face == 0 ? LUX_FRONT : face == 1 ? LUX_BACK : LUX_FRONT_AND_BACK;
                    NAN_CALL(lux_materialfv(ctx, fc, LUX_AMBIENT, p4));
                    NAN_CALL(lux_materialfv(ctx, fc, LUX_DIFFUSE, p4));
                    NAN_CALL(lux_materialfv(ctx, fc, LUX_SPECULAR, p4));
                    NAN_CALL(lux_materialfv(ctx, fc, LUX_EMISSION, p4));
                    NAN_CALL(lux_materialfv(ctx, fc, LUX_AMBIENT_AND_DIFFUSE, p4));
                }
            }
            if (slot == 0) {
                NAN_CALL(lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_EXPONENT, v));
                NAN_CALL(lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, v));
                NAN_CALL(lux_lightf(ctx, LUX_LIGHT1, LUX_CONSTANT_ATTENUATION, v));
                NAN_CALL(lux_lightf(ctx, LUX_LIGHT1, LUX_LINEAR_ATTENUATION, v));
                NAN_CALL(lux_lightf(ctx, LUX_LIGHT1, LUX_QUADRATIC_ATTENUATION, v));
                NAN_CALL(lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, v));
                NAN_CALL(lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, v));
                NAN_CALL(lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, v));
            }
        }
    }
    /* out of range (finite) values: the same rule */
    static const float out_of_range[][2] = {{LUX_SPOT_EXPONENT, -1}, {LUX_SPOT_EXPONENT, 128.5f}, {LUX_SPOT_EXPONENT, 1e30f},
                                            {LUX_SPOT_CUTOFF, -1}, {LUX_SPOT_CUTOFF, 90.5f}, {LUX_SPOT_CUTOFF, 179},
                                            {LUX_SPOT_CUTOFF, 1e30f}, {LUX_CONSTANT_ATTENUATION, -1e-3f},
                                            {LUX_LINEAR_ATTENUATION, -1e30f}, {LUX_QUADRATIC_ATTENUATION, -1},
                                            /* just outside, where S15.16 rounds onto the bound (a fixed
                                             * context took them until the float itself was checked) */
                                            {LUX_SPOT_EXPONENT, -1e-6f}, {LUX_SPOT_EXPONENT, 128.00002f},
                                            {LUX_SPOT_CUTOFF, -1e-6f}, {LUX_SPOT_CUTOFF, 90.00001f},
                                            {LUX_SPOT_CUTOFF, 179.99998f}, {LUX_CONSTANT_ATTENUATION, -1e-6f},
                                            {LUX_LINEAR_ATTENUATION, -1e-6f}, {LUX_QUADRATIC_ATTENUATION, -1e-7f}};
    for (size_t i = 0; i < sizeof out_of_range / sizeof out_of_range[0]; i++) {
        char what[64];
        snprintf(what, sizeof what, "%g", (double)out_of_range[i][1]);
        NAN_CALL(lux_lightf(ctx, LUX_LIGHT1, (lux_enum)out_of_range[i][0], out_of_range[i][1]));
    }
    {
        const char *what = "shininess out of range";
        NAN_CALL(lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, -0.5f));
        NAN_CALL(lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 129));
        NAN_CALL(lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 1e30f));
        NAN_CALL(lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, -1e-6f));
        NAN_CALL(lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 128.00002f));
        NAN_CALL(lux_materialx(ctx, LUX_FRONT, LUX_SHININESS, INT32_MIN));
        NAN_CALL(lux_lightx(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, INT32_MAX));
        NAN_CALL(lux_frustumf(ctx, -1, 1, -1, 1, 0, 10));
        NAN_CALL(lux_frustumf(ctx, -1, 1, -1, 1, -1, 10));
        NAN_CALL(lux_frustumf(ctx, 1, 1, -1, 1, 1, 10));
        NAN_CALL(lux_orthof(ctx, -1, 1, 2, 2, 1, 10));
        NAN_CALL(lux_perspectivef(ctx, 0, 1, 1, 10));
        NAN_CALL(lux_perspectivef(ctx, 180, 1, 1, 10));
        NAN_CALL(lux_perspectivef(ctx, 45, 0, 1, 10));
        NAN_CALL(lux_perspectivef(ctx, 45, 1, 10, 10));
        NAN_CALL(lux_look_atf(ctx, 1, 1, 1, 1, 1, 1, 0, 1, 0));
        NAN_CALL(lux_look_atf(ctx, 0, 0, 0, 0, 1, 0, 0, 1, 0));
    }
#undef NAN_CALL
    /* inside the ranges, up to the S15.16 limit (-32768 .. 32767.99998): taken on both contexts */
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, 90.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, 180.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_EXPONENT, 128.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_lightf(ctx, LUX_LIGHT1, LUX_LINEAR_ATTENUATION, 0.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_lightf(ctx, LUX_LIGHT1, LUX_CONSTANT_ATTENUATION, 32767.5f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_lightf(ctx, LUX_LIGHT1, LUX_CONSTANT_ATTENUATION, 1.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 0.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 32767.5f, -32768.0f, 0); EXPECT_ERR(ctx, LUX_NO_ERROR);
    lux_pop_matrix(ctx);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 0.0f); EXPECT_ERR(ctx, LUX_NO_ERROR);
    close_ctx();
    if (failures) fail_msg("%d calls with NaN, infinite or out-of-range arguments did not set LUX_INVALID_VALUE or changed the state", failures);
}

/* NaN through the fixed-point entry points cannot happen, but the extreme S15.16 values must not
 * wrap: saturated arithmetic keeps the matrix finite and the call succeeds or is refused. */
/* A vertex lit through the current modelview: its colour in 0..1 (with the determinant's terms
 * saturated, their sum once overflowed int64: UBSan, found by fuzz_raster) */
static void lit_in_range(lux_context *ctx)
{
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_fixed pos[4] = {LUX_FIXED_ONE, 0, 0, LUX_FIXED_ONE}, nrm[3] = {0, 0, LUX_FIXED_ONE}, fr[4], bk[4];
    lux_lit_colorx(ctx, pos, nrm, fr, bk);
    for (int k = 0; k < 4; k++)
        if (fr[k] < 0 || fr[k] > LUX_FIXED_ONE) fail_msg("lit colour %d is %d, outside 0..1", k, fr[k]);
    lux_disable(ctx, LUX_LIGHTING);
}

static void test_fixed_extremes(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(0, 0);
    static const lux_fixed ext[] = {INT32_MIN, -INT32_MAX, INT32_MAX, 0, 1, -1};
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++) {
        lux_fixed e = ext[i], n = e == INT32_MIN ? INT32_MAX : -e; /* -INT32_MIN does not exist */
        lux_translatex(ctx, e, e, e);
        lux_scalex(ctx, e, e, e);
        lux_rotatex(ctx, e, e, 1, e);
        lux_frustumx(ctx, n, e, n, e, e, e);
        lux_orthox(ctx, n, e, e, n, n, e);
        lux_perspectivex(ctx, e, e, e, e);
        lux_look_atx(ctx, e, e, e, n, 0, e, 0, e, 0);
        lux_clear_colorx(ctx, e, e, e, e);
        lux_clear_depthx(ctx, e);
        lux_lightx(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, e);
        lux_fixed p[4] = {e, e, e, e};
        lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, p);
        lux_materialxv(ctx, LUX_FRONT, LUX_EMISSION, p);
        lux_light_modelxv(ctx, LUX_LIGHT_MODEL_AMBIENT, p);
        lux_get_error(ctx);
        lux_load_identity(ctx);
    }
    /* and what they leave: saturated, never wrapped (a wrapped value would change sign) */
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++) {
        lux_fixed e = ext[i], n = e == INT32_MIN ? INT32_MAX : -e, m[16];
        lux_fixed es = e == INT32_MIN ? -INT32_MAX : e; /* the range is symmetric: +-INT32_MAX */
        lux_load_identity(ctx);
        lux_translatex(ctx, e, e, e);
        lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, m);
        for (int k = 12; k < 15; k++)
            if (m[k] != es) fail_msg("translatex(%d): entry %d is %d, want %d", e, k, m[k], es);
        if (m[0] != LUX_FIXED_ONE || m[15] != LUX_FIXED_ONE) fail_msg("translatex(%d): diagonal %d %d", e, m[0], m[15]);
        lux_scalex(ctx, n, n, n);
        lux_scalex(ctx, e, e, e); /* diagonal n e: beyond the range unless e is tiny */
        lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, m);
        double exact = (double)n / 65536.0 * ((double)es / 65536.0) * 65536.0;
        double want = exact > INT32_MAX ? INT32_MAX : exact < -INT32_MAX ? -INT32_MAX : floor(exact + 0.5);
        for (int k = 0; k < 11; k += 5)
            if (fabs((double)m[k] - want) > 1) fail_msg("scalex(%d) scalex(%d): entry %d is %d, want %.0f", n, e, k, m[k], want);
        if (m[12] != es) fail_msg("translatex(%d) then scales: entry 12 is %d, want %d", e, m[12], es);
        /* and lighting through such a matrix: the normal matrix sums products that saturate */
        lit_in_range(ctx);
    }
    /* a dense matrix of huge entries (a rotation scaled 20000 times): its determinant's terms
     * saturate, and summing them overflowed */
    for (int flip = 0; flip < 2; flip++) {
        const lux_fixed big = 20000 * LUX_FIXED_ONE, sx = flip ? -big : big;
        lux_load_identity(ctx);
        lux_rotatex(ctx, 30 * LUX_FIXED_ONE, LUX_FIXED_ONE, LUX_FIXED_ONE, LUX_FIXED_ONE);
        lux_scalex(ctx, sx, big, sx);
        lit_in_range(ctx);
    }
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    close_ctx();
}

/* A getter that fails writes nothing (GL), in either number type on either kind of context (a
 * getter of the other type runs into a temporary: it once copied that out anyway, as zeros). */
static void test_getters_write_nothing_on_error(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(0, 0);
    float f[16];
    lux_fixed x[16];
    const lux_enum bad = (lux_enum)0x7777;
    for (int i = 0; i < 16; i++) { f[i] = 42.0f; x[i] = 42; }
#define UNCHANGED(what) do { for (int i_ = 0; i_ < 16; i_++) if (f[i_] != 42.0f || x[i_] != 42) \
        fail_msg("%s wrote entry %d on error", what, i_); } while (0)
    lux_get_matrixf(ctx, bad, f); EXPECT_ERR(ctx, LUX_INVALID_ENUM); UNCHANGED("get_matrixf");
    lux_get_matrixx(ctx, bad, x); EXPECT_ERR(ctx, LUX_INVALID_ENUM); UNCHANGED("get_matrixx");
    lux_get_lightfv(ctx, (lux_enum)(LUX_LIGHT0 + LUX_MAX_LIGHTS), LUX_DIFFUSE, f); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    lux_get_lightxv(ctx, (lux_enum)(LUX_LIGHT0 + LUX_MAX_LIGHTS), LUX_DIFFUSE, x); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    UNCHANGED("get_light, a light out of range");
    lux_get_lightfv(ctx, LUX_LIGHT0, bad, f); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    lux_get_lightxv(ctx, LUX_LIGHT0, bad, x); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    UNCHANGED("get_light, a bad name");
    lux_get_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, f); EXPECT_ERR(ctx, LUX_INVALID_ENUM); /* one face */
    lux_get_materialxv(ctx, bad, LUX_DIFFUSE, x); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    lux_get_materialxv(ctx, LUX_FRONT, bad, x); EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    UNCHANGED("get_material");
    /* an earlier error still sticks through a failing and a succeeding getter */
    lux_get_matrixx(ctx, bad, x);
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, f);
    lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, x);
    EXPECT_ERR(ctx, LUX_INVALID_ENUM);
    assert_true(f[0] == 1.0f && x[0] == LUX_FIXED_ONE); /* and the good ones wrote */
#undef UNCHANGED
    close_ctx();
}

/* lux_format_to_rgba8 refuses bad sizes and strides (a negative one became a huge size_t) and
 * writes nothing then */
static void test_format_to_rgba8_arguments(void **state)
{
    (void)state;
    uint8_t src[4 * 8], dst[4 * 8];
    memset(src, 0x11, sizeof src);
    memset(dst, 0x5A, sizeof dst);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, -2, 4, 2, dst, 0), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 0, 4, 2, dst, -16), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 7, 4, 2, dst, 0), LUX_ERR_ARGUMENT); /* 8 bytes a row */
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 0, 4, 2, dst, 15), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 0, LUX_MAX_SIZE + 1, 1, dst, 0), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 0, 1 << 30, 1, dst, 0), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 0, 4, 0, dst, 0), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8((lux_format)99, src, 0, 4, 2, dst, 0), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, NULL, 0, 4, 2, dst, 0), LUX_ERR_ARGUMENT);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 0, 4, 2, NULL, 0), LUX_ERR_ARGUMENT);
    for (size_t i = 0; i < sizeof dst; i++)
        if (dst[i] != 0x5A) fail_msg("a refused call wrote byte %zu", i);
    assert_int_equal(lux_format_to_rgba8(LUX_RGB565, src, 8, 4, 2, dst, 16), LUX_OK);
    assert_int_equal(dst[3], 255); /* opaque */
}

/* ---- work memory overflow ------------------------------------------------------------------- */

static void test_work_overflow(void **state)
{
    (void)state;
    lux_context *ctx = open_ctx(5, 3); /* banded, room for 3 triangles */
    rb_window_coords(ctx, 16, 12);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT); /* a clear takes a record too */
    lux_color4f(ctx, 1, 1, 1, 1);
    lux_begin(ctx, LUX_TRIANGLES);
    for (int i = 0; i < 200; i++) { lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 16, 0); lux_vertex2f(ctx, 0, 12); }
    lux_end(ctx);
    EXPECT_ERR(ctx, LUX_NO_ERROR);
    assert_int_equal(lux_finish(ctx), LUX_ERR_WORK);
    assert_true(rb_guards_ok(&fb, "work overflow"));
    assert_true(rb_count_lit(&fb) > 0); /* what fitted is rendered */
    /* the next frame is fine */
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 0, 0); lux_vertex2f(ctx, 16, 0); lux_vertex2f(ctx, 0, 12);
    lux_end(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_int_equal(lux_finish(ctx), LUX_OK); /* an empty frame */
    close_ctx();
    /* threaded mode, work for one triangle */
    rb_config c;
    memset(&c, 0, sizeof c);
    c.numeric = numeric; c.width = 40; c.height = 70; c.work_triangles = 1;
    c.jobs.run = rb_run_serial; c.jobs.threads = 4;
    assert_int_equal(rb_open(&fb, &c), LUX_OK);
    rb_window_coords(fb.ctx, 40, 70);
    lux_begin(fb.ctx, LUX_TRIANGLE_STRIP);
    for (int i = 0; i < 1000; i++) lux_vertex2f(fb.ctx, (float)(i % 41), (float)((i * 13) % 71));
    lux_end(fb.ctx);
    assert_int_equal(lux_finish(fb.ctx), LUX_ERR_WORK);
    close_ctx();
}

/* lux_work_size(desc, 0), for a frame of clears only, is work that lux_init takes */
static void test_work_size_zero(void **state)
{
    (void)state;
    static unsigned char mem[LUX_CONTEXT_SIZE_MAX], color[16 * 12 * 4], work[256];
    static uint32_t depth[16 * 12];
    lux_desc d;
    memset(&d, 0, sizeof d);
    d.width = 16; d.height = 12; d.numeric = numeric; d.color = color; d.depth = depth; d.band_rows = 4;
    d.work = work;
    d.work_size = lux_work_size(&d, 0);
    assert_true(d.work_size <= sizeof work);
    lux_context *ctx = NULL;
    assert_int_equal(lux_init(&ctx, mem, sizeof mem, &d), LUX_OK);
    lux_clear_color(ctx, 1, 0, 0, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_int_equal(color[0], 255);
    assert_int_equal(lux_work_size(&d, 0), lux_work_size(&d, 1));
}

#define TF(f) cmocka_unit_test_setup_teardown(f, setup_float, teardown)
#define TX(f) cmocka_unit_test_setup_teardown(f, setup_fixed, teardown)
int main(void)
{
    const struct CMUnitTest tests[] = {
        TF(test_null_context), TF(test_uninitialised_context),
        TF(test_init_status), TX(test_init_status),
        TF(test_null_pointers), TX(test_null_pointers),
        TF(test_bad_enums), TX(test_bad_enums),
        TF(test_begin_end), TX(test_begin_end),
        TF(test_matrix_stacks), TX(test_matrix_stacks),
        TF(test_nan_arguments), TX(test_nan_arguments),
        TX(test_fixed_extremes), TF(test_fixed_extremes),
        TF(test_getters_write_nothing_on_error), TX(test_getters_write_nothing_on_error),
        TF(test_format_to_rgba8_arguments),
        TF(test_work_overflow), TX(test_work_overflow),
        TF(test_work_size_zero), TX(test_work_size_zero),
    };
    return cmocka_run_group_tests_name("robust api", tests, NULL, NULL);
}
