/* Matrices of the fixed-point pipeline (see fixed_matrix.h). Integer code only. */
#include "math/fixed_matrix.h"
#include "math/asm_armv6m.h"

/* round(w 2^-sh) for sh > 0 (ties up, as fixed.h), w 2^-sh for sh <= 0; no overflow near
 * INT64_MAX (a saturated wide value) since the half is not added first */
static int64_t shift_round(int64_t w, int sh)
{
    if (sh <= 0) return w * ((int64_t)1 << -sh);
    return (w >> sh) + ((w >> (sh - 1)) & 1);
}

/* bits of x (0 for 0); a loop, not fixed.h's word search: builders only, less code */
static int bits64(uint64_t x)
{
    int n = 0;
    while (x) { x >>= 1; n++; }
    return n;
}

static uint64_t abs64(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }

void lux__mx_set_column(lux__mat_x *m, int c, const int64_t w[4], int frac)
{
    uint64_t mx = 0;
    for (int r = 0; r < 4; r++) { uint64_t a = abs64(w[r]); if (a > mx) mx = a; }
    /* the most fraction bits that keep the largest mantissa within 2^QBITS */
    int e = LUX__MX_EMAX;
    if (mx) {
        int fit = frac + LUX__MX_QBITS - bits64(mx);
        if (fit < e) e = fit;
    }
    if (e < LUX__MX_EMIN) e = LUX__MX_EMIN; /* beyond S15.16: saturated, as the API's values */
    for (int r = 0; r < 4; r++) m->q[4 * c + r] = lux__fx_sat64(shift_round(w[r], frac - e));
    m->e[c] = (int8_t)e;
}

void lux__mx_from_wide(lux__mat_x *m, const lux__wide w[16])
{
    for (int c = 0; c < 4; c++) lux__mx_set_column(m, c, w + 4 * c, LUX__WIDE_FRAC);
}

void lux__mx_from_fixed(lux__mat_x *m, const lux_fixed x[16])
{
    for (int c = 0; c < 4; c++) {
        int64_t w[4] = {x[4 * c], x[4 * c + 1], x[4 * c + 2], x[4 * c + 3]};
        lux__mx_set_column(m, c, w, 16);
    }
}

void lux__mx_to_fixed(const lux__mat_x *m, lux_fixed x[16])
{
    /* |q| <= 2^30 above e = 16, so the rounded value fits */
    for (int i = 0; i < 16; i++) x[i] = (lux_fixed)shift_round(m->q[i], m->e[i / 4] - 16);
}

void lux__mx_to_wide(const lux__mat_x *m, lux__wide w[16])
{
    /* e <= 30: a left shift of a 30-bit mantissa, under 2^44 */
    for (int i = 0; i < 16; i++) w[i] = (lux__wide)((uint64_t)(int64_t)m->q[i] << (LUX__WIDE_FRAC - m->e[i / 4]));
}

void lux__mx_mul(lux__mat_x *out, const lux__mat_x *a, const lux__mat_x *b)
{
    for (int c = 0; c < 4; c++) {
        /* a's column k scaled 2^-ea[k], b's entry 2^-eb[c]: each product taken down ea[k] - 14
         * bits is in units of 2^-(eb[c] + 14); four of them (each under 2^60) fit */
        int64_t acc[4];
        for (int r = 0; r < 4; r++) {
            int64_t s = 0;
            for (int k = 0; k < 4; k++) {
                int32_t aq = a->q[4 * k + r], bq = b->q[4 * c + k];
                if (aq && bq) s += lux__muls32(aq, bq) >> (a->e[k] - 14);
            }
            acc[r] = s;
        }
        lux__mx_set_column(out, c, acc, b->e[c] + 14);
    }
}

#if LUX__ARMV6M_ASM
/* lux__mx_sums for n = 4 in Armv6-M instructions: gcc -Os keeps the loop's 64-bit sum, the
 * column's shift and the product's four halves apart and calls a floor per product (some 58
 * instructions a nonzero entry and 23 a zero one); here a row's sum stays in r6:r7, the columns'
 * four shifts e[c] + vfrac - 30 (2 .. 30) are packed in one word's bytes (a shift by register
 * reads its low byte only), and a product is lux__muls32_words' four MULS and carries inline,
 * floored by the shift in words: 34 instructions an entry, 4 a zero one; with w = 1 (every
 * vertex and eye position) the fourth column's terms are shifts, not products. The same integers as
 * the C (the floors of the same exact products, summed modulo 2^64); embedded/fw_math.c checks
 * them under QEMU against the host's 64-bit products (make test-cross). */
#define MX_COLUMN(C, OFF_Q, OFF_V, SHIFT_BYTE)                                                         \
    "mov r0, r8\n\t"                                                                                   \
    "ldr r0, [r0, #" OFF_Q "]\n\t"  /* q = m->q[4 C + r] */                                            \
    "cmp r0, #0\n\t"                                                                                   \
    "beq 1" C "f\n\t"                                                                                  \
    "mov r1, r9\n\t"                                                                                   \
    "ldr r1, [r1, #" OFF_V "]\n\t"  /* v[C] */                                                         \
    LUX__ASM_SMUL64("r0", "r1", "r2", "r4", "r3") /* q v in r2:r4 */                                 \
    "mov r5, r11\n\t"                                                                                  \
    SHIFT_BYTE                      /* the column's shift in r5's low byte */                          \
    "lsrs r4, r5\n\t"                                                                                  \
    "movs r3, #32\n\t"                                                                                 \
    "subs r3, r3, r5\n\t"           /* 32 - shift in the low byte */                                   \
    "movs r0, r2\n\t"                                                                                  \
    "lsls r0, r3\n\t"                                                                                  \
    "orrs r4, r0\n\t"                                                                                  \
    "asrs r2, r5\n\t"               /* floor(q v 2^-shift) in r2:r4 */                                 \
    "adds r6, r6, r4\n\t"                                                                              \
    "adcs r7, r2\n"                                                                                    \
    "1" C ":\n\t"
/* two rows' column-3 terms when w = 1: q 2^k (k in r5, 32 - k in r6) as 64-bit sums, stored */
#define MX_W_ROWS                                                                                      \
    "ldmia r0!, {r1, r2}\n\t"                                                                          \
    "movs r4, r1\n\t"                                                                                  \
    "lsls r1, r5\n\t"                                                                                  \
    "asrs r4, r6\n\t"                                                                                  \
    "stmia r3!, {r1, r4}\n\t"                                                                          \
    "movs r4, r2\n\t"                                                                                  \
    "lsls r2, r5\n\t"                                                                                  \
    "asrs r4, r6\n\t"                                                                                  \
    "stmia r3!, {r2, r4}\n\t"
LUX__ASM_FUNCTION void lux__mx_sums4_armv6m(const lux__mat_x *m LUX__ASM_ARG, const lux_fixed *v LUX__ASM_ARG,
                                                          int vfrac LUX__ASM_ARG, int64_t *s LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "push {r4, r5, r6, r7, lr}\n\t"
                     "mov r4, r8\n\t"
                     "mov r5, r9\n\t"
                     "mov r6, r10\n\t"
                     "mov r7, r11\n\t"
                     "push {r4, r5, r6, r7}\n\t"
                     /* the shifts e[c] + vfrac - 30, bytewise without borrows (each is 2 or more) */
                     "ldr r4, [r0, #64]\n\t" /* e[0 .. 3] */
                     "movs r5, #30\n\t"
                     "subs r5, r5, r2\n\t"
                     "ldr r6, 9f\n\t"
                     "muls r5, r6\n\t"
                     "subs r4, r4, r5\n\t"
                     "mov r11, r4\n\t"
                     "mov r8, r0\n\t" /* &q[r]: column c at 16 c */
                     "mov r9, r1\n\t"
                     "mov r12, r3\n\t"
                     /* w = 1 (a vertex's, an eye position's): column 3's terms are q 2^(30 - e[3])
                      * exactly, no product; they start the sums and the rows skip the column (r10) */
                     "movs r5, #1\n\t"
                     "lsls r5, r2\n\t"
                     "ldr r4, [r1, #12]\n\t"
                     "movs r7, #0\n\t"
                     "cmp r4, r5\n\t"
                     "bne 5f\n\t"
                     "ldr r4, [r0, #64]\n\t"
                     "lsrs r4, r4, #24\n\t" /* e[3] */
                     "movs r5, #30\n\t"
                     "subs r5, r5, r4\n\t" /* k = 30 - e[3], 0 .. 14 */
                     "movs r6, #32\n\t"
                     "subs r6, r6, r5\n\t"
                     "adds r0, #48\n\t"
                     MX_W_ROWS /* rows 0 and 1 */
                     MX_W_ROWS /* rows 2 and 3 */
                     "movs r7, #1\n\t"
                     "b 6f\n"
                     "5:\n\t" /* else the sums start at 0 */
                     "movs r1, #0\n\t"
                     "movs r2, #0\n\t"
                     "stmia r3!, {r1, r2}\n\t"
                     "stmia r3!, {r1, r2}\n\t"
                     "stmia r3!, {r1, r2}\n\t"
                     "stmia r3!, {r1, r2}\n"
                     "6:\n\t"
                     "mov r10, r7\n\t"
                     "mov r0, r8\n\t"
                     "adds r0, #16\n\t"
                     "mov lr, r0\n" /* the rows' end */
                     "2:\n\t"
                     "mov r0, r12\n\t"
                     "ldr r6, [r0, #0]\n\t"
                     "ldr r7, [r0, #4]\n\t"
                     MX_COLUMN("0", "0", "0", "")
                     MX_COLUMN("1", "16", "4", "lsrs r5, r5, #8\n\t")
                     MX_COLUMN("2", "32", "8", "lsrs r5, r5, #16\n\t")
                     "mov r0, r10\n\t"
                     "cmp r0, #0\n\t"
                     "bne 13f\n\t"
                     MX_COLUMN("3", "48", "12", "lsrs r5, r5, #24\n\t")
                     "mov r0, r12\n\t"
                     "stmia r0!, {r6, r7}\n\t" /* s[r] */
                     "mov r12, r0\n\t"
                     "mov r0, r8\n\t"
                     "adds r0, #4\n\t"
                     "mov r8, r0\n\t"
                     "cmp r0, lr\n\t"
                     "beq 3f\n\t"
                     "b 2b\n" /* (beyond a conditional branch's reach) */
                     "3:\n\t"
                     "pop {r4, r5, r6, r7}\n\t"
                     "mov r8, r4\n\t"
                     "mov r9, r5\n\t"
                     "mov r10, r6\n\t"
                     "mov r11, r7\n\t"
                     "pop {r4, r5, r6, r7, pc}\n\t"
                     ".p2align 2\n"
                     "9:\n\t"
                     ".word 0x01010101\n\t"
                     ".syntax divided");
}
#undef MX_COLUMN
#undef MX_W_ROWS
/* (the mantissas at 0, the exponents as four bytes at 64, as the loads above take them) */
typedef char mx_sums4_layout[offsetof(lux__mat_x, q) == 0 && offsetof(lux__mat_x, e) == 64 ? 1 : -1];

void lux__mx_sums(const lux__mat_x *m, const lux_fixed *v, int vfrac, int64_t *s, int n)
{
    if (n == 4) { lux__mx_sums4_armv6m(m, v, vfrac, s); return; }
    /* the upper 3 x 3 (state changes only): a fourth column times 0 adds nothing */
    const lux_fixed v4[4] = {v[0], v[1], v[2], 0};
    int64_t s4[4];
    lux__mx_sums4_armv6m(m, v4, vfrac, s4);
    for (int r = 0; r < 3; r++) s[r] = s4[r];
}
#else
#if LUX__MUL_HALVES
/* floor(q v 2^-s) for s in 2 .. 30 from the product's two words (lux__muls32_words): a 64-bit
 * shift by a variable is a libgcc call on Armv6-M. Apart, so that the caller's loop keeps its
 * sums in registers (inlined, gcc -Os spills them: more instructions than the call). */
__attribute__((noinline)) static int64_t mul_floor(int32_t q, int32_t v, int s)
{
    int32_t hi;
    uint32_t lo;
    lux__muls32_words(q, v, &hi, &lo);
    return (int64_t)(((uint64_t)(uint32_t)(hi >> s) << 32) | ((lo >> s) | ((uint32_t)hi << (32 - s))));
}
#endif
/* q v is in units of 2^-(e + vfrac), taken down sh + dv = e + vfrac - 30 bits (2 .. 30), floored:
 * with |q| <= 2^31 (2^30 but in a column saturated at e = 16) and |v| <= 2^31 each product is at
 * most 2^62 before the shift, each sum under 2^62. */
void lux__mx_sums(const lux__mat_x *m, const lux_fixed *v, int vfrac, int64_t *s, int n)
{
    const lux_fixed one = (lux_fixed)1 << vfrac;
    const int dv = vfrac - 16;
    int sh[4];
    for (int c = 0; c < 4; c++) sh[c] = m->e[c] - 14;
#if !LUX__MUL_HALVES
    if (n == 4) { lux__mx_sums4(m, v, vfrac, s); return; }
#endif
    for (int r = 0; r < n; r++) {
        int64_t sum = 0;
        for (int c = 0; c < n; c++) {
            int32_t q = m->q[4 * c + r];
            if (!q) continue; /* projections and rigid motions: mostly zeros */
            /* v = 1 (a vertex's w, an eye position's): q 2^vfrac >> (sh + dv) is q << (16 - sh), no product */
#if LUX__MUL_HALVES
            /* (Armv6-M: that shift in words, the products' floors by mul_floor) */
            if (v[c] == one)
                sum += (int64_t)(((uint64_t)(uint32_t)((q >> 16) >> sh[c]) << 32) | ((uint32_t)q << (16 - sh[c])));
            else sum += mul_floor(q, v[c], sh[c] + dv);
#else
            if (v[c] == one) sum += (int64_t)((uint64_t)(int64_t)q << (16 - sh[c]));
            else sum += lux__muls32(q, v[c]) >> (sh[c] + dv);
#endif
        }
        s[r] = sum;
    }
}
#endif

void lux__mx_apply(const lux__mat_x *m, const lux_fixed *v, lux_fixed *out, int n)
{
    int64_t s[4];
    lux__mx_sums(m, v, 16, s, n);
    for (int r = 0; r < n; r++) out[r] = lux__fx_sat64((s[r] + (1 << 13)) >> 14);
}

/* a b as a 128-bit (hi, lo) from 32-bit products (plain products: builders only, so on Armv6-M
 * libgcc's multiply calls cost less code than the inline halves) */
static void umul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    uint64_t a0 = (uint32_t)a, a1 = a >> 32, b0 = (uint32_t)b, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (uint32_t)p01 + (uint32_t)p10;
    *lo = (mid << 32) | (uint32_t)p00;
    *hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

static lux__wide signed_sat(uint64_t mag, int neg)
{
    if (mag > (uint64_t)LUX__WIDE_MAX) mag = (uint64_t)LUX__WIDE_MAX;
    return neg ? -(lux__wide)mag : (lux__wide)mag;
}

lux__wide lux__wd_muldiv(lux__wide a, lux__wide b, lux__wide c)
{
    int neg = (a < 0) ^ (b < 0) ^ (c < 0);
    uint64_t hi, lo, d = abs64(c);
    umul64(abs64(a), abs64(b), &hi, &lo);
    if (d == 0) return (hi | lo) ? signed_sat(UINT64_MAX, neg) : 0;
    uint64_t half = d / 2; /* round to nearest: add half the divisor */
    lo += half;
    hi += lo < half;
    if (hi >= d) return signed_sat(UINT64_MAX, neg); /* the quotient needs more than 64 bits */
    uint64_t q;
    if (hi == 0) {
        q = lo / d;
    } else {
        /* restoring division of (hi, lo) by d, hi < d: one quotient bit per step (builders only) */
        q = 0;
        for (int i = 0; i < 64; i++) {
            uint64_t carry = hi >> 63;
            hi = (hi << 1) | (lo >> 63);
            lo <<= 1;
            q <<= 1;
            if (carry || hi >= d) { hi -= d; q |= 1; }
        }
    }
    return signed_sat(q, neg);
}

lux__wide lux__wd_mul(lux__wide a, lux__wide b) { return lux__wd_muldiv(a, b, LUX__WIDE_ONE); }

lux__wide lux__wd_dot3(lux__wide a0, lux__wide b0, lux__wide a1, lux__wide b1, lux__wide a2, lux__wide b2)
{
    const lux__wide p[3] = {lux__wd_mul(a0, b0), lux__wd_mul(a1, b1), lux__wd_mul(a2, b2)};
    lux__wide s = 0;
    for (int i = 0; i < 3; i++) {
        /* in unsigned arithmetic (no signed overflow), then the signs tell: alike, result not */
        lux__wide t = (lux__wide)((uint64_t)s + (uint64_t)p[i]);
        if ((s < 0) == (p[i] < 0) && (t < 0) != (s < 0)) t = s < 0 ? -LUX__WIDE_MAX : LUX__WIDE_MAX;
        s = t < -LUX__WIDE_MAX ? -LUX__WIDE_MAX : t;
    }
    return s;
}

int lux__wd_normalize3(lux__wide v[3])
{
    /* scaled so the largest component has 30 bits (its direction then to 2^-30), as
     * lux__fx_normalize3 does with 32-bit values */
    uint64_t m = 0;
    for (int i = 0; i < 3; i++) { uint64_t a = abs64(v[i]); if (a > m) m = a; }
    if (m == 0) return 0;
    int k = bits64(m) - 30;
    int32_t w[3];
    uint64_t ssum = 0;
    for (int i = 0; i < 3; i++) {
        w[i] = (int32_t)(k > 0 ? v[i] >> k : v[i] * ((int64_t)1 << -k)); /* |w| <= 2^30 */
        ssum += (uint64_t)((int64_t)w[i] * w[i]);                        /* < 3 2^60 */
    }
    uint32_t r = lux__isqrt64(ssum); /* in [2^29, 2^31) */
    /* one division for the three; |w| <= r, so |w inv| <= 2^62 + r */
    uint64_t inv = (((uint64_t)1 << 62) + r / 2) / r; /* <= 2^33 */
    uint32_t inv_lo = (uint32_t)inv, inv_hi = (uint32_t)(inv >> 32);
    for (int i = 0; i < 3; i++) {
        int64_t p = (int64_t)w[i] * inv_lo + (int64_t)inv_hi * w[i] * 4294967296;
        v[i] = (p + ((int64_t)1 << 31)) >> 32; /* 2^62 -> 2^30 */
    }
    return 1;
}
