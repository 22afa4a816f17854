/* Would single-precision state be good enough? (issue 10, Cortex-M4F)
 *
 * A host-only study, not a test (`mmg-float-study` in a native build).
 * It replays the library's per-sample and per-output chain (mixer + CIC3
 * front end, Butterworth IIR, beat phasor, regression sums) twice, once in
 * double and once in float, with the create-time design taken from a real
 * handle (white-box, lib/core/internal.h), and turns the float error into
 * an azimuth error through the estimator's linear sensitivity: the MODEL
 * rate comes from the beat coefficient c1 = HΔ·g_beat·(q + iΦ̇y), so a
 * float error δc1 is a rate error Im(δc1/(HΔ g_beat)) and an azimuth error
 * of that over ω_N cos ψ. The double replica is first checked to
 * reproduce the library's own outputs bit for bit.
 *
 * Case: the core issue's large-quadrature acceptance (default profile,
 * q = 100·ω_E, heading 30°, feedthrough 0.02+0.01i), noise-free so that
 * only rounding is left; its 3σ budget is about 0.03°. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "dsp/nco.h"
#include "gen.h"

#define SECONDS 20.0
#define DEG (3.14159265358979323846 / 180.0)

typedef struct cf {
    float re, im;
} cf;

/* ---- the front end and the IIR, in double (as the library) and float ---- */
#define REAL double
#define CX mmg_cplx
#define SUFFIX _d
#include "float_study_chain.h"
#undef REAL
#undef CX
#undef SUFFIX
#define REAL float
#define CX cf
#define SUFFIX _f
#include "float_study_chain.h"
#undef REAL
#undef CX
#undef SUFFIX

static mmg_cplx cdiv(mmg_cplx a, mmg_cplx b) { return mmg_cdiv(a, b); }

/* azimuth error (deg) caused by a beat-coefficient error dc1 */
static double dpsi_deg(const mmg *h, mmg_cplx dc1, double psi)
{
    mmg_cplx dw = cdiv(dc1, mmg_cmul(h->gains.H[1], h->gains.g_beat));
    double wn = TG_EARTH_RATE * cos(h->cfg.latitude_rad);
    return fabs(dw.im / (wn * cos(psi))) / DEG;
}

int main(void)
{
    mmg_config c;
    mmg *h = NULL;
    tg_params gp;
    tg_gen g;
    size_t fp, nsamp, nout, b, nring = 0, got = 0;
    void *mem;
    double *x, psi = 30.0 * DEG;
    mmg_cplx *zd, *zfe, *ziir, *zboth, *e, *yd, *yf, *zcoef, *zstate;
    mmg_output *ring;
    int same = 1;

    mmg_config_init(&c);
    c.output_ring = 1 << 16;
    fp = mmg_footprint(&c);
    mem = aligned_alloc(MMG_ALIGNMENT, (fp + MMG_ALIGNMENT - 1) / MMG_ALIGNMENT * MMG_ALIGNMENT);
    if (!mem || mmg_create_in(mem, fp, &c, &h) != MMG_OK)
        return 1;
    memset(&gp, 0, sizeof(gp));
    gp.dev = c;
    gp.phase_den = 200000;
    gp.heading_rad = psi;
    gp.quad_rad_s = 100.0 * TG_EARTH_RATE;
    gp.fb_re = 0.02;
    gp.fb_im = 0.01;
    tg_init(&g, &gp);
    nsamp = (size_t)(SECONDS * c.sample_rate_hz);
    nout = nsamp / (size_t)h->chain.n;
    x = malloc(nsamp * sizeof(double));
    zd = malloc(nout * sizeof(*zd));
    zfe = malloc(nout * sizeof(*zfe));
    ziir = malloc(nout * sizeof(*ziir));
    zboth = malloc(nout * sizeof(*zboth));
    e = malloc(nout * sizeof(*e));
    yd = malloc(nout * sizeof(*yd));
    yf = malloc(nout * sizeof(*yf));
    zcoef = malloc(nout * sizeof(*zcoef));
    zstate = malloc(nout * sizeof(*zstate));
    ring = malloc(nout * sizeof(*ring));
    if (!x || !zd || !zfe || !ziir || !zboth || !e || !ring || !yd || !yf || !zcoef || !zstate)
        return 1;
    tg_generate(&g, x, nsamp);
    mmg_feed_samples_f64(h, x, nsamp);
    while (nring < nout && mmg_read_output(h, ring + nring, nout - nring, &got) == MMG_OK && got)
        nring += got;

    frontend_d(h, x, nsamp, yd);
    frontend_f(h, x, nsamp, yf);
    iir_d(h, yd, nout, 0, zd);
    iir_d(h, yf, nout, 0, zfe);    /* front end in float */
    iir_f(h, yd, nout, 0, ziir);   /* IIR coefficients and state in float */
    iir_f(h, yf, nout, 0, zboth);
    iir_d(h, yd, nout, 1, zcoef);  /* float coefficients, double state */
    iir_f(h, yd, nout, 1, zstate); /* float state (coefficients float too) */
    for (b = 0; b < nout && b < nring; b++) {
        mmg_cplx r = mmg_cdiv(zd[b], h->gains.H[0]);
        same &= r.re == ring[b].z_re && r.im == ring[b].z_im;
    }
    {
        int k;
        for (k = 0; k < h->chain.iir.sections; k++) {
            const mmg_biquad *q = &h->chain.iir.s[k];
            double den = 1.0 + q->a1 + q->a2;
            double denf = 1.0 + (double)(float)q->a1 + (double)(float)q->a2;
            printf("IIR section %d: a1 %.9f a2 %.9f |pole| %.6f, 1+a1+a2 = %.4g (float "
                   "coefficients change it by %.2g relative)\n",
                   k, q->a1, q->a2, sqrt(q->a2), den, fabs(denf - den) / den);
        }
    }
    printf("double replica reproduces the library's outputs bit for bit: %s (%zu outputs)\n",
           same && nring == nout ? "yes" : "NO", nring);

    /* exact beat phasor per output (as the library re-anchors it) */
    for (b = 0; b < nout; b++)
        e[b] = mmg_cexpi(mmg_nco_angle(mmg_u128_add(h->beat_first, mmg_u128_mul(h->beat_step, b))));

    {
        size_t b0 = (size_t)h->settle_start, n = nout - b0;
        mmg_cplx s_fe = mmg_c(0, 0), s_iir = mmg_c(0, 0), s_both = mmg_c(0, 0), s_e = mmg_c(0, 0);
        mmg_cplx s_st = mmg_c(0, 0);
        double rel_st = 0;
        mmg_cplx c1 = mmg_c(0, 0), c0 = mmg_c(0, 0);
        double rel_fe = 0, rel_iir = 0, big = 0;
        cf ef = {0, 0}, estep = {(float)h->estep.re, (float)h->estep.im};
        for (b = b0; b < nout; b++) {
            mmg_cplx ec = mmg_cconj(e[b]);
            s_fe = mmg_cadd(s_fe, mmg_cmul(ec, mmg_csub(zfe[b], zd[b])));
            s_iir = mmg_cadd(s_iir, mmg_cmul(ec, mmg_csub(ziir[b], zd[b])));
            s_both = mmg_cadd(s_both, mmg_cmul(ec, mmg_csub(zboth[b], zd[b])));
            /* float state alone: against the same float-rounded coefficients
             * in double, i.e. as if the chain gains were computed from the
             * realized float coefficients */
            s_st = mmg_cadd(s_st, mmg_cmul(ec, mmg_csub(zstate[b], zcoef[b])));
            rel_st = fmax(rel_st, mmg_cabs(mmg_csub(zstate[b], zcoef[b])));
            rel_fe = fmax(rel_fe, mmg_cabs(mmg_csub(zfe[b], zd[b])));
            rel_iir = fmax(rel_iir, mmg_cabs(mmg_csub(ziir[b], zd[b])));
            big = fmax(big, mmg_cabs(zd[b]));
            c1 = mmg_cadd(c1, mmg_cmul(ec, zd[b]));
            c0 = mmg_cadd(c0, zd[b]);
            /* beat phasor by float recurrence, re-anchored every 64 outputs */
            if (b % 64 == 0 || b == b0) {
                ef.re = (float)e[b].re;
                ef.im = (float)e[b].im;
            } else {
                cf t = {ef.re * estep.re - ef.im * estep.im, ef.re * estep.im + ef.im * estep.re};
                ef = t;
            }
            s_e = mmg_cadd(s_e, mmg_cmul(mmg_csub(mmg_c((double)ef.re, -(double)ef.im), ec), zd[b]));
        }
        c1 = mmg_cscale(c1, 1.0 / (double)n);
        c0 = mmg_cscale(c0, 1.0 / (double)n);
        printf("estimation window: %zu outputs (%.1f s), |z| up to %.4g, |c1| = %.4g\n", n,
               (double)n * h->t_dec, big, mmg_cabs(c1));
        printf("rate resolution needed for 0.003 deg (a tenth of the 3-sigma budget): "
               "%.2g of |c1|\n",
               0.003 * DEG * TG_EARTH_RATE * cos(c.latitude_rad) * cos(psi) /
                   mmg_cabs(mmg_cdiv(c1, mmg_cmul(h->gains.H[1], h->gains.g_beat))));
        printf("%-46s %12s %12s\n", "float in", "max|dz|/|z|", "azimuth err");
        printf("%-46s %12.3g %11.5f deg\n", "front end (table, accumulators, CIC, anchor)",
               rel_fe / big, dpsi_deg(h, mmg_cscale(s_fe, 1.0 / (double)n), psi));
        printf("%-46s %12.3g %11.5f deg\n", "IIR (coefficients and state)", rel_iir / big,
               dpsi_deg(h, mmg_cscale(s_iir, 1.0 / (double)n), psi));
        printf("%-46s %12.3g %11.5f deg\n", "IIR state only (gains from float coefficients)",
               rel_st / big, dpsi_deg(h, mmg_cscale(s_st, 1.0 / (double)n), psi));
        printf("%-46s %12s %11.5f deg\n", "front end + IIR", "",
               dpsi_deg(h, mmg_cscale(s_both, 1.0 / (double)n), psi));
        printf("%-46s %12s %11.5f deg\n", "beat phasor recurrence", "",
               dpsi_deg(h, mmg_cscale(s_e, 1.0 / (double)n), psi));

        /* regression sum conj(e)·z over long runs: the library's two-level
         * sum (256-term inner blocks, Neumaier outer) in float vs double,
         * on the steady-state model z = c0 + c1·e at the decimated rate */
        {
            double secs[3] = {60.0, 600.0, 3600.0};
            int r;
            for (r = 0; r < 3; r++) {
                size_t m = (size_t)(secs[r] / h->t_dec), i;
                float in_re = 0, in_im = 0, hi_re = 0, hi_im = 0, lo_re = 0, lo_im = 0;
                float nv_re = 0, nv_im = 0;
                double sd_re = 0, sd_im = 0;
                mmg_u128 ph = h->beat_first;
                for (i = 0; i < m; i++) {
                    mmg_cplx ee = mmg_cexpi(mmg_nco_angle(ph));
                    mmg_cplx zz = mmg_cadd(c0, mmg_cmul(c1, ee));
                    mmg_cplx t = mmg_cmul(mmg_cconj(ee), zz);
                    ph = mmg_u128_add(ph, h->beat_step);
                    sd_re += t.re;
                    sd_im += t.im;
                    nv_re += (float)t.re;
                    nv_im += (float)t.im;
                    in_re += (float)t.re;
                    in_im += (float)t.im;
                    if ((i + 1) % 256 == 0 || i + 1 == m) {
                        float s1 = hi_re + in_re, s2 = hi_im + in_im;
                        lo_re += fabsf(hi_re) >= fabsf(in_re) ? (hi_re - s1) + in_re : (in_re - s1) + hi_re;
                        lo_im += fabsf(hi_im) >= fabsf(in_im) ? (hi_im - s2) + in_im : (in_im - s2) + hi_im;
                        hi_re = s1;
                        hi_im = s2;
                        in_re = in_im = 0;
                    }
                }
                {
                    mmg_cplx dk = mmg_c(((double)hi_re + (double)lo_re - sd_re) / (double)m,
                                        ((double)hi_im + (double)lo_im - sd_im) / (double)m);
                    mmg_cplx dn = mmg_c(((double)nv_re - sd_re) / (double)m,
                                        ((double)nv_im - sd_im) / (double)m);
                    printf("regression sum over %6.0f s (%8zu outputs): compensated %9.5f deg, "
                           "plain %9.3f deg\n",
                           secs[r], m, dpsi_deg(h, dk, psi), dpsi_deg(h, dn, psi));
                }
            }
        }
    }
    free(mem);
    free(x);
    free(zd);
    free(zfe);
    free(ziir);
    free(zboth);
    free(e);
    free(ring);
    free(yd);
    free(yf);
    free(zcoef);
    free(zstate);
    return 0;
}
