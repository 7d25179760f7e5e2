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
    for (int x = 0; x < N + 8; x++) {
        uint32_t r = next();
        depth[x] = (r & 7u) == 0 ? 0xffffffffu : (r & 7u) == 1 ? 0u : (r & 7u) == 2 ? LUX__Z_ONE : next() % (LUX__Z_ONE + 1u);
    }
    for (int x = 0; x < 4 * (N + 8); x++) color[x] = (uint8_t)next();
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_span_4_lanes),
        cmocka_unit_test(test_span_8_lanes),
        cmocka_unit_test(test_span_dispatch),
    };
    return cmocka_run_group_tests_name("span_simd", tests, NULL, NULL);
}
