/* Integer-phase numerically controlled oscillator.
 *
 * The phase is a 128-bit fraction of a cycle. The increment is the exact
 * ratio f/f_s of the two configured doubles, rounded once to 2^-128 cycle,
 * so after n samples the phase differs from exact rational arithmetic by at
 * most n·2^-129 cycle (1e10 samples: 1.8e-28 rad). Phases are never
 * accumulated in floating point. */
#ifndef MMG_DSP_NCO_H
#define MMG_DSP_NCO_H

#include "dsp/u128.h"

/* Increment for frequency f at sample rate fs: round(frac(f/fs)·2^128).
 * f may be negative (the increment wraps). Returns 0, or -1 for a
 * non-finite input, fs <= 0, or |f/fs| >= 2^60. */
int mmg_nco_increment(double f, double fs, mmg_u128 *inc);

/* Phase after n samples from phase 0: n·inc mod 2^128 (exact). */
static inline mmg_u128 mmg_nco_phase_at(mmg_u128 inc, uint64_t n) { return mmg_u128_mul(inc, n); }

/* Phase as an angle in [-π, π): the fraction is taken as signed, and its top
 * 53 bits are converted, so the error is below 2^-53 cycle. */
double mmg_nco_angle(mmg_u128 phase);

/* Phase as a signed fraction of a cycle in [-0.5, 0.5). */
double mmg_nco_cycles(mmg_u128 phase);

#endif
