/* Hand-vectorised spans for hosts (issue 7): the RGBA8888 + 32-bit depth cases of raster.c's
 * span_fast (affine or perspective-correct colours), several pixels per step. Same interface on every build: where there is no SIMD path
 * (a microcontroller, a big-endian host, a compiler without GNU vector extensions) the function
 * returns 0 and the caller's scalar loop draws the span. It writes the very bytes the scalar loop
 * writes (tests/core/test_span_simd.c compares them). */
#ifndef LUX_RASTER_SPAN_SIMD_H
#define LUX_RASTER_SPAN_SIMD_H
#include <stddef.h>
#include <stdint.h>

/* 1 where span_simd.c has vector code (GNU C on a little-endian x86-64 or AArch64, without
 * LUX_NO_SIMD): elsewhere the caller leaves the call out. */
#if defined(__GNUC__) && !defined(LUX_NO_SIMD) && defined(__BYTE_ORDER__) && \
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && (defined(__x86_64__) || defined(__aarch64__))
#define LUX__SPAN_SIMD_HOST 1
#else
#define LUX__SPAN_SIMD_HOST 0
#endif

typedef struct lux__span_rgba {
    uint8_t *color;        /* pixel 0 of the row (4 bytes a pixel: R, G, B, A) */
    uint32_t *depth;       /* pixel 0 of the row's depth, or NULL: no depth test */
    int x0, x1;            /* the span, exclusive end */
    uint32_t z, gz;        /* depth at x0 (2^-30, modulo 2^32) and its step per pixel */
    uint32_t c[4], g[4];   /* colours at x0 (2^-16 level, modulo 2^32) and their steps */
    uint32_t le;           /* 1: LEQUAL (z <= stored), 0: LESS */
    int clamp;             /* 0 when the colours and depth cannot leave their range */
    int persp;             /* 1: perspective-correct colours from the weights below, as raster.c's
                              persp_weights and persp_level (c and g unused; depth is clamped) */
    uint32_t q, gq, p1, gp1, p2, gp2; /* sum of weights, weights of vertices 1 and 2 at x0, steps */
    int32_t base[4], d1[4], d2[4];    /* persp_level's base and colour deltas per channel */
} lux__span_rgba;

/* Draws pixels x0 .. x0 + n - 1 of the span and returns n (whole blocks of vector lanes; with
 * AVX2 the whole span, its last part block by masked loads and stores), or returns 0 without
 * touching anything: the caller's scalar loop draws the rest. */
int lux__span_rgba_simd(const lux__span_rgba *s);
/* The same with a given number of lanes (4, or 8 where the CPU has AVX2), for the tests; 0 when
 * that width is not available. */
int lux__span_rgba_simd_lanes(const lux__span_rgba *s, int lanes);

/* A small triangle whole: its box, at most 16 pixels wide and 32 rows tall, row by row, each row
 * one or two vector blocks whose lanes are the box's pixels, drawn where all three edge functions
 * are >= 0 (raster.c's coverage: the same inequalities on the same integers as its row stepper
 * and small_rows) and shaded as `span` (whose x0, x1 are the box's columns; z, c, q, p1, p2 at x0
 * on the first row; color and depth unused) with the planes stepped a row by the row steps. It
 * saves the row stepper's divisions and a span's set-up per row: most of a mesh's triangles are
 * this small (the bunny's at 640 x 480). */
typedef struct lux__tri_rgba {
    uint8_t *color;               /* pixel 0 of the box's first row */
    uint32_t *depth;              /* the same in the depth buffer, or NULL: no depth test */
    size_t color_stride, depth_stride; /* bytes from a row to the next */
    int rows;
    int x_limit;                  /* the target's right end: 4-lane code draws whole blocks before it */
    int32_t e[3], ea[3], eb[3];   /* edge functions at (x0, first row), their steps a pixel, a row */
    lux__span_rgba span;
    uint32_t zy, cy[4], qy, p1y, p2y; /* the planes' steps a row */
} lux__tri_rgba;

/* 1 when drawn, 0 without touching anything: the caller draws the triangle. AVX2 draws boxes up
 * to 16 pixels wide by masked loads and stores; the 4-lane code (SSE2, NEON) boxes up to 8 wide
 * whose blocks end inside the target (writing the dead lanes' bytes back unchanged). */
int lux__tri_rgba_simd(const lux__tri_rgba *t);
/* The same with a given number of lanes (8: AVX2 where the CPU has it; 4), for the tests. */
int lux__tri_rgba_simd_lanes(const lux__tri_rgba *t, int lanes);

/* Words w[0 .. k - 1] set to v, k <= n a multiple of the vector size (the clears' inner loop);
 * returns k (0 where there is no vector code). */
size_t lux__fill32_simd(uint32_t *w, size_t n, uint32_t v);

#endif
