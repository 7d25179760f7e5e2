/* Linker script for the firmware test programs on QEMU's MPS2 boards (mps2-an385 Cortex-M3,
 * mps2-an386 Cortex-M4F; Armv6-M code for the M0+ runs on the M3 board). Memory as QEMU maps it:
 * 4 MB of SSRAM for code at 0x00000000 (the vector table sits at 0, VTOR's reset value) and 4 MB
 * for data at 0x20000000. The bunny scene needs about 260 KB of RAM (docs/embedded.md). */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(fw_reset)
__stack_size = DEFINED(__stack_size) ? __stack_size : 0x4000;

SECTIONS
{
    .vectors : { KEEP(*(.vectors)) } > CODE
    .text : {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > CODE
    .ARM.exidx : { *(.ARM.exidx .ARM.exidx.*) } > CODE
    .data : {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
    .stack (NOLOAD) : {
        . = ALIGN(8);
        __stack_bottom = .;
        . += __stack_size;
        __stack_top = .;
    } > RAM
    /DISCARD/ : { *(.comment) *(.ARM.attributes.discard) }
}
