/* Reset for the RV32 firmware under QEMU's `virt` board (-bios none: the board's reset code jumps to
 * the ELF entry in machine mode). Sets the stack, copies .data (a no-op when it is linked in place),
 * clears .bss, runs main and exits through semihosting. Symbols from embedded/rv32-virt.ld. */
#include <stdint.h>

#include "fw.h"

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];

int main(void);
void fw_reset(void);
void fw_trap(void);
void fw_stack_paint(void);

__asm__(".section .text.start,\"ax\",@progbits\n"
        ".globl _start\n"
        "_start:\n"
        "    la sp, __stack_top\n"
        "    la t0, fw_trap_entry\n"
        "    csrw mtvec, t0\n"
        "    j fw_reset\n"
        ".balign 4\n"
        "fw_trap_entry:\n"
        "    j fw_trap\n");

void fw_trap(void)
{
    fw_write("fw: unexpected trap\n");
    fw_exit(3);
}

void fw_reset(void)
{
    uint32_t *src = __data_load, *dst = __data_start;
    if (src != dst)
        while (dst < __data_end)
            *dst++ = *src++;
    for (dst = __bss_start; dst < __bss_end; dst++)
        *dst = 0u;
    fw_stack_paint();
    fw_exit(main());
}
