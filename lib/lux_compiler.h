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
#endif
