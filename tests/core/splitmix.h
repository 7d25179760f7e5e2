/* splitmix64 (Steele, Lea, Flood: "Fast splittable pseudorandom number generators", 2014): the
 * deterministic 64-bit generator of the fixed-point tests, one state per test file. */
#ifndef LUX_TESTS_CORE_SPLITMIX_H
#define LUX_TESTS_CORE_SPLITMIX_H
#include <stdint.h>

static inline uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
#endif
