/* mmg_cal_fit stage 1: each run through the runtime's own chain (mixer,
 * CIC3, IIR, exact gains), then per segment the LS of z on {1, e^{iΔt},
 * e^{−iΔt}} after the segment's settling time. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cal/fit.h"
#include "common/msg.h"
#include "core/internal.h"
#include "estim/herm.h"

#define SETTLE_TAU 12.0 /* plant time constants discarded after a segment starts */

typedef struct zout {
    double t;
    mmg_cplx z;
} zout;

static int segment_fit(const zout *z, size_t nz, double t0, double t1, double dw, double kappa,
                       mmg_cplx *c, double *var, size_t *used)
{
    long double G[3][3][2], r[3][2], zz = 0.0L;
    mmg_cplx Gc[9], L[9], rc[3], x[3], col[3], unit[3];
    double sc[3], rss, fitted, n = 0.0, s2;
    size_t i;
    int a, b;
    memset(G, 0, sizeof(G));
    memset(r, 0, sizeof(r));
    for (i = 0; i < nz; i++) {
        mmg_cplx e, ph[3];
        if (z[i].t < t0 || z[i].t > t1)
            continue;
        e = mmg_cexpi(dw * z[i].t);
        ph[0] = mmg_c(1.0, 0.0);
        ph[1] = e;
        ph[2] = mmg_cconj(e);
        for (a = 0; a < 3; a++) {
            mmg_cplx rr = mmg_cmulc(z[i].z, ph[a]); /* conj(φ_a) z */
            r[a][0] += (long double)rr.re;
            r[a][1] += (long double)rr.im;
            for (b = 0; b < 3; b++) {
                mmg_cplx g = mmg_cmulc(ph[b], ph[a]); /* conj(φ_a) φ_b */
                G[a][b][0] += (long double)g.re;
                G[a][b][1] += (long double)g.im;
            }
        }
        zz += (long double)mmg_cabs2(z[i].z);
        n += 1.0;
    }
    *used = (size_t)n;
    if (!(n - 3.0 * kappa > 3.0 * kappa))
        return -1;
    for (a = 0; a < 3; a++) {
        rc[a] = mmg_c((double)r[a][0], (double)r[a][1]);
        for (b = 0; b < 3; b++)
            Gc[a * 3 + b] = mmg_c((double)G[a][b][0], (double)G[a][b][1]);
    }
    if (mmg_herm_factor(Gc, 3, 1e-12, L, sc) != 0)
        return -1;
    mmg_herm_solve(L, sc, 3, rc, x);
    fitted = 0.0;
    for (a = 0; a < 3; a++)
        fitted += mmg_cmulc(rc[a], x[a]).re;
    rss = (double)zz - fitted;
    if (rss < 0.0)
        rss = 0.0;
    s2 = rss / (n - 3.0 * kappa);
    for (a = 0; a < 2; a++) {
        for (b = 0; b < 3; b++)
            unit[b] = mmg_c(a == b ? 1.0 : 0.0, 0.0);
        mmg_herm_solve(L, sc, 3, unit, col);
        var[a] = col[a].re * s2 * kappa;
        c[a] = x[a];
    }
    return 0;
}

int mmg_fit_demod_run(const mmg_config *cfg, const mmg_cal_run *r, size_t run_index,
                      mmg_fit_obs *obs, char *msg, size_t cap)
{
    mmg_config c = *cfg;
    mmg *h;
    zout *z;
    mmg_output *ring;
    size_t nz = 0, maxz, fed = 0, chunk, k;
    double fs = cfg->sample_rate_hz, dw, kappa, t_filter, slow_on, slow_off;
    mmg_cplx hb;
    mmg_msg m;
    int rc;

    mmg_msg_init(&m, msg, cap);
    c.method = MMG_METHOD_CENTER; /* only the chain is used: no pump-depth requirement */
    c.output_ring = 1 << 16;
    rc = mmg_create(&c, &h);
    if (rc != MMG_OK) {
        mmg_msg_str(&m, "nominal configuration rejected");
        return rc;
    }
    maxz = r->n / (size_t)h->chain.n + 2;
    z = malloc(maxz * sizeof(*z));
    ring = malloc(((size_t)1 << 16) * sizeof(*ring));
    if (!z || !ring) {
        free(z);
        free(ring);
        mmg_destroy(h);
        return MMG_E_NOMEM;
    }
    chunk = (size_t)h->chain.n * ((size_t)1 << 15); /* half the ring per chunk */
    while (fed < r->n) {
        size_t n = r->n - fed < chunk ? r->n - fed : chunk, got = 0;
        if (r->samples_f32)
            mmg_feed_samples(h, r->samples_f32 + fed, n);
        else
            mmg_feed_samples_f64(h, r->samples_f64 + fed, n);
        fed += n;
        mmg_read_output(h, ring, (size_t)1 << 16, &got);
        for (k = 0; k < got && nz < maxz; k++) {
            z[nz].t = ring[k].t_s;
            z[nz].z = mmg_c(ring[k].z_re, ring[k].z_im);
            nz++;
        }
    }
    dw = 2.0 * 3.14159265358979323846 * (cfg->pump_freq_hz - 2.0 * cfg->drive_freq_hz);
    kappa = h->chain.noise_kappa;
    t_filter = h->chain.t_filter + (double)(3 * h->chain.n) / fs;
    slow_on = h->plant.slow_rate;
    slow_off = h->plant.p.a;
    /* ring z is divided by H(0); the beat term carries H(Δ)/H(0) */
    hb = mmg_cdiv(h->gains.H[1], h->gains.H[0]);
    for (k = 0; k < r->nsegments; k++) {
        const mmg_cal_segment *s = &r->segments[k];
        double settle = t_filter + SETTLE_TAU / (s->pump_on ? fmin(slow_on, slow_off) : slow_off);
        double t0 = (double)s->first / fs + settle, t1 = (double)(s->first + s->count) / fs;
        double need = 2.0 / fabs(dw / (2.0 * 3.14159265358979323846));
        mmg_cplx cc[2];
        double var[2];
        size_t used;
        obs[k].rate = s->rate_rad_s;
        obs[k].pump = s->pump_on ? 1 : 0;
        if (t1 - t0 < need || segment_fit(z, nz, t0, t1, dw, kappa, cc, var, &used) != 0) {
            mmg_msg_str(&m, "run ");
            mmg_msg_int(&m, (long)run_index);
            mmg_msg_str(&m, " segment ");
            mmg_msg_int(&m, (long)k);
            mmg_msg_str(&m, ": ");
            mmg_msg_dbl(&m, t1 - t0 > 0.0 ? t1 - t0 : 0.0);
            mmg_msg_str(&m, " s left after settling (");
            mmg_msg_dbl(&m, settle);
            mmg_msg_str(&m, " s); at least ");
            mmg_msg_dbl(&m, need);
            mmg_msg_str(&m, " s (two beat periods) are needed");
            free(z);
            free(ring);
            mmg_destroy(h);
            return MMG_E_RANGE;
        }
        obs[k].c0 = cc[0];
        obs[k].v0 = var[0];
        obs[k].c1 = mmg_cdiv(cc[1], hb);
        obs[k].v1 = var[1] / mmg_cabs2(hb);
        obs[k].n = used;
    }
    free(z);
    free(ring);
    mmg_destroy(h);
    return MMG_OK;
}
