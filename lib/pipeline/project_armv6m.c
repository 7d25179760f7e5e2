/* The fixed-point projection (primitive.inc's project) in Armv6-M instructions, for the Cortex-M0
 * and M0+ (LUX__ARMV6M_ASM; elsewhere this file is empty and the C serves).
 *
 * gcc -Os did the three window coordinates' 64-bit products, roundings, quotients (through
 * lux__sdiv64_by) and clamps in some 460 instructions a vertex besides the reciprocal of w; here
 * each product is four MULS with carries, the rounding and the signs are done in words, and the
 * quotients are lux__udiv64_by's (its assembly): about 330. The same integers, so the same window
 * positions and bytes (make test-cross: the bunny frame and embedded/fw_math.c's projections
 * against the C formula). */
#include "lux_internal.h"
#include "math/fixed.h"
#include "math/asm_armv6m.h"

#if LUX__ARMV6M_ASM
/* n (r1:r0, signed 64-bit) to round(n / w) with ties away from zero, as project's
 * lux__sdiv64_by((n +- w/2)): |n| + w/2 divided by the frame's divisor (at sp), the sign restored;
 * r2 .. r5 clobbered (r4 the sign) */
#define ROUND_DIV                                                                                        \
    "asrs r4, r1, #31\n\t"                                                                               \
    "eors r0, r4\n\t"                                                                                    \
    "eors r1, r4\n\t"                                                                                    \
    "subs r0, r0, r4\n\t"                                                                                \
    "sbcs r1, r4\n\t"               /* |n| */                                                            \
    "ldr r5, [sp, #12]\n\t"                                                                              \
    "ldr r5, [r5, #12]\n\t"                                                                              \
    "lsrs r5, r5, #1\n\t"           /* w / 2 (w > 0) */                                                  \
    "movs r2, #0\n\t"                                                                                    \
    "adds r0, r0, r5\n\t"                                                                                \
    "adcs r1, r2\n\t"                                                                                    \
    "mov r2, sp\n\t"                                                                                     \
    "movs r3, #0\n\t"                                                                                    \
    "bl lux__udiv64_by\n\t"                                                                              \
    "eors r0, r4\n\t"                                                                                    \
    "eors r1, r4\n\t"                                                                                    \
    "subs r0, r0, r4\n\t"                                                                                \
    "sbcs r1, r4\n\t"
/* r1:r0 = r0 r1 (signed 32 x 32 -> 64); r2 .. r4 clobbered */
#define SMUL64 LUX__ASM_SMUL64("r0", "r1", "r2", "r4", "r3") "movs r0, r4\n\t" "movs r1, r2\n\t"
/* r0 = r1:r0 clamped to +-lim (the word at label 9); r2 clobbered; L a label number */
#define CLAMP_LIM(L)                                                                                     \
    "asrs r2, r0, #31\n\t"                                                                               \
    "cmp r1, r2\n\t"                                                                                     \
    "bne 2" L "f\n\t"               /* beyond 32 bits: by the sign */                                    \
    "ldr r2, 9f\n\t"                                                                                     \
    "cmp r0, r2\n\t"                                                                                     \
    "bgt 3" L "f\n\t"                                                                                    \
    "rsbs r2, r2, #0\n\t"                                                                                \
    "cmp r0, r2\n\t"                                                                                     \
    "bge 4" L "f\n"                                                                                      \
    "3" L ":\n\t"                                                                                        \
    "movs r0, r2\n\t"                                                                                    \
    "b 4" L "f\n"                                                                                        \
    "2" L ":\n\t"                                                                                        \
    "ldr r0, 9f\n\t"                                                                                     \
    "cmp r1, #0\n\t"                                                                                     \
    "bge 4" L "f\n\t"                                                                                    \
    "rsbs r0, r0, #0\n"                                                                                  \
    "4" L ":\n\t"
LUX__ASM_FUNCTION void lux__project_armv6m(const int32_t c[4] LUX__ASM_ARG, const int *vp LUX__ASM_ARG,
                                                         int height LUX__ASM_ARG, lux__rvert *rv LUX__ASM_ARG)
{
    __asm__ volatile(".syntax unified\n\t"
                     "push {r4, r5, r6, r7, lr}\n\t"
                     "sub sp, #28\n\t"           /* [0]: w's divisor; [12] c, [16] vp, [20] rv, [24] fh */
                     "str r0, [sp, #12]\n\t"
                     "str r1, [sp, #16]\n\t"
                     "str r3, [sp, #20]\n\t"
                     "lsls r2, r2, #8\n\t"
                     "str r2, [sp, #24]\n\t"
                     "ldr r1, [r0, #12]\n\t"
                     "mov r0, sp\n\t"
                     "bl lux__divisor_init\n\t"
                     /* x: ox + round(c0 sx / w), sx = vp[2] 2^7, ox = vp[0] 2^8 + sx */
                     "ldr r0, [sp, #12]\n\t"
                     "ldr r0, [r0, #0]\n\t"
                     "ldr r1, [sp, #16]\n\t"
                     "ldr r1, [r1, #8]\n\t"
                     "lsls r1, r1, #7\n\t"
                     SMUL64
                     ROUND_DIV
                     "ldr r2, [sp, #16]\n\t"
                     "ldr r3, [r2, #0]\n\t"
                     "lsls r3, r3, #8\n\t"
                     "ldr r2, [r2, #8]\n\t"
                     "lsls r2, r2, #7\n\t"
                     "adds r3, r3, r2\n\t"
                     "asrs r2, r3, #31\n\t"
                     "adds r0, r0, r3\n\t"
                     "adcs r1, r2\n\t"
                     CLAMP_LIM("0")
                     "ldr r2, [sp, #20]\n\t"
                     "str r0, [r2, #8]\n\t"
                     /* y: fh - (oy + round(c1 sy / w)), sy = vp[3] 2^7, oy = vp[1] 2^8 + sy */
                     "ldr r0, [sp, #12]\n\t"
                     "ldr r0, [r0, #4]\n\t"
                     "ldr r1, [sp, #16]\n\t"
                     "ldr r1, [r1, #12]\n\t"
                     "lsls r1, r1, #7\n\t"
                     SMUL64
                     ROUND_DIV
                     "ldr r2, [sp, #16]\n\t"
                     "ldr r3, [r2, #4]\n\t"
                     "lsls r3, r3, #8\n\t"
                     "ldr r2, [r2, #12]\n\t"
                     "lsls r2, r2, #7\n\t"
                     "adds r3, r3, r2\n\t"       /* oy */
                     "ldr r2, [sp, #24]\n\t"
                     "subs r3, r2, r3\n\t"       /* fh - oy (both under 2^23) */
                     "asrs r2, r3, #31\n\t"
                     "subs r3, r3, r0\n\t"
                     "sbcs r2, r1\n\t"
                     "movs r0, r3\n\t"
                     "movs r1, r2\n\t"
                     CLAMP_LIM("1")
                     "ldr r2, [sp, #20]\n\t"
                     "str r0, [r2, #12]\n\t"
                     /* z: round(c2 2^29 / w) + 2^29, within 0 .. 2^30 */
                     "ldr r0, [sp, #12]\n\t"
                     "ldr r0, [r0, #8]\n\t"
                     "asrs r1, r0, #3\n\t"
                     "lsls r0, r0, #29\n\t"
                     ROUND_DIV
                     "movs r2, #1\n\t"
                     "lsls r2, r2, #29\n\t"
                     "movs r3, #0\n\t"
                     "adds r0, r0, r2\n\t"
                     "adcs r1, r3\n\t"
                     "lsls r2, r2, #1\n\t"       /* 2^30 */
                     "cmp r1, #0\n\t"
                     "blt 5f\n\t"
                     "bgt 6f\n\t"
                     "cmp r0, r2\n\t"
                     "bls 7f\n"
                     "6:\n\t"
                     "movs r0, r2\n\t"
                     "b 7f\n"
                     "5:\n\t"
                     "movs r0, #0\n"
                     "7:\n\t"
                     "ldr r2, [sp, #20]\n\t"
                     "str r0, [r2, #16]\n\t"
                     "ldr r0, [sp, #4]\n\t"      /* q: the reciprocal of w */
                     "str r0, [r2, #20]\n\t"
                     "add sp, #28\n\t"
                     "pop {r4, r5, r6, r7, pc}\n\t"
                     ".p2align 2\n"
                     "9:\n\t"
                     ".word 0x800000\n\t"        /* 4 LUX_MAX_SIZE LUX__SUB */
                     ".syntax divided");
}
#undef CLAMP_LIM
#undef SMUL64
#undef ROUND_DIV
/* (the offsets above: the window position at 8, 12 and 16, q at 20; the divisor's v at 4) */
typedef char project_layout[offsetof(lux__rvert, x) == 8 && offsetof(lux__rvert, y) == 12 &&
                                    offsetof(lux__rvert, z) == 16 && offsetof(lux__rvert, q) == 20 &&
                                    offsetof(lux__divisor, v) == 4 && LUX__SUB == 256 &&
                                    4 * LUX_MAX_SIZE * LUX__SUB == 0x800000 && LUX__Z_ONE == (1u << 30) ? 1 : -1];
#else
typedef int lux__project_armv6m_unused; /* (not an empty translation unit) */
#endif
