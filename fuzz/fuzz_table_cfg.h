/* The two configurations of the table target's handle; the corpus
 * generator builds its seed tables for the same two. */
#ifndef MMG_FUZZ_TABLE_CFG_H
#define MMG_FUZZ_TABLE_CFG_H

#include "mmg/mmg.h"

/* k = 0: the default profile; k = 1: another sample rate, drive phase and
 * pump frequency (a table for one is a MMG_E_CAL_MISMATCH for the other). */
static inline void tbl_cfg(unsigned k, mmg_config *c)
{
    mmg_config_init(c);
    if (k) {
        c->sample_rate_hz = 50000.0;
        c->drive_phase_rad = 0.3;
        c->pump_freq_hz = 4001.0;
        c->method = MMG_METHOD_CENTER;
    }
}

#endif
