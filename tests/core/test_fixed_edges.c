/* Edges of lib/math (a fixed-point review): the Cortex-M0 build of fixed.c and fixed_matrix.c
 * (LUX__MUL_HALVES=1: umulhi32 from halves, the clz search, the split products, the matrix loop
 * without the 64-bit shortcut) compiled into this test under other names and compared bit for bit
 * with the host library's 64-bit build, over edge values and a few million pseudo-random inputs;
 * the split products at the borders of their 32-bit shortcuts; and the documented results at the
 * edges: 0, +-1, INT32_MIN, INT32_MAX, rounding boundaries, the float conversions' NaN, infinities,
 * -0.0, denormals and the values around 32768. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "splitmix.h"

/* ---- the Armv6-M formulation of lib/math, renamed so it links beside the host's ------------- */
#define LUX__MUL_HALVES 1
#include "m0_fixed_names.h"
#define lux__mx_set_column m0_mx_set_column
#define lux__mx_from_wide m0_mx_from_wide
#define lux__mx_from_fixed m0_mx_from_fixed
#define lux__mx_to_fixed m0_mx_to_fixed
#define lux__mx_to_wide m0_mx_to_wide
#define lux__mx_mul m0_mx_mul
#define lux__mx_sums m0_mx_sums
#define lux__mx_apply m0_mx_apply
#define lux__wd_muldiv m0_wd_muldiv
#define lux__wd_mul m0_wd_mul
#define lux__wd_dot3 m0_wd_dot3
#define lux__wd_normalize3 m0_wd_normalize3
#define lux__log2_table m0_log2_table
#define lux__exp2_table m0_exp2_table
#include "math/fixed.c"
#include "math/fixed_matrix.c"
#include "math/fixed_tables.c"
#include "math/convert.h"
#define M0_FIXED_UNNAME
#include "m0_fixed_names.h"
#undef M0_FIXED_UNNAME
#undef lux__mx_set_column
#undef lux__mx_from_wide
#undef lux__mx_from_fixed
#undef lux__mx_to_fixed
#undef lux__mx_to_wide
#undef lux__mx_mul
#undef lux__mx_sums
#undef lux__mx_apply
#undef lux__wd_muldiv
#undef lux__wd_mul
#undef lux__wd_dot3
#undef lux__wd_normalize3

/* ---- the host library's build (liblux.a, 64-bit products) ---------------------------------- */
void lux__divisor_init(lux__divisor *dv, uint32_t d);
uint64_t lux__udiv64_by(uint64_t n, const lux__divisor *dv, uint32_t *rem);
lux_fixed lux__fx_div(lux_fixed a, lux_fixed b);
lux_fixed lux__fx_muldiv(lux_fixed a, lux_fixed b, lux_fixed c);
uint32_t lux__isqrt64(uint64_t v);
int64_t lux__fx_rsqrt_q32(uint64_t q, lux_fixed *len);
lux_fixed lux__fx_sqrt(lux_fixed a);
lux_fixed lux__fx_rsqrt(lux_fixed a);
lux_fixed lux__fx_pow(lux_fixed x, lux_fixed s);
void lux__fx_sincos_deg(lux_fixed degrees, lux_fixed *s, lux_fixed *c);
lux_fixed lux__fx_length3(lux_fixed x, lux_fixed y, lux_fixed z);
int lux__fx_normalize3(lux_fixed v[3]);
void lux__wd_sincos_deg(lux_fixed degrees, lux__wide *s, lux__wide *c);
void lux__mx_from_wide(lux__mat_x *m, const lux__wide w[16]);
void lux__mx_from_fixed(lux__mat_x *m, const lux_fixed x[16]);
void lux__mx_to_fixed(const lux__mat_x *m, lux_fixed x[16]);
void lux__mx_mul(lux__mat_x *out, const lux__mat_x *a, const lux__mat_x *b);
void lux__mx_apply(const lux__mat_x *m, const lux_fixed *v, lux_fixed *out, int n);
void lux__mx_sums(const lux__mat_x *m, const lux_fixed *v, int vfrac, int64_t *s, int n);
lux__wide lux__wd_muldiv(lux__wide a, lux__wide b, lux__wide c);
int lux__wd_normalize3(lux__wide v[3]);

static uint64_t rng_state = 0x0ddba11cafef00d5ull;
static uint64_t rnd64(void) { return splitmix64(&rng_state); }
/* every magnitude and sign, now and then a full word or INT32_MIN */
static int32_t rnd32(void)
{
    uint64_t r = rnd64();
    uint32_t v = (uint32_t)r >> ((r >> 32) % 32);
    if ((r >> 40) % 64 == 0) return (int32_t)0x80000000u;
    if ((r >> 46) % 16 == 0) v = (uint32_t)(r >> 8);
    return (r >> 50) & 1 ? (int32_t)(0u - v) : (int32_t)v;
}
/* near the 32-bit shortcuts' borders: |x| around 2^27 (LUX__FX_SMALL) and 2^16 multiples */
static int32_t rnd_border(void)
{
    static const int32_t base[] = {0x8000000, 0x7ffffff, 0x7ff0000, 0x4000000, 0x10000, 0xffff, 0x2d413cc, 0x5a82799};
    uint64_t r = rnd64();
    int32_t v = base[r % 8] + (int32_t)((r >> 8) % 131072) - 65536;
    return (r >> 30) & 1 ? -v : v;
}
static const int32_t edges[] = {
    0, 1, -1, 2, -2, 0x7fff, 0x8000, -0x8000, 0xffff, 0x10000, 0x10001, -0x10000, -0x10001, 0x7ffffff,
    0x8000000, -0x8000000, -0x8000001, 0x7fffffff, -0x7fffffff, (int32_t)0x80000000u, 0x7fff0000, 0x40000000,
    -0x40000000, 0x2d413cd, 0x16a09e66, 181 * 65536, -181 * 65536, 46341 * 1024,
};
#define NEDGES (sizeof edges / sizeof edges[0])

/* ---- 1. the split products against the 64-bit formulas, at the shortcuts' borders ----------- */
static lux_fixed ref_mul(lux_fixed a, lux_fixed b) { return lux__fx_sat64(((int64_t)a * b + 0x8000) >> 16); }
static lux_fixed ref_dot4(const int32_t v[8])
{
    int64_t p = 0;
    for (int k = 0; k < 8; k += 2) p += (int64_t)v[k] * v[k + 1] >> 2;
    return lux__fx_sat64((p + 0x2000) >> 14);
}
static void check_split(const int32_t v[8])
{
    if (lux__fx_mul_halves(v[0], v[1]) != ref_mul(v[0], v[1])) fail_msg("fx_mul_halves(%d, %d)", v[0], v[1]);
    int32_t v3[8] = {v[0], v[1], v[2], v[3], v[4], v[5], 0, 0};
    if (lux__fx_dot3_halves(v[0], v[1], v[2], v[3], v[4], v[5]) != ref_dot4(v3))
        fail_msg("dot3_halves(%d %d %d %d %d %d)", v[0], v[1], v[2], v[3], v[4], v[5]);
    if (lux__fx_dot4_halves(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]) != ref_dot4(v))
        fail_msg("dot4_halves(%d %d %d %d %d %d %d %d)", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
    uint32_t hi = umulhi32((uint32_t)v[0], (uint32_t)v[1]);
    if (hi != (uint32_t)(((uint64_t)(uint32_t)v[0] * (uint32_t)v[1]) >> 32)) fail_msg("umulhi32 %08x %08x", (uint32_t)v[0], (uint32_t)v[1]);
}

static void test_split_borders(void **state)
{
    (void)state;
    int32_t v[8];
    for (size_t i = 0; i < NEDGES; i++)
        for (size_t j = 0; j < NEDGES; j++) {
            for (int k = 0; k < 8; k++) v[k] = (k & 1) ? edges[j] : edges[i];
            check_split(v);
            for (int k = 0; k < 8; k++) v[k] = (k & 1) ? edges[j] : (k & 2) ? edges[(i + (size_t)k) % NEDGES] : edges[i];
            check_split(v);
        }
    for (long n = 0; n < 3000000; n++) {
        uint64_t r = rnd64();
        for (int k = 0; k < 8; k++) v[k] = (r >> k) & 1 ? rnd_border() : rnd32();
        check_split(v);
    }
}

/* ---- 2. fixed.c and fixed_matrix.c built for Armv6-M give the host's bytes ------------------- */
static void check_div_m0(uint32_t d, uint64_t n)
{
    lux__divisor a, b;
    lux__divisor_init(&a, d);
    m0_divisor_init(&b, d);
    /* the Cortex-M0's reciprocal against its definition, floor((2^64 - 1) / dn) - 2^32 (a 64-bit host
     * divides plainly and keeps no v: LUX__NATIVE_DIV64, lib/math/fixed.h) */
    uint32_t v = (uint32_t)(~(uint64_t)0 / b.dn - ((uint64_t)1 << 32));
    if (a.dn != b.dn || a.shift != b.shift || b.v != v) fail_msg("divisor_init(%u): v %u, Cortex-M0 %u", d, v, b.v);
    uint32_t ra, rb;
    uint64_t qa = lux__udiv64_by(n, &a, &ra), qb = m0_udiv64_by(n, &b, &rb);
    if (qa != n / d || qb != qa || ra != n % d || rb != ra) fail_msg("udiv64_by(%llu, %u)", (unsigned long long)n, d);
}

static void check_vec_m0(int32_t x, int32_t y, int32_t z)
{
    if (lux__fx_length3(x, y, z) != m0_fx_length3(x, y, z)) fail_msg("length3(%d %d %d)", x, y, z);
    lux_fixed a[3] = {x, y, z}, b[3] = {x, y, z};
    int ra = lux__fx_normalize3(a), rb = m0_fx_normalize3(b);
    if (ra != rb || memcmp(a, b, sizeof a)) fail_msg("normalize3(%d %d %d)", x, y, z);
    lux__wide wa[3] = {(lux__wide)x * (int64_t)(rnd64() % 70000), y, z}, wb[3];
    memcpy(wb, wa, sizeof wa);
    ra = lux__wd_normalize3(wa);
    rb = m0_wd_normalize3(wb);
    if (ra != rb || memcmp(wa, wb, sizeof wa)) fail_msg("wd_normalize3(%d %d %d)", x, y, z);
    uint64_t q = lux__fx_sumsq3(x, y, z);
    if (q) {
        lux_fixed la, lb;
        int64_t ya = lux__fx_rsqrt_q32(q, &la), yb = m0_fx_rsqrt_q32(q, &lb);
        if (ya != yb || la != lb) fail_msg("rsqrt_q32(%llu)", (unsigned long long)q);
    }
    if (lux__isqrt64(q) != m0_isqrt64(q)) fail_msg("isqrt64(%llu)", (unsigned long long)q);
}

static void check_scalar_m0(int32_t a, int32_t b)
{
    if (lux__fx_sqrt(a) != m0_fx_sqrt(a) || lux__fx_rsqrt(a) != m0_fx_rsqrt(a)) fail_msg("sqrt/rsqrt(%d)", a);
    if (lux__fx_div(a, b) != m0_fx_div(a, b) || lux__fx_muldiv(a, b, a ^ b) != m0_fx_muldiv(a, b, a ^ b)) fail_msg("div(%d, %d)", a, b);
    lux_fixed s = (lux_fixed)((uint32_t)b % (128u * 65536u + 1u));
    if (lux__fx_pow(a, s) != m0_fx_pow(a, s)) fail_msg("pow(%d, %d)", a, s);
    lux_fixed s1, c1, s2, c2;
    lux__fx_sincos_deg(a, &s1, &c1);
    m0_fx_sincos_deg(a, &s2, &c2);
    if (s1 != s2 || c1 != c2) fail_msg("sincos(%d)", a);
}

static void check_matrix_m0(void)
{
    lux__wide w[16];
    lux_fixed x[16], v[4], oa[4], ob[4];
    for (int k = 0; k < 16; k++) {
        uint64_t r = rnd64();
        w[k] = r % 5 == 0 ? 0 : (lux__wide)rnd32() * (lux__wide)((r >> 8) % 65536 + 1);
        x[k] = r % 7 == 0 ? 0 : rnd32();
    }
    lux__mat_x ma, mb, pa, pb;
    lux__mx_from_wide(&ma, w);
    m0_mx_from_wide(&mb, w);
    if (memcmp(&ma, &mb, sizeof ma)) fail_msg("mx_from_wide");
    lux__mat_x xa, xb;
    lux__mx_from_fixed(&xa, x);
    m0_mx_from_fixed(&xb, x);
    if (memcmp(&xa, &xb, sizeof xa)) fail_msg("mx_from_fixed");
    lux__mx_mul(&pa, &ma, &xa);
    m0_mx_mul(&pb, &mb, &xb);
    if (memcmp(&pa, &pb, sizeof pa)) fail_msg("mx_mul");
    for (int k = 0; k < 4; k++) { uint64_t r = rnd64(); v[k] = r % 3 ? rnd32() : r % 2 ? LUX_FIXED_ONE : 0; }
    for (int n = 3; n <= 4; n++) {
        const lux__mat_x *ms[3] = {&ma, &xa, &pa};
        for (int i = 0; i < 3; i++) {
            lux__mx_apply(ms[i], v, oa, n);
            m0_mx_apply(ms[i], v, ob, n);
            if (memcmp(oa, ob, (size_t)n * sizeof oa[0])) fail_msg("mx_apply n=%d", n);
            /* the sums for positions with more fraction bits (a float's), w = 1 among them */
            int vfrac = 16 + (int)(rnd64() % 15);
            lux_fixed vf[4] = {v[0], v[1], v[2], rnd64() % 2 ? (lux_fixed)1 << vfrac : v[3]};
            int64_t sa[4], sb[4];
            lux__mx_sums(ms[i], vf, vfrac, sa, n);
            m0_mx_sums(ms[i], vf, vfrac, sb, n);
            if (memcmp(sa, sb, (size_t)n * sizeof sa[0])) fail_msg("mx_sums n=%d vfrac=%d", n, vfrac);
        }
    }
    lux__mx_to_fixed(&pa, x);
    lux_fixed y[16];
    m0_mx_to_fixed(&pb, y);
    if (memcmp(x, y, sizeof x)) fail_msg("mx_to_fixed");
    lux__wide a = w[0], b = w[1], c = (lux__wide)rnd32() * (lux__wide)(rnd64() % 4096);
    if (lux__wd_muldiv(a, b, c) != m0_wd_muldiv(a, b, c)) fail_msg("wd_muldiv");
}

static void test_m0_build_same_bytes(void **state)
{
    (void)state;
    static const uint64_t ns[] = {0, 1, 0xffffffffu, 0x100000000ull, 0x7fffffffffffffffull, 0x8000000000000000ull,
                                  0xffffffffffffffffull, 0xfffffffe00000001ull};
    for (int sh = 0; sh < 32; sh++) /* around every power of two, where the reciprocal's seed is worst */
        for (uint32_t k = 0; k < 64; k++) {
            uint32_t p = (uint32_t)1 << sh;
            for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++) {
                check_div_m0(p + k, ns[i]);
                if (p > k) check_div_m0(p - k, ns[i]);
            }
        }
    check_div_m0(0xffffffffu, ~(uint64_t)0);
    for (size_t i = 0; i < NEDGES; i++)
        for (size_t j = 0; j < NEDGES; j++) {
            check_scalar_m0(edges[i], edges[j]);
            for (size_t k = 0; k < NEDGES; k += 3) check_vec_m0(edges[i], edges[j], edges[k]);
        }
    for (long n = 0; n < 1000000; n++) {
        uint64_t r = rnd64();
        uint32_t d = (uint32_t)rnd64() >> (r % 32);
        if (d) check_div_m0(d, rnd64() >> ((r >> 8) % 64));
        check_scalar_m0(rnd32(), rnd32());
        check_vec_m0(rnd32(), rnd32() >> (r % 20), rnd32() >> ((r >> 5) % 31));
        if (n % 8 == 0) check_matrix_m0();
    }
}

/* ---- 3. documented results at the edges ----------------------------------------------------- */
static void test_conversion_edges(void **state)
{
    (void)state;
    const float big = 32767.998046875f; /* the largest float below 32768 */
    assert_int_equal(lux__float_to_fixed(big), 2147483520);
    assert_int_equal(lux__float_to_fixed(-big), -2147483520);
    assert_int_equal(lux__float_to_fixed(32768.0f), INT32_MAX);
    assert_int_equal(lux__float_to_fixed(-32768.0f), -INT32_MAX);
    assert_int_equal(lux__float_to_fixed(1e30f), INT32_MAX);
    assert_int_equal(lux__float_to_fixed(-1e30f), -INT32_MAX);
    assert_int_equal(lux__float_to_fixed(INFINITY), INT32_MAX);
    assert_int_equal(lux__float_to_fixed(-INFINITY), -INT32_MAX);
    assert_int_equal(lux__float_to_fixed(NAN), 0);
    assert_int_equal(lux__float_to_fixed(-NAN), 0);
    assert_int_equal(lux__float_to_fixed(-0.0f), 0);
    assert_int_equal(lux__float_to_fixed(1e-40f), 0); /* a denormal */
    assert_int_equal(lux__float_to_fixed(-1e-40f), 0);
    assert_int_equal(lux__float_to_fixed(0.5f / 65536), 0);    /* ties to even: 0.5 ulp */
    assert_int_equal(lux__float_to_fixed(1.5f / 65536), 2);
    assert_int_equal(lux__float_to_fixed(-1.5f / 65536), -2);
    assert_int_equal(lux__float_to_fixed(0.75f / 65536), 1);
    assert_int_equal(lux__float_to_fixed(1.0f), LUX_FIXED_ONE);
    assert_int_equal(lux__float_to_fixed(-1.0f), -LUX_FIXED_ONE);
    assert_true(lux__float_to_wide(big) == (int64_t)2147483520 * 16384);
    assert_true(lux__float_to_wide(32768.0f) == (int64_t)INT32_MAX * 16384);
    assert_true(lux__float_to_wide(-INFINITY) == -(int64_t)INT32_MAX * 16384);
    assert_true(lux__float_to_wide(NAN) == 0 && lux__float_to_wide(-0.0f) == 0);
    assert_true(lux__float_to_wide(1.0f / 1073741824.0f) == 1);
    /* every float in [-2, 2] at 1/4 of an ulp of S15.16 steps: rounded to nearest, even on ties */
    for (int32_t i = -8 * 65536; i <= 8 * 65536; i++) {
        float f = (float)i / 262144.0f;
        if (lux__float_to_fixed(f) != (lux_fixed)nearbyint((double)i / 4.0)) fail_msg("float_to_fixed(%.9g)", (double)f);
    }
}

static void test_scalar_edges(void **state)
{
    (void)state;
    /* sums and products saturate to +-INT32_MAX; INT32_MIN never comes out */
    assert_int_equal(lux__fx_add(INT32_MIN, 0), -INT32_MAX);
    assert_int_equal(lux__fx_add(INT32_MIN, -1), -INT32_MAX);
    assert_int_equal(lux__fx_sub(0, INT32_MIN), INT32_MAX);
    assert_int_equal(lux__fx_sub(-1, INT32_MAX), -INT32_MAX);
    assert_int_equal(lux__fx_add(INT32_MAX, 1), INT32_MAX);
    assert_int_equal(lux__fx_mul(INT32_MIN, INT32_MIN), INT32_MAX);
    assert_int_equal(lux__fx_mul(INT32_MIN, 65536), -INT32_MAX);
    assert_int_equal(lux__fx_mul(-1, 32768), 0);  /* -0.5 ulp: ties up */
    assert_int_equal(lux__fx_mul(1, 32768), 1);   /* +0.5 ulp: ties up */
    assert_int_equal(lux__fx_dot3(INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN), INT32_MAX);
    assert_int_equal(lux__fx_dot4(INT32_MIN, INT32_MAX, INT32_MIN, INT32_MAX, INT32_MIN, INT32_MAX, INT32_MIN, INT32_MAX), -INT32_MAX);
    assert_int_equal(lux__fx_div(INT32_MIN, -1), INT32_MAX);
    assert_int_equal(lux__fx_div(INT32_MIN, 0), -INT32_MAX);
    assert_int_equal(lux__fx_div(1, INT32_MIN), 0);
    assert_int_equal(lux__fx_muldiv(INT32_MIN, INT32_MIN, 1), INT32_MAX);
    assert_int_equal(lux__fx_muldiv(INT32_MIN, INT32_MIN, INT32_MIN), -INT32_MAX);
    assert_int_equal(lux__fx_muldiv(0, INT32_MIN, 0), 0);
    /* square roots: exact rounding at the ends of the range */
    assert_int_equal(lux__fx_sqrt(1), 256);
    assert_int_equal(lux__fx_sqrt(INT32_MAX), 11863283); /* sqrt(2^47 - 2^16) = 11863282.6 */
    assert_int_equal(lux__fx_sqrt(INT32_MIN), 0);
    /* 1 / sqrt(2^-16) = 256: relative error under 2^-23 (rsqrt_q32's Newton steps end below) */
    assert_true(lux__fx_rsqrt(1) >= 16777216 - 2 && lux__fx_rsqrt(1) <= 16777216);
    assert_int_equal(lux__fx_rsqrt(0), INT32_MAX);
    assert_int_equal(lux__fx_rsqrt(INT32_MIN), INT32_MAX);
    assert_int_equal(lux__fx_rsqrt(LUX_FIXED_ONE), LUX_FIXED_ONE);
    assert_int_equal(lux__fx_rsqrt(4 * LUX_FIXED_ONE), LUX_FIXED_ONE / 2);
    assert_int_equal(lux__fx_length3(INT32_MIN, 0, 0), INT32_MAX); /* 32768 saturates */
    assert_int_equal(lux__fx_length3(0, 0, -INT32_MAX), INT32_MAX);
    assert_int_equal(lux__fx_length3(-1, 0, 0), 1);
    assert_int_equal(lux__fx_length3(0, 0, 0), 0);
    lux_fixed len;
    /* 2^46 / sqrt(q) within 2^-23 relative (from below), the length rounded */
    int64_t y = lux__fx_rsqrt_q32(1, &len);
    assert_true(y <= (int64_t)1 << 46 && y >= ((int64_t)1 << 46) - ((int64_t)1 << 23) && len == 1);
    y = lux__fx_rsqrt_q32(~(uint64_t)0, &len);
    assert_true(y == 16384 && len == INT32_MAX);
    y = lux__fx_rsqrt_q32((uint64_t)1 << 32, &len);
    assert_true(y <= (int64_t)1 << 30 && y >= ((int64_t)1 << 30) - 128 && len == LUX_FIXED_ONE);
    /* powers: 0^0 = 1, 1^s = 1, saturation, tiny results round to 0 */
    assert_int_equal(lux__fx_pow(INT32_MIN, LUX_FX(2.0)), 0);
    assert_int_equal(lux__fx_pow(1, 0), LUX_FIXED_ONE);
    assert_int_equal(lux__fx_pow(LUX_FIXED_ONE, LUX_FX(128.0)), LUX_FIXED_ONE);
    /* bases above 2 keep 17 bits in log2 (x >> e): x^1 = x only to 2^-16 relative there */
    assert_true(fabs((double)lux__fx_pow(INT32_MAX, LUX_FX(1.0)) / INT32_MAX - 1) < 1.0 / 65536);
    assert_int_equal(lux__fx_pow(LUX_FX(1.5), LUX_FX(1.0)), LUX_FX(1.5));
    assert_int_equal(lux__fx_pow(INT32_MAX, LUX_FX(128.0)), INT32_MAX);
    assert_int_equal(lux__fx_pow(1, LUX_FX(128.0)), 0);
    assert_int_equal(lux__fx_pow(LUX_FX(0.5), LUX_FX(16.0)), 1);  /* 2^-16 */
    assert_int_equal(lux__fx_pow(LUX_FX(0.5), LUX_FX(18.0)), 0);  /* 2^-18 */
    assert_int_equal(lux__fx_pow(LUX_FX(2.0), LUX_FX(14.0)), 16384 * 65536);
    /* sin and cos: exact at the quadrants for any representation of them, INT32_MIN included */
    static const int32_t quads[] = {0, 90, 180, 270, 360, -90, -180, -270, -360, 720, 32760, -32760};
    for (size_t i = 0; i < sizeof quads / sizeof quads[0]; i++) {
        lux_fixed s, c;
        lux__fx_sincos_deg(quads[i] * 65536, &s, &c);
        int q = ((quads[i] % 360) + 360) % 360 / 90;
        static const int32_t ws[4] = {0, 65536, 0, -65536}, wc[4] = {65536, 0, -65536, 0};
        if (s != ws[q] || c != wc[q]) fail_msg("sincos(%d) = %d %d", quads[i], s, c);
    }
    lux_fixed s1, c1, s2, c2;
    lux__fx_sincos_deg(INT32_MIN, &s1, &c1);
    lux__fx_sincos_deg(INT32_MIN + 360 * 65536, &s2, &c2);
    assert_true(s1 == s2 && c1 == c2);
}

/* Unit vectors: each component of v and of -v within half an ulp of the exact quotient (plus
 * 2^-10 ulp for the floored root and the rounded reciprocal), as the + 2^45 of lux__fx_normalize3
 * asks for; so (0, 0, -1) normalises to (0, 0, -1). (It found lib/math/fixed.c dividing p + 2^45
 * by 2^46, which truncates toward zero: a negative component came out up to 1.5 ulp high, (0, 0,
 * -1) as (0, 0, -65535).) */
static void check_unit(int32_t x, int32_t y, int32_t z)
{
    lux_fixed v[3] = {x, y, z}, n[3] = {(lux_fixed)(0u - (uint32_t)x), (lux_fixed)(0u - (uint32_t)y), (lux_fixed)(0u - (uint32_t)z)};
    if (!lux__fx_normalize3(v)) return;
    assert_true(lux__fx_normalize3(n));
    double l = sqrt((double)x * x + (double)y * y + (double)z * z);
    const int32_t in[3] = {x, y, z};
    for (int k = 0; k < 3; k++) {
        double want = in[k] / l * 65536.0;
        if (fabs(v[k] - want) > 0.5 + 1.0 / 1024) fail_msg("normalize3(%d %d %d)[%d] = %d, want %.4f", x, y, z, k, v[k], want);
        if (fabs(n[k] + want) > 0.5 + 1.0 / 1024) fail_msg("normalize3(-(%d %d %d))[%d] = %d, want %.4f", x, y, z, k, n[k], -want);
    }
}

static void test_normalize_rounding(void **state)
{
    (void)state;
    lux_fixed v[3] = {0, 0, -LUX_FIXED_ONE};
    assert_true(lux__fx_normalize3(v));
    if (v[0] != 0 || v[1] != 0 || v[2] != -LUX_FIXED_ONE) fail_msg("normalize3(0, 0, -1) = (%d, %d, %d)", v[0], v[1], v[2]);
    for (size_t i = 0; i < NEDGES; i++)
        for (size_t j = 0; j < NEDGES; j++)
            if (edges[i] != INT32_MIN && edges[j] != INT32_MIN) check_unit(edges[i], edges[j], 3);
    for (long n = 0; n < 200000; n++) {
        int32_t x = rnd32(), y = rnd32(), z = rnd32();
        if (x == INT32_MIN || y == INT32_MIN || z == INT32_MIN) continue;
        check_unit(x, y >> (n % 24), z >> (n % 17));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_split_borders),
        cmocka_unit_test(test_m0_build_same_bytes),
        cmocka_unit_test(test_conversion_edges),
        cmocka_unit_test(test_scalar_edges),
        cmocka_unit_test(test_normalize_rounding),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
