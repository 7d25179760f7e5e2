/* Shared helpers of the core's cmocka tests (tests/core/test_*.c).
 *
 * Every expected value in these tests is computed by the test itself, in double precision, from the
 * OpenGL 1.5 specification (section 2.14.1 for lighting, 2.11 for matrices, 3.5 for polygon
 * rasterisation) or from the formats documented in <lux/lux.h>; lux is never asked to produce an
 * expectation. Each test binary runs its numeric tests twice: once on a LUX_FLOAT context and once
 * on a LUX_FIXED context (tu_numeric says which; tu_color_tol is the colour tolerance).
 */
#ifndef LUX_TESTS_CORE_UTIL_H
#define LUX_TESTS_CORE_UTIL_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <lux/lux.h>

/* Largest framebuffer the helpers hold. */
#define TU_MAX_W 64
#define TU_MAX_H 64

/* Colour tolerances (absolute, colours in 0..1): float contexts are compared to 1e-5 (single
 * precision arithmetic on values of order 1 keeps about 6 significant digits); fixed-point contexts
 * to 1/255, the target of issue 5 (one 8-bit colour level). */
#define TU_TOL_FLOAT 1e-5
#define TU_TOL_FIXED (1.0 / 255.0)

extern lux_numeric tu_numeric;  /* the numeric of the group being run */
extern double tu_color_tol;     /* TU_TOL_FLOAT or TU_TOL_FIXED */

/* Select the numeric of the next group of tests (sets tu_numeric and tu_color_tol). */
void tu_set_numeric(lux_numeric numeric);
const char *tu_numeric_label(void);

/* A context over static storage: colour and depth buffers of up to TU_MAX_W x TU_MAX_H pixels.
 * tu_open() fails the running test (cmocka) if lux_init does not return LUX_OK. */
typedef struct tu_fb {
    union {
        uint64_t align;
        unsigned char bytes[LUX_CONTEXT_SIZE_MAX];
    } mem;
    union {
        uint64_t align;
        unsigned char bytes[TU_MAX_W * TU_MAX_H * 4];
    } color;
    uint32_t depth[TU_MAX_W * TU_MAX_H];
    lux_desc desc;
    lux_context *ctx;
} tu_fb;

extern tu_fb tu_fb0, tu_fb1;

/* Open a context of the current numeric, RGBA8888, DEPTH32, w x h, on fb. */
lux_context *tu_open(tu_fb *fb, int w, int h);
/* Open with a given format and numeric. */
lux_context *tu_open_fmt(tu_fb *fb, int w, int h, lux_format format, lux_numeric numeric);
/* ... and work memory (desc.work: immediate mode then lights an array draw's vertices once). */
lux_context *tu_open_work(tu_fb *fb, int w, int h, lux_format format, lux_numeric numeric, void *work, size_t work_size);

/* Projection = glOrtho(0, w, 0, h, -1, 1), modelview = identity, viewport = the window: object x, y
 * are then window coordinates (GL's: y up from the bottom), object z = 0 is window depth 0.5. */
void tu_window_coords(lux_context *ctx, int w, int h);
/* Projection = glFrustum(l, r, b, t, n, f), modelview = identity (the matrix mode left at it). */
void tu_frustum(lux_context *ctx, float l, float r, float b, float t, float n, float f);

/* The RGBA8888 pixel at GL window coordinates (x, y) (y from the bottom) of a w x h buffer: memory
 * row h - 1 - y, since the buffer holds the top row first (as the PNG shows it). */
const unsigned char *tu_px(const tu_fb *fb, int x, int y);

/* Lighting: lux_lit_colorf with the current state; results in front/back. */
void tu_lit(lux_context *ctx, double px, double py, double pz, double nx, double ny, double nz,
            float front[4], float back[4]);

/* Fail (with the expected and actual values printed) unless |got[i] - exp[i]| <= tol for rgb
 * (and alpha if exp_a >= 0). */
void tu_check_rgba(const char *what, const float got[4], double r, double g, double b, double a,
                   double tol);
#define TU_CHECK(what, got, r, g, b, a) tu_check_rgba((what), (got), (r), (g), (b), (a), tu_color_tol)

/* Set a light / material parameter from doubles (4 components, or 1). */
void tu_light4(lux_context *ctx, int light, lux_enum pname, double a, double b, double c, double d);
void tu_light1(lux_context *ctx, int light, lux_enum pname, double v);
void tu_mat4(lux_context *ctx, lux_enum face, lux_enum pname, double a, double b, double c, double d);
void tu_model_ambient(lux_context *ctx, double r, double g, double b, double a);
/* A clean lighting state for term tests: lighting on, global ambient 0, material all 0 (diffuse
 * alpha 1), every light off. */
void tu_dark(lux_context *ctx);

/* Expect lux_get_error to return `error` (and then LUX_NO_ERROR). */
void tu_expect_error(lux_context *ctx, lux_enum error, const char *call);

/* Quantise to S15.16 as the fixed-point context sees an input (round to nearest). */
double tu_q16(double v);
lux_fixed tu_fx(double v);

#endif
