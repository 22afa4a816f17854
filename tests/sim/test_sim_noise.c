/* Noise of the simulator: thermomechanical force noise through the exact
 * discretization, and white pickoff noise. */
#include <stdio.h>
#include <stdlib.h>

#include "sim/rng.h"
#include "sim/sim_internal.h"
#include "testutil.h"

/* A quiet device (no forcing at all: heading 0 on a level base gives
 * Φ̇y = 0) with a low Q so that the noise decorrelates in ~16 samples and
 * 1e6 samples measure its variance to ~0.6 %. */
static mmg_sim_params quiet(double q, double m)
{
    mmg_sim_params p;
    mmg_sim_params_init(&p);
    p.device.sense_q = q;
    p.device.pump_depth = m;
    p.heading_rad = 0.0;
    p.start_at_rest = 0;
    p.seed = 11;
    return p;
}

/* normalized autocorrelation of the oscillator's response to white force */
static double rho(double a, double wd, double tau)
{
    return exp(-a * tau) * (cos(wd * tau) + a / wd * sin(wd * tau));
}

/* Σ_{k>=1} ρ(kh)², for the standard error of variance and correlation
 * estimates of a correlated Gaussian sequence (Bartlett). */
static double rho2_sum(double a, double wd, double h)
{
    double s = 0.0;
    int k;
    for (k = 1; k < 100000; k++) {
        double r = rho(a, wd, k * h);
        s += r * r;
        if (exp(-a * k * h) < 1e-12)
            break;
    }
    return s;
}

static double *run(const mmg_sim_params *p, size_t n)
{
    mmg_sim *s;
    double *y = malloc(n * sizeof(double));
    assert_non_null(y);
    assert_int_equal(mmg_sim_create(p, &s), MMG_OK);
    mmg_sim_generate(s, y, n);
    mmg_sim_destroy(s);
    return y;
}

/* Unpumped: α'' + 2aα' + ω0²α = w with E w(t)w(s) = (S²/2)δ(t−s) (S the
 * one-sided density) has the stationary variance S²/(8aω0²) and the
 * autocorrelation ρ(τ) = e^{−aτ}(cos ω_d τ + (a/ω_d) sin ω_d τ). The exact
 * discretization reproduces both at the samples; an Euler-type one would be
 * off by O(ω0h) = 13 %. Tested at 4 standard errors (0.6 % on the variance,
 * 0.004 on ρ, from the Bartlett formula with the exact ρ). The process
 * starts at rest; the first 2000 samples (0.02 s, the covariance's start-up
 * e^{−2a·0.02} = e^{−250}) are skipped. */
static void force_noise_unpumped(void **st)
{
    enum { N = 1000000, SKIP = 2000 };
    mmg_sim_params p = quiet(1.0, 0.0);
    double w0 = 2.0 * PI * p.device.sense_freq_hz, a = w0 / 2.0, wd = sqrt(w0 * w0 - a * a);
    double h = 1.0 / p.device.sample_rate_hz, var_th, S, *y, v = 0.0, r1 = 0.0, r5 = 0.0, sd, sr;
    int n, M = N - SKIP;
    (void)st;
    S = sqrt(8.0 * a * w0 * w0); /* unit variance */
    var_th = S * S / (8.0 * a * w0 * w0);
    p.force_noise_density = S;
    y = run(&p, N);
    for (n = SKIP; n < N; n++) {
        v += y[n] * y[n];
        if (n > SKIP)
            r1 += y[n] * y[n - 1];
        if (n >= SKIP + 5)
            r5 += y[n] * y[n - 5];
    }
    v /= M;
    r1 /= (M - 1) * v;
    r5 /= (M - 5) * v;
    sd = sqrt(2.0 * (1.0 + 2.0 * rho2_sum(a, wd, h)) / M);
    sr = sqrt((1.0 + 2.0 * rho2_sum(a, wd, h)) / M);
    print_message("force noise: var %.5f (theory %.5f, se %.5f), rho(h) %.5f (%.5f), rho(5h) %.5f (%.5f)\n",
                  v, var_th, sd * var_th, r1, rho(a, wd, h), r5, rho(a, wd, 5 * h));
    CHECK_LE(fabs(v / var_th - 1.0), 4.0 * sd);
    CHECK_LE(fabs(r1 - rho(a, wd, h)), 4.0 * sr);
    CHECK_LE(fabs(r5 - rho(a, wd, 5 * h)), 4.0 * sr);
    free(y);
}

/* Pumped (m = 0.6, 60 % of threshold at Q = 2): the stationary covariance is
 * periodic in the pump phase. Reference: the Lyapunov equation
 * P' = AP + PAᵀ + (S²/2)bbᵀ integrated here by RK4 (400 steps per pump
 * period) through 30 decay times, then P11 averaged over 50 pump periods;
 * the sample phases are equidistributed, so the simulated mean of α² has
 * that expectation. Tested at 5 standard errors of the unpumped formula
 * (the pump lengthens the correlation a little). */
static void force_noise_pumped(void **st)
{
    enum { N = 1000000, SKIP = 2000 };
    mmg_sim_params p = quiet(2.0, 0.6);
    double w0 = 2.0 * PI * p.device.sense_freq_hz, a = w0 / 4.0, wm = 2.0 * PI * p.device.pump_freq_hz;
    double m = 0.6, php = p.device.pump_phase_rad, S = 1e6, qc = 0.5 * S * S;
    double P[3] = {0, 0, 0}, Tp = 2.0 * PI / wm, hh = Tp / 400.0, mean = 0.0, v = 0.0, sd, *y;
    long i, nsteps = (long)(30.0 / (2.0 * a) / hh) + 1, navg = 50 * 400;
    int n;
    (void)st;
    for (i = 0; i < nsteps + navg; i++) {
        /* RK4 on (P11, P12, P22) */
        double k[4][3], z[3], t = (double)i * hh;
        int s, j;
        for (s = 0; s < 4; s++) {
            double ts = t + (s == 0 ? 0.0 : (s == 3 ? hh : 0.5 * hh));
            double kk = w0 * w0 * (1.0 + m * sin(wm * ts - php));
            for (j = 0; j < 3; j++)
                z[j] = P[j] + (s == 0 ? 0.0 : (s == 3 ? hh : 0.5 * hh)) * (s == 0 ? 0.0 : k[s - 1][j]);
            k[s][0] = 2.0 * z[1];
            k[s][1] = z[2] - kk * z[0] - 2.0 * a * z[1];
            k[s][2] = -2.0 * kk * z[1] - 4.0 * a * z[2] + qc;
        }
        for (j = 0; j < 3; j++)
            P[j] += hh / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
        if (i >= nsteps)
            mean += P[0];
    }
    mean /= (double)navg;
    p.force_noise_density = S;
    y = run(&p, N);
    for (n = SKIP; n < N; n++)
        v += y[n] * y[n];
    v /= (N - SKIP);
    sd = sqrt(2.0 * (1.0 + 2.0 * rho2_sum(a, sqrt(w0 * w0 - a * a), 1.0 / p.device.sample_rate_hz)) /
              (N - SKIP));
    print_message("pumped force noise: var %.6g, Lyapunov %.6g (unpumped %.6g), se %.2g\n", v, mean,
                  qc / (4.0 * a * w0 * w0), sd * mean);
    CHECK_LE(fabs(v / mean - 1.0), 5.0 * sd);
    /* the pump matters at this depth: the test can tell the tables' phase dependence */
    assert_true(fabs(mean / (qc / (4.0 * a * w0 * w0)) - 1.0) > 10.0 * sd);
    free(y);
}

/* Pickoff noise: with α ≡ 0 the output is σ·z_n, z_n the normal deviates of
 * stream 0 of the seed, bit for bit; with the force noise on, the pickoff
 * realization is the same (separate streams): difference within rounding
 * of the sum, 4 ulp. */
static void pickoff_noise(void **st)
{
    enum { N = 20000 };
    mmg_sim_params p = quiet(1000.0, 0.001);
    mmg_sim_rng g;
    double *y, *yf, *f, sigma = 0.37, s2 = 0.0;
    int n;
    (void)st;
    p.noise_sigma = sigma;
    y = run(&p, N);
    mmg_sim_rng_seed(&g, p.seed, 0);
    for (n = 0; n < N; n++) {
        assert_true(y[n] == sigma * mmg_sim_rng_normal(&g));
        s2 += y[n] * y[n];
    }
    CHECK_CLOSE(s2 / N / (sigma * sigma), 1.0, 4.0 * sqrt(2.0 / N));
    p.force_noise_density = 2e5;
    yf = run(&p, N);
    p.noise_sigma = 0.0;
    f = run(&p, N);
    for (n = 0; n < N; n++)
        CHECK_LE(fabs((yf[n] - f[n]) - y[n]), 4.0 * 0x1p-52 * (fabs(yf[n]) + fabs(f[n])));
    free(y);
    free(yf);
    free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(force_noise_unpumped),
        cmocka_unit_test(force_noise_pumped),
        cmocka_unit_test(pickoff_noise),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
