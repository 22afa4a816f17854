/* Filters and the demodulation chain against independent references:
 * the realized Butterworth against the analog prototype through the
 * bilinear map, the running IIR and mixer/CIC3 against their exact
 * steady-state responses, the noise factor against a brute-force impulse
 * response, and the compensated chain against known DC/beat/mirror terms. */
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "dsp/biquad.h"
#include "dsp/chain.h"
#include "dsp/frontend.h"
#include "dsp/nco.h"
#include "testutil.h"

/* Realized coefficients vs analytic response, magnitude and phase to 1e-9,
 * wherever the response is above 1e-8 (deeper stopband values are set by
 * rounding of tiny numbers, not by the design). Cutoffs down to 1e-3·fs:
 * the coefficient rounding then costs eps/K² ≈ 1e-11. */
static void butterworth_matches_analytic(void **st)
{
    static const double fcs[] = {1e-3, 5e-3, 0.05, 0.2, 0.4};
    int order;
    size_t k;
    (void)st;
    for (order = 2; order <= 8; order += 2)
        for (k = 0; k < sizeof(fcs) / sizeof(fcs[0]); k++) {
            mmg_iir d;
            int i;
            assert_int_equal(mmg_butterworth_lowpass(order, fcs[k], 1.0, &d), 0);
            for (i = -400; i <= 400; i++) {
                double f = 0.499 * (double)i / 400.0;
                mmg_cplx h = mmg_iir_response(&d, f, 1.0);
                mmg_cplx a = mmg_butterworth_analytic(order, fcs[k], 1.0, f);
                double mh = mmg_cabs(h), ma = mmg_cabs(a);
                if (ma < 1e-8)
                    continue;
                CHECK_CLOSE(mh / ma, 1.0, 1e-9);
                CHECK_CLOSE(remainder(atan2(h.im, h.re) - atan2(a.im, a.re), 2 * PI), 0.0, 1e-9);
            }
            /* unit DC gain (evaluating 1 + a1 + a2 ≈ 4K² costs eps/K²: 1e-11
             * at fc = 1e-3 fs), −3 dB at the cutoff, Butterworth */
            CHECK_CLOSE(mmg_cabs(mmg_iir_response(&d, 0.0, 1.0)), 1.0, 1e-10);
            CHECK_CLOSE(mmg_cabs(mmg_iir_response(&d, fcs[k], 1.0)), sqrt(0.5), 1e-9);
        }
    {
        mmg_iir d;
        assert_int_equal(mmg_butterworth_lowpass(3, 0.1, 1.0, &d), -1);
        assert_int_equal(mmg_butterworth_lowpass(10, 0.1, 1.0, &d), -1);
        assert_int_equal(mmg_butterworth_lowpass(4, 0.5, 1.0, &d), -1);
        assert_int_equal(mmg_butterworth_lowpass(4, 0.0, 1.0, &d), -1);
    }
}

/* The running cascade on e^{iωn}: after the transient, output = H·input. */
static void iir_runtime_matches_response(void **st)
{
    static const double fs[] = {0.0, 0.002, -0.004, 0.01, 0.03};
    mmg_iir d;
    size_t k;
    (void)st;
    assert_int_equal(mmg_butterworth_lowpass(4, 0.005, 1.0, &d), 0);
    for (k = 0; k < sizeof(fs) / sizeof(fs[0]); k++) {
        mmg_iir_state s;
        mmg_cplx y = mmg_c(0, 0), want;
        int n, N = 20000; /* slowest pole decays as 0.988^n: 1e-100 by then */
        mmg_iir_reset(&s);
        for (n = 0; n < N; n++)
            y = mmg_iir_step(&d, &s, mmg_cexpi(2 * PI * fs[k] * n));
        want = mmg_cmul(mmg_iir_response(&d, fs[k], 1.0), mmg_cexpi(2 * PI * fs[k] * (N - 1)));
        CHECK_CLOSE(y.re, want.re, 1e-9 * mmg_cabs(want) + 1e-13);
        CHECK_CLOSE(y.im, want.im, 1e-9 * mmg_cabs(want) + 1e-13);
    }
    /* slowest decay rate of the Butterworth design: −ln|p| of the pole pair
     * nearest the unit circle, from the analytic bilinear pole */
    {
        double K = tan(PI * 0.005), th = PI / 8.0;
        /* analog pole s = K(−sin θ + i cos θ) (units of 2fs); z = (1+s)/(1−s) */
        mmg_cplx s = mmg_c(-K * sin(th), K * cos(th));
        mmg_cplx z = mmg_cdiv(mmg_c(1 + s.re, s.im), mmg_c(1 - s.re, -s.im));
        CHECK_CLOSE(mmg_iir_slowest_rate(&d, 1.0), -log(mmg_cabs(z)), 1e-12);
    }
}

static void cic_taps(void **st)
{
    int n;
    (void)st;
    for (n = 1; n <= 40; n++) {
        /* direct convolution of three boxcars */
        double *h = calloc((size_t)(3 * n), sizeof(double)), sum = 0;
        int i, a, b, c;
        for (a = 0; a < n; a++)
            for (b = 0; b < n; b++)
                for (c = 0; c < n; c++)
                    h[a + b + c] += 1.0;
        for (i = -2; i < 3 * n + 2; i++) {
            double want = (i >= 0 && i < 3 * n) ? h[i] : 0.0;
            CHECK_CLOSE(mmg_cic3_tap(n, i), want, 0.0);
            sum += mmg_cic3_tap(n, i);
        }
        CHECK_CLOSE(sum, (double)n * n * n, 0.0);
        free(h);
    }
}

/* Mixer + CIC3 on s_n = Re(c e^{iθn} e^{iωn}): 2 s e^{−iθ} = c e^{iωn} +
 * conj(c) e^{−i(2θn + ωn)}, so y_b = c H(f) e^{iωn_b} + conj(c) e^{−2iφd}
 * H(−2fd − f) e^{−i2π(2fd + f) n_b / fs} exactly, n_b = bN + N − 1. Checked
 * to 1e-12 for an integer and a non-integer f_s/f_drive. */
static void mixer_cic_exact_response(void **st)
{
    static const double prof[][4] = {{100000.0, 2000.0, 50, 0.0}, {96000.0, 2100.7, 37, 0.7}};
    size_t p;
    (void)st;
    for (p = 0; p < 2; p++) {
        double fs = prof[p][0], fd = prof[p][1], phid = prof[p][3];
        int N = (int)prof[p][2], b;
        double f = 0.83; /* Hz, a baseband tone */
        mmg_cplx c = mmg_c(0.3, -0.7);
        mmg_frontend fe;
        mmg_u128 inc;
        double *tab = malloc(mmg_frontend_table_bytes(N));
        mmg_cplx Hs, Hi;
        mmg_nco_increment(fd, fs, &inc);
        mmg_frontend_init(&fe, N, inc, phid, tab);
        Hs = mmg_cic3_response(N, f, fs);
        Hi = mmg_cic3_response(N, -2 * fd - f, fs);
        for (b = 0; b < 3000; b++) {
            double x[64];
            int j, t;
            mmg_cplx y;
            for (j = 0; j < N; j++) {
                long n = (long)b * N + j;
                long double cyc = fmodl((long double)n * ((long double)fd / (long double)fs), 1.0L);
                double th = 2 * PI * (double)cyc + phid, w = 2 * PI * f * (double)n / fs;
                x[j] = c.re * cos(th + w) - c.im * sin(th + w);
            }
            mmg_frontend_run_f64(&fe, x, (size_t)N);
            y = mmg_frontend_block_end(&fe, &t);
            if (b >= 2) {
                long nb = (long)b * N + N - 1;
                long double cyc = fmodl((long double)nb * ((long double)fd / (long double)fs), 1.0L);
                double w = 2 * PI * f * (double)nb / fs;
                mmg_cplx want = mmg_cmul(mmg_cmul(c, Hs), mmg_cexpi(w));
                mmg_cplx img = mmg_cmul(mmg_cmul(mmg_cconj(c), mmg_cexpi(-2 * phid)),
                                        mmg_cmul(Hi, mmg_cexpi(-(4 * PI * (double)cyc + w))));
                want = mmg_cadd(want, img);
                CHECK_CLOSE(y.re, want.re, 1e-12);
                CHECK_CLOSE(y.im, want.im, 1e-12);
            }
        }
        free(tab);
    }
}

/* noise factor κ = G(0)²/(N·Σg²) against the brute-force overall impulse
 * response g_i = Σ_k q_k h[i − kN] (q: IIR impulse response), and the
 * output variance of white noise through the real front end and IIR
 * against 4σ²Σg² (statistical: 20000 outputs of correlation length ~100:
 * standard error about 7 %, tolerance 25 %). */
static void noise_factor(void **st)
{
    mmg_chain ch;
    char msg[200];
    double q[40000], sumsq = 0.0, g0;
    mmg_iir_state s;
    int k, i, N;
    (void)st;
    assert_int_equal(mmg_chain_design(100000.0, 2000.0, 0.5, 0.0, 0, 0, &ch, msg, sizeof(msg)), 0);
    N = ch.n;
    assert_int_equal(N, 50);
    mmg_iir_reset(&s);
    for (k = 0; k < 40000; k++)
        q[k] = mmg_iir_step(&ch.iir, &s, mmg_c(k == 0, 0)).re;
    for (i = 0; i < 40000 * 50; i++) {
        double gi = 0.0;
        int kk;
        for (kk = i / N - 2; kk <= i / N; kk++)
            if (kk >= 0 && kk < 40000)
                gi += q[kk] * mmg_cic3_tap(N, i - kk * N) / ((double)N * N * N);
        sumsq += gi * gi;
    }
    g0 = mmg_iir_response(&ch.iir, 0.0, ch.fdec).re;
    CHECK_CLOSE(ch.noise_kappa, g0 * g0 / ((double)N * sumsq), 1e-9 * ch.noise_kappa);
    {
        /* Monte Carlo through the real chain */
        mmg_frontend fe;
        mmg_u128 inc;
        double *tab = malloc(mmg_frontend_table_bytes(N)), acc = 0.0;
        uint64_t r = 88172645463325252ull;
        int b, used = 0;
        mmg_nco_increment(2000.0, 100000.0, &inc);
        mmg_frontend_init(&fe, N, inc, 0.0, tab);
        mmg_iir_reset(&s);
        for (b = 0; b < 22000; b++) {
            double x[50];
            int j, t;
            mmg_cplx y, z;
            for (j = 0; j < N; j += 2) { /* Box-Muller, σ = 1 */
                double u1, u2;
                r ^= r << 13, r ^= r >> 7, r ^= r << 17;
                u1 = ((double)(r >> 11) + 0.5) * 0x1p-53;
                r ^= r << 13, r ^= r >> 7, r ^= r << 17;
                u2 = ((double)(r >> 11) + 0.5) * 0x1p-53;
                x[j] = sqrt(-2 * log(u1)) * cos(2 * PI * u2);
                x[j + 1] = sqrt(-2 * log(u1)) * sin(2 * PI * u2);
            }
            mmg_frontend_run_f64(&fe, x, (size_t)N);
            y = mmg_frontend_block_end(&fe, &t);
            z = mmg_iir_step(&ch.iir, &s, y);
            if (b >= 2000) {
                acc += mmg_cabs2(z);
                used++;
            }
        }
        CHECK_CLOSE(acc / used / (4.0 * sumsq), 1.0, 0.25);
        free(tab);
    }
}

/* The whole handle on a model signal s = Re((D + B e^{iΔt} + M e^{−iΔt}) e^{iθ})
 * (no plant: arbitrary D, B, M): the compensated regression returns D, B
 * and M to 1e-9 relative (the gain at DC and ±Δ is divided out exactly). */
static void chain_gain_compensation(void **st)
{
    mmg_config cfg;
    mmg *h;
    mmg_seg_est est;
    mmg_cplx D = mmg_c(0.31, -0.12), B = mmg_c(-0.05, 0.08), M = mmg_c(0.004, 0.001);
    double *x;
    size_t n, i;
    int m;
    (void)st;
    for (m = 0; m < 2; m++) {
        mmg_config_init(&cfg);
        if (m == 1) { /* non-integer ratio, phases */
            cfg.sample_rate_hz = 96000.0;
            cfg.drive_freq_hz = 2100.7;
            cfg.sense_freq_hz = 2101.5;
            cfg.sense_q = 5000.0;
            cfg.pump_freq_hz = 2.0 * 2100.7 + 0.37;
            cfg.pump_depth = 0.0007;
            cfg.drive_phase_rad = 0.7;
            cfg.pump_phase_rad = -1.1;
        }
        assert_int_equal(mmg_create(&cfg, &h), MMG_OK);
        n = (size_t)(20.0 * cfg.sample_rate_hz);
        x = malloc(n * sizeof(double));
        for (i = 0; i < n; i++) {
            long double cd = fmodl((long double)i * ((long double)cfg.drive_freq_hz / (long double)cfg.sample_rate_hz), 1.0L);
            long double cb = fmodl((long double)i * ((long double)(cfg.pump_freq_hz - 2 * cfg.drive_freq_hz) /
                                                     (long double)cfg.sample_rate_hz), 1.0L);
            mmg_cplx e = mmg_cexpi(2 * PI * (double)cb);
            mmg_cplx z = mmg_cadd(D, mmg_cadd(mmg_cmul(B, e), mmg_cmul(M, mmg_cconj(e))));
            x[i] = mmg_cmul(z, mmg_cexpi(2 * PI * (double)cd + cfg.drive_phase_rad)).re;
        }
        mmg_feed_samples_f64(h, x, n);
        assert_int_equal(mmg_segment_estimate(&h->lsq, &h->gains, h->chain.noise_kappa, &est), 0);
        CHECK_CLOSE(est.dc.re, D.re, 1e-9 * mmg_cabs(D));
        CHECK_CLOSE(est.dc.im, D.im, 1e-9 * mmg_cabs(D));
        CHECK_CLOSE(est.beat.re, B.re, 1e-9 * mmg_cabs(B));
        CHECK_CLOSE(est.beat.im, B.im, 1e-9 * mmg_cabs(B));
        CHECK_CLOSE(est.mirror.re, M.re, 1e-9 * mmg_cabs(B));
        CHECK_CLOSE(est.mirror.im, M.im, 1e-9 * mmg_cabs(B));
        /* a mirror term is what the mismatch flag is for */
        {
            mmg_azimuth az;
            az.struct_size = sizeof(az);
            mmg_get_azimuth(h, &az);
            assert_true(az.flags & MMG_FLAG_MODEL_MISMATCH);
        }
        free(x);
        mmg_destroy(h);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(butterworth_matches_analytic),
        cmocka_unit_test(iir_runtime_matches_response),
        cmocka_unit_test(cic_taps),
        cmocka_unit_test(mixer_cic_exact_response),
        cmocka_unit_test(noise_factor),
        cmocka_unit_test(chain_gain_compensation),
    };
    return cmocka_run_group_tests_name("filters", tests, NULL, NULL);
}
