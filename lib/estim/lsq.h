/* O(1)-memory running least squares for one position segment.
 *
 * Per decimated output z the regression accumulates complex running sums
 * on the basis φ = {1, e, ē, g1, g2} (e = e^{iΔt}, g_j = e^{Λ_j (t−t0)} the
 * plant's homogeneous modes after demodulation), exactly the Gram matrix
 * and right-hand side of the LS of z on that basis. The physical model is
 *   MODEL:  z = H0·b_f + H0·g_dc·conj(w) + HΔ·g_beat·w·e + H−Δ·c2·ē + Σ t_j g_j
 *   CENTER: z = H0·g_dc·conj(w) + HΔ·c1·e + H−Δ·c2·ē + Σ t_j g_j
 * with w = q + iΦ̇y (quadrature, rate) and the chain gains H. Its real
 * regressors are fixed complex combinations of φ as long as the plant
 * gains are constant, so the sums of a "piece" of constant gains fold into
 * the real normal equations in (b_f, q, Φ̇y, c1/c2, t_j) exactly. A new
 * piece starts whenever the plant model changes (temperature updates):
 * then the drifting DC term is modelled, not leaked into the beat. With
 * constant gains the fit is identical to the complex LS on φ. */
#ifndef MMG_ESTIM_LSQ_H
#define MMG_ESTIM_LSQ_H

#include <stdint.h>

#include "common/cplx.h"
#include "estim/ksum.h"

/* Sums that run for the whole segment (two-level compensated). */
enum {
    MMG_LSQ_E1 = 0,  /* Σ e        (re, im) */
    MMG_LSQ_E2 = 2,  /* Σ e²       */
    MMG_LSQ_R0 = 4,  /* Σ z        */
    MMG_LSQ_R1 = 6,  /* Σ conj(e) z */
    MMG_LSQ_R2 = 8,  /* Σ e z      */
    MMG_LSQ_ZZ = 10, /* Σ |z|²     */
    MMG_LSQ_NACC = 11
};

/* Sums involving the transient regressors: they stop changing once the
 * modes have decayed (seconds to minutes), so plain doubles suffice. */
enum {
    MMG_LSQ_T = 0,    /* per mode j: Σ g, Σ conj(e) g, Σ e g at 6j + 2k */
    MMG_LSQ_G11 = 12,
    MMG_LSQ_G22 = 13,
    MMG_LSQ_G12 = 14, /* Σ conj(g1) g2 */
    MMG_LSQ_R3 = 16,  /* Σ conj(g1) z */
    MMG_LSQ_R4 = 18,  /* Σ conj(g2) z */
    MMG_LSQ_NTR = 20
};

#define MMG_LSQ_PMAX 10 /* real parameters */

/* Gains that define the real regressors of a piece. */
typedef struct mmg_lsq_gains {
    mmg_cplx H[3];    /* chain gain at 0, +Δ, −Δ */
    mmg_cplx g_dc;    /* plant DC gain per (q − iΦ̇y) */
    mmg_cplx g_beat;  /* plant beat gain per (q + iΦ̇y) */
} mmg_lsq_gains;

typedef struct mmg_lsq {
    int method;
    int ntr;                 /* transient regressors (0..2) */
    int alive;               /* transient regressors not yet negligible */
    mmg_cplx g[2], gstep[2];
    /* open piece (its gains are the caller's current ones) */
    uint64_t pn;
    unsigned fill;
    mmg_ksum acc[MMG_LSQ_NACC];
    double tacc[MMG_LSQ_NTR];
    /* folded pieces: packed upper triangle of A (row-major), b, Σ|z|² */
    double A[MMG_LSQ_PMAX * (MMG_LSQ_PMAX + 1) / 2];
    double b[MMG_LSQ_PMAX];
    double zz;
    uint64_t n;              /* samples folded */
    mmg_cplx gsum_dc, gsum_beat; /* Σ n_piece·gain over folded pieces (for reporting) */
} mmg_lsq;

typedef struct mmg_lsq_fit {
    int p;                   /* real parameters */
    double theta[MMG_LSQ_PMAX];
    double cov[MMG_LSQ_PMAX][MMG_LSQ_PMAX];
    double sigma_y2;         /* residual variance per output */
    double rss;
    uint64_t n;
    mmg_cplx g_dc, g_beat;   /* sample-weighted mean plant gains */
} mmg_lsq_fit;

/* Parameter indices in theta. */
enum {
    MMG_LSQ_Q = 0,    /* quadrature, rad/s */
    MMG_LSQ_RATE = 1, /* Φ̇y, rad/s */
    MMG_LSQ_C0 = 2,   /* MODEL: b_f (re, im), output units; CENTER: c1 (re, im) */
    MMG_LSQ_C2 = 4,   /* e^{−iΔt} coefficient (re, im) */
    MMG_LSQ_TR = 6    /* transient amplitudes (re, im) per mode */
};

/* Start an empty fit; gstep[j] = e^{Λ_j·T_dec}. */
void mmg_lsq_start(mmg_lsq *s, int method, int ntr, const mmg_cplx *gstep);

/* Close the open piece, which was taken with gains `old`; the next one
 * uses whatever gains are passed to the next call. */
void mmg_lsq_new_gains(mmg_lsq *s, const mmg_lsq_gains *old);

/* Add one output z at beat phasor e = e^{iΔt}. */
void mmg_lsq_add(mmg_lsq *s, mmg_cplx z, mmg_cplx e);

/* Advance the transient regressors by one decimated step (call once per
 * output after the start, whether or not it was added). */
static inline void mmg_lsq_tick(mmg_lsq *s)
{
    if (s->alive) {
        s->g[0] = mmg_cmul(s->g[0], s->gstep[0]);
        s->g[1] = mmg_cmul(s->g[1], s->gstep[1]);
        /* Below |g| = 1e-8 the rest of the tail changes the Gram sums by
         * ~1e-16 relative (Σ|g|² ≈ 1/(2λT) ≈ 300) and the data sums by
         * ~1e-8 of the transient's own size: freeze them, which also ends
         * their per-output cost ~5 s after a segment starts. */
        if (mmg_cabs2(s->g[0]) + mmg_cabs2(s->g[1]) < 1e-16) {
            s->g[0] = s->g[1] = mmg_c(0.0, 0.0);
            s->alive = 0;
        }
    }
}

/* Solve. kappa is the chain's noise factor S_y(0)/σ_y² (coloured
 * residuals); `current` are the gains of the open piece. Returns 0, or -1
 * when there is not enough data or the regressors are still collinear. */
int mmg_lsq_solve(const mmg_lsq *s, const mmg_lsq_gains *current, double kappa, mmg_lsq_fit *out);

#endif
