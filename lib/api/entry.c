/* The numeric entry points: each converts its arguments to the context's number type (float or
 * S15.16) and calls that pipeline's instance of the template function. A fixed call on a float
 * context and a float call on a fixed context are converted on entry, as lux.h promises. */
#include "lux_internal.h"
#include "math/convert.h"

#ifndef LUX_NO_FLOAT
/* dst (SCALAR of the float pipeline) from fixed values, and the reverse */
static void to_f(const lux_fixed *s, float *d, int n) { for (int i = 0; i < n; i++) d[i] = lux__fixed_to_float(s[i]); }
static void to_x(const float *s, lux_fixed *d, int n) { for (int i = 0; i < n; i++) d[i] = lux__float_to_fixed(s[i]); }
/* a float matrix for a fixed context: its 24 bits kept (30 fraction bits), not rounded to S15.16 */
static void to_wide(const float *s, lux__wide *d, int n) { for (int i = 0; i < n; i++) d[i] = lux__float_to_wide(s[i]); }
#define IS_FLOAT(ctx) (!lux__is_fixed(ctx))
/* NaN would convert to a fixed 0 and pass the range checks, and a value beyond S15.16 would
 * saturate into range: state-setting float calls on a fixed context refuse both (S15.16 holds
 * -32768 .. 32767.99998; the largest float below 32768 is 32767.996) */
static int finite_all(const float *v, int n)
{
    for (int i = 0; i < n; i++) if (!(v[i] >= -32768.0f && v[i] < 32768.0f)) return 0;
    return 1;
}
#define REJECT_NONFINITE(ctx, v, n) do { if (!IS_FLOAT(ctx) && !finite_all((v), (n))) { \
        lux__error((ctx), LUX_INVALID_VALUE); return; } } while (0)
/* The ranges GL gives a light's and a material's scalars, on the float itself: rounded to S15.16
 * first, -1e-6 would pass as 0 and 90.00001 as 90 (the fixed pipeline checks them again after) */
static int scalar_in_range(lux_enum pname, float v)
{
    switch (pname) {
    case LUX_SPOT_EXPONENT: case LUX_SHININESS: return v >= 0.0f && v <= 128.0f;
    case LUX_SPOT_CUTOFF: return (v >= 0.0f && v <= 90.0f) || v == 180.0f;
    case LUX_CONSTANT_ATTENUATION: case LUX_LINEAR_ATTENUATION: case LUX_QUADRATIC_ATTENUATION: return v >= 0.0f;
    default: return 1;
    }
}
#define REJECT_OUT_OF_RANGE(ctx, pname, v) do { if (!IS_FLOAT(ctx) && !scalar_in_range((pname), (v)[0])) { \
        lux__error((ctx), LUX_INVALID_VALUE); return; } } while (0)
#endif

/* S15.16 values as the fixed pipeline's construction values (30 fraction bits), exact */
static void widen(const lux_fixed *m, lux__wide *w, int n) { for (int i = 0; i < n; i++) w[i] = lux__wide_from_fixed(m[i]); }
#define W(x) lux__wide_from_fixed(x)

#ifndef LUX_NO_FLOAT
/* A getter of the other number type runs into a temporary; converted into the caller's array only
 * when it did not fail (GL: a failing call writes nothing). The first error still sticks. */
static lux_enum error_aside(lux_context *ctx)
{
    lux_enum e = ctx->error;
    ctx->error = LUX_NO_ERROR;
    return e;
}
static int error_back(lux_context *ctx, lux_enum before)
{
    int ok = ctx->error == LUX_NO_ERROR;
    if (before != LUX_NO_ERROR) ctx->error = before;
    return ok;
}
/* get writes tmp_ (16 of type), convert copies it out */
#define GET_CONVERTED(ctx, type, get, convert) do { \
        type tmp_[16] = {0}; lux_enum e_ = error_aside(ctx); get; if (error_back(ctx, e_)) convert; } while (0)
#endif

/* Values a light, light-model or material parameter takes (0: an unknown name, rejected later). */
static int light_count(lux_enum p)
{
    switch (p) {
    case LUX_AMBIENT: case LUX_DIFFUSE: case LUX_SPECULAR: case LUX_POSITION: return 4;
    case LUX_SPOT_DIRECTION: return 3;
    case LUX_SPOT_EXPONENT: case LUX_SPOT_CUTOFF: case LUX_CONSTANT_ATTENUATION: case LUX_LINEAR_ATTENUATION:
    case LUX_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
    }
}
static int model_count(lux_enum p)
{
    return p == LUX_LIGHT_MODEL_AMBIENT ? 4 : (p == LUX_LIGHT_MODEL_LOCAL_VIEWER || p == LUX_LIGHT_MODEL_TWO_SIDE) ? 1 : 0;
}
static int material_count(lux_enum p)
{
    switch (p) {
    case LUX_AMBIENT: case LUX_DIFFUSE: case LUX_SPECULAR: case LUX_EMISSION: case LUX_AMBIENT_AND_DIFFUSE: return 4;
    case LUX_SHININESS: return 1;
    default: return 0;
    }
}

/* ---- fixed entry points ---- */

#ifndef LUX_NO_FLOAT
#define DISPATCH_X(ctx, n, src, call_f, call_x) do { \
        if (IS_FLOAT(ctx)) { float f_[16] = {0}; to_f((src), f_, (n)); call_f; } else { call_x; } } while (0)
#else
#define DISPATCH_X(ctx, n, src, call_f, call_x) do { (void)(src); call_x; } while (0)
#endif

void lux_clear_colorx(lux_context *ctx, lux_fixed r, lux_fixed g, lux_fixed b, lux_fixed a)
{
    LUX__CHECK(ctx);
    lux_fixed v[4] = {r, g, b, a};
    DISPATCH_X(ctx, 4, v, lux__clear_color_f(ctx, f_), lux__clear_color_x(ctx, v));
}

void lux_clear_depthx(lux_context *ctx, lux_fixed d)
{
    LUX__CHECK(ctx);
    DISPATCH_X(ctx, 1, &d, lux__clear_depth_f(ctx, f_[0]), lux__clear_depth_x(ctx, d));
}

void lux_load_identity(lux_context *ctx)
{
    LUX__CHECK(ctx);
    lux_fixed none = 0;
    DISPATCH_X(ctx, 0, &none, lux__load_identity_f(ctx), lux__load_identity_x(ctx));
}

void lux_push_matrix(lux_context *ctx)
{
    LUX__CHECK(ctx);
    lux_fixed none = 0;
    DISPATCH_X(ctx, 0, &none, lux__push_matrix_f(ctx), lux__push_matrix_x(ctx));
}

void lux_pop_matrix(lux_context *ctx)
{
    LUX__CHECK(ctx);
    lux_fixed none = 0;
    DISPATCH_X(ctx, 0, &none, lux__pop_matrix_f(ctx), lux__pop_matrix_x(ctx));
}

void lux_matrix_mode(lux_context *ctx, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (mode != LUX_MODELVIEW && mode != LUX_PROJECTION) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    ctx->matrix_mode = mode;
}

void lux_load_matrixx(lux_context *ctx, const lux_fixed m[16])
{
    LUX__CHECK(ctx);
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    DISPATCH_X(ctx, 16, m, lux__load_matrix_f(ctx, f_), lux__wide w[16]; widen(m, w, 16); lux__load_matrix_x(ctx, w));
}

void lux_mult_matrixx(lux_context *ctx, const lux_fixed m[16])
{
    LUX__CHECK(ctx);
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    DISPATCH_X(ctx, 16, m, lux__mult_matrix_f(ctx, f_), lux__wide w[16]; widen(m, w, 16); lux__mult_matrix_x(ctx, w));
}

void lux_translatex(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z)
{
    LUX__CHECK(ctx);
    lux_fixed v[3] = {x, y, z};
    DISPATCH_X(ctx, 3, v, lux__translate_f(ctx, f_[0], f_[1], f_[2]), lux__translate_x(ctx, W(x), W(y), W(z)));
}

void lux_rotatex(lux_context *ctx, lux_fixed deg, lux_fixed x, lux_fixed y, lux_fixed z)
{
    LUX__CHECK(ctx);
    lux_fixed v[4] = {deg, x, y, z};
    DISPATCH_X(ctx, 4, v, lux__rotate_f(ctx, f_[0], f_[1], f_[2], f_[3]), lux__rotate_x(ctx, deg, W(x), W(y), W(z)));
}

void lux_scalex(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z)
{
    LUX__CHECK(ctx);
    lux_fixed v[3] = {x, y, z};
    DISPATCH_X(ctx, 3, v, lux__scale_f(ctx, f_[0], f_[1], f_[2]), lux__scale_x(ctx, W(x), W(y), W(z)));
}

void lux_frustumx(lux_context *ctx, lux_fixed l, lux_fixed r, lux_fixed b, lux_fixed t, lux_fixed n, lux_fixed f)
{
    LUX__CHECK(ctx);
    lux_fixed v[6] = {l, r, b, t, n, f};
    DISPATCH_X(ctx, 6, v, lux__frustum_f(ctx, f_), lux__wide w[6]; widen(v, w, 6); lux__frustum_x(ctx, w));
}

void lux_orthox(lux_context *ctx, lux_fixed l, lux_fixed r, lux_fixed b, lux_fixed t, lux_fixed n, lux_fixed f)
{
    LUX__CHECK(ctx);
    lux_fixed v[6] = {l, r, b, t, n, f};
    DISPATCH_X(ctx, 6, v, lux__ortho_f(ctx, f_), lux__wide w[6]; widen(v, w, 6); lux__ortho_x(ctx, w));
}

void lux_perspectivex(lux_context *ctx, lux_fixed fovy, lux_fixed aspect, lux_fixed zn, lux_fixed zf)
{
    LUX__CHECK(ctx);
    lux_fixed v[4] = {fovy, aspect, zn, zf};
    DISPATCH_X(ctx, 4, v, lux__perspective_f(ctx, f_[0], f_[1], f_[2], f_[3]), lux__perspective_x(ctx, fovy, W(aspect), W(zn), W(zf)));
}

void lux_look_atx(lux_context *ctx, lux_fixed ex, lux_fixed ey, lux_fixed ez, lux_fixed cx, lux_fixed cy,
                  lux_fixed cz, lux_fixed ux, lux_fixed uy, lux_fixed uz)
{
    LUX__CHECK(ctx);
    lux_fixed v[9] = {ex, ey, ez, cx, cy, cz, ux, uy, uz};
    DISPATCH_X(ctx, 9, v, lux__look_at_f(ctx, f_), lux__wide w[9]; widen(v, w, 9); lux__look_at_x(ctx, w));
}

void lux_get_matrixx(lux_context *ctx, lux_enum which, lux_fixed m[16])
{
    LUX__OUTSIDE_BEGIN(ctx); /* GL: INVALID_OPERATION between begin and end */
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
#ifndef LUX_NO_FLOAT
    if (IS_FLOAT(ctx)) { GET_CONVERTED(ctx, float, lux__get_matrix_f(ctx, which, tmp_), to_x(tmp_, m, 16)); return; }
#endif
    lux__get_matrix_x(ctx, which, m);
}

void lux_lightx(lux_context *ctx, lux_enum light, lux_enum pname, lux_fixed param)
{
    LUX__CHECK(ctx);
    if (light_count(pname) != 1) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux_lightxv(ctx, light, pname, &param);
}

void lux_lightxv(lux_context *ctx, lux_enum light, lux_enum pname, const lux_fixed *p)
{
    LUX__CHECK(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_fixed v[4] = {0};
    memcpy(v, p, sizeof(lux_fixed) * (size_t)light_count(pname));
    DISPATCH_X(ctx, 4, v, lux__light_f(ctx, light, pname, f_), lux__light_x(ctx, light, pname, v));
}

void lux_get_lightxv(lux_context *ctx, lux_enum light, lux_enum pname, lux_fixed *p)
{
    LUX__OUTSIDE_BEGIN(ctx); /* GL: INVALID_OPERATION between begin and end */
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
#ifndef LUX_NO_FLOAT
    if (IS_FLOAT(ctx)) { GET_CONVERTED(ctx, float, lux__get_light_f(ctx, light, pname, tmp_), to_x(tmp_, p, light_count(pname))); return; }
#endif
    lux__get_light_x(ctx, light, pname, p);
}

void lux_light_modelx(lux_context *ctx, lux_enum pname, lux_fixed param)
{
    LUX__CHECK(ctx);
    if (model_count(pname) != 1) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux_light_modelxv(ctx, pname, &param);
}

void lux_light_modelxv(lux_context *ctx, lux_enum pname, const lux_fixed *p)
{
    LUX__CHECK(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_fixed v[4] = {0};
    memcpy(v, p, sizeof(lux_fixed) * (size_t)model_count(pname));
    DISPATCH_X(ctx, 4, v, lux__light_model_f(ctx, pname, f_), lux__light_model_x(ctx, pname, v));
}

void lux_materialx(lux_context *ctx, lux_enum face, lux_enum pname, lux_fixed param)
{
    LUX__CHECK(ctx);
    if (material_count(pname) != 1) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux_materialxv(ctx, face, pname, &param);
}

void lux_materialxv(lux_context *ctx, lux_enum face, lux_enum pname, const lux_fixed *p)
{
    LUX__CHECK(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_fixed v[4] = {0};
    memcpy(v, p, sizeof(lux_fixed) * (size_t)material_count(pname));
    DISPATCH_X(ctx, 4, v, lux__material_f(ctx, face, pname, f_), lux__material_x(ctx, face, pname, v));
}

void lux_get_materialxv(lux_context *ctx, lux_enum face, lux_enum pname, lux_fixed *p)
{
    LUX__OUTSIDE_BEGIN(ctx); /* GL: INVALID_OPERATION between begin and end */
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
#ifndef LUX_NO_FLOAT
    if (IS_FLOAT(ctx)) { GET_CONVERTED(ctx, float, lux__get_material_f(ctx, face, pname, tmp_), to_x(tmp_, p, material_count(pname))); return; }
#endif
    lux__get_material_x(ctx, face, pname, p);
}

void lux_normal3x(lux_context *ctx, lux_fixed nx, lux_fixed ny, lux_fixed nz)
{
    LUX__CHECK(ctx);
    lux_fixed v[3] = {nx, ny, nz};
    DISPATCH_X(ctx, 3, v, lux__normal_f(ctx, f_), lux__normal_x(ctx, v));
}

void lux_color4x(lux_context *ctx, lux_fixed r, lux_fixed g, lux_fixed b, lux_fixed a)
{
    LUX__CHECK(ctx);
    lux_fixed v[4] = {r, g, b, a};
    DISPATCH_X(ctx, 4, v, lux__color_f(ctx, f_), lux__color_x(ctx, v));
}

void lux_color4ub(lux_context *ctx, uint8_t r, uint8_t g, uint8_t b, uint8_t a)
{
    /* c / 255 in S15.16, rounded: exact enough that 255 maps to 1.0 */
    lux_color4x(ctx, (lux_fixed)((r * 65536 + 127) / 255), (lux_fixed)((g * 65536 + 127) / 255),
                (lux_fixed)((b * 65536 + 127) / 255), (lux_fixed)((a * 65536 + 127) / 255));
}

void lux_vertex4x(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z, lux_fixed w)
{
    LUX__CHECK(ctx);
    lux_fixed v[4] = {x, y, z, w};
    DISPATCH_X(ctx, 4, v, lux__vertex_f(ctx, f_, 0), lux__vertex_x(ctx, v, 16));
}

void lux_vertex3x(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z) { lux_vertex4x(ctx, x, y, z, LUX_FIXED_ONE); }

void lux_lit_colorx(lux_context *ctx, const lux_fixed position[4], const lux_fixed normal[3], lux_fixed front[4],
                    lux_fixed back[4])
{
    LUX__CHECK(ctx);
    if (!position || !normal) { lux__error(ctx, LUX_INVALID_VALUE); return; }
#ifndef LUX_NO_FLOAT
    if (IS_FLOAT(ctx)) {
        float p[4], n[3], fr[4], bk[4];
        to_f(position, p, 4); to_f(normal, n, 3);
        lux__lit_color_f(ctx, p, n, fr, bk);
        if (front) to_x(fr, front, 4);
        if (back) to_x(bk, back, 4);
        return;
    }
#endif
    lux__lit_color_x(ctx, position, normal, front, back);
}

/* ---- float entry points ---- */
#ifndef LUX_NO_FLOAT

#define DISPATCH_F(ctx, n, src, call_f, call_x) do { \
        if (IS_FLOAT(ctx)) { call_f; } else { lux_fixed x_[16] = {0}; to_x((src), x_, (n)); call_x; } } while (0)
/* the same for the matrix builders: a fixed context takes their values as construction values
 * (w_, 30 fraction bits: a float keeps its 24 bits), angles as S15.16 (x_) */
#define DISPATCH_FW(ctx, n, src, call_f, call_x) do { \
        if (IS_FLOAT(ctx)) { call_f; } else { lux_fixed x_[16] = {0}; lux__wide w_[16] = {0}; \
            to_x((src), x_, (n)); to_wide((src), w_, (n)); call_x; } } while (0)

void lux_clear_color(lux_context *ctx, float r, float g, float b, float a)
{
    LUX__CHECK(ctx);
    float v[4] = {r, g, b, a};
    DISPATCH_F(ctx, 4, v, lux__clear_color_f(ctx, v), lux__clear_color_x(ctx, x_));
}

void lux_clear_depth(lux_context *ctx, float d)
{
    LUX__CHECK(ctx);
    DISPATCH_F(ctx, 1, &d, lux__clear_depth_f(ctx, d), lux__clear_depth_x(ctx, x_[0]));
}

/* m loaded (load 1) or multiplied onto the current matrix; a fixed context keeps its 24 bits */
static void matrix_f(lux_context *ctx, const float m[16], int load)
{
    LUX__CHECK(ctx);
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    REJECT_NONFINITE(ctx, m, 16);
    if (IS_FLOAT(ctx)) {
        if (load) lux__load_matrix_f(ctx, m);
        else lux__mult_matrix_f(ctx, m);
        return;
    }
    lux__wide w[16];
    to_wide(m, w, 16);
    if (load) lux__load_matrix_x(ctx, w);
    else lux__mult_matrix_x(ctx, w);
}

void lux_load_matrixf(lux_context *ctx, const float m[16]) { matrix_f(ctx, m, 1); }

void lux_mult_matrixf(lux_context *ctx, const float m[16]) { matrix_f(ctx, m, 0); }

void lux_translatef(lux_context *ctx, float x, float y, float z)
{
    LUX__CHECK(ctx);
    float v[3] = {x, y, z};
    REJECT_NONFINITE(ctx, v, 3);
    DISPATCH_FW(ctx, 3, v, lux__translate_f(ctx, x, y, z), lux__translate_x(ctx, w_[0], w_[1], w_[2]));
}

void lux_rotatef(lux_context *ctx, float deg, float x, float y, float z)
{
    LUX__CHECK(ctx);
    float v[4] = {deg, x, y, z};
    REJECT_NONFINITE(ctx, v, 4);
    DISPATCH_FW(ctx, 4, v, lux__rotate_f(ctx, deg, x, y, z), lux__rotate_x(ctx, x_[0], w_[1], w_[2], w_[3]));
}

void lux_scalef(lux_context *ctx, float x, float y, float z)
{
    LUX__CHECK(ctx);
    float v[3] = {x, y, z};
    REJECT_NONFINITE(ctx, v, 3);
    DISPATCH_FW(ctx, 3, v, lux__scale_f(ctx, x, y, z), lux__scale_x(ctx, w_[0], w_[1], w_[2]));
}

void lux_frustumf(lux_context *ctx, float l, float r, float b, float t, float n, float f)
{
    LUX__CHECK(ctx);
    float v[6] = {l, r, b, t, n, f};
    REJECT_NONFINITE(ctx, v, 6);
    DISPATCH_FW(ctx, 6, v, lux__frustum_f(ctx, v), lux__frustum_x(ctx, w_));
}

void lux_orthof(lux_context *ctx, float l, float r, float b, float t, float n, float f)
{
    LUX__CHECK(ctx);
    float v[6] = {l, r, b, t, n, f};
    REJECT_NONFINITE(ctx, v, 6);
    DISPATCH_FW(ctx, 6, v, lux__ortho_f(ctx, v), lux__ortho_x(ctx, w_));
}

void lux_perspectivef(lux_context *ctx, float fovy, float aspect, float zn, float zf)
{
    LUX__CHECK(ctx);
    float v[4] = {fovy, aspect, zn, zf};
    REJECT_NONFINITE(ctx, v, 4);
    DISPATCH_FW(ctx, 4, v, lux__perspective_f(ctx, fovy, aspect, zn, zf), lux__perspective_x(ctx, x_[0], w_[1], w_[2], w_[3]));
}

void lux_look_atf(lux_context *ctx, float ex, float ey, float ez, float cx, float cy, float cz, float ux, float uy,
                  float uz)
{
    LUX__CHECK(ctx);
    float v[9] = {ex, ey, ez, cx, cy, cz, ux, uy, uz};
    REJECT_NONFINITE(ctx, v, 9);
    DISPATCH_FW(ctx, 9, v, lux__look_at_f(ctx, v), lux__look_at_x(ctx, w_));
}

void lux_get_matrixf(lux_context *ctx, lux_enum which, float m[16])
{
    LUX__OUTSIDE_BEGIN(ctx); /* GL: INVALID_OPERATION between begin and end */
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (IS_FLOAT(ctx)) { lux__get_matrix_f(ctx, which, m); return; }
    GET_CONVERTED(ctx, lux_fixed, lux__get_matrix_x(ctx, which, tmp_), to_f(tmp_, m, 16));
}

void lux_lightf(lux_context *ctx, lux_enum light, lux_enum pname, float param)
{
    LUX__CHECK(ctx);
    if (light_count(pname) != 1) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux_lightfv(ctx, light, pname, &param);
}

void lux_lightfv(lux_context *ctx, lux_enum light, lux_enum pname, const float *p)
{
    LUX__CHECK(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    float v[4] = {0};
    memcpy(v, p, sizeof(float) * (size_t)light_count(pname));
    REJECT_NONFINITE(ctx, v, light_count(pname));
    REJECT_OUT_OF_RANGE(ctx, pname, v);
    /* range checks are the pipeline's, but a float outside S15.16 must not saturate into range */
    DISPATCH_F(ctx, 4, v, lux__light_f(ctx, light, pname, v), lux__light_x(ctx, light, pname, x_));
}

void lux_get_lightfv(lux_context *ctx, lux_enum light, lux_enum pname, float *p)
{
    LUX__OUTSIDE_BEGIN(ctx); /* GL: INVALID_OPERATION between begin and end */
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (IS_FLOAT(ctx)) { lux__get_light_f(ctx, light, pname, p); return; }
    GET_CONVERTED(ctx, lux_fixed, lux__get_light_x(ctx, light, pname, tmp_), to_f(tmp_, p, light_count(pname)));
}

void lux_light_modelf(lux_context *ctx, lux_enum pname, float param)
{
    LUX__CHECK(ctx);
    if (model_count(pname) != 1) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux_light_modelfv(ctx, pname, &param);
}

void lux_light_modelfv(lux_context *ctx, lux_enum pname, const float *p)
{
    LUX__CHECK(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    float v[4] = {0};
    memcpy(v, p, sizeof(float) * (size_t)model_count(pname));
    REJECT_NONFINITE(ctx, v, model_count(pname));
    DISPATCH_F(ctx, 4, v, lux__light_model_f(ctx, pname, v), lux__light_model_x(ctx, pname, x_));
}

void lux_materialf(lux_context *ctx, lux_enum face, lux_enum pname, float param)
{
    LUX__CHECK(ctx);
    if (material_count(pname) != 1) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux_materialfv(ctx, face, pname, &param);
}

void lux_materialfv(lux_context *ctx, lux_enum face, lux_enum pname, const float *p)
{
    LUX__CHECK(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    float v[4] = {0};
    memcpy(v, p, sizeof(float) * (size_t)material_count(pname));
    REJECT_NONFINITE(ctx, v, material_count(pname));
    REJECT_OUT_OF_RANGE(ctx, pname, v);
    DISPATCH_F(ctx, 4, v, lux__material_f(ctx, face, pname, v), lux__material_x(ctx, face, pname, x_));
}

void lux_get_materialfv(lux_context *ctx, lux_enum face, lux_enum pname, float *p)
{
    LUX__OUTSIDE_BEGIN(ctx); /* GL: INVALID_OPERATION between begin and end */
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (IS_FLOAT(ctx)) { lux__get_material_f(ctx, face, pname, p); return; }
    GET_CONVERTED(ctx, lux_fixed, lux__get_material_x(ctx, face, pname, tmp_), to_f(tmp_, p, material_count(pname)));
}

void lux_normal3f(lux_context *ctx, float nx, float ny, float nz)
{
    LUX__CHECK(ctx);
    float v[3] = {nx, ny, nz};
    DISPATCH_F(ctx, 3, v, lux__normal_f(ctx, v), lux__normal_x(ctx, x_));
}
void lux_normal3fv(lux_context *ctx, const float n[3])
{
    if (!n) { LUX__CHECK(ctx); lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_normal3f(ctx, n[0], n[1], n[2]);
}

void lux_color4f(lux_context *ctx, float r, float g, float b, float a)
{
    LUX__CHECK(ctx);
    float v[4] = {r, g, b, a};
    DISPATCH_F(ctx, 4, v, lux__color_f(ctx, v), lux__color_x(ctx, x_));
}
void lux_color3f(lux_context *ctx, float r, float g, float b) { lux_color4f(ctx, r, g, b, 1.0f); }
void lux_color3fv(lux_context *ctx, const float c[3])
{
    if (!c) { LUX__CHECK(ctx); lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_color4f(ctx, c[0], c[1], c[2], 1.0f);
}
void lux_color4fv(lux_context *ctx, const float c[4])
{
    if (!c) { LUX__CHECK(ctx); lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_color4f(ctx, c[0], c[1], c[2], c[3]);
}

void lux_vertex4f(lux_context *ctx, float x, float y, float z, float w)
{
    LUX__CHECK(ctx);
    float v[4] = {x, y, z, w};
    if (IS_FLOAT(ctx)) { lux__vertex_f(ctx, v, 0); return; }
    lux_fixed b[4];
    int frac = lux__float_to_block(v, b); /* keeps the float's bits (up to 30 fraction bits) */
    lux__vertex_x(ctx, b, frac);
}
void lux_vertex2f(lux_context *ctx, float x, float y) { lux_vertex4f(ctx, x, y, 0.0f, 1.0f); }
void lux_vertex3f(lux_context *ctx, float x, float y, float z) { lux_vertex4f(ctx, x, y, z, 1.0f); }
void lux_vertex3fv(lux_context *ctx, const float v[3])
{
    if (!v) { LUX__CHECK(ctx); lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_vertex4f(ctx, v[0], v[1], v[2], 1.0f);
}
void lux_vertex4fv(lux_context *ctx, const float v[4])
{
    if (!v) { LUX__CHECK(ctx); lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux_vertex4f(ctx, v[0], v[1], v[2], v[3]);
}

void lux_lit_colorf(lux_context *ctx, const float position[4], const float normal[3], float front[4], float back[4])
{
    LUX__CHECK(ctx);
    if (!position || !normal) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (IS_FLOAT(ctx)) { lux__lit_color_f(ctx, position, normal, front, back); return; }
    lux_fixed p[4], n[3], fr[4], bk[4];
    to_x(position, p, 4); to_x(normal, n, 3);
    lux__lit_color_x(ctx, p, n, fr, bk);
    if (front) to_f(fr, front, 4);
    if (back) to_f(bk, back, 4);
}
#endif /* LUX_NO_FLOAT */
