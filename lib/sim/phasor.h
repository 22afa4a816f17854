/* Exact-phase phasors on the sample clock.
 *
 * The phase of a tone at sample n is the integer NCO phase inc·(n − n0)
 * (mod 2^128, lib/dsp/nco.h: exact, the same clock the runtime uses). The
 * phasor e^{i·phase} is advanced from sample to sample by one complex
 * multiplication and re-anchored from the exact phase every
 * MMG_SIM_ANCHOR samples (at absolute sample indices, so the stream does not
 * depend on how it is cut into calls). Between anchors the rounding error
 * grows by at most ~2 ulp per step: below 64·5e-16 = 3e-14 rad. */
#ifndef MMG_SIM_PHASOR_H
#define MMG_SIM_PHASOR_H

#include <stdint.h>

#include "common/cplx.h"
#include "dsp/nco.h"

#define MMG_SIM_ANCHOR 64u

typedef struct mmg_sim_phasor {
    mmg_u128 inc;   /* NCO increment per sample */
    uint64_t n0;    /* sample at which the phase is 0 */
    mmg_cplx step;  /* e^{i·angle(inc)} */
    mmg_cplx z;     /* e^{i·phase(n)} for the current sample n */
} mmg_sim_phasor;

/* Tone of frequency f_hz at sample rate fs_hz, zero phase at sample n0.
 * Returns 0, or -1 if the NCO increment cannot be formed. */
int mmg_sim_phasor_init(mmg_sim_phasor *ph, double f_hz, double fs_hz, uint64_t n0);

/* Exact phasor at sample n (two libm calls). */
mmg_cplx mmg_sim_phasor_exact(const mmg_sim_phasor *ph, uint64_t n);

/* 2π × (phase as a signed fraction of a cycle, in [−1/2, 1/2)), converted
 * from all 128 bits: relative error ~1 ulp (lib/dsp/nco.h's mmg_nco_angle
 * keeps the top 53 bits: absolute error 2^-54 cycle). */
double mmg_sim_angle(mmg_u128 phase);

/* Angle in [−π, π) of the exact phase at sample n. */
double mmg_sim_phasor_angle(const mmg_sim_phasor *ph, uint64_t n);

/* Set z to the exact phasor of sample n. */
static inline void mmg_sim_phasor_anchor(mmg_sim_phasor *ph, uint64_t n)
{
    ph->z = mmg_sim_phasor_exact(ph, n);
}

/* Advance z by one sample (recurrence). */
static inline void mmg_sim_phasor_next(mmg_sim_phasor *ph) { ph->z = mmg_cmul(ph->z, ph->step); }

#endif
