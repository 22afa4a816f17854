/* mmg-bench: the naive double-precision reference chain (what one writes
 * first): per-sample NCO with sin/cos, mixer, order-4 Butterworth as two
 * full-rate biquads on I and Q (transposed direct form II), decimation. */
#include <math.h>
#include <string.h>

#include "bench.h"

#define PI 3.14159265358979323846

void mb_naive_init(mb_naive *c, double fs, double fd, double phid, double fc, int n)
{
    const double K = tan(PI * fc / fs);
    int k;
    memset(c, 0, sizeof(*c));
    for (k = 0; k < 2; k++) { /* Butterworth order 4: Q_k = 1 / (2 cos((2k+1)π/8)) */
        double q = 1.0 / (2.0 * cos((double)(2 * k + 1) * PI / 8.0));
        double norm = 1.0 / (1.0 + K / q + K * K);
        c->b[k][0] = K * K * norm;
        c->b[k][1] = 2.0 * c->b[k][0];
        c->b[k][2] = c->b[k][0];
        c->b[k][3] = 2.0 * (K * K - 1.0) * norm;
        c->b[k][4] = (1.0 - K / q + K * K) * norm;
    }
    c->ph = phid;
    c->dph = 2.0 * PI * fd / fs;
    c->n = n;
}

static inline void step(mb_naive *c, double x, double *yr, double *yi)
{
    double v[2];
    int k, ch;
    v[0] = 2.0 * x * cos(c->ph);
    v[1] = -2.0 * x * sin(c->ph);
    c->ph += c->dph;
    if (c->ph >= 2.0 * PI)
        c->ph -= 2.0 * PI;
    for (k = 0; k < 2; k++) {
        const double *b = c->b[k];
        for (ch = 0; ch < 2; ch++) {
            double in = v[ch], y = b[0] * in + c->w[k][ch][0];
            c->w[k][ch][0] = b[1] * in - b[3] * y + c->w[k][ch][1];
            c->w[k][ch][1] = b[2] * in - b[4] * y;
            v[ch] = y;
        }
    }
    *yr = v[0];
    *yi = v[1];
}

void mb_naive_run_f32(mb_naive *c, const float *x, size_t k)
{
    size_t i;
    for (i = 0; i < k; i++) {
        double yr, yi;
        step(c, (double)x[i], &yr, &yi);
        if (++c->cnt == c->n) {
            c->cnt = 0;
            c->sink += yr + yi;
            c->nout++;
        }
    }
}

void mb_naive_run_f64(mb_naive *c, const double *x, size_t k, double *out, uint64_t *idx,
                      uint64_t first)
{
    size_t i;
    for (i = 0; i < k; i++) {
        double yr, yi;
        step(c, x[i], &yr, &yi);
        if (++c->cnt == c->n) {
            c->cnt = 0;
            c->sink += yr + yi;
            if (out) {
                out[2 * c->nout] = yr;
                out[2 * c->nout + 1] = yi;
                idx[c->nout] = first + i;
            }
            c->nout++;
        }
    }
}

void mb_naive_gain(const mb_naive *c, double f, double fs, double *re, double *im)
{
    double w = 2.0 * PI * f / fs, gr = 1.0, gi = 0.0;
    int k;
    for (k = 0; k < 2; k++) {
        const double *b = c->b[k];
        /* (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2), z = e^{iw} */
        double nr = b[0] + b[1] * cos(w) + b[2] * cos(2.0 * w), ni = -b[1] * sin(w) - b[2] * sin(2.0 * w);
        double dr = 1.0 + b[3] * cos(w) + b[4] * cos(2.0 * w), di = -b[3] * sin(w) - b[4] * sin(2.0 * w);
        double d2 = dr * dr + di * di, hr = (nr * dr + ni * di) / d2, hi = (ni * dr - nr * di) / d2;
        double tr = gr * hr - gi * hi;
        gi = gr * hi + gi * hr;
        gr = tr;
    }
    *re = gr;
    *im = gi;
}
