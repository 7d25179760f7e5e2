/* Scalar operations of the fixed-point pipeline: S15.16 lux_fixed, integer code only (see
 * fixed.h for rounding and saturation). The twin of scalar_float.h: the same names. */
#ifndef LUX_MATH_SCALAR_FIXED_H
#define LUX_MATH_SCALAR_FIXED_H
#include "math/fixed.h"
#include "math/fixed_matrix.h"
#include "math/convert.h"

#define SCALAR lux_fixed
#define TAG(name) name##_x
#define S_IS_FIXED 1
#define S_POS_FRAC 16 /* an S15.16 position's fraction bits (a float one may keep more: process_vertex) */
#define S_C(x) LUX_FX(x)                          /* a constant, folded at compile time */
#define S_INT(i) ((lux_fixed)((i) * 65536))
#define S_ZERO 0
#define S_ONE LUX_FIXED_ONE
/* sums that can leave the range (extreme inputs) saturate instead of overflowing */
#define S_ADD(a, b) lux__fx_add(a, b)
#define S_SUB(a, b) lux__fx_sub(a, b)
#define S_MUL(a, b) lux__fx_mul(a, b)
#define S_DIV(a, b) lux__fx_div(a, b)
#define S_MULDIV(a, b, c) lux__fx_muldiv(a, b, c)
#define S_DOT3(a0, b0, a1, b1, a2, b2) lux__fx_dot3(a0, b0, a1, b1, a2, b2)
#define S_DOT4(a0, b0, a1, b1, a2, b2, a3, b3) lux__fx_dot4(a0, b0, a1, b1, a2, b2, a3, b3)
#define S_SQRT(a) lux__fx_sqrt(a)
#define S_LENGTH3(x, y, z) lux__fx_length3(x, y, z)
#define S_POW(x, s) lux__fx_pow(x, s)
/* 1/k kept with 30 fraction bits: an S15.16 1/k would keep only 6 bits of 1/10000 */
#define S_RECIP_HI(k) lux__fx_recip_hi(k)
#define S_MUL_HI(a, r) lux__fx_mul_hi(a, r)
typedef int64_t lux__recip_x;
/* clipping: t = d_in / (d_in - d_out) in Q2.30 (d_in >= 0 > d_out, so 0 <= t < 1) */
typedef int64_t lux__ratio_x;
#define S_RATIO(din, dout) lux__fx_ratio(din, dout)
#define S_LERP(a, b, t) lux__fx_lerp(a, b, t)
#define S_ABS(a) ((a) < 0 ? -(a) : (a))
#define S_FINITE(a) ((void)(a), 1)
#define S_TO_FIXED_SAT(s) (s)
#define S_FROM_FIXED(x) (x)
#define S_FROM_FLOAT_T(f) lux__float_to_fixed(f)
#define S_TO_UNIT_INT(s, k) lux__fx_to_unit_int(s, k)

/* Matrices (fixed_matrix.h): per-column block floating point, built from lux__wide values (30
 * fraction bits) so that a rotation or a look-at keeps 30 bits, not the 16 of its S15.16 inputs. */
#define MATRIX lux__mat_x
#define MAT_SCALAR lux__wide
#define M_FROM_S(s) lux__wide_from_fixed(s)      /* S15.16 -> 30 fraction bits, exact */
#define M_INT(i) ((lux__wide)(i) * LUX__WIDE_ONE)
#define M_ZERO ((lux__wide)0)
#define M_ONE LUX__WIDE_ONE
/* plain sums: the values summed stay under 2^61 (entries under 2^45, products of two under 2^60);
 * only a dot product's terms can saturate (M_DOT3 saturates its sum too) */
#define M_ADD(a, b) ((a) + (b))
#define M_SUB(a, b) ((a) - (b))
#define M_MUL(a, b) lux__wd_mul(a, b)
#define M_DIV(a, b) lux__wd_muldiv(a, LUX__WIDE_ONE, b)
#define M_MULDIV(a, b, c) lux__wd_muldiv(a, b, c)
#define M_DOT3(a0, b0, a1, b1, a2, b2) lux__wd_dot3(a0, b0, a1, b1, a2, b2)
#define M_ALL_FINITE(v, n) ((void)(v), (void)(n), 1) /* integers, always finite */
#define M_NORMALIZE3(v) lux__wd_normalize3(v)
#define M_SINCOS_DEG(deg, s, c) lux__wd_sincos_deg(deg, s, c)
#define MAT_FROM_M(mat, w) lux__mx_from_wide(mat, w)
#define MAT_FROM_S(mat, x) lux__mx_from_fixed(mat, x)
#define MAT_TO_S(mat, x) lux__mx_to_fixed(mat, x)
#define MAT_TO_M(mat, w) lux__mx_to_wide(mat, w)   /* the entries with 30 fraction bits, exact */
#define M_TO_S(w) lux__wide_to_fixed(w)             /* rounded to S15.16, saturated */
#define MAT_MUL(out, a, b) lux__mx_mul(out, a, b)
#define MAT_APPLY(mat, v, out) lux__mx_apply(mat, v, out, 4)  /* out = mat v */
#define MAT_APPLY3(mat, v, out) lux__mx_apply(mat, v, out, 3) /* the upper 3x3 only */

static inline int TAG(lux__normalize3)(lux_fixed v[3]) { return lux__fx_normalize3(v); }
static inline void TAG(lux__sincos_deg)(lux_fixed deg, lux_fixed *s, lux_fixed *c)
{
    lux__fx_sincos_deg(deg, s, c);
}
#endif
