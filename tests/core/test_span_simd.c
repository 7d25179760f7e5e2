/* The vectorised span (lib/raster/span_simd.c) against a scalar model of the span written here
 * from raster.c's documented rules: depth and colours stepped per pixel modulo 2^32, a depth
 * clamped to [0, 2^30] and a colour clamped to [0, 255] levels then rounded when `clamp` is set,
 * LESS (z < stored) or LEQUAL (z < stored + 1, modulo 2^32: stored 0xffffffff passes nothing),
 * a failed pixel keeps its colour and depth. Random spans of every length and start, random
 * stored depths including the wrap-around values, both vector widths; bytes outside the pixels
 * the function says it drew must not change. */
#include "util.h"

#include <stdio.h>
#include <string.h>

#include "raster/raster.h"
#include "raster/span_simd.h"

#define N 96

static uint32_t rng = 12345u;
static uint32_t next(void)
{
    rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5;
    return rng;
}

static unsigned model_level(uint32_t v, int clamp)
{
    if (!clamp) return ((v + 0x8000u) >> 16) & 0xffu;
    int64_t s = (int32_t)v;
    s = s < 0 ? 0 : s > (255 << 16) ? (255 << 16) : s;
    return (unsigned)((s + 0x8000) >> 16);
}

/* Perspective-correct level of channel k (raster.c's persp_weights and persp_level): weights p / q
 * of vertices 1 and 2 with 14 fraction bits, q and p taken to 16 bits (p clamped to [0, q]), one
 * rounded reciprocal r = (2^30 + q16 / 2) / q16, each weight (p16 r + 2^15) / 2^16, w1 at most 1
 * and w2 at most 1 - w1; the level is (base + w1 d1 + w2 d2) / 2^22. */
static unsigned model_persp_level(const lux__span_rgba *s, int k, uint32_t q, uint32_t p1, uint32_t p2)
{
    int64_t qs = (int32_t)q, a = (int32_t)p1, b = (int32_t)p2;
    int64_t q16 = qs > 16384 ? qs / 16384 : 1;
    int64_t a16 = a > 0 ? a / 16384 : 0, b16 = b > 0 ? b / 16384 : 0;
    if (a16 > q16) a16 = q16;
    if (b16 > q16) b16 = q16;
    int64_t r = ((int64_t)(1 << 30) + q16 / 2) / q16;
    int64_t w1 = (a16 * r + 32768) / 65536, w2 = (b16 * r + 32768) / 65536;
    if (w1 > 16384) w1 = 16384;
    if (w2 > 16384 - w1) w2 = 16384 - w1;
    return (unsigned)((s->base[k] + w1 * s->d1[k] + w2 * s->d2[k]) / (1 << 22));
}

static void model_span(const lux__span_rgba *s, int x_end)
{
    for (int x = s->x0; x < x_end; x++) {
        uint32_t i = (uint32_t)(x - s->x0);
        uint32_t z = s->z + i * s->gz;
        if (s->depth) {
            uint32_t zz = z;
            if (s->clamp || s->persp) {
                int32_t v = (int32_t)z;
                zz = v <= 0 ? 0u : (uint32_t)v >= LUX__Z_ONE ? LUX__Z_ONE : (uint32_t)v;
            }
            if (!(zz < s->depth[x] + s->le)) continue;
            s->depth[x] = zz;
        }
        for (int k = 0; k < 4; k++)
            s->color[4 * x + k] = (uint8_t)(s->persp ? model_persp_level(s, k, s->q + i * s->gq, s->p1 + i * s->gp1, s->p2 + i * s->gp2)
                                                     : model_level(s->c[k] + i * s->g[k], s->clamp));
    }
}

/* n stored pixels: random colours, depths including the wrap-around and range-end values */
static void random_pixels(uint8_t *color, uint32_t *depth, int n)
{
    for (int x = 0; x < n; x++) {
        uint32_t r = next();
        depth[x] = (r & 7u) == 0 ? 0xffffffffu : (r & 7u) == 1 ? 0u : (r & 7u) == 2 ? LUX__Z_ONE : next() % (LUX__Z_ONE + 1u);
    }
    for (int x = 0; x < 4 * n; x++) color[x] = (uint8_t)next();
}

static void random_span(lux__span_rgba *s, uint8_t *color, uint32_t *depth, int with_depth)
{
    s->x0 = (int)(next() % N);
    s->x1 = s->x0 + (int)(next() % (uint32_t)(N + 1 - s->x0));
    s->color = color;
    s->depth = with_depth ? depth : NULL;
    s->clamp = (int)(next() & 1u);
    s->le = next() & 1u;
    /* depth around [0, 2^30] with steps that cross both ends; colours in and out of [0, 255] */
    s->z = (next() % (3u << 29)) - (1u << 28);
    s->gz = (next() % (1u << 24)) - (1u << 23);
    for (int k = 0; k < 4; k++) {
        if (s->clamp) { s->c[k] = next() % (300u << 16) - (20u << 16); s->g[k] = next() % (8u << 16) - (4u << 16); }
        else { s->c[k] = (1u << 16) + next() % (200u << 16); s->g[k] = next() % 4096u - 2048u; }
    }
    /* a third perspective-correct: q from below 2^14 (and negative) to 2^30, weights from below 0
     * to past q, steps that cross those ends within a span; colours of 0 .. 255 levels in 1/256 */
    s->persp = next() % 3u == 0;
    s->q = (next() & 7u) == 0 ? next() : (1u << 12) + next() % (1u << 30);
    s->gq = next() % (1u << 22) - (1u << 21);
    s->p1 = next() % (s->q / 2u + 2u) - (1u << 10);
    s->p2 = next() % (s->q / 2u + 2u) - (1u << 10);
    s->gp1 = next() % (1u << 21) - (1u << 20);
    s->gp2 = next() % (1u << 21) - (1u << 20);
    for (int k = 0; k < 4; k++) {
        int32_t c0 = (int32_t)(next() % (255u * 256u + 1u)), c1 = (int32_t)(next() % (255u * 256u + 1u));
        int32_t c2 = (int32_t)(next() % (255u * 256u + 1u));
        s->base[k] = (c0 << 14) + (1 << 21);
        s->d1[k] = c1 - c0;
        s->d2[k] = c2 - c0;
    }
    random_pixels(color, depth, N + 8);
}

static void check_width(int lanes)
{
    uint8_t color[4 * (N + 8)], want_color[4 * (N + 8)];
    uint32_t depth[N + 8], want_depth[N + 8];
    int drawn_some = 0;
    for (int iter = 0; iter < 20000; iter++) {
        lux__span_rgba s;
        random_span(&s, color, depth, iter % 5 != 0);
        memcpy(want_color, color, sizeof color);
        memcpy(want_depth, depth, sizeof depth);
        int done = lux__span_rgba_simd_lanes(&s, lanes);
        if (done == 0 && lanes == 4) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__aarch64__)) && !defined(LUX_NO_SIMD)
            assert_true(s.x1 - s.x0 < 4); /* this host has the 4-lane path */
#endif
        }
        /* whole blocks, the rest (under a block) left to the caller, or (AVX2) the whole span */
        assert_true(done >= 0 && done <= s.x1 - s.x0 && (done % lanes == 0 || done == s.x1 - s.x0));
        assert_true(s.x1 - s.x0 - done < lanes || done == 0);
        if (done > 0) drawn_some = 1;
        lux__span_rgba m = s;
        m.color = want_color;
        m.depth = s.depth ? want_depth : NULL;
        model_span(&m, s.x0 + done);
        if (memcmp(color, want_color, sizeof color) != 0 || memcmp(depth, want_depth, sizeof depth) != 0) {
            for (int q = 0; q < 4 * (N + 8); q++)
                if (color[q] != want_color[q]) { fprintf(stderr, "colour byte %d: %u, want %u\n", q, color[q], want_color[q]); break; }
            fprintf(stderr, "lanes %d iter %d: x %d..%d done %d clamp %d le %u depth %d persp %d\n", lanes, iter, s.x0,
                    s.x1, done, s.clamp, s.le, s.depth != NULL, s.persp);
            fail();
        }
    }
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__aarch64__)) && !defined(LUX_NO_SIMD)
    if (lanes == 4) assert_true(drawn_some);
#else
    (void)drawn_some;
#endif
}

static void test_span_4_lanes(void **state) { (void)state; check_width(4); }
static void test_span_8_lanes(void **state) { (void)state; check_width(8); }

/* The dispatcher: with AVX2 whole spans from 4 pixels (2 perspective-correct), else whole blocks
 * of 4 lanes of spans of 8 pixels or more; a pixel alone is always the scalar loop's. */
static void test_span_dispatch(void **state)
{
    (void)state;
    uint8_t color[4 * (N + 8)];
    uint32_t depth[N + 8];
    lux__span_rgba s;
    random_span(&s, color, depth, 1);
    s.persp = 0;
    s.x0 = 3; s.x1 = 4;
    assert_int_equal(lux__span_rgba_simd(&s), 0);
    s.x1 = 10;
    int done = lux__span_rgba_simd(&s);
    assert_true(done == 0 || done == 7);
    s.x1 = 3 + 21;
    done = lux__span_rgba_simd(&s);
    assert_true(done == 0 || done == 16 || done == 20 || done == 21);
    s.persp = 1;
    s.x1 = 5;
    done = lux__span_rgba_simd(&s);
    assert_true(done == 0 || done == 2);
}

/* lux__tri_rgba_simd against its contract: pixel x0 + i of row r (i below the box's width) is
 * drawn, as the one-pixel span of the model with every plane stepped i pixels and r rows, exactly
 * where all three edge functions e + i ea + r eb are >= 0 (32-bit values); nothing else changes,
 * not even a dead lane's bytes that the 4-lane code writes back. Random boxes up to 16 x 32
 * pixels with random edges, planes, stored depths and target ends, each mode, both widths: 8
 * lanes (AVX2) draw every box, 4 lanes those up to 8 wide whose blocks end inside the target. */
#define TRI_ROWS 34
static void check_triangles(int lanes)
{
    enum { STRIDE = N + 8 };
    static uint8_t color[TRI_ROWS][4 * STRIDE], want_color[TRI_ROWS][4 * STRIDE];
    static uint32_t depth[TRI_ROWS][STRIDE], want_depth[TRI_ROWS][STRIDE];
    int drawn = 0, skipped = 0;
    for (int iter = 0; iter < 6000; iter++) {
        lux__tri_rgba t;
        int with_depth = iter % 5 != 0;
        /* the planes and modes of a random span, then a box of it */
        random_span(&t.span, color[0], depth[0], with_depth);
        for (int r = 1; r < TRI_ROWS; r++) random_pixels(color[r], depth[r], STRIDE);
        int width = 1 + (int)(next() % 16u);
        t.span.x0 = (int)(next() % (uint32_t)(N - 16));
        t.span.x1 = t.span.x0 + width;
        t.rows = 1 + (int)(next() % 32u);
        t.x_limit = t.span.x1 + (int)(next() % 12u);
        t.color = color[1];
        t.depth = with_depth ? depth[1] : NULL;
        t.color_stride = sizeof color[0];
        t.depth_stride = sizeof depth[0];
        for (int k = 0; k < 3; k++) {
            t.e[k] = (int32_t)(next() % (1u << 26)) - (1 << 25);
            t.ea[k] = (int32_t)(next() % (1u << 22)) - (1 << 21);
            t.eb[k] = (int32_t)(next() % (1u << 22)) - (1 << 21);
        }
        t.zy = next() % (1u << 24) - (1u << 23);
        for (int k = 0; k < 4; k++) t.cy[k] = t.span.clamp ? next() % (8u << 16) - (4u << 16) : next() % 4096u - 2048u;
        t.qy = next() % (1u << 22) - (1u << 21);
        t.p1y = next() % (1u << 21) - (1u << 20);
        t.p2y = next() % (1u << 21) - (1u << 20);
        memcpy(want_color, color, sizeof color);
        memcpy(want_depth, depth, sizeof depth);
        int blocks = width > lanes ? 2 : 1;
        if (!lux__tri_rgba_simd_lanes(&t, lanes)) {
            skipped++;
            assert_memory_equal(color, want_color, sizeof color);
            assert_memory_equal(depth, want_depth, sizeof depth);
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__aarch64__)) && !defined(LUX_NO_SIMD)
            /* declined only past two blocks, or (4 lanes) when its blocks would pass the target */
            if (lanes == 4) assert_true(width > 8 || t.span.x0 + 4 * blocks > t.x_limit);
#endif
            continue;
        }
        if (lanes == 4) assert_true(width <= 8 && t.span.x0 + 4 * blocks <= t.x_limit);
        for (int r = 0; r < t.rows; r++)
            for (int i = 0; i < width; i++) {
                uint32_t ui = (uint32_t)i, ur = (uint32_t)r;
                int32_t e0 = (int32_t)((uint32_t)t.e[0] + ui * (uint32_t)t.ea[0] + ur * (uint32_t)t.eb[0]);
                int32_t e1 = (int32_t)((uint32_t)t.e[1] + ui * (uint32_t)t.ea[1] + ur * (uint32_t)t.eb[1]);
                int32_t e2 = (int32_t)((uint32_t)t.e[2] + ui * (uint32_t)t.ea[2] + ur * (uint32_t)t.eb[2]);
                if (e0 < 0 || e1 < 0 || e2 < 0) continue;
                lux__span_rgba m = t.span;
                m.x0 = t.span.x0 + i;
                m.color = want_color[1 + r];
                m.depth = with_depth ? want_depth[1 + r] : NULL;
                m.z = t.span.z + ui * t.span.gz + ur * t.zy;
                for (int k = 0; k < 4; k++) m.c[k] = t.span.c[k] + ui * t.span.g[k] + ur * t.cy[k];
                m.q = t.span.q + ui * t.span.gq + ur * t.qy;
                m.p1 = t.span.p1 + ui * t.span.gp1 + ur * t.p1y;
                m.p2 = t.span.p2 + ui * t.span.gp2 + ur * t.p2y;
                /* model_span steps from x0; a span of one pixel is the pixel itself */
                m.x0 = 0;
                m.color += 4 * (t.span.x0 + i);
                if (m.depth) m.depth += t.span.x0 + i;
                model_span(&m, 1);
                drawn++;
            }
        if (memcmp(color, want_color, sizeof color) != 0 || memcmp(depth, want_depth, sizeof depth) != 0) {
            fprintf(stderr, "iter %d: box x %d + %d, %d rows, clamp %d le %u depth %d persp %d\n", iter, t.span.x0,
                    width, t.rows, t.span.clamp, t.span.le, with_depth, t.span.persp);
            fail();
        }
    }
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__aarch64__)) && !defined(LUX_NO_SIMD)
#if defined(__x86_64__)
    if (lanes == 8 && __builtin_cpu_supports("avx2")) assert_int_equal(skipped, 0);
#endif
    if (lanes == 4) assert_true(drawn > 5000 && skipped > 0);
#endif
    (void)drawn;
}

static void test_triangle_8_lanes(void **state) { (void)state; check_triangles(8); }
static void test_triangle_4_lanes(void **state) { (void)state; check_triangles(4); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_span_4_lanes),
        cmocka_unit_test(test_span_8_lanes),
        cmocka_unit_test(test_span_dispatch),
        cmocka_unit_test(test_triangle_8_lanes),
        cmocka_unit_test(test_triangle_4_lanes),
    };
    return cmocka_run_group_tests_name("span_simd", tests, NULL, NULL);
}
