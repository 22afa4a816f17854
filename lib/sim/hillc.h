/* Hill's method for an exponential forcing e^{st} of complex exponent s.
 *
 * The drive of eq. (4) starts from rest, so besides the steady tone it
 * carries a decaying transient Re(W·e^{st}), s = −a_γ + iω_γd, and the sense
 * axis sees the same. The response of eq. (7)'s left-hand side to e^{st} is
 *   α = Σ_k B_k e^{(s + ikω_m)t},
 *   (ω0² + 2a σ_k + σ_k²) B_k + (ω0² m / 2i)(e^{−iφp} B_{k−1} − e^{iφp} B_{k+1}) = δ_k0,
 *   σ_k = s + ikω_m,
 * which for s = iΩ is the system of lib/model/hill.h. Solved the same way:
 * eliminated from both ends towards the near-resonant pair (k = 0, −1),
 * harmonics grown until the outermost are below 1e-17 of the largest. */
#ifndef MMG_SIM_HILLC_H
#define MMG_SIM_HILLC_H

#include "model/hill.h"

typedef struct mmg_sim_hill {
    int K;
    mmg_cplx B[2 * MMG_HILL_KMAX + 1]; /* B[k + K] */
} mmg_sim_hill;

/* Returns 0, or -1 (singular, or no convergence within MMG_HILL_KMAX). */
int mmg_sim_hill_solve(const mmg_sense *p, mmg_cplx s, mmg_sim_hill *out);

#endif
