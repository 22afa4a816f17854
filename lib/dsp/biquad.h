/* Butterworth low-pass as a cascade of biquads (bilinear transform with
 * prewarping), its exact frequency response, and a complex-signal runner. */
#ifndef MMG_DSP_BIQUAD_H
#define MMG_DSP_BIQUAD_H

#include "common/cplx.h"

#define MMG_IIR_MAX_SECTIONS 4

typedef struct mmg_biquad {
    double b0, b1, b2, a1, a2; /* H(z) = (b0 + b1 z^-1 + b2 z^-2)/(1 + a1 z^-1 + a2 z^-2) */
} mmg_biquad;

typedef struct mmg_iir {
    int sections;
    mmg_biquad s[MMG_IIR_MAX_SECTIONS];
} mmg_iir;

/* State for complex input: transposed direct form II, [section][re/im]. */
typedef struct mmg_iir_state {
    double w1[MMG_IIR_MAX_SECTIONS][2], w2[MMG_IIR_MAX_SECTIONS][2];
} mmg_iir_state;

/* Design an order-`order` (even, 2..8) Butterworth low-pass with cutoff fc
 * at sample rate fs (0 < fc < fs/2). Returns 0 or -1. */
int mmg_butterworth_lowpass(int order, double fc, double fs, mmg_iir *out);

/* Frequency response of the realized coefficients at f (Hz, may be
 * negative). */
mmg_cplx mmg_iir_response(const mmg_iir *d, double f, double fs);

/* The analytic response the design targets: the analog Butterworth
 * prototype at the prewarped frequency, H_a(i·tan(πf/fs)/tan(πfc/fs)). */
mmg_cplx mmg_butterworth_analytic(int order, double fc, double fs, double f);

/* Slowest pole decay rate, 1/s: min over poles of −ln|p|·fs. */
double mmg_iir_slowest_rate(const mmg_iir *d, double fs);

void mmg_iir_reset(mmg_iir_state *st);

/* One complex sample through the cascade (re and im: the same operations,
 * written out side by side so that they vectorize as a pair). */
static inline mmg_cplx mmg_iir_step(const mmg_iir *d, mmg_iir_state *st, mmg_cplx x)
{
    double vr = x.re, vi = x.im;
    int k, n = d->sections;
    for (k = 0; k < n; k++) {
        const mmg_biquad *c = &d->s[k];
        double yr = c->b0 * vr + st->w1[k][0], yi = c->b0 * vi + st->w1[k][1];
        st->w1[k][0] = c->b1 * vr - c->a1 * yr + st->w2[k][0];
        st->w1[k][1] = c->b1 * vi - c->a1 * yi + st->w2[k][1];
        st->w2[k][0] = c->b2 * vr - c->a2 * yr;
        st->w2[k][1] = c->b2 * vi - c->a2 * yi;
        vr = yr;
        vi = yi;
    }
    return mmg_c(vr, vi);
}

#endif
