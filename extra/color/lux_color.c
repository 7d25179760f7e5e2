/* lux_color: colour models, mixing, filters, material presets (lux_color_tmpl.h, instantiated for
 * fixed and float point here) and colour vision deficiency simulation. See include/lux/color.h. */
#include "lux/color.h"

#include <math.h>

/* ---------------------------------------------------------------------------------------------
 * S15.16 helpers: products and quotients through 64 bits, rounded to nearest (half away from 0)
 * ------------------------------------------------------------------------------------------- */
static lux_fixed fx_sat(int64_t v)
{
    return (lux_fixed)(v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : v);
}

static lux_fixed fx_mul(lux_fixed a, lux_fixed b)
{
    int64_t p = (int64_t)a * b;
    return fx_sat(p >= 0 ? (p + 0x8000) >> 16 : -((-p + 0x8000) >> 16));
}

static lux_fixed fx_div(lux_fixed a, lux_fixed b)
{
    int64_t n = (int64_t)a * 65536, d = b, q;
    int neg = (n < 0) != (d < 0);
    if (d == 0)
        return a >= 0 ? INT32_MAX : INT32_MIN;
    n = n < 0 ? -n : n;
    d = d < 0 ? -d : d;
    q = (n + d / 2) / d;
    return fx_sat(neg ? -q : q);
}

static lux_fixed fx_clamp01(lux_fixed x)
{
    return x < 0 ? 0 : x > LUX_FIXED_ONE ? LUX_FIXED_ONE : x;
}

static lux_fixed fx_wrap360(lux_fixed h)
{
    const lux_fixed turn = 360 * LUX_FIXED_ONE; /* 23592960: fits S15.16 */
    lux_fixed r = h % turn;
    return r < 0 ? r + turn : r;
}

static lux_fixed fx_ramp_t(lux_fixed v, lux_fixed lo, lux_fixed hi)
{
    int64_t num = (int64_t)v - lo, den = (int64_t)hi - lo;
    if (den == 0)
        return 0;
    if (den < 0) {
        num = -num;
        den = -den;
    }
    if (num <= 0)
        return 0;
    if (num >= den)
        return LUX_FIXED_ONE;
    return (lux_fixed)((num * 65536 + den / 2) / den);
}

static lux_fixed fx_lerp_hue(lux_fixed t, lux_fixed a, lux_fixed b)
{
    const int64_t turn = 360 * (int64_t)LUX_FIXED_ONE;
    int64_t d = (int64_t)b - a, h = a + (d * t + (d >= 0 ? 0x8000 : -0x8000)) / 65536;
    h %= turn;
    return (lux_fixed)(h < 0 ? h + turn : h);
}

#define CT lux_fixed
#define CMTL lux_material_presetx
#define PUB(name) lux_color_##name##x
#define TAG(name) name##_x
#define CK(x) LUX_FX(x)
#define CMUL(a, b) fx_mul(a, b)
#define CDIV(a, b) fx_div(a, b)
#define CMULI(a, i) ((a) * (i))
#define CDIVI(a, i) ((lux_fixed)(((a) + (i) / 2) / (i)))
#define CFLOORI(x) ((int)((x) >> 16))
#define CFROMI(i) ((lux_fixed)(i) * LUX_FIXED_ONE)
#define CCLAMP01(x) fx_clamp01(x)
#define CWRAP360(h) fx_wrap360(h)
#define CRAMP_T(v, lo, hi) fx_ramp_t(v, lo, hi)
#define CLERP_HUE(t, a, b) fx_lerp_hue(t, a, b)
#include "lux_color_tmpl.h"

#ifndef LUX_NO_FLOAT
/* ---------------------------------------------------------------------------------------------
 * float helpers
 * ------------------------------------------------------------------------------------------- */
static float fl_clamp01(float x)
{
    return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; /* NaN fails x > 0: 0 */
}

static float fl_wrap360(float h)
{
    float r;
    if (!isfinite(h))
        return 0.0f;
    r = h - 360.0f * floorf(h / 360.0f);
    return r >= 360.0f || r < 0.0f ? 0.0f : r;
}

static float fl_ramp_t(float v, float lo, float hi)
{
    if (hi == lo)
        return 0.0f;
    return fl_clamp01((v - lo) / (hi - lo));
}

static float fl_lerp_hue(float t, float a, float b)
{
    return fl_wrap360(a + t * (b - a));
}

#define CT float
#define CMTL lux_material_presetf
#define PUB(name) lux_color_##name##f
#define TAG(name) name##_f
#define CK(x) ((float)(x))
#define CMUL(a, b) ((a) * (b))
#define CDIV(a, b) ((a) / (b))
#define CMULI(a, i) ((a) * (float)(i))
#define CDIVI(a, i) ((a) / (float)(i))
#define CFLOORI(x) ((int)floorf(x))
#define CFROMI(i) ((float)(i))
#define CCLAMP01(x) fl_clamp01(x)
#define CWRAP360(h) fl_wrap360(h)
#define CRAMP_T(v, lo, hi) fl_ramp_t(v, lo, hi)
#define CLERP_HUE(t, a, b) fl_lerp_hue(t, a, b)
#include "lux_color_tmpl.h"

/* ---------------------------------------------------------------------------------------------
 * Colour vision deficiency (Machado, Oliveira & Fernandes 2009, severity 1.0 matrices, row-major,
 * applied to linear RGB)
 * ------------------------------------------------------------------------------------------- */
static const float machado_1_0[3][9] = {
    /* protanopia */
    {0.152286f, 1.052583f, -0.204868f, 0.114503f, 0.786281f, 0.099216f, -0.003882f, -0.048116f,
     1.051998f},
    /* deuteranopia */
    {0.367322f, 0.860646f, -0.227968f, 0.280085f, 0.672501f, 0.047413f, -0.011820f, 0.042940f,
     0.968881f},
    /* tritanopia */
    {1.255528f, -0.076749f, -0.178779f, -0.078411f, 0.930809f, 0.147602f, 0.004733f, 0.691367f,
     0.303900f},
};

float lux_color_srgb_to_linearf(float c)
{
    c = fl_clamp01(c);
    return c <= 0.04045f ? c / 12.92f : powf((c + 0.055f) / 1.055f, 2.4f);
}

float lux_color_linear_to_srgbf(float c)
{
    c = fl_clamp01(c);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * powf(c, 1.0f / 2.4f) - 0.055f;
}

int lux_color_cvd_matrixf(lux_cvd type, float severity, float m[9])
{
    int i;
    if (!m || type < LUX_CVD_PROTANOPIA || type > LUX_CVD_TRITANOPIA || !(severity >= 0.0f) ||
        !(severity <= 1.0f))
        return -1;
    for (i = 0; i < 9; i++) {
        float identity = (i % 4 == 0) ? 1.0f : 0.0f;
        /* (1 - s) I + s M: exactly I at s = 0 and exactly the paper's M at s = 1 */
        m[i] = (1.0f - severity) * identity + severity * machado_1_0[type - 1][i];
    }
    return 0;
}

int lux_color_cvd_rgba8(lux_cvd type, float severity, const uint8_t *src, int src_stride,
                        uint8_t *dst, int dst_stride, int width, int height)
{
    float m[9], lin[256];
    int x, y, i;
    if (!src || !dst || width < 1 || height < 1 || width > INT32_MAX / 4)
        return -1;
    if (src_stride == 0)
        src_stride = 4 * width;
    if (dst_stride == 0)
        dst_stride = 4 * width;
    if (src_stride < 4 * width || dst_stride < 4 * width)
        return -1;
    if (lux_color_cvd_matrixf(type, severity, m) != 0)
        return -1;
    for (i = 0; i < 256; i++)
        lin[i] = lux_color_srgb_to_linearf((float)i / 255.0f);
    for (y = 0; y < height; y++) {
        const uint8_t *s = src + (size_t)y * (size_t)src_stride;
        uint8_t *d = dst + (size_t)y * (size_t)dst_stride;
        for (x = 0; x < width; x++, s += 4, d += 4) {
            float r = lin[s[0]], g = lin[s[1]], b = lin[s[2]], out[3];
            uint8_t a = s[3];
            for (i = 0; i < 3; i++) {
                float c = m[3 * i] * r + m[3 * i + 1] * g + m[3 * i + 2] * b;
                out[i] = lux_color_linear_to_srgbf(c) * 255.0f + 0.5f;
            }
            for (i = 0; i < 3; i++)
                d[i] = (uint8_t)out[i];
            d[3] = a;
        }
    }
    return 0;
}
#endif /* LUX_NO_FLOAT */
