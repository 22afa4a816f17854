/* mmg-bench: the simulator (libmmg-cal) against GSL's rk8pd on eq. (7).
 * The same case as bench/sim_vs_gsl.c (the simulator's own benchmark, by
 * its author): default profile, heading 30°, quadrature 10·ω_E, started in
 * Hill's steady state, gsl_odeiv2 rk8pd with abs = rel tolerance 1e-12;
 * errors against Hill's steady state over the last tenth. Built only when
 * meson finds GSL (MMG_BENCH_HAVE_GSL). */
#include <math.h>
#include <stdlib.h>

#include "bench.h"
#include "mmg/sim.h"

#define PI 3.14159265358979323846

double mb_sim_rate(size_t n, int runs)
{
    double *y = malloc(n * sizeof(double)), t[32];
    mmg_sim_params p;
    int r;
    if (!y || runs < 1 || runs > 32) {
        free(y);
        return -1.0;
    }
    mmg_sim_params_init(&p);
    p.heading_rad = 30.0 * PI / 180.0;
    p.noise_sigma = 0.005;
    for (r = 0; r < runs; r++) {
        mmg_sim *s;
        double t0 = mb_now();
        if (mmg_sim_create(&p, &s) != MMG_OK) {
            free(y);
            return -1.0;
        }
        mmg_sim_generate(s, y, n);
        mmg_sim_destroy(s);
        t[r] = mb_now() - t0;
    }
    free(y);
    return (double)n / mb_median(t, runs);
}

#ifdef MMG_BENCH_HAVE_GSL
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "core/internal.h"
#include "model/geometry.h"
#include "model/hill.h"

typedef struct eq7 {
    double w0, a, m, wm, php, wd, phd, Fr, Fq;
} eq7;

static int rhs(double t, const double y[], double f[], void *ctx)
{
    const eq7 *e = (const eq7 *)ctx;
    f[0] = y[1];
    f[1] = -2.0 * e->a * y[1] - e->w0 * e->w0 * (1.0 + e->m * sin(e->wm * t - e->php)) * y[0] +
           e->Fr * sin(e->wd * t + e->phd) + e->Fq * cos(e->wd * t + e->phd);
    return GSL_SUCCESS;
}

/* Hill's steady state at sample n (and its derivative), phases in long double */
static double hill_at(const mmg_hill *h, const eq7 *e, long double fd, long double fm, size_t n,
                      double *xd)
{
    double fr = e->Fq * cos(e->phd) + e->Fr * sin(e->phd);
    double fi = e->Fq * sin(e->phd) - e->Fr * cos(e->phd);
    double x = 0.0, v = 0.0;
    int k;
    for (k = -h->K; k <= h->K; k++) {
        long double cyc = fmodl((long double)n * (fd + (long double)k * fm), 1.0L);
        double ph = 2.0 * PI * (double)cyc, w = e->wd + (double)k * e->wm;
        mmg_cplx A = h->A[k + h->K];
        double cr = A.re * fr - A.im * fi, ci = A.re * fi + A.im * fr;
        x += cr * cos(ph) - ci * sin(ph);
        v -= w * (cr * sin(ph) + ci * cos(ph));
    }
    if (xd)
        *xd = v;
    return x;
}

static double err_tail(const double *y, size_t n, const mmg_hill *h, const eq7 *e, long double fd,
                       long double fm)
{
    double err = 0.0, amp = 0.0;
    size_t i;
    for (i = n - n / 10; i < n; i++) {
        double r = hill_at(h, e, fd, fm, i, NULL);
        err = fmax(err, fabs(y[i] - r));
        amp = fmax(amp, fabs(r));
    }
    return err / amp;
}

static double run_gsl(eq7 *e, double fs, double *out, size_t n, const double y0[2], long *steps)
{
    gsl_odeiv2_system sys = {rhs, NULL, 2, e};
    gsl_odeiv2_driver *d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-12, 1e-12);
    double y[2] = {y0[0], y0[1]}, t = 0.0, t0 = mb_now(), t1;
    size_t i;
    out[0] = y[0];
    for (i = 1; i < n; i++) {
        if (gsl_odeiv2_driver_apply(d, &t, (double)i / fs, y) != GSL_SUCCESS)
            break;
        out[i] = y[0];
    }
    t1 = mb_now();
    *steps = (long)d->n;
    gsl_odeiv2_driver_free(d);
    return i == n ? t1 - t0 : -1.0;
}

static double run_sim(const mmg_sim_params *p, double *out, size_t n)
{
    mmg_sim *s;
    double t0 = mb_now(), t1;
    if (mmg_sim_create(p, &s) != MMG_OK)
        return -1.0;
    mmg_sim_generate(s, out, n);
    mmg_sim_destroy(s);
    t1 = mb_now();
    return t1 - t0;
}

int mb_simgsl_run(size_t n, int runs, mb_simgsl *out)
{
    mmg_sim_params p;
    mmg_sense sn;
    mmg_hill h;
    eq7 e;
    double *y = malloc(n * sizeof(double)), tg[32], ts[32], y0[2], kap, rate, fs;
    long double fd, fm;
    int r;
    if (!y || runs < 1 || runs > 32 || n < 1000) {
        free(y);
        return -1;
    }
    gsl_set_error_handler_off();
    mmg_sim_params_init(&p);
    p.heading_rad = 30.0 * PI / 180.0;
    p.quadrature_rad_s = 10.0 * MMG_EARTH_RATE;
    p.start_at_rest = 0;
    fs = p.device.sample_rate_hz;
    mmg__config_sense(&p.device, &sn);
    if (mmg_hill_solve(&sn, &h) != 0) {
        free(y);
        return -1;
    }
    kap = p.device.scale_factor * hypot(sn.w0 * sn.w0 - sn.wd * sn.wd, 2.0 * sn.a * sn.wd);
    rate = mmg_earth_rate_y(p.heading_rad, 0.0, p.device.latitude_rad, 0.0, 0.0);
    e.w0 = sn.w0;
    e.a = sn.a;
    e.m = sn.m;
    e.wm = sn.wm;
    e.php = sn.phi_p;
    e.wd = sn.wd;
    e.phd = p.device.drive_phase_rad;
    e.Fr = kap * rate;
    e.Fq = kap * p.quadrature_rad_s;
    fd = (long double)p.device.drive_freq_hz / (long double)fs;
    fm = (long double)p.device.pump_freq_hz / (long double)fs;
    y0[0] = hill_at(&h, &e, fd, fm, 0, &y0[1]);
    for (r = 0; r < runs; r++) { /* interleaved: both see the same machine load */
        tg[r] = run_gsl(&e, fs, y, n, y0, &out->gsl_steps);
        ts[r] = run_sim(&p, y, n);
        if (tg[r] < 0.0 || ts[r] < 0.0) {
            free(y);
            return -1;
        }
    }
    run_gsl(&e, fs, y, n, y0, &out->gsl_steps);
    out->gsl_err = err_tail(y, n, &h, &e, fd, fm);
    run_sim(&p, y, n);
    out->sim_err = err_tail(y, n, &h, &e, fd, fm);
    out->gsl_s = mb_median(tg, runs);
    out->sim_s = mb_median(ts, runs);
    out->n = n;
    free(y);
    return 0;
}
#else
int mb_simgsl_run(size_t n, int runs, mb_simgsl *out)
{
    (void)n;
    (void)runs;
    (void)out;
    return -1;
}
#endif
