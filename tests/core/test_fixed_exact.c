/* The Cortex-M0 formulations of lib/math (products from 16-bit halves, 64/32 division by a
 * reciprocal, the square root by an inverse square root estimate) against the plain 64-bit
 * formulas they replace: they must give the very same bits, over edge values and a large
 * pseudo-random sample. The _halves forms are the ones Armv6-M builds use; the host compiles them
 * too so this test runs them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "splitmix.h"

#include "math/fixed.h"

static uint64_t rng_state = 0x5eed1e55c0ffee01ull;
static uint64_t rnd64(void) { return splitmix64(&rng_state); }
/* values of every magnitude: a random word shifted down a random amount, random sign */
static int32_t rnd32(void)
{
    uint64_t r = rnd64();
    uint32_t v = (uint32_t)r >> ((r >> 32) % 32);
    return (r >> 40) & 1 ? -(int32_t)(v >> 1) - (int32_t)((r >> 41) & 1) : (int32_t)(v >> 1);
}
static const int32_t edges[] = {
    0, 1, -1, 2, -2, 3, 0x7fff, 0x8000, 0x8001, 0xffff, 0x10000, 0x10001, -0x7fff, -0x8000, -0x8001,
    -0xffff, -0x10000, -0x10001, 0x7fffffff, -0x7fffffff, (int32_t)0x80000000, 0x7fff0000, 0x7fff8000,
    0x40000000, -0x40000000, 0x12345678, -0x12345678, 0x0000ff00, 0x00ff00ff, (int32_t)0xb5050000 /* 46341 << 16 */, 181 * 65536,
    /* the borders of dot3's two-product path (operands under 2^17) and of its 14-bit split */
    0x1ffff, 0x20000, -0x1ffff, -0x20000, -0x20001, 0x3fff, 0x4000, -0x4000, -0x4001,
};
#define NEDGES (sizeof edges / sizeof edges[0])
#define SAMPLES 2000000

static lux_fixed ref_mul(lux_fixed a, lux_fixed b) { return lux__fx_sat64(((int64_t)a * b + 0x8000) >> 16); }
static lux_fixed ref_dot4(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2, lux_fixed b2,
                          lux_fixed a3, lux_fixed b3)
{
    int64_t p = ((int64_t)a0 * b0 >> 2) + ((int64_t)a1 * b1 >> 2) + ((int64_t)a2 * b2 >> 2) + ((int64_t)a3 * b3 >> 2);
    return lux__fx_sat64((p + 0x2000) >> 14);
}
static lux_fixed ref_mul_hi(lux_fixed a, int64_t r)
{
    if (r <= ((int64_t)1 << 32)) return lux__fx_sat64(((int64_t)a * r + ((int64_t)1 << 29)) >> 30);
    return lux__fx_sat64((((int64_t)a * (r >> 16)) + ((int64_t)1 << 13)) >> 14);
}

static void check_products(int32_t a, int32_t b)
{
    uint32_t ua = (uint32_t)a, ub = (uint32_t)b;
    if (lux__mulu32_halves(ua, ub) != (uint64_t)ua * ub) fail_msg("mulu32 %08x %08x", ua, ub);
    if (lux__mulsu32_halves(a, ub) != (int64_t)a * ub) fail_msg("mulsu32 %d %u", a, ub);
    if (lux__muls32_halves(a, b) != (int64_t)a * b) fail_msg("muls32 %d %d", a, b);
    if (lux__fx_mul_halves(a, b) != ref_mul(a, b)) fail_msg("fx_mul %d %d", a, b);
    if (lux__fx_mul(a, b) != ref_mul(a, b)) fail_msg("fx_mul %d %d", a, b);
}

static void test_products(void **state)
{
    (void)state;
    for (size_t i = 0; i < NEDGES; i++)
        for (size_t j = 0; j < NEDGES; j++) check_products(edges[i], edges[j]);
    for (long n = 0; n < SAMPLES; n++) check_products(rnd32(), rnd32());
}

static void check_dots(const int32_t v[8])
{
    lux_fixed want3 = ref_dot4(v[0], v[1], v[2], v[3], v[4], v[5], 0, 0);
    lux_fixed want4 = ref_dot4(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
    if (lux__fx_dot3_halves(v[0], v[1], v[2], v[3], v[4], v[5]) != want3) fail_msg("dot3 %d %d %d %d %d %d", v[0], v[1], v[2], v[3], v[4], v[5]);
    if (lux__fx_dot3(v[0], v[1], v[2], v[3], v[4], v[5]) != want3) fail_msg("dot3");
    if (lux__fx_dot4_halves(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]) != want4) fail_msg("dot4 %d %d %d %d", v[0], v[1], v[6], v[7]);
    if (lux__fx_dot4(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]) != want4) fail_msg("dot4");
}

static void test_dots(void **state)
{
    (void)state;
    int32_t v[8];
    for (size_t i = 0; i < NEDGES; i++) /* the same edge value everywhere, and mixed with signs */
        for (size_t j = 0; j < NEDGES; j++) {
            for (int k = 0; k < 8; k++) v[k] = (k & 1) ? edges[j] : (k & 2) ? (int32_t)(0u - (uint32_t)edges[i]) : edges[i];
            check_dots(v);
        }
    for (long n = 0; n < SAMPLES / 2; n++) {
        for (int k = 0; k < 8; k++) v[k] = rnd32();
        check_dots(v);
    }
    /* operands around 2 in magnitude, where dot3 takes two products each or leaves that path */
    for (long n = 0; n < SAMPLES / 2; n++) {
        for (int k = 0; k < 8; k++) v[k] = (int32_t)(rnd64() % (2 * 0x20002 + 1)) - 0x20002;
        check_dots(v);
    }
}

static void check_small(int32_t a, int64_t r, int32_t k)
{
    if (lux__fx_mul_hi(a, r) != ref_mul_hi(a, r)) fail_msg("mul_hi %d %lld", a, (long long)r);
    int32_t want = (int32_t)(((int64_t)a * k + 0x8000) >> 16);
    if (lux__fx_to_unit_int(a, k) != want) fail_msg("to_unit_int %d %d", a, k);
}

static void test_mul_hi_unit(void **state)
{
    (void)state;
    static const int64_t rs[] = {0, 1, 2, (int64_t)1 << 30, ((int64_t)1 << 32) - 1, (int64_t)1 << 32,
                                 ((int64_t)1 << 32) + 1, (int64_t)1 << 40, (int64_t)1 << 46};
    for (size_t i = 0; i < NEDGES; i++) {
        for (size_t j = 0; j < sizeof rs / sizeof rs[0]; j++) check_small(edges[i], rs[j], 255);
        for (size_t j = 0; j < NEDGES; j++) check_small(edges[i], lux__fx_recip_hi(edges[j]), edges[j]);
    }
    for (long n = 0; n < SAMPLES; n++) {
        int32_t a = rnd32(), k = rnd32();
        check_small(a, lux__fx_recip_hi(k), k);
        check_small((int32_t)(rnd64() % 0x10001), (int64_t)((rnd64() >> (rnd64() % 64)) % (((uint64_t)1 << 46) + 1)) /* the range of recip_hi */, (int32_t)(rnd64() % 0x10000));
    }
}

static void check_div(uint64_t n, uint32_t d)
{
    if (d == 0) return;
    lux__divisor dv;
    lux__divisor_init(&dv, d);
    uint32_t r;
    uint64_t q = lux__udiv64_by(n, &dv, &r);
    if (q != n / d || r != n % d) fail_msg("udiv64 %llu / %u", (unsigned long long)n, d);
    int64_t sn = (int64_t)n;
    if (sn != INT64_MIN) {
        if (lux__sdiv64_by(sn, &dv) != sn / (int64_t)d) fail_msg("sdiv64_by %lld / %u", (long long)sn, d);
    }
}

static void test_div(void **state)
{
    (void)state;
    for (int b = 0; b < 32; b++)
        for (uint32_t low = 0; low < 64; low++) {
            uint32_t x = ((uint32_t)1 << b) | (low & (((uint32_t)1 << b) - 1)) | (b >= 6 ? (uint32_t)rnd64() & (((uint32_t)1 << b) - 1) : 0);
            if (lux__clz32_search(x) != 31 - b) fail_msg("clz32 %08x", x);
        }
    static const uint64_t ns[] = {0, 1, 2, 0x7fffffff, 0x80000000u, 0xffffffffu, 0x100000000ull, 0x1ffffffffull,
                                  0x7fffffffffffffffull, 0x8000000000000000ull, 0xffffffffffffffffull,
                                  (uint64_t)1 << 46, ((uint64_t)1 << 62) + 1, 0xfffffffe00000001ull};
    for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++)
        for (size_t j = 0; j < NEDGES; j++) check_div(ns[i], (uint32_t)edges[j]);
    for (uint32_t d = 1; d < 70000; d++) check_div(rnd64() >> (rnd64() % 64), d);
    for (int sh = 0; sh < 32; sh++)
        for (uint32_t k = 0; k < 3; k++) { /* around each power of two, where the reciprocal is steepest */
            check_div(~(uint64_t)0, ((uint32_t)1 << sh) + k);
            check_div(~(uint64_t)0, ((uint32_t)1 << sh) - k);
        }
    for (long n = 0; n < SAMPLES; n++) {
        uint64_t r = rnd64();
        check_div(rnd64() >> (r % 64), (uint32_t)rnd64() >> ((r >> 8) % 32));
    }
}

/* the 64-bit formulation lux__fx_normalize3 had before its 32-bit products (the reference) */
static uint32_t ref_isqrt(uint64_t v)
{
    uint64_t root = 0, bit = (uint64_t)1 << 62;
    while (bit > v) bit >>= 2;
    for (; bit; bit >>= 2) {
        if (v >= root + bit) { v -= root + bit; root = (root >> 1) + bit; }
        else root >>= 1;
    }
    return (uint32_t)root;
}
static void check_isqrt(uint64_t v)
{
    if (lux__isqrt64(v) != ref_isqrt(v)) fail_msg("isqrt64 %llu", (unsigned long long)v);
}

static void test_isqrt(void **state)
{
    (void)state;
    for (uint64_t v = 0; v < 100000; v++) check_isqrt(v);
    for (int b = 0; b < 64; b++) { /* around every power of two and every square near it */
        uint64_t p = (uint64_t)1 << b;
        for (uint64_t d = 0; d < 4; d++) { check_isqrt(p + d); check_isqrt(p - d); }
        uint64_t r = ref_isqrt(p);
        for (uint64_t d = 0; d < 3; d++) { check_isqrt((r + d) * (r + d)); check_isqrt((r + d) * (r + d) - 1); }
    }
    check_isqrt(~(uint64_t)0);
    check_isqrt(0xfffffffe00000001ull); /* (2^32 - 1)^2 */
    check_isqrt(0xfffffffe00000000ull);
    for (long n = 0; n < SAMPLES; n++) {
        uint64_t v = rnd64() >> (rnd64() % 64);
        check_isqrt(v);
        uint64_t r = ref_isqrt(v);
        check_isqrt(r * r);
        check_isqrt(r * r + 2 * r); /* the largest value with root r */
    }
}

static int ref_normalize3(lux_fixed v[3])
{
    int64_t w[3] = {v[0], v[1], v[2]}, m = 0;
    for (int i = 0; i < 3; i++) { int64_t a = w[i] < 0 ? -w[i] : w[i]; if (a > m) m = a; }
    if (m == 0) return 0;
    int k = 0;
    while ((m << k) < ((int64_t)1 << 29)) k++;
    if ((m >> 30) != 0) k = -1;
    uint64_t ssum = 0;
    for (int i = 0; i < 3; i++) {
        w[i] = k >= 0 ? w[i] * ((int64_t)1 << k) : w[i] / ((int64_t)1 << -k);
        ssum += (uint64_t)(w[i] * w[i]);
    }
    int64_t r = (int64_t)ref_isqrt(ssum);
    if (r == 0) return 0;
    int64_t inv = (((int64_t)1 << 62) + r / 2) / r;
    for (int i = 0; i < 3; i++) v[i] = (lux_fixed)((w[i] * inv + ((int64_t)1 << 45)) >> 46);
    return 1;
}
static void check_normalize(int32_t x, int32_t y, int32_t z)
{
    lux_fixed a[3] = {x, y, z}, b[3] = {x, y, z};
    int ra = lux__fx_normalize3(a), rb = ref_normalize3(b);
    if (ra != rb || a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) fail_msg("normalize3 %d %d %d", x, y, z);
}

static void test_normalize(void **state)
{
    (void)state;
    for (size_t i = 0; i < NEDGES; i++)
        for (size_t j = 0; j < NEDGES; j++)
            for (size_t k = 0; k < NEDGES; k += 3) check_normalize(edges[i], edges[j], edges[k]);
    for (long n = 0; n < SAMPLES / 4; n++) {
        int32_t x = rnd32(), y = rnd32(), z = rnd32();
        check_normalize(x, y, z);
        check_normalize(x >> (n % 31), y >> (n % 29), z >> (n % 23)); /* components of unlike sizes */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_products),
        cmocka_unit_test(test_dots),
        cmocka_unit_test(test_mul_hi_unit),
        cmocka_unit_test(test_div),
        cmocka_unit_test(test_isqrt),
        cmocka_unit_test(test_normalize),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
