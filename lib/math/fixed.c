/* Fixed-point functions of the fixed pipeline (see fixed.h). Integer code only: this file must
 * build with LUX_NO_FLOAT for a chip without an FPU, and the cross build proves it. */
#include "math/fixed.h"
#include "math/fixed_matrix.h"
#include "math/asm_armv6m.h"

#if LUX__ARMV6M_ASM
/* lux__divisor_init and lux__udiv64_by in Armv6-M instructions: the same algorithms as the C
 * below (the cubic seed, two Newton steps, the exact correction; Moller and Granlund's 2-by-1
 * step), each 32 x 32 -> 64 product as four MULS with its carries in line instead of gcc -Os's
 * calls and spills (some 216 and 90 Cortex-M0 instructions a call, here about 150 and 55). Both
 * results are exact (v = floor((2^64 - 1) / dn) - 2^32 by its correction, the quotient by the
 * 2-by-1 step's), so the same integers as the C; embedded/fw_math.c checks them under QEMU against
 * libgcc's 64-bit division (make test-cross). */
#define UMUL64 LUX__ASM_UMUL64 /* (math/asm_armv6m.h) */
LUX__ASM_FUNCTION void lux__divisor_init(lux__divisor *dv LUX__ASM_ARG, uint32_t d LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "push {r4, r5, r6, r7, lr}\n\t"
                     "mov r12, r0\n\t"
                     /* sh = clz(d), dn = d << sh */
                     "movs r2, #0\n\t"
                     "lsrs r3, r1, #16\n\t"
                     "bne 1f\n\t"
                     "adds r2, #16\n\t"
                     "lsls r1, r1, #16\n"
                     "1:\n\t"
                     "lsrs r3, r1, #24\n\t"
                     "bne 2f\n\t"
                     "adds r2, #8\n\t"
                     "lsls r1, r1, #8\n"
                     "2:\n\t"
                     "lsrs r3, r1, #28\n\t"
                     "bne 3f\n\t"
                     "adds r2, #4\n\t"
                     "lsls r1, r1, #4\n"
                     "3:\n\t"
                     "lsrs r3, r1, #30\n\t"
                     "bne 4f\n\t"
                     "adds r2, #2\n\t"
                     "lsls r1, r1, #2\n"
                     "4:\n\t"
                     "cmp r1, #0\n\t"
                     "blt 5f\n\t"
                     "adds r2, #1\n\t"
                     "lsls r1, r1, #1\n"
                     "5:\n\t"
                     "str r1, [r0, #0]\n\t"      /* dn */
                     "str r2, [r0, #8]\n\t"      /* shift */
                     "movs r4, #1\n\t"
                     "lsls r4, r4, #31\n\t"
                     "cmp r1, r4\n\t"
                     "bne 6f\n\t"
                     "movs r4, #0\n\t"
                     "mvns r4, r4\n\t"           /* dn = 2^31: v = 2^32 - 1 */
                     "b 11f\n"
                     "6:\n\t"
                     /* the cubic seed: w = (0 - dn) >> 15, w3 = w^3 2^-32, f = (36283 w + 29026 w3) - 14861480, not below 0 */
                     "rsbs r4, r1, #0\n\t"
                     "lsrs r4, r4, #15\n\t"
                     "movs r5, r4\n\t"
                     "muls r5, r4\n\t"
                     "lsrs r5, r5, #16\n\t"
                     "muls r5, r4\n\t"
                     "lsrs r5, r5, #16\n\t"
                     "ldr r6, 12f\n\t"
                     "muls r4, r6\n\t"
                     "ldr r6, 13f\n\t"
                     "muls r5, r6\n\t"
                     "adds r4, r4, r5\n\t"
                     "ldr r6, 14f\n\t"
                     "subs r4, r4, r6\n\t"
                     "bcs 7f\n\t"
                     "movs r4, #0\n"
                     "7:\n\t"
                     /* two Newton steps: e = 0 - dn - hi(dn f), f += e + hi(e f) */
                     "movs r5, #2\n\t"
                     "mov lr, r5\n"
                     "8:\n\t"
                     UMUL64("r1", "r4", "r0", "r2", "r3", "r6", "r7")
                     "rsbs r5, r1, #0\n\t"
                     "subs r5, r5, r2\n\t"
                     UMUL64("r5", "r4", "r0", "r2", "r3", "r6", "r7")
                     "adds r4, r4, r5\n\t"
                     "adds r4, r4, r2\n\t"
                     "mov r5, lr\n\t"
                     "subs r5, #1\n\t"
                     "mov lr, r5\n\t"
                     "bne 8b\n\t"
                     /* the remainder 2^64 - 1 - (2^32 + v) dn in r3:r7, into [0, dn) */
                     UMUL64("r4", "r1", "r0", "r2", "r3", "r6", "r7")
                     "mvns r7, r7\n\t"           /* 2^32 - 1 - low */
                     "mvns r3, r1\n\t"
                     "subs r3, r3, r2\n\t"       /* 2^32 - 1 - dn - high */
                     "movs r0, #0\n"
                     "9:\n\t"
                     "cmp r3, #0\n\t"
                     "bge 10f\n\t"
                     "subs r4, #1\n\t"           /* below 0: v - 1 */
                     "adds r7, r7, r1\n\t"
                     "adcs r3, r0\n\t"
                     "b 9b\n"
                     "10:\n\t"
                     "bne 15f\n\t"               /* above 2^32: v + 1 */
                     "cmp r7, r1\n\t"
                     "blo 11f\n"
                     "15:\n\t"
                     "adds r4, #1\n\t"
                     "subs r7, r7, r1\n\t"
                     "sbcs r3, r0\n\t"
                     "cmp r3, #0\n\t"
                     "b 10b\n"
                     "11:\n\t"
                     "mov r0, r12\n\t"
                     "str r4, [r0, #4]\n\t"      /* v */
                     "pop {r4, r5, r6, r7, pc}\n\t"
                     ".p2align 2\n"
                     "12:\n\t"
                     ".word 36283\n"
                     "13:\n\t"
                     ".word 29026\n"
                     "14:\n\t"
                     ".word 14861480\n\t"
                     ".syntax divided");
}

/* one 2-by-1 step (lux__div_2by1) of U1 U0 by dn (r12) with v in r6: the quotient in r2, the
 * remainder in r4; r0, r5, r7 clobbered */
#define DIV_2BY1(U1, U0)                                                                                 \
    UMUL64("r6", U1, "r0", "r2", "r4", "r5", "r7")                                                       \
    "adds r7, r7, " U0 "\n\t"       /* q = v u1 + (u1 + 1) 2^32 + u0: q0 in r7 */                        \
    "adcs r2, " U1 "\n\t"                                                                                \
    "adds r2, #1\n\t"               /* q1 */                                                             \
    "mov r0, r12\n\t"                                                                                    \
    "muls r0, r2\n\t"                                                                                    \
    "subs r4, " U0 ", r0\n\t"       /* u0 - q1 dn */                                                     \
    "cmp r4, r7\n\t"                                                                                     \
    "bls 1f\n\t"                                                                                         \
    "subs r2, #1\n\t"                                                                                    \
    "add r4, r12\n"                                                                                      \
    "1:\n\t"                                                                                             \
    "cmp r4, r12\n\t"                                                                                    \
    "blo 2f\n\t"                                                                                         \
    "adds r2, #1\n\t"                                                                                    \
    "mov r0, r12\n\t"                                                                                    \
    "subs r4, r4, r0\n"                                                                                  \
    "2:\n\t"
LUX__ASM_FUNCTION uint64_t lux__udiv64_by(uint64_t n LUX__ASM_ARG, const lux__divisor *dv LUX__ASM_ARG,
                                                         uint32_t *rem LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "push {r2, r3, r4, r5, r6, r7, lr}\n\t"
                     "sub sp, #4\n\t"            /* [sp]: the high word of the quotient */
                     "ldmia r2!, {r5, r6, r7}\n\t" /* dn, v, shift */
                     "mov r12, r5\n\t"
                     /* n << sh as n2 n1 n0 (a shift by 32 gives 0: sh = 0 needs no case) */
                     "movs r4, #32\n\t"
                     "subs r4, r4, r7\n\t"
                     "movs r3, r1\n\t"
                     "lsrs r3, r4\n\t"           /* n2 */
                     "lsls r1, r7\n\t"
                     "movs r2, r0\n\t"
                     "lsrs r2, r4\n\t"
                     "orrs r1, r2\n\t"           /* n1 */
                     "lsls r0, r7\n\t"
                     "mov lr, r0\n\t"            /* n0 */
                     "movs r2, #0\n\t"
                     "str r2, [sp, #0]\n\t"
                     "cmp r3, #0\n\t"
                     "bne 3f\n\t"
                     "cmp r1, r12\n\t"
                     "blo 4f\n"                  /* a quotient under 2^32: one step */
                     "3:\n\t"
                     DIV_2BY1("r3", "r1")
                     "str r2, [sp, #0]\n\t"
                     "movs r1, r4\n"
                     "4:\n\t"
                     "mov r3, lr\n\t"
                     DIV_2BY1("r1", "r3")
                     "ldr r1, [sp, #8]\n\t"      /* rem */
                     "cmp r1, #0\n\t"
                     "beq 5f\n\t"
                     "ldr r0, [sp, #4]\n\t"      /* dv */
                     "ldr r0, [r0, #8]\n\t"
                     "lsrs r4, r0\n\t"
                     "str r4, [r1, #0]\n"
                     "5:\n\t"
                     "movs r0, r2\n\t"
                     "ldr r1, [sp, #0]\n\t"
                     "add sp, #4\n\t"
                     "pop {r2, r3, r4, r5, r6, r7, pc}\n\t"
                     ".syntax divided");
}
/* lux__fx_dot3_halves' common form (every operand under 2 in magnitude: the lighting's unit
 * vectors, weights and colours) in Armv6-M instructions: the range test as the OR of x ^ (x >> 31),
 * the six products and the rounding of fixed.h's comment, all in registers (gcc -Os: some 66
 * instructions a call with its other forms, here 54); the other operands through the C
 * (lux__fx_dot3_beyond2). The same
 * integers; embedded/fw_math.c checks both paths under QEMU against the 64-bit formula. */
LUX__ASM_FUNCTION lux_fixed lux__fx_dot3_armv6m(lux_fixed a0 LUX__ASM_ARG, lux_fixed b0 LUX__ASM_ARG,
                                                               lux_fixed a1 LUX__ASM_ARG, lux_fixed b1 LUX__ASM_ARG,
                                                               lux_fixed a2 LUX__ASM_ARG, lux_fixed b2 LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "push {r4, r5, r6, r7, lr}\n\t"
                     "ldr r4, [sp, #20]\n\t"     /* a2 */
                     "ldr r5, [sp, #24]\n\t"     /* b2 */
                     "asrs r7, r0, #31\n\t"      /* every |x| < 2: x ^ (x >> 31) < 2^17 */
                     "eors r7, r0\n\t"
                     "asrs r6, r1, #31\n\t"
                     "eors r6, r1\n\t"
                     "orrs r7, r6\n\t"
                     "asrs r6, r2, #31\n\t"
                     "eors r6, r2\n\t"
                     "orrs r7, r6\n\t"
                     "asrs r6, r3, #31\n\t"
                     "eors r6, r3\n\t"
                     "orrs r7, r6\n\t"
                     "asrs r6, r4, #31\n\t"
                     "eors r6, r4\n\t"
                     "orrs r7, r6\n\t"
                     "asrs r6, r5, #31\n\t"
                     "eors r6, r5\n\t"
                     "orrs r7, r6\n\t"
                     "lsrs r7, r7, #17\n\t"
                     "bne 1f\n\t"
                     /* H = sum a (b >> 14), L = sum (a (b & 0x3fff)) >> 2 */
                     "asrs r6, r1, #14\n\t"
                     "muls r6, r0\n\t"
                     "lsls r7, r1, #18\n\t"
                     "lsrs r7, r7, #18\n\t"
                     "muls r7, r0\n\t"
                     "asrs r7, r7, #2\n\t"
                     "asrs r1, r3, #14\n\t"
                     "muls r1, r2\n\t"
                     "adds r6, r6, r1\n\t"
                     "lsls r0, r3, #18\n\t"
                     "lsrs r0, r0, #18\n\t"
                     "muls r0, r2\n\t"
                     "asrs r0, r0, #2\n\t"
                     "adds r7, r7, r0\n\t"
                     "asrs r1, r5, #14\n\t"
                     "muls r1, r4\n\t"
                     "adds r6, r6, r1\n\t"
                     "lsls r0, r5, #18\n\t"
                     "lsrs r0, r0, #18\n\t"
                     "muls r0, r4\n\t"
                     "asrs r0, r0, #2\n\t"
                     "adds r7, r7, r0\n\t"
                     /* (H >> 2) + (((H & 3) 2^12 + L + 2^13) >> 14) */
                     "lsls r1, r6, #30\n\t"
                     "lsrs r1, r1, #18\n\t"
                     "adds r1, r1, r7\n\t"
                     "movs r0, #1\n\t"
                     "lsls r0, r0, #13\n\t"
                     "adds r1, r1, r0\n\t"
                     "asrs r1, r1, #14\n\t"
                     "asrs r0, r6, #2\n\t"
                     "adds r0, r0, r1\n\t"
                     "pop {r4, r5, r6, r7, pc}\n"
                     "1:\n\t"                    /* the other operands: the C, as a tail call */
                     "ldr r4, [sp, #16]\n\t"
                     "mov lr, r4\n\t"
                     "pop {r4, r5, r6, r7}\n\t"
                     "add sp, #4\n\t"
                     "b lux__fx_dot3_other\n\t"
                     ".syntax divided");
}
lux_fixed lux__fx_dot3_other(lux_fixed a0, lux_fixed b0, lux_fixed a1, lux_fixed b1, lux_fixed a2, lux_fixed b2)
{
    return lux__fx_dot3_beyond2(a0, b0, a1, b1, a2, b2);
}
/* lux__fx_mul_hi for r under 2^32 (lux__fx_recip_hi of k >= 1/4, every reciprocal length of the
 * lighting) in Armv6-M instructions: the signed x unsigned product as four MULS with carries,
 * rounded, shifted and saturated in words (gcc -Os: some 56 instructions a call, here 36); the
 * rest through the C (lux__fx_mul_hi_other). The same integers; embedded/fw_math.c checks both
 * paths under QEMU against the plain 64-bit formula. */
LUX__ASM_FUNCTION lux_fixed lux__fx_mul_hi_armv6m(lux_fixed a LUX__ASM_ARG, int64_t r LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "cmp r3, #0\n\t"            /* r in r3:r2 */
                     "bne 3f\n\t"
                     "push {r4, r5, r6, r7}\n\t"
                     "asrs r4, r0, #16\n\t"      /* ah */
                     "uxth r0, r0\n\t"           /* al */
                     "lsrs r5, r2, #16\n\t"      /* rh */
                     "uxth r2, r2\n\t"           /* rl */
                     "movs r6, r0\n\t"
                     "muls r6, r2\n\t"           /* al rl */
                     "muls r0, r5\n\t"           /* al rh (unsigned) */
                     "muls r2, r4\n\t"           /* ah rl (signed) */
                     "muls r4, r5\n\t"           /* ah rh (signed) */
                     "lsls r5, r2, #16\n\t"
                     "asrs r2, r2, #16\n\t"
                     "adds r6, r6, r5\n\t"
                     "adcs r4, r2\n\t"
                     "lsls r5, r0, #16\n\t"
                     "lsrs r0, r0, #16\n\t"
                     "adds r6, r6, r5\n\t"
                     "adcs r4, r0\n\t"           /* a r in r4:r6 */
                     "movs r5, #1\n\t"
                     "lsls r5, r5, #29\n\t"
                     "movs r7, #0\n\t"
                     "adds r6, r6, r5\n\t"
                     "adcs r4, r7\n\t"           /* + 2^29 */
                     "lsrs r6, r6, #30\n\t"
                     "lsls r5, r4, #2\n\t"
                     "orrs r6, r5\n\t"
                     "asrs r4, r4, #30\n\t"      /* >> 30: r4:r6 */
                     "asrs r5, r6, #31\n\t"
                     "cmp r4, r5\n\t"
                     "bne 1f\n\t"                /* beyond 32 bits */
                     "movs r0, r6\n\t"
                     "subs r5, r6, #1\n\t"
                     "bvc 2f\n\t"                /* INT32_MIN: to -INT32_MAX */
                     "adds r0, #1\n\t"
                     "b 2f\n"
                     "1:\n\t"
                     "ldr r0, 4f\n\t"            /* INT32_MAX, or -INT32_MAX below 0 */
                     "cmp r4, #0\n\t"
                     "bge 2f\n\t"
                     "rsbs r0, r0, #0\n"
                     "2:\n\t"
                     "pop {r4, r5, r6, r7}\n\t"
                     "bx lr\n"
                     "3:\n\t"
                     "b lux__fx_mul_hi_other\n\t"
                     ".p2align 2\n"
                     "4:\n\t"
                     ".word 0x7fffffff\n\t"
                     ".syntax divided");
}
lux_fixed lux__fx_mul_hi_other(lux_fixed a, int64_t r) { return lux__fx_mul_hi_c(a, r); }
#undef DIV_2BY1
#undef UMUL64
/* (dn, v and shift at +0, +4 and +8, as the loads above take them) */
typedef char divisor_layout[offsetof(lux__divisor, v) == 4 && offsetof(lux__divisor, shift) == 8 ? 1 : -1];
#else
#if !LUX__NATIVE_DIV64 /* (only the reciprocal of lux__divisor_init needs it) */
/* high word of a b (32 x 32 -> 64); on Armv6-M from 16-bit halves, all in 32-bit words */
static uint32_t umulhi32(uint32_t a, uint32_t b)
{
#if !LUX__MUL_HALVES
    return (uint32_t)(((uint64_t)a * b) >> 32); /* one instruction where the core has it */
#else
    uint32_t ah = a >> 16, al = a & 0xffffu, bh = b >> 16, bl = b & 0xffffu;
    uint32_t lh = al * bh, hl = ah * bl;
    uint32_t mid = ((al * bl) >> 16) + (lh & 0xffffu) + (hl & 0xffffu); /* < 3 * 2^16 */
    return ah * bh + (lh >> 16) + (hl >> 16) + (mid >> 16);
#endif
}
#endif

void lux__divisor_init(lux__divisor *dv, uint32_t d)
{
    int sh = lux__clz32(d);
    uint32_t dn = d << sh;
#if LUX__NATIVE_DIV64
    dv->dn = dn;
    dv->v = 0;
    dv->shift = sh;
#else
    uint32_t v = UINT32_MAX; /* dn = 2^31: 2^64 / dn - 2^32 is 2^32 itself, v one below */
    if (dn != 0x80000000u) {
        /* f ~ 2^32 (1 / D - 1), D = dn 2^-32, from below: with w = 2 - 2D in (0, 1), the cubic
         * (128 w^3 + 160 w - 1) / 289 has relative error 1 - D (1 + f) in [0, 1/289] (it is
         * (1 + T4(4D - 3)) / 578, T4 Chebyshev's quartic), every truncation lowering it; then
         * Newton's x' = x (2 - D x) as f' = f + e + f e with e = 1 - D (1 + f) >= 0: the error
         * squares each step (2^-8.2, 2^-16.4, 2^-32.8) and stays below, so every word is unsigned
         * and nothing overflows. No table: 512 bytes less for a few multiplies per divisor. */
        uint32_t w = (0u - dn) >> 15;                   /* w 2^16 */
        uint32_t w3 = (((w * w) >> 16) * w) >> 16;      /* w^3 2^16 */
        uint32_t sum = w * 36283u + w3 * 29026u;        /* (160 w + 128 w^3) / 289 2^32, < 2^32 */
        uint32_t f = sum > 14861480u ? sum - 14861480u : 0; /* less 2^32 / 289, not below 0 */
        for (int i = 0; i < 2; i++) {
            uint32_t e = 0u - dn - umulhi32(dn, f);
            f += e + umulhi32(e, f);
        }
        v = f;
    }
    /* exact: the remainder 2^64 - 1 - (2^32 + v) dn must lie in [0, dn) */
    int64_t rem = (int64_t)(~(uint64_t)0 - ((uint64_t)dn << 32) - lux__mulu32(v, dn));
    while (rem < 0) { v--; rem += dn; }
    while (rem >= (int64_t)dn) { v++; rem -= dn; }
    dv->dn = dn;
    dv->v = v;
    dv->shift = sh;
#endif
}

uint64_t lux__udiv64_by(uint64_t n, const lux__divisor *dv, uint32_t *rem)
{
#if LUX__NATIVE_DIV64
    uint32_t d = dv->dn >> dv->shift;
    uint64_t q = n / d;
    if (rem) *rem = (uint32_t)(n - q * d);
    return q;
#else
    int sh = dv->shift;
    uint32_t hi = (uint32_t)(n >> 32), lo = (uint32_t)n;
    /* n << sh as three words n2 n1 n0; n2 < 2^sh <= dn */
    uint32_t n2 = sh ? hi >> (32 - sh) : 0;
    uint32_t n1 = sh ? (hi << sh) | (lo >> (32 - sh)) : hi;
    uint32_t n0 = lo << sh;
    uint32_t r, qh = 0, ql;
    if (n2 == 0 && n1 < dv->dn) r = n1; /* a quotient under 2^32: one step */
    else qh = lux__div_2by1(dv, n2, n1, &r);
    ql = lux__div_2by1(dv, r, n0, &r);
    if (rem) *rem = r >> sh;
    return ((uint64_t)qh << 32) | ql;
#endif
}
#endif /* LUX__ARMV6M_ASM */

lux_fixed lux__fx_div(lux_fixed a, lux_fixed b)
{
    if (b == 0) return a > 0 ? LUX__FX_MAX : a < 0 ? LUX__FX_MIN : 0;
    int64_t n = (int64_t)a * 65536;
    int64_t half = (b > 0 ? b : -(int64_t)b) / 2;
    n += n >= 0 ? half : -half; /* round to nearest: / truncates toward zero, so away from it by half */
    return lux__fx_sat64(n / b);
}

lux_fixed lux__fx_muldiv(lux_fixed a, lux_fixed b, lux_fixed c)
{
    if (c == 0) {
        int64_t p = (int64_t)a * b;
        return p > 0 ? LUX__FX_MAX : p < 0 ? LUX__FX_MIN : 0;
    }
    int64_t n = (int64_t)a * b;
    int64_t half = (c > 0 ? c : -(int64_t)c) / 2;
    n += n >= 0 ? half : -half;
    return lux__fx_sat64(n / c);
}

/* floor(sqrt(x)), bit by bit in 32-bit words (16 steps of a compare and a subtract) */
static uint32_t isqrt32(uint32_t x)
{
    uint32_t root = 0, bit = (uint32_t)1 << 30;
    while (bit > x) bit >>= 2;
    while (bit) {
        uint32_t t = root + bit;
        if (x >= t) { x -= t; root = (root >> 1) + bit; }
        else root >>= 1;
        bit >>= 2;
    }
    return root;
}

/* floor(sqrt(v)) of a 64-bit value. v is scaled by 4^k into [2^62, 2^64) (the root scales by 2^k,
 * and flooring twice is flooring once); the top word's root r0 (16 bits, exact) is refined by one
 * Newton step a' = (a + v / a) / 2 from a = r0 2^16 <= sqrt(v): a' lies in [sqrt(v), sqrt(v) + 1)
 * since a is within 2^16 of the root (the error after the step is (sqrt(v) - a)^2 / 2a < 1), so
 * floor(a') is the root or one above it, which one exact square decides. The step's quotient
 * (v - a^2) / 2a is a 32-bit division: v - a^2 = rem 2^32 + lo with rem <= 2 r0. */
uint32_t lux__isqrt64(uint64_t v)
{
    if (v == 0) return 0;
    int k = (64 - lux__bit_length64(v)) / 2;
    uint64_t vn = v << (2 * k);
    uint32_t x = (uint32_t)(vn >> 32), lo = (uint32_t)vn;
    uint32_t r0 = isqrt32(x); /* in [2^15, 2^16) */
    uint32_t rem = x - r0 * r0;
    uint64_t r = ((uint64_t)r0 << 16) + (((rem << 15) + (lo >> 17)) / r0); /* floor(a'), <= 2^32 */
    if (r > UINT32_MAX) r = UINT32_MAX;
    if (lux__mulu32((uint32_t)r, (uint32_t)r) > vn) r--;
    return (uint32_t)r >> k;
}
/* a straight-line seed and three Newton steps y' = y (3 - M y^2) / 2 */
int64_t lux__fx_rsqrt_q32(uint64_t q, lux_fixed *len)
{
    /* q = m 4^j, m in [2^30, 2^32): with e bits, j = ceil((e - 32) / 2) */
    int j = (lux__bit_length64(q) + 33) / 2 - 32;
    uint32_t m = (uint32_t)(j >= 0 ? q >> (2 * j) : q << (-2 * j));
    /* M = m 2^-32 in [1/4, 1): 1/sqrt(M) ~ 2.13 - 1.215 M within 8.7%; two steps on 16-bit values
     * with plain 32-bit products (-> 1.1% -> 2^-12.4), the last in 32-bit precision */
    uint32_t m16 = m >> 16;                               /* Q0.16 */
    uint32_t y16 = 69796u - ((39813u * m16) >> 16);       /* Q1.15 */
    for (int it = 0; it < 2; it++) {
        uint32_t t16 = (m16 * y16) >> 16;                 /* ~ sqrt(M), Q1.15 */
        uint32_t u16 = (t16 * y16) >> 15;                 /* ~ 1, Q1.15 */
        y16 = (y16 * ((0x18000u - u16) >> 1)) >> 15;
    }
    uint32_t y = y16 << 15;                               /* Q2.30 */
    {
        uint32_t t = (uint32_t)(lux__mulu32(m, y) >> 32);  /* m y 2^-32 ~ sqrt(M), Q2.30 */
        uint32_t u = (uint32_t)(lux__mulu32(t, y) >> 30);  /* M y^2 ~ 1, Q2.30 */
        y = (uint32_t)(lux__mulu32(y, 0xc0000000u - u) >> 31);
    }
    if (len) {
        uint32_t t = (uint32_t)(lux__mulu32(m, y) >> 32); /* sqrt(m 2^-32) in Q2.30 */
        int sh = 14 - j;                                  /* sqrt(q) = t 2^(j - 14) */
        if (sh > 0) *len = (lux_fixed)((t + (1u << (sh - 1))) >> sh);
        else *len = (t >> (31 + sh)) ? LUX__FX_MAX : (lux_fixed)(t << -sh);
    }
    if (j > 0) return (int64_t)((y + (1u << (j - 1))) >> j);
    return (int64_t)y << -j;
}

lux_fixed lux__fx_sqrt(lux_fixed a)
{
    if (a <= 0) return 0;
    /* sqrt(a / 2^16) * 2^16 = sqrt(a * 2^16); +1/2 ulp by rounding the radicand's root */
    uint64_t r = lux__isqrt64((uint64_t)a << 16);
    uint64_t rr = lux__mulu32((uint32_t)r, (uint32_t)r) + r; /* (r + 1/2)^2 - 1/4: round to nearest */
    if (((uint64_t)a << 16) > rr) r++;
    return (lux_fixed)r;
}

lux_fixed lux__fx_rsqrt(lux_fixed a)
{
    if (a <= 0) return LUX__FX_MAX;
    /* a 2^-16 is q 2^-32 for q = a 2^16; 1 / sqrt of it with 30 fraction bits, down to 16 */
    int64_t r = (lux__fx_rsqrt_q32((uint64_t)a << 16, NULL) + (1 << 13)) >> 14;
    return r > INT32_MAX ? LUX__FX_MAX : (lux_fixed)r;
}

lux_fixed lux__fx_length3(lux_fixed x, lux_fixed y, lux_fixed z)
{
    uint64_t s = lux__fx_sumsq3(x, y, z); /* units 2^-32; three squares of 2^62 still fit */
    uint64_t r = lux__isqrt64(s);                          /* units 2^-16 */
    if (lux__mulu32((uint32_t)r, (uint32_t)r) + r < s) r++;
    return r > INT32_MAX ? LUX__FX_MAX : (lux_fixed)r;
}

int lux__fx_normalize3(lux_fixed v[3])
{
    /* scale the vector up until its largest component has 30 bits, so a short vector (a normal
     * under a small scale) keeps its direction to 2^-30, not to one part in its few raw units */
    uint32_t m = 0;
    for (int i = 0; i < 3; i++) { uint32_t a = v[i] < 0 ? (uint32_t)0 - (uint32_t)v[i] : (uint32_t)v[i]; if (a > m) m = a; }
    if (m == 0) return 0;
    int k = lux__clz32(m) - 2; /* m * 2^k in [2^29, 2^30); m <= 2^31, and k = -1 from 2^30 on */
    if (k < -1) k = -1;
    int32_t w[3];
    uint64_t ssum = 0;
    for (int i = 0; i < 3; i++) {
        w[i] = k >= 0 ? (int32_t)((uint32_t)v[i] << k) : (int32_t)((int64_t)v[i] / 2); /* |w| <= 2^30 */
        ssum += (uint64_t)lux__muls32(w[i], w[i]); /* 3 * 2^60 < 2^62 */
    }
    int64_t r = (int64_t)lux__isqrt64(ssum); /* in [2^29, 2^31) */
    if (r == 0) return 0;
    /* one division for the three components (Cortex-M0 has no divider); |w| <= r, so
     * |w * inv| <= 2^62 + r fits */
    uint64_t inv = (((uint64_t)1 << 62) + (uint64_t)(r / 2)) / (uint32_t)r; /* <= 2^33 */
    uint32_t inv_lo = (uint32_t)inv, inv_hi = (uint32_t)(inv >> 32);
    for (int i = 0; i < 3; i++) {
        /* the unit component times 2^62: w inv as w inv_lo + w inv_hi 2^32, inv_hi <= 2 */
        int64_t hi = inv_hi == 0 ? 0 : inv_hi == 1 ? (int64_t)w[i] : 2 * (int64_t)w[i];
        int64_t p = lux__mulsu32(w[i], inv_lo) + hi * 4294967296;
        /* rounded to nearest, ties up, for either sign (a division would truncate a negative
         * component toward zero: (0, 0, -1) came out (0, 0, -65535)); >> of a negative value is
         * the arithmetic shift here, as everywhere in lux (GCC and Clang document it) */
        v[i] = (lux_fixed)((p + ((int64_t)1 << 45)) >> 46);
    }
    return 1;
}

/* Quadratic interpolation through t[0..2] at u = f 2^-k (Newton's forward differences):
 * t0 + u (d1 + (u - 1) d2 / 2). Against linear interpolation it lets the tables have a quarter
 * (log2) and an eighth (exp2) of the entries at a smaller error (7e-7 and 1e-7 for the
 * interpolation itself; with the inputs' rounding, measured: exp2 9.8e-7 relative, log2 2.3e-5
 * for bases above 2, whose low bits log2_q30 shifts away; such bases come only from
 * unnormalised vectors, and tests/core/test_light_powers.c holds the powers lighting uses). */
static int64_t quad_interp(const uint32_t *t, uint32_t f, int k)
{
    int64_t d1 = (int64_t)t[1] - t[0], d2 = (int64_t)t[2] - t[1] - d1;
    int64_t c = d1 + ((((int64_t)f - ((int64_t)1 << k)) * d2) >> (k + 1));
    return (int64_t)t[0] + (((int64_t)f * c + ((int64_t)1 << (k - 1))) >> k);
}

/* log2(x) for x > 0 S15.16, as Q2.30 in an int64 (-16 * 2^30 .. 15 * 2^30). */
static int64_t log2_q30(lux_fixed x)
{
    uint32_t m = (uint32_t)x;
    int e = 0; /* x = m 2^-16 2^-e with m in [2^16, 2^17) */
    while (m < 0x10000u) { m <<= 1; e++; }
    while (m >= 0x20000u) { m >>= 1; e--; }
    uint32_t t = m - 0x10000u; /* 64 steps of 2^10 */
    return quad_interp(lux__log2_table + (t >> 10), t & 0x3ffu, 10) - (int64_t)e * ((int64_t)1 << 30);
}

/* 2^y for y in Q2.30 (int64), as S15.16, saturated. */
static lux_fixed exp2_q30(int64_t y)
{
    if (y >= (int64_t)15 << 30) return LUX__FX_MAX;
    int64_t ny = -y;
    int64_t n = ny >= 0 ? ny >> 30 : -((-ny + ((1 << 30) - 1)) >> 30); /* floor(ny / 2^30) */
    if (n >= 17) return 0; /* below half an ulp of S15.16 */
    uint32_t f = (uint32_t)(ny - n * ((int64_t)1 << 30)); /* 2^-ny = 2^-n 2^-f, f in [0, 1) */
    /* 32 steps of 2^25, interpolated at 2^-21 */
    uint64_t v = (uint64_t)quad_interp(lux__exp2_table + (f >> 25), (f >> 9) & 0xffffu, 16); /* 2^-f in Q1.31 */
    int sh = 15 + (int)n;
    if (sh <= 0) {
        uint64_t r = v << -sh;
        return r > INT32_MAX ? LUX__FX_MAX : (lux_fixed)r;
    }
    return (lux_fixed)((v + ((uint64_t)1 << (sh - 1))) >> sh);
}

lux_fixed lux__fx_pow(lux_fixed x, lux_fixed s)
{
    if (s <= 0) return LUX_FIXED_ONE; /* x^0 = 1, including 0^0 as GL */
    if (x <= 0) return 0;
    if (x == LUX_FIXED_ONE) return LUX_FIXED_ONE;
    /* x > 1 happens: GL lights unnormalised normals as they are, and (n.h)^s grows past 1 */
    int64_t l = log2_q30(x);          /* |l| <= 16 * 2^30 */
    int64_t y = (l * s) / 65536;      /* |l * s| < 2^34 * 2^23 = 2^57: fits */
    return exp2_q30(y);
}

/* sin and cos of x radians, x in [0, pi/4], Q2.30, by their Taylor series (series error < 1e-9;
 * with the truncated degrees-to-radians product before it, measured up to 2.02 units of 2^-30). */
static void sincos_q30(int64_t x, int64_t *s, int64_t *c)
{
    /* in Horner's form, sin x = x (1 - x^2 / (2 3) (1 - x^2 / (4 5) (1 - ...))) and cos x =
     * 1 - x^2 / (1 2) (1 - x^2 / (3 4) (...)), innermost factor first (a loop: this runs when a
     * matrix is built, and the unrolled 64-bit steps took 300 more bytes of the lighting core);
     * the first step's (x2 one) >> 30 is x2 itself */
    static const uint8_t ks[5] = {110, 72, 42, 20, 6}, kc[5] = {90, 56, 30, 12, 2};
    const int64_t one = (int64_t)1 << 30;
    int64_t x2 = (x * x) >> 30, ts = one, tc = one;
    for (int i = 0; i < 5; i++) {
        ts = one - ((x2 * ts) >> 30) / ks[i];
        tc = one - ((x2 * tc) >> 30) / kc[i];
    }
    *s = (x * ts) >> 30;
    *c = tc;
}

void lux__wd_sincos_deg(lux_fixed degrees, lux__wide *s, lux__wide *c)
{
    const int32_t full = 360 << 16, quarter = 90 << 16, eighth = 45 << 16;
    int32_t d = degrees % full;
    if (d < 0) d += full;
    int quadrant = d / quarter;
    int32_t r = d - quadrant * quarter;
    int swap = r > eighth;
    if (swap) r = quarter - r;
    /* pi/180 * 2^44, rounded: degrees S15.16 * this >> 30 = radians Q2.30 */
    const int64_t deg_to_rad = 307041569098LL;
    int64_t sn, cs;
    sincos_q30(((int64_t)r * deg_to_rad) >> 30, &sn, &cs);
    if (swap) { int64_t t = sn; sn = cs; cs = t; }
    switch (quadrant) {
    case 0: *s = sn; *c = cs; break;
    case 1: *s = cs; *c = -sn; break;
    case 2: *s = -sn; *c = -cs; break;
    default: *s = -cs; *c = sn; break;
    }
}

void lux__fx_sincos_deg(lux_fixed degrees, lux_fixed *s, lux_fixed *c)
{
    int64_t ss, cc;
    lux__wd_sincos_deg(degrees, &ss, &cc);
    *s = (lux_fixed)((ss + (1 << 13)) >> 14);
    *c = (lux_fixed)((cc + (1 << 13)) >> 14);
}
