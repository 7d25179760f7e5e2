/* Conversions between float and lux_fixed, for the float entry points (absent with LUX_NO_FLOAT). */
#ifndef LUX_MATH_CONVERT_H
#define LUX_MATH_CONVERT_H
#ifndef LUX_NO_FLOAT
#include <math.h>
#include <string.h>
#include "lux/lux.h"

/* Rounded to nearest, saturated to the S15.16 range; NaN becomes 0. */
static inline lux_fixed lux__float_to_fixed(float f)
{
    if (!(f == f)) return 0;
    if (f >= 32767.99998f) return (lux_fixed)INT32_MAX;
    if (f <= -32767.99998f) return (lux_fixed)-INT32_MAX;
    return (lux_fixed)lrintf(f * 65536.0f);
}
/* With 30 fraction bits (lux__wide, math/fixed_matrix.h), saturated as lux__float_to_fixed: f 2^30
 * is exact (a power of two), so the rounding is llrintf's alone. */
static inline int64_t lux__float_to_wide(float f)
{
    if (!(f == f)) return 0;
    if (f >= 32767.99998f) return (int64_t)INT32_MAX * 16384;
    if (f <= -32767.99998f) return -(int64_t)INT32_MAX * 16384;
    return (int64_t)llrintf(f * 1073741824.0f);
}
/* frexp's exponent of f (|f| < 2^e) from its bits, not a call: -126 for 0 and denormals, 129 for
 * infinities and NaN */
static inline int lux__float_exponent(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return (int)((b >> 23) & 0xffu) - 126;
}
/* A position f[0..3] in block form (the fixed-point pipeline's object positions): out[k] 2^-frac,
 * frac returned, the most fraction bits in 16 .. 30 with every |out[k]| <= 2^30; scaled by a power
 * of two (exact) and rounded once, so a float keeps its 24 bits where S15.16 would keep 16 of a
 * coordinate under 1. At 16 as lux__float_to_fixed (its saturation, NaN 0). e: the largest
 * lux__float_exponent of the four (lux__float_to_block finds it). */
static inline int lux__float_to_block_e(const float f[4], int e, lux_fixed out[4])
{
    int frac = e >= 14 ? 16 : e <= 0 ? 30 : 30 - e;
    if (frac == 16) {
        for (int k = 0; k < 4; k++) out[k] = lux__float_to_fixed(f[k]);
        return 16;
    }
    const float scale = (float)((int32_t)1 << frac);
    for (int k = 0; k < 4; k++) out[k] = (lux_fixed)lrintf(f[k] * scale);
    return frac;
}
static inline int lux__float_to_block(const float f[4], lux_fixed out[4])
{
    int e = -126;
    for (int k = 0; k < 4; k++) {
        int ek = lux__float_exponent(f[k]);
        if (ek > e) e = ek;
    }
    return lux__float_to_block_e(f, e, out);
}
static inline float lux__fixed_to_float(lux_fixed x) { return (float)x * (1.0f / 65536.0f); }
#endif
#endif
