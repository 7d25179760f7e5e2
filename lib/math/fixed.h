/* Fixed-point arithmetic of the fixed pipeline: S15.16 values (lux_fixed), integer code only.
 *
 * Rounding: every operation rounds to nearest unless its comment says otherwise (ties: up for
 * the products and dot products, away from zero for the divisions lux__fx_div, lux__fx_muldiv and
 * lux__wd_muldiv; lux__fx_lerp truncates toward zero), and saturates to [INT32_MIN + 1, INT32_MAX] instead of wrapping, so an out-of-range intermediate
 * becomes a large value, never a sign flip. Products and quotients use 64-bit intermediates. */
#ifndef LUX_MATH_FIXED_H
#define LUX_MATH_FIXED_H

#include <stdint.h>
#include "lux/lux.h"
#include "lux_compiler.h"

#define LUX__FX_MAX ((lux_fixed)INT32_MAX)
#define LUX__FX_MIN ((lux_fixed)(-INT32_MAX))

extern const uint32_t lux__log2_table[66];
extern const uint32_t lux__exp2_table[34];

static inline lux_fixed lux__fx_sat64(int64_t v)
{
    if (v > INT32_MAX) return LUX__FX_MAX;
    if (v < -INT32_MAX) return LUX__FX_MIN;
    return (lux_fixed)v;
}

/* a + b and a - b, saturated as lux__fx_sat64 of the 64-bit sum (INT32_MIN too becomes
 * LUX__FX_MIN): with the overflow flag a 32-bit core needs no 64-bit sum and compare (about half
 * the code of each of the many sums of the lighting templates). Under -Os one copy each, called:
 * gcc inlines them where it sees few callers, and inlined into the lighting loop they cost it
 * 190 bytes of the 16 KB lighting core. */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
#define LUX__FX_SUM_INLINE __attribute__((noinline, unused)) static
#else
#define LUX__FX_SUM_INLINE static inline
#endif
LUX__FX_SUM_INLINE lux_fixed lux__fx_add(lux_fixed a, lux_fixed b)
{
#if defined(__GNUC__)
    int32_t r;
    if (__builtin_add_overflow(a, b, &r)) return a < 0 ? LUX__FX_MIN : LUX__FX_MAX;
    return r == INT32_MIN ? LUX__FX_MIN : r;
#else
    return lux__fx_sat64((int64_t)a + b);
#endif
}
LUX__FX_SUM_INLINE lux_fixed lux__fx_sub(lux_fixed a, lux_fixed b)
{
#if defined(__GNUC__)
    int32_t r;
    if (__builtin_sub_overflow(a, b, &r)) return a < 0 ? LUX__FX_MIN : LUX__FX_MAX;
    return r == INT32_MIN ? LUX__FX_MIN : r;
#else
    return lux__fx_sat64((int64_t)a - b);
#endif
}

/* Exact 32 x 32 -> 64-bit products. Armv6-M (Cortex-M0, M0+) and Armv8-M baseline multiply only
 * 32 x 32 -> 32, so gcc turns (int64_t)a * b into a call of libgcc's 64 x 64 __aeabi_lmul; four
 * 16 x 16 products give the very same bits inline. The _halves forms are compiled everywhere so
 * the host tests can check them against the plain 64-bit product. */
/* gcc at -Os keeps the split products out of line (a call and the 64-bit sum through memory per
 * product); forced inline (LUX__ALWAYS_INLINE) they stay in registers. */

/* (overridable, -DLUX__MUL_HALVES=1, so a host build can run and check the Armv6-M paths) */
#ifndef LUX__MUL_HALVES
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define LUX__MUL_HALVES 1
#else
#define LUX__MUL_HALVES 0
#endif
#endif

/* Each of the four half products fits a 32-bit word; the two middle ones are added to the low
 * word shifted by 16, their carries and high halves to the high word: all in 32-bit words, which
 * gcc -Os keeps in registers (24 Cortex-M0 instructions, not 35 through 64-bit sums). */
LUX__ALWAYS_INLINE uint64_t lux__mulu32_halves(uint32_t a, uint32_t b)
{
    uint32_t ah = a >> 16, al = a & 0xffffu, bh = b >> 16, bl = b & 0xffffu;
    uint32_t lo = al * bl, m1 = ah * bl, m2 = al * bh, hi = ah * bh;
    uint32_t l1 = lo + (m1 << 16);
    hi += (m1 >> 16) + (l1 < lo);
    uint32_t l2 = l1 + (m2 << 16);
    hi += (m2 >> 16) + (l2 < l1);
    return ((uint64_t)hi << 32) | l2;
}
/* a signed times b unsigned: ah (signed, |ah| <= 2^15) times a 16-bit half fits an int32 */
LUX__ALWAYS_INLINE int64_t lux__mulsu32_halves(int32_t a, uint32_t b)
{
    int32_t ah = a >> 16;
    uint32_t al = (uint32_t)a & 0xffffu, bh = b >> 16, bl = b & 0xffffu;
    uint32_t lo = al * bl, m2 = al * bh; /* m2 < 2^32, unsigned */
    int32_t m1 = ah * (int32_t)bl, hi = ah * (int32_t)bh;
    uint32_t l1 = lo + ((uint32_t)m1 << 16);
    hi += (m1 >> 16) + (int32_t)(l1 < lo);
    uint32_t l2 = l1 + (m2 << 16);
    hi += (int32_t)(m2 >> 16) + (int32_t)(l2 < l1);
    return (int64_t)(((uint64_t)(uint32_t)hi << 32) | l2); /* modulo 2^64, as gcc and clang convert */
}
/* a b as its high (signed) and low words */
LUX__ALWAYS_INLINE void lux__muls32_words(int32_t a, int32_t b, int32_t *hi_out, uint32_t *lo_out)
{
    int32_t ah = a >> 16, bh = b >> 16;
    uint32_t al = (uint32_t)a & 0xffffu, bl = (uint32_t)b & 0xffffu;
    uint32_t lo = al * bl;
    int32_t m1 = ah * (int32_t)bl, m2 = (int32_t)al * bh, hi = ah * bh;
    uint32_t l1 = lo + ((uint32_t)m1 << 16);
    hi += (m1 >> 16) + (int32_t)(l1 < lo);
    uint32_t l2 = l1 + ((uint32_t)m2 << 16);
    hi += (m2 >> 16) + (int32_t)(l2 < l1);
    *hi_out = hi;
    *lo_out = l2;
}
LUX__ALWAYS_INLINE int64_t lux__muls32_halves(int32_t a, int32_t b)
{
    int32_t hi;
    uint32_t lo;
    lux__muls32_words(a, b, &hi, &lo);
    return (int64_t)(((uint64_t)(uint32_t)hi << 32) | lo);
}
#if LUX__MUL_HALVES
#define lux__mulu32(a, b) lux__mulu32_halves(a, b)
#define lux__mulsu32(a, b) lux__mulsu32_halves(a, b)
#define lux__muls32(a, b) lux__muls32_halves(a, b)
#else
static inline uint64_t lux__mulu32(uint32_t a, uint32_t b) { return (uint64_t)a * b; }
static inline int64_t lux__mulsu32(int32_t a, uint32_t b) { return (int64_t)a * b; }
static inline int64_t lux__muls32(int32_t a, int32_t b) { return (int64_t)a * b; }
#endif

/* Leading zeros of x != 0. Armv6-M has no CLZ instruction (gcc calls libgcc's __clzsi2): a binary
 * search of five steps is cheaper than the call. Each step tests the top bits by a shift that
 * sets the flags (x < 2^16 would load the constant first: two instructions more a step). */
LUX__ALWAYS_INLINE int lux__clz32_search(uint32_t x)
{
    int n = 0;
    uint32_t t;
    t = x >> 16; if (!t) { n += 16; x <<= 16; }
    t = x >> 24; if (!t) { n += 8; x <<= 8; }
    t = x >> 28; if (!t) { n += 4; x <<= 4; }
    t = x >> 30; if (!t) { n += 2; x <<= 2; }
    return n + (int)(~x >> 31);
}
LUX__ALWAYS_INLINE int lux__clz32(uint32_t x)
{
#if defined(__GNUC__) && !LUX__MUL_HALVES
    return __builtin_clz(x);
#else
    return lux__clz32_search(x);
#endif
}
/* Reciprocals without a divider (a __udivsi3 call is about 80 Cortex-M0 instructions). Newton's
 * r += r e / 2^30 (e = n - r qs) twice from a linear seed of 1 / x on [1, 2] (24/17 - 8/17 x,
 * within 1/17; the error squares to 2^-8, then 2^-16): n / qs within a unit or two for qs in
 * 2^15 .. 2^17 and n = 2^30 (+ qs / 2). r <= 2^15 + 2^11, so r qs and n stay below 2^31 and
 * |e| < 2^27; r (e >> 11) is below 2^31. */
#if LUX__MUL_HALVES
LUX__ALWAYS_INLINE int32_t lux__recip_newton(uint32_t qs, uint32_t n)
{
    uint32_t qn = qs < 0x10000u ? qs << 1 : qs;            /* 2^16 .. 2^17 */
    int32_t r = (int32_t)(23130u - ((qn * 7710u) >> 16)); /* 2^30 / qn, within 1/17 */
    if (qs < 0x10000u) r *= 2;                             /* 2^30 / qs */
    int32_t e = (int32_t)(n - (uint32_t)r * qs);
    r += (r * (e >> 11)) >> 19;
    e = (int32_t)(n - (uint32_t)r * qs);
    r += (r * (e >> 11)) >> 19;
    return r;
}

/* floor(n / q) from an estimate r within a few units of it (r q and n below 2^31) */
LUX__ALWAYS_INLINE uint32_t lux__recip_exact(int32_t r, uint32_t q, uint32_t n)
{
    int32_t rem = (int32_t)(n - (uint32_t)r * q);
    while (rem < 0) { r--; rem += (int32_t)q; }
    while (rem >= (int32_t)q) { r++; rem -= (int32_t)q; }
    return (uint32_t)r;
}
#endif
/* floor(2^30 / q) for q in 2^15 .. 2^16, exact on every core */
LUX__ALWAYS_INLINE uint32_t lux__recip30(uint32_t q)
{
#if LUX__MUL_HALVES
    return lux__recip_exact(lux__recip_newton(q, (uint32_t)1 << 30), q, (uint32_t)1 << 30);
#else
    return ((uint32_t)1 << 30) / q;
#endif
}

/* Bits of x (0 for 0): from the words' leading zeros, not libgcc's __clzdi2 where there is no
 * count instruction. */
static inline int lux__bit_length64(uint64_t x)
{
    uint32_t hi = (uint32_t)(x >> 32), lo = (uint32_t)x;
    if (hi) return 64 - lux__clz32(hi);
    return lo ? 32 - lux__clz32(lo) : 0;
}

/* 64-bit quotients by 32-bit divisors through a reciprocal (Moller and Granlund, "Improved
 * division by invariant integers", IEEE Trans. Computers 60(2), 2011): a 32-bit core has no 64-bit
 * divider, and libgcc's __divdi3 costs about a thousand Cortex-M0 instructions; this is one
 * reciprocal (a cubic seed, two Newton steps) and two multiply-and-correct steps, the same bits.
 * It serves divisors used more than once (projection, perspective weights): for a single quotient
 * libgcc's __udivmoddi4 measured cheaper on the Cortex-M0 bunny (59.24 M against 59.56 M
 * instructions per frame), so single divisions stay plain `/`. */
/* 64-bit hosts divide 64 by 32 bits in an instruction, which there costs less than the reciprocal
 * (fixed S2 12% faster on x86-64): lux__divisor_init and lux__udiv64_by then divide plainly, the
 * same quotients (v is 0). Not where the Armv6-M forms are asked for (LUX__MUL_HALVES), so the
 * host's test of the Cortex-M0 build (tests/core/test_fixed_edges.c) still runs the reciprocals. */
/* LUX__REGS64: 64-bit registers, where a 64-bit shift by a variable is one instruction (on 32-bit
 * cores a libgcc call or a branchy sequence, so such code works in words there) */
#if !LUX__MUL_HALVES && (defined(__x86_64__) || defined(__aarch64__))
#define LUX__REGS64 1
#else
#define LUX__REGS64 0
#endif
#ifndef LUX__NATIVE_DIV64
#define LUX__NATIVE_DIV64 LUX__REGS64
#endif
/* A divisor d > 0 made ready: dn = d << shift has its top bit set, v = floor((2^64 - 1) / dn) - 2^32. */
typedef struct lux__divisor {
    uint32_t dn, v;
    int shift;
} lux__divisor;
void lux__divisor_init(lux__divisor *dv, uint32_t d);
/* (u1 2^32 + u0) / dn for u1 < dn: the quotient, and the remainder in *r (the paper's Algorithm 4) */
LUX__ALWAYS_INLINE uint32_t lux__div_2by1(const lux__divisor *dv, uint32_t u1, uint32_t u0, uint32_t *r)
{
    uint64_t q = lux__mulu32(dv->v, u1) + ((uint64_t)(u1 + 1) << 32) + u0; /* modulo 2^64 */
    uint32_t q1 = (uint32_t)(q >> 32), q0 = (uint32_t)q;
    uint32_t rem = u0 - q1 * dv->dn;
    if (rem > q0) { q1--; rem += dv->dn; }
    if (rem >= dv->dn) { q1++; rem -= dv->dn; }
    *r = rem;
    return q1;
}
/* floor(n / d) for the divisor d of dv; the remainder in *rem when rem is not NULL */
uint64_t lux__udiv64_by(uint64_t n, const lux__divisor *dv, uint32_t *rem);
/* n / d for d > 0, truncated toward zero as C's division, and the plain forms of both */
static inline int64_t lux__sdiv64_by(int64_t n, const lux__divisor *dv)
{
    uint64_t q = lux__udiv64_by(n < 0 ? (uint64_t)0 - (uint64_t)n : (uint64_t)n, dv, 0);
    return (int64_t)(n < 0 ? (uint64_t)0 - q : q); /* modulo 2^64, as gcc and clang convert */
}
/* Sums of products kept split as a b = (H 2^16 + M) 2^16 + L (H = ah bh, M = ah bl + al bh,
 * L = al bl): a rounding shift by 16 or more of the sum then needs no 64-bit shift of the whole,
 * since only L has bits below 2^16. Always inlined: the sums stay in registers. */
LUX__ALWAYS_INLINE void lux__prods_add(int64_t *hm, uint32_t *l, int32_t a, int32_t b,
                                                                 int lshift)
{
    int32_t ah = a >> 16, bh = b >> 16;
    uint32_t al = (uint32_t)a & 0xffffu, bl = (uint32_t)b & 0xffffu;
    *hm += (int64_t)(ah * bh) * 65536 + (ah * (int32_t)bl) + ((int32_t)al * bh);
    *l += (al * bl) >> lshift;
}

/* The same split in 32-bit words when every operand is under 2^27 in magnitude (S15.16 values
 * under 2048, as a vertex and its matrices usually are): |ah| <= 2^11, so each M is under 2^28 and
 * four of them under 2^30; H sums stay under 2^24. LUX__FX_SMALL(x) is under 2^28 exactly then, so
 * one test of the operands' OR covers them all. */
#define LUX__FX_SMALL(x) ((uint32_t)(x) + 0x8000000u)
#define LUX__FX_SMALL_ALL(u) ((u) < 0x10000000u)
LUX__ALWAYS_INLINE void lux__prods_add32(int32_t *h, int32_t *m, uint32_t *l, int32_t a, int32_t b, int lshift)
{
    int32_t ah = a >> 16, bh = b >> 16;
    int32_t al = (int32_t)((uint32_t)a & 0xffffu), bl = (int32_t)((uint32_t)b & 0xffffu);
    *h += ah * bh;
    *m += ah * bl + al * bh;
    *l += ((uint32_t)al * (uint32_t)bl) >> lshift;
}
/* v + 2^14 as a word: under 2^15 exactly when v is in [-2^14, 2^14); or'ed over several values,
 * under 2^15 when all of them are (one compare for all, LUX__FITS14) */
#define LUX__BIAS14(v) ((uint32_t)(v) + 0x4000u)
#define LUX__FITS14(u) ((u) < 0x8000u)
/* h 2^16 + m + low when that cannot leave (-2^31, 2^31): |h| < 2^14, |m| < 2^30, low < 2^18 */
#define LUX__FX_SPLIT_FITS(h) LUX__FITS14(LUX__BIAS14(h))

/* a * b, rounded, saturated. */
static inline lux_fixed lux__fx_mul_halves(lux_fixed a, lux_fixed b)
{
    /* (a b + 2^15) >> 16 = H 2^16 + M + ((L + 2^15) >> 16) exactly; L + 2^15 < 2^32 */
    if (LUX__FX_SMALL_ALL(LUX__FX_SMALL(a) | LUX__FX_SMALL(b))) {
        int32_t h = 0, m = 0;
        uint32_t l = 0;
        lux__prods_add32(&h, &m, &l, a, b, 0);
        if (LUX__FX_SPLIT_FITS(h)) return h * 65536 + m + (int32_t)((l + 0x8000u) >> 16);
    }
    int64_t hm = 0;
    uint32_t l = 0;
    lux__prods_add(&hm, &l, a, b, 0);
    return lux__fx_sat64(hm + ((l + 0x8000u) >> 16));
}
static inline lux_fixed lux__fx_mul(lux_fixed a, lux_fixed b)
{
#if LUX__MUL_HALVES
    return lux__fx_mul_halves(a, b);
#else
    int64_t p = (int64_t)a * b;
    return lux__fx_sat64((p + 0x8000) >> 16);
#endif
}

/* Sum of three (four) products with one rounding (dot products keep their low bits). Each product
 * is taken down 2 bits first, so four of the largest (2^62 each) cannot overflow 64 bits; the 2
 * bits are 2^14 times finer than the result's last bit. (>> on a negative value is arithmetic, as
 * every compiler lux supports does it: gcc, clang, arm-none-eabi, riscv.) Split form: each
 * product >> 2 is H 2^30 + M 2^14 + (L >> 2), and four L >> 2 plus 2^13 stay under 2^32. */
/* (kept apart from dot4 with a zero fourth term: 0.5% fewer Cortex-M0 instructions per bunny
 * frame and 200 bytes less) */
/* the plain 64-bit form (one instruction a product where the core has it) */
static inline lux_fixed lux__fx_dot3_64(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                        lux_fixed b2)
{
    int64_t p = ((int64_t)a0 * b0 >> 2) + ((int64_t)a1 * b1 >> 2) + ((int64_t)a2 * b2 >> 2);
    return lux__fx_sat64((p + 0x2000) >> 14);
}
/* dot3_halves' fallback for operands of 2048 and more (rare): the plain form, libgcc's products on
 * a Cortex-M0, which take the least code; apart (never inlined), so that dot3_halves' common paths
 * keep their registers (with it inline gcc -Os splits every operand before the test and spills) */
#if defined(__GNUC__)
__attribute__((noinline, unused))
#endif
static lux_fixed lux__fx_dot3_wide(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2, lux_fixed b2)
{
    return lux__fx_dot3_64(a0, b0, a1, b1, a2, b2);
}
/* Operands under 2 in magnitude (unit vectors, colours: most of the lighting's dot products) in
 * two products each: with b = bh 2^14 + bl (bl the low 14 bits), a bl is under 2^31 and a bh under
 * 2^20, and floor(a b / 4) = a bh 2^12 + floor(a bl / 4). With H the sum of the a bh (under
 * 3 2^20) and L that of the floors (under 3 2^29), the result floor((H 2^12 + L + 2^13) / 2^14) is
 * (H >> 2) + (((H & 3) 2^12 + L + 2^13) >> 14), every term a 32-bit word. */
#define LUX__FX_UNDER2(x) ((uint32_t)(x) + 0x20000u)
#define LUX__FX_UNDER2_ALL(u) ((u) < 0x40000u)
/* dot3_halves for operands not all under 2: under 2^27 in 32-bit words, else the plain form */
static inline lux_fixed lux__fx_dot3_beyond2(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                             lux_fixed b2)
{
    if (!LUX__FX_SMALL_ALL(LUX__FX_SMALL(a0) | LUX__FX_SMALL(b0) | LUX__FX_SMALL(a1) | LUX__FX_SMALL(b1) |
                           LUX__FX_SMALL(a2) | LUX__FX_SMALL(b2)))
        return lux__fx_dot3_wide(a0, b0, a1, b1, a2, b2);
    int32_t h = 0, m = 0;
    uint32_t l = 0x2000u; /* the rounding, added first */
    lux__prods_add32(&h, &m, &l, a0, b0, 2);
    lux__prods_add32(&h, &m, &l, a1, b1, 2);
    lux__prods_add32(&h, &m, &l, a2, b2, 2);
    if (!LUX__FX_SPLIT_FITS(h)) return lux__fx_dot3_wide(a0, b0, a1, b1, a2, b2);
    return h * 65536 + m + (int32_t)(l >> 14);
}
static inline lux_fixed lux__fx_dot3_halves(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                            lux_fixed b2)
{
    if (LUX__FX_UNDER2_ALL(LUX__FX_UNDER2(a0) | LUX__FX_UNDER2(b0) | LUX__FX_UNDER2(a1) | LUX__FX_UNDER2(b1) |
                           LUX__FX_UNDER2(a2) | LUX__FX_UNDER2(b2))) {
        int32_t hs = a0 * (b0 >> 14) + a1 * (b1 >> 14) + a2 * (b2 >> 14);
        int32_t ls = ((a0 * (b0 & 0x3fff)) >> 2) + ((a1 * (b1 & 0x3fff)) >> 2) + ((a2 * (b2 & 0x3fff)) >> 2);
        return (hs >> 2) + ((((hs & 3) << 12) + ls + 0x2000) >> 14);
    }
    return lux__fx_dot3_beyond2(a0, b0, a1, b1, a2, b2);
}
static inline lux_fixed lux__fx_dot4_halves(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                            lux_fixed b2, lux_fixed a3, lux_fixed b3)
{
    if (LUX__FX_SMALL_ALL(LUX__FX_SMALL(a0) | LUX__FX_SMALL(b0) | LUX__FX_SMALL(a1) | LUX__FX_SMALL(b1) |
                          LUX__FX_SMALL(a2) | LUX__FX_SMALL(b2) | LUX__FX_SMALL(a3) | LUX__FX_SMALL(b3))) {
        int32_t h = 0, m = 0;
        uint32_t l = 0;
        lux__prods_add32(&h, &m, &l, a0, b0, 2);
        lux__prods_add32(&h, &m, &l, a1, b1, 2);
        lux__prods_add32(&h, &m, &l, a2, b2, 2);
        lux__prods_add32(&h, &m, &l, a3, b3, 2);
        if (LUX__FX_SPLIT_FITS(h)) return h * 65536 + m + (int32_t)((l + 0x2000u) >> 14);
    }
    int64_t hm = 0;
    uint32_t l = 0;
    lux__prods_add(&hm, &l, a0, b0, 2);
    lux__prods_add(&hm, &l, a1, b1, 2);
    lux__prods_add(&hm, &l, a2, b2, 2);
    lux__prods_add(&hm, &l, a3, b3, 2);
    return lux__fx_sat64(hm + ((l + 0x2000u) >> 14));
}
#if LUX__ARMV6M_ASM
/* dot3_halves' under-2 form in Armv6-M assembly (fixed.c), the rest through lux__fx_dot3_other */
lux_fixed lux__fx_dot3_armv6m(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2, lux_fixed b2);
lux_fixed lux__fx_dot3_other(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2, lux_fixed b2);
#endif
static inline lux_fixed lux__fx_dot3(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                     lux_fixed b2)
{
#if LUX__ARMV6M_ASM
    return lux__fx_dot3_armv6m(a0, b0, a1, b1, a2, b2);
#elif LUX__MUL_HALVES
    return lux__fx_dot3_halves(a0, b0, a1, b1, a2, b2);
#else
    return lux__fx_dot3_64(a0, b0, a1, b1, a2, b2);
#endif
}

static inline lux_fixed lux__fx_dot4(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2,
                                     lux_fixed b2, lux_fixed a3, lux_fixed b3)
{
#if LUX__MUL_HALVES
    return lux__fx_dot4_halves(a0, b0, a1, b1, a2, b2, a3, b3);
#else
    int64_t p = ((int64_t)a0 * b0 >> 2) + ((int64_t)a1 * b1 >> 2) + ((int64_t)a2 * b2 >> 2) + ((int64_t)a3 * b3 >> 2);
    return lux__fx_sat64((p + 0x2000) >> 14);
#endif
}

/* round(s * k / 2^16) for the raster's colour levels: s in [0, 1] and k under 2^16 (every use)
 * keep s k + 2^15 under 2^32; anything else takes the exact product. */
static inline int32_t lux__fx_to_unit_int(lux_fixed s, int32_t k)
{
    if ((uint32_t)s <= 0x10000u && (uint32_t)k < 0x10000u) return (int32_t)(((uint32_t)s * (uint32_t)k + 0x8000u) >> 16);
    return (int32_t)((lux__muls32(s, k) + 0x8000) >> 16);
}

/* a / b, rounded to nearest, saturated; b == 0 gives the saturated sign of a (0/0 gives 0). */
lux_fixed lux__fx_div(lux_fixed a, lux_fixed b);
/* floor(sqrt(v)), exact. */
uint32_t lux__isqrt64(uint64_t v);
/* x^2 + y^2 + z^2 in units of 2^-32, exact (under 3 2^62). */
static inline uint64_t lux__fx_sumsq3(lux_fixed x, lux_fixed y, lux_fixed z)
{
    uint32_t ax = x < 0 ? 0u - (uint32_t)x : (uint32_t)x, ay = y < 0 ? 0u - (uint32_t)y : (uint32_t)y;
    uint32_t az = z < 0 ? 0u - (uint32_t)z : (uint32_t)z;
    return lux__mulu32(ax, ax) + lux__mulu32(ay, ay) + lux__mulu32(az, az);
}
/* For q > 0 in units of 2^-32 (a lux__fx_sumsq3): 2^46 / sqrt(q), which is 1 / sqrt(q 2^-32) with
 * 30 fraction bits (for lux__fx_mul_hi), and, when len is not NULL, sqrt(q) as S15.16 (saturated).
 * Relative error under 2^-23, without a division or a bit-by-bit root: the lighting's unit vectors
 * and distances per vertex. */
int64_t lux__fx_rsqrt_q32(uint64_t q, lux_fixed *len);
/* sqrt(a) for a >= 0 (0 for a <= 0). */
lux_fixed lux__fx_sqrt(lux_fixed a);
/* 1 / sqrt(a) for a > 0 (LUX__FX_MAX for a <= 0). */
lux_fixed lux__fx_rsqrt(lux_fixed a);
/* x^s for x >= 0 and s in [0, 128] (x <= 0 gives 0, 0^0 = 1 as GL; results past S15.16 saturate).
 * Computed as 2^(s log2 x) with 66- and 34-entry tables interpolated quadratically (error measured by tests). */
lux_fixed lux__fx_pow(lux_fixed x, lux_fixed s);
/* sin and cos of an angle in degrees (any value; reduced modulo 360 exactly). */
void lux__fx_sincos_deg(lux_fixed degrees, lux_fixed *s, lux_fixed *c);
/* Length of (x, y, z) without overflow for any components (scaled internally). */
lux_fixed lux__fx_length3(lux_fixed x, lux_fixed y, lux_fixed z);
/* Scale (x, y, z) to unit length in place; returns 0 (leaves it) for the zero vector. */
int lux__fx_normalize3(lux_fixed v[3]);
/* 1/k for k > 0 with 30 fraction bits (lux__fx_mul_hi applies it): attenuation of far lights keeps
 * its relative precision. k <= 0 gives 1. */
static inline int64_t lux__fx_recip_hi(lux_fixed k)
{
    if (k <= 0) return (int64_t)1 << 30;
    return (int64_t)((((uint64_t)1 << 46) + (uint32_t)(k / 2)) / (uint32_t)k);
}
/* a * r for r in [0, 2^46] (lux__fx_recip_hi's range), saturated: rounded for r <= 2^32; above
 * (k < 1/4) the low 16 bits of r are dropped first, within 2^-16 of the product relatively. */
static inline lux_fixed lux__fx_mul_hi_c(lux_fixed a, int64_t r)
{
    if (r <= ((int64_t)1 << 32)) {
        /* a signed 32 x unsigned 32 product, plus a 2^32 when r is 2^32 */
        int64_t p = lux__mulsu32(a, (uint32_t)r) + (r >> 32 ? (int64_t)a * 4294967296 : 0);
        return lux__fx_sat64((p + ((int64_t)1 << 29)) >> 30);
    }
    /* k < 1/4: r large; r >> 16 <= 2^30 */
    return lux__fx_sat64((lux__muls32(a, (int32_t)(r >> 16)) + ((int64_t)1 << 13)) >> 14);
}
#if LUX__ARMV6M_ASM
/* r under 2^32 (the common case) in Armv6-M assembly (fixed.c), the rest through the C above */
lux_fixed lux__fx_mul_hi_armv6m(lux_fixed a, int64_t r);
lux_fixed lux__fx_mul_hi_other(lux_fixed a, int64_t r);
#define lux__fx_mul_hi lux__fx_mul_hi_armv6m
#else
#define lux__fx_mul_hi lux__fx_mul_hi_c
#endif
/* Clipping's parameter d_in / (d_in - d_out) in Q2.30 for d_in >= 0 > d_out, and a + t (b - a)
 * with it: S15.16 would keep 16 bits of t, an error of 0.5 for coordinates near 32767. */
static inline int64_t lux__fx_ratio(lux_fixed din, lux_fixed dout)
{
    int64_t d = (int64_t)din - dout;
    return d > 0 ? ((int64_t)din * ((int64_t)1 << 30)) / d : 0;
}
/* a + t (b - a) for t in Q2.30, truncated toward zero, saturated */
static inline lux_fixed lux__fx_lerp(lux_fixed a, lux_fixed b, int64_t t)
{
    return lux__fx_sat64((int64_t)a + ((int64_t)b - a) * t / ((int64_t)1 << 30));
}
/* (a * b) / c with a 64-bit intermediate, rounded, saturated. */
lux_fixed lux__fx_muldiv(lux_fixed a, lux_fixed b, lux_fixed c);

#endif
