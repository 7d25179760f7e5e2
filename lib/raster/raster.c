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
#include <string.h>
#include "raster/raster.h"
#include "raster/format.h"

#define HALF (LUX__SUB / 2)

static int64_t floor_div(int64_t n, int64_t d) /* d > 0 */
{
    return n >= 0 ? n / d : -((-n + d - 1) / d);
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
    /* pixel i is a candidate when its centre i*SUB + HALF lies in [min, max] */
    int64_t x0 = floor_div((int64_t)xmin - HALF + LUX__SUB - 1, LUX__SUB);
    int64_t x1 = floor_div((int64_t)xmax - HALF, LUX__SUB) + 1;
    int64_t y0 = floor_div((int64_t)ymin - HALF + LUX__SUB - 1, LUX__SUB);
    int64_t y1 = floor_div((int64_t)ymax - HALF, LUX__SUB) + 1;
#define CLAMP(v) ((v) < 0 ? 0 : (v) > LUX_MAX_SIZE ? LUX_MAX_SIZE : (v))
    t->bbox[0] = (int16_t)CLAMP(x0); t->bbox[1] = (int16_t)CLAMP(y0);
    t->bbox[2] = (int16_t)CLAMP(x1); t->bbox[3] = (int16_t)CLAMP(y1);
#undef CLAMP
    return t->bbox[2] > t->bbox[0] && t->bbox[3] > t->bbox[1];
}

/* One edge's bound on the covered columns, stepped row by row: q = ceil(N / D). */
typedef struct edge {
    int kind;          /* +1 lower bound (left edge), -1 upper bound, 0 horizontal */
    int64_t q, rem, d; /* N = q d - rem, 0 <= rem < d */
    int64_t sq, sr;    /* per-row step of N: S = sq d + sr, 0 <= sr < d */
    int64_t k, kstep;  /* horizontal edges: K itself and its per-row step */
} edge;

static void edge_setup(edge *e, const lux__rvert *vi, const lux__rvert *vj, int row)
{
    int64_t a = (int64_t)vi->y - vj->y, b = (int64_t)vj->x - vi->x;
    int64_t bias = (a > 0 || (a == 0 && b > 0)) ? 0 : 1;
    /* K(row) = E at column 0 of the row: the pixel centre x = HALF */
    int64_t k = a * (HALF - vi->x) + b * ((int64_t)row * LUX__SUB + HALF - vi->y) - bias;
    int64_t kstep = b * LUX__SUB;
    if (a == 0) {
        e->kind = 0; e->k = k; e->kstep = kstep;
        return;
    }
    /* a > 0: E = a SUB i + K >= 0  <=>  i >= ceil(-K / (a SUB)) */
    /* a < 0: i <= floor(K / (|a| SUB)) = -ceil(-K / (|a| SUB))      */
    e->kind = a > 0 ? 1 : -1;
    e->d = (a > 0 ? a : -a) * LUX__SUB;
    int64_t n = -k, s = -kstep;
    int64_t q = -floor_div(-n, e->d); /* ceil(n / d) */
    e->q = q;
    e->rem = q * e->d - n;
    e->sq = floor_div(s, e->d);
    e->sr = s - e->sq * e->d;
}

static void edge_step(edge *e)
{
    if (e->kind == 0) { e->k += e->kstep; return; }
    e->q += e->sq;
    e->rem -= e->sr;
    if (e->rem < 0) { e->rem += e->d; e->q++; }
}

/* A plane over the pixel grid: value at pixel (i, r) = ref + gx (i - i_ref) + gy (r - r_ref). */
typedef struct plane {
    int64_t ref, gx, gy;
} plane;

#define G_LIMIT ((int64_t)1 << 40) /* slivers: bounded gradients keep every product in 64 bits */

static void plane_setup(plane *p, const lux__rtri *t, int64_t a0, int64_t a1, int64_t a2, int64_t area2,
                        int32_t i_ref, int32_t r_ref)
{
    const lux__rvert *v = t->v;
    int64_t d1 = a1 - a0, d2 = a2 - a0;
    int64_t nx = d1 * (v[2].y - v[0].y) - d2 * (v[1].y - v[0].y);
    int64_t ny = d2 * (v[1].x - v[0].x) - d1 * (v[2].x - v[0].x);
    int64_t gx = div_round(nx * LUX__SUB, area2), gy = div_round(ny * LUX__SUB, area2);
    if (gx > G_LIMIT) gx = G_LIMIT; else if (gx < -G_LIMIT) gx = -G_LIMIT;
    if (gy > G_LIMIT) gy = G_LIMIT; else if (gy < -G_LIMIT) gy = -G_LIMIT;
    int64_t dx = (int64_t)i_ref * LUX__SUB + HALF - v[0].x, dy = (int64_t)r_ref * LUX__SUB + HALF - v[0].y;
    p->ref = a0 + div_round(gx * dx + gy * dy, LUX__SUB);
    p->gx = gx;
    p->gy = gy;
}

static inline uint32_t plane_at(const plane *p, int32_t di, int32_t dr)
{
    return (uint32_t)(p->ref + p->gx * di + p->gy * dr); /* modulo 2^32: see the top of this file */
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
static inline unsigned level_of(uint32_t v)
{
    int32_t s = (int32_t)v;
    if (s <= 0) return 0;
    if (s >= (255 << 16)) return 255;
    return ((unsigned)s + 0x8000u) >> 16;
}

static inline uint32_t depth_of(uint32_t v)
{
    int32_t s = (int32_t)v;
    return s <= 0 ? 0u : (uint32_t)s >= LUX__Z_ONE ? LUX__Z_ONE : (uint32_t)s;
}

/* 16-bit depth of a 2^-30 depth: z * 65535 / 2^30 without a 64-bit product (1.0 -> 65535) */
static inline uint32_t depth16_of(uint32_t z)
{
    return (z - (z >> 16)) >> 14;
}

typedef struct span_ctx {
    const lux__target *t;
    lux_format format;
    unsigned func;
    int test, write, dither, perspective;
    int32_t i_ref, r_ref;
    plane z, c[4];        /* affine: colour planes in 2^-16 level */
    plane q, p1, p2;      /* perspective: sum of weights, weights of vertices 1 and 2 */
    int64_t c0[4], dc1[4], dc2[4];
} span_ctx;

static void span(const span_ctx *s, int row, int x0, int x1)
{
    const lux__target *t = s->t;
    uint8_t *crow = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride;
    uint8_t *drow = t->depth ? t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride : NULL;
    int32_t di = x0 - s->i_ref, dr = row - s->r_ref;
    uint32_t z = plane_at(&s->z, di, dr), gz = (uint32_t)s->z.gx;
    uint32_t c[4], gc[4];
    for (int k = 0; k < 4; k++) { c[k] = plane_at(&s->c[k], di, dr); gc[k] = (uint32_t)s->c[k].gx; }
    uint32_t q = 0, p1 = 0, p2 = 0, gq = 0, gp1 = 0, gp2 = 0;
    if (s->perspective) {
        q = plane_at(&s->q, di, dr); p1 = plane_at(&s->p1, di, dr); p2 = plane_at(&s->p2, di, dr);
        gq = (uint32_t)s->q.gx; gp1 = (uint32_t)s->p1.gx; gp2 = (uint32_t)s->p2.gx;
    }
    int d16 = t->depth_format == LUX_DEPTH16;
    for (int x = x0; x < x1; x++) {
        if (drow && s->test) {
            uint32_t zz = depth_of(z);
            int pass;
            if (d16) {
                uint16_t stored;
                uint32_t z16 = depth16_of(zz);
                memcpy(&stored, drow + 2 * x, 2);
                pass = depth_pass(s->func, z16, stored);
                if (pass && s->write) { uint16_t w16 = (uint16_t)z16; memcpy(drow + 2 * x, &w16, 2); }
            } else {
                uint32_t stored;
                memcpy(&stored, drow + 4 * x, 4);
                pass = depth_pass(s->func, zz, stored);
                if (pass && s->write) memcpy(drow + 4 * x, &zz, 4);
            }
            if (!pass) goto next;
        }
        {
            unsigned l[4];
            if (s->perspective) {
                int32_t qs = (int32_t)q;
                int64_t qq = qs > 0 ? qs : 1;
                int64_t w1 = ((int64_t)(int32_t)p1 << 16) / qq, w2 = ((int64_t)(int32_t)p2 << 16) / qq;
                for (int k = 0; k < 4; k++)
                    l[k] = level_of((uint32_t)(s->c0[k] + ((w1 * s->dc1[k] + w2 * s->dc2[k]) >> 16)));
            } else {
                for (int k = 0; k < 4; k++) l[k] = level_of(c[k]);
            }
            lux__put_pixel(s->format, crow, x, l[0], l[1], l[2], l[3], s->dither, row);
        }
    next:
        z += gz;
        for (int k = 0; k < 4; k++) c[k] += gc[k];
        if (s->perspective) { q += gq; p1 += gp1; p2 += gp2; }
    }
}

void lux__raster_triangle(const lux__target *target, const lux__rtri *t)
{
    int64_t area2 = lux__area2(&t->v[0], &t->v[1], &t->v[2]);
    if (area2 <= 0) return;
    int x0 = t->bbox[0] > target->x0 ? t->bbox[0] : target->x0;
    int x1 = t->bbox[2] < target->x1 ? t->bbox[2] : target->x1;
    int y0 = t->bbox[1] > target->y0 ? t->bbox[1] : target->y0;
    int y1 = t->bbox[3] < target->y1 ? t->bbox[3] : target->y1;
    if (x0 >= x1 || y0 >= y1) return;

    span_ctx s;
    s.t = target;
    s.format = target->format;
    s.func = (t->flags >> LUX__R_FUNC_SHIFT) & 7u;
    s.test = (t->flags & LUX__R_DEPTH_TEST) != 0;
    s.write = (t->flags & LUX__R_DEPTH_WRITE) != 0;
    s.dither = (t->flags & LUX__R_DITHER) != 0;
    s.i_ref = (int32_t)floor_div(t->v[0].x, LUX__SUB);
    s.r_ref = (int32_t)floor_div(t->v[0].y, LUX__SUB);
    plane_setup(&s.z, t, t->v[0].z, t->v[1].z, t->v[2].z, area2, s.i_ref, s.r_ref);

    /* perspective-correct unless the affine error stays under 1/32 of a level (see lux.h) */
    uint32_t qmin = t->v[0].q;
    for (int i = 1; i < 3; i++) if (t->v[i].q < qmin) qmin = t->v[i].q;
    int64_t range = 0;
    for (int k = 0; k < 4; k++) {
        int64_t lo = t->v[0].c[k], hi = lo;
        for (int i = 1; i < 3; i++) { if (t->v[i].c[k] < lo) lo = t->v[i].c[k]; if (t->v[i].c[k] > hi) hi = t->v[i].c[k]; }
        if (hi - lo > range) range = hi - lo;
    }
    s.perspective = !(t->flags & LUX__R_AFFINE) && range * (int64_t)(LUX__Q_ONE - qmin) >= (int64_t)qmin * 32;
    if (s.perspective) {
        plane_setup(&s.q, t, t->v[0].q, t->v[1].q, t->v[2].q, area2, s.i_ref, s.r_ref);
        plane_setup(&s.p1, t, 0, t->v[1].q, 0, area2, s.i_ref, s.r_ref);
        plane_setup(&s.p2, t, 0, 0, t->v[2].q, area2, s.i_ref, s.r_ref);
        for (int k = 0; k < 4; k++) {
            s.c0[k] = (int64_t)t->v[0].c[k] << 8;
            s.dc1[k] = ((int64_t)t->v[1].c[k] << 8) - s.c0[k];
            s.dc2[k] = ((int64_t)t->v[2].c[k] << 8) - s.c0[k];
        }
        memset(s.c, 0, sizeof s.c);
    } else {
        for (int k = 0; k < 4; k++)
            plane_setup(&s.c[k], t, (int64_t)t->v[0].c[k] << 8, (int64_t)t->v[1].c[k] << 8,
                        (int64_t)t->v[2].c[k] << 8, area2, s.i_ref, s.r_ref);
    }

    edge e[3];
    edge_setup(&e[0], &t->v[0], &t->v[1], y0);
    edge_setup(&e[1], &t->v[1], &t->v[2], y0);
    edge_setup(&e[2], &t->v[2], &t->v[0], y0);
    for (int row = y0; row < y1; row++) {
        int64_t lo = x0, hi = x1;
        for (int k = 0; k < 3; k++) {
            if (e[k].kind > 0) { if (e[k].q > lo) lo = e[k].q; }
            else if (e[k].kind < 0) { if (1 - e[k].q < hi) hi = 1 - e[k].q; }
            else if (e[k].k < 0) hi = lo; /* outside a horizontal edge: the whole row */
        }
        if (lo < hi) span(&s, row, (int)lo, (int)hi);
        for (int k = 0; k < 3; k++) edge_step(&e[k]);
    }
}

void lux__raster_clear(const lux__target *t, const lux__rtri *clear)
{
    int x0 = t->x0, x1 = t->x1;
    for (int row = t->y0; row < t->y1; row++) {
        if (clear->flags & LUX__R_CLEAR_COLOR) {
            uint8_t *crow = t->color + (size_t)(row - t->buf_y0) * (size_t)t->color_stride;
            const uint16_t *c = clear->v[0].c;
            for (int x = x0; x < x1; x++)
                lux__put_pixel(t->format, crow, x, c[0], c[1], c[2], c[3], 0, row);
        }
        if ((clear->flags & LUX__R_CLEAR_DEPTH) && t->depth) {
            uint8_t *drow = t->depth + (size_t)(row - t->buf_y0) * (size_t)t->depth_stride;
            uint32_t z = clear->v[0].z;
            if (t->depth_format == LUX_DEPTH16) {
                uint16_t z16 = (uint16_t)depth16_of(z);
                for (int x = x0; x < x1; x++) memcpy(drow + 2 * x, &z16, 2);
            } else {
                for (int x = x0; x < x1; x++) memcpy(drow + 4 * x, &z, 4);
            }
        }
    }
}
