/* Matrices of the fixed-point pipeline, integer code only.
 *
 * Storage: per-column block floating point. Column c holds four int32 mantissas q with one
 * exponent e[c] (fraction bits): entry = q 2^-e[c]. Each column takes the largest e in
 * [LUX__MX_EMIN, LUX__MX_EMAX] that keeps its mantissas under 2^30, so a rotation's entries (~1)
 * keep 30 fraction bits while a translation of 260 keeps 22; at e = 16 a column is plain S15.16,
 * which is the range (and the saturation) of the API's values. An S15.16 matrix would keep 16
 * bits of a rotation, which times object coordinates of 100 moves window positions by more than
 * the raster's 1/256 pixel snap.
 *
 * Construction values (the matrices' builders: rotate, frustum, look-at ...) are lux__wide: int64
 * with 30 fraction bits, range +-2^33, products and quotients through 128-bit intermediates,
 * saturated to +-INT64_MAX. */
#ifndef LUX_MATH_FIXED_MATRIX_H
#define LUX_MATH_FIXED_MATRIX_H

#include "math/fixed.h"

#define LUX__MX_EMIN 16  /* S15.16: the API's range, saturated there */
#define LUX__MX_EMAX 30  /* 2^-30: beyond what an S15.16 vertex times it can show */
/* |q| <= 2^30 above EMIN: a product with an S15.16 value is under 2^61, so four products taken
 * down by e - 14 >= 2 bits sum without overflow in 64 bits */
#define LUX__MX_QBITS 30

typedef struct lux__mat_x {
    int32_t q[16];      /* column-major mantissas */
    int8_t e[4];        /* per column: fraction bits of its four mantissas */
} lux__mat_x;

typedef int64_t lux__wide;
#define LUX__WIDE_FRAC 30
#define LUX__WIDE_ONE ((lux__wide)1 << LUX__WIDE_FRAC)
#define LUX__WIDE_MAX ((lux__wide)INT64_MAX)
/* an S15.16 value as a construction value, exactly */
static inline lux__wide lux__wide_from_fixed(lux_fixed x) { return (lux__wide)x * (LUX__WIDE_ONE >> 16); }

/* column c from four values with `frac` fraction bits (16..62): rounded to the column's exponent */
void lux__mx_set_column(lux__mat_x *m, int c, const int64_t w[4], int frac);
void lux__mx_from_wide(lux__mat_x *m, const lux__wide w[16]);
void lux__mx_from_fixed(lux__mat_x *m, const lux_fixed x[16]);
/* the entries as S15.16, rounded to nearest; as construction values (30 fraction bits), exact */
void lux__mx_to_fixed(const lux__mat_x *m, lux_fixed x[16]);
void lux__mx_to_wide(const lux__mat_x *m, lux__wide w[16]);
/* a construction value as S15.16, rounded to nearest, saturated */
static inline lux_fixed lux__wide_to_fixed(lux__wide w)
{
    const lux__wide half = (lux__wide)1 << 13, lim = (lux__wide)INT32_MAX << 14;
    return w >= lim ? INT32_MAX : w <= -lim ? -INT32_MAX : (lux_fixed)((w + half) >> 14);
}
/* out = a b (out may alias neither): every entry one 64-bit sum, rounded once */
void lux__mx_mul(lux__mat_x *out, const lux__mat_x *a, const lux__mat_x *b);
/* out = m v (n = 4), or the upper 3x3 times v[0..2] (n = 3): S15.16, rounded, saturated */
void lux__mx_apply(const lux__mat_x *m, const lux_fixed *v, lux_fixed *out, int n);
/* The sums of m v (n as above) in units of 2^-30 (each product floored there) for v with vfrac
 * fraction bits (16 .. 30: 16 is S15.16, a float position keeps up to 30); lux__mx_apply rounds
 * them. The fixed-point pipeline takes its eye and clip positions from them in block form
 * (primitive.inc's block_of_sums). */
void lux__mx_sums(const lux__mat_x *m, const lux_fixed *v, int vfrac, int64_t *s, int n);
#if !LUX__MUL_HALVES
/* n = 4 where a 64-bit product is one instruction: every product straight, the same sums as the
 * Armv6-M loop (a zero mantissa adds 0, and w = 1 is exactly the shift) without its tests, inline
 * so that the pipeline's transform keeps them in registers */
static inline void lux__mx_sums4(const lux__mat_x *m, const lux_fixed v[4], int vfrac, int64_t s[4])
{
    const int32_t *q = m->q;
    int sh[4];
    for (int c = 0; c < 4; c++) sh[c] = m->e[c] + vfrac - 30;
    for (int r = 0; r < 4; r++)
        s[r] = (((int64_t)q[r] * v[0]) >> sh[0]) + (((int64_t)q[4 + r] * v[1]) >> sh[1]) +
               (((int64_t)q[8 + r] * v[2]) >> sh[2]) + (((int64_t)q[12 + r] * v[3]) >> sh[3]);
}
#elif LUX__ARMV6M_ASM
/* (n = 4 in Armv6-M assembly: fixed_matrix.c) */
void lux__mx_sums4_armv6m(const lux__mat_x *m, const lux_fixed *v, int vfrac, int64_t *s);
#define lux__mx_sums4(m, v, vfrac, s) lux__mx_sums4_armv6m(m, v, vfrac, s)
#else
#define lux__mx_sums4(m, v, vfrac, s) lux__mx_sums(m, v, vfrac, s, 4)
#endif

/* round(a b / c), saturated to +-LUX__WIDE_MAX; c == 0 gives the saturated sign of a b */
lux__wide lux__wd_muldiv(lux__wide a, lux__wide b, lux__wide c);
/* round(a b 2^-30), saturated */
lux__wide lux__wd_mul(lux__wide a, lux__wide b);
/* a0 b0 + a1 b1 + a2 b2, each product and the sum saturated */
lux__wide lux__wd_dot3(lux__wide a0, lux__wide b0, lux__wide a1, lux__wide b1, lux__wide a2, lux__wide b2);
/* v to unit length (30 fraction bits) in place; 0 (v unchanged) for the zero vector */
int lux__wd_normalize3(lux__wide v[3]);
/* sin and cos of S15.16 degrees with 30 fraction bits (lux__fx_sincos_deg before its rounding) */
void lux__wd_sincos_deg(lux_fixed degrees, lux__wide *s, lux__wide *c);

#endif
