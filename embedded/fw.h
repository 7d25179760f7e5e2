/* The firmware test programs' view of their platform: a console line, an exit code and markers.
 *
 * Two implementations: embedded/semihost.c (bare metal: Arm and RISC-V semihosting, used under QEMU)
 * and embedded/fw_host.c (stdio on the build machine). fw_scene.c and fw_bench.c use nothing else,
 * so the same source runs on both and must print the same checksum.
 *
 * Markers are empty functions that are never inlined: the instruction-counting QEMU plugin
 * (embedded/insn-count.c) is given their addresses and counts the instructions executed between
 * fw_mark_begin() and fw_mark_end(), leaving out what runs between fw_mark_pause() and
 * fw_mark_resume() (the test's own checksum code, which a real display driver would not run).
 */
#ifndef LUX_FW_H
#define LUX_FW_H

#include <stdint.h>

/* Write a NUL-terminated string to the console (no newline is added). */
void fw_write(const char *text);
/* Leave the program with `code` (0 = success); does not return. */
void fw_exit(int code);

void fw_mark_begin(void);
void fw_mark_end(void);
void fw_mark_pause(void);
void fw_mark_resume(void);

/* Called with each finished band of RGB565 rows (native byte order), top to bottom. Host: when the
 * environment variable FW_SCENE_PPM names a file, the frame is written there as a binary PPM, for
 * looking at; bare metal: nothing. */
void fw_show_rows(const uint16_t *rows, int count, int width, int height, int stride_bytes);

/* Bytes of the stack used so far (bare metal: the deepest byte written since reset, found by
 * painting the stack at reset; host: 0, unknown). */
uint32_t fw_stack_used(void);

/* The test programs' random numbers: xorshift32 (Marsaglia 2003) of *state, which must not be 0. */
uint32_t fw_xorshift32(uint32_t *state);

/* Small formatting helpers without printf (which would pull float code into a bare-metal link). */
void fw_write_u32(uint32_t value);         /* decimal */
void fw_write_hex64(uint64_t value);       /* 16 lower-case hex digits */

#endif
