/* The runtime's plant reference model: everything the estimator needs to
 * know about eq. (7) for one set of sense parameters, solved exactly at
 * create time and whenever the parameters change. */
#ifndef MMG_MODEL_PLANT_H
#define MMG_MODEL_PLANT_H

#include "model/floquet.h"
#include "model/hill.h"

typedef struct mmg_plant {
    mmg_sense p;
    double phi_d;          /* drive phase, rad */
    double scale;          /* scale_factor, output units per rad/s (unpumped) */
    double forcing_per_rate; /* S·|ω0² − Ω² + 2iaΩ|: output units/s² per rad/s */
    /* in rate units: DC = b_f + g_dc·(q − iΦ̇y), beat = g_beat·(q + iΦ̇y) */
    mmg_cplx g_dc, g_beat;
    int harmonics;          /* K used by Hill's method */
    double m_th;            /* first-order threshold */
    double floquet_max;     /* largest |μ| over one pump period */
    int ntr;                /* homogeneous modes that land near baseband (0..2) */
    mmg_cplx lambda[2];     /* their baseband exponents, 1/s (Re < 0) */
    double slow_rate;       /* slowest decay rate of those modes, 1/s */
} mmg_plant;

/* Returns 0; -1 if Hill's system is singular; -2 if unstable (|μ| >= 1).
 * fl (may be NULL) receives the Floquet analysis, also when unstable. */
int mmg_plant_build_fl(const mmg_sense *p, double phi_d, double scale, mmg_plant *out,
                       mmg_floquet *fl);

/* mmg_plant_build_fl without the Floquet details. */
int mmg_plant_build(const mmg_sense *p, double phi_d, double scale, mmg_plant *out);

/* Forcing per rad/s of rate: scale·|ω0² − Ω² + 2iaΩ| (signed like scale). */
double mmg_plant_forcing(const mmg_sense *p, double scale);

/* Correct the gains of pl (built at p) for a parameter drift: p_lo and
 * p_hi are the parameters at T ∓ h/2 with forcing-per-rate k_lo, k_hi, and
 * tdot the rate dT/dt, so that dA0/dt = tdot·(k_hi·a(p_hi) − k_lo·a(p_lo))/h.
 * Returns 0 or -1. */
int mmg_plant_drift(mmg_plant *pl, const mmg_sense *p_lo, double k_lo, const mmg_sense *p_hi,
                    double k_hi, double h, double tdot);

/* Demodulated z = D + B e^{iΔt} per unit forcing (output units/s²):
 * resp = {D, B} for F_r = 1, then {D, B} for F_q = 1. */
void mmg_plant_unit_response(const mmg_plant *pl, mmg_cplx resp[4]);

#endif
