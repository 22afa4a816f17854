/* The simulator (libmmg-cal) against GSL's rk8pd on eq. (7): the one
 * implementation of the comparison, used by mmg-bench (a short form: 2 s
 * started in Hill's steady state) and by bench/sim_vs_gsl.c (the
 * simulator's own benchmark: 10 s, from rest and in the steady state).
 * The case: default profile, heading 30°, quadrature 10·ω_E, gsl_odeiv2
 * rk8pd with abs = rel tolerance 1e-12, one driver_apply per sample (at
 * this tolerance its steps would be about as long as a sample anyway, so it
 * takes one rk8pd step, 13 evaluations of the right-hand side, per sample);
 * errors against Hill's steady state (lib/model/hill.c, phases in long
 * double) over the last tenth. The GSL part is built only when meson finds
 * GSL (MMG_BENCH_HAVE_GSL). */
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

struct mb_simgsl_case {
    mmg_sim_params p;
    mmg_hill h;
    eq7 e;
    double fs;
    long double fd, fm; /* drive and pump frequency / f_s */
};

static int rhs(double t, const double y[], double f[], void *ctx)
{
    const eq7 *e = (const eq7 *)ctx;
    f[0] = y[1];
    f[1] = -2.0 * e->a * y[1] - e->w0 * e->w0 * (1.0 + e->m * sin(e->wm * t - e->php)) * y[0] +
           e->Fr * sin(e->wd * t + e->phd) + e->Fq * cos(e->wd * t + e->phd);
    return GSL_SUCCESS;
}

/* Hill's steady state at sample n (and its derivative), phases in long double */
static double hill_at(const mb_simgsl_case *c, size_t n, double *xd)
{
    const mmg_hill *h = &c->h;
    const eq7 *e = &c->e;
    double fr = e->Fq * cos(e->phd) + e->Fr * sin(e->phd);
    double fi = e->Fq * sin(e->phd) - e->Fr * cos(e->phd);
    double x = 0.0, v = 0.0;
    int k;
    for (k = -h->K; k <= h->K; k++) {
        long double cyc = fmodl((long double)n * (c->fd + (long double)k * c->fm), 1.0L);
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

static double err_tail(const mb_simgsl_case *c, const double *y, size_t n)
{
    double err = 0.0, amp = 0.0;
    size_t i;
    for (i = n - n / 10; i < n; i++) {
        double r = hill_at(c, i, NULL);
        err = fmax(err, fabs(y[i] - r));
        amp = fmax(amp, fabs(r));
    }
    return err / amp;
}

/* CPU seconds for n samples (-1 if GSL failed); *steps: the rk8pd steps taken */
static double run_gsl(mb_simgsl_case *c, double *out, size_t n, const double y0[2], long *steps)
{
    gsl_odeiv2_system sys = {rhs, NULL, 2, &c->e};
    gsl_odeiv2_driver *d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-12, 1e-12);
    double y[2] = {y0[0], y0[1]}, t = 0.0, t0 = mb_now(), t1;
    size_t i;
    long nsteps = 0;
    out[0] = y[0];
    for (i = 1; i < n; i++) {
        if (gsl_odeiv2_driver_apply(d, &t, (double)i / c->fs, y) != GSL_SUCCESS)
            break;
        nsteps += (long)d->n; /* steps taken by this call */
        out[i] = y[0];
    }
    t1 = mb_now();
    *steps = nsteps;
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

mb_simgsl_case *mb_simgsl_case_new(void)
{
    mb_simgsl_case *c = malloc(sizeof(*c));
    mmg_sense sn;
    double kap, rate;
    if (!c)
        return NULL;
    gsl_set_error_handler_off();
    mmg_sim_params_init(&c->p);
    c->p.heading_rad = 30.0 * PI / 180.0;
    c->p.quadrature_rad_s = 10.0 * MMG_EARTH_RATE;
    c->fs = c->p.device.sample_rate_hz;
    mmg__config_sense(&c->p.device, &sn);
    if (mmg_hill_solve(&sn, &c->h) != 0) {
        free(c);
        return NULL;
    }
    kap = c->p.device.scale_factor * hypot(sn.w0 * sn.w0 - sn.wd * sn.wd, 2.0 * sn.a * sn.wd);
    rate = mmg_earth_rate_y(c->p.heading_rad, 0.0, c->p.device.latitude_rad, 0.0, 0.0);
    c->e.w0 = sn.w0;
    c->e.a = sn.a;
    c->e.m = sn.m;
    c->e.wm = sn.wm;
    c->e.php = sn.phi_p;
    c->e.wd = sn.wd;
    c->e.phd = c->p.device.drive_phase_rad;
    c->e.Fr = kap * rate;
    c->e.Fq = kap * c->p.quadrature_rad_s;
    c->fd = (long double)c->p.device.drive_freq_hz / (long double)c->fs;
    c->fm = (long double)c->p.device.pump_freq_hz / (long double)c->fs;
    return c;
}

void mb_simgsl_case_free(mb_simgsl_case *c) { free(c); }

int mb_simgsl_compare(mb_simgsl_case *c, size_t n, int runs, int from_rest, mb_simgsl *out)
{
    double *y = malloc(n * sizeof(double)), tg[32], ts[32], y0[2] = {0.0, 0.0};
    int r;
    if (!y || runs < 1 || runs > 32 || n < 1000) {
        free(y);
        return -1;
    }
    if (!from_rest)
        y0[0] = hill_at(c, 0, &y0[1]);
    c->p.start_at_rest = from_rest;
    for (r = 0; r < runs; r++) { /* interleaved: both see the same machine load */
        tg[r] = run_gsl(c, y, n, y0, &out->gsl_steps);
        ts[r] = run_sim(&c->p, y, n); /* the errors come from the dedicated runs below */
        if (tg[r] < 0.0 || ts[r] < 0.0) {
            free(y);
            return -1;
        }
    }
    run_gsl(c, y, n, y0, &out->gsl_steps);
    out->gsl_err = err_tail(c, y, n);
    run_sim(&c->p, y, n);
    out->sim_err = err_tail(c, y, n);
    out->gsl_s = mb_median(tg, runs);
    out->sim_s = mb_median(ts, runs);
    out->gsl_min_s = tg[0]; /* sorted by mb_median */
    out->sim_min_s = ts[0];
    out->n = n;
    free(y);
    return 0;
}

int mb_simgsl_run(size_t n, int runs, mb_simgsl *out)
{
    mb_simgsl_case *c = mb_simgsl_case_new();
    int rc = c ? mb_simgsl_compare(c, n, runs, 0, out) : -1;
    mb_simgsl_case_free(c);
    return rc;
}
#else
mb_simgsl_case *mb_simgsl_case_new(void) { return NULL; }

void mb_simgsl_case_free(mb_simgsl_case *c) { (void)c; }

int mb_simgsl_compare(mb_simgsl_case *c, size_t n, int runs, int from_rest, mb_simgsl *out)
{
    (void)c;
    (void)n;
    (void)runs;
    (void)from_rest;
    (void)out;
    return -1;
}

int mb_simgsl_run(size_t n, int runs, mb_simgsl *out)
{
    (void)n;
    (void)runs;
    (void)out;
    return -1;
}
#endif
