/* lib/math/fixed.c's external functions under m0_ names, for a test that compiles the Cortex-M0
 * formulation of that file beside the host library's build (test_fixed_edges.c, test_raster_m0.c):
 * included before it, the renames; included again with M0_FIXED_UNNAME defined, their ends.
 * (No include guard: it is meant to be read twice.) */
#ifndef M0_FIXED_UNNAME
#define lux__divisor_init m0_divisor_init
#define lux__udiv64_by m0_udiv64_by
#define lux__fx_div m0_fx_div
#define lux__fx_muldiv m0_fx_muldiv
#define lux__isqrt64 m0_isqrt64
#define lux__fx_rsqrt_q32 m0_fx_rsqrt_q32
#define lux__fx_sqrt m0_fx_sqrt
#define lux__fx_rsqrt m0_fx_rsqrt
#define lux__fx_pow m0_fx_pow
#define lux__fx_sincos_deg m0_fx_sincos_deg
#define lux__fx_length3 m0_fx_length3
#define lux__fx_normalize3 m0_fx_normalize3
#define lux__wd_sincos_deg m0_wd_sincos_deg
#else
#undef lux__divisor_init
#undef lux__udiv64_by
#undef lux__fx_div
#undef lux__fx_muldiv
#undef lux__isqrt64
#undef lux__fx_rsqrt_q32
#undef lux__fx_sqrt
#undef lux__fx_rsqrt
#undef lux__fx_pow
#undef lux__fx_sincos_deg
#undef lux__fx_length3
#undef lux__fx_normalize3
#undef lux__wd_sincos_deg
#endif
