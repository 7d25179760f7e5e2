/* The rasteriser: integer code shared by both pipelines.
 *
 * Its input is a triangle already clipped, projected and snapped by a pipeline (lux__rtri): window
 * positions in 1/256 pixel with y growing downwards (row 0 is the top row of the frame), depth in
 * units of 2^-30, colours in units of 1/256 of an 8-bit level, and a perspective weight per vertex.
 * Because everything after the snap is integer, coverage and colour of a pixel are a function of
 * the triangle and the pixel alone: bands, tiles and threads never change a byte. */
#ifndef LUX_RASTER_H
#define LUX_RASTER_H
#include <stddef.h>
#include <stdint.h>
#include "lux/lux.h"
#include "math/fixed.h"

#define LUX__SUB (1 << LUX_SUBPIXEL_BITS)       /* sub-pixel units per pixel */
#define LUX__Z_ONE ((uint32_t)1 << 30)          /* window depth 1.0 */
#define LUX__Q_ONE ((uint32_t)1 << 30)          /* perspective weight of the nearest vertex */
#define LUX__C_MAX (255 * 256)                  /* colour 1.0 in units of 1/256 level */

/* (the halfwords of a record first: a Cortex-M0 loads a halfword with an immediate offset under
 * 64 only, so a record's box and its three vertices' colours all lie within that: box 0..7,
 * colours at 8, 32 and 56) */
typedef struct lux__rvert {
    uint16_t c[4];     /* R, G, B, A in 0..LUX__C_MAX */
    int32_t x, y;      /* window position, 1/256 pixel, y down */
    uint32_t z;        /* window depth, 0..LUX__Z_ONE */
    uint32_t q;        /* w_min / w of the triangle, 0..LUX__Q_ONE (perspective weight) */
} lux__rvert;

/* flags of a record */
#define LUX__R_DEPTH_TEST 0x01u
#define LUX__R_DEPTH_WRITE 0x02u
#define LUX__R_DITHER 0x04u
#define LUX__R_AFFINE 0x08u
#define LUX__R_CLEAR_COLOR 0x10u   /* a clear, not a triangle: colour in v[0].c (8-bit), depth v[0].z */
#define LUX__R_CLEAR_DEPTH 0x20u
#define LUX__R_PHONG 0x40u         /* per-pixel shading: the next record holds the varyings */
#define LUX__R_BACK 0x80u          /* per-pixel shading of a back face */
#define LUX__R_FUNC_SHIFT 8        /* depth function - LUX_NEVER, 3 bits */
#define LUX__R_CUT 0x800u          /* may reach past the viewport (guard band): the frame cuts its box */
#define LUX__R_IN_RANGE 0x1000u    /* depth within 2^20 of its ends at the vertices (set_weights): with
                                      the colours (0 .. 255 levels at the vertices, as always) what
                                      lets the affine loops skip the clamp (raster_prepare). Inside
                                      the triangle a plane's value lies between its vertex values,
                                      off by the rounding of its gradients. Each basis value
                                      (raster.c) is off by at most 2^-30 of itself plus 2 units, so a
                                      colour gradient (deltas under 2^24) by 2^25 (b 2^-30 + 2)
                                      2^-30 plus its rounding: under 0.65 units of 2^-16 level a
                                      pixel with a basis under 2^31 (a small basis; 0.16 level over
                                      16384 pixels), under 8.6 for a triangle thinner than half a
                                      pixel (b up to 2^38, the sliver test's limit; 0.27 level over
                                      2048 pixels). An overshoot under half a level rounds to 0 or
                                      255 as the clamp would (a value just below 0 wraps modulo 2^32
                                      to under 2^15 once the rounding's 2^15 is added), so with a
                                      small basis, or a box under 1024 pixels a side and no basis
                                      value at its limit (2^38: a sliver that the pipeline drops,
                                      but the raster does not rely on that), no clamp is needed;
                                      depth's margin dwarfs its error (1.5 units a pixel) */

typedef struct lux__rtri {
    uint16_t bbox[4];  /* pixel bounds x0, y0, x1, y1 (exclusive ends), 0 .. LUX_MAX_SIZE, for binning
                          (unsigned: a Cortex-M0 loads a signed halfword by a register offset only) */
    lux__rvert v[3];   /* with positive area in the y-down window (clockwise on screen) */
    uint32_t flags;
} lux__rtri;

/* Where the rasteriser may write: a rectangle of the frame and the buffers holding it. */
/* Per-pixel shading: the varyings a Phong triangle's companion record holds, per vertex: eye-space
 * position and normal as S15.16. The pipeline's shade function turns interpolated varyings and
 * the interpolated vertex colour (units of 2^-16 level) into RGBA levels. */
#define LUX__VARYINGS 6
typedef struct lux__varyings {
    int32_t v[3][LUX__VARYINGS];
} lux__varyings;
typedef void (*lux__shade_fn)(const void *user, const int32_t var[LUX__VARYINGS], const int64_t color[4],
                              int back, unsigned out[4]);

typedef struct lux__target {
    uint8_t *color;        /* pixel (x, buf_y0) of the frame is at color + row 0 */
    int color_stride;
    uint8_t *depth;
    int depth_stride;
    int buf_y0;            /* frame row held by the buffers' first row */
    int x0, y0, x1, y1;    /* the rectangle (frame pixels, exclusive ends) this call may touch */
    lux_format format;
    lux_depth_format depth_format;
    lux__shade_fn shade;   /* per-pixel shading (LUX__R_PHONG records) */
    const void *shade_user;
} lux__target;

/* Compute bbox (clamped to 0..LUX_MAX_SIZE) of a triangle record; returns 0 if it covers nothing. */
int lux__raster_bbox(lux__rtri *t);
/* The same from the extremes of its vertices' x and y, which a caller may have already */
int lux__raster_bbox_of(lux__rtri *t, int32_t xmin, int32_t xmax, int32_t ymin, int32_t ymax);
/* t[0]; for a LUX__R_PHONG record also t[1], its varyings (a lux__varyings in the record's bytes) */
void lux__raster_triangle(const lux__target *target, const lux__rtri *t);
/* The same in two steps, for a triangle drawn into several targets (bands): its set-up (planes,
 * perspective, which span loop) depends on the triangle and on the target's format and kinds of
 * buffer only, not on its rows, so one prepared set-up serves every band of a frame.
 * lux__raster_prepare returns 0 when the triangle covers nothing anywhere (then there is nothing to
 * draw); lux__raster_draw draws the part inside `target` (it records target in the set-up). */
typedef struct lux__rsetup lux__rsetup;
size_t lux__raster_setup_size(void);
int lux__raster_prepare(const lux__target *target, const lux__rtri *t, lux__rsetup *setup);
void lux__raster_draw(const lux__target *target, const lux__rtri *t, lux__rsetup *setup);
void lux__raster_clear(const lux__target *target, const lux__rtri *clear);
/* Twice the signed area in the y-down window, in square sub-pixels. Window coordinates are clamped
 * to +-4 LUX_MAX_SIZE pixels (2^23 sub-pixels), so each difference fits 32 bits and the products are
 * 32 x 32 (from 16-bit halves on a Cortex-M0, fixed.h). */
static inline int64_t lux__area2(const lux__rvert *a, const lux__rvert *b, const lux__rvert *c)
{
    int32_t bx = b->x - a->x, by = b->y - a->y, cx = c->x - a->x, cy = c->y - a->y;
#if LUX__MUL_HALVES
    /* differences in [-2^14, 2^14) (a triangle under 64 pixels, the common case): each product is
     * at most 2^28 in magnitude, the difference fits 32 bits */
    if (LUX__FITS14(LUX__BIAS14(bx) | LUX__BIAS14(by) | LUX__BIAS14(cx) | LUX__BIAS14(cy))) return bx * cy - cx * by;
#endif
    return lux__muls32(bx, cy) - lux__muls32(cx, by);
}
#endif
