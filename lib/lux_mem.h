/* memcpy, memset and memmove: the only library functions the core calls. <string.h> is not one of
 * C99's freestanding headers (riscv64-unknown-elf has none), so a freestanding build declares
 * them itself and the firmware provides them, as every bare-metal C toolchain expects. */
#ifndef LUX_MEM_H
#define LUX_MEM_H
#include <stddef.h>
#if defined(__STDC_HOSTED__) && __STDC_HOSTED__ == 0
void *memcpy(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);
void *memmove(void *dst, const void *src, size_t n);
#else
#include <string.h>
#endif
#endif
