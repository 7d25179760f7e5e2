/* fw_math: the fixed-point kernels that have Armv6-M assembly (lib/math), on random operands,
 * against a reference in this program and against the host's sums, for `make test-cross`.
 *
 * lux__mx_sums (the transform's sums, n = 4 and 3): random block-floating-point matrices (every
 * column's exponent in 16 .. 30, mantissas of every size up to 2^30, zeros) times random vectors
 * (fraction bits 16 .. 30, components of every size, 0 and exactly 1 among them), each sum
 * compared with the formula's floor(q v 2^-(e + vfrac - 30)) in plain 64-bit products (libgcc's on
 * a Cortex-M0). The program prints the FNV-1a hash of every sum; the host's build (fw-math-host,
 * 64-bit products) must print the same, and the exit code says whether every sum matched. */
#include <stddef.h>
#include <stdint.h>

#include "math/fixed_matrix.h"

#include "fw.h"

#define FW_CASES 20000

static uint32_t fw_rng = 0x9e3779b9u;

static uint32_t fw_next(void) /* xorshift32 */
{
    fw_rng ^= fw_rng << 13;
    fw_rng ^= fw_rng >> 17;
    fw_rng ^= fw_rng << 5;
    return fw_rng;
}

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
    fw_write("fw-math: sums ");
    fw_write_u32(wrong);
    fw_write(wrong ? " wrong" : " wrong (none)");
    fw_write(" checksum=");
    fw_write_hex64(fw_hash);
    fw_write("\n");
    return wrong != 0;
}
