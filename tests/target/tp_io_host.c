/* Host platform layer: stdout; no instruction-counting timer. */
#include <stdint.h>
#include <stdio.h>

#include "tp.h"

void tp_write(const char *s, size_t n) { fwrite(s, 1, n, stdout); }

const char *tp_platform(void) { return "host"; }

int tp_timer_start(void) { return 0; }

uint32_t tp_ticks(void) { return 0; }
