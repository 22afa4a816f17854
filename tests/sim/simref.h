/* Independent references for the simulator tests: Hill's steady state
 * evaluated with long-double phases, and classical RK4 integrations of the
 * plant equations as written in docs/simulator.md, with Richardson
 * extrapolation between M and 2M sub-steps per sample. None of it uses the
 * simulator's code (phasors, tables, Taylor series, complex Hill). */
#ifndef TESTS_SIM_SIMREF_H
#define TESTS_SIM_SIMREF_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "core/internal.h"
#include "mmg/sim.h"
#include "model/geometry.h"
#include "model/hill.h"

#define REF_PI 3.14159265358979323846

/* eq. (7) with its forcing */
typedef struct ref7 {
    double w0, a, m, wm, php, wd, phd, fs;
    double kappa, Fr, Fq;
} ref7;

static inline double ref_rate_y(const mmg_sim_params *p)
{
    return mmg_earth_rate_y(p->heading_rad, p->beta_rad, p->device.latitude_rad, p->roll_rad,
                            p->pitch_rad) +
           p->base_rate[1] + p->bias_rad_s;
}

static inline void ref7_from(const mmg_sim_params *p, ref7 *r)
{
    mmg_sense s;
    mmg__config_sense(&p->device, &s);
    r->w0 = s.w0;
    r->a = s.a;
    r->m = s.m;
    r->wm = s.wm;
    r->php = s.phi_p;
    r->wd = s.wd;
    r->phd = p->device.drive_phase_rad;
    r->fs = p->device.sample_rate_hz;
    r->kappa = p->device.scale_factor * hypot(s.w0 * s.w0 - s.wd * s.wd, 2.0 * s.a * s.wd);
    r->Fr = r->kappa * ref_rate_y(p);
    r->Fq = r->kappa * p->quadrature_rad_s;
}

/* Hill's periodic steady state of eq. (7) at sample n (lib/model/hill.c, the
 * runtime's reference; phases reduced in long double). */
typedef struct ref_hill {
    ref7 r;
    mmg_hill h;
    long double fd, fm;
} ref_hill;

static inline int ref_hill_init(ref_hill *rh, const mmg_sim_params *p)
{
    mmg_sense s;
    ref7_from(p, &rh->r);
    mmg__config_sense(&p->device, &s);
    rh->fd = (long double)p->device.drive_freq_hz / (long double)p->device.sample_rate_hz;
    rh->fm = (long double)p->device.pump_freq_hz / (long double)p->device.sample_rate_hz;
    return mmg_hill_solve(&s, &rh->h);
}

static inline double ref_hill_alpha(const ref_hill *rh, uint64_t n, double *alpha_dot)
{
    /* F̂ = (F_q − iF_r) e^{iφd}; α = Re Σ F̂ A_k e^{i(Ω + kω_m)t} */
    double fr = rh->r.Fq * cos(rh->r.phd) + rh->r.Fr * sin(rh->r.phd);
    double fi = rh->r.Fq * sin(rh->r.phd) - rh->r.Fr * cos(rh->r.phd);
    double x = 0.0, xd = 0.0;
    int k;
    for (k = -rh->h.K; k <= rh->h.K; k++) {
        long double cyc = fmodl((long double)n * (rh->fd + (long double)k * rh->fm), 1.0L);
        double ph = 2.0 * REF_PI * (double)cyc, w = rh->r.wd + (double)k * rh->r.wm;
        mmg_cplx A = rh->h.A[k + rh->h.K];
        double cr = A.re * fr - A.im * fi, ci = A.re * fi + A.im * fr;
        x += cr * cos(ph) - ci * sin(ph);
        xd += -w * (cr * sin(ph) + ci * cos(ph));
    }
    if (alpha_dot)
        *alpha_dot = xd;
    return x;
}

/* ---- RK4 of eq. (7) (state α, α'), forcing and parameters held in r ---- */
static inline void ref7_rhs(const ref7 *r, double t, const double *y, double *d)
{
    double k = r->w0 * r->w0 * (1.0 + r->m * sin(r->wm * t - r->php));
    d[0] = y[1];
    d[1] = -2.0 * r->a * y[1] - k * y[0] + r->Fr * sin(r->wd * t + r->phd) +
           r->Fq * cos(r->wd * t + r->phd);
}

/* eq. (4): state (α, α', g, g'), drive at resonance with a_γ */
typedef struct ref4 {
    ref7 r;
    double ag;
} ref4;

static inline void ref4_rhs(const ref4 *q, double t, const double *y, double *d)
{
    const ref7 *r = &q->r;
    double k = r->w0 * r->w0 * (1.0 + r->m * sin(r->wm * t - r->php));
    d[0] = y[1];
    d[1] = -2.0 * r->a * y[1] - k * y[0] - r->Fr * y[3] / r->wd + r->Fq * y[2];
    d[2] = y[3];
    d[3] = -2.0 * q->ag * y[3] - r->wd * r->wd * y[2] - 2.0 * q->ag * r->wd * sin(r->wd * t + r->phd);
}

/* eq. (3) exactly as docs/simulator.md writes it; state (a, ȧ, b, ḃ, g, ġ) */
typedef struct ref3 {
    double wa, aa, ma, wb, ab, mb, wm, php, W, phd, ag;
    double A, B, C, kap, kg, G, gam0, Fq, bias;
    double p0[3], pd[3]; /* body rate at t = t0 and its ramp */
    double t0;
} ref3;

static inline void ref3_rhs(const ref3 *e, double t, const double *y, double *d)
{
    double tau = t - e->t0;
    double p = e->p0[0] + e->pd[0] * tau, q = e->p0[1] + e->pd[1] * tau,
           r = e->p0[2] + e->pd[2] * tau;
    double pdt = e->pd[0], qdt = e->pd[1], rdt = e->pd[2];
    double A = e->A, B = e->B, C = e->C, kg = e->kg, G = e->G;
    double s = sin(e->wm * t - e->php);
    double a = y[0], ad = y[1], b = y[2], bd = y[3], g = y[4], gd = y[5];
    d[0] = ad;
    d[1] = -2.0 * e->aa * ad - e->wa * e->wa * (1.0 + e->ma * s) * a - (C - B) / A * (r * r - q * q) * a +
           (A + B - C) / A * r * bd + (rdt - (C - B) / A * p * q) * b -
           (e->kap / e->W) * (q + e->bias) * gd + (e->Fq - kg * (qdt - (C - B) / A * p * r)) * g -
           G * (pdt + (C - B) / A * q * r);
    d[2] = bd;
    d[3] = -2.0 * e->ab * bd - e->wb * e->wb * (1.0 + e->mb * s) * b - (A - C) / B * (p * p - r * r) * b -
           (A + B - C) / B * r * ad - (rdt - (A - C) / B * p * q) * a +
           kg * (B + C - A) / B * p * gd + kg * (pdt - (A - C) / B * r * q) * g -
           G * (qdt + (A - C) / B * r * p);
    d[4] = gd;
    d[5] = -2.0 * e->ag * gd - e->W * e->W * g - (B - A) / C * (q * q - p * p) * g -
           2.0 * e->ag * e->W * sin(e->W * t + e->phd) + (A + C - B) / C * q * ad / kg -
           (C + B - A) / C * p * bd / kg + (qdt - (B - A) / C * p * r) * a / kg -
           (pdt - (B - A) / C * q * r) * b / kg - (rdt + (B - A) / C * p * q) / e->gam0;
}

typedef void (*ref_rhs_fn)(const void *ctx, double t, const double *y, double *d);

static inline void ref_rk4(ref_rhs_fn f, const void *ctx, int dim, double t0, double h, int n,
                           double *y)
{
    double k1[6], k2[6], k3[6], k4[6], z[6];
    int i, j;
    for (i = 0; i < n; i++) {
        double t = t0 + (double)i * h;
        f(ctx, t, y, k1);
        for (j = 0; j < dim; j++)
            z[j] = y[j] + 0.5 * h * k1[j];
        f(ctx, t + 0.5 * h, z, k2);
        for (j = 0; j < dim; j++)
            z[j] = y[j] + 0.5 * h * k2[j];
        f(ctx, t + 0.5 * h, z, k3);
        for (j = 0; j < dim; j++)
            z[j] = y[j] + h * k3[j];
        f(ctx, t + h, z, k4);
        for (j = 0; j < dim; j++)
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
}

/* Two RK4 runs (M and 2M sub-steps per sample) combined by Richardson:
 * error O(h^5) instead of O(h^4). */
typedef struct ref_integ {
    ref_rhs_fn f;
    const void *ctx;
    int dim, M;
    double fs;
    double yc[6], yf[6];
} ref_integ;

static inline void ref_integ_init(ref_integ *ri, ref_rhs_fn f, const void *ctx, int dim, int M,
                                  double fs, const double *y0)
{
    ri->f = f;
    ri->ctx = ctx;
    ri->dim = dim;
    ri->M = M;
    ri->fs = fs;
    memcpy(ri->yc, y0, sizeof(double) * (size_t)dim);
    memcpy(ri->yf, y0, sizeof(double) * (size_t)dim);
}

/* component j at the current sample (Richardson), then advance one sample */
static inline double ref_integ_step(ref_integ *ri, uint64_t n, int j)
{
    double v = (16.0 * ri->yf[j] - ri->yc[j]) / 15.0;
    double t = (double)n / ri->fs;
    ref_rk4(ri->f, ri->ctx, ri->dim, t, 1.0 / (ri->fs * ri->M), ri->M, ri->yc);
    ref_rk4(ri->f, ri->ctx, ri->dim, t, 1.0 / (ri->fs * 2 * ri->M), 2 * ri->M, ri->yf);
    return v;
}

static inline void ref7_rhs_v(const void *c, double t, const double *y, double *d)
{
    ref7_rhs((const ref7 *)c, t, y, d);
}
static inline void ref4_rhs_v(const void *c, double t, const double *y, double *d)
{
    ref4_rhs((const ref4 *)c, t, y, d);
}
static inline void ref3_rhs_v(const void *c, double t, const double *y, double *d)
{
    ref3_rhs((const ref3 *)c, t, y, d);
}

#endif
