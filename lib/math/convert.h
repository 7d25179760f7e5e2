/* Conversions between float and lux_fixed, for the float entry points (absent with LUX_NO_FLOAT). */
#ifndef LUX_MATH_CONVERT_H
#define LUX_MATH_CONVERT_H
#ifndef LUX_NO_FLOAT
#include <math.h>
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
static inline float lux__fixed_to_float(lux_fixed x) { return (float)x * (1.0f / 65536.0f); }
#endif
#endif
