/* Vectorised spans (see span_simd.h). GNU C vector extensions, so the same source builds with gcc
 * and clang: on x86-64 an AVX2 copy (8 pixels a step, chosen at run time by the CPU's features)
 * and a baseline SSE2 copy (4 pixels), on AArch64 a NEON copy; everywhere else, and with
 * LUX_NO_SIMD, no vector code at all. */
#include "lux_mem.h"
#include "raster/raster.h"
#include "raster/span_simd.h"

#if LUX__SPAN_SIMD_HOST
#define LUX__SPAN_SIMD 1
#define LUX__CAT2(a, b) a##b
#define LUX__CAT(a, b) LUX__CAT2(a, b)
#define PFX(name) LUX__CAT(FN, LUX__CAT(_, name))

#if defined(__x86_64__)
#include <immintrin.h>
/* the lanes' top bits in one instruction (movmskps), where the generic form is a chain of
 * extractions */
#define MASK4(v) _mm_movemask_ps(_mm_castsi128_ps((__m128i)(v)))
#define MASK8(v) _mm256_movemask_ps(_mm256_castsi256_ps((__m256i)(v)))
#else
#define MASK4(v) ((int)((v)[0] >> 31) | (int)((v)[1] >> 31) << 1 | (int)((v)[2] >> 31) << 2 | (int)((v)[3] >> 31) << 3)
#endif

#define W 4
#define FN span_w4
#define MASK MASK4
#define ATTR
#include "raster/span_simd.inc"
#undef W
#undef FN
#undef MASK
#undef ATTR

#if defined(__x86_64__)
#define W 8
#define FN span_avx2
#define MASK MASK8
/* vpmaskmovd: masked-off lanes are neither read nor written (nor fault), so a span's last part
 * block is drawn in place */
#define MASKLOAD(p, m) _mm256_maskload_epi32((const int *)(const void *)(p), (__m256i)(m))
#define MASKSTORE(p, m, v) _mm256_maskstore_epi32((int *)(void *)(p), (__m256i)(m), (__m256i)(v))
#define ATTR __attribute__((target("avx2")))
#include "raster/span_simd.inc"
#undef W
#undef FN
#undef MASK
#undef MASKLOAD
#undef MASKSTORE
#undef ATTR
#endif
#endif

size_t lux__fill32_simd(uint32_t *w, size_t n, uint32_t v)
{
#ifdef LUX__SPAN_SIMD
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx2")) return span_avx2_fill(w, n, v);
#endif
    return span_w4_fill(w, n, v);
#else
    (void)w; (void)n; (void)v;
    return 0;
#endif
}

int lux__span_rgba_simd_lanes(const lux__span_rgba *s, int lanes)
{
#ifdef LUX__SPAN_SIMD
#if defined(__x86_64__)
    if (lanes == 8 && __builtin_cpu_supports("avx2")) return span_avx2(s);
#endif
    if (lanes == 4) return span_w4(s);
#endif
    (void)s; (void)lanes;
    return 0;
}

int lux__tri_rgba_simd_lanes(const lux__tri_rgba *t, int lanes)
{
#ifdef LUX__SPAN_SIMD
#if defined(__x86_64__)
    if (lanes == 8 && __builtin_cpu_supports("avx2")) return span_avx2_tri(t);
#endif
    if (lanes == 4) return span_w4_tri(t);
#endif
    (void)t; (void)lanes;
    return 0;
}

/* the widest the host has: 8 lanes where the CPU has AVX2, else 4 */
int lux__tri_rgba_simd(const lux__tri_rgba *t)
{
#if defined(LUX__SPAN_SIMD) && defined(__x86_64__)
    if (__builtin_cpu_supports("avx2")) return lux__tri_rgba_simd_lanes(t, 8);
#endif
    return lux__tri_rgba_simd_lanes(t, 4);
}

int lux__span_rgba_simd(const lux__span_rgba *s)
{
    int n = s->x1 - s->x0;
#if defined(LUX__SPAN_SIMD) && defined(__x86_64__)
    /* AVX2 draws whole spans: from a few pixels on, its set-up costs less than the scalar loop
     * (a perspective pixel has a division; an affine one is cheap) */
    if (__builtin_cpu_supports("avx2")) return n >= (s->persp ? 2 : 4) ? span_avx2(s) : 0;
#endif
    return n >= 8 ? lux__span_rgba_simd_lanes(s, 4) : 0;
}
