/* Exact periodic steady state of eq. (7) by Hill's method (harmonic balance).
 *
 * For complex forcing F̂·e^{iΩt} the solution is α = Re Σ_k A_k e^{i w_k t},
 * w_k = Ω + k·ω_m, with the tridiagonal system (DESIGN section 2)
 *   (ω0² − w_k² + 2i a w_k) A_k + (ω0² m / 2i)(e^{−iφp} A_{k−1} − e^{iφp} A_{k+1}) = F̂ δ_{k0}.
 * |A_k| falls like m^|k|, so the harmonic count is grown until the outermost
 * coefficients are below 1e-17 of the largest. */
#ifndef MMG_MODEL_HILL_H
#define MMG_MODEL_HILL_H

#include "common/cplx.h"

#define MMG_HILL_KMAX 64

typedef struct mmg_sense {
    double w0;      /* sense natural frequency, rad/s */
    double a;       /* damping a = ω0/(2Q), 1/s */
    double m;       /* pump depth */
    double phi_p;   /* pump phase, rad */
    double wd;      /* drive Ω, rad/s */
    double wm;      /* pump ω_m, rad/s */
} mmg_sense;

typedef struct mmg_hill {
    int K;                            /* harmonics -K..K were kept */
    mmg_cplx A[2 * MMG_HILL_KMAX + 1]; /* A[k + K] for F̂ = 1 */
} mmg_hill;

/* Solve for F̂ = 1. Returns 0, or -1 if the system is singular or the
 * harmonics do not fall below the tolerance within MMG_HILL_KMAX. */
int mmg_hill_solve(const mmg_sense *p, mmg_hill *out);

/* A_k of a solution (0 outside the kept range). */
mmg_cplx mmg_hill_coef(const mmg_hill *h, int k);

#endif
