/* Exact per-sample propagator of one pumped axis, tabulated over pump phase.
 *
 * For   x'' + 2a x' + ω0²(1 + m sin θ(t)) x = w(t),   θ(t) = ω_m t − φ_p,
 * with white w of two-sided intensity 1 (E w(t)w(s) = δ(t − s)), the state
 * (x, v = x'/ω0) at t_{n+1} = t_n + h is
 *     z_{n+1} = Φ(θ_n) z_n + L(θ_n) ζ_n,   ζ_n ~ N(0, I₂),
 * exactly (Van Loan's discretization of a linear SDE, here with a periodic
 * coefficient): Φ is the state-transition matrix over one sample and
 * Q = L·Lᵀ the covariance the noise adds over it. Both depend on the sample
 * only through the pump phase θ_n at its start, analytically and
 * 2π-periodically, so their 7 entries (Φ00, Φ01, Φ10, Φ11, L00, L10, L11)
 * are Fourier series in θ whose coefficients fall roughly like (m ω0² h²)^j/j!.
 *
 * The builder integrates Φ and the Lyapunov equation Q' = AQ + QAᵀ + bbᵀ at
 * N equally spaced phases by a Taylor-series method (order <= 40, sub-steps
 * of ω·h_s <= 0.5, truncation < 1e-22), takes the DFT, and keeps the
 * harmonics j <= J above 1e-15 of each family's scale (Φ: 1; L: its
 * largest entry), doubling N from 32 until the spectrum has fallen below
 * that level by j = N/4 (so the aliasing is below it too). N <= 128 allows
 * J <= 32: enough down to f_s = 4Ω with pump depths of order 1 (J = 27 for
 * f0 = 1.5Ω, Q = 10, m = 1.3); beyond, creation fails (MMG_E_NUMERIC). Each entry is
 * then within ~2e-15 of its exact value at every phase. */
#ifndef MMG_SIM_PROPTAB_H
#define MMG_SIM_PROPTAB_H

#include "common/cplx.h"

#define MMG_SIM_TAB_J 32   /* harmonics at most (N/4 with N <= 128) */
#define MMG_SIM_TAB_E 7    /* entries */
#define MMG_SIM_TAB_NMAX 128 /* 14 KB of stack for the builder */

typedef struct mmg_sim_axis {
    double w0;      /* natural frequency, rad/s */
    double a;       /* damping, 1/s */
    double m;       /* pump depth */
    double wm;      /* pump frequency, rad/s */
    double phi_p;   /* pump phase, rad */
    double h;       /* sample period, s */
} mmg_sim_axis;

typedef struct mmg_sim_tab {
    int J;                                   /* harmonics kept */
    int nodes;                               /* N used */
    double c0[MMG_SIM_TAB_E];                /* mean of each entry */
    /* f_e(θ_n) = c0[e] + Σ_j Re((re[j][e] + i·im[j][e])·P^j), P = e^{iω_m t_n},
     * i.e. 2·c_j·e^{−ijφ_p} for j = 1..J (row j−1) */
    double re[MMG_SIM_TAB_J][MMG_SIM_TAB_E];
    double im[MMG_SIM_TAB_J][MMG_SIM_TAB_E];
} mmg_sim_tab;

/* Build the table. Returns 0, -1 for invalid parameters, -2 if the series
 * does not converge within MMG_SIM_TAB_NMAX nodes / MMG_SIM_TAB_J harmonics. */
int mmg_sim_tab_build(const mmg_sim_axis *ax, mmg_sim_tab *t);

/* The exact entries at pump phase θ (direct integration; tests use it to
 * check the table between its nodes). */
void mmg_sim_tab_node(const mmg_sim_axis *ax, double theta, double out[MMG_SIM_TAB_E]);

/* Entries e0 … e0+ne−1 at the sample whose pump phasor powers are
 * pw[1..J] (pw[j] = P^j; pw[0] unused). */
static inline void mmg_sim_tab_eval(const mmg_sim_tab *t, const mmg_cplx *pw, int e0, int ne,
                                    double *f)
{
    int j, e;
    for (e = 0; e < ne; e++)
        f[e] = t->c0[e0 + e];
    for (j = 1; j <= t->J; j++) {
        const double *re = t->re[j - 1] + e0, *im = t->im[j - 1] + e0;
        double pr = pw[j].re, pi = pw[j].im;
        for (e = 0; e < ne; e++)
            f[e] += re[e] * pr - im[e] * pi;
    }
}

#endif
