/* The simulator against GSL's rk8pd (gsl_odeiv2, abs = rel tolerance
 * 1e-12) on 10 s of eq. (7), default profile, heading 30°, quadrature
 * 10·ω_E: CPU time (median of >= 5 interleaved runs) and error against
 * Hill's steady state (lib/model/hill.c, phases in long double) over the
 * last second. GSL produces every sample with gsl_odeiv2_driver_apply; at
 * this tolerance its steps would be about as long as a sample anyway, so it
 * takes one rk8pd step (13 evaluations of the right-hand side) per sample.
 * Two starts: from rest (the transient has decayed by t = 9 s to e^{−(a−ε)·9}
 * = 7e-13 of its start) and on Hill's state at t = 0 (pure method error).
 * Usage: sim_vs_gsl [runs] */
#define _POSIX_C_SOURCE 199309L
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "core/internal.h"
#include "mmg/sim.h"
#include "model/geometry.h"
#include "model/hill.h"

#define FS 100000.0
#define NS 1000000u /* 10 s */
#define PI 3.14159265358979323846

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

/* Hill's steady state at sample n (and its derivative) */
static double hill_at(const mmg_hill *h, const eq7 *e, long double fd, long double fm, unsigned n,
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

static double err_last_second(const double *y, const mmg_hill *h, const eq7 *e, long double fd,
                              long double fm)
{
    double err = 0.0, amp = 0.0;
    unsigned n;
    for (n = NS - 100000u; n < NS; n++) {
        double r = hill_at(h, e, fd, fm, n, NULL);
        err = fmax(err, fabs(y[n] - r));
        amp = fmax(amp, fabs(r));
    }
    return err / amp;
}

static double run_gsl(eq7 *e, double *out, const double y0[2], long *steps)
{
    gsl_odeiv2_system sys = {rhs, NULL, 2, e};
    gsl_odeiv2_driver *d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-12, 1e-12);
    double y[2] = {y0[0], y0[1]}, t = 0.0, t0 = bench_now(), t1;
    unsigned n;
    long nsteps = 0;
    out[0] = y[0];
    for (n = 1; n < NS; n++) {
        if (gsl_odeiv2_driver_apply(d, &t, (double)n / FS, y) != GSL_SUCCESS)
            break;
        nsteps += (long)d->n; /* steps taken by this call */
        out[n] = y[0];
    }
    t1 = bench_now();
    *steps = nsteps;
    gsl_odeiv2_driver_free(d);
    return n == NS ? t1 - t0 : -1.0;
}

static double run_sim(const mmg_sim_params *p, double *out)
{
    mmg_sim *s;
    double t0 = bench_now(), t1;
    if (mmg_sim_create(p, &s) != MMG_OK)
        return -1.0;
    mmg_sim_generate(s, out, NS);
    mmg_sim_destroy(s);
    t1 = bench_now();
    return t1 - t0;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 5, r, start;
    mmg_sim_params p;
    mmg_sense sn;
    mmg_hill h;
    eq7 e;
    double *y = malloc(NS * sizeof(double)), *scratch = malloc(NS * sizeof(double)), tg[16], ts[16];
    double kap, rate;
    long double fd, fm;
    long steps = 0;
    if (!y || !scratch || runs < 1 || runs > 16)
        return 1;
    gsl_set_error_handler_off();
    mmg_sim_params_init(&p);
    p.heading_rad = 30.0 * PI / 180.0;
    p.quadrature_rad_s = 10.0 * MMG_EARTH_RATE;
    mmg__config_sense(&p.device, &sn);
    if (mmg_hill_solve(&sn, &h) != 0)
        return 1;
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
    fd = (long double)p.device.drive_freq_hz / (long double)FS;
    fm = (long double)p.device.pump_freq_hz / (long double)FS;
    printf("10 s of eq. (7), default profile, heading 30 deg, q = 10 w_E; %d runs each\n", runs);
    printf("%-12s %-9s %12s %12s %14s\n", "start", "method", "median s", "min s", "err vs Hill");
    for (start = 0; start < 2; start++) {
        double y0[2] = {0.0, 0.0}, eg, es, mg, ms;
        if (start == 1)
            y0[0] = hill_at(&h, &e, fd, fm, 0, &y0[1]);
        p.start_at_rest = start == 0;
        /* interleaved, so that both see the same load of a shared machine */
        for (r = 0; r < runs; r++) {
            tg[r] = run_gsl(&e, y, y0, &steps);
            ts[r] = run_sim(&p, scratch); /* the errors come from the dedicated runs below */
        }
        run_gsl(&e, y, y0, &steps);
        eg = err_last_second(y, &h, &e, fd, fm);
        run_sim(&p, y);
        es = err_last_second(y, &h, &e, fd, fm);
        mg = bench_median(tg, runs);
        ms = bench_median(ts, runs);
        if (tg[0] < 0.0 || ts[0] < 0.0)
            return 1;
        printf("%-12s %-9s %12.4f %12.4f %14.3e   (%ld rk8pd steps)\n", start ? "steady" : "from rest",
               "rk8pd", mg, tg[0], eg, steps);
        printf("%-12s %-9s %12.4f %12.4f %14.3e\n", start ? "steady" : "from rest", "mmg_sim", ms,
               ts[0], es);
        printf("%-12s ratio (GSL / simulator, medians): %.0f x\n", "", mg / ms);
    }
    free(y);
    free(scratch);
    return 0;
}
