/* Platform-independent parts of the firmware support: markers and number formatting. */
#include "fw.h"

/* Each marker stores a different value, so no compiler or linker merges two of them into one
 * address (the counting plugin tells them apart by address). */
volatile uint32_t fw_mark_state;

#if defined(__GNUC__)
#define FW_NOINLINE __attribute__((noinline))
#else
#define FW_NOINLINE
#endif

FW_NOINLINE void fw_mark_begin(void) { fw_mark_state = 1u; }
FW_NOINLINE void fw_mark_end(void) { fw_mark_state = 2u; }
FW_NOINLINE void fw_mark_pause(void) { fw_mark_state = 3u; }
FW_NOINLINE void fw_mark_resume(void) { fw_mark_state = 4u; }

void fw_write_u32(uint32_t value)
{
    char text[11];
    int i = 10;
    text[i] = '\0';
    do {
        text[--i] = (char)('0' + value % 10u);
        value /= 10u;
    } while (value != 0u);
    fw_write(&text[i]);
}

void fw_write_hex64(uint64_t value)
{
    static const char digits[] = "0123456789abcdef";
    char text[17];
    int i;
    for (i = 15; i >= 0; i--) {
        text[i] = digits[value & 15u];
        value >>= 4;
    }
    text[16] = '\0';
    fw_write(text);
}

uint32_t fw_xorshift32(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return x;
}
