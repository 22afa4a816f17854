#include "dsp/chain.h"

#include <math.h>
#include <string.h>

#include "common/msg.h"
#include "dsp/frontend.h"

mmg_cplx mmg_chain_response(const mmg_chain *c, double f)
{
    return mmg_cmul(mmg_cic3_response(c->n, f, c->fs), mmg_iir_response(&c->iir, f, c->fdec));
}

/* r(l) = Σ_k q_k q_{k+l}, l = 0..2, for the IIR impulse response q. */
static int iir_autocorr(const mmg_iir *d, double r[3])
{
    mmg_iir_state st;
    double q0 = 0.0, q1 = 0.0, big = 0.0;
    long k;
    mmg_iir_reset(&st);
    r[0] = r[1] = r[2] = 0.0;
    for (k = 0; k < 20000000L; k++) {
        double q = mmg_iir_step(d, &st, mmg_c(k == 0 ? 1.0 : 0.0, 0.0)).re;
        double aq = fabs(q);
        r[0] += q * q;
        r[1] += q * q1;
        r[2] += q * q0;
        q0 = q1;
        q1 = q;
        if (aq > big)
            big = aq;
        if (k > 16 && aq < 1e-20 * big && fabs(q0) < 1e-20 * big)
            return 0;
    }
    return -1;
}

static int design(double fs, double f_drive, double delta_hz, double cutoff, int order,
                  int decimation, mmg_chain *out, int with_noise, char *msg, size_t cap);

int mmg_chain_design(double fs, double f_drive, double delta_hz, double cutoff, int order,
                     int decimation, mmg_chain *out, char *msg, size_t cap)
{
    return design(fs, f_drive, delta_hz, cutoff, order, decimation, out, 1, msg, cap);
}

int mmg_chain_check(double fs, double f_drive, double delta_hz, double cutoff, int order,
                    int decimation, char *msg, size_t cap)
{
    mmg_chain c;
    return design(fs, f_drive, delta_hz, cutoff, order, decimation, &c, 0, msg, cap);
}

static int design(double fs, double f_drive, double delta_hz, double cutoff, int order,
                  int decimation, mmg_chain *out, int with_noise, char *msg, size_t cap)
{
    double fc, r[3], Rc[3], hsum, g0, sumsq;
    int n, l, i;
    mmg_msg m;

    /* the unused biquad sections and the padding too: the chain is copied
     * into the handle, whose bytes must be fully defined */
    memset(out, 0, sizeof(*out));
    mmg_msg_init(&m, msg, cap);

    fc = cutoff > 0.0 ? cutoff : fmin(20.0 * fabs(delta_hz), f_drive / 8.0);
    order = order > 0 ? order : 4;
    if (decimation > 0) {
        n = decimation;
    } else {
        /* about 2 kHz, at least 40 cutoffs, at most 5000 (a narrower IIR
         * would put its poles needlessly close to z = 1) */
        double target = fmax(40.0 * fc, fmin(2000.0, 5000.0 * fc));
        double nn = floor(fs / target + 0.5);
        if (nn < 1.0)
            nn = 1.0;
        if (nn > 4096.0)
            nn = 4096.0;
        n = (int)nn;
        while (n > 1 && fs / (double)n < 40.0 * fc)
            n--;
    }
    if (fs / (double)n > 1e4 * fc) {
        mmg_msg_str(&m, "decimated rate ");
        mmg_msg_dbl(&m, fs / (double)n);
        mmg_msg_str(&m, " Hz is more than 1e4 x the filter cutoff ");
        mmg_msg_dbl(&m, fc);
        mmg_msg_str(&m, " Hz (beat frequency too low for this sample rate; raise decimation)");
        return -1;
    }
    if (fs / (double)n < 10.0 * fc) {
        mmg_msg_str(&m, "decimated rate ");
        mmg_msg_dbl(&m, fs / (double)n);
        mmg_msg_str(&m, " Hz (sample_rate_hz / decimation ");
        mmg_msg_int(&m, n);
        mmg_msg_str(&m, ") is below 10 x filter cutoff ");
        mmg_msg_dbl(&m, fc);
        mmg_msg_str(&m, " Hz");
        return -1;
    }
    out->n = n;
    out->order = order;
    out->fs = fs;
    out->fdec = fs / (double)n;
    out->fc = fc;
    if (mmg_butterworth_lowpass(order, fc, out->fdec, &out->iir) != 0) {
        mmg_msg_str(&m, "filter_order ");
        mmg_msg_int(&m, order);
        mmg_msg_str(&m, " with filter_cutoff_hz ");
        mmg_msg_dbl(&m, fc);
        mmg_msg_str(&m, " cannot be designed");
        return -1;
    }
    out->iir_rate = mmg_iir_slowest_rate(&out->iir, out->fdec);
    out->t_filter = (double)(3 * n - 1) / fs + log(1e7) / out->iir_rate;
    if (!with_noise)
        return 0;
    if (iir_autocorr(&out->iir, r) != 0) {
        mmg_msg_str(&m, "filter impulse response does not decay (filter_cutoff_hz ");
        mmg_msg_dbl(&m, fc);
        mmg_msg_str(&m, " too low for the decimated rate)");
        return -1;
    }
    /* CIC autocorrelation at lags 0, N, 2N (normalized taps, Σh = 1) */
    hsum = (double)n * (double)n * (double)n;
    for (l = 0; l < 3; l++) {
        double acc = 0.0;
        for (i = 0; i + l * n <= 3 * n - 3; i++)
            acc += (mmg_cic3_tap(n, i) / hsum) * (mmg_cic3_tap(n, i + l * n) / hsum);
        Rc[l] = acc;
    }
    sumsq = Rc[0] * r[0] + 2.0 * (Rc[1] * r[1] + Rc[2] * r[2]);
    g0 = mmg_iir_response(&out->iir, 0.0, out->fdec).re;
    out->noise_kappa = g0 * g0 / ((double)n * sumsq);
    return 0;
}
