/* Bare-metal console and exit through semihosting, for Arm (M profile: `bkpt 0xab`) and RISC-V
 * (the `slli x0, x0, 0x1f; ebreak; srai x0, x0, 7` sequence), both as QEMU implements them with
 * -semihosting-config enable=on. Operation numbers and the exit parameter block are those of Arm's
 * "Semihosting for AArch32 and AArch64" specification, which the RISC-V semihosting spec reuses. */
#include <stddef.h>

#include "fw.h"

#define FW_SYS_WRITE0 0x04u          /* r1 = address of a NUL-terminated string */
#define FW_SYS_EXIT_EXTENDED 0x20u   /* r1 = address of { reason, exit code } */
#define FW_ADP_STOPPED_APPLICATION_EXIT 0x20026u

#if defined(__arm__)
static uintptr_t fw_semihost(uintptr_t op, uintptr_t arg)
{
    register uintptr_t r0 __asm__("r0") = op;
    register uintptr_t r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
#elif defined(__riscv)
/* The three instructions must be uncompressed and lie in one page: the function is 16-aligned. */
__asm__(".section .text.fw_semihost_trap,\"ax\",@progbits\n"
        ".balign 16\n"
        ".globl fw_semihost_trap\n"
        ".type fw_semihost_trap, @function\n"
        "fw_semihost_trap:\n"
        ".option push\n"
        ".option norvc\n"
        "    slli x0, x0, 0x1f\n"
        "    ebreak\n"
        "    srai x0, x0, 7\n"
        "    ret\n"
        ".option pop\n"
        ".size fw_semihost_trap, . - fw_semihost_trap\n");
uintptr_t fw_semihost_trap(uintptr_t op, uintptr_t arg);
static uintptr_t fw_semihost(uintptr_t op, uintptr_t arg)
{
    return fw_semihost_trap(op, arg);
}
#else
#error "semihost.c: unknown target (Arm or RISC-V expected); build fw_host.c for the host"
#endif

void fw_write(const char *text)
{
    (void)fw_semihost(FW_SYS_WRITE0, (uintptr_t)text);
}

void fw_exit(int code)
{
    static volatile uintptr_t block[2];
    block[0] = FW_ADP_STOPPED_APPLICATION_EXIT;
    block[1] = (uintptr_t)(unsigned)code;
    for (;;)
        (void)fw_semihost(FW_SYS_EXIT_EXTENDED, (uintptr_t)block);
}

void fw_show_rows(const uint16_t *rows, int count, int width, int height, int stride_bytes)
{
    (void)rows;
    (void)count;
    (void)width;
    (void)height;
    (void)stride_bytes;
}

/* The stack between these linker-script symbols is painted with FW_STACK_PAINT at reset. */
extern uint32_t __stack_bottom[], __stack_top[];
#define FW_STACK_PAINT 0xa5c3e10fu

void fw_stack_paint(void);
void fw_stack_paint(void)
{
    /* Paint up to 64 bytes below this function's frame: that part is not in use yet. */
    uint32_t *p = __stack_bottom;
    uint32_t *limit = (uint32_t *)__builtin_frame_address(0) - 16;
    while (p < limit)
        *p++ = FW_STACK_PAINT;
}

uint32_t fw_stack_used(void)
{
    const uint32_t *p = __stack_bottom;
    while (p < __stack_top && *p == FW_STACK_PAINT)
        p++;
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)p);
}
