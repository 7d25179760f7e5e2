/* Hand-vectorised spans for hosts (issue 7): the RGBA8888 + 32-bit depth case of raster.c's
 * span_fast, several pixels per step. Same interface on every build: where there is no SIMD path
 * (a microcontroller, a big-endian host, a compiler without GNU vector extensions) the function
 * returns 0 and the caller's scalar loop draws the span. It writes the very bytes the scalar loop
 * writes (tests/core/test_span_simd.c compares them). */
#ifndef LUX_RASTER_SPAN_SIMD_H
#define LUX_RASTER_SPAN_SIMD_H
#include <stdint.h>

typedef struct lux__span_rgba {
    uint8_t *color;        /* pixel 0 of the row (4 bytes a pixel: R, G, B, A) */
    uint32_t *depth;       /* pixel 0 of the row's depth, or NULL: no depth test */
    int x0, x1;            /* the span, exclusive end */
    uint32_t z, gz;        /* depth at x0 (2^-30, modulo 2^32) and its step per pixel */
    uint32_t c[4], g[4];   /* colours at x0 (2^-16 level, modulo 2^32) and their steps */
    uint32_t le;           /* 1: LEQUAL (z <= stored), 0: LESS */
    int clamp;             /* 0 when the colours and depth cannot leave their range */
} lux__span_rgba;

/* Draws the span and returns 1, or returns 0 without touching anything. */
int lux__span_rgba_simd(const lux__span_rgba *s);
/* The same with a given number of lanes (4, or 8 where the CPU has AVX2), for the tests; 0 when
 * that width is not available. */
int lux__span_rgba_simd_lanes(const lux__span_rgba *s, int lanes);

#endif
