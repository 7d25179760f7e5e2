/* Negative control for embedded/check-no-float.sh --libc: code that slipped a C library call in
 * (the core may need memset, memcpy and memmove, and libgcc's integer helpers, nothing else).
 * `make cross` compiles it exactly as the core and fails unless the check flags strlen. */
#include <stddef.h>

size_t strlen(const char *s); /* (declared by hand: the core builds have no libc headers) */
size_t lux_negative_name_length(const char *name);
size_t lux_negative_name_length(const char *name)
{
    return strlen(name);
}
