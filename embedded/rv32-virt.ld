/* Linker script for the RV32 firmware on QEMU's `virt` board: RAM from 0x80000000 (128 MB by
 * default; 8 MB used here), code and data together, loaded in place by QEMU's ELF loader. */
MEMORY
{
    RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 8M
}

ENTRY(_start)
__stack_size = DEFINED(__stack_size) ? __stack_size : 0x4000;

SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
        *(.rodata .rodata.* .srodata .srodata.*)
        . = ALIGN(4);
    } > RAM
    .data : {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.* .sdata .sdata.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* .sbss .sbss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
    .stack (NOLOAD) : {
        . = ALIGN(16);
        __stack_bottom = .;
        . += __stack_size;
        __stack_top = .;
    } > RAM
}
