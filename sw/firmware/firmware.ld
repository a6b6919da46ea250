/* The firmware's image in the core's local RAM (port::RAM_BASE, cpu.ram_bytes): vectors at 0,
   code, read-only data and the unwind tables C++ exceptions need, data, bss, then the heap
   (newlib's _sbrk) up to the stacks at the top. __ram_size is the smallest cpu.ram_bytes
   this image runs in. */
ENTRY(_start)
__ram_size = 16M;
__irq_stack_size = 16K;
MEMORY { ram (rwx) : ORIGIN = 0x00000000, LENGTH = __ram_size }
SECTIONS {
    .text : {
        KEEP(*(.vectors))
        *(.text .text.*)
        KEEP(*(.init)) KEEP(*(.fini))
    } > ram
    .rodata : { *(.rodata .rodata.*) } > ram
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > ram
    .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > ram
    .eh_frame : { KEEP(*(.eh_frame)) } > ram
    .init_array : {
        PROVIDE_HIDDEN(__preinit_array_start = .); KEEP(*(.preinit_array)) PROVIDE_HIDDEN(__preinit_array_end = .);
        PROVIDE_HIDDEN(__init_array_start = .); KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
        PROVIDE_HIDDEN(__init_array_end = .);
        PROVIDE_HIDDEN(__fini_array_start = .); KEEP(*(.fini_array)) PROVIDE_HIDDEN(__fini_array_end = .);
    } > ram
    .data : { *(.data .data.*) } > ram
    .bss (NOLOAD) : ALIGN(8) { __bss_start__ = .; *(.bss .bss.* COMMON) . = ALIGN(8); __bss_end__ = .; } > ram
    __heap_start = ALIGN(8);
    __stack_top = ORIGIN(ram) + LENGTH(ram) - __irq_stack_size;
    __irq_stack_top = ORIGIN(ram) + LENGTH(ram);
    __heap_end = __stack_top - 256K;  /* 256 KiB of SVC stack */
}
