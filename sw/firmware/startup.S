@ Reset and exception entry of the bare-metal firmware (ARMv7-A, ARM state, MMU and caches
@ off: every access is strongly ordered, so the driver's volatile accesses need no barriers).
@ The vector table sits at address 0 (SCTLR.V = 0, VBAR reset value 0). Reset gives each mode
@ its stack, enables VFP/NEON, zeroes .bss, runs the constructors and main, and reports its
@ return through the port's EXIT register (firmware_exit). Only the IRQ is handled: the other
@ exceptions are faults that the platform reports itself (it stops before one is taken).
    .syntax unified
    .arm
    .section .vectors, "ax"
    .global _start
_start:
    b reset
    b .                     @ undefined instruction
    b .                     @ SVC
    b .                     @ prefetch abort
    b .                     @ data abort
    b .
    b irq_entry
    b .                     @ FIQ

    .text
reset:
    cps #0x12               @ IRQ mode: its banked stack
    ldr sp, =__irq_stack_top
    cps #0x13               @ SVC mode, where main runs
    ldr sp, =__stack_top
    mrc p15, 0, r0, c1, c0, 2
    orr r0, r0, #(0xF << 20)  @ CPACR: cp10 and cp11 (VFP, NEON) full access
    mcr p15, 0, r0, c1, c0, 2
    isb
    mov r0, #0x40000000     @ FPEXC.EN
    vmsr fpexc, r0
    ldr r0, =__bss_start__
    ldr r1, =__bss_end__
    mov r2, #0
1:  cmp r0, r1
    strlo r2, [r0], #4
    blo 1b
    bl __libc_init_array
    bl main
    bl firmware_exit        @ does not return

@ IRQ: save what the AAPCS lets a C function clobber, call the handler, return to the
@ interrupted instruction (LR_irq - 4) restoring CPSR from SPSR_irq.
irq_entry:
    sub lr, lr, #4
    push {r0-r3, r12, lr}
    vpush {d0-d7}
    vmrs r0, fpscr
    push {r0, r1}           @ (r1: keeps the stack 8-byte aligned)
    bl orbvp_irq_handler
    pop {r0, r1}
    vmsr fpscr, r0
    vpop {d0-d7}
    ldm sp!, {r0-r3, r12, pc}^
