/* The plant reference model against independent methods. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "model/averaged.h"
#include "model/floquet.h"
#include "model/geometry.h"
#include "model/hill.h"
#include "model/plant.h"
#include "synth.h"
#include "testutil.h"

#define IU ((double complex)I)

static mmg_sense sense_of(const mmg_config *c)
{
    mmg_sense p;
    mmg__config_sense(c, &p);
    return p;
}

static mmg_config detuned(void)
{
    mmg_config c;
    mmg_config_init(&c);
    c.sample_rate_hz = 96000.0;
    c.drive_freq_hz = 2100.7;
    c.sense_freq_hz = 2101.5;
    c.sense_q = 5000.0;
    c.pump_freq_hz = 2.0 * 2100.7 + 0.37;
    c.pump_depth = 0.0007;
    c.drive_phase_rad = 0.7;
    c.pump_phase_rad = -1.1;
    return c;
}

/* continued-fraction Hill vs dense Gaussian elimination (tests/support):
 * both are exact up to rounding; 1e-12 relative covers the condition of
 * the near-resonant centre block (|A|/|d| ~ Q). */
static void hill_vs_dense(void **st)
{
    mmg_config cfgs[4];
    int i, k;
    (void)st;
    mmg_config_init(&cfgs[0]);
    cfgs[1] = detuned();
    mmg_config_init(&cfgs[2]);
    cfgs[2].pump_depth = 0.0019; /* 92 % of m_th */
    cfgs[2].pump_phase_rad = 2.5;
    mmg_config_init(&cfgs[3]);
    cfgs[3].sense_q = 100.0;
    cfgs[3].pump_depth = 0.015;
    cfgs[3].pump_freq_hz = 4005.0;
    for (i = 0; i < 4; i++) {
        mmg_sense p = sense_of(&cfgs[i]);
        mmg_hill h;
        double complex ak[2 * SYNTH_K + 1];
        double big = 0;
        assert_int_equal(mmg_hill_solve(&p, &h), 0);
        assert_int_equal(synth_hill(p.w0, p.a, p.m, p.phi_p, p.wd, p.wm, ak), 0);
        for (k = -SYNTH_K; k <= SYNTH_K; k++)
            big = fmax(big, cabs(ak[k + SYNTH_K]));
        for (k = -4; k <= 4; k++) {
            mmg_cplx a = mmg_hill_coef(&h, k);
            CHECK_CLOSE(a.re, creal(ak[k + SYNTH_K]), 1e-12 * big);
            CHECK_CLOSE(a.im, cimag(ak[k + SYNTH_K]), 1e-12 * big);
        }
    }
}

/* Hill vs time-domain integration of eq. (7): start RK4 exactly on Hill's
 * α(0), α'(0) and integrate 0.1 s (about 200 drive periods) at 8000 steps
 * per drive period; if Hill's solution were off by δ, a free transient of
 * size δ would appear. RK4's own error at hω = 7.9e-4 is ~1e-11 here (at
 * 4000 steps it was 1.4e-10: the integrator, not Hill, sets the figure).
 * Required (issue 3): <= 1e-10 relative. */
static void hill_vs_time_domain(void **st)
{
    mmg_config cfgs[2];
    int c;
    (void)st;
    mmg_config_init(&cfgs[0]);
    cfgs[1] = detuned();
    for (c = 0; c < 2; c++) {
        mmg_sense p = sense_of(&cfgs[c]);
        mmg_hill h;
        mmg_cplx F = mmg_c(0.4, -1.3); /* complex forcing amplitude F̂ */
        double T = 2 * PI / p.wd, hstep = T / 8000.0, t = 0, x, v, amp = 0, maxerr = 0;
        long s, steps = (long)(0.1 / hstep);
        int k;
        assert_int_equal(mmg_hill_solve(&p, &h), 0);
#define HILL_AT(tt, X, V)                                                               \
    do {                                                                                \
        double complex sx = 0, sv = 0;                                                  \
        for (k = -h.K; k <= h.K; k++) {                                                 \
            mmg_cplx a = mmg_cmul(F, mmg_hill_coef(&h, k));                             \
            double w = p.wd + k * p.wm;                                                 \
            double complex e = cexp(IU * w * (tt));                                     \
            sx += (a.re + IU * a.im) * e;                                               \
            sv += IU * w * (a.re + IU * a.im) * e;                                      \
        }                                                                               \
        X = creal(sx);                                                                  \
        V = creal(sv);                                                                  \
    } while (0)
        HILL_AT(0.0, x, v);
        for (s = 0; s < steps; s++) {
#define RHS(tt, X, V, DX, DV)                                                           \
    do {                                                                                \
        double f_ = F.re * cos(p.wd * (tt)) - F.im * sin(p.wd * (tt));                  \
        DX = V;                                                                         \
        DV = f_ - 2 * p.a * (V) - p.w0 * p.w0 * (1 + p.m * sin(p.wm * (tt) - p.phi_p)) * (X); \
    } while (0)
            double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
            RHS(t, x, v, k1x, k1v);
            RHS(t + hstep / 2, x + hstep / 2 * k1x, v + hstep / 2 * k1v, k2x, k2v);
            RHS(t + hstep / 2, x + hstep / 2 * k2x, v + hstep / 2 * k2v, k3x, k3v);
            RHS(t + hstep, x + hstep * k3x, v + hstep * k3v, k4x, k4v);
            x += hstep / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
            v += hstep / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            t = (double)(s + 1) * hstep;
            if (s % 97 == 0) {
                double hx, hv;
                HILL_AT(t, hx, hv);
                (void)hv;
                amp = fmax(amp, fabs(hx));
                maxerr = fmax(maxerr, fabs(x - hx));
            }
        }
        printf("# hill vs RK4 (config %d): max |Δα| / max|α| = %.3g\n", c, maxerr / amp);
        CHECK_LE(maxerr / amp, 1e-10);
#undef RHS
#undef HILL_AT
    }
}

/* Relative error of the averaged closed form against Hill. */
static double averaged_error(const mmg_config *cfg, double *beat_err)
{
    mmg_sense p = sense_of(cfg);
    mmg_plant pl;
    mmg_cplx u[4], dc, beat;
    assert_int_equal(mmg_plant_build(&p, cfg->drive_phase_rad, cfg->scale_factor, &pl), 0);
    mmg_plant_unit_response(&pl, u);
    mmg_averaged_response(&p, cfg->drive_phase_rad, 1.0, 0.0, &dc, &beat);
    *beat_err = mmg_cabs(mmg_csub(beat, u[1])) / mmg_cabs(u[1]);
    return mmg_cabs(mmg_csub(dc, u[0])) / mmg_cabs(u[0]);
}

/* The averaged form is an O(1/Q) approximation: ~1e-4 at Q = 1000 (DESIGN:
 * 1e-4 DC, 4e-4 beat), and its error halves when Q doubles (with the pump
 * depth at half threshold and Δ scaled with a, so ε/a and Δ/a stay fixed). */
static void averaged_error_scales_as_one_over_q(void **st)
{
    static const double qs[] = {500, 1000, 2000, 4000};
    double prev = 0, prevb = 0;
    size_t i;
    (void)st;
    for (i = 0; i < 4; i++) {
        mmg_config c;
        mmg_sense p;
        double e, eb;
        mmg_config_init(&c);
        c.sense_q = qs[i];
        c.pump_freq_hz = 4000.0 + 0.5 * 1000.0 / qs[i];
        c.drive_phase_rad = 0.3;
        c.sense_freq_hz = 2000.0 + 0.3 * 1000.0 / qs[i]; /* δ/a fixed too */
        p = sense_of(&c);
        c.pump_depth = 0.5 * mmg_threshold_first_order(&p);
        e = averaged_error(&c, &eb);
        printf("# averaged vs Hill at Q = %4.0f: DC %.3e, beat %.3e\n", qs[i], e, eb);
        CHECK_LE(e, 1e-3 * 1000.0 / qs[i]);
        CHECK_LE(1e-6, e);
        if (i > 0) {
            CHECK_CLOSE(prev / e, 2.0, 0.2);
            CHECK_CLOSE(prevb / eb, 2.0, 0.2);
        }
        prev = e;
        prevb = eb;
    }
}

/* |μ|max crosses 1 within ±2 % of the first-order m_th, at three pump
 * detunings (ω_m/2 − ω0 = 0, +1.5a, −3a). */
static void floquet_crossing_near_threshold(void **st)
{
    static const double det_a[] = {0.0, 1.5, -3.0};
    size_t i;
    (void)st;
    for (i = 0; i < 3; i++) {
        mmg_config c;
        mmg_sense p;
        mmg_floquet f;
        double lo, hi, mth;
        int it;
        mmg_config_init(&c);
        p = sense_of(&c);
        p.wm = 2.0 * (p.w0 + det_a[i] * p.a);
        mth = mmg_threshold_first_order(&p);
        lo = 0.5 * mth;
        hi = 1.5 * mth;
        p.m = lo;
        mmg_floquet_compute(&p, &f);
        assert_true(f.mu_max < 1.0);
        CHECK_LE(f.det_error, 1e-9); /* Liouville: det M = e^{−2aT} */
        p.m = hi;
        mmg_floquet_compute(&p, &f);
        assert_true(f.mu_max > 1.0);
        for (it = 0; it < 50; it++) {
            p.m = 0.5 * (lo + hi);
            mmg_floquet_compute(&p, &f);
            if (f.mu_max < 1.0)
                lo = p.m;
            else
                hi = p.m;
        }
        printf("# detuning %+.1f a: Floquet crossing at m = %.6e, m_th = %.6e (%+.3f %%)\n", det_a[i],
               lo, mth, 100 * (lo / mth - 1));
        CHECK_CLOSE(lo / mth, 1.0, 0.02);
    }
}

/* The Floquet exponents the estimator uses for its transient regressors
 * agree with the averaged envelope's −a ± √(ε² − δ'²) to O(a/Ω), and the
 * RK4 monodromy has converged (halving the step changes |μ| by < 1e-12). */
static void floquet_exponents(void **st)
{
    mmg_config c;
    mmg_sense p;
    mmg_plant pl;
    mmg_floquet f1, f2;
    double eps, dp, kap;
    (void)st;
    mmg_config_init(&c);
    p = sense_of(&c);
    assert_int_equal(mmg_plant_build(&p, 0.0, 100.0, &pl), 0);
    assert_int_equal(pl.ntr, 2);
    eps = p.w0 * p.w0 * p.m / (4 * (p.wm / 2));
    dp = (p.w0 * p.w0 - p.wm * p.wm / 4) / p.wm;
    kap = sqrt(eps * eps - dp * dp);
    CHECK_CLOSE(fmax(pl.lambda[0].re, pl.lambda[1].re), -p.a + kap, 1e-3 * p.a);
    CHECK_CLOSE(fmin(pl.lambda[0].re, pl.lambda[1].re), -p.a - kap, 1e-3 * p.a);
    CHECK_CLOSE(pl.lambda[0].im, 0.5 * (p.wm - 2 * p.wd), 1e-3 * p.a);
    /* RK4 at the library's step (ω0 h <= 0.004, ~786 steps here): halving
     * it moves |μ| by ~3e-12, i.e. an exponent error of 3e-12/T_p = 1e-8 /s */
    mmg_floquet_compute(&p, &f1);
    mmg_floquet_compute_n(&p, 2 * f1.steps, &f2);
    CHECK_CLOSE(f1.mu_max, f2.mu_max, 1e-11);
}

/* Geometry vs the direction-cosine matrix: C_bn = R_x(φ) R_y(θ) R_z(y),
 * body Y component of ω_E·[cos L, 0, −sin L] (NED). */
static void geometry_vs_dcm(void **st)
{
    int i;
    uint64_t r = 99;
    (void)st;
    for (i = 0; i < 10000; i++) {
        double u[5], y, th, ph, L, Rz[3][3], Ry[3][3], Rx[3][3], T[3][3], C[3][3], w[3], by;
        int a, b, k;
        for (k = 0; k < 5; k++) {
            r ^= r << 13, r ^= r >> 7, r ^= r << 17;
            u[k] = (double)(r >> 11) * 0x1p-53;
        }
        y = 2 * PI * u[0];
        th = (u[1] - 0.5) * 0.9 * PI;
        ph = (u[2] - 0.5) * 0.9 * PI;
        L = (u[3] - 0.5) * 0.99 * PI;
        memset(Rz, 0, sizeof(Rz));
        memset(Ry, 0, sizeof(Ry));
        memset(Rx, 0, sizeof(Rx));
        Rz[0][0] = cos(y), Rz[0][1] = sin(y), Rz[1][0] = -sin(y), Rz[1][1] = cos(y), Rz[2][2] = 1;
        Ry[0][0] = cos(th), Ry[0][2] = -sin(th), Ry[2][0] = sin(th), Ry[2][2] = cos(th), Ry[1][1] = 1;
        Rx[1][1] = cos(ph), Rx[1][2] = sin(ph), Rx[2][1] = -sin(ph), Rx[2][2] = cos(ph), Rx[0][0] = 1;
        for (a = 0; a < 3; a++)
            for (b = 0; b < 3; b++) {
                T[a][b] = 0;
                for (k = 0; k < 3; k++)
                    T[a][b] += Ry[a][k] * Rz[k][b];
            }
        for (a = 0; a < 3; a++)
            for (b = 0; b < 3; b++) {
                C[a][b] = 0;
                for (k = 0; k < 3; k++)
                    C[a][b] += Rx[a][k] * T[k][b];
            }
        w[0] = MMG_EARTH_RATE * cos(L);
        w[1] = 0;
        w[2] = -MMG_EARTH_RATE * sin(L);
        by = C[1][0] * w[0] + C[1][1] * w[1] + C[1][2] * w[2];
        CHECK_CLOSE(mmg_earth_rate_y(y - 0.3, 0.3, L, ph, th), by, 1e-19);
        {
            double c, s, v;
            mmg_geometry_coeffs(0.3, L, ph, th, &c, &s, &v);
            CHECK_CLOSE(MMG_EARTH_RATE * cos(L) * (c * cos(y - 0.3) + s * sin(y - 0.3)) + v, by, 1e-19);
        }
    }
    /* level: Φ̇y = −ω_E cos L sin(ψ + β) */
    CHECK_CLOSE(mmg_earth_rate_y(0.4, 0.2, 1.0, 0, 0), -MMG_EARTH_RATE * cos(1.0) * sin(0.6), 1e-20);
}

/* Heading a model would read at a single position, heading 5°, q = 10 ω_E,
 * when its plant parameters differ from the true ones (the beat
 * coefficient is mapped through the wrong gain). NAN: no solution. */
static double misread_heading(const mmg_config *truth, const mmg_config *model, double q, double psi)
{
    mmg_sense pt = sense_of(truth), pm = sense_of(model);
    mmg_plant a, b;
    double wn = MMG_EARTH_RATE * cos(truth->latitude_rad), rate = -wn * sin(psi), x;
    mmg_cplx c1, w;
    mmg_plant_build(&pt, truth->drive_phase_rad, truth->scale_factor, &a);
    mmg_plant_build(&pm, model->drive_phase_rad, model->scale_factor, &b);
    c1 = mmg_cmul(a.g_beat, mmg_c(q, rate));
    w = mmg_cdiv(c1, b.g_beat);
    x = -w.im / wn;
    return fabs(x) <= 1 ? asin(x) : (double)NAN;
}

/* DESIGN's error budget (exact models, default profile, q = 10 ω_E, true
 * heading 5°: a device whose φp is 0.02 rad above nominal read with the
 * nominal model → 26°, m 3 % above → 16°, f0 0.2 Hz above → 58°) and the
 * averaged form's failure (ψ = 2°: ~0.09° at q = 10 ω_E, ~0.9° at 100 ω_E).
 * Recomputed here from the exact plant; 10 % tolerance on the DESIGN's
 * rounded figures (the opposite signs give −16°, −4°, no solution). */
static void error_budget(void **st)
{
    mmg_config t, m;
    double r;
    (void)st;
    mmg_config_init(&t);
    m = t;
    m.pump_phase_rad += 0.02;
    r = misread_heading(&m, &t, 10 * MMG_EARTH_RATE, 5 * DEG);
    printf("# phi_p off 0.02 rad: reads %.1f deg\n", r / DEG);
    CHECK_CLOSE(r / DEG, 26.0, 2.6);
    m = t;
    m.pump_depth *= 1.03;
    r = misread_heading(&m, &t, 10 * MMG_EARTH_RATE, 5 * DEG);
    printf("# m off 3 %%: reads %.1f deg\n", r / DEG);
    CHECK_CLOSE(r / DEG, 16.0, 1.6);
    m = t;
    m.sense_freq_hz += 0.2;
    r = misread_heading(&m, &t, 10 * MMG_EARTH_RATE, 5 * DEG);
    printf("# f0 off 0.2 Hz: reads %.1f deg\n", r / DEG);
    CHECK_CLOSE(r / DEG, 58.0, 5.8);
    {
        /* averaged closed form instead of Hill, ψ = 2° */
        mmg_sense p = sense_of(&t);
        mmg_plant a;
        mmg_cplx dc, beat, gavg;
        double wn = MMG_EARTH_RATE * cos(t.latitude_rad), psi = 2 * DEG, qs[2] = {10, 100}, want[2] = {0.09, 0.9};
        int k;
        mmg_plant_build(&p, 0, t.scale_factor, &a);
        mmg_averaged_response(&p, 0.0, 0.0, 1.0, &dc, &beat); /* F_q = 1 */
        gavg = mmg_cscale(beat, a.forcing_per_rate);
        for (k = 0; k < 2; k++) {
            mmg_cplx c1 = mmg_cmul(a.g_beat, mmg_c(qs[k] * MMG_EARTH_RATE, -wn * sin(psi)));
            mmg_cplx w = mmg_cdiv(c1, gavg);
            double err = asin(-w.im / wn) - psi;
            printf("# averaged model, q = %3.0f w_E: heading error %.3f deg\n", qs[k], err / DEG);
            CHECK_CLOSE(fabs(err / DEG), want[k], 0.5 * want[k]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hill_vs_dense),
        cmocka_unit_test(hill_vs_time_domain),
        cmocka_unit_test(averaged_error_scales_as_one_over_q),
        cmocka_unit_test(floquet_crossing_near_threshold),
        cmocka_unit_test(floquet_exponents),
        cmocka_unit_test(geometry_vs_dcm),
        cmocka_unit_test(error_budget),
    };
    return cmocka_run_group_tests_name("model", tests, NULL, NULL);
}
