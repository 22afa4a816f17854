/* Cortex-M startup for the QEMU MPS2 boards (AN500: Cortex-M7, AN386:
 * Cortex-M4F). The vector table sits at address 0 (mps2.ld): the initial
 * stack pointer, then the reset handler. The reset handler enables the FPU
 * before anything can execute a floating-point instruction (otherwise the
 * first one faults: "Lockup: can't escalate 3 to HardFault"), then enters
 * newlib's _start (rdimon-crt0 from --specs=rdimon.specs: SP from
 * semihosting SYS_HEAPINFO, .bss cleared, initialise_monitor_handles()
 * (ours, semihost.c), main, exit -> rdimon's _exit -> SYS_EXIT_EXTENDED
 * with main's return value, which QEMU makes its exit status). */
    .syntax unified
    .thumb

    .section .vectors, "a", %progbits
    .align 2
    .global __vectors
__vectors:
    .word __stack_top          /* 0: initial SP */
    .word Reset_Handler        /* 1: reset */
    .word Fault_Handler        /* 2: NMI */
    .word Fault_Handler        /* 3: HardFault */
    .word Fault_Handler        /* 4: MemManage */
    .word Fault_Handler        /* 5: BusFault */
    .word Fault_Handler        /* 6: UsageFault */
    .word 0, 0, 0, 0           /* 7-10: reserved */
    .word Fault_Handler        /* 11: SVCall */
    .word Fault_Handler        /* 12: DebugMonitor */
    .word 0                    /* 13: reserved */
    .word Fault_Handler        /* 14: PendSV */
    .word Fault_Handler        /* 15: SysTick */

    .text
    .align 2
    .thumb_func
    .global Reset_Handler
    .type Reset_Handler, %function
Reset_Handler:
    /* CPACR (0xE000ED88): full access to CP10 and CP11, bits 20-23 */
    ldr r0, =0xE000ED88
    ldr r1, [r0]
    orr r1, r1, #(0xF << 20)
    str r1, [r0]
    dsb
    isb
    b _start
    .size Reset_Handler, . - Reset_Handler

    /* Any fault or unexpected exception: say so through semihosting and
     * stop QEMU with a non-zero status (SYS_EXIT with a reason other than
     * ADP_Stopped_ApplicationExit), so a crash is a failed test, not a hang. */
    .thumb_func
    .global Fault_Handler
    .type Fault_Handler, %function
Fault_Handler:
    movs r0, #0x04             /* SYS_WRITE0 */
    ldr r1, =fault_msg
    bkpt 0xab
    movs r0, #0x18             /* SYS_EXIT */
    ldr r1, =0x20023           /* ADP_Stopped_RunTimeErrorUnknown */
    bkpt 0xab
1:  b 1b
    .size Fault_Handler, . - Fault_Handler

    .section .rodata
fault_msg:
    .asciz "FAIL target: unexpected exception (fault) - stopped\n"
