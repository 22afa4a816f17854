/* Overlapping Allan deviation (IEEE Std 952 / 1293) of a uniformly sampled
 * rate series, and the noise terms read off it: angle random walk (slope
 * -1/2), bias instability (the flat minimum) and rate random walk (+1/2). */
#ifndef MMG_TOOLS_ALLAN_H
#define MMG_TOOLS_ALLAN_H

#include <stddef.h>

typedef struct mmg_allan_point {
    double tau_s;             /* averaging time m·tau0, s */
    double adev;              /* overlapping Allan deviation, units of the input */
    unsigned long long m;     /* averaging factor */
    unsigned long long terms; /* second differences summed: n − 2m + 1 */
    double rel_err;           /* ≈ 1-σ relative error of adev: 1/√(2(⌊n/m⌋ − 1)) (conservative) */
    double slope;             /* local log-log slope (central difference; one-sided at the ends) */
} mmg_allan_point;

/**
 * Overlapping Allan deviation of y[0..n), sampled every tau0 seconds, at
 * averaging factors m = 1 … ⌊n/2⌋ spaced `per_decade` per decade (≥ 1).
 * With phase x_k = tau0·Σ_{j<k} y_j (k = 0 … n):
 *   σ²(τ) = Σ_{k=0}^{n−2m} (x_{k+2m} − 2x_{k+m} + x_k)² / (2 τ² (n − 2m + 1)),  τ = m·tau0.
 * The mean of y is removed first (it does not change σ, and keeps the
 * running sum well conditioned). Returns the number of points written
 * (≤ cap), or -1 for n < 3, tau0 ≤ 0, per_decade < 1 or out of memory.
 */
long mmg_allan_overlapping(const double *y, size_t n, double tau0, int per_decade, mmg_allan_point *out,
                           size_t cap);

typedef struct mmg_allan_terms {
    /* A weighted, non-negative least-squares fit of the Allan variance,
     *   σ²(τ) = N²/τ + (2 ln 2/π)·B² + K²·τ/3,
     * over the points kept (see mmg_allan_terms_fit), weights from the
     * expected scatter of each point (iterated with the fitted model). */
    double arw;            /* angle random walk N, units·√s (white rate noise, slope −1/2) */
    double flicker;        /* flicker floor B of the fit, units (0 if none) */
    double rrw;            /* rate random walk K, units/√s (slope +1/2; 0 if none) */
    int points;            /* points in the fit; fewer than 3: no fit (N, B, K left 0) */
    /* the classic reading: bias instability = min σ / 0.664 (√(2 ln 2/π)) */
    double bias_instability;
    double tau_min_s;      /* where the minimum is */
    int bi_at_end;         /* the minimum is the longest τ kept: an upper bound, not reached */
} mmg_allan_terms;

/** Read the noise terms off a curve: only points with tau >= tau_lo (below it a low-pass
 *  filter shapes the curve) and with at least 4 independent averages (m <= n/4). */
void mmg_allan_terms_fit(const mmg_allan_point *p, size_t np, size_t n, double tau_lo, mmg_allan_terms *t);

/** Least-squares log-log slope of adev over the points with tau in [tau_lo, tau_hi]; NAN if < 2 points. */
double mmg_allan_slope(const mmg_allan_point *p, size_t np, double tau_lo, double tau_hi);

#endif
