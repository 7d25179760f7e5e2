/* Pixel formats: packing one pixel, once, as the rasteriser writes it. */
#ifndef LUX_RASTER_FORMAT_H
#define LUX_RASTER_FORMAT_H
#include <stdint.h>
#include "lux_compiler.h"
#include "lux_mem.h"
#include "lux/lux.h"

/* round(c (2^n - 1) / 255): the low-bit formats' channels; RGB565's 5 and 6 bits in one array */
extern const uint8_t lux__quant1[256], lux__quant2[256], lux__quant3[256], lux__quant56[512];
#define lux__quant5 (lux__quant56)
#define lux__quant6 (lux__quant56 + 256)

/* 4x4 Bayer matrix (Bayer 1973), thresholds 0..15 */
static inline unsigned lux__bayer4(int x, int y)
{
    static const uint8_t m[16] = {0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5};
    return m[((unsigned)y & 3u) * 4u + ((unsigned)x & 3u)];
}

/* floor(c * m / 255 + (2t + 1) / 32): an ordered-dither quantisation of c (0..255) to 0..m; its
 * average over the 16 thresholds t of the matrix is c * m / 255, so flat areas keep their colour. */
static inline unsigned lux__dither(unsigned c, unsigned m, unsigned t)
{
    return (c * m * 32u + (2u * t + 1u) * 255u) / 8160u;
}

/* Rec. 601 luma round(0.299 R + 0.587 G + 0.114 B), the weights in 16 fraction bits (they sum to
 * 65536, so white stays 255) */
static inline unsigned lux__luma(unsigned r, unsigned g, unsigned b)
{
    return (19595u * r + 38470u * g + 7471u * b + 32768u) >> 16;
}


/* A 16-bit pixel, big-endian or in native order, by byte stores: the colour buffer need not be
 * aligned, and a 2-byte memcpy is a library call on a Cortex-M0. */
LUX__ALWAYS_INLINE void lux__store565(uint8_t *p, unsigned v, int big_endian)
{
#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    big_endian = 1; /* native order is big-endian */
#elif !(defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__)
    if (!big_endian) { uint16_t h = (uint16_t)v; memcpy(p, &h, 2); return; } /* unknown order */
#endif
    if (big_endian) { p[0] = (uint8_t)(v >> 8); p[1] = (uint8_t)v; }
    else { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }
}

/* Write pixel x of a row (8-bit channels). */
LUX__ALWAYS_INLINE void lux__put_pixel(lux_format f, uint8_t *row, int x, unsigned r, unsigned g, unsigned b,
                                  unsigned a, int dither, int y)
{
    unsigned v;
    switch (f) {
    case LUX_RGB888:
        row[3 * x] = (uint8_t)r; row[3 * x + 1] = (uint8_t)g; row[3 * x + 2] = (uint8_t)b;
        break;
    case LUX_RGB565:
    case LUX_RGB565BE:
        if (dither) {
            unsigned t = lux__bayer4(x, y);
            v = (lux__dither(r, 31, t) << 11) | (lux__dither(g, 63, t) << 5) | lux__dither(b, 31, t);
        } else {
            v = ((unsigned)lux__quant5[r] << 11) | ((unsigned)lux__quant6[g] << 5) | lux__quant5[b];
        }
        lux__store565(row + 2 * x, v, f == LUX_RGB565BE);
        break;
    case LUX_RGB332:
        if (dither) {
            unsigned t = lux__bayer4(x, y);
            v = (lux__dither(r, 7, t) << 5) | (lux__dither(g, 7, t) << 2) | lux__dither(b, 3, t);
        } else {
            v = ((unsigned)lux__quant3[r] << 5) | ((unsigned)lux__quant3[g] << 2) | lux__quant2[b];
        }
        row[x] = (uint8_t)v;
        break;
    case LUX_GRAY8:
        row[x] = (uint8_t)lux__luma(r, g, b);
        break;
    case LUX_MONO1: {
        unsigned l = lux__luma(r, g, b);
        unsigned bit = dither ? lux__dither(l, 1, lux__bayer4(x, y)) : lux__quant1[l];
        uint8_t mask = (uint8_t)(0x80u >> (x & 7));
        if (bit) row[x >> 3] = (uint8_t)(row[x >> 3] | mask);
        else row[x >> 3] = (uint8_t)(row[x >> 3] & ~mask);
        break;
    }
    default: /* LUX_RGBA8888 */
        row[4 * x] = (uint8_t)r; row[4 * x + 1] = (uint8_t)g; row[4 * x + 2] = (uint8_t)b; row[4 * x + 3] = (uint8_t)a;
        break;
    }
}
#endif
