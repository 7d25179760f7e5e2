/* The three C library functions the lux core may call (compilers emit them for struct copies and
 * clears), for bare-metal links without a C library. Word-wide when both pointers allow it, so the
 * instruction counts are not those of a byte loop. Build with -ffreestanding
 * -fno-tree-loop-distribute-patterns, or gcc turns these loops back into calls to themselves. */
#include <stddef.h>
#include <stdint.h>

void *memset(void *dst, int value, size_t n);
void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memmove(void *dst, const void *src, size_t n);

void *memset(void *dst, int value, size_t n)
{
    unsigned char *d = dst;
    unsigned char byte = (unsigned char)value;
    while (n > 0u && ((uintptr_t)d & 3u) != 0u) {
        *d++ = byte;
        n--;
    }
    if (n >= 4u) {
        uint32_t word = byte * 0x01010101u;
        uint32_t *w = (uint32_t *)(void *)d;
        while (n >= 4u) {
            *w++ = word;
            n -= 4u;
        }
        d = (unsigned char *)w;
    }
    while (n > 0u) {
        *d++ = byte;
        n--;
    }
    return dst;
}

void *memcpy(void *restrict dst, const void *restrict src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    if ((((uintptr_t)d | (uintptr_t)s) & 3u) == 0u) {
        uint32_t *wd = (uint32_t *)(void *)d;
        const uint32_t *ws = (const uint32_t *)(const void *)s;
        while (n >= 4u) {
            *wd++ = *ws++;
            n -= 4u;
        }
        d = (unsigned char *)wd;
        s = (const unsigned char *)ws;
    }
    while (n > 0u) {
        *d++ = *s++;
        n--;
    }
    return dst;
}

void *memmove(void *dst, const void *src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    if ((uintptr_t)d - (uintptr_t)s >= n)   /* no overlap with d after s: copy forwards */
        return memcpy(dst, src, n);
    while (n > 0u) {
        n--;
        d[n] = s[n];
    }
    return dst;
}
