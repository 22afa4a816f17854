#include "dsp/biquad.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846

int mmg_butterworth_lowpass(int order, double fc, double fs, mmg_iir *out)
{
    double K;
    int k;
    if (order < 2 || order > 2 * MMG_IIR_MAX_SECTIONS || order % 2 != 0)
        return -1;
    if (!(fs > 0.0) || !(fc > 0.0) || !(fc < 0.5 * fs))
        return -1;
    K = tan(PI * fc / fs); /* prewarped analog cutoff, in units of 2·fs */
    out->sections = order / 2;
    for (k = 0; k < order / 2; k++) {
        /* prototype pole pair at angle π/2 + π(2k+1)/(2·order): s² + s/Q + 1 */
        double theta = PI * (double)(2 * k + 1) / (2.0 * (double)order);
        double invQ = 2.0 * sin(theta);
        double norm = 1.0 / (1.0 + K * invQ + K * K);
        mmg_biquad *c = &out->s[k];
        c->b0 = K * K * norm;
        c->b1 = 2.0 * c->b0;
        c->b2 = c->b0;
        c->a1 = 2.0 * (K * K - 1.0) * norm;
        c->a2 = (1.0 - K * invQ + K * K) * norm;
    }
    return 0;
}

mmg_cplx mmg_iir_response(const mmg_iir *d, double f, double fs)
{
    double w = 2.0 * PI * f / fs;
    mmg_cplx z1 = mmg_cexpi(-w), z2 = mmg_cexpi(-2.0 * w);
    mmg_cplx H = mmg_c(1.0, 0.0);
    int k;
    for (k = 0; k < d->sections; k++) {
        const mmg_biquad *c = &d->s[k];
        /* b0 + b1 z^-1 + b2 z^-2 = b0 (1 + z^-1)² for this design, but use the
         * stored coefficients so the response is that of the realized filter. */
        mmg_cplx num = mmg_cadd(mmg_c(c->b0, 0.0),
                                mmg_cadd(mmg_cscale(z1, c->b1), mmg_cscale(z2, c->b2)));
        mmg_cplx den = mmg_cadd(mmg_c(1.0, 0.0),
                                mmg_cadd(mmg_cscale(z1, c->a1), mmg_cscale(z2, c->a2)));
        H = mmg_cmul(H, mmg_cdiv(num, den));
    }
    return H;
}

mmg_cplx mmg_butterworth_analytic(int order, double fc, double fs, double f)
{
    double x = tan(PI * f / fs) / tan(PI * fc / fs);
    mmg_cplx s = mmg_c(0.0, x), H = mmg_c(1.0, 0.0);
    int k;
    for (k = 0; k < order; k++) {
        double th = 0.5 * PI + PI * (double)(2 * k + 1) / (2.0 * (double)order);
        mmg_cplx pole = mmg_cexpi(th);
        /* 1/(s − p_k) with the gain Π(−p_k) = 1 folded in */
        H = mmg_cmul(H, mmg_cdiv(mmg_cscale(pole, -1.0), mmg_csub(s, pole)));
    }
    return H;
}

double mmg_iir_slowest_rate(const mmg_iir *d, double fs)
{
    double slowest = HUGE_VAL;
    int k;
    for (k = 0; k < d->sections; k++) {
        /* poles of z² + a1 z + a2: complex pair with |p|² = a2, or real */
        double a1 = d->s[k].a1, a2 = d->s[k].a2;
        double disc = a1 * a1 - 4.0 * a2, r;
        if (disc < 0.0) {
            r = sqrt(a2);
        } else {
            double q = -0.5 * (a1 + (a1 >= 0.0 ? sqrt(disc) : -sqrt(disc)));
            double p1 = fabs(q), p2 = q != 0.0 ? fabs(a2 / q) : 0.0;
            r = p1 > p2 ? p1 : p2;
        }
        if (r > 0.0 && -log(r) * fs < slowest)
            slowest = -log(r) * fs;
    }
    return slowest;
}

void mmg_iir_reset(mmg_iir_state *st) { memset(st, 0, sizeof(*st)); }
