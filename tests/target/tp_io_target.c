/* Target platform layer: output through the semihosting console
 * (semihost.c), and a CMSDK APB timer of the MPS2 boards as tick counter. */
#include <stdint.h>

#include "semihost.h"
#include "tp.h"

#ifndef TP_PLATFORM
#define TP_PLATFORM "arm"
#endif

void tp_write(const char *s, size_t n) { semihost_write(s, n); }

const char *tp_platform(void) { return TP_PLATFORM; }

/* CMSDK APB timer 0 of MPS2 AN385/AN386/AN500 (QEMU: 25 MHz PCLK): a 32-bit
 * down-counter; with QEMU -icount shift=0 one instruction is 1 ns of
 * virtual time, so one tick is 40 instructions (calibrated at run time in
 * t_bench, not assumed). */
#define TIMER0_CTRL (*(volatile uint32_t *)0x40000000u)
#define TIMER0_VALUE (*(volatile uint32_t *)0x40000004u)
#define TIMER0_RELOAD (*(volatile uint32_t *)0x40000008u)

int tp_timer_start(void)
{
    TIMER0_CTRL = 0;
    TIMER0_RELOAD = 0xffffffffu;
    TIMER0_VALUE = 0xffffffffu;
    TIMER0_CTRL = 1u; /* enable, no interrupt, internal clock */
    return 1;
}

uint32_t tp_ticks(void) { return 0xffffffffu - TIMER0_VALUE; }
