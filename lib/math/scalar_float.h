/* Scalar operations of the float pipeline: plain C float arithmetic. The pipeline templates in
 * lib/pipeline/ use only these names (and +, -, <, > which both number types share), so the float
 * and the fixed-point pipelines come from one source. Its twin is scalar_fixed.h. */
#ifndef LUX_MATH_SCALAR_FLOAT_H
#define LUX_MATH_SCALAR_FLOAT_H
#include <math.h>
#include "lux/lux.h"
#include "math/convert.h"

#define SCALAR float
#define TAG(name) name##_f
#define S_IS_FIXED 0
#define S_POS_FRAC 0 /* (positions are floats: no fraction bits to pass) */
#define S_C(x) ((float)(x))                       /* a constant */
#define S_INT(i) ((float)(i))
#define S_ZERO 0.0f
#define S_ONE 1.0f
#define S_ADD(a, b) ((a) + (b))
#define S_SUB(a, b) ((a) - (b))
#define S_MUL(a, b) ((a) * (b))
#define S_DIV(a, b) ((a) / (b))
#define S_MULDIV(a, b, c) ((a) * (b) / (c))
#define S_DOT3(a0, b0, a1, b1, a2, b2) ((a0) * (b0) + (a1) * (b1) + (a2) * (b2))
#define S_DOT4(a0, b0, a1, b1, a2, b2, a3, b3) ((a0) * (b0) + (a1) * (b1) + (a2) * (b2) + (a3) * (b3))
#define S_MAT4_APPLY(m, v, out)                                                                             \
    do {                                                                                                     \
        for (int r_ = 0; r_ < 4; r_++)                                                                       \
            (out)[r_] = S_DOT4((m)[r_], (v)[0], (m)[4 + r_], (v)[1], (m)[8 + r_], (v)[2], (m)[12 + r_], (v)[3]); \
    } while (0)
#define S_SQRT(a) sqrtf(a)
#define S_LENGTH3(x, y, z) sqrtf((x) * (x) + (y) * (y) + (z) * (z))
#define S_POW(x, s) lux__powf_spec(x, s)
#define S_RECIP_HI(k) (1.0f / (k))             /* a reciprocal kept for S_MUL_HI */
#define S_MUL_HI(a, r) ((a) * (r))
typedef float lux__recip_f;
/* clipping: t = d_in / (d_in - d_out) and a + t (b - a), in double */
typedef double lux__ratio_f;
#define S_RATIO(din, dout) ((double)(din) / ((double)(din) - (double)(dout)))
#define S_LERP(a, b, t) ((float)((double)(a) + (t) * ((double)(b) - (double)(a))))
#define S_ABS(a) fabsf(a)
#define S_FINITE(a) (isfinite(a))
#define S_TO_FIXED_SAT(s) lux__float_to_fixed(s)
#define S_FROM_FIXED(x) ((float)(x) * (1.0f / 65536.0f))
#define S_FROM_FLOAT_T(f) (f)
/* Round a value in [0, 1] to an integer in [0, k]; the argument is clamped first. */
#define S_TO_UNIT_INT(s, k) ((int32_t)((s) * (float)(k) + 0.5f))

/* Matrices: lux__mat_f (16 floats, lux_internal.h), built in float with the SCALAR operations. */
#define MATRIX lux__mat_f
#define MAT_SCALAR float
#define M_FROM_S(s) (s)
#define M_INT(i) S_INT(i)
#define M_ZERO S_ZERO
#define M_ONE S_ONE
#define M_ADD(a, b) S_ADD(a, b)
#define M_SUB(a, b) S_SUB(a, b)
#define M_MUL(a, b) S_MUL(a, b)
#define M_DIV(a, b) S_DIV(a, b)
#define M_MULDIV(a, b, c) S_MULDIV(a, b, c)
#define M_DOT3(a0, b0, a1, b1, a2, b2) S_DOT3(a0, b0, a1, b1, a2, b2)
#define M_ALL_FINITE(v, n) TAG(all_finite)(v, n) /* (state.inc: MAT_SCALAR is SCALAR here) */
#define M_NORMALIZE3(v) TAG(lux__normalize3)(v)
#define M_SINCOS_DEG(deg, s, c) TAG(lux__sincos_deg)(deg, s, c)
#define MAT_FROM_M(mat, w) memcpy((mat)->m, (w), sizeof(float) * 16)
#define MAT_FROM_S(mat, x) memcpy((mat)->m, (x), sizeof(float) * 16)
#define MAT_TO_S(mat, x) memcpy((x), (mat)->m, sizeof(float) * 16)
#define MAT_TO_M(mat, w) memcpy((w), (mat)->m, sizeof(float) * 16)
#define M_TO_S(w) (w)
#define MAT_MUL(out, a, b)                                                              \
    do {                                                                                 \
        for (int c_ = 0; c_ < 4; c_++) S_MAT4_APPLY((a)->m, (b)->m + 4 * c_, (out)->m + 4 * c_); \
    } while (0)
#define MAT_APPLY(mat, v, out) S_MAT4_APPLY((mat)->m, v, out)
#define MAT_APPLY3(mat, v, out)                                                                              \
    do {                                                                                                      \
        for (int r_ = 0; r_ < 3; r_++)                                                                        \
            (out)[r_] = S_DOT3((mat)->m[r_], (v)[0], (mat)->m[4 + r_], (v)[1], (mat)->m[8 + r_], (v)[2]);    \
    } while (0)

/* Unit length in place; 0 (and v unchanged) for a zero or non-finite vector. Components so large or
 * small that their squares would overflow or vanish (1e30, 1e-30) are scaled first. */
static inline int TAG(lux__normalize3)(float v[3])
{
    float len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (len2 > 1e-30f && len2 < 1e30f) {
        float inv = 1.0f / sqrtf(len2);
        v[0] *= inv; v[1] *= inv; v[2] *= inv;
        return 1;
    }
    float m = fabsf(v[0]) > fabsf(v[1]) ? fabsf(v[0]) : fabsf(v[1]);
    m = fabsf(v[2]) > m ? fabsf(v[2]) : m;
    if (!(m > 0.0f) || !isfinite(m)) return 0;
    float im = 1.0f / m, x = v[0] * im, y = v[1] * im, z = v[2] * im;
    float inv = 1.0f / sqrtf(x * x + y * y + z * z);
    v[0] = x * inv; v[1] = y * inv; v[2] = z * inv;
    return 1;
}

/* Exact at multiples of 90 degrees (cos 90 must be 0, not 6e-17: a spot cutoff of 90 includes the
 * vertices at 90 degrees, as the fixed pipeline's exact reduction does). */
static inline void TAG(lux__sincos_deg)(float deg, float *s, float *c)
{
    double d = fmod((double)deg, 360.0);
    if (d < 0) d += 360.0;
    if (d == 0.0 || d == 90.0 || d == 180.0 || d == 270.0) {
        int q = (int)(d / 90.0);
        static const float sn[4] = {0, 1, 0, -1}, cs[4] = {1, 0, -1, 0};
        *s = sn[q];
        *c = cs[q];
        return;
    }
    double r = d * (3.14159265358979323846 / 180.0);
    *s = (float)sin(r);
    *c = (float)cos(r);
}

/* x^s for x in [0, 1]; 0^0 = 1 as GL. */
static inline float lux__powf_spec(float x, float s)
{
    if (s == 0.0f) return 1.0f;
    if (x <= 0.0f) return 0.0f;
    return powf(x, s);
}
#endif
