/* Shared helpers of the core's cmocka tests: see util.h. */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

lux_numeric tu_numeric = LUX_FLOAT;
double tu_color_tol = TU_TOL_FLOAT;
tu_fb tu_fb0, tu_fb1;

void tu_set_numeric(lux_numeric numeric)
{
    tu_numeric = numeric;
    tu_color_tol = numeric == LUX_FIXED ? TU_TOL_FIXED : TU_TOL_FLOAT;
}

const char *tu_numeric_label(void)
{
    return tu_numeric == LUX_FIXED ? "fixed" : "float";
}

lux_context *tu_open_fmt(tu_fb *fb, int w, int h, lux_format format, lux_numeric numeric)
{
    return tu_open_work(fb, w, h, format, numeric, NULL, 0);
}

lux_context *tu_open_work(tu_fb *fb, int w, int h, lux_format format, lux_numeric numeric, void *work, size_t work_size)
{
    lux_status st;
    assert_true(w > 0 && w <= TU_MAX_W && h > 0 && h <= TU_MAX_H);
    memset(fb, 0, sizeof *fb);
    fb->desc.width = w;
    fb->desc.height = h;
    fb->desc.numeric = numeric;
    fb->desc.format = format;
    fb->desc.color = fb->color.bytes;
    fb->desc.depth_format = LUX_DEPTH32;
    fb->desc.depth = fb->depth;
    fb->desc.work = work;
    fb->desc.work_size = work_size;
    fb->ctx = NULL;
    st = lux_init(&fb->ctx, fb->mem.bytes, sizeof fb->mem.bytes, &fb->desc);
    if (st != LUX_OK || fb->ctx == NULL)
        fail_msg("lux_init(%dx%d, format %d, numeric %d) = %d (%s), expected LUX_OK", w, h, (int)format,
                 (int)numeric, (int)st, lux_status_string(st));
    return fb->ctx;
}

lux_context *tu_open(tu_fb *fb, int w, int h)
{
    return tu_open_fmt(fb, w, h, LUX_RGBA8888, tu_numeric);
}

/* projection = p (already applied to the identity), then the modelview the identity */
static void projection_then_modelview(lux_context *ctx, int ortho, const float p[6])
{
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    if (ortho) lux_orthof(ctx, p[0], p[1], p[2], p[3], p[4], p[5]);
    else lux_frustumf(ctx, p[0], p[1], p[2], p[3], p[4], p[5]);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
}

void tu_window_coords(lux_context *ctx, int w, int h)
{
    const float p[6] = {0.0f, (float)w, 0.0f, (float)h, -1.0f, 1.0f};
    lux_viewport(ctx, 0, 0, w, h);
    projection_then_modelview(ctx, 1, p);
}

void tu_frustum(lux_context *ctx, float l, float r, float b, float t, float n, float f)
{
    const float p[6] = {l, r, b, t, n, f};
    projection_then_modelview(ctx, 0, p);
}

const unsigned char *tu_px(const tu_fb *fb, int x, int y)
{
    int w = fb->desc.width, h = fb->desc.height;
    return fb->color.bytes + ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * 4u;
}

void tu_lit(lux_context *ctx, double px, double py, double pz, double nx, double ny, double nz,
            float front[4], float back[4])
{
    float p[4], n[3];
    p[0] = (float)px;
    p[1] = (float)py;
    p[2] = (float)pz;
    p[3] = 1.0f;
    n[0] = (float)nx;
    n[1] = (float)ny;
    n[2] = (float)nz;
    front[0] = front[1] = front[2] = front[3] = -99.0f;
    back[0] = back[1] = back[2] = back[3] = -99.0f;
    lux_lit_colorf(ctx, p, n, front, back);
}

void tu_check_rgba(const char *what, const float got[4], double r, double g, double b, double a,
                   double tol)
{
    double exp[4];
    int i, n = a >= 0 ? 4 : 3, bad = 0;
    exp[0] = r;
    exp[1] = g;
    exp[2] = b;
    exp[3] = a;
    for (i = 0; i < n; i++)
        if (!(fabs((double)got[i] - exp[i]) <= tol))
            bad = 1;
    if (bad)
        fail_msg("%s [%s]: expected (%.6f %.6f %.6f %.6f), got (%.6f %.6f %.6f %.6f), tolerance %.2g", what,
                 tu_numeric_label(), exp[0], exp[1], exp[2], exp[3], (double)got[0], (double)got[1],
                 (double)got[2], (double)got[3], tol);
}

void tu_light4(lux_context *ctx, int light, lux_enum pname, double a, double b, double c, double d)
{
    float v[4];
    v[0] = (float)a;
    v[1] = (float)b;
    v[2] = (float)c;
    v[3] = (float)d;
    lux_lightfv(ctx, (lux_enum)(LUX_LIGHT0 + light), pname, v);
}

void tu_light1(lux_context *ctx, int light, lux_enum pname, double v)
{
    lux_lightf(ctx, (lux_enum)(LUX_LIGHT0 + light), pname, (float)v);
}

void tu_mat4(lux_context *ctx, lux_enum face, lux_enum pname, double a, double b, double c, double d)
{
    float v[4];
    v[0] = (float)a;
    v[1] = (float)b;
    v[2] = (float)c;
    v[3] = (float)d;
    lux_materialfv(ctx, face, pname, v);
}

void tu_model_ambient(lux_context *ctx, double r, double g, double b, double a)
{
    float v[4];
    v[0] = (float)r;
    v[1] = (float)g;
    v[2] = (float)b;
    v[3] = (float)a;
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, v);
}

void tu_dark(lux_context *ctx)
{
    int i;
    lux_enable(ctx, LUX_LIGHTING);
    for (i = 0; i < LUX_MAX_LIGHTS; i++)
        lux_disable(ctx, (lux_enum)(LUX_LIGHT0 + i));
    tu_model_ambient(ctx, 0, 0, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0, 0, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0, 0, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 0, 0, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0, 0, 0, 1);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 0.0f);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

void tu_expect_error(lux_context *ctx, lux_enum error, const char *call)
{
    lux_enum got = lux_get_error(ctx);
    if (got != error)
        fail_msg("%s [%s]: lux_get_error() = 0x%04x (%s), expected 0x%04x (%s)", call, tu_numeric_label(),
                 got, lux_error_string(got), error, lux_error_string(error));
    got = lux_get_error(ctx);
    if (got != LUX_NO_ERROR)
        fail_msg("%s [%s]: second lux_get_error() = 0x%04x, expected LUX_NO_ERROR (the error is cleared "
                 "when read)", call, tu_numeric_label(), got);
}

double tu_q16(double v)
{
    return floor(v * 65536.0 + 0.5) / 65536.0;
}

lux_fixed tu_fx(double v)
{
    return (lux_fixed)floor(v * 65536.0 + 0.5);
}
