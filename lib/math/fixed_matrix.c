/* Matrices of the fixed-point pipeline (see fixed_matrix.h). Integer code only. */
#include "math/fixed_matrix.h"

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
