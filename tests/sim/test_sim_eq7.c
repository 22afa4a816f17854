/* The eq. (7) simulator against Hill's steady state, against the
 * independent test generator (tests/support/synth.c) and against RK4
 * integrations written here (tests/sim/simref.h). */
#include <stdio.h>
#include <stdlib.h>

#include "model/floquet.h"
#include "sim/hillc.h"
#include "sim/proptab.h"
#include "sim/sim_internal.h"
#include "simref.h"
#include "synth.h"
#include "testutil.h"

static mmg_sim_params base_params(void)
{
    mmg_sim_params p;
    mmg_sim_params_init(&p);
    p.heading_rad = 30.0 * DEG;
    p.quadrature_rad_s = 10.0 * WE;
    p.device.drive_phase_rad = 0.3;
    p.device.pump_phase_rad = 0.7;
    return p;
}

/* fs 8 kHz (4 samples per drive period), sense detuned by 300 Hz, Q 30 and
 * the pump at 90 % of its threshold: 10 propagator harmonics, 8 Hill ones. */
static mmg_sim_params hard_params(void)
{
    mmg_sim_params p = base_params();
    mmg_sense s;
    p.device.sample_rate_hz = 8000.0;
    p.device.sense_freq_hz = 2300.0;
    p.device.sense_q = 30.0;
    p.device.pump_freq_hz = 4150.0;
    mmg__config_sense(&p.device, &s);
    p.device.pump_depth = 0.9 * mmg_threshold_first_order(&s);
    return p;
}

static double max_abs(const double *x, size_t n)
{
    double m = 0.0;
    size_t i;
    for (i = 0; i < n; i++)
        m = fmax(m, fabs(x[i]));
    return m;
}

/* Steady state after the transient from rest vs Hill's solution (the issue's
 * acceptance: <= 1e-9 relative). The slowest transient is the pumped axis's
 * slow Floquet mode; in the default profile it decays at 3.56 s⁻¹ (≈ a − ε),
 * so after the 8 s run here it is still e^{−28.5} ≈ 4e-13 of its start, which
 * is what the measured error is. The arithmetic itself (tone recurrences
 * re-seeded every 256 samples) contributes ~2e-14: config 1, whose
 * transient has decayed to e^{−30}. */
static void steady_state_vs_hill(void **st)
{
    mmg_sim_params ps[2];
    int c;
    (void)st;
    ps[0] = base_params();
    ps[1] = base_params(); /* detuned 1 Hz, Q 100, pump at 80 % of its threshold */
    ps[1].device.sense_freq_hz = 2001.0;
    ps[1].device.sense_q = 100.0;
    ps[1].device.pump_freq_hz = 4000.8;
    ps[1].heading_rad = -50.0 * DEG;
    ps[1].bias_rad_s = 3e-5;
    {
        mmg_sense sn;
        mmg__config_sense(&ps[1].device, &sn);
        ps[1].device.pump_depth = 0.8 * mmg_threshold_first_order(&sn);
    }
    for (c = 0; c < 2; c++) {
        mmg_sim *s;
        ref_hill rh;
        mmg_sense sn;
        mmg_floquet fl;
        size_t chunk = 20000, N, done = 0, i;
        double y[20000], err = 0.0, amp = 0.0, rate;
        /* run until the slowest transient (decay rate from the largest
         * Floquet multiplier) is down to e^{−30} = 1e-13, at most 8 s */
        mmg__config_sense(&ps[c].device, &sn);
        assert_int_equal(mmg_floquet_compute(&sn, &fl), 0);
        rate = -log(fl.mu_max) * ps[c].device.pump_freq_hz;
        N = ((size_t)(fmin(30.0 / rate, 8.0) * 1e5) / chunk + 1) * chunk;
        assert_int_equal(mmg_sim_create(&ps[c], &s), MMG_OK);
        assert_int_equal(ref_hill_init(&rh, &ps[c]), 0);
        while (done < N) {
            assert_int_equal(mmg_sim_generate(s, y, chunk), MMG_OK);
            done += chunk;
        }
        /* the last 0.2 s */
        for (i = 0; i < chunk; i++) {
            double ref = ref_hill_alpha(&rh, done - chunk + i, NULL);
            err = fmax(err, fabs(y[i] - ref));
            amp = fmax(amp, fabs(ref));
        }
        print_message("eq7 steady state vs Hill (config %d, %.1f s, slowest decay %.2f/s): %.3e "
                      "relative\n", c, (double)N / 1e5, rate, err / amp);
        CHECK_LE(err / amp, 1e-9);
        mmg_sim_destroy(s);
    }
}

/* start_at_rest = 0: the periodic steady state from the first sample, so
 * only the arithmetic is measured (~2e-14); bound 1e-12. */
static void starts_in_steady_state(void **st)
{
    mmg_sim_params p = base_params();
    mmg_sim *s;
    ref_hill rh;
    double y[3000], err = 0.0, amp = 0.0;
    size_t i;
    (void)st;
    p.start_at_rest = 0;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    assert_int_equal(ref_hill_init(&rh, &p), 0);
    mmg_sim_generate(s, y, 3000);
    for (i = 0; i < 3000; i++) {
        double ref = ref_hill_alpha(&rh, i, NULL);
        err = fmax(err, fabs(y[i] - ref));
        amp = fmax(amp, fabs(ref));
    }
    print_message("eq7 started in the steady state vs Hill: %.3e relative\n", err / amp);
    CHECK_LE(err / amp, 1e-12);
    mmg_sim_destroy(s);
}

/* Against the independent generator of the tests (dense harmonic balance,
 * long-double phases, RK4 at 16 sub-steps for the transient, its own
 * geometry), with every error term of the measurement model. Steady start:
 * both are Hill's solution, 1e-11 relative (the dense solver's condition,
 * |A|/|d| ~ Q). From rest: synth's RK4 transient has a phase error of
 * (ω0h/16)^5/120 per step = 2.5e-13, 2e5 steps in 0.12 s: 5e-8 relative;
 * bound 1e-6. */
static void matches_independent_generator(void **st)
{
    int rest;
    (void)st;
    for (rest = 0; rest < 2; rest++) {
        mmg_sim_params p = base_params();
        synth_params sp;
        synth sy;
        mmg_sim *s;
        enum { N = 12000 };
        static double a[N], b[N];
        double err = 0.0, amp;
        size_t i;
        p.device.drive_phase_rad = 0.0; /* synth has φ_p but its drive phase enters like ours */
        p.heading_rad = 40.0 * DEG;
        p.feedthrough_re = 0.02;
        p.feedthrough_im = -0.01;
        p.dc_offset = 0.05;
        p.bias_rad_s = 1e-5;
        p.start_at_rest = rest;
        synth_default(&sp);
        sp.dev = p.device;
        sp.heading = p.heading_rad;
        sp.quad = p.quadrature_rad_s;
        sp.fb_re = p.feedthrough_re;
        sp.fb_im = p.feedthrough_im;
        sp.dc = p.dc_offset;
        sp.bias = p.bias_rad_s;
        sp.from_rest = rest;
        assert_int_equal(synth_init(&sy, &sp), 0);
        assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
        synth_generate(&sy, a, N);
        mmg_sim_generate(s, b, N);
        for (i = 0; i < N; i++)
            err = fmax(err, fabs(a[i] - b[i]));
        amp = max_abs(a, N);
        print_message("vs tests/support/synth.c (%s): %.3e relative\n", rest ? "from rest" : "steady",
                      err / amp);
        CHECK_LE(err / amp, rest ? 1e-6 : 1e-11);
        mmg_sim_destroy(s);
    }
}

/* Compare the simulator from sample n0 on with the RK4 reference started on
 * the given state; the reference's parameters are those in r. */
static double compare_rk4(mmg_sim *s, ref_integ *ri, uint64_t n0, size_t n, double *amp_out)
{
    double *y = malloc(n * sizeof(double)), err = 0.0, amp = 0.0;
    size_t i;
    assert_non_null(y);
    mmg_sim_generate(s, y, n);
    for (i = 0; i < n; i++) {
        double ref = ref_integ_step(ri, n0 + i, 0);
        err = fmax(err, fabs(y[i] - ref));
        amp = fmax(amp, fabs(ref));
    }
    free(y);
    if (amp_out)
        *amp_out = amp;
    return err;
}

/* The transient from rest against RK4 + Richardson between 16 and 32
 * sub-steps per sample (128 and 256 for the hard case, 4 samples per drive
 * period): global error O((ωh)^5), ~1e-13 and ~1e-12, with the full forcing.
 * Bound 1e-9 relative; measured 2e-12 and 1e-11. */
static void transient_vs_rk4(void **st)
{
    int c;
    (void)st;
    for (c = 0; c < 2; c++) {
        mmg_sim_params p = c == 0 ? base_params() : hard_params();
        mmg_sim *s;
        ref7 r;
        ref_integ ri;
        double y0[2] = {0.0, 0.0}, err, amp;
        assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
        ref7_from(&p, &r);
        ref_integ_init(&ri, ref7_rhs_v, &r, 2, c == 0 ? 16 : 128, p.device.sample_rate_hz, y0);
        err = compare_rk4(s, &ri, 0, c == 0 ? 6000 : 1600, &amp);
        print_message("transient from rest vs RK4 (%s): %.3e relative\n", c ? "hard" : "default",
                      err / amp);
        CHECK_LE(err / amp, 1e-9);
        mmg_sim_destroy(s);
    }
}

/* Orientation change and parameter update mid-stream: the mechanical state
 * is continuous, so the simulator must follow the RK4 solution integrated
 * straight through the change (bound as above). */
static void changes_vs_rk4(void **st)
{
    mmg_sim_params p = base_params(), q;
    mmg_sim *s;
    ref7 r;
    ref_integ ri;
    double y0[2] = {0.0, 0.0}, err, amp, err2, amp2, err3, amp3;
    (void)st;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    ref7_from(&p, &r);
    ref_integ_init(&ri, ref7_rhs_v, &r, 2, 16, p.device.sample_rate_hz, y0);
    err = compare_rk4(s, &ri, 0, 2001, &amp);
    /* turn the table and tilt the base at sample 2001 */
    assert_int_equal(mmg_sim_set_orientation(s, 60.0 * DEG, 0.5, 0.1, -0.05), MMG_OK);
    q = p;
    q.heading_rad = 60.0 * DEG;
    q.beta_rad = 0.5;
    q.roll_rad = 0.1;
    q.pitch_rad = -0.05;
    ref7_from(&q, &r);
    err2 = compare_rk4(s, &ri, 2001, 3000, &amp2);
    /* temperature drift of the sense axis, pump depth, phase and frequency,
     * quadrature and bias (update keeps the orientation given in q) */
    q.device.sense_freq_hz = 2000.4;
    q.device.sense_q = 900.0;
    q.device.pump_depth = 0.0012;
    q.device.pump_phase_rad = 0.9;
    q.device.pump_freq_hz = 4000.7;
    q.quadrature_rad_s = -4.0 * WE;
    q.bias_rad_s = 2e-5;
    assert_int_equal(mmg_sim_update(s, &q), MMG_OK);
    ref7_from(&q, &r);
    err3 = compare_rk4(s, &ri, 5001, 4000, &amp3);
    amp = fmax(amp, fmax(amp2, amp3));
    err = fmax(err, fmax(err2, err3));
    print_message("through orientation change and update vs RK4: %.3e relative\n", err / amp);
    CHECK_LE(err / amp, 1e-9);
    mmg_sim_destroy(s);
}

/* The propagator table between its nodes against direct integration at the
 * same phase: the table's entries are within its stated 2e-15 of the family
 * scale (1 for Φ, the largest L entry for L); bound 5e-15. */
static void table_between_nodes(void **st)
{
    int c, i, e;
    (void)st;
    for (c = 0; c < 2; c++) {
        mmg_sim_params p = c == 0 ? base_params() : hard_params();
        mmg_sense sn;
        mmg_sim_axis ax;
        mmg_sim_tab tab;
        double worst[2] = {0.0, 0.0};
        mmg__config_sense(&p.device, &sn);
        ax.w0 = sn.w0;
        ax.a = sn.a;
        ax.m = sn.m;
        ax.wm = sn.wm;
        ax.phi_p = sn.phi_p;
        ax.h = 1.0 / p.device.sample_rate_hz;
        assert_int_equal(mmg_sim_tab_build(&ax, &tab), 0);
        for (i = 0; i < 40; i++) {
            double theta = 0.37 + 0.1571 * i, ex[MMG_SIM_TAB_E], got[MMG_SIM_TAB_E], lscale;
            mmg_cplx pw[MMG_SIM_TAB_J + 1];
            int j;
            /* P = e^{iω_m t} with θ = ω_m t − φ_p */
            mmg_cplx P = mmg_cexpi(theta + ax.phi_p);
            pw[0] = mmg_c(1.0, 0.0);
            for (j = 1; j <= tab.J; j++)
                pw[j] = mmg_cmul(pw[j - 1], P);
            mmg_sim_tab_node(&ax, theta, ex);
            mmg_sim_tab_eval(&tab, pw, 0, MMG_SIM_TAB_E, got);
            lscale = fmax(fabs(ex[4]), fmax(fabs(ex[5]), fabs(ex[6])));
            for (e = 0; e < 4; e++)
                worst[0] = fmax(worst[0], fabs(got[e] - ex[e]));
            for (e = 4; e < 7; e++)
                worst[1] = fmax(worst[1], fabs(got[e] - ex[e]) / lscale);
        }
        print_message("table (J = %d, N = %d) vs direct: Φ %.2e, L %.2e\n", tab.J, tab.nodes,
                      worst[0], worst[1]);
        CHECK_LE(worst[0], 5e-15);
        CHECK_LE(worst[1], 5e-15);
    }
}

/* The complex-exponent Hill solver (eq. (4) transient): at s = iΩ it is
 * lib/model's solver (same elimination, 1e-13 relative); at s = −a_γ + iω_γd
 * its coefficients satisfy the tridiagonal equations (residual 1e-12 of the
 * largest diagonal term times the largest coefficient). */
static void complex_hill(void **st)
{
    mmg_sim_params p = base_params();
    mmg_sense sn;
    mmg_hill h;
    mmg_sim_hill hc;
    mmg_cplx s;
    double big = 0.0, res = 0.0, dmax = 0.0, g;
    int k;
    (void)st;
    mmg__config_sense(&p.device, &sn);
    assert_int_equal(mmg_hill_solve(&sn, &h), 0);
    assert_int_equal(mmg_sim_hill_solve(&sn, mmg_c(0.0, sn.wd), &hc), 0);
    for (k = -4; k <= 4; k++)
        big = fmax(big, mmg_cabs(mmg_hill_coef(&h, k)));
    for (k = -4; k <= 4; k++) {
        mmg_cplx a = mmg_hill_coef(&h, k), b = hc.B[k + hc.K];
        CHECK_LE(mmg_cabs(mmg_csub(a, b)), 1e-13 * big);
    }
    s = mmg_c(-sn.wd / 2000.0, sqrt(sn.wd * sn.wd - sn.wd * sn.wd / 4e6));
    assert_int_equal(mmg_sim_hill_solve(&sn, s, &hc), 0);
    g = 0.5 * sn.w0 * sn.w0 * sn.m;
    big = 0.0;
    for (k = -hc.K; k <= hc.K; k++)
        big = fmax(big, mmg_cabs(hc.B[k + hc.K]));
    for (k = -hc.K + 1; k <= hc.K - 1; k++) {
        mmg_cplx sig = mmg_c(s.re, s.im + k * sn.wm);
        mmg_cplx d = mmg_cadd(mmg_cmul(sig, sig), mmg_c(sn.w0 * sn.w0 + 2.0 * sn.a * sig.re,
                                                        2.0 * sn.a * sig.im));
        mmg_cplx r = mmg_cmul(d, hc.B[k + hc.K]);
        r = mmg_cadd(r, mmg_cmul(mmg_cmul(mmg_c(0.0, -g), mmg_cexpi(-sn.phi_p)), hc.B[k - 1 + hc.K]));
        r = mmg_cadd(r, mmg_cmul(mmg_cmul(mmg_c(0.0, g), mmg_cexpi(sn.phi_p)), hc.B[k + 1 + hc.K]));
        if (k == 0)
            r = mmg_csub(r, mmg_c(1.0, 0.0));
        res = fmax(res, mmg_cabs(r));
        dmax = fmax(dmax, mmg_cabs(d));
    }
    CHECK_LE(res, 1e-12 * dmax * big);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(steady_state_vs_hill),
        cmocka_unit_test(starts_in_steady_state),
        cmocka_unit_test(matches_independent_generator),
        cmocka_unit_test(transient_vs_rk4),
        cmocka_unit_test(changes_vs_rk4),
        cmocka_unit_test(table_between_nodes),
        cmocka_unit_test(complex_hill),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
