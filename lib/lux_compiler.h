/* Inlining the core asks of the compiler. Loops specialised by constant arguments (a pixel format,
 * a primitive mode) need their helpers inlined to fold the constants: LUX__ALWAYS_INLINE. Helpers
 * that are only worth inlining for speed use LUX__INLINE_FAST, which leaves the choice to the
 * compiler under -Os (microcontroller builds keep their size). */
#ifndef LUX_COMPILER_H
#define LUX_COMPILER_H
#include <stddef.h>
#if defined(__GNUC__) || defined(__clang__)
#define LUX__ALWAYS_INLINE static inline __attribute__((always_inline))
#else
#define LUX__ALWAYS_INLINE static inline
#endif
#if defined(__OPTIMIZE_SIZE__)
#define LUX__INLINE_FAST static inline
#else
#define LUX__INLINE_FAST LUX__ALWAYS_INLINE
#endif
/* Ask for the object of `bytes` at p (every cache line it touches: 108 bytes may span three
 * lines) to be on its way into the cache, for reading (rw 0) or writing (1): with threads the other
 * core may hold it, and a miss to its cache costs hundreds of cycles. Nothing under -Os or without
 * the builtin. A 64-byte line is assumed; for constant `bytes` the loop unrolls. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__OPTIMIZE_SIZE__)
/* gcc turns a write prefetch into prefetcht0 unless built for PRFCHW, and a line fetched for
 * reading must still be taken from the other core at the store: prefetchw asks for it owned
 * (every x86-64 since AMD K8 and Intel Broadwell; older Intel cores execute it as a no-op) */
#if defined(__x86_64__) && !defined(__PRFCHW__)
#define LUX__PREFETCH_LINE(q, rw)                                                      \
    do {                                                                               \
        if (rw) __asm__ volatile("prefetchw %0" : : "m"(*(const char *)(q)));          \
        else __builtin_prefetch((q), 0);                                               \
    } while (0)
#else
#define LUX__PREFETCH_LINE(q, rw) __builtin_prefetch((q), rw)
#endif
#define LUX__PREFETCH(p, bytes, rw)                                                    \
    do {                                                                               \
        const char *lux__pf = (const char *)(const void *)(p);                         \
        for (size_t lux__k = 0; lux__k < (size_t)(bytes); lux__k += 64)               \
            LUX__PREFETCH_LINE(lux__pf + lux__k, rw);                                  \
        LUX__PREFETCH_LINE(lux__pf + (bytes) - 1, rw);                                 \
    } while (0)
#else
#define LUX__PREFETCH(p, bytes, rw) ((void)0)
#endif
/* Whether each thread takes one stretch of a draw's parts (lux__job_part, for its caches) or every
 * T-th part: microcontrollers (Arm's M profile, bare-metal RISC-V, Xtensa) have no data cache to
 * keep warm, and embedded/dual_core.c gives each core half of a batch's jobs without taking from
 * the other, so alternate parts balance their cores better (the bunny's two Cortex-M0+ cores:
 * 11.41 M and 11.13 M instructions alternating, 11.54 M and 11.02 M in halves). */
#if (defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M') || (defined(__riscv) && !defined(__linux__)) || \
    defined(__XTENSA__)
#define LUX__STRETCHED_JOBS 0
#else
#define LUX__STRETCHED_JOBS 1
#endif
/* Armv6-M assembly for the Cortex-M0's hottest code (the fixed-point kernels of lib/math, the
 * projection, the rasteriser's set-up, small triangles, spans and clears; math/asm_armv6m.h has
 * the pieces they share): GCC on Thumb-1 code only. LUX_NO_ASM keeps the C; clang takes the C (its assembler has no
 * divided syntax to return to, and the assembly is checked with GCC's code only: make test-cross). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__thumb__) && !defined(__thumb2__) && !defined(LUX_NO_ASM)
#define LUX__ARMV6M_ASM 1
#else
#define LUX__ARMV6M_ASM 0
#endif
#endif
