/* The rasteriser (see raster.h): exact integer coverage with the top-left rule, and attributes
 * evaluated from integer plane equations, so that the value at a pixel never depends on where a
 * band, a tile or a span started.
 *
 * Coverage. For the edge from vertex i to vertex j the edge function is
 *     E(x, y) = a (x - xi) + b (y - yi),  a = yi - yj,  b = xj - xi
 * (sub-pixel units, y down), positive inside a triangle of positive area. A pixel is covered when
 * E >= 0 at its centre for all three edges, where an edge that is neither a left edge (a > 0) nor a
 * top edge (a == 0, b > 0) needs E >= 1 instead: the top-left rule, so a pixel centre on an edge
 * shared by two triangles belongs to exactly one. Per row, each edge bounds the span: with K the
 * value of E at the centre of the row's column 0, column i has E = a SUB i + K, so the first (a > 0)
 * or last (a < 0) covered column is a ceiling division, stepped from row to row by a quotient and
 * a remainder (no divide per row).
 *
 * Attributes. A value A with vertex values A0, A1, A2 is the plane through them; its gradients per
 * pixel Gx, Gy are rounded once per triangle, and A at pixel (i, r) is
 *     A_ref + Gx (i - i_ref) + Gy (r - r_ref)
 * with (i_ref, r_ref) the pixel holding vertex 0. Stepping it by Gx along a span is exact integer
 * arithmetic (modulo 2^32), so it equals the direct evaluation wherever a span starts. */
#include "lux_mem.h"
#include "raster/raster.h"
#include "raster/format.h"
#include "raster/span_simd.h"
#include "math/asm_armv6m.h"

#define HALF (LUX__SUB / 2)
/* a 64-bit host: 64-bit products and divisions are single instructions (overridable, -DNATIVE64=0,
 * so a host build can run and check the 32-bit cores' paths) */
#ifndef NATIVE64
#define NATIVE64 (UINTPTR_MAX > 0xffffffffu)
#endif

#define ARMV6M_ASM LUX__ARMV6M_ASM /* (lux_compiler.h) */

static int64_t floor_div(int64_t n, int64_t d) /* d > 0 */
{
    return n >= 0 ? n / d : -((-n + d - 1) / d);
}

/* floor_div in 32 bits when |n| and d are at most 2^30 (the same quotient): a 64-bit division is a
 * long library call on a 32-bit core (a Cortex-M0 has no divider at all). */
static int64_t floor_div_small(int64_t n, int64_t d) /* d > 0 */
{
    const int64_t m = (int64_t)1 << 30;
    if (n > m || n < -m || d > m) return floor_div(n, d);
    uint32_t un = (uint32_t)(n >= 0 ? n : -n), ud = (uint32_t)d;
    return n >= 0 ? (int64_t)(un / ud) : -(int64_t)((un + ud - 1u) / ud); /* un + ud < 2^31 */
}

/* v SUB for |v| < 2^31: SUB is a power of two, so a shift of the 64-bit value (modulo 2^64, as gcc
 * and clang convert): gcc -Os calls __aeabi_lmul for a 64-bit product even by a constant on a
 * Cortex-M0, and a 32 x 32 product from halves is longer than the shift */
LUX__ALWAYS_INLINE int64_t times_sub(int32_t v)
{
    return (int64_t)((uint64_t)(int64_t)v << LUX_SUBPIXEL_BITS);
}

static int64_t div_round(int64_t n, int64_t d) /* d > 0 */
{
    return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
}

int lux__raster_bbox(lux__rtri *t)
{
    int32_t xmin = t->v[0].x, xmax = xmin, ymin = t->v[0].y, ymax = ymin;
    for (int i = 1; i < 3; i++) {
        if (t->v[i].x < xmin) xmin = t->v[i].x;
        if (t->v[i].x > xmax) xmax = t->v[i].x;
        if (t->v[i].y < ymin) ymin = t->v[i].y;
        if (t->v[i].y > ymax) ymax = t->v[i].y;
    }
    return lux__raster_bbox_of(t, xmin, xmax, ymin, ymax);
}

int lux__raster_bbox_of(lux__rtri *t, int32_t xmin, int32_t xmax, int32_t ymin, int32_t ymax)
{
    /* pixel i is a candidate when its centre i*SUB + HALF lies in [min, max]; window coordinates
     * are within +-2^23 sub-pixels (pipeline's clamp), so a bias of 2^24 makes the floors shifts,
     * of values under 2^25 (32-bit words) */
    const int32_t bias = (int32_t)1 << 24, bias_px = bias / LUX__SUB;
    int32_t x0 = ((xmin + bias - HALF + LUX__SUB - 1) >> LUX_SUBPIXEL_BITS) - bias_px;
    int32_t x1 = ((xmax + bias - HALF) >> LUX_SUBPIXEL_BITS) - bias_px + 1;
    int32_t y0 = ((ymin + bias - HALF + LUX__SUB - 1) >> LUX_SUBPIXEL_BITS) - bias_px;
    int32_t y1 = ((ymax + bias - HALF) >> LUX_SUBPIXEL_BITS) - bias_px + 1;
#define CLAMP(v) ((v) < 0 ? 0 : (v) > LUX_MAX_SIZE ? LUX_MAX_SIZE : (v))
    t->bbox[0] = (uint16_t)CLAMP(x0); t->bbox[1] = (uint16_t)CLAMP(y0);
    t->bbox[2] = (uint16_t)CLAMP(x1); t->bbox[3] = (uint16_t)CLAMP(y1);
#undef CLAMP
    return t->bbox[2] > t->bbox[0] && t->bbox[3] > t->bbox[1];
}

/* The top-left rule's bias of an edge with a = yi - yj, b = xj - xi: 0 for a left (a > 0) or top
 * (a == 0, b > 0) edge, whose pixel centres on the edge are in, else 1 */
LUX__ALWAYS_INLINE int32_t top_left_bias(int32_t ea, int32_t eb) { return (ea > 0 || (ea == 0 && eb > 0)) ? 0 : 1; }

/* The edge function of the edge from vi to vj, E = a (x - xi) + b (y - yi), and the top-left rule's
 * bias: 0 for a left (a > 0) or top (a == 0, b > 0) edge, whose pixel centres on the edge are in,
 * else 1 (E >= 1 there). Evaluated at the centre of pixel (x0, y0): E + (pixel steps) below.
 * Window coordinates are within +-2^23 sub-pixels and x0, y0 within 0..LUX_MAX_SIZE (2^21
 * sub-pixels), so a, b and both offsets fit 32 bits and the products are 32 x 32. */
LUX__INLINE_FAST void edge_coeffs(const lux__rvert *vi, const lux__rvert *vj, int x0, int y0, int32_t *a, int32_t *b,
                        int64_t *k)
{
    int32_t ea = vi->y - vj->y, eb = vj->x - vi->x;
    int32_t ox = x0 * LUX__SUB + HALF - vi->x, oy = y0 * LUX__SUB + HALF - vi->y;
    int32_t bias = top_left_bias(ea, eb);
    *a = ea;
    *b = eb;
#if LUX__MUL_HALVES
    /* all four in [-2^14, 2^14) (a box near a small triangle, the common case): each product is
     * at most 2^28 in magnitude, the sum fits 32 bits; no 64-bit arithmetic on a Cortex-M0 */
    if (LUX__FITS14(LUX__BIAS14(ea) | LUX__BIAS14(eb) | LUX__BIAS14(ox) | LUX__BIAS14(oy))) {
        *k = ea * ox + eb * oy - bias;
        return;
    }
#endif
    *k = lux__muls32(ea, ox) + lux__muls32(eb, oy) - bias;
}

/* One edge's bound on the covered columns, stepped row by row: q = ceil(N / D). */
typedef struct edge {
    int64_t q, rem, d; /* N = q d - rem, 0 <= rem < d */
    int64_t sq, sr;    /* per-row step of N: S = sq d + sr, 0 <= sr < d */
} edge;

/* Sets up a sloped edge (vi->y != vj->y) at `row`: a lower bound on the columns for a left edge
 * (vi->y > vj->y), an upper bound otherwise. Columns are counted from x0 (the box's first), so the
 * quotients of a small triangle are small numbers, divided in 32 bits. */
LUX__INLINE_FAST void edge_setup(edge *e, const lux__rvert *vi, const lux__rvert *vj, int x0, int row)
{
    /* K(row) = E at column x0 of the row; column x0 + i has E = a SUB i + K */
    int32_t a, b;
    int64_t k;
    edge_coeffs(vi, vj, x0, row, &a, &b, &k);
    int64_t kstep = times_sub(b);
    /* a > 0: E = a SUB i + K >= 0  <=>  i >= ceil(-K / (a SUB)) */
    /* a < 0: i <= floor(K / (|a| SUB)) = -ceil(-K / (|a| SUB))      */
    uint32_t d = (uint32_t)(a > 0 ? a : -a) * LUX__SUB; /* |a| < 2^24: under 2^32 */
    e->d = d;
    int64_t n = -k, s = -kstep;
    int64_t q = -floor_div_small(-n, e->d); /* ceil(n / d) */
    /* the remainders lie in [0, d), d < 2^32: computed modulo 2^32 they are exact, with 32-bit
     * products (a 64-bit one is a library call on a Cortex-M0) */
    e->rem = (uint32_t)q * d - (uint32_t)n;
    e->q = q + (a > 0 ? x0 : -x0); /* lower bounds are x0 + q, upper ones x0 - q (see the row loop) */
    e->sq = floor_div_small(s, e->d);
    e->sr = (uint32_t)s - (uint32_t)e->sq * d;
}

/* An edge that bounds nothing (q far outside any frame, never stepping) for a side of the
 * triangle that has one sloped edge only. */
static void edge_none(edge *e)
{
    e->q = -((int64_t)1 << 40);
    e->rem = e->sq = e->sr = 0;
    e->d = 1;
}

/* The next row, without a branch: which way the remainder goes is as good as random, and a
 * mispredicted branch per edge and row cost more than the arithmetic. */
LUX__ALWAYS_INLINE void edge_step(edge *e)
{
    e->q += e->sq;
    e->rem -= e->sr;
    int64_t borrow = -(int64_t)(e->rem < 0); /* all ones when the remainder went negative */
    e->rem += e->d & borrow;
    e->q -= borrow;
}

/* A plane over the pixel grid: value at pixel (i, r) = ref + gx (i - i_ref) + gy (r - r_ref). */
typedef struct plane {
    uint32_t ref, gx, gy; /* modulo 2^32: all a span needs (plane_at) */
} plane;

/* The gradients of the planes of a triangle are combinations of four numbers that depend on its
 * shape alone (one reciprocal of its area, basis_setup), so its planes need no division:
 *   gx = (d1 bx1 - d2 bx2) / 2^B,  gy = (d2 by1 - d1 by2) / 2^B   (d1 = A1 - A0, d2 = A2 - A0)
 * Colour deltas are below 2^24 (255 levels in 2^-16), so a basis value up to 2^38 keeps d * basis in
 * 63 bits; only slivers far thinner than a pixel reach that clamp (their colours are clamped to
 * range on output). Depth and perspective weights (deltas up to 2^30) use the basis when it is
 * below 2^31 (b.small), else the exact division of plane_setup_exact. */
#define BASIS_BITS 30
#define BASIS_LIMIT ((int64_t)1 << 38)
/* The basis is delta 2^38 / area2 for four coordinate deltas: one reciprocal of the area serves
 * all four (one division, not four; a 64-bit division is a long library call on a 32-bit core).
 * The area is scaled to 32 significant bits, A = area2 2^-sh in [2^31, 2^32), and R = 2^63 / A
 * (floor, in (2^31, 2^32]), so delta 2^38 / area2 = delta R / 2^(25 + sh), with |delta| < 2^24:
 * the product stays below 2^56. A and R are each within 2^-31 of exact, so a basis value is
 * within 2^-30 of it relatively, plus the final rounding: under 2 units below 2^31 (depth and
 * perspective planes), where the exact division was within 0.5. */
typedef struct recip {
    uint64_t r;
    int shift;        /* basis = delta r / 2^shift, rounded */
#if !NATIVE64
    lux__divisor area; /* area2 as a lux__divisor when it is below 2^32 (area.shift >= 0) */
#endif
} recip;

typedef struct basis {
    int64_t bx1, bx2, by1, by2;
    int small;        /* each of the four within +-2^31 (basis_within) */
    int32_t i_ref, r_ref;
    int32_t dx, dy;   /* centre of the reference pixel minus vertex 0, sub-pixels: -127..128 */
    recip rc;
} basis;

LUX__INLINE_FAST void recip_setup(recip *rc, int64_t area2) /* area2 > 0 */
{
    int sh = lux__bit_length64((uint64_t)area2) - 32; /* -31 .. 32 */
    uint32_t hi = (uint32_t)((uint64_t)area2 >> 32), lo = (uint32_t)area2;
    /* in 32-bit words (a 64-bit shift by a variable is a library call on a Cortex-M0); hi is 0
     * when sh <= 0 */
    uint32_t a = sh <= 0 ? lo << -sh : sh == 32 ? hi : (hi << (32 - sh)) | (lo >> sh);
#if NATIVE64
    rc->r = ((uint64_t)1 << 63) / a;
#else
    /* without a 64-bit divider (__udivmoddi4 is hundreds of instructions on a Cortex-M0): lux's
     * exact reciprocal of a normalised divisor, v = floor((2^64 - 1) / a) - 2^32 (a >= 2^31). Only
     * a = 2^31 divides 2^64, so otherwise floor(2^63 / a) = floor(floor((2^64 - 1) / a) / 2). */
    lux__divisor_init(&rc->area, a);
    rc->r = a == 0x80000000u ? (uint64_t)1 << 32 : 0x80000000u + (rc->area.v >> 1);
    /* a = area2 2^-sh normalised: with the shift -sh it divides by area2 itself (when sh <= 0) */
    rc->area.shift = -sh;
#endif
    rc->shift = 25 + sh;
}

/* div_round(n, area2), by the area's divisor when it has one */
static int64_t div_round_area(int64_t n, int64_t area2, const recip *rc)
{
#if !NATIVE64
    if (rc->area.shift >= 0) {
        uint64_t u = n >= 0 ? (uint64_t)n : (uint64_t)0 - (uint64_t)n;
        uint64_t q = lux__udiv64_by(u + ((uint64_t)area2 >> 1), &rc->area, 0);
        return n >= 0 ? (int64_t)q : -(int64_t)q;
    }
#else
    (void)rc;
#endif
    return div_round(n, area2);
}

LUX__INLINE_FAST int64_t basis_term(int32_t delta, const recip *rc)
{
    if (delta == 0) return 0;
    uint32_t ad = (uint32_t)(delta < 0 ? -delta : delta); /* < 2^24 */
    /* r is at most 2^32: a 32 x 32 product (from halves on a Cortex-M0) or a shift */
    uint64_t m;
#if LUX__MUL_HALVES
    if (!(rc->r >> 32) && ad < 0x10000u) {
        /* a delta under 256 pixels (a small triangle's): two 16 x 16 products, each under 2^32 */
        const uint32_t r = (uint32_t)rc->r;
        m = ((uint64_t)(ad * (r >> 16)) << 16) + ad * (r & 0xffffu);
    } else
#endif
        m = rc->r >> 32 ? (uint64_t)ad << 32 : lux__mulu32(ad, (uint32_t)rc->r); /* < 2^24 2^32 */
    /* shift is 25 + sh >= -6 (area2 >= 1) and <= 41 (area2 < 2^48); m 2^6 < 2^62 */
    uint64_t u;
    int n = rc->shift;
#if NATIVE64
    u = n > 0 ? (m + ((uint64_t)1 << (n - 1))) >> n : m << -n;
#else
    /* the same shifts in 32-bit words (a 64-bit shift by a variable is a library call on a
     * Cortex-M0) */
    if (n > 0) {
        uint32_t hi = (uint32_t)(m >> 32), lo = (uint32_t)m;
        if (n <= 32) {
            uint32_t half = 1u << (n - 1);
            lo += half;
            hi += lo < half; /* the carry */
        } else {
            hi += 1u << (n - 33);
        }
        u = n >= 32 ? hi >> (n - 32) : ((uint64_t)(hi >> n) << 32) | (lo >> n) | (hi << (32 - n));
    } else {
        u = m << -n; /* area2 under 2^7: rare */
    }
#endif
    int64_t b = u > (uint64_t)BASIS_LIMIT ? BASIS_LIMIT : (int64_t)u;
    return delta < 0 ? -b : b;
}

/* Whether every basis value lies strictly within +-m. Below 2^31 (basis_small), deltas up to 2^30
 * (depth, perspective weights) times the basis stay in 63 bits: the triangle is more than about
 * half a pixel thick. Then those planes need no division of their own; their gradients are off by
 * at most 1.5 units instead of 0.5 (2^-30 of the depth range per pixel). One at BASIS_LIMIT
 * belongs to a sliver thinner than the pipeline's sliver test lets through: its gradients may be
 * far off, so its colours need the clamp (raster_prepare). */
static int basis_within(const basis *b, int64_t m)
{
    return b->bx1 < m && b->bx1 > -m && b->bx2 < m && b->bx2 > -m && b->by1 < m && b->by1 > -m && b->by2 < m &&
           b->by2 > -m;
}

#if LUX__MUL_HALVES
/* basis_term of the four deltas of a small triangle in 32-bit words, the same integers: with
 * |delta| < 2^15 (128 pixels) and r < 2^32, m = A 2^16 + B for A = |d| (r >> 16) and
 * B = |d| (r & 0xffff), both under 2^31, and u = round(m 2^-n) is
 *   n in 17 .. 47: (A + floor(B / 2^16) + 2^(n-17)) >> (n - 16), since 2^(n-1) is a multiple of
 *                  2^16 (floor((m + 2^(n-1)) / 2^16) = A + floor(B / 2^16) + 2^(n-17), under 2^32);
 *   n in 1 .. 16:  A 2^(16-n) + ((B + 2^(n-1)) >> n), since A 2^16 is a multiple of 2^n (under
 *                  2^32 when A < 2^(15+n));
 * both under 2^32, so below BASIS_LIMIT. One branch on n for the four (the usual bunny triangle
 * has n about 15); 0 when they do not fit (basis_term then). Out of line: inlined, gcc -Os spills
 * raster_prepare's registers around it. */
__attribute__((noinline)) static int basis_words(basis *b, int32_t d0, int32_t d1, int32_t d2, int32_t d3)
{
    const recip *rc = &b->rc;
    if (rc->r >> 32) return 0;
    const uint32_t rh = (uint32_t)rc->r >> 16, rl = (uint32_t)rc->r & 0xffffu;
    const int n = rc->shift;
    const uint32_t a0 = (uint32_t)(d0 < 0 ? -d0 : d0), a1 = (uint32_t)(d1 < 0 ? -d1 : d1),
                   a2 = (uint32_t)(d2 < 0 ? -d2 : d2), a3 = (uint32_t)(d3 < 0 ? -d3 : d3);
    const uint32_t big = a0 | a1 | a2 | a3;
    if (big >= 0x8000u) return 0;
    uint32_t u0, u1, u2, u3;
    if (n > 16 && n < 48) {
        const uint32_t h = 1u << (n - 17);
        const int s = n - 16;
#define WORDS_HI(a) ((a * rh + ((a * rl) >> 16) + h) >> s)
        u0 = WORDS_HI(a0); u1 = WORDS_HI(a1); u2 = WORDS_HI(a2); u3 = WORDS_HI(a3);
#undef WORDS_HI
    } else if (n >= 1 && n <= 16 && !((big * rh) >> (15 + n))) { /* big rh bounds every A */
        const uint32_t h = 1u << (n - 1);
        const int s = 16 - n;
#define WORDS_LO(a) (((a * rh) << s) + ((a * rl + h) >> n))
        u0 = WORDS_LO(a0); u1 = WORDS_LO(a1); u2 = WORDS_LO(a2); u3 = WORDS_LO(a3);
#undef WORDS_LO
    } else {
        return 0;
    }
    b->bx1 = d0 < 0 ? -(int64_t)u0 : (int64_t)u0;
    b->bx2 = d1 < 0 ? -(int64_t)u1 : (int64_t)u1;
    b->by1 = d2 < 0 ? -(int64_t)u2 : (int64_t)u2;
    b->by2 = d3 < 0 ? -(int64_t)u3 : (int64_t)u3;
    b->small = !((u0 | u1 | u2 | u3) >> 31); /* basis_within(b, 2^31): every |value| under 2^31 */
    return 1;
}
#endif

LUX__INLINE_FAST void basis_setup(basis *b, const lux__rtri *t, int64_t area2)
{
    const lux__rvert *v = t->v;
    recip_setup(&b->rc, area2);
    /* deltas up to 2^24 sub-pixels (coordinates within +-2^23) */
#if LUX__MUL_HALVES
    if (!basis_words(b, v[2].y - v[0].y, v[1].y - v[0].y, v[1].x - v[0].x, v[2].x - v[0].x))
#endif
    {
        b->bx1 = basis_term(v[2].y - v[0].y, &b->rc);
        b->bx2 = basis_term(v[1].y - v[0].y, &b->rc);
        b->by1 = basis_term(v[1].x - v[0].x, &b->rc);
        b->by2 = basis_term(v[2].x - v[0].x, &b->rc);
        b->small = basis_within(b, (int64_t)1 << 31);
    }
    /* floor division by SUB as an arithmetic shift (as fixed.h, every supported compiler) */
    b->i_ref = v[0].x >> LUX_SUBPIXEL_BITS;
    b->r_ref = v[0].y >> LUX_SUBPIXEL_BITS;
    b->dx = b->i_ref * LUX__SUB + HALF - v[0].x;
    b->dy = b->r_ref * LUX__SUB + HALF - v[0].y;
}

/* (gx dx + gy dy + HALF) >> 8 modulo 2^32, all of a plane's reference value that plane_at needs, for
 * gradients |g| < 2^41 and offsets |d| <= 128. On a Cortex-M0 in 32-bit words: with
 * g = gh 2^32 + gm 2^16 + gl (gm, gl 16-bit halves) the sum is H 2^32 + M 2^16 + L, where
 * H = gxh dx + gyh dy (under 2^17), M = gxm dx + gym dy and L = gxl dx + gyl dy + HALF (under
 * 2^24); shifted down 8 bits that is H 2^24 + M 2^8 + floor(L / 2^8), the first two being
 * multiples of 2^8. */
LUX__ALWAYS_INLINE uint32_t ref_offset(int64_t gx, int64_t gy, int32_t dx, int32_t dy)
{
#if LUX__MUL_HALVES
    uint32_t xl = (uint32_t)gx, yl = (uint32_t)gy;
    int32_t h = (int32_t)(gx >> 32) * dx + (int32_t)(gy >> 32) * dy;
    int32_t m = (int32_t)(xl >> 16) * dx + (int32_t)(yl >> 16) * dy;
    int32_t l = (int32_t)(xl & 0xffffu) * dx + (int32_t)(yl & 0xffffu) * dy + HALF;
    return ((uint32_t)h << 24) + ((uint32_t)m << 8) + (uint32_t)(l >> LUX_SUBPIXEL_BITS);
#else
    return (uint32_t)((gx * dx + gy * dy + HALF) >> LUX_SUBPIXEL_BITS);
#endif
}

#if LUX__MUL_HALVES
/* ref_offset for gradients under 2^24 in magnitude (plane_color's): each product is under 2^31,
 * and floor((a + b + HALF) / 2^8) = (a >> 8) + (b >> 8) + (((a & 255) + (b & 255) + HALF) >> 8),
 * all in 32-bit words */
LUX__ALWAYS_INLINE uint32_t ref_offset24(int32_t gx, int32_t gy, int32_t dx, int32_t dy)
{
    const int32_t a = gx * dx, b = gy * dy;
    return (uint32_t)((a >> LUX_SUBPIXEL_BITS) + (b >> LUX_SUBPIXEL_BITS) +
                      (((a & (LUX__SUB - 1)) + (b & (LUX__SUB - 1)) + HALF) >> LUX_SUBPIXEL_BITS));
}
#endif

/* d b for |d|, |b| < 2^31; a Cortex-M0 skips the product of a zero delta (the perspective weight
 * planes have one in each pair) */
LUX__ALWAYS_INLINE int64_t mul_delta(int32_t d, int32_t b)
{
#if LUX__MUL_HALVES
    if (d == 0) return 0;
#endif
    return lux__muls32(d, b);
}

/* A plane through values up to 2^30 (depth, perspective weights) by its own two divisions:
 * d (2^30) times a coordinate difference (2^23) times SUB (2^8) stays below 2^62. Only for slivers
 * (see basis_within): the others take the basis too. */
static void plane_setup_exact(plane *p, const lux__rtri *t, const basis *b, int64_t area2, int32_t a0, int32_t a1,
                              int32_t a2)
{
    const lux__rvert *v = t->v;
    int32_t d1 = a1 - a0, d2 = a2 - a0; /* values in 0..2^30 */
    if (d1 == 0 && d2 == 0) { p->ref = (uint32_t)a0; p->gx = p->gy = 0; return; }
    /* 32 x 32 products: |d| <= 2^30, coordinate differences under 2^24 */
    int64_t nx = lux__muls32(d1, v[2].y - v[0].y) - lux__muls32(d2, v[1].y - v[0].y);
    int64_t ny = lux__muls32(d2, v[1].x - v[0].x) - lux__muls32(d1, v[2].x - v[0].x);
    const int64_t limit = (int64_t)1 << 40; /* |gradient| bound: keeps gx * dx in 64 bits */
    /* n SUB as a shift (|n| SUB < 2^63; converted back modulo 2^64, as gcc and clang do) */
    int64_t gx = div_round_area((int64_t)((uint64_t)nx << LUX_SUBPIXEL_BITS), area2, &b->rc);
    int64_t gy = div_round_area((int64_t)((uint64_t)ny << LUX_SUBPIXEL_BITS), area2, &b->rc);
    gx = gx > limit ? limit : gx < -limit ? -limit : gx;
    gy = gy > limit ? limit : gy < -limit ? -limit : gy;
    p->gx = (uint32_t)gx;
    p->gy = (uint32_t)gy;
    /* the floor division by SUB as an arithmetic shift */
    p->ref = (uint32_t)a0 + ref_offset(gx, gy, b->dx, b->dy);
}

/* The plane through a0, a1, a2 (each in 0..2^30). (Out of line on the Cortex-M0, where the
 * small basis takes plane_small: gcc would inline it into plane_color's rare path and spill
 * raster_prepare's colour loop, +85 instructions a triangle.) */
#if ARMV6M_ASM
__attribute__((noinline))
#endif
static void plane_setup(plane *p, const basis *b, int32_t a0, int32_t a1, int32_t a2)
{
    int32_t d1 = a1 - a0, d2 = a2 - a0;
    if (d1 == 0 && d2 == 0) { p->ref = (uint32_t)a0; p->gx = p->gy = 0; return; }
    const int64_t half = (int64_t)1 << (BASIS_BITS - 1);
    int64_t gx, gy; /* floor divisions by 2^BASIS_BITS as arithmetic shifts */
    if (b->small) {
        /* |d| <= 2^30 and |basis| < 2^31: 32 x 32 products, the sums below 2^62 */
        gx = (mul_delta(d1, (int32_t)b->bx1) - mul_delta(d2, (int32_t)b->bx2) + half) >> BASIS_BITS;
        gy = (mul_delta(d2, (int32_t)b->by1) - mul_delta(d1, (int32_t)b->by2) + half) >> BASIS_BITS;
    } else { /* colour deltas only (under 2^24, see above) */
        gx = ((int64_t)d1 * b->bx1 - (int64_t)d2 * b->bx2 + half) >> BASIS_BITS;
        gy = ((int64_t)d2 * b->by1 - (int64_t)d1 * b->by2 + half) >> BASIS_BITS;
    }
    p->gx = (uint32_t)gx;
    p->gy = (uint32_t)gy;
    /* |gx|, |gy| < 2^34 (deltas times basis over 2^30) */
    p->ref = (uint32_t)a0 + ref_offset(gx, gy, b->dx, b->dy);
}

#if ARMV6M_ASM
/* plane_setup with a small basis (each value within 2^31: the depth plane and the perspective
 * weights' of every triangle but slivers) in Armv6-M instructions: the four 32 x 32 -> 64
 * products as four MULS each with carries (a zero delta's skipped, as mul_delta skips it), the
 * rounding shift by 30 and ref_offset in words; gcc -Os: some 190 instructions a plane, here about
 * 150. The same integers (embedded/fw_spans.c and fw_scene.c check the bytes under QEMU). */
#define SMUL64 LUX__ASM_SMUL64 /* (math/asm_armv6m.h) */
/* (d at [sp + D]) times the basis word at [r7 + W], into r2:r3 (0 for d = 0); r0, r1, r4 clobbered */
#define DELTA_TIMES(D, W, L)                                                                             \
    "movs r2, #0\n\t"                                                                                    \
    "movs r3, #0\n\t"                                                                                    \
    "ldr r0, [sp, #" D "]\n\t"                                                                           \
    "cmp r0, #0\n\t"                                                                                     \
    "beq " L "f\n\t"                                                                                     \
    "ldr r1, [r7, #" W "]\n\t"                                                                           \
    SMUL64("r0", "r1", "r2", "r3", "r4")                                                                 \
    L ":\n\t"
/* a gradient: (r2:r3 - r5:r6 + 2^29) >> 30 in r6 (low word) and r5 (high) */
#define GRADIENT                                                                                         \
    "subs r3, r3, r6\n\t"                                                                                \
    "sbcs r2, r5\n\t"                                                                                    \
    "movs r5, #1\n\t"                                                                                    \
    "lsls r5, r5, #29\n\t"                                                                               \
    "movs r6, #0\n\t"                                                                                    \
    "adds r3, r3, r5\n\t"                                                                                \
    "adcs r2, r6\n\t"                                                                                    \
    "lsrs r6, r3, #30\n\t"                                                                               \
    "lsls r5, r2, #2\n\t"                                                                                \
    "orrs r6, r5\n\t"                                                                                    \
    "asrs r5, r2, #30\n\t"
LUX__ASM_FUNCTION static void plane_small(plane *p LUX__ASM_ARG, const basis *b LUX__ASM_ARG,
                                                         int32_t a0 LUX__ASM_ARG, int32_t a1 LUX__ASM_ARG,
                                                         int32_t a2 LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "push {r4, r5, r6, r7, lr}\n\t"
                     "ldr r4, [sp, #20]\n\t"     /* a2 */
                     "subs r3, r3, r2\n\t"       /* d1 */
                     "subs r4, r4, r2\n\t"       /* d2 */
                     "movs r5, r3\n\t"
                     "orrs r5, r4\n\t"
                     "bne 1f\n\t"
                     "str r2, [r0, #0]\n\t"      /* a constant: ref a0, no gradient */
                     "str r5, [r0, #4]\n\t"
                     "str r5, [r0, #8]\n\t"
                     "pop {r4, r5, r6, r7, pc}\n"
                     "1:\n\t"
                     "sub sp, #24\n\t"           /* [0] d1, [4] d2, [8] a0, [12] p, [16] gx (low, high) */
                     "str r3, [sp, #0]\n\t"
                     "str r4, [sp, #4]\n\t"
                     "str r2, [sp, #8]\n\t"
                     "str r0, [sp, #12]\n\t"
                     "movs r7, r1\n\t"           /* b */
                     /* gx = (d1 bx1 - d2 bx2 + 2^29) >> 30 */
                     DELTA_TIMES("4", "8", "2")
                     "movs r5, r2\n\t"
                     "movs r6, r3\n\t"
                     DELTA_TIMES("0", "0", "3")
                     GRADIENT
                     "str r6, [sp, #16]\n\t"
                     "str r5, [sp, #20]\n\t"
                     /* gy = (d2 by1 - d1 by2 + 2^29) >> 30 */
                     DELTA_TIMES("0", "24", "4")
                     "movs r5, r2\n\t"
                     "movs r6, r3\n\t"
                     DELTA_TIMES("4", "16", "5")
                     GRADIENT
                     /* ref = a0 + ref_offset(gx, gy, dx, dy): h 2^24 + m 2^8 + floor(l / 2^8) */
                     "ldr r0, [r7, #44]\n\t"     /* dx */
                     "ldr r1, [r7, #48]\n\t"     /* dy */
                     "muls r5, r1\n\t"           /* gy's high word dy */
                     "ldr r2, [sp, #20]\n\t"
                     "muls r2, r0\n\t"           /* gx's high word dx */
                     "adds r5, r5, r2\n\t"       /* h */
                     "ldr r2, [sp, #16]\n\t"     /* gx's low word */
                     "lsrs r3, r2, #16\n\t"
                     "muls r3, r0\n\t"
                     "uxth r2, r2\n\t"
                     "muls r2, r0\n\t"           /* x's m and l */
                     "lsrs r4, r6, #16\n\t"
                     "muls r4, r1\n\t"
                     "adds r3, r3, r4\n\t"       /* m */
                     "uxth r4, r6\n\t"
                     "muls r4, r1\n\t"
                     "adds r2, r2, r4\n\t"
                     "adds r2, #128\n\t"         /* l (+ HALF) */
                     "asrs r2, r2, #8\n\t"
                     "lsls r3, r3, #8\n\t"
                     "adds r2, r2, r3\n\t"
                     "lsls r5, r5, #24\n\t"
                     "adds r2, r2, r5\n\t"
                     "ldr r3, [sp, #8]\n\t"
                     "adds r2, r2, r3\n\t"       /* ref */
                     "ldr r0, [sp, #12]\n\t"
                     "ldr r3, [sp, #16]\n\t"
                     "str r2, [r0, #0]\n\t"
                     "str r3, [r0, #4]\n\t"
                     "str r6, [r0, #8]\n\t"
                     "add sp, #24\n\t"
                     "pop {r4, r5, r6, r7, pc}\n\t"
                     ".syntax divided");
}
#undef GRADIENT
#undef DELTA_TIMES
#undef SMUL64
/* (the basis words and offsets, the plane's fields at the assembly's offsets) */
typedef char plane_small_layout[offsetof(basis, bx1) == 0 && offsetof(basis, bx2) == 8 && offsetof(basis, by1) == 16 &&
                                        offsetof(basis, by2) == 24 && offsetof(basis, dx) == 44 &&
                                        offsetof(basis, dy) == 48 && offsetof(plane, ref) == 0 && HALF == 128 &&
                                        LUX_SUBPIXEL_BITS == 8 ? 1 : -1];
#define plane_setup_small plane_small
#else
#define plane_setup_small plane_setup
#endif

/* The plane of a colour channel, c0, c1, c2 in 1/256 level (the plane in 2^-16 level): plane_setup's
 * bits. When the basis fits 32 bits and both deltas are under 2^14 (64 levels, the usual small
 * triangle), in 32-bit words: with a = A - A0 = e 2^8 and b = bh 2^16 + bl (bl 16 bits),
 *   e1 bx1 - e2 bx2 = P 2^16 + Q,  P = e1 bx1h - e2 bx2h (under 2^30), Q = e1 bx1l - e2 bx2l (under 2^31)
 * and gx = floor((2^8 (P 2^16 + Q) + 2^29) / 2^30) = floor((P + floor(Q / 2^16) + 2^5) / 2^6), since
 * the dropped low bits of Q are a fraction of one unit of the inner sum. */
static void plane_color(plane *p, const basis *b, int32_t c0, int32_t c1, int32_t c2)
{
#if LUX__MUL_HALVES
    int32_t e1 = c1 - c0, e2 = c2 - c0;
    if (b->small && (uint32_t)(e1 + 0x3fff) < 0x7fffu && (uint32_t)(e2 + 0x3fff) < 0x7fffu) {
        if (e1 == 0 && e2 == 0) { p->ref = (uint32_t)c0 << 8; p->gx = p->gy = 0; return; }
        int32_t bx1 = (int32_t)b->bx1, bx2 = (int32_t)b->bx2, by1 = (int32_t)b->by1, by2 = (int32_t)b->by2;
        int32_t px = e1 * (bx1 >> 16) - e2 * (bx2 >> 16), qx = e1 * (bx1 & 0xffff) - e2 * (bx2 & 0xffff);
        int32_t py = e2 * (by1 >> 16) - e1 * (by2 >> 16), qy = e2 * (by1 & 0xffff) - e1 * (by2 & 0xffff);
        int32_t gx = (px + (qx >> 16) + 32) >> 6, gy = (py + (qy >> 16) + 32) >> 6; /* under 2^24 */
        p->gx = (uint32_t)gx;
        p->gy = (uint32_t)gy;
        p->ref = ((uint32_t)c0 << 8) + ref_offset24(gx, gy, b->dx, b->dy);
        return;
    }
#endif
#if ARMV6M_ASM
    if (b->small) { plane_small(p, b, c0 << 8, c1 << 8, c2 << 8); return; }
#endif
    plane_setup(p, b, c0 << 8, c1 << 8, c2 << 8);
}

/* The plane's value modulo 2^32 (see the top of this file): 32-bit products only, because the exact
 * value reduced modulo 2^32 is the sum of the reduced terms. */
#define PLANE_FROM(ref, p, di, dr) ((ref) + (p)->gx * (uint32_t)(di) + (p)->gy * (uint32_t)(dr)) /* (another ref) */
LUX__ALWAYS_INLINE uint32_t plane_at(const plane *p, int32_t di, int32_t dr)
{
    return PLANE_FROM(p->ref, p, di, dr);
}

static inline int depth_pass(unsigned func, uint32_t z, uint32_t stored)
{
    switch (func) {
    case 0: return 0;                /* NEVER */
    case 1: return z < stored;       /* LESS */
    case 2: return z == stored;      /* EQUAL */
    case 3: return z <= stored;      /* LEQUAL */
    case 4: return z > stored;       /* GREATER */
    case 5: return z != stored;      /* NOTEQUAL */
    case 6: return z >= stored;      /* GEQUAL */
    default: return 1;               /* ALWAYS */
    }
}

/* 8-bit level of an interpolated colour (units of 2^-16 level, modulo 2^32), rounded, clamped. */
LUX__ALWAYS_INLINE unsigned level_of(uint32_t v)
{
    if (v > (255u << 16)) v = (int32_t)v < 0 ? 0u : (255u << 16); /* one compare when in range */
    return (v + 0x8000u) >> 16;
}

LUX__ALWAYS_INLINE uint32_t depth_of(uint32_t v)
{
    int32_t s = (int32_t)v;
    return s <= 0 ? 0u : (uint32_t)s >= LUX__Z_ONE ? LUX__Z_ONE : (uint32_t)s;
}

/* 16-bit depth of a 2^-30 depth: z * 65535 / 2^30 without a 64-bit product (1.0 -> 65535) */
static inline uint32_t depth16_of(uint32_t z)
{
    return (z - (z >> 16)) >> 14;
}

#if ARMV6M_ASM
/* tri565's rows (below); kept in the set-up so that a band continues the band before's */
typedef struct tri565 {
    int32_t e[3], eb[3];      /* +0: the entering edges and the third at the row's first pixel; a row's steps */
    int32_t ea[3], width;     /* +24: a pixel's steps in the scan's direction; the box's width */
    uint32_t v0[3], v0y[3];   /* +40: depth, red and green at (x0, row); their row steps */
    uint32_t v1[3], v1y[3];   /* +64: blue at (x0, row), the row's colour pointer at x0, depth - colour; steps */
    uint32_t gx[4];           /* +88: depth, red, green and blue a pixel */
    int32_t rows;             /* +104 */
    int32_t backward;         /* +108: scanned from x1 - 1 */
} tri565;
typedef char tri565_layout[offsetof(tri565, eb) == 12 && offsetof(tri565, ea) == 24 && offsetof(tri565, v0) == 40 &&
                                   offsetof(tri565, v1) == 64 && offsetof(tri565, gx) == 88 &&
                                   offsetof(tri565, rows) == 104 && offsetof(tri565, backward) == 108 ? 1 : -1];
#endif

/* (what the pixel loops read first: a Cortex-M0 loads a word with an immediate offset only within
 * the first 128 bytes of a structure, so the loops' fields come first: the target, the reference
 * pixel, depth, then the affine or the perspective planes; -50 K instructions a bunny frame against
 * the perspective fields first, and the perspective loop's 210 instructions a pixel back to 196) */
struct lux__rsetup {
    const lux__target *t;
    int32_t i_ref, r_ref;
    plane z;
    /* a triangle is drawn affine or perspective-correct, never both: each loop's planes start at
     * the same place, within a Cortex-M0's reach */
    union {
        struct {
            plane c[4];           /* colour planes in 2^-16 level */
#if ARMV6M_ASM
            uint32_t c565[3];     /* the assembly RGB565 loops' references: red, green, blue's c[k].ref
                                     with the rounding (2^15) and green's table offset (2^24) added */
#endif
        } a;                      /* affine */
        struct {
            plane q, p1, p2;      /* sum of weights, weights of vertices 1 and 2 */
            int32_t pbase[4], pd1[4], pd2[4]; /* persp_level's base and colour deltas */
        } p;                      /* perspective-correct */
    } u;
    lux_format format;
    unsigned func;
    int test, write, dither, perspective;
    int fast;             /* RGBA8888, 32-bit depth LESS or LEQUAL written (or no test), affine */
    int in_range;         /* every colour stays inside (0, 255) levels: no clamp needed */
    void (*draw)(const struct lux__rsetup *s, int row, int x0, int x1); /* span_choose's pick */
#if ARMV6M_ASM
    /* tri565's state after the rows it drew, which continue at row tr_row (-1: none): a triangle
     * that reaches into the next band is drawn there from them (its edges and values already
     * stepped to that row) instead of set up again; only the band's pointers are new */
    int32_t tr_row;
    tri565 tr;
#endif
};
typedef struct lux__rsetup span_ctx;

size_t lux__raster_setup_size(void) { return sizeof(span_ctx); }

/* span_phong's vertex colours: vertex 0's and the differences to 1 and 2, in 2^-16 level */
typedef struct phong_colors {
    int64_t c0[4], dc1[4], dc2[4];
} phong_colors;

/* Perspective-correct weights of vertices 1 and 2 at a pixel (GL 1.5, section 3.5.1): p / q with
 * 14 fraction bits, in 32-bit arithmetic (a Cortex-M0 has neither a 64-bit multiply nor a divide):
 * q and p (at most 2^30, p <= q) are taken down to 16 bits first, a relative error of 2^-15. One
 * reciprocal r = 2^30 / q serves both weights (one division a pixel, not two); r and p r / 2^16
 * are rounded, so a weight is within one unit of p 2^14 / q. The weights are kept convex (w1 + w2 <= 1, so w0 >= 0): the
 * colour is then a weighted mean of the vertex colours, in range without a clamp. */
#define PERSP_ONE (1 << 14)
/* floor((2^30 + q/2) / q), 2^30 / q rounded, for q in 1 .. 2^17. A Cortex-M0 has no divider, so
 * for q >= 2^13 (weights summing to at least an eighth) it takes fixed.h's Newton steps and an
 * exact correction by the remainder. */
#if LUX__MUL_HALVES
/* q in 2^13 .. 2^15 (a triangle whose far vertex is over twice as far as its near one; since
 * clipping keeps the guard band, a floor reaching past the screen): q 2^s in 2^15 .. 2^16, whose
 * reciprocal times 2^s is within 2^(s+1) of q's, corrected by the remainder (r q <= 2^30 + 2^17).
 * Out of line: one copy for the rarer case, still a quarter of a __udivsi3 call. */
__attribute__((noinline)) static uint32_t persp_recip_low(uint32_t q, uint32_t n)
{
    int s = q >= 0x4000u ? 1 : 2;
    uint32_t qs = q << s;
    return lux__recip_exact((int32_t)((uint32_t)lux__recip_newton(qs, ((uint32_t)1 << 30) + (qs >> 1)) << s), q, n);
}
#endif

LUX__ALWAYS_INLINE uint32_t persp_recip(uint32_t q)
{
    uint32_t n = ((uint32_t)1 << 30) + (q >> 1);
#if LUX__MUL_HALVES
    if (q >= 0x8000u) return lux__recip_exact(lux__recip_newton(q, n), q, n);
    if (q >= 0x2000u) return persp_recip_low(q, n);
#endif
    return n / q;
}

LUX__ALWAYS_INLINE void persp_weights(uint32_t q, uint32_t p1, uint32_t p2, int32_t *w1, int32_t *w2)
{
    int32_t qs = (int32_t)q, a = (int32_t)p1, b = (int32_t)p2;
    uint32_t q16 = qs > (1 << 14) ? (uint32_t)qs >> 14 : 1u; /* 1 .. 2^17 */
    uint32_t a16 = a > 0 ? (uint32_t)a >> 14 : 0u, b16 = b > 0 ? (uint32_t)b >> 14 : 0u;
    a16 = a16 < q16 ? a16 : q16; /* p <= q inside the triangle; rounding must not pass it */
    b16 = b16 < q16 ? b16 : q16;
    uint32_t r = persp_recip(q16); /* rounded, as the weights */
    /* a16 r <= q16 r <= 2^30 + 2^16: no overflow, and x, y <= 2^14 + 1 */
    uint32_t x = (a16 * r + (1u << 15)) >> 16, y = (b16 * r + (1u << 15)) >> 16;
    x = x < PERSP_ONE ? x : PERSP_ONE;
    *w1 = (int32_t)x;
    *w2 = (int32_t)(y < PERSP_ONE - x ? y : PERSP_ONE - x);
}

/* The 8-bit level of c0 + w1 d1 + w2 d2 for colours in 1/256 level, rounded: `base` is
 * c0 2^14 + 2^21 (the rounding), per triangle. With convex weights every partial sum is a mean of
 * colours up to 255 x 256, times 2^14: below 2^31, no overflow and no clamp. */
LUX__ALWAYS_INLINE unsigned persp_level(int32_t base, int32_t d1, int32_t d2, int32_t w1, int32_t w2)
{
    return (unsigned)((base + w1 * d1 + w2 * d2) >> 22);
}

/* Depth test and write at pixel x; returns whether the fragment survives. */
LUX__ALWAYS_INLINE int depth_stage(const span_ctx *s, uint8_t *drow, int x, uint32_t z, int d16)
{
    uint32_t zz = depth_of(z);
    if (d16) { /* aligned (lux_init checks): plain loads and stores, not 2-byte memcpy calls */
        uint16_t *p = (uint16_t *)(void *)drow + x;
        uint32_t z16 = depth16_of(zz);
        if (!depth_pass(s->func, z16, *p)) return 0;
        if (s->write) *p = (uint16_t)z16;
    } else {
        uint32_t *p = (uint32_t *)(void *)drow + x;
        if (!depth_pass(s->func, zz, *p)) return 0;
        if (s->write) *p = zz;
    }
    return 1;
}

LUX__ALWAYS_INLINE void span_fmt(const span_ctx *s, int row, int x0, int x1, const lux_format format)
{
    const lux__target *t = s->t;
    uint8_t *crow = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride;
    uint8_t *drow = (t->depth && s->test) ? t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride : NULL;
    int d16 = t->depth_format == LUX_DEPTH16;
    int32_t di = x0 - s->i_ref, dr = row - s->r_ref;
    uint32_t z = plane_at(&s->z, di, dr), gz = (uint32_t)s->z.gx;
    if (!s->perspective) {
        uint32_t c0 = plane_at(&s->u.a.c[0], di, dr), c1 = plane_at(&s->u.a.c[1], di, dr);
        uint32_t c2 = plane_at(&s->u.a.c[2], di, dr), c3 = plane_at(&s->u.a.c[3], di, dr);
        uint32_t g0 = (uint32_t)s->u.a.c[0].gx, g1 = (uint32_t)s->u.a.c[1].gx, g2 = (uint32_t)s->u.a.c[2].gx, g3 = (uint32_t)s->u.a.c[3].gx;
        for (int x = x0; x < x1; x++, z += gz, c0 += g0, c1 += g1, c2 += g2, c3 += g3) {
            if (drow && !depth_stage(s, drow, x, z, d16)) continue;
            lux__put_pixel(format, crow, x, level_of(c0), level_of(c1), level_of(c2), level_of(c3), s->dither, row);
        }
        return;
    }
    uint32_t q = plane_at(&s->u.p.q, di, dr), p1 = plane_at(&s->u.p.p1, di, dr), p2 = plane_at(&s->u.p.p2, di, dr);
    uint32_t gq = (uint32_t)s->u.p.q.gx, gp1 = (uint32_t)s->u.p.p1.gx, gp2 = (uint32_t)s->u.p.p2.gx;
    for (int x = x0; x < x1; x++, z += gz, q += gq, p1 += gp1, p2 += gp2) {
        if (drow && !depth_stage(s, drow, x, z, d16)) continue;
        int32_t w1, w2;
        persp_weights(q, p1, p2, &w1, &w2);
        unsigned l[4];
        for (int k = 0; k < 4; k++) l[k] = persp_level(s->u.p.pbase[k], s->u.p.pd1[k], s->u.p.pd2[k], w1, w2);
        lux__put_pixel(format, crow, x, l[0], l[1], l[2], l[3], s->dither, row);
    }
}

/* Per-pixel shading: perspective-correct barycentric weights of vertices 1 and 2 (16 fraction bits;
 * for an affine triangle the weights are the screen-space ones), the varyings and the vertex colour
 * interpolated with them, the pipeline's shade function for the colour. Depth is tested first, so
 * hidden pixels cost no lighting. */
static void span_phong(const span_ctx *s, const phong_colors *pc, const lux__varyings *vy, int back, int row, int x0,
                       int x1)
{
    const lux__target *t = s->t;
    uint8_t *crow = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride;
    uint8_t *drow = (t->depth && s->test) ? t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride : NULL;
    int d16 = t->depth_format == LUX_DEPTH16;
    int32_t di = x0 - s->i_ref, dr = row - s->r_ref;
    uint32_t z = plane_at(&s->z, di, dr), gz = (uint32_t)s->z.gx;
    uint32_t q = plane_at(&s->u.p.q, di, dr), p1 = plane_at(&s->u.p.p1, di, dr), p2 = plane_at(&s->u.p.p2, di, dr);
    uint32_t gq = (uint32_t)s->u.p.q.gx, gp1 = (uint32_t)s->u.p.p1.gx, gp2 = (uint32_t)s->u.p.p2.gx;
    for (int x = x0; x < x1; x++, z += gz, q += gq, p1 += gp1, p2 += gp2) {
        if (drow && !depth_stage(s, drow, x, z, d16)) continue;
        int32_t qs = (int32_t)q;
        int64_t qq = qs > 0 ? qs : 1;
        int64_t w1 = (int64_t)(int32_t)p1 * 65536 / qq, w2 = (int64_t)(int32_t)p2 * 65536 / qq;
        int32_t var[LUX__VARYINGS];
        for (int k = 0; k < LUX__VARYINGS; k++) {
            int64_t a = vy->v[0][k], d1 = (int64_t)vy->v[1][k] - a, d2 = (int64_t)vy->v[2][k] - a;
            int64_t v = a + (w1 * d1 + w2 * d2) / 65536;
            var[k] = (int32_t)(v > INT32_MAX ? INT32_MAX : v < -INT32_MAX ? -INT32_MAX : v);
        }
        int64_t col[4];
        for (int k = 0; k < 4; k++) col[k] = pc->c0[k] + (w1 * pc->dc1[k] + w2 * pc->dc2[k]) / 65536;
        unsigned l[4];
        t->shade(t->shade_user, var, col, back, l);
        lux__put_pixel(s->format, crow, x, l[0], l[1], l[2], l[3], s->dither, row);
    }
}

/* span_fast's depth test and write at pixel x (LESS, or LEQUAL when le is 1) */
LUX__ALWAYS_INLINE int depth_fast(uint16_t *z16, uint32_t *z32, int x, uint32_t z, const uint32_t le, const int clamp,
                                  const int d16)
{
    uint32_t zz = clamp ? depth_of(z) : z;
    if (d16) {
        uint32_t zs = depth16_of(zz);
        if (!(zs < (uint32_t)z16[x] + le)) return 0;
        z16[x] = (uint16_t)zs;
    } else {
        if (!(zz < z32[x] + le)) return 0;
        z32[x] = zz;
    }
    return 1;
}

LUX__ALWAYS_INLINE void fast_store(uint8_t *crow, int x, unsigned r, unsigned g, unsigned b, unsigned a,
                                   const lux_format format)
{
    if (format == LUX_RGBA8888) {
        uint8_t *p = crow + 4 * x;
        p[0] = (uint8_t)r; p[1] = (uint8_t)g; p[2] = (uint8_t)b; p[3] = (uint8_t)a;
    } else {
        unsigned v = ((unsigned)lux__quant5[r] << 11) | ((unsigned)lux__quant6[g] << 5) | lux__quant5[b];
        lux__store565(crow + 2 * x, v, format == LUX_RGB565BE);
    }
}

/* The vector code's planes at pixel (i_ref + di, r_ref + dr) and their steps a pixel: perspective
 * weights and persp_level's colour terms, or the affine colour planes; with le and the modes. */
LUX__ALWAYS_INLINE void span_planes(lux__span_rgba *v, const span_ctx *s, int32_t di, int32_t dr, const int clamp,
                                    const int persp)
{
    v->z = plane_at(&s->z, di, dr); v->gz = (uint32_t)s->z.gx;
    v->le = s->func == 3; v->clamp = clamp; v->persp = persp;
    if (persp) {
        v->q = plane_at(&s->u.p.q, di, dr); v->p1 = plane_at(&s->u.p.p1, di, dr); v->p2 = plane_at(&s->u.p.p2, di, dr);
        v->gq = (uint32_t)s->u.p.q.gx; v->gp1 = (uint32_t)s->u.p.p1.gx; v->gp2 = (uint32_t)s->u.p.p2.gx;
        for (int k = 0; k < 4; k++) { v->base[k] = s->u.p.pbase[k]; v->d1[k] = s->u.p.pd1[k]; v->d2[k] = s->u.p.pd2[k]; }
    } else {
        for (int k = 0; k < 4; k++) { v->c[k] = plane_at(&s->u.a.c[k], di, dr); v->g[k] = (uint32_t)s->u.a.c[k].gx; }
    }
}

/* The common cases in loops of their own: RGBA8888 or RGB565 (either byte order), 16- or 32-bit
 * depth LESS or LEQUAL and written (or no depth test), affine or (`persp`) perspective-correct
 * colours; spans too short for a vector block skip its set-up. `clamp` is 0 when the
 * triangle's colours and depth cannot leave their range (then clamping changes nothing). The depth
 * buffer is accessed as aligned words (lux_init checks the alignment). */
LUX__ALWAYS_INLINE void span_fast(const span_ctx *s, int row, int x0, int x1, const int clamp,
                                  const lux_format format, const int d16, const int persp)
{
    const lux__target *t = s->t;
    uint8_t *crow = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride;
    uint8_t *zbase = (t->depth && s->test) ? t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride : NULL;
    uint32_t *z32 = (uint32_t *)(void *)zbase;
    uint16_t *z16 = (uint16_t *)(void *)zbase;
    int32_t di = x0 - s->i_ref, dr = row - s->r_ref;
    if (LUX__SPAN_SIMD_HOST && format == LUX_RGBA8888 && !d16 && x1 - x0 >= 2) { /* the host's vector unit */
        lux__span_rgba v;
        v.color = crow; v.depth = z32; v.x0 = x0; v.x1 = x1;
        span_planes(&v, s, di, dr, clamp, persp);
        int done = lux__span_rgba_simd(&v);
        if (done == x1 - x0) return; /* the whole span (AVX2): no scalar planes to set up */
        x0 += done; di += done;
    }
    uint32_t z = plane_at(&s->z, di, dr);
    const uint32_t le = s->func == 3; /* LEQUAL: z <= stored, i.e. z < stored + 1 */
    if (persp) {
        /* the gradients are read from s in the loop, not held: a Cortex-M0 has too few registers
         * for them and the loop's values, and a reload is cheaper than a spill and a reload */
        uint32_t q = plane_at(&s->u.p.q, di, dr), p1 = plane_at(&s->u.p.p1, di, dr), p2 = plane_at(&s->u.p.p2, di, dr);
        for (int x = x0; x < x1; x++, z += s->z.gx, q += s->u.p.q.gx, p1 += s->u.p.p1.gx, p2 += s->u.p.p2.gx) {
            if (zbase && !depth_fast(z16, z32, x, z, le, clamp, d16)) continue;
            int32_t w1, w2;
            persp_weights(q, p1, p2, &w1, &w2);
            unsigned r = persp_level(s->u.p.pbase[0], s->u.p.pd1[0], s->u.p.pd2[0], w1, w2);
            unsigned g = persp_level(s->u.p.pbase[1], s->u.p.pd1[1], s->u.p.pd2[1], w1, w2);
            unsigned b = persp_level(s->u.p.pbase[2], s->u.p.pd1[2], s->u.p.pd2[2], w1, w2);
            unsigned a = format == LUX_RGBA8888 ? persp_level(s->u.p.pbase[3], s->u.p.pd1[3], s->u.p.pd2[3], w1, w2) : 0u;
            fast_store(crow, x, r, g, b, a, format);
        }
        return;
    }
    uint32_t gz = s->z.gx;
    uint32_t c0 = plane_at(&s->u.a.c[0], di, dr), c1 = plane_at(&s->u.a.c[1], di, dr);
    uint32_t c2 = plane_at(&s->u.a.c[2], di, dr), c3 = plane_at(&s->u.a.c[3], di, dr);
    uint32_t g0 = s->u.a.c[0].gx, g1 = s->u.a.c[1].gx, g2 = s->u.a.c[2].gx, g3 = s->u.a.c[3].gx;
    for (int x = x0; x < x1; x++, z += gz, c0 += g0, c1 += g1, c2 += g2, c3 += g3) {
        if (zbase && !depth_fast(z16, z32, x, z, le, clamp, d16)) continue;
        unsigned r, g, b, a;
        if (clamp) { r = level_of(c0); g = level_of(c1); b = level_of(c2); a = level_of(c3); }
        else { r = (c0 + 0x8000u) >> 16; g = (c1 + 0x8000u) >> 16; b = (c2 + 0x8000u) >> 16; a = (c3 + 0x8000u) >> 16; }
        fast_store(crow, x, r, g, b, a, format);
    }
}

#if !NATIVE64 && defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__) && \
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define SPAN565_SMALL 1
/* span_fast's RGB565 loop with 16-bit depth, LESS or LEQUAL, colours in range, for a 32-bit core
 * with few registers (the bunny's spans on a Cortex-M0): one pointer walks the colour row and
 * reaches the depth row at a fixed distance, a pixel is one halfword store (the buffer is aligned:
 * span_choose), and RGB565's two tables are one array (the green index offset by 256 in its plane's
 * start), so the loop's values fit the eight low registers and its steps the high ones; gcc -Os
 * spilled span_fast's to the stack (52 instructions a pixel). The same bytes as span_fast. */
LUX__ALWAYS_INLINE void span565_small(const span_ctx *s, int row, int x0, int x1, const int clamp, const int le)
{
    const lux__target *t = s->t;
    uint8_t *p = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride + 2 * (size_t)x0;
    uint8_t *const end = p + 2 * (size_t)(x1 - x0);
    /* (as integers: the two rows are different objects) */
    const uintptr_t to_depth =
        (uintptr_t)(t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride + 2 * (size_t)x0) - (uintptr_t)p;
    const int32_t di = x0 - s->i_ref, dr = row - s->r_ref;
    uint32_t z = plane_at(&s->z, di, dr);
    /* level (v + 2^15) >> 16 as span_fast's exact loop (level_of where colours may leave their
     * range); green's from the table's second half */
    const uint32_t round = clamp ? 0u : 0x8000u, green = clamp ? 0u : 256u << 16;
    uint32_t r = plane_at(&s->u.a.c[0], di, dr) + round, g = plane_at(&s->u.a.c[1], di, dr) + round + green;
    uint32_t b = plane_at(&s->u.a.c[2], di, dr) + round;
    const uint32_t gz = s->z.gx, gr = s->u.a.c[0].gx, gg = s->u.a.c[1].gx, gb = s->u.a.c[2].gx;
    const uint8_t *q = lux__quant56;
    for (; p < end; p += 2, z += gz, r += gr, g += gg, b += gb) {
        uint32_t zs = depth16_of(clamp ? depth_of(z) : z);
        uint16_t *zp = (uint16_t *)(void *)((uintptr_t)p + to_depth);
        if (le ? zs > *zp : zs >= *zp) continue;
        *zp = (uint16_t)zs;
        unsigned ri = clamp ? level_of(r) : r >> 16, gi = clamp ? 256 + level_of(g) : g >> 16;
        unsigned bi = clamp ? level_of(b) : b >> 16;
        *(uint16_t *)(void *)p = (uint16_t)(((unsigned)q[ri] << 11) | ((unsigned)q[gi] << 5) | q[bi]);
    }
}
#define SPAN565(name, clamp, le) \
    static void name(const span_ctx *s, int row, int x0, int x1) { span565_small(s, row, x0, x1, clamp, le); }
#if ARMV6M_ASM /* its unclamped loops in Armv6-M assembly */
/* span565_small without the clamp in Armv6-M instructions, set-up included: the loop's values in
 * the eight low registers, its steps, blue and the end in high ones (ADD, MOV and CMP take those;
 * GCC refuses the h constraint in Thumb-1 code, so they are clobbered by name); the inputs'
 * registers become the table (s), depth (row), red (x0) and green (x1). gcc -Os kept two of the
 * loop's values on the stack: 34 instructions a pixel drawn, here 26 (the set-up is about as long,
 * some 80 with the high registers' saves). The same arithmetic modulo 2^32 as span565_small;
 * embedded/fw_spans.c checks it under QEMU against the host's bytes (make test-cross). BR skips
 * the pixel: bhs for LESS (zs >= stored fails), bhi for LEQUAL. */
#define SPAN565_ASM_BODY(BR)                                                                                  \
    do {                                                                                                      \
        /* every operand in r0 .. r6 by name and r7 saved around its use (a temporary), so that a                \
         * build with a frame pointer in r7 (-O0, -fno-omit-frame-pointer) compiles it too */                 \
        register const span_ctx *s_ __asm__("r0") = s;                                                        \
        register int row_ __asm__("r1") = row, x0_ __asm__("r2") = x0, x1_ __asm__("r3") = x1;               \
        register uint32_t p_ __asm__("r4"), td_ __asm__("r5"), t1_ __asm__("r6");                            \
        __asm__ volatile(".syntax unified\n\t" /* (GCC wraps Thumb-1 inline assembly in divided syntax) */   \
                         "push {r7}\n\t"                                                                        \
                         "ldr %[t1], [%[s], %[o_t]]\n\t"                                                      \
                         "ldr %[p], [%[t1], %[o_y0]]\n\t"                                                     \
                         "subs %[p], %[row], %[p]\n\t"           /* rows into the buffers */                 \
                         "ldr %[td], [%[t1], %[o_ds]]\n\t"                                                    \
                         "muls %[td], %[p]\n\t"                                                               \
                         "ldr r7, [%[t1], %[o_d]]\n\t"                                                     \
                         "adds %[td], %[td], r7\n\t"          /* the depth row */                          \
                         "ldr r7, [%[t1], %[o_cs]]\n\t"                                                    \
                         "muls %[p], r7\n\t"                                                               \
                         "ldr r7, [%[t1], %[o_c]]\n\t"                                                     \
                         "adds %[p], %[p], r7\n\t"            /* the colour row */                         \
                         "subs %[td], %[td], %[p]\n\t"           /* depth - colour, both + 2 x0 */            \
                         "lsls %[t1], %[x0], #1\n\t"                                                          \
                         "adds %[p], %[p], %[t1]\n\t"            /* p: pixel x0 */                           \
                         "subs r7, %[x1], %[x0]\n\t"                                                       \
                         "lsls r7, r7, #1\n\t"                                                          \
                         "adds r7, %[p], r7\n\t"                                                        \
                         "mov lr, r7\n\t"                     /* the end */                               \
                         "ldr %[t1], [%[s], %[o_ir]]\n\t"                                                     \
                         "subs %[x0], %[x0], %[t1]\n\t"          /* di */                                    \
                         "ldr %[t1], [%[s], %[o_rr]]\n\t"                                                     \
                         "subs %[row], %[row], %[t1]\n\t"        /* dr */                                    \
                         /* blue: ref + gx di + gy dr + 2^15 in r8, its step in r12 */                        \
                         "ldr %[t1], [%[s], %[o_b]+4]\n\t"                                                     \
                         "mov r12, %[t1]\n\t"                                                                 \
                         "muls %[t1], %[x0]\n\t"                                                              \
                         "ldr r7, [%[s], %[o_b]+8]\n\t"                                                     \
                         "muls r7, %[row]\n\t"                                                             \
                         "adds %[t1], %[t1], r7\n\t"                                                       \
                         "ldr r7, [%[s], %[o_b5]]\n\t"                                                     \
                         "adds %[t1], %[t1], r7\n\t"                                                       \
                         "mov r8, %[t1]\n\t"                                                                  \
                         /* green + 2^15 + 2^24 (the table's second half) in x1, its step in r11 */           \
                         "ldr %[t1], [%[s], %[o_g]+4]\n\t"                                                     \
                         "mov r11, %[t1]\n\t"                                                                 \
                         "muls %[t1], %[x0]\n\t"                                                              \
                         "ldr %[x1], [%[s], %[o_g]+8]\n\t"                                                     \
                         "muls %[x1], %[row]\n\t"                                                             \
                         "adds %[x1], %[x1], %[t1]\n\t"                                                       \
                         "ldr %[t1], [%[s], %[o_g5]]\n\t"                                                     \
                         "adds %[x1], %[x1], %[t1]\n\t"                                                       \
                         /* depth in r10 for now, its step in r9 */                                           \
                         "ldr %[t1], [%[s], %[o_z]+4]\n\t"                                                     \
                         "mov r9, %[t1]\n\t"                                                                  \
                         "muls %[t1], %[x0]\n\t"                                                              \
                         "ldr r7, [%[s], %[o_z]+8]\n\t"                                                     \
                         "muls r7, %[row]\n\t"                                                             \
                         "adds %[t1], %[t1], r7\n\t"                                                       \
                         "ldr r7, [%[s], %[o_z]]\n\t"                                                      \
                         "adds %[t1], %[t1], r7\n\t"                                                       \
                         "mov r10, %[t1]\n\t"                                                                 \
                         /* red + 2^15 in x0, then depth in row, red's step in r10, the table in s */         \
                         "ldr %[t1], [%[s], %[o_r]+4]\n\t"                                                     \
                         "ldr r7, [%[s], %[o_r]+8]\n\t"                                                     \
                         "muls r7, %[row]\n\t"                                                             \
                         "mov %[row], r10\n\t"                                                                \
                         "mov r10, %[t1]\n\t"                                                                 \
                         "muls %[t1], %[x0]\n\t"                                                              \
                         "adds %[t1], %[t1], r7\n\t"                                                       \
                         "ldr r7, [%[s], %[o_r5]]\n\t"                                                     \
                         "adds %[x0], %[t1], r7\n\t"                                                       \
                         "ldr %[s], 9f\n\t"                                                                   \
                         "cmp %[p], lr\n\t"                                                                   \
                         "bhs 4f\n"                                                                            \
                         "1:\n\t"                                                                             \
                         "lsrs %[t1], %[row], #16\n\t"                                                        \
                         "subs %[t1], %[row], %[t1]\n\t"                                                      \
                         "lsrs %[t1], %[t1], #14\n\t"            /* depth16_of(z) */                         \
                         "ldrh r7, [%[p], %[td]]\n\t"                                                      \
                         "cmp %[t1], r7\n\t"                                                               \
                         BR " 2f\n\t"                                                                         \
                         "strh %[t1], [%[p], %[td]]\n\t"                                                      \
                         "lsrs %[t1], %[x0], #16\n\t"                                                         \
                         "ldrb %[t1], [%[s], %[t1]]\n\t"                                                      \
                         "lsls %[t1], %[t1], #11\n\t"                                                         \
                         "lsrs r7, %[x1], #16\n\t"                                                         \
                         "ldrb r7, [%[s], r7]\n\t"                                                      \
                         "lsls r7, r7, #5\n\t"                                                          \
                         "orrs %[t1], r7\n\t"                                                              \
                         "mov r7, r8\n\t"                                                                  \
                         "lsrs r7, r7, #16\n\t"                                                         \
                         "ldrb r7, [%[s], r7]\n\t"                                                      \
                         "orrs %[t1], r7\n\t"                                                              \
                         "strh %[t1], [%[p]]\n"                                                                \
                         "2:\n\t"                                                                             \
                         "add %[row], r9\n\t"                                                                 \
                         "add %[x0], r10\n\t"                                                                 \
                         "add %[x1], r11\n\t"                                                                 \
                         "add r8, r12\n\t"                                                                    \
                         "adds %[p], #2\n\t"                                                                  \
                         "cmp %[p], lr\n\t"                                                                   \
                         "blo 1b\n\t"                                                                         \
                         "b 4f\n\t"                                                                           \
                         ".p2align 2\n"                                                                        \
                         "9:\n\t"                                                                             \
                         ".word %c[q]\n"                                                                       \
                         "4:\n\t"                                                                             \
                         "pop {r7}\n\t"                                                                         \
                         ".syntax divided"                                                                     \
                         : [s] "+l"(s_), [row] "+l"(row_), [x0] "+l"(x0_), [x1] "+l"(x1_), [p] "=&l"(p_),         \
                           [td] "=&l"(td_), [t1] "=&l"(t1_)                                                      \
                         : [o_t] "i"(offsetof(span_ctx, t)), [o_ir] "i"(offsetof(span_ctx, i_ref)),               \
                           [o_rr] "i"(offsetof(span_ctx, r_ref)), [o_z] "i"(offsetof(span_ctx, z)),               \
                           [o_r] "i"(offsetof(span_ctx, u.a.c[0])), [o_g] "i"(offsetof(span_ctx, u.a.c[1])),              \
                           [o_b] "i"(offsetof(span_ctx, u.a.c[2])), [o_c] "i"(offsetof(lux__target, color)),          \
                           [o_r5] "i"(offsetof(span_ctx, u.a.c565[0])), [o_g5] "i"(offsetof(span_ctx, u.a.c565[1])),      \
                           [o_b5] "i"(offsetof(span_ctx, u.a.c565[2])),                                              \
                           [o_cs] "i"(offsetof(lux__target, color_stride)), [o_d] "i"(offsetof(lux__target, depth)), \
                           [o_ds] "i"(offsetof(lux__target, depth_stride)), [o_y0] "i"(offsetof(lux__target, buf_y0)), \
                           [q] "i"(lux__quant56)                                                                \
                         : "r8", "r9", "r10", "r11", "r12", "lr", "cc", "memory");                                \
        (void)p_; (void)td_; (void)t1_;                                                                       \
    } while (0)
/* (a plane is ref, gx, gy at +0, +4, +8, as the loads above take them) */
typedef char span565_plane_layout[offsetof(plane, gx) == 4 && offsetof(plane, gy) == 8 ? 1 : -1];
static void fast_rgb565_small_less(const span_ctx *s, int row, int x0, int x1) { SPAN565_ASM_BODY("bhs"); }
static void fast_rgb565_small_lequal(const span_ctx *s, int row, int x0, int x1) { SPAN565_ASM_BODY("bhi"); }
#undef SPAN565_ASM_BODY
#else
SPAN565(fast_rgb565_small_less, 0, 0)
SPAN565(fast_rgb565_small_lequal, 0, 1)
#endif
SPAN565(fast_rgb565_small_clamp_less, 1, 0)
SPAN565(fast_rgb565_small_clamp_lequal, 1, 1)
#undef SPAN565
#else
#define SPAN565_SMALL 0
#endif

#define LUX__HAS_FORMAT(f) ((LUX_FORMATS >> (f)) & 1u)

/* The fast loops as functions of their own, one chosen per triangle (span_choose): a span then
 * costs one indirect call instead of a chain of tests on the format, the depth size, the
 * perspective and the range (Mesa's lesson: choose paths when state changes, not per span). */
#define FAST_SPAN(name, clamp, F, d16, persp) \
    static void name(const span_ctx *s, int row, int x0, int x1) { span_fast(s, row, x0, x1, clamp, F, d16, persp); }
/* perspective colours need no clamp (persp_level), so only depth is clamped there */
#define FAST_SPANS(tag, F)                                                                   \
    FAST_SPAN(fast_##tag##_persp32, 1, F, 0, 1) FAST_SPAN(fast_##tag##_persp16, 1, F, 1, 1) \
    FAST_SPAN(fast_##tag##_exact32, 0, F, 0, 0) FAST_SPAN(fast_##tag##_exact16, 0, F, 1, 0) \
    FAST_SPAN(fast_##tag##_clamp32, 1, F, 0, 0) FAST_SPAN(fast_##tag##_clamp16, 1, F, 1, 0)
FAST_SPANS(rgba, LUX_RGBA8888)
FAST_SPANS(rgb565, LUX_RGB565)
FAST_SPANS(rgb565be, LUX_RGB565BE)
#undef FAST_SPANS
#undef FAST_SPAN

static void span_none(const span_ctx *s, int row, int x0, int x1) { (void)s; (void)row; (void)x0; (void)x1; }

/* One copy of the span loop per pixel format compiled in (LUX_FORMATS: the conditions are constant,
 * so the compiler drops the others), so the format's packing is inlined, not switched. */
static void span(const span_ctx *s, int row, int x0, int x1)
{
    switch (s->format) {
    case LUX_RGB888: if (LUX__HAS_FORMAT(LUX_RGB888)) span_fmt(s, row, x0, x1, LUX_RGB888); break;
    case LUX_RGB565: if (LUX__HAS_FORMAT(LUX_RGB565)) span_fmt(s, row, x0, x1, LUX_RGB565); break;
    case LUX_RGB565BE: if (LUX__HAS_FORMAT(LUX_RGB565BE)) span_fmt(s, row, x0, x1, LUX_RGB565BE); break;
    case LUX_RGB332: if (LUX__HAS_FORMAT(LUX_RGB332)) span_fmt(s, row, x0, x1, LUX_RGB332); break;
    case LUX_GRAY8: if (LUX__HAS_FORMAT(LUX_GRAY8)) span_fmt(s, row, x0, x1, LUX_GRAY8); break;
    case LUX_MONO1: if (LUX__HAS_FORMAT(LUX_MONO1)) span_fmt(s, row, x0, x1, LUX_MONO1); break;
    default: if (LUX__HAS_FORMAT(LUX_RGBA8888)) span_fmt(s, row, x0, x1, LUX_RGBA8888); break;
    }
}

typedef void (*span_fn)(const span_ctx *s, int row, int x0, int x1);

/* The span function of a triangle: a fast loop, or the general one. A format that is not compiled
 * in draws nothing, as in span. */
LUX__INLINE_FAST span_fn span_choose(const span_ctx *s)
{
    if (!s->fast) return span;
    int d16 = s->t->depth_format == LUX_DEPTH16;
#if SPAN565_SMALL
    if (LUX__HAS_FORMAT(LUX_RGB565) && s->format == LUX_RGB565 && !s->perspective && d16 && s->test &&
        s->t->depth && !(((uintptr_t)s->t->color | (uintptr_t)s->t->color_stride) & 1u))
        return s->in_range ? (s->func == 3 ? fast_rgb565_small_lequal : fast_rgb565_small_less)
                           : (s->func == 3 ? fast_rgb565_small_clamp_lequal : fast_rgb565_small_clamp_less);
#endif
#define PICK(tag)                                                                            \
    return s->perspective ? (d16 ? fast_##tag##_persp16 : fast_##tag##_persp32)              \
           : s->in_range  ? (d16 ? fast_##tag##_exact16 : fast_##tag##_exact32)              \
                          : (d16 ? fast_##tag##_clamp16 : fast_##tag##_clamp32)
    switch (s->format) {
    case LUX_RGB565: if (LUX__HAS_FORMAT(LUX_RGB565)) PICK(rgb565); break;
    case LUX_RGB565BE: if (LUX__HAS_FORMAT(LUX_RGB565BE)) PICK(rgb565be); break;
    default: if (LUX__HAS_FORMAT(LUX_RGBA8888)) PICK(rgba); break;
    }
#undef PICK
    return span_none;
}

/* Whether an edge function E = rowk at a box's corner, stepped by ea SUB a pixel and eb SUB a row
 * (edge_coeffs), stays within 32 bits over a box of up to 32 x 32 pixels: with |E| < 2^29 at the
 * corner and steps below 2^24, every value stays below 2^29 + 2 x 2^24 x 32 < 2^31. Checked
 * without a product (a 64-bit multiply is a library call on a Cortex-M0). */
LUX__ALWAYS_INLINE int edge_fits32(int64_t rowk, int32_t ea, int32_t eb)
{
    const uint64_t big = (uint64_t)1 << 29;
    return (uint64_t)rowk + big < 2 * big && (uint32_t)(ea + 0xffff) < 0x1ffffu && (uint32_t)(eb + 0xffff) < 0x1ffffu;
}

/* The three edge functions of t at the centre of pixel (x0, y0) (rowk) and their steps a pixel (a)
 * and a row (b), in sub-pixel units: 1 when every one stays within 32 bits over a box of up to
 * 32 x 32 pixels (edge_fits32). */
LUX__INLINE_FAST int box_edges(const lux__rtri *t, int x0, int y0, int64_t rowk[3], int64_t a[3], int64_t b[3])
{
    int fits = 1;
    for (int k = 0; k < 3; k++) {
        int32_t ea, eb;
        edge_coeffs(&t->v[k], &t->v[k == 2 ? 0 : k + 1], x0, y0, &ea, &eb, &rowk[k]);
        a[k] = times_sub(ea);
        b[k] = times_sub(eb);
        fits &= edge_fits32(rowk[k], ea, eb);
    }
    return fits;
}

#if !NATIVE64
/* box_edges in 32-bit words for the common small box: with every vertex within 2^13 sub-pixels of
 * the box's first pixel centre (d = centre - vertex), each edge's a = yi - yj, b = xj - xi and
 * offsets are under 2^14 (edge_coeffs' short path) and E = a dxi + b dyi under 2^28 (edge_fits32's
 * bound): the same integers, one range test a triangle, no 64-bit values to carry (a Cortex-M0
 * spent some 340 instructions a bunny triangle on box_edges and edge_fits32); 0 when the box needs
 * the general path */
LUX__ALWAYS_INLINE int32_t edge32(int32_t ea, int32_t eb, int32_t ox, int32_t oy, int32_t *a, int32_t *b)
{
    *a = ea * LUX__SUB;
    *b = eb * LUX__SUB;
    return ea * ox + eb * oy - top_left_bias(ea, eb);
}
LUX__ALWAYS_INLINE int box_edges32_of(const lux__rvert *p0, const lux__rvert *p1, const lux__rvert *p2, int x0, int y0,
                                      int32_t rowk[3], int32_t a[3], int32_t b[3])
{
    const int32_t cx = x0 * LUX__SUB + HALF, cy = y0 * LUX__SUB + HALF;
    const int32_t dx0 = cx - p0->x, dy0 = cy - p0->y, dx1 = cx - p1->x, dy1 = cy - p1->y;
    const int32_t dx2 = cx - p2->x, dy2 = cy - p2->y;
    const uint32_t h = 0x2000u;
    if ((((uint32_t)dx0 + h) | ((uint32_t)dy0 + h) | ((uint32_t)dx1 + h) | ((uint32_t)dy1 + h) | ((uint32_t)dx2 + h) |
         ((uint32_t)dy2 + h)) >= 2 * h)
        return 0;
    /* edge k from vertex k to the next: a = yk - yj = dyj - dyk, b = xj - xk = dxk - dxj */
    rowk[0] = edge32(dy1 - dy0, dx0 - dx1, dx0, dy0, &a[0], &b[0]);
    rowk[1] = edge32(dy2 - dy1, dx1 - dx2, dx1, dy1, &a[1], &b[1]);
    rowk[2] = edge32(dy0 - dy2, dx2 - dx0, dx2, dy2, &a[2], &b[2]);
    return 1;
}
/* (t's vertices in their order) */
LUX__ALWAYS_INLINE int box_edges32(const lux__rtri *t, int x0, int y0, int32_t rowk[3], int32_t a[3], int32_t b[3])
{
    return box_edges32_of(&t->v[0], &t->v[1], &t->v[2], x0, y0, rowk, a, b);
}
#endif

/* Narrow triangles (most of a dense mesh): the edge functions tested at every pixel of the bounding
 * box cost less than the divisions of the row stepper, and give the same coverage (the same
 * inequalities on the same integers). A row's covered pixels are contiguous (convexity). Where
 * the row stepper's 64-bit arithmetic is native it wins from 5 pixels (S1 at 640x480: 5% faster
 * than from 9); a 32-bit core pays double for it, and its scan stops at the end of the covered
 * run (Cortex-M0+ bunny: 24.09 M instructions with 16, 24.51 M with 8, 25.64 M with 4; every
 * bunny triangle is narrower than 16 pixels at 320x240). The coverage is the same either way, so
 * this changes no byte. */
#if NATIVE64
#define SMALL_WIDTH 4
#else
#define SMALL_WIDTH 16
#endif

#if !NATIVE64
/* The small box's rows by the kinds of its edges, on a 32-bit core (box_edges32's words): along a
 * row a left edge's function (a > 0) only grows and the others' never do, so the first covered
 * pixel is where the left edges have all turned non-negative (the others tested there once, at
 * their value by one product: negative means the row is empty) and the run ends where one of the
 * others turns negative. Each loop steps only the edges that can end it: the same pixels as
 * small_rows' scan of all three (the same inequalities on the same integers), in fewer
 * instructions. two_left: edges l0 and l1 are left edges and r0 the other; else l0 is the one left
 * edge and r0, r1 the others (a triangle of positive area has one or two of each). */
LUX__ALWAYS_INLINE void rows_by_kind(const span_ctx *s, int x0, int x1, int y0, int y1, const int32_t k[3],
                                     const int32_t a[3], const int32_t b[3], int l0, int l1, int r0, int r1,
                                     const int two_left)
{
    int32_t kl0 = k[l0], kl1 = k[l1], kr0 = k[r0], kr1 = k[r1];
    const int32_t al0 = a[l0], al1 = a[l1], ar0 = a[r0], ar1 = a[r1];
    const int32_t bl0 = b[l0], bl1 = b[l1], br0 = b[r0], br1 = b[r1];
    for (int row = y0; row < y1; row++, kl0 += bl0, kl1 += bl1, kr0 += br0, kr1 += br1) {
        int x = x0;
        int32_t e0 = kl0, e1 = kl1;
        if (two_left) {
            while ((e0 | e1) < 0) {
                if (++x == x1) goto next_row;
                e0 += al0; e1 += al1;
            }
        } else {
            while (e0 < 0) {
                if (++x == x1) goto next_row;
                e0 += al0;
            }
        }
        {
            const int32_t n = x - x0;
            int32_t f0 = kr0 + ar0 * n, f1 = two_left ? 0 : kr1 + ar1 * n;
            if ((f0 | f1) < 0) continue;
            const int lo = x;
            if (two_left) {
                do { x++; f0 += ar0; } while (x < x1 && f0 >= 0);
            } else {
                do { x++; f0 += ar0; f1 += ar1; } while (x < x1 && (f0 | f1) >= 0);
            }
            s->draw(s, row, lo, x);
        }
    next_row:;
    }
}
#endif
#if ARMV6M_ASM
/* A small box's rows and their RGB565 pixels with 16-bit depth, unclamped (the case of
 * fast_rgb565_small_less/lequal), in one Armv6-M loop: no span call and its set-up (some 80
 * instructions a span of ~3 pixels: the pushes, the rows' products, four plane_at). Each row
 * scans from the box's side where two edges enter (two left edges: from x0 rightwards; two right
 * edges: from x1 - 1 leftwards, the steps negated) until both are >= 0, one edge at a time (each
 * only grows in that direction), then finds the run's other end by the third edge alone, which
 * only falls (its value at the entry by one product): the first and last pixels where all three
 * are >= 0, as SMALL_SCAN finds them (the same inequalities on the same integers). The run's end
 * needs no bound: the pixel just outside the box on either side is outside the triangle, and
 * there the two entering edges are still >= 0, so the third is < 0 (hence a box that is the
 * triangle's own at both sides, not cut to the target or the viewport). The pixels are span565_small's, the same arithmetic modulo 2^32
 * (embedded/fw_spans.c and fw_scene.c check the bytes under QEMU). The rows' values are kept in
 * the structure, each stepped a row (LDM, three adds, STM); a run's first pixel takes its values
 * from them by one product each. Field offsets are the assembly's (the layout check below). */
/* (each block of three values and its three steps: one row's step) */
#define TRI565_STEP3                                                                                     \
    "ldmia r7!, {r0, r1, r2, r3, r4, r5}\n\t"                                                            \
    "adds r0, r0, r3\n\t"                                                                                \
    "adds r1, r1, r4\n\t"                                                                                \
    "adds r2, r2, r5\n\t"                                                                                \
    "subs r7, #24\n\t"                                                                                   \
    "stmia r7!, {r0, r1, r2}\n\t"
/* BR skips the pixel: bhs for LESS, bhi for LEQUAL (as SPAN565_ASM_BODY) */
#define TRI565_ASM(BR)                                                                                   \
    __asm__ volatile(".syntax unified\n\t"                                                               \
                     "push {r4, r5, r6, r7, lr}\n\t"                                                     \
                     "mov r4, r8\n\t"                                                                    \
                     "mov r5, r9\n\t"                                                                    \
                     "mov r6, r10\n\t"                                                                   \
                     "mov r7, r11\n\t"                                                                   \
                     "push {r4, r5, r6, r7}\n\t"                                                         \
                     "sub sp, #8\n\t"                                                                    \
                     "str r0, [sp, #0]\n\t"          /* T */                                             \
                     "ldr r1, [r0, #104]\n\t"                                                            \
                     "str r1, [sp, #4]\n\t"          /* rows left */                                     \
                     "adds r0, #88\n\t"                                                                  \
                     "ldmia r0!, {r1, r2, r3, r4}\n\t"                                                   \
                     "mov r9, r1\n\t"                /* the pixel steps in the high registers */         \
                     "mov r10, r2\n\t"                                                                   \
                     "mov r11, r3\n\t"                                                                   \
                     "mov r12, r4\n"                                                                     \
                     "10:\n\t"                       /* a row */                                         \
                     "ldr r7, [sp, #0]\n\t"                                                              \
                     "ldmia r7!, {r0, r2, r4}\n\t"   /* the entering edges, the third */                 \
                     "adds r7, #12\n\t"                                                                  \
                     "ldmia r7!, {r1, r3, r5, r6}\n\t" /* their steps, the width */                      \
                     "mov r8, r6\n\t"                                                                    \
                     "cmp r0, #0\n\t"                /* r6 counts the pixels left */                     \
                     "bpl 12f\n"                                                                         \
                     "11:\n\t"                       /* until the first entering edge is >= 0 */         \
                     "subs r6, #1\n\t"                                                                   \
                     "beq 18f\n\t"                   /* none: the next row */                            \
                     "adds r2, r2, r3\n\t"                                                               \
                     "adds r0, r0, r1\n\t"                                                               \
                     "bmi 11b\n"                                                                         \
                     "12:\n\t"                                                                           \
                     "cmp r2, #0\n\t"                                                                    \
                     "bpl 14f\n"                                                                         \
                     "13:\n\t"                       /* until the second is */                           \
                     "subs r6, #1\n\t"                                                                   \
                     "beq 18f\n\t"                                                                       \
                     "adds r2, r2, r3\n\t"                                                               \
                     "bmi 13b\n"                                                                         \
                     "14:\n\t"                                                                           \
                     "mov r0, r8\n\t"                                                                    \
                     "subs r0, r0, r6\n\t"           /* the entry, pixels from the start */              \
                     "movs r7, r5\n\t"                                                                   \
                     "muls r7, r0\n\t"                                                                   \
                     "adds r4, r4, r7\n\t"           /* the third edge there */                          \
                     "bmi 18f\n\t"                                                                       \
                     "movs r6, r0\n"                                                                     \
                     "15:\n\t"                       /* until it is < 0: the exit */                     \
                     "adds r6, #1\n\t"                                                                   \
                     "adds r4, r4, r5\n\t"                                                               \
                     "bpl 15b\n\t"                                                                       \
                     "ldr r7, [sp, #0]\n\t"                                                              \
                     "ldr r1, [r7, #108]\n\t"                                                            \
                     "cmp r1, #0\n\t"                                                                    \
                     "beq 16f\n\t"                                                                       \
                     "mov r1, r8\n\t"                /* backward: lo = w - exit, hi = w - entry */       \
                     "subs r2, r1, r0\n\t"                                                               \
                     "subs r0, r1, r6\n\t"                                                               \
                     "movs r6, r2\n"                                                                     \
                     "16:\n\t"                       /* the span lo (r0) .. hi (r6) */                   \
                     "movs r5, r0\n\t"                                                                   \
                     "subs r6, r6, r5\n\t"                                                               \
                     "lsls r6, r6, #1\n\t"           /* its bytes */                                     \
                     "adds r7, #40\n\t"                                                                  \
                     "ldmia r7!, {r0, r1, r2}\n\t"   /* depth, red, green at x0 */                       \
                     "mov r3, r9\n\t"                                                                    \
                     "muls r3, r5\n\t"                                                                   \
                     "adds r0, r0, r3\n\t"                                                               \
                     "mov r3, r10\n\t"                                                                   \
                     "muls r3, r5\n\t"                                                                   \
                     "adds r1, r1, r3\n\t"                                                               \
                     "mov r3, r11\n\t"                                                                   \
                     "muls r3, r5\n\t"                                                                   \
                     "adds r2, r2, r3\n\t"                                                               \
                     "mov r3, r12\n\t"                                                                   \
                     "muls r3, r5\n\t"                                                                   \
                     "mov r8, r3\n\t"                                                                    \
                     "adds r7, #12\n\t"                                                                  \
                     "ldm r7, {r3, r4, r7}\n\t"      /* blue at x0, the colour row, depth - colour */    \
                     "add r3, r8\n\t"                                                                    \
                     "mov r8, r3\n\t"                /* blue */                                          \
                     "lsls r5, r5, #1\n\t"                                                               \
                     "adds r4, r4, r5\n\t"           /* p: pixel lo */                                   \
                     "adds r6, r4, r6\n\t"                                                               \
                     "mov lr, r6\n\t"                /* the end */                                       \
                     "movs r5, r7\n\t"               /* depth - colour */                                \
                     "ldr r3, 19f\n"                 /* the table */                                     \
                     "15:\n\t"                                                                           \
                     "lsrs r6, r0, #16\n\t"                                                              \
                     "subs r6, r0, r6\n\t"                                                               \
                     "lsrs r6, r6, #14\n\t"          /* depth16_of(z) */                                 \
                     "ldrh r7, [r4, r5]\n\t"                                                             \
                     "cmp r6, r7\n\t"                                                                    \
                     BR " 16f\n\t"                                                                       \
                     "strh r6, [r4, r5]\n\t"                                                             \
                     "lsrs r6, r1, #16\n\t"                                                              \
                     "ldrb r6, [r3, r6]\n\t"                                                             \
                     "lsls r6, r6, #11\n\t"                                                              \
                     "lsrs r7, r2, #16\n\t"                                                              \
                     "ldrb r7, [r3, r7]\n\t"                                                             \
                     "lsls r7, r7, #5\n\t"                                                               \
                     "orrs r6, r7\n\t"                                                                   \
                     "mov r7, r8\n\t"                                                                    \
                     "lsrs r7, r7, #16\n\t"                                                              \
                     "ldrb r7, [r3, r7]\n\t"                                                             \
                     "orrs r6, r7\n\t"                                                                   \
                     "strh r6, [r4]\n"                                                                   \
                     "16:\n\t"                                                                           \
                     "add r0, r9\n\t"                                                                    \
                     "add r1, r10\n\t"                                                                   \
                     "add r2, r11\n\t"                                                                   \
                     "add r8, r12\n\t"                                                                   \
                     "adds r4, #2\n\t"                                                                   \
                     "cmp r4, lr\n\t"                                                                    \
                     "blo 15b\n"                                                                         \
                     "18:\n\t"                       /* the next row: every row value stepped */         \
                     "ldr r7, [sp, #0]\n\t"                                                              \
                     TRI565_STEP3                                                                        \
                     "adds r7, #28\n\t"                                                                  \
                     TRI565_STEP3                                                                        \
                     "adds r7, #12\n\t"                                                                  \
                     TRI565_STEP3                                                                        \
                     "ldr r0, [sp, #4]\n\t"                                                              \
                     "subs r0, #1\n\t"                                                                   \
                     "str r0, [sp, #4]\n\t"                                                              \
                     "beq 17f\n\t"                                                                       \
                     "b 10b\n"                       /* (beyond a conditional branch's reach) */         \
                     "17:\n\t"                                                                           \
                     "add sp, #8\n\t"                                                                    \
                     "pop {r4, r5, r6, r7}\n\t"                                                          \
                     "mov r8, r4\n\t"                                                                    \
                     "mov r9, r5\n\t"                                                                    \
                     "mov r10, r6\n\t"                                                                   \
                     "mov r11, r7\n\t"                                                                   \
                     "pop {r4, r5, r6, r7, pc}\n\t"                                                      \
                     ".p2align 2\n"                                                                      \
                     "19:\n\t"                                                                           \
                     ".word lux__quant56\n\t"                                                            \
                     ".syntax divided")
LUX__ASM_FUNCTION static void tri565_less(tri565 *t LUX__ASM_ARG) { TRI565_ASM("bhs"); }
LUX__ASM_FUNCTION static void tri565_lequal(tri565 *t LUX__ASM_ARG) { TRI565_ASM("bhi"); }
#undef TRI565_ASM
#undef TRI565_STEP3

/* tri565's start values for a small box that is the triangle's own at both sides; 0 when its
 * edges do not fit 32-bit words (box_edges32's test; the caller draws it). The vertices are
 * rotated (which keeps each edge and its direction) so that edges 0 and 1 are of one kind and edge
 * 2 the other: the entering pair and the third (box_edges32's edges of the rotated vertices). A band
 * that begins where the set-up's last rows ended (s->tr_row: a triangle carried from the band
 * before, frame.c) continues from them: the edges and values at its first row are those, and its
 * edge functions still fit, since every vertex lies within 2^13 sub-pixels of the first band's
 * corner horizontally and vertically and so every pixel centre of the box and the one beside it
 * within 2^14: |E| < 2^14 2^14 2 = 2^29. */
static int small_tri565(span_ctx *s, const lux__rtri *t, int x0, int x1, int y0, int y1)
{
    tri565 *tr = &s->tr;
    if (s->tr_row != y0) {
        const lux__rvert *v = t->v, *p0 = v, *p1 = v + 1, *p2 = v + 2;
        const int l0 = v[0].y > v[1].y, l1 = v[1].y > v[2].y, l2 = v[2].y > v[0].y; /* left edges (a > 0) */
        if (l0 != l1) {
            if (l1 == l2) { p0 = v + 1; p1 = v + 2; p2 = v; }
            else { p0 = v + 2; p1 = v; p2 = v + 1; }
        }
        int32_t k[3], a[3], b[3];
        if (!box_edges32_of(p0, p1, p2, x0, y0, k, a, b)) return 0;
        tr->e[0] = k[0]; tr->e[1] = k[1]; tr->e[2] = k[2];
        tr->eb[0] = b[0]; tr->eb[1] = b[1]; tr->eb[2] = b[2];
        const int32_t w = x1 - x0;
        if (a[0] > 0) { /* two left edges: forward from x0, the right one exits */
            tr->ea[0] = a[0]; tr->ea[1] = a[1]; tr->ea[2] = a[2];
            tr->backward = 0;
        } else { /* two right edges: backward from x1 - 1, the left one exits */
            const int32_t n = w - 1;
            tr->e[0] += a[0] * n; tr->e[1] += a[1] * n; tr->e[2] += a[2] * n;
            tr->ea[0] = -a[0]; tr->ea[1] = -a[1]; tr->ea[2] = -a[2];
            tr->backward = 1;
        }
        tr->width = w;
        const int32_t di = x0 - s->i_ref, dr = y0 - s->r_ref;
        tr->v0[0] = plane_at(&s->z, di, dr);
        tr->v0[1] = PLANE_FROM(s->u.a.c565[0], &s->u.a.c[0], di, dr); /* (the biased references) */
        tr->v0[2] = PLANE_FROM(s->u.a.c565[1], &s->u.a.c[1], di, dr);
        tr->v1[0] = PLANE_FROM(s->u.a.c565[2], &s->u.a.c[2], di, dr);
        tr->v0y[0] = s->z.gy;
        tr->v0y[1] = s->u.a.c[0].gy;
        tr->v0y[2] = s->u.a.c[1].gy;
        tr->v1y[0] = s->u.a.c[2].gy;
        tr->gx[0] = s->z.gx;
        tr->gx[1] = s->u.a.c[0].gx;
        tr->gx[2] = s->u.a.c[1].gx;
        tr->gx[3] = s->u.a.c[2].gx;
    }
    const lux__target *tg = s->t;
    const uintptr_t crow = (uintptr_t)(tg->color + (size_t)(y0 - tg->buf_y0) * (size_t)tg->color_stride + 2 * (size_t)x0);
    const uintptr_t drow = (uintptr_t)(tg->depth + (size_t)(y0 - tg->buf_y0) * (size_t)tg->depth_stride + 2 * (size_t)x0);
    tr->v1[1] = (uint32_t)crow;
    tr->v1[2] = (uint32_t)(drow - crow);
    tr->v1y[1] = (uint32_t)tg->color_stride;
    tr->v1y[2] = (uint32_t)tg->depth_stride - (uint32_t)tg->color_stride;
    tr->rows = y1 - y0;
    if (s->draw == fast_rgb565_small_less) tri565_less(tr);
    else tri565_lequal(tr);
    s->tr_row = y1; /* (the rows' values are stepped to y1 now) */
    return 1;
}
#endif

LUX__INLINE_FAST void small_rows(const span_ctx *s, const lux__rtri *t, int x0, int x1, int y0, int y1)
{
    /* per-pixel shading walks its (rare) triangles this way whatever their width; its varyings
     * are in the record after t */
    lux__varyings vy;
    phong_colors pc;
    int phong = (t->flags & LUX__R_PHONG) != 0, back = (t->flags & LUX__R_BACK) != 0;
    if (phong) {
        memcpy(&vy, &t[1], sizeof vy);
        for (int k = 0; k < 4; k++) {
            pc.c0[k] = (int64_t)t->v[0].c[k] << 8;
            pc.dc1[k] = ((int64_t)t->v[1].c[k] << 8) - pc.c0[k];
            pc.dc2[k] = ((int64_t)t->v[2].c[k] << 8) - pc.c0[k];
        }
    }
#if NATIVE64
    /* the first and last covered pixels of a row by selects, not branches (where a span starts
     * and ends is what a branch predictor cannot guess) */
#define SMALL_SCAN                                                                        \
    int lo = x1, hi = x0;                                                                 \
    for (int x = x0; x < x1; x++, e0 += a0, e1 += a1, e2 += a2) {                         \
        int in = (e0 | e1 | e2) >= 0;                                                     \
        lo = in && x < lo ? x : lo;                                                       \
        hi = in ? x + 1 : hi;                                                             \
    }
#else
    /* a small core has little branch prediction to lose: the covered pixels of a row are
     * contiguous (each edge function is monotonic along the row), so skip to the first covered
     * one and stop after the last, instead of visiting the whole box row */
#define SMALL_SCAN                                                                        \
    int x = x0;                                                                           \
    for (; x < x1 && (e0 | e1 | e2) < 0; x++) { e0 += a0; e1 += a1; e2 += a2; }          \
    int lo = x;                                                                           \
    for (; x < x1 && (e0 | e1 | e2) >= 0; x++) { e0 += a0; e1 += a1; e2 += a2; }         \
    int hi = x;
#endif
#define SMALL_ROWS(T, rowk, a, bstep)                                                     \
    do {                                                                                  \
        T k0 = (T)rowk[0], k1 = (T)rowk[1], k2 = (T)rowk[2];                              \
        const T a0 = (T)a[0], a1 = (T)a[1], a2 = (T)a[2];                                 \
        const T b0 = (T)bstep[0], b1 = (T)bstep[1], b2 = (T)bstep[2];                     \
        for (int row = y0; row < y1; row++, k0 += b0, k1 += b1, k2 += b2) {               \
            T e0 = k0, e1 = k1, e2 = k2;                                                  \
            SMALL_SCAN                                                                    \
            if (lo < hi) {                                                                \
                if (phong) span_phong(s, &pc, &vy, back, row, lo, hi);                  \
                else s->draw(s, row, lo, hi);                                             \
            }                                                                             \
        }                                                                                 \
    } while (0)
#if !NATIVE64
#if ARMV6M_ASM
    /* (the span loop's case, in a box that is the triangle's own at both sides: neither cut by the
     * target or the viewport nor clamped to 0 .. LUX_MAX_SIZE) */
    if (!phong && (s->draw == fast_rgb565_small_less || s->draw == fast_rgb565_small_lequal) &&
        !(t->flags & LUX__R_CUT) && x0 == t->bbox[0] && x0 > 0 && x1 == t->bbox[2] && x1 < LUX_MAX_SIZE &&
        x1 - x0 <= 32 && y1 - y0 <= 32 && small_tri565((span_ctx *)(uintptr_t)s, t, x0, x1, y0, y1))
        return; /* (raster_draw's set-up is not const: small_rows only reads the rest of it) */
#endif
    int32_t k32[3], a32[3], b32[3];
    if (x1 - x0 <= 32 && y1 - y0 <= 32 && box_edges32(t, x0, y0, k32, a32, b32)) {
        if (!phong) {
            /* which edges grow along a row (a > 0: left edges) and which do not */
            int nl = (a32[0] > 0) + (a32[1] > 0) + (a32[2] > 0);
            int i = a32[0] > 0 ? 0 : a32[1] > 0 ? 1 : 2; /* a left edge */
            int j = i == 2 ? 0 : i + 1, m = j == 2 ? 0 : j + 1;
            if (nl == 1) rows_by_kind(s, x0, x1, y0, y1, k32, a32, b32, i, i, j, m, 0);
            else if (a32[j] > 0) rows_by_kind(s, x0, x1, y0, y1, k32, a32, b32, i, j, m, m, 1);
            else rows_by_kind(s, x0, x1, y0, y1, k32, a32, b32, i, m, j, j, 1);
            return;
        }
        SMALL_ROWS(int32_t, k32, a32, b32);
        return;
    }
#endif
    int64_t a[3], rowk[3], bstep[3];
    /* 32-bit arithmetic where every edge allows it (a box of up to 32 x 32 pixels): half the work
     * on a 32-bit core and fewer registers everywhere */
    int fits = x1 - x0 <= 32 && y1 - y0 <= 32;
    fits &= box_edges(t, x0, y0, rowk, a, bstep);
    if (fits) SMALL_ROWS(int32_t, rowk, a, bstep);
    else SMALL_ROWS(int64_t, rowk, a, bstep);
#undef SMALL_ROWS
#undef SMALL_SCAN
}

#if LUX__SPAN_SIMD_HOST
#define SIMD_TRI_WIDTH 16 /* two blocks of 8 lanes */
/* A triangle whose box is at most 16 pixels wide (and 32 rows tall, so that its edge functions
 * fit 32 bits, as in small_rows) through the vector unit whole (lux__tri_rgba_simd), where
 * span_choose picked an RGBA8888 loop with 32-bit depth or none: 0 when it cannot (the caller
 * draws it). The same bytes (test-simd); S1 on one thread 1500 -> 1900 frames/s (8 pixels: 1700;
 * 24 or 32: no better), S2 +11%. */
static int small_simd(const span_ctx *s, const lux__rtri *t, int x0, int x1, int y0, int y1)
{
    const lux__target *tg = s->t;
    int with_depth = tg->depth && s->test;
    if (!s->fast || s->format != LUX_RGBA8888 || x1 - x0 > SIMD_TRI_WIDTH || y1 - y0 > 32 ||
        (with_depth && tg->depth_format == LUX_DEPTH16))
        return 0;
    lux__tri_rgba r;
    int64_t rowk[3], a[3], b[3];
    if (!box_edges(t, x0, y0, rowk, a, b)) return 0;
    for (int k = 0; k < 3; k++) { r.e[k] = (int32_t)rowk[k]; r.ea[k] = (int32_t)a[k]; r.eb[k] = (int32_t)b[k]; }
    r.color = tg->color + (size_t)(y0 - tg->buf_y0) * (size_t)tg->color_stride;
    r.depth = with_depth ? (uint32_t *)(void *)(tg->depth + (size_t)(y0 - tg->buf_y0) * (size_t)tg->depth_stride) : NULL;
    r.color_stride = (size_t)tg->color_stride;
    r.depth_stride = (size_t)tg->depth_stride;
    r.rows = y1 - y0;
    r.x_limit = tg->x1;
    r.span.color = NULL; r.span.depth = NULL; r.span.x0 = x0; r.span.x1 = x1;
    /* span_choose's loops: perspective ones clamp depth, affine ones when not in range */
    span_planes(&r.span, s, x0 - s->i_ref, y0 - s->r_ref, s->perspective || !s->in_range, s->perspective);
    r.zy = s->z.gy;
    if (s->perspective) { r.qy = s->u.p.q.gy; r.p1y = s->u.p.p1.gy; r.p2y = s->u.p.p2.gy; }
    else for (int k = 0; k < 4; k++) r.cy[k] = s->u.a.c[k].gy;
    return lux__tri_rgba_simd(&r);
}
#endif

LUX__INLINE_FAST int raster_prepare(const lux__target *target, const lux__rtri *t, span_ctx *s)
{
    int64_t area2 = lux__area2(&t->v[0], &t->v[1], &t->v[2]);
    if (area2 <= 0) return 0;
    s->t = target;
    s->format = target->format;
    s->func = (t->flags >> LUX__R_FUNC_SHIFT) & 7u;
    s->test = (t->flags & LUX__R_DEPTH_TEST) != 0;
    s->write = (t->flags & LUX__R_DEPTH_WRITE) != 0;
    s->dither = (t->flags & LUX__R_DITHER) != 0;
    basis b;
    basis_setup(&b, t, area2);
    s->i_ref = b.i_ref;
    s->r_ref = b.r_ref;
#define PLANE_WIDE(p, a0, a1, a2) \
    (b.small ? plane_setup_small(p, &b, (int32_t)(a0), (int32_t)(a1), (int32_t)(a2))  \
             : plane_setup_exact(p, t, &b, area2, (int32_t)(a0), (int32_t)(a1), (int32_t)(a2)))
    PLANE_WIDE(&s->z, t->v[0].z, t->v[1].z, t->v[2].z);

    /* the pipeline decided per triangle whether perspective correction changes anything */
    s->perspective = !(t->flags & LUX__R_AFFINE) || (t->flags & LUX__R_PHONG);
    s->fast = (s->format == LUX_RGBA8888 || s->format == LUX_RGB565 || s->format == LUX_RGB565BE) &&
             !(t->flags & LUX__R_PHONG) && !s->dither && (!s->test || !target->depth || (s->write && (s->func == 1 || s->func == 3)));
    /* whether the affine loops may skip the clamp (span_choose): the pipeline checked the
     * vertices' depths (set_weights, LUX__R_IN_RANGE), and the colours' overshoot stays under half
     * a level with a small basis or a box under 1024 pixels a side (raster.h) */
    s->in_range = (t->flags & LUX__R_IN_RANGE) && (b.small || (t->bbox[2] - t->bbox[0] <= 1024 &&
                                                               t->bbox[3] - t->bbox[1] <= 1024 && basis_within(&b, BASIS_LIMIT)));
    if (s->perspective) {
        PLANE_WIDE(&s->u.p.q, t->v[0].q, t->v[1].q, t->v[2].q);
        PLANE_WIDE(&s->u.p.p1, 0, t->v[1].q, 0);
        PLANE_WIDE(&s->u.p.p2, 0, 0, t->v[2].q);
        for (int k = 0; k < 4; k++) {
            s->u.p.pbase[k] = ((int32_t)t->v[0].c[k] << 14) + (1 << 21);
            s->u.p.pd1[k] = (int32_t)t->v[1].c[k] - (int32_t)t->v[0].c[k];
            s->u.p.pd2[k] = (int32_t)t->v[2].c[k] - (int32_t)t->v[0].c[k];
        }
        /* (the colour planes s->c are not read by the perspective loops) */
    } else {
        for (int k = 0; k < 4; k++)
            plane_color(&s->u.a.c[k], &b, t->v[0].c[k], t->v[1].c[k], t->v[2].c[k]);
#if ARMV6M_ASM
        s->u.a.c565[0] = s->u.a.c[0].ref + 0x8000u;
        s->u.a.c565[1] = s->u.a.c[1].ref + 0x8000u + (256u << 16);
        s->u.a.c565[2] = s->u.a.c[2].ref + 0x8000u;
#endif
    }
#undef PLANE_WIDE

    s->draw = span_choose(s);
#if ARMV6M_ASM
    s->tr_row = -1;
#endif
    return 1;
}

LUX__INLINE_FAST void raster_draw(const lux__target *target, const lux__rtri *t, span_ctx *s)
{
    int x0 = t->bbox[0] > target->x0 ? t->bbox[0] : target->x0;
    int x1 = t->bbox[2] < target->x1 ? t->bbox[2] : target->x1;
    int y0 = t->bbox[1] > target->y0 ? t->bbox[1] : target->y0;
    int y1 = t->bbox[3] < target->y1 ? t->bbox[3] : target->y1;
    if (x0 >= x1 || y0 >= y1) return;
    s->t = target;
#if LUX__SPAN_SIMD_HOST
    if (x1 - x0 <= SIMD_TRI_WIDTH && small_simd(s, t, x0, x1, y0, y1)) return;
#endif
    if (x1 - x0 <= SMALL_WIDTH || (t->flags & LUX__R_PHONG)) {
        small_rows(s, t, x0, x1, y0, y1);
        return;
    }
    /* Wide triangles: left edges bound the span below, right edges above; a horizontal edge (the
     * top or bottom of the triangle) can only exclude whole rows at that end of the box, so it
     * trims the rows instead and the row loop keeps two left and two right bounds (one repeated
     * when there is only one), without a branch on the kind of edge. */
    const lux__rvert *v = t->v;
    for (int k = 0; k < 3; k++) {
        const lux__rvert *vi = &v[k], *vj = &v[k == 2 ? 0 : k + 1]; /* no modulo: a library call on a Cortex-M0 */
        if (vi->y != vj->y) continue;
        int32_t ea, eb;
        int64_t kk;
        edge_coeffs(vi, vj, 0, y0, &ea, &eb, &kk);
        int64_t kstep = times_sub(eb);
        /* K grows downwards (a top edge): leading rows with K < 0 are outside; else (a bottom
         * edge) trailing ones */
        if (kstep > 0) {
            for (; y0 < y1 && kk < 0; y0++) kk += kstep;
        } else {
            int64_t klast = kk + lux__muls32(eb, (y1 - 1 - y0) * LUX__SUB); /* |eb| < 2^24, rows < 2^13 */
            for (; y1 > y0 && klast < 0; y1--) klast -= kstep;
        }
    }
    if (y0 >= y1) return;
    edge left[2], right[2];
    int nl = 0, nr = 0;
    for (int k = 0; k < 3; k++) {
        const lux__rvert *vi = &v[k], *vj = &v[k == 2 ? 0 : k + 1]; /* no modulo: a library call on a Cortex-M0 */
        if (vi->y == vj->y) continue;
        edge_setup(vi->y > vj->y ? &left[nl++] : &right[nr++], vi, vj, x0, y0); /* a = yi - yj > 0: left */
    }
    if (nl == 0 || nr == 0) return; /* not a triangle of positive area */
    if (nl == 1) edge_none(&left[1]);
    if (nr == 1) edge_none(&right[1]);
    for (int row = y0; row < y1; row++) {
        int64_t lo = x0, hi = x1;
        lo = left[0].q > lo ? left[0].q : lo;
        lo = left[1].q > lo ? left[1].q : lo;
        hi = 1 - right[0].q < hi ? 1 - right[0].q : hi;
        hi = 1 - right[1].q < hi ? 1 - right[1].q : hi;
        if (lo < hi) s->draw(s, row, (int)lo, (int)hi);
        edge_step(&left[0]); edge_step(&left[1]);
        edge_step(&right[0]); edge_step(&right[1]);
    }
}

int lux__raster_prepare(const lux__target *target, const lux__rtri *t, span_ctx *s) { return raster_prepare(target, t, s); }
void lux__raster_draw(const lux__target *target, const lux__rtri *t, span_ctx *s) { raster_draw(target, t, s); }

/* (both steps inlined here, the common path: the set-up then stays in registers and on this
 * stack frame, 2.6% fewer instructions on S2 than through the two functions) */
void lux__raster_triangle(const lux__target *target, const lux__rtri *t)
{
    /* (every caller's triangle touches its target: immediate mode's is in the frame, a bin's
     * reaches into its rows) */
    span_ctx s;
    if (raster_prepare(target, t, &s)) raster_draw(target, t, &s);
}

/* A clear writes a 12-byte pattern (whole pixels of 1, 2, 3 or 4 bytes) as aligned words: no
 * pixel packing and no byte loop per pixel. */
typedef union pattern {
    uint32_t w[3];
    uint16_t h[6];
    uint8_t b[12];
} pattern;

static void fill_pattern(uint8_t *d, size_t n, const pattern *pat)
{
    unsigned k = 0; /* d[i] = pat->b[i mod 12], k = i mod 12 */
    for (; n > 0u && ((uintptr_t)d & 3u) != 0u; n--, k++) *d++ = pat->b[k];
    pattern r;
    if (k == 0) r = *pat; /* an aligned row: the pattern as it is */
    else for (unsigned j = 0; j < 12u; j++) r.b[j] = pat->b[k + j < 12u ? k + j : k + j - 12u];
    uint32_t *w = (uint32_t *)(void *)d;
    if (r.w[0] == r.w[1] && r.w[0] == r.w[2]) {
        /* a pattern of 4 bytes (RGBA8888, 32-bit depth) or 2 (RGB565, 16-bit depth): one word,
         * by the host's vector stores where it has them, else eight word stores a step, then
         * four (a Cortex-M0 clears 307 KB a bunny frame: one loop test a 32 bytes, not two) */
        const uint32_t v = r.w[0];
        if (LUX__SPAN_SIMD_HOST) { /* the host's widest stores */
            size_t done = lux__fill32_simd(w, n / 4u, v);
            w += done;
            n -= 4u * done;
        }
#if ARMV6M_ASM
        if (n >= 32u) {
            /* Armv6-M: two four-register store-multiples a block (4 instructions, 13 cycles, for
             * 32 bytes; eight word stores and the loop are 12 and 20), the registers by name */
            register uint32_t *w_ __asm__("r0") = w;
            register size_t k_ __asm__("r1") = n / 32u;
            register uint32_t a_ __asm__("r2") = v, b_ __asm__("r3") = v, c_ __asm__("r4") = v, d_ __asm__("r5") = v;
            __asm__ volatile(".syntax unified\n"
                             "1:\n\t"
                             "stmia %[w]!, {%[a], %[b], %[c], %[d]}\n\t"
                             "stmia %[w]!, {%[a], %[b], %[c], %[d]}\n\t"
                             "subs %[k], #1\n\t"
                             "bne 1b\n\t"
                             ".syntax divided"
                             : [w] "+r"(w_), [k] "+r"(k_)
                             : [a] "r"(a_), [b] "r"(b_), [c] "r"(c_), [d] "r"(d_)
                             : "cc", "memory");
            w = w_;
            n %= 32u;
        }
#endif
        for (; n >= 32u; n -= 32u, w += 8) { w[0] = v; w[1] = v; w[2] = v; w[3] = v; w[4] = v; w[5] = v; w[6] = v; w[7] = v; }
        for (; n >= 16u; n -= 16u, w += 4) { w[0] = v; w[1] = v; w[2] = v; w[3] = v; }
        for (; n >= 4u; n -= 4u) *w++ = v;
    } else {
        for (; n >= 12u; n -= 12u, w += 3) { w[0] = r.w[0]; w[1] = r.w[1]; w[2] = r.w[2]; }
    }
    d = (uint8_t *)w;
    for (unsigned j = 0; j < n; j++) d[j] = r.b[j];
}

/* One row of a dithered clear: its first 4 pixels (the ordered dither's period) copied along the
 * row; MONO1, 8 pixels a byte, pixel by pixel. Out of line: clears dither rarely. */
__attribute__((noinline)) static void clear_row_dithered(const lux__target *t, uint8_t *crow, int row, const uint16_t *c)
{
    const int mono = t->format == LUX_MONO1, x0 = t->x0, x1 = t->x1;
    for (int x = x0; x < x1 && (mono || x < x0 + 4); x++) lux__put_pixel(t->format, crow, x, c[0], c[1], c[2], c[3], 1, row);
    if (mono) return;
    size_t px = (size_t)lux_format_bits(t->format) / 8u, n = (size_t)(x1 - x0) * px, done = 4u * px < n ? 4u * px : n;
    uint8_t *p = crow + (size_t)x0 * px;
    for (; done < n; done *= 2u) memcpy(p + done, p, done < n - done ? done : n - done);
}

void lux__raster_clear(const lux__target *t, const lux__rtri *clear)
{
    int x0 = t->x0, x1 = t->x1;
    if (t->y0 >= t->y1 || x0 >= x1) return;
    size_t bits = (size_t)lux_format_bits(t->format);
    size_t c0 = (size_t)x0 * bits / 8u, c1 = ((size_t)x1 * bits + 7u) / 8u;
    pattern cp, zp;
    const uint16_t *c = clear->v[0].c;
    /* MONO1 packs 8 pixels a byte: its first row pixel by pixel, the others copied from it (x0 is
     * 0, or a multiple of 8 for narrower targets, so whole bytes line up) */
    int mono = t->format == LUX_MONO1, mono_partial = mono && (x0 % 8 != 0);
    /* (GL dithers clears too; it matters where a channel has under 8 bits: clear_row_dithered) */
    const int dither = (clear->flags & LUX__R_DITHER) &&
                       (t->format == LUX_RGB565 || t->format == LUX_RGB565BE || t->format == LUX_RGB332 || mono);
    if (!mono)
        for (int k = 0; k < (int)(96u / bits); k++) lux__put_pixel(t->format, cp.b, k, c[0], c[1], c[2], c[3], 0, 0);
    size_t zb = t->depth_format == LUX_DEPTH16 ? 2u : 4u;
    for (int k = 0; k < 6; k++) zp.h[k] = (uint16_t)depth16_of(clear->v[0].z);
    if (zb == 4u) zp.w[0] = zp.w[1] = zp.w[2] = clear->v[0].z;
    for (int row = t->y0; row < t->y1; row++) {
        if (clear->flags & LUX__R_CLEAR_COLOR) {
            uint8_t *crow = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride;
            if (dither) {
                clear_row_dithered(t, crow, row, c);
            } else if (!mono) {
                fill_pattern(crow + c0, c1 - c0, &cp);
            } else if (row == t->y0 || mono_partial) {
                for (int x = x0; x < x1; x++) lux__put_pixel(t->format, crow, x, c[0], c[1], c[2], c[3], 0, row);
            } else {
                memcpy(crow + c0, t->color + (size_t)(t->y0 - t->buf_y0) * (size_t)t->color_stride + c0, c1 - c0);
            }
        }
        if ((clear->flags & LUX__R_CLEAR_DEPTH) && t->depth)
            fill_pattern(t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride + zb * (size_t)x0,
                         zb * (size_t)(x1 - x0), &zp);
    }
}
