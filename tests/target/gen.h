/* Deterministic synthetic sense stream for the target tests.
 *
 * The same source runs on the Cortex-M target and on the host, and must
 * give the SAME BITS on both, so that any difference between the host and
 * target azimuths comes from the library (its libm calls), not from the
 * test stream. Hence the generator uses only IEEE basic operations
 * (+ − × ÷ and sqrt, all correctly rounded everywhere; the project builds
 * with -ffp-contract=off, so nothing is fused) and integer arithmetic:
 *
 * - phases are exact integers: every frequency is an integer multiple of
 *   f_s/Q, so the phase of sample n is (n·p mod Q)/Q cycle;
 * - sin/cos/log are our own polynomial kernels (no libm);
 * - noise: splitmix64 integers, uniform doubles, Marsaglia's polar
 *   Gaussian with the log kernel above.
 *
 * The steady state of eq. (7) (DESIGN section 2) comes from our own dense
 * harmonic-balance solve (Gaussian elimination with partial pivoting on the
 * (2K+1)-harmonic system), independent of the library's continued
 * fraction:  s[n] = Re Σ_k F̂ A_k e^{i(Ω + kω_m)t_n} + Re(b_f e^{i(Ωt_n + φ_d)})
 *                  + d + σ·w[n],   F̂ = (F_q − iF_r)e^{iφ_d}. */
#ifndef MMG_TARGET_GEN_H
#define MMG_TARGET_GEN_H

#include <stddef.h>
#include <stdint.h>

#include "mmg/mmg.h"

/* Harmonics ±K: |A_k| falls like (m/8)^|k|, so K = 6 is far below 1e-16
 * for any pump depth below threshold at the default profile. */
#define TG_K 6
#define TG_EARTH_RATE 7.2921150e-5 /* rad/s, DESIGN section 2 */

typedef struct tg_cplx {
    double re, im;
} tg_cplx;

typedef struct tg_params {
    mmg_config dev;       /* device: rates, frequencies, phases, scale, latitude */
    uint32_t phase_den;   /* Q: drive and pump frequencies are integer multiples of f_s/Q */
    double heading_rad;   /* true ψ (level base, β = 0) */
    double quad_rad_s;    /* quadrature q, rate-equivalent */
    double fb_re, fb_im;  /* drive feedthrough b_f, output units */
    double dc;            /* DC offset d */
    double sigma;         /* white noise per sample */
    uint64_t seed;
} tg_params;

typedef struct tg_gen {
    tg_params p;
    uint32_t q, pd, pm;   /* Q and the per-sample phase steps of drive and pump */
    uint32_t phd, phm;    /* phases of the next sample, units of 1/Q cycle */
    tg_cplx c[2 * TG_K + 1]; /* F̂·A_k, with b_f e^{iφ_d} folded into k = 0 */
    double rate;          /* Φ̇y used, rad/s */
    double forcing_per_rate;
    uint64_t rng;
    int have_spare;
    double spare;
    uint64_t n;           /* samples generated */
    uint64_t hash;        /* FNV-1a of the sample bit patterns */
} tg_gen;

/* Returns 0, or -1 if a frequency is not a multiple of f_s/Q or the
 * harmonic-balance system is singular. */
int tg_init(tg_gen *g, const tg_params *p);
void tg_generate(tg_gen *g, double *out, size_t n);

/* Unit-forcing harmonic coefficients A_k (k = −K..K at index k + K) for
 * F̂ = 1. Returns 0 or -1 (singular). */
int tg_harmonic_balance(double w0, double a, double m, double phi_p, double wd, double wm,
                        tg_cplx *A);

/* libm-free kernels (basic IEEE operations only) */
void tg_sincos(double x, double *s, double *c);                 /* |x| <= 1e5 */
void tg_sincos_frac(uint32_t num, uint32_t den, double *s, double *c); /* angle 2π·num/den */
double tg_log(double x);                                        /* x > 0, finite */

#endif
