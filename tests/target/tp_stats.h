/* Timing of the long end-to-end stream, passed from t_e2e to t_bench. */
#ifndef MMG_TARGET_TP_STATS_H
#define MMG_TARGET_TP_STATS_H

#include <stdint.h>

typedef struct tp_stats {
    uint32_t total_ticks; /* generation + feeding, whole loop */
    uint32_t gen_ticks;   /* generation alone */
    uint32_t feed_ticks;  /* mmg_feed_samples_f64 alone */
    uint64_t samples;
} tp_stats;

extern tp_stats tp_e2e_stats;
extern uintptr_t tp_stack_used; /* bytes, measured by main (0 on host) */

/* stack depth of the calls between mark and depth, bytes (0 on host) */
void tp_stack_mark(void);
uintptr_t tp_stack_depth(void);

#endif
