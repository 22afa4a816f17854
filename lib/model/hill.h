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

/* Solve H·A = b for a general right-hand side b[k + K], k = -K..K, with the
 * same elimination order (outside in, 2x2 centre). Returns 0 or -1. */
int mmg_hill_solve_rhs(const mmg_sense *p, int K, const mmg_cplx *b, mmg_cplx *A);

/* First-order correction for slowly drifting parameters: with
 * α = Re Σ A_k(t) e^{i w_k t} and A_k varying slowly, the α'' and α' terms
 * add D_k·Ȧ_k, D_k = 2i w_k + 2a, so A = A0(p(t)) + A1 with
 * H·A1 = −D·dA0/dt (second derivatives neglected). dA[k + K] = dA0/dt. */
int mmg_hill_drift_correction(const mmg_sense *p, int K, const mmg_cplx *dA, mmg_cplx *A1);

/* A_k of a solution (0 outside the kept range). */
mmg_cplx mmg_hill_coef(const mmg_hill *h, int k);

#endif
