/* Stability of the homogeneous eq. (7): Floquet multipliers from the
 * monodromy matrix over one pump period, and the first-order parametric
 * threshold m_th = (4/ω0)·√(a² + (ω_m/2 − ω0)²). */
#ifndef MMG_MODEL_FLOQUET_H
#define MMG_MODEL_FLOQUET_H

#include "model/hill.h"

typedef struct mmg_floquet {
    double M[2][2];     /* monodromy over one pump period, state (α, α') */
    mmg_cplx mu[2];     /* multipliers (eigenvalues of M) */
    double mu_max;      /* max |μ| */
    double det_error;   /* |det M − e^{−2a T_p}| / e^{−2a T_p}: integration check */
    int steps;          /* RK4 steps used */
} mmg_floquet;

/* Integrate with classical RK4 at ω0·h ≤ 0.004 (relative error of M about
 * 1e-11 per period). Returns 0, or -1 for invalid parameters. */
int mmg_floquet_compute(const mmg_sense *p, mmg_floquet *out);

/* The same with a caller-chosen step count (for convergence tests). */
int mmg_floquet_compute_n(const mmg_sense *p, int steps, mmg_floquet *out);

/* First-order threshold; p->m is ignored. */
double mmg_threshold_first_order(const mmg_sense *p);

#endif
