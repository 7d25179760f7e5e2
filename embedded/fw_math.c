/* fw_math: the fixed-point kernels that have Armv6-M assembly (lib/math), on random operands,
 * against a reference in this program and against the host's sums, for `make test-cross`.
 *
 * lux__mx_sums (the transform's sums, n = 4 and 3): random block-floating-point matrices (every
 * column's exponent in 16 .. 30, mantissas of every size up to 2^30, zeros) times random vectors
 * (fraction bits 16 .. 30, components of every size, 0 and exactly 1 among them), each sum
 * compared with the formula's floor(q v 2^-(e + vfrac - 30)) in plain 64-bit products (libgcc's on
 * a Cortex-M0). lux__divisor_init and lux__udiv64_by (the projection's and the rasteriser's
 * quotients): divisors of every size and at the edges (1, 2^31, 2^32 - 1, powers of two and their
 * neighbours), the reciprocal against floor((2^64 - 1) / dn) - 2^32 and each quotient and remainder
 * against libgcc's 64-bit division. lux__fx_dot3 (the lighting's dot products): operands under 2
 * (the assembly's form), of every size and mixed, against the plain 64-bit form. lux__fx_mul_hi
 * (products with the lighting's reciprocals): r of every size up to 2^46 and around 2^32, against
 * the plain 64-bit formula. The projection (lib/pipeline/project_armv6m.c on the Cortex-M0):
 * clip coordinates and viewports of every size against primitive.inc's formula in 64-bit
 * integers. The program prints the FNV-1a hash of every result; the host's
 * build (fw-math-host, 64-bit products and divisions) must print the same, and the exit code says
 * whether every result matched. */
#include <stddef.h>
#include <stdint.h>

#include "lux_internal.h"
#include "math/fixed.h"
#include "math/fixed_matrix.h"

#include "fw.h"

#define FW_CASES 20000
#define FW_DIVISIONS 20000
#define FW_DOTS 30000

static uint32_t fw_rng = 0x9e3779b9u;

static uint32_t fw_next(void) { return fw_xorshift32(&fw_rng); }

/* a signed value of up to `bits` bits (1 .. 31), of a random size below that */
static int32_t fw_value(int bits)
{
    int size = 1 + (int)(fw_next() % (uint32_t)bits);
    uint32_t mag = fw_next() >> (32 - size);
    return (fw_next() & 1u) ? -(int32_t)mag : (int32_t)mag;
}

static uint64_t fw_hash = 0xcbf29ce484222325ull;
static void fw_hash_sum(int64_t v)
{
    uint64_t u = (uint64_t)v;
    for (int i = 0; i < 8; i++) {
        fw_hash ^= (u >> (8 * i)) & 0xffu;
        fw_hash *= 0x100000001b3ull;
    }
}

/* "<what>N wrong" (with "(none)" for 0) */
static void fw_count(const char *what, uint32_t n)
{
    fw_write(what);
    fw_write_u32(n);
    fw_write(n ? " wrong" : " wrong (none)");
}

int main(void)
{
    uint32_t wrong = 0;
    for (int k = 0; k < FW_CASES; k++) {
        lux__mat_x m;
        for (int c = 0; c < 4; c++) {
            m.e[c] = (int8_t)(LUX__MX_EMIN + (int)(fw_next() % (LUX__MX_EMAX - LUX__MX_EMIN + 1)));
            for (int r = 0; r < 4; r++) m.q[4 * c + r] = (fw_next() & 3u) == 0 ? 0 : fw_value(LUX__MX_QBITS);
        }
        const int vfrac = 16 + (int)(fw_next() % 15u);
        lux_fixed v[4];
        for (int c = 0; c < 4; c++) {
            uint32_t pick = fw_next() & 7u;
            v[c] = pick == 0 ? 0 : pick == 1 ? (lux_fixed)1 << vfrac : fw_value(31);
        }
        const int n = (k & 7) == 7 ? 3 : 4;
        int64_t s[4];
        lux__mx_sums(&m, v, vfrac, s, n);
        for (int r = 0; r < n; r++) {
            int64_t want = 0;
            for (int c = 0; c < n; c++) want += ((int64_t)m.q[4 * c + r] * v[c]) >> (m.e[c] + vfrac - 30);
            wrong += s[r] != want;
            fw_hash_sum(s[r]);
        }
    }
    /* lux__divisor_init and lux__udiv64_by against libgcc's 64-bit division: divisors of every
     * size (and 1, 2^31, 2^32 - 1, powers of two and their neighbours), dividends of every size */
    uint32_t wrong_div = 0;
    for (int k = 0; k < FW_DIVISIONS; k++) {
        uint32_t d;
        switch (k & 7) {
        case 0: d = 1u << (fw_next() % 32u); break;
        case 1: d = (1u << (fw_next() % 32u)) + (fw_next() & 1u ? 1u : (uint32_t)-1); break;
        case 2: d = k & 8 ? 0xffffffffu : 0x80000000u; break;
        default: d = fw_next() >> (fw_next() % 32u); break;
        }
        if (d == 0) d = 1;
        lux__divisor dv;
        lux__divisor_init(&dv, d);
        int sh = 0;
        while (!((d << sh) & 0x80000000u)) sh++;
        /* (64-bit hosts divide plainly and leave v 0: fixed.h) */
        const uint32_t want_v = LUX__NATIVE_DIV64 ? 0u : (uint32_t)(~(uint64_t)0 / ((uint64_t)d << sh) - ((uint64_t)1 << 32));
        if (dv.dn != d << sh || dv.shift != sh || dv.v != want_v) wrong_div++;
        fw_hash_sum((int64_t)dv.dn + ((int64_t)dv.shift << 32));
        for (int j = 0; j < 4; j++) {
            const int bits = 1 + (int)(fw_next() % 64u);
            uint64_t n = ((uint64_t)fw_next() << 32 | fw_next()) >> (64 - bits);
            uint32_t rem = 0;
            const uint64_t q = lux__udiv64_by(n, &dv, j & 1 ? &rem : NULL);
            if (q != n / d || ((j & 1) && rem != (uint32_t)(n % d))) wrong_div++;
            fw_hash_sum((int64_t)q);
            fw_hash_sum(rem);
        }
    }
    /* lux__fx_dot3 (the lighting's dot products) against the plain 64-bit form: operands under 2
     * (the assembly's form), of every size, and mixed */
    uint32_t wrong_dot = 0;
    for (int k = 0; k < FW_DOTS; k++) {
        lux_fixed x[6];
        const int kind = k % 3;
        for (int i = 0; i < 6; i++) {
            const int big = kind == 1 || (kind == 2 && (fw_next() & 1u));
            x[i] = big ? fw_value(31) : fw_value(18) / 2; /* under 2: |x| < 2^17 */
        }
        const lux_fixed got = lux__fx_dot3(x[0], x[1], x[2], x[3], x[4], x[5]);
        wrong_dot += got != lux__fx_dot3_64(x[0], x[1], x[2], x[3], x[4], x[5]);
        fw_hash_sum(got);
    }
    /* lux__fx_mul_hi (a times a reciprocal with 30 fraction bits) against the plain 64-bit
     * formula: r of every size up to 2^46, 2^32 and its neighbours, a of every size */
    uint32_t wrong_mulhi = 0;
    for (int k = 0; k < FW_DOTS; k++) {
        const lux_fixed a = fw_value(31);
        int64_t r;
        switch (k & 3) {
        case 0: r = ((int64_t)1 << 32) + (int64_t)(fw_next() % 3u) - 1; break;
        case 1: r = (int64_t)(((uint64_t)fw_next() << 32 | fw_next()) >> (18 + fw_next() % 46u)); break;
        default: r = (int64_t)(fw_next() >> (fw_next() % 32u)); break;
        }
        const lux_fixed got = lux__fx_mul_hi(a, r);
        const int64_t want = r <= ((int64_t)1 << 32) ? ((int64_t)a * r + ((int64_t)1 << 29)) >> 30
                                                     : ((int64_t)a * (r >> 16) + ((int64_t)1 << 13)) >> 14;
        wrong_mulhi += got != lux__fx_sat64(want);
        fw_hash_sum(got);
    }
    /* the projection (window x, y and depth of clip coordinates with w > 0, rounded half away
     * from zero, clamped) by the formula of primitive.inc's project in 64-bit integers, and where
     * it has assembly (the Cortex-M0) the assembly against it */
    uint32_t wrong_proj = 0;
    for (int k = 0; k < FW_DOTS; k++) {
        int32_t c[4];
        for (int i = 0; i < 3; i++) c[i] = fw_value(31);
        c[3] = fw_value(31);
        if (c[3] < 0) c[3] = -c[3];
        if (c[3] == 0) c[3] = 1;
        const int vp[4] = {(int)(fw_next() % 8192u) - 4096, (int)(fw_next() % 8192u) - 4096, 1 + (int)(fw_next() % 8192u),
                           1 + (int)(fw_next() % 8192u)};
        const int height = 1 + (int)(fw_next() % 8192u);
        const int64_t sx = (int64_t)vp[2] * 128, sy = (int64_t)vp[3] * 128, half = c[3] / 2;
        const int64_t nx = c[0] * sx, ny = c[1] * sy, nz = (int64_t)((uint64_t)(int64_t)c[2] << 29);
        const int64_t x = (nx + (nx < 0 ? -half : half)) / c[3], y = (ny + (ny < 0 ? -half : half)) / c[3];
        const int64_t z = (nz + (nz < 0 ? -half : half)) / c[3];
        const int64_t lim = (int64_t)4 * LUX_MAX_SIZE * 256;
        const int64_t wx = (int64_t)vp[0] * 256 + sx + x, wy = (int64_t)height * 256 - ((int64_t)vp[1] * 256 + sy + y);
        const int64_t wz = z + (1 << 29);
        const int32_t want[3] = {(int32_t)(wx < -lim ? -lim : wx > lim ? lim : wx),
                                 (int32_t)(wy < -lim ? -lim : wy > lim ? lim : wy),
                                 (int32_t)(wz < 0 ? 0 : wz > (1 << 30) ? (1 << 30) : wz)};
        for (int i = 0; i < 3; i++) fw_hash_sum(want[i]);
#if LUX__ARMV6M_ASM
        lux__rvert rv;
        lux__project_armv6m(c, vp, height, &rv);
        lux__divisor dw;
        lux__divisor_init(&dw, (uint32_t)c[3]);
        wrong_proj += rv.x != want[0] || rv.y != want[1] || rv.z != (uint32_t)want[2] || rv.q != dw.v;
#endif
    }
    fw_write("fw-math:");
    fw_count(" sums ", wrong);
    fw_count(", divisions ", wrong_div);
    fw_count(", dot products ", wrong_dot);
    fw_count(", reciprocal products ", wrong_mulhi);
    fw_count(", projections ", wrong_proj);
    wrong += wrong_div + wrong_dot + wrong_mulhi + wrong_proj;
    fw_write(" checksum=");
    fw_write_hex64(fw_hash);
    fw_write("\n");
    return wrong != 0;
}
