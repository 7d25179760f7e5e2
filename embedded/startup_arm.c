/* Reset and vector table for the Arm M-profile firmware (Cortex-M0+, M3, M4F under QEMU's MPS2
 * boards). Written from the Armv6-M/Armv7-M Architecture Reference Manuals: the vector table holds
 * the initial stack pointer, then the reset handler and the exception handlers (Thumb addresses).
 * The symbols come from embedded/mps2.ld. */
#include <stdint.h>

#include "fw.h"

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern uint32_t __stack_top[];

int main(void);
void fw_reset(void);
void fw_fault(void);
void fw_stack_paint(void);

typedef void (*fw_handler)(void);
struct fw_vector_table {
    void *initial_sp;
    fw_handler handler[15];   /* reset, NMI, HardFault, MemManage, BusFault, UsageFault, 4 reserved,
                                 SVCall, DebugMonitor, reserved, PendSV, SysTick */
};

__attribute__((section(".vectors"), used))
const struct fw_vector_table fw_vectors = {
    __stack_top,
    { fw_reset, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, 0, 0, 0, 0,
      fw_fault, fw_fault, 0, fw_fault, fw_fault }
};

void fw_fault(void)
{
    fw_write("fw: unexpected exception (fault)\n");
    fw_exit(3);
}

void fw_reset(void)
{
    uint32_t *src = __data_load, *dst = __data_start;
    while (dst < __data_end)
        *dst++ = *src++;
    for (dst = __bss_start; dst < __bss_end; dst++)
        *dst = 0u;
    fw_stack_paint();
#if defined(__ARM_FP)
    /* CPACR (0xE000ED88): full access to coprocessors 10 and 11, the FPU. lux uses no floating point
     * (make cross checks it), but code built with -mfloat-abi=hard may expect the FPU enabled. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    fw_exit(main());
}
