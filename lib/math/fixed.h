/* Fixed-point arithmetic of the fixed pipeline: S15.16 values (lux_fixed), integer code only.
 *
 * Rounding: every operation rounds to nearest (ties away from zero is not guaranteed; ties go up),
 * and saturates to [INT32_MIN + 1, INT32_MAX] instead of wrapping, so an out-of-range intermediate
 * becomes a large value, never a sign flip. Products and quotients use 64-bit intermediates. */
#ifndef LUX_MATH_FIXED_H
#define LUX_MATH_FIXED_H

#include <stdint.h>
#include "lux/lux.h"

#define LUX__FX_MAX ((lux_fixed)INT32_MAX)
#define LUX__FX_MIN ((lux_fixed)(-INT32_MAX))

extern const uint32_t lux__log2_table[257];
extern const uint32_t lux__exp2_table[257];

static inline lux_fixed lux__fx_sat64(int64_t v)
{
    if (v > INT32_MAX) return LUX__FX_MAX;
    if (v < -INT32_MAX) return LUX__FX_MIN;
    return (lux_fixed)v;
}

/* a * b, rounded, saturated. */
static inline lux_fixed lux__fx_mul(lux_fixed a, lux_fixed b)
{
    int64_t p = (int64_t)a * b;
    return lux__fx_sat64((p + 0x8000) >> 16);
}

/* Sum of three (four) products with one rounding (dot products keep their low bits). Each product
 * is taken down 2 bits first, so four of the largest (2^62 each) cannot overflow 64 bits; the 2
 * bits are 2^14 times finer than the result's last bit. (>> on a negative value is arithmetic, as
 * every compiler lux supports does it: gcc, clang, arm-none-eabi, riscv.) */
static inline lux_fixed lux__fx_dot3(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                     lux_fixed b2)
{
    int64_t p = ((int64_t)a0 * b0 >> 2) + ((int64_t)a1 * b1 >> 2) + ((int64_t)a2 * b2 >> 2);
    return lux__fx_sat64((p + 0x2000) >> 14);
}

static inline lux_fixed lux__fx_dot4(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                     lux_fixed b2, lux_fixed a3, lux_fixed b3)
{
    int64_t p = ((int64_t)a0 * b0 >> 2) + ((int64_t)a1 * b1 >> 2) + ((int64_t)a2 * b2 >> 2) + ((int64_t)a3 * b3 >> 2);
    return lux__fx_sat64((p + 0x2000) >> 14);
}

/* a / b, rounded to nearest, saturated; b == 0 gives the saturated sign of a (0/0 gives 0). */
lux_fixed lux__fx_div(lux_fixed a, lux_fixed b);
/* sqrt(a) for a >= 0 (0 for a <= 0). */
lux_fixed lux__fx_sqrt(lux_fixed a);
/* 1 / sqrt(a) for a > 0 (LUX__FX_MAX for a <= 0). */
lux_fixed lux__fx_rsqrt(lux_fixed a);
/* x^s for x >= 0 and s in [0, 128] (x <= 0 gives 0, 0^0 = 1 as GL; results past S15.16 saturate).
 * Computed as 2^(s log2 x) with 257-entry tables interpolated linearly (error measured by tests). */
lux_fixed lux__fx_pow(lux_fixed x, lux_fixed s);
/* sin and cos of an angle in degrees (any value; reduced modulo 360 exactly). */
void lux__fx_sincos_deg(lux_fixed degrees, lux_fixed *s, lux_fixed *c);
/* Length of (x, y, z) without overflow for any components (scaled internally). */
lux_fixed lux__fx_length3(lux_fixed x, lux_fixed y, lux_fixed z);
/* Scale (x, y, z) to unit length in place; returns 0 (leaves it) for the zero vector. */
int lux__fx_normalize3(lux_fixed v[3]);
/* 1/k for k > 0 with 30 fraction bits (lux__fx_mul_hi applies it): attenuation of far lights keeps
 * its relative precision. k <= 0 gives 1. */
static inline int64_t lux__fx_recip_hi(lux_fixed k)
{
    if (k <= 0) return (int64_t)1 << 30;
    return (((int64_t)1 << 46) + k / 2) / k;
}
/* a * r for r from lux__fx_recip_hi, rounded, saturated. */
static inline lux_fixed lux__fx_mul_hi(lux_fixed a, int64_t r)
{
    if (r <= ((int64_t)1 << 32)) return lux__fx_sat64(((int64_t)a * r + ((int64_t)1 << 29)) >> 30);
    return lux__fx_sat64((((int64_t)a * (r >> 16)) + ((int64_t)1 << 13)) >> 14); /* k < 1/4: r large */
}
/* Clipping's parameter d_in / (d_in - d_out) in Q2.30 for d_in >= 0 > d_out, and a + t (b - a)
 * with it: S15.16 would keep 16 bits of t, an error of 0.5 for coordinates near 32767. */
static inline int64_t lux__fx_ratio(lux_fixed din, lux_fixed dout)
{
    int64_t d = (int64_t)din - dout;
    return d > 0 ? ((int64_t)din * ((int64_t)1 << 30)) / d : 0;
}
static inline lux_fixed lux__fx_lerp(lux_fixed a, lux_fixed b, int64_t t)
{
    return lux__fx_sat64((int64_t)a + ((int64_t)b - a) * t / ((int64_t)1 << 30));
}
/* (a * b) / c with a 64-bit intermediate, rounded, saturated. */
lux_fixed lux__fx_muldiv(lux_fixed a, lux_fixed b, lux_fixed c);

#endif
