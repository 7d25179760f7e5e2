/* The rasteriser as a 32-bit core without a 64-bit multiply compiles it (NATIVE64=0 and
 * LUX__MUL_HALVES=1, as the Cortex-M0 build: the small boxes' edge functions in 32-bit words, their
 * rows scanned by kind of edge, the RGB565 halfword span loops, the perspective weights by Newton
 * steps), compiled into this test under other names and compared byte for byte with the host
 * library's own 64-bit rasteriser. Random small triangles in RGB565 (both byte orders) and
 * RGBA8888 with 16- and 32-bit depth, LESS and LEQUAL or no depth test, affine and
 * perspective-correct, colours inside their range and at its ends, drawn whole or cut into bands
 * and tiles; a third of them with an edge through a pixel centre (E = 0, where the top-left rule
 * takes a left or top edge's pixel) and a third with a pixel centre one unit inside or outside an
 * edge (E = +-1, the boundary of the other edges), so that every inequality of the scan is met at
 * equality. test-cross checks the same code on the real targets through one frame of the bunny;
 * this reaches the corners that one frame may not. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "splitmix.h"

/* ---- the Armv6-M formulation of lib/raster/raster.c, renamed so it links beside the host's ---- */
#define NATIVE64 0
#define LUX__MUL_HALVES 1
#define LUX_NO_SIMD 1
/* (with lib/math/fixed.c's Cortex-M0 divisions, which the raster's set-up calls) */
#include "m0_fixed_names.h"
#define lux__raster_bbox m0_raster_bbox
#define lux__raster_bbox_of m0_raster_bbox_of
#define lux__raster_setup_size m0_raster_setup_size
#define lux__raster_prepare m0_raster_prepare
#define lux__raster_draw m0_raster_draw
#define lux__raster_triangle m0_raster_triangle
#define lux__raster_clear m0_raster_clear
#include "../../lib/math/fixed.c"
#include "../../lib/raster/raster.c"
#define M0_FIXED_UNNAME
#include "m0_fixed_names.h"
#undef M0_FIXED_UNNAME
#undef lux__raster_bbox
#undef lux__raster_bbox_of
#undef lux__raster_setup_size
#undef lux__raster_prepare
#undef lux__raster_draw
#undef lux__raster_triangle
#undef lux__raster_clear
/* the host library's (raster.h declared the m0_ names above) */
int lux__raster_bbox(lux__rtri *t);
void lux__raster_triangle(const lux__target *target, const lux__rtri *t);

enum { FW = 40, FH = 40, TRIS = 20000 };
static uint64_t rng = 0x4d30;
static int32_t rnd(int32_t n) { return (int32_t)(splitmix64(&rng) % (uint64_t)n); }
static int32_t centre(int i) { return i * LUX__SUB + LUX__SUB / 2; }

/* a u + b v = gcd(a, b) >= 0 (extended Euclid) */
static int64_t egcd(int64_t a, int64_t b, int64_t *u, int64_t *v)
{
    if (b == 0) {
        *u = a >= 0 ? 1 : -1;
        *v = 0;
        return a >= 0 ? a : -a;
    }
    int64_t u1, v1, g = egcd(b, a % b, &u1, &v1);
    *u = v1;
    *v = u1 - (a / b) * v1;
    return g;
}

/* An edge p -> q: random, through the centre of a pixel (E = 0 there), or with E = +-1 at one */
static void make_edge(int mode, lux__rvert *p, lux__rvert *q)
{
    int32_t cx = centre(rnd(FW)), cy = centre(rnd(FH));
    if (mode == 0) {
        p->x = cx + rnd(5 * LUX__SUB) - 2 * LUX__SUB; p->y = cy + rnd(5 * LUX__SUB) - 2 * LUX__SUB;
        q->x = cx + rnd(5 * LUX__SUB) - 2 * LUX__SUB; q->y = cy + rnd(5 * LUX__SUB) - 2 * LUX__SUB;
    } else if (mode == 1) { /* c = p + m d = q - n d */
        int32_t dx = rnd(2 * LUX__SUB + 1) - LUX__SUB, dy = rnd(2 * LUX__SUB + 1) - LUX__SUB;
        int32_t m = 1 + rnd(3), n = 1 + rnd(3);
        p->x = cx - m * dx; p->y = cy - m * dy;
        q->x = cx + n * dx; q->y = cy + n * dy;
    } else { /* a (cx - px) + b (cy - py) = s with a = py - qy, b = qx - px coprime */
        int64_t a, b, u, v;
        do {
            a = rnd(3001) - 1500;
            b = rnd(3001) - 1500;
        } while (egcd(a, b, &u, &v) != 1);
        int64_t s = rnd(2) ? 1 : -1;
        /* (cx - px, cy - py) = s (u + b t, v - a t): t puts c near the middle of the edge */
        double t = b != 0 ? (0.5 * (double)b - (double)u) / (double)b : ((double)v + 0.5 * (double)a) / (double)a;
        int64_t ti = (int64_t)(t < 0 ? t - 0.5 : t + 0.5);
        p->x = (int32_t)(cx - s * (u + b * ti));
        p->y = (int32_t)(cy - s * (v - a * ti));
        q->x = (int32_t)(p->x + b);
        q->y = (int32_t)(p->y - a);
    }
}

static uint16_t colour(void)
{
    int32_t c = rnd(12);
    return (uint16_t)(c == 0 ? 0 : c == 1 ? LUX__C_MAX : c == 2 ? rnd(LUX__C_MAX + 1) : 256 + rnd(LUX__C_MAX - 511));
}

/* set_weights' LUX__R_IN_RANGE (primitive.inc), the depths' part of the promise the affine loops
 * rely on (the colours' part holds for every triangle the raster's set-up lets through) */
static uint32_t in_range(const lux__rtri *t)
{
    for (int i = 0; i < 3; i++)
        if (t->v[i].z - (1u << 20) > LUX__Z_ONE - (2u << 20)) return 0;
    return LUX__R_IN_RANGE;
}

/* A random triangle of positive area (0 if none came out) */
static int make_triangle(lux__rtri *t, unsigned func, int with_depth)
{
    memset(t, 0, sizeof *t);
    make_edge(rnd(3), &t->v[0], &t->v[1]);
    /* the third vertex within a few pixels of the edge's middle */
    int32_t mx = (t->v[0].x + t->v[1].x) / 2, my = (t->v[0].y + t->v[1].y) / 2;
    int32_t reach = rnd(4) == 0 ? 14 * LUX__SUB : 5 * LUX__SUB;
    t->v[2].x = mx + rnd(2 * reach + 1) - reach;
    t->v[2].y = my + rnd(2 * reach + 1) - reach;
    int64_t area = lux__area2(&t->v[0], &t->v[1], &t->v[2]);
    if (area == 0) return 0;
    if (area < 0) { lux__rvert v = t->v[1]; t->v[1] = t->v[2]; t->v[2] = v; }
    int persp = rnd(4) == 0, deep = rnd(8) == 0;
    for (int i = 0; i < 3; i++) {
        lux__rvert *v = &t->v[i];
        v->z = deep ? (uint32_t)rnd((int32_t)LUX__Z_ONE + 1) : (1u << 20) + (uint32_t)rnd((int32_t)(LUX__Z_ONE - (2u << 20)));
        v->q = persp && i ? LUX__Q_ONE / 4 + (uint32_t)rnd((int32_t)(LUX__Q_ONE - LUX__Q_ONE / 4)) : LUX__Q_ONE;
        for (int k = 0; k < 4; k++) v->c[k] = colour();
    }
    t->flags = (persp ? 0u : LUX__R_AFFINE) | in_range(t) | (func << LUX__R_FUNC_SHIFT);
    if (with_depth) t->flags |= LUX__R_DEPTH_TEST | LUX__R_DEPTH_WRITE;
    return 1;
}

typedef struct frame {
    uint32_t color[FW * FH];
    uint32_t depth[FW * FH];
} frame;
static frame host, m0;

/* t into fr's buffers through the host's rasteriser or the M0 one: whole, or in bands of `band` rows
 * (each a target whose buffers start at its first row, as lux's bands do), or in two tiles */
static void draw(frame *fr, int use_m0, const lux__rtri *t, lux_format format, lux_depth_format dfmt, int band,
                 int tile_x)
{
    const int cbytes = format == LUX_RGBA8888 ? 4 : 2, dbytes = dfmt == LUX_DEPTH16 ? 2 : 4;
    for (int y = 0; y < FH; y += band)
        for (int tile = 0; tile < (tile_x ? 2 : 1); tile++) {
            lux__target tg;
            memset(&tg, 0, sizeof tg);
            tg.color_stride = FW * cbytes;
            tg.depth_stride = FW * dbytes;
            tg.buf_y0 = y;
            tg.color = (uint8_t *)fr->color + (size_t)y * (size_t)tg.color_stride;
            tg.depth = (uint8_t *)fr->depth + (size_t)y * (size_t)tg.depth_stride;
            tg.x0 = tile_x && tile ? tile_x : 0;
            tg.x1 = tile_x && !tile ? tile_x : FW;
            tg.y0 = y;
            tg.y1 = y + band < FH ? y + band : FH;
            tg.format = format;
            tg.depth_format = dfmt;
            lux__rtri r = *t;
            if (use_m0 ? !m0_raster_bbox(&r) : !lux__raster_bbox(&r)) return;
            if (r.bbox[2] <= tg.x0 || r.bbox[0] >= tg.x1 || r.bbox[3] <= tg.y0 || r.bbox[1] >= tg.y1) continue;
            if (use_m0) m0_raster_triangle(&tg, &r);
            else lux__raster_triangle(&tg, &r);
        }
}

static void test_same_bytes(void **state)
{
    static const lux_format formats[3] = {LUX_RGB565, LUX_RGBA8888, LUX_RGB565BE};
    static const lux_depth_format depths[2] = {LUX_DEPTH16, LUX_DEPTH32};
    (void)state;
    for (int f = 0; f < 3; f++)
        for (int d = 0; d < 2; d++) {
            memset(&host, 0, sizeof host);
            memset(host.depth, 0xff, sizeof host.depth);
            m0 = host;
            int drawn = 0;
            for (int i = 0; i < TRIS; i++) {
                lux__rtri t;
                unsigned func = rnd(2) ? 3u : 1u; /* LEQUAL or LESS */
                if (!make_triangle(&t, func, rnd(10) != 0)) continue;
                int band = rnd(2) ? FH : 2 + rnd(11), tile_x = rnd(4) == 0 ? 1 + rnd(FW - 1) : 0;
                draw(&host, 0, &t, formats[f], depths[d], band, tile_x);
                draw(&m0, 1, &t, formats[f], depths[d], band, tile_x);
                drawn++;
                if (rnd(4) == 0) { /* again in other colours: its own depths, where LEQUAL and LESS differ */
                    for (int k = 0; k < 3; k++)
                        for (int c = 0; c < 4; c++) t.v[k].c[c] = colour();
                    t.flags = (t.flags & ~LUX__R_IN_RANGE) | in_range(&t);
                    draw(&host, 0, &t, formats[f], depths[d], band, tile_x);
                    draw(&m0, 1, &t, formats[f], depths[d], band, tile_x);
                }
            }
            int covered = 0;
            for (int k = 0; k < FW * FH; k++) covered += host.color[k] != 0;
            if (covered < FW * FH / 2)
                fail_msg("format %d, depth %d: the host drew only %d of %d pixels", (int)formats[f], (int)depths[d],
                         covered, FW * FH);
            if (memcmp(host.color, m0.color, sizeof host.color) != 0 || memcmp(host.depth, m0.depth, sizeof host.depth) != 0) {
                int diff = 0;
                int first = -1;
                for (int k = 0; k < FW * FH; k++)
                    if (host.color[k] != m0.color[k] || host.depth[k] != m0.depth[k]) {
                        if (first < 0) first = k;
                        diff++;
                    }
                print_message("first at word %d: colour %08x / %08x, depth %08x / %08x\n", first, host.color[first],
                              m0.color[first], host.depth[first], m0.depth[first]);
                fail_msg("format %d, depth %d: the Cortex-M0 rasteriser differs from the host's in %d of %d words "
                         "after %d triangles", (int)formats[f], (int)depths[d], diff, FW * FH, drawn);
            }
        }
}

/* plane_color's ref_offset24 against the 64-bit sum it replaces, at every residue of the two
 * products modulo 256 (where its carry is decided) and at the bounds: |g| < 2^24, d in -127 .. 128 */
static void test_ref_offset24(void **state)
{
    (void)state;
    for (long n = 0; n < 2000000; n++) {
        int32_t gx = (int32_t)(splitmix64(&rng) % (1u << 25)) - (1 << 24) + 1;
        int32_t gy = (int32_t)(splitmix64(&rng) % (1u << 25)) - (1 << 24) + 1;
        if (n % 4 == 0) gx = (n & 8) ? (1 << 24) - 1 : -(1 << 24) + 1;
        int32_t dx = (int32_t)(splitmix64(&rng) % 256) - 127, dy = (int32_t)(splitmix64(&rng) % 256) - 127;
        uint32_t want = (uint32_t)(((int64_t)gx * dx + (int64_t)gy * dy + HALF) >> LUX_SUBPIXEL_BITS);
        if (ref_offset24(gx, gy, dx, dy) != want)
            fail_msg("ref_offset24(%d, %d, %d, %d) = %u, expected %u", gx, gy, dx, dy, ref_offset24(gx, gy, dx, dy), want);
    }
}

/* basis_words (a small triangle's four basis values in 32-bit words, and whether they are small)
 * against round(|d| r 2^-n) in 64 bits (and basis_within) for the reciprocal recip_setup made: areas from 1 to 2^47 square sub-pixels (every
 * shift n), deltas up to and at 2^15 - 1 of either sign, and both of its shift ranges taken */
static void test_basis_words(void **state)
{
    (void)state;
    long taken[2] = {0, 0};
    for (long it = 0; it < 400000; it++) {
        int64_t area2 = (int64_t)1 << rnd(47);
        area2 += (int64_t)(splitmix64(&rng) % (uint64_t)area2);
        basis b;
        recip_setup(&b.rc, area2);
        int32_t d[4];
        for (int k = 0; k < 4; k++) {
            int32_t m = rnd(16) == 0 ? 0x7fff : rnd(1 << (1 + rnd(15)));
            d[k] = rnd(2) ? -m : m;
        }
        if (!basis_words(&b, d[0], d[1], d[2], d[3])) continue;
        taken[b.rc.shift > 16]++;
        if (b.small != basis_within(&b, (int64_t)1 << 31))
            fail_msg("area2 %lld: basis_words' small %d, basis_within %d", (long long)area2, b.small,
                     basis_within(&b, (int64_t)1 << 31));
        const int64_t got[4] = {b.bx1, b.bx2, b.by1, b.by2};
        for (int k = 0; k < 4; k++) {
            uint64_t ad = (uint64_t)(d[k] < 0 ? -d[k] : d[k]), m = ad * b.rc.r; /* under 2^47 */
            int n = b.rc.shift;
            uint64_t u = n > 0 ? (m + ((uint64_t)1 << (n - 1))) >> n : m << -n;
            int64_t want = d[k] < 0 ? -(int64_t)u : (int64_t)u;
            if (got[k] != want || got[k] != basis_term(d[k], &b.rc))
                fail_msg("area2 %lld, delta %d: basis_words %lld, exact %lld, basis_term %lld", (long long)area2, d[k],
                         (long long)got[k], (long long)want, (long long)basis_term(d[k], &b.rc));
        }
    }
    if (taken[0] < 1000 || taken[1] < 1000) fail_msg("basis_words' shift ranges taken %ld and %ld times", taken[0], taken[1]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_same_bytes), cmocka_unit_test(test_ref_offset24),
                                       cmocka_unit_test(test_basis_words)};
    return cmocka_run_group_tests_name("raster, Cortex-M0 formulation against the host's", tests, NULL, NULL);
}
