/* Armv6-M assembly text shared by the core's naked and inline assembly (LUX__ARMV6M_ASM): the
 * 32 x 32 -> 64 products a Cortex-M0 has no instruction for, as four 16 x 16 MULS with their
 * carries (the same bits as fixed.h's lux__muls32_words and lux__mulu32_halves). Each macro is a
 * string of instructions over the registers it is given by name. */
#ifndef LUX_MATH_ASM_ARMV6M_H
#define LUX_MATH_ASM_ARMV6M_H

/* A function that is assembly only (no prologue of GCC's: the assembly saves what it uses), and
 * its arguments, which only the assembly reads (in r0 .. r3 and on the stack, by the AAPCS) */
#define LUX__ASM_FUNCTION __attribute__((naked, noinline))
#define LUX__ASM_ARG __attribute__((unused))

/* HI:LO = A B, signed; A, B and T clobbered (all five distinct low registers) */
#define LUX__ASM_SMUL64(A, B, HI, LO, T)                                                                   \
    "asrs " HI ", " A ", #16\n\t"   /* ah */                                                              \
    "uxth " A ", " A "\n\t"         /* al */                                                              \
    "asrs " T ", " B ", #16\n\t"    /* bh */                                                              \
    "uxth " B ", " B "\n\t"         /* bl */                                                              \
    "movs " LO ", " A "\n\t"                                                                              \
    "muls " LO ", " B "\n\t"        /* al bl, unsigned */                                                 \
    "muls " A ", " T "\n\t"         /* al bh, signed: under 2^31 */                                       \
    "muls " B ", " HI "\n\t"        /* ah bl */                                                           \
    "muls " HI ", " T "\n\t"        /* ah bh */                                                           \
    "lsls " T ", " B ", #16\n\t"                                                                          \
    "asrs " B ", " B ", #16\n\t"                                                                          \
    "adds " LO ", " LO ", " T "\n\t"                                                                      \
    "adcs " HI ", " B "\n\t"                                                                              \
    "lsls " T ", " A ", #16\n\t"                                                                          \
    "asrs " A ", " A ", #16\n\t"                                                                          \
    "adds " LO ", " LO ", " T "\n\t"                                                                      \
    "adcs " HI ", " A "\n\t"

/* T1:L = A B, unsigned; A and B kept, T0, T2 and T3 clobbered */
#define LUX__ASM_UMUL64(A, B, T0, T1, T2, T3, L)                                                           \
    "uxth " T0 ", " A "\n\t"                                                                              \
    "lsrs " T1 ", " A ", #16\n\t"                                                                         \
    "uxth " T2 ", " B "\n\t"                                                                              \
    "lsrs " T3 ", " B ", #16\n\t"                                                                         \
    "movs " L ", " T0 "\n\t"                                                                              \
    "muls " L ", " T2 "\n\t"        /* al bl */                                                           \
    "muls " T0 ", " T3 "\n\t"       /* al bh */                                                           \
    "muls " T2 ", " T1 "\n\t"       /* ah bl */                                                           \
    "muls " T1 ", " T3 "\n\t"       /* ah bh */                                                           \
    "lsls " T3 ", " T0 ", #16\n\t"                                                                        \
    "lsrs " T0 ", " T0 ", #16\n\t"                                                                        \
    "adds " L ", " L ", " T3 "\n\t"                                                                       \
    "adcs " T1 ", " T0 "\n\t"                                                                             \
    "lsls " T3 ", " T2 ", #16\n\t"                                                                        \
    "lsrs " T2 ", " T2 ", #16\n\t"                                                                        \
    "adds " L ", " L ", " T3 "\n\t"                                                                       \
    "adcs " T1 ", " T2 "\n\t"

#endif
