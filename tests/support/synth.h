/* Independent generator of synthetic sense streams for the tests.
 *
 * It implements the measurement model of DESIGN section 2 on its own:
 * steady state of eq. (7) by a dense Gaussian-elimination harmonic balance
 * (not the library's continued fraction), the transient from rest (and
 * after each position change) by RK4 integration of the homogeneous
 * equation at 16 sub-steps per sample, the Earth-rate geometry written out
 * again from the formula, long-double phases, and its own PRNG. None of
 * the library's code is used. */
#ifndef TESTS_SYNTH_H
#define TESTS_SYNTH_H

#include <complex.h>
#include <stddef.h>
#include <stdint.h>

#include "mmg/mmg.h"

#define SYNTH_K 8

typedef struct synth_params {
    mmg_config dev;          /* device: rates, frequencies, phases, scale, latitude */
    double heading;          /* true ψ, rad */
    double quad;             /* quadrature q, rate-equivalent rad/s */
    double fb_re, fb_im;     /* drive feedthrough b_f */
    double dc;               /* DC offset d */
    double bias;             /* mechanical rate bias b_m, rad/s */
    double sigma;            /* white pickoff noise per sample */
    uint64_t seed;
    int from_rest;           /* start with α = α' = 0 (transient) instead of steady state */
    double roll, pitch;
    double rate_override;    /* if finite: use this Φ̇y instead of the geometry */
} synth_params;

typedef struct synth {
    synth_params p;
    double w0, a, wd, wm;
    double complex a_k[2 * SYNTH_K + 1]; /* response to unit complex forcing */
    double forcing_per_rate;             /* S·|ω0² − Ω² + 2iaΩ| */
    double complex Fhat;                 /* current complex forcing amplitude */
    double beta;
    uint64_t n;                          /* next sample index */
    double xh, vh;                       /* homogeneous part */
    int h_active;
    double scale_amp;
    double complex rot[2 * 256 + 1]; /* pump rotation over half sub-steps */
    int substeps;
    double complex fb_rot;
    uint64_t ph_n;
    int ph_valid;
    double complex ph_E, ph_P, ph_dE, ph_dP;
    uint64_t rng[2];
    int have_spare;
    double spare;
} synth;

void synth_default(synth_params *p);
int synth_init(synth *s, const synth_params *p);
/* Turntable to beta (instantaneous, at the next sample). */
void synth_set_beta(synth *s, double beta);
void synth_set_attitude(synth *s, double roll, double pitch);
void synth_set_sense(synth *s, double f0_hz, double q_factor); /* plant drift (keeps state) */
/* Rate-table rate (replaces the geometry's Φ̇y) and pump depth, from the next sample. */
void synth_set_rate(synth *s, double rate);
void synth_set_pump(synth *s, double depth);
void synth_generate(synth *s, double *out, size_t n);
void synth_generate_f32(synth *s, float *out, size_t n);
/* The sense-axis rate the generator currently uses. */
double synth_rate(const synth *s);
double synth_earth_rate_y(double psi, double beta, double lat, double roll, double pitch);

/* Fisher information (per 1/σ²-scaled samples) over samples [0, n) of the
 * steady-state model, single position, for parameters
 * (ψ, q, b_re, b_im) (nfree = 4) or (ψ, q) (nfree = 2: feedthrough known).
 * Returns the CRLB of ψ in rad. */
double synth_crlb_heading(const synth_params *p, uint64_t n, int nfree);

/* Fill a (2K+1) response for a config: coefficients for unit forcing. */
int synth_hill(double w0, double a, double m, double phi_p, double wd, double wm,
               double complex *ak);

#endif
