/* Inlining the core asks of the compiler. Loops specialised by constant arguments (a pixel format,
 * a primitive mode) need their helpers inlined to fold the constants: LUX__ALWAYS_INLINE. Helpers
 * that are only worth inlining for speed use LUX__INLINE_FAST, which leaves the choice to the
 * compiler under -Os (microcontroller builds keep their size). */
#ifndef LUX_COMPILER_H
#define LUX_COMPILER_H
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
/* Ask for the object of `bytes` at p (its first and last cache lines) to be on its way into the
 * cache, for reading (rw 0) or writing (1): with threads the other core may hold it, and a miss to
 * its cache costs hundreds of cycles. Nothing under -Os or without the builtin. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__OPTIMIZE_SIZE__)
#define LUX__PREFETCH(p, bytes, rw)                                          \
    do {                                                                     \
        __builtin_prefetch((const void *)(p), rw);                           \
        __builtin_prefetch((const char *)(const void *)(p) + (bytes) - 1, rw); \
    } while (0)
#else
#define LUX__PREFETCH(p, bytes, rw) ((void)0)
#endif
#endif
