/* mmg-bench: libmmg's demodulated coefficients against the naive double
 * chain, and the azimuth's bits across chunkings.
 *
 * Signal (noise-free): s = Re((D + B e^{iΔt} + M e^{−iΔt}) e^{iθ}), θ the
 * exact drive phase, Δ = 2π(f_pump − 2 f_drive). Each chain's decimated
 * outputs are fitted, by least squares on {g0, g+ e^{iΔt}, g− e^{−iΔt}}
 * with the chain's own exact gains g, over t >= 4 s (both filters settled
 * far below 1e-12); D, B, M are compared. libmmg's gains come from its
 * chain design (white-box: the bench links the runtime's internals). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "core/internal.h"
#include "mmg/sim.h"

#define PI 3.14159265358979323846
#define PIL 3.14159265358979323846L
#define T_SETTLE 4.0

typedef long double complex lcx;

/* least squares z ≈ Σ c_k g_k e^{i s_k Δ t}, s = (0, +1, −1) */
static int fit3(size_t n, const double *t, const double *zr, const double *zi, const lcx g[3],
                double dw, lcx c[3])
{
    lcx G[3][4];
    size_t i;
    int r, k, col;
    memset(G, 0, sizeof(G));
    for (i = 0; i < n; i++) {
        lcx phi[3], z = (long double)zr[i] + (long double)zi[i] * (lcx)I;
        long double a = (long double)dw * (long double)t[i];
        phi[0] = g[0];
        phi[1] = g[1] * (cosl(a) + sinl(a) * (lcx)I);
        phi[2] = g[2] * (cosl(a) - sinl(a) * (lcx)I);
        for (r = 0; r < 3; r++) {
            for (k = 0; k < 3; k++)
                G[r][k] += conjl(phi[r]) * phi[k];
            G[r][3] += conjl(phi[r]) * z;
        }
    }
    for (col = 0; col < 3; col++) { /* Gauss-Jordan, partial pivoting */
        int p = col;
        for (r = col + 1; r < 3; r++)
            if (cabsl(G[r][col]) > cabsl(G[p][col]))
                p = r;
        if (cabsl(G[p][col]) == 0.0L)
            return -1;
        if (p != col)
            for (k = 0; k < 4; k++) {
                lcx tmp = G[p][k];
                G[p][k] = G[col][k];
                G[col][k] = tmp;
            }
        for (r = 0; r < 3; r++) {
            lcx f;
            if (r == col)
                continue;
            f = G[r][col] / G[col][col];
            for (k = col; k < 4; k++)
                G[r][k] -= f * G[col][k];
        }
    }
    for (k = 0; k < 3; k++)
        c[k] = G[k][3] / G[k][k];
    return 0;
}

static double reldiff(const lcx a[3], const lcx b[3], const lcx ref[3])
{
    double worst = 0.0;
    int k;
    for (k = 0; k < 3; k++)
        worst = fmax(worst, (double)(cabsl(a[k] - b[k]) / cabsl(ref[k])));
    return worst;
}

/* the azimuth after a stream fed in chunks of c (c = 0: pseudo-random) */
static int azimuth_bits(const mmg_config *cfg, const float *xf, const double *xd, size_t n, size_t c,
                        mmg_azimuth *az)
{
    mmg *h;
    size_t i = 0;
    uint64_t s = 12345;
    if (mmg_create(cfg, &h) != MMG_OK)
        return -1;
    while (i < n) {
        size_t k = c ? c : 1 + (size_t)(mb_uniform(&s) * 5000.0), stop = i < n / 2 ? n / 2 : n;
        if (k > stop - i)
            k = stop - i;
        if (xf)
            mmg_feed_samples(h, xf + i, k);
        else
            mmg_feed_samples_f64(h, xd + i, k);
        i += k;
        if (i == n / 2) /* a second position halfway, at the same sample whatever the chunks */
            mmg_set_position(h, 1.2);
    }
    memset(az, 0, sizeof(*az));
    az->struct_size = sizeof(*az);
    mmg_get_azimuth(h, az);
    mmg_destroy(h);
    return 0;
}

static int chunk_identity(int profile2)
{
    mmg_config cfg;
    mmg_sim_params p;
    mmg_sim *sim;
    size_t n, i, k;
    const size_t chunks[] = {4096, 1, 7, 0, 0, 0};
    float *xf;
    double *xd;
    mmg_azimuth ref, az;
    int ok = 1;
    mb_profile(profile2, &cfg);
    mmg_sim_params_init(&p);
    p.device = cfg;
    p.heading_rad = 0.7;
    p.noise_sigma = 0.005;
    n = (size_t)(8.0 * cfg.sample_rate_hz);
    xf = malloc(n * sizeof(float));
    xd = malloc(n * sizeof(double));
    if (!xf || !xd || mmg_sim_create(&p, &sim) != MMG_OK) {
        free(xf);
        free(xd);
        return -1;
    }
    mmg_sim_generate_f32(sim, xf, n);
    mmg_sim_destroy(sim);
    for (i = 0; i < n; i++)
        xd[i] = (double)xf[i];
    if (azimuth_bits(&cfg, xf, NULL, n, 4096 * 3, &ref) != 0)
        ok = -1;
    for (k = 0; ok == 1 && k < sizeof(chunks) / sizeof(chunks[0]); k++) {
        size_t c = chunks[k] == 0 && k == 3 ? (size_t)(cfg.sample_rate_hz / 2000.0) : chunks[k];
        if (azimuth_bits(&cfg, xf, NULL, n, c, &az) != 0 || memcmp(&az, &ref, sizeof(az)) != 0)
            ok = 0;
    }
    if (ok == 1 && (azimuth_bits(&cfg, NULL, xd, n, 333, &az) != 0 || memcmp(&az, &ref, sizeof(az)) != 0))
        ok = 0;
    free(xf);
    free(xd);
    return ok;
}

int mb_accuracy_run(int profile2, double seconds, mb_accuracy *out)
{
    const lcx D = 0.31L - 0.12L * (lcx)I, B = -0.05L + 0.08L * (lcx)I, M = 0.004L + 0.001L * (lcx)I;
    const lcx truth[3] = {D, B, M};
    mmg_config cfg;
    mmg *h;
    mb_naive nv;
    size_t n, i, nl = 0, nn = 0, got;
    double *x, *tl, *zlr, *zli, *tn, *zn, dw, fs;
    uint64_t *idx;
    mmg_output *ring;
    lcx gl[3], gn[3], cl[3], cn[3];
    long double fd;
    int rc = -1;

    mb_profile(profile2, &cfg);
    fs = cfg.sample_rate_hz;
    cfg.output_ring = (int)(seconds * 2500.0) + 16;
    if (mmg_create(&cfg, &h) != MMG_OK)
        return -1;
    n = (size_t)(seconds * fs);
    dw = 2.0 * PI * h->delta_hz;
    fd = (long double)cfg.drive_freq_hz / (long double)fs;
    x = malloc(n * sizeof(double));
    ring = malloc((size_t)cfg.output_ring * sizeof(mmg_output));
    tl = malloc(n / 8 * sizeof(double));
    zlr = malloc(n / 8 * sizeof(double));
    zli = malloc(n / 8 * sizeof(double));
    tn = malloc(n / 8 * sizeof(double));
    zn = malloc(n / 4 * sizeof(double));
    idx = malloc(n / 8 * sizeof(uint64_t));
    if (!x || !ring || !tl || !zlr || !zli || !tn || !zn || !idx)
        goto done;
    for (i = 0; i < n; i++) {
        long double th = 2.0L * PIL * fmodl((long double)i * fd, 1.0L) + (long double)cfg.drive_phase_rad;
        long double t = (long double)i / (long double)fs, a = (long double)dw * t;
        lcx c = D + B * (cosl(a) + sinl(a) * (lcx)I) + M * (cosl(a) - sinl(a) * (lcx)I);
        x[i] = (double)creall(c * (cosl(th) + sinl(th) * (lcx)I));
    }
    for (i = 0; i < n; i += 4096)
        mmg_feed_samples_f64(h, x + i, n - i < 4096 ? n - i : 4096);
    mmg_read_output(h, ring, (size_t)cfg.output_ring, &got);
    for (i = 0; i < got; i++)
        if (ring[i].t_s >= T_SETTLE) {
            tl[nl] = ring[i].t_s;
            zlr[nl] = ring[i].z_re;
            zli[nl] = ring[i].z_im;
            nl++;
        }
    {
        /* the ring holds z / H(0): the gains relative to DC */
        mmg_cplx h0 = mmg_chain_response(&h->chain, 0.0), hp = mmg_chain_response(&h->chain, h->delta_hz),
                 hm = mmg_chain_response(&h->chain, -h->delta_hz), rp = mmg_cdiv(hp, h0),
                 rm = mmg_cdiv(hm, h0);
        gl[0] = 1.0L;
        gl[1] = (long double)rp.re + (long double)rp.im * (lcx)I;
        gl[2] = (long double)rm.re + (long double)rm.im * (lcx)I;
    }
    mb_naive_init(&nv, fs, cfg.drive_freq_hz, cfg.drive_phase_rad, h->chain.fc, h->chain.n);
    mb_naive_run_f64(&nv, x, n, zn, idx, 0);
    for (i = 0; i < nv.nout; i++)
        if ((double)idx[i] / fs >= T_SETTLE) {
            tn[nn] = (double)idx[i] / fs;
            zn[2 * nn] = zn[2 * i];
            zn[2 * nn + 1] = zn[2 * i + 1];
            nn++;
        }
    {
        double re, im;
        mb_naive_gain(&nv, 0.0, fs, &re, &im);
        gn[0] = (long double)re + (long double)im * (lcx)I;
        mb_naive_gain(&nv, h->delta_hz, fs, &re, &im);
        gn[1] = (long double)re + (long double)im * (lcx)I;
        mb_naive_gain(&nv, -h->delta_hz, fs, &re, &im);
        gn[2] = (long double)re + (long double)im * (lcx)I;
    }
    {
        double *nr = malloc(nn * sizeof(double)), *ni = malloc(nn * sizeof(double));
        if (!nr || !ni) {
            free(nr);
            free(ni);
            goto done;
        }
        for (i = 0; i < nn; i++) {
            nr[i] = zn[2 * i];
            ni[i] = zn[2 * i + 1];
        }
        if (fit3(nl, tl, zlr, zli, gl, dw, cl) == 0 && fit3(nn, tn, nr, ni, gn, dw, cn) == 0) {
            out->lib_vs_naive = reldiff(cl, cn, truth);
            out->lib_vs_truth = reldiff(cl, truth, truth);
            out->naive_vs_truth = reldiff(cn, truth, truth);
            rc = 0;
        }
        free(nr);
        free(ni);
    }
    out->chunk_identical = chunk_identity(profile2);
done:
    free(x);
    free(ring);
    free(tl);
    free(zlr);
    free(zli);
    free(tn);
    free(zn);
    free(idx);
    mmg_destroy(h);
    return rc;
}
