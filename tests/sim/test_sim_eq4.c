/* Eq. (4): the drive integrated from rest, its start-up transient (5), and
 * the sense axis it drives. */
#include <stdio.h>
#include <stdlib.h>

#include "sim/sim_internal.h"
#include "simref.h"
#include "testutil.h"

static mmg_sim_params eq4_params(void)
{
    mmg_sim_params p;
    mmg_sim_params_init(&p);
    p.plant = MMG_SIM_PLANT_EQ4;
    p.heading_rad = 25.0 * DEG;
    p.quadrature_rad_s = 6.0 * WE;
    p.device.pump_phase_rad = -0.4;
    return p;
}

/* γ/γ0 of the drive from rest, sample by sample (mmg_sim_truth::drive),
 * against the exact solution of g'' + 2a_γ g' + Ω² g = −2a_γΩ sin(Ωt + φd),
 * g(0) = g'(0) = 0:
 *   g = cos(Ωt+φd) − e^{−a_γ t}[cos φd cos ω_d t − (Ω sin φd − a_γ cos φd)/ω_d · sin ω_d t]
 * (bound 1e-12: phasor recurrences and the re-anchored e^{−a_γ t}), and
 * against the paper's (5), g ≈ (1 − e^{−a_γ t}) cos Ωt for φd = 0, which
 * drops the a_γ/ω_d sin term (5e-4 at Q_γ = 1000) and the frequency shift
 * Ω − ω_d = a_γ²/2Ω (phase slip a_γ² t/2Ω, times e^{−a_γ t}: at most
 * a_γ/(2eΩ) = 9e-5): bound 1e-3. */
static void drive_startup_transient(void **st)
{
    int c;
    (void)st;
    for (c = 0; c < 2; c++) {
        mmg_sim_params p = eq4_params();
        mmg_sim *s;
        mmg_sim_truth tr;
        double W, ag, wdd, phd, e_exact = 0.0, e_paper = 0.0, env_mid = 0.0;
        size_t n;
        p.drive_q = c == 0 ? 1000.0 : 50.0;
        p.device.drive_phase_rad = c == 0 ? 0.0 : 1.1;
        phd = p.device.drive_phase_rad;
        assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
        W = 2.0 * PI * p.device.drive_freq_hz;
        ag = W / (2.0 * p.drive_q);
        wdd = sqrt(W * W - ag * ag);
        tr.struct_size = sizeof(tr);
        for (n = 0; n < 20000; n++) {
            double y, t = (double)n / p.device.sample_rate_hz, ex, paper;
            long double cyc = fmodl((long double)n * 2000.0L / 100000.0L, 1.0L);
            double ph = 2.0 * PI * (double)cyc;
            assert_int_equal(mmg_sim_generate(s, &y, 1), MMG_OK);
            assert_int_equal(mmg_sim_get_truth(s, &tr), MMG_OK);
            ex = cos(ph + phd) - exp(-ag * t) * (cos(phd) * cos(wdd * t) -
                                               (W * sin(phd) - ag * cos(phd)) / wdd * sin(wdd * t));
            e_exact = fmax(e_exact, fabs(tr.drive - ex));
            if (c == 0) {
                paper = (1.0 - exp(-ag * t)) * cos(ph);
                e_paper = fmax(e_paper, fabs(tr.drive - paper));
                if (n == 11000) /* t = 0.11 s = 1/a_γ·0.69: envelope ≈ 1/2 */
                    env_mid = 1.0 - exp(-ag * t);
            }
        }
        CHECK_LE(e_exact, 1e-12);
        if (c == 0) {
            print_message("drive vs (5): max |γ/γ0 − (1 − e^{-a t}) cos Ωt| = %.2e\n", e_paper);
            CHECK_LE(e_paper, 1e-3);
            CHECK_CLOSE(env_mid, 0.5, 0.01); /* the envelope is half-way at ln2/a_γ */
        }
        mmg_sim_destroy(s);
    }
}

/* The sense axis driven by the integrated drive against RK4 + Richardson of
 * the coupled 4-state system (16/32 sub-steps, error ~1e-13); bound 1e-9,
 * from rest and through an update of the drive Q and the heading during the
 * drive's start-up. */
static void eq4_vs_rk4(void **st)
{
    mmg_sim_params p = eq4_params();
    mmg_sim *s;
    ref4 r;
    ref_integ ri;
    double y0[4] = {0.0, 0.0, 0.0, 0.0}, err = 0.0, amp = 0.0;
    double *y;
    size_t i, N = 8000;
    (void)st;
    p.device.drive_phase_rad = 0.6;
    p.drive_q = 300.0;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    ref7_from(&p, &r.r);
    r.ag = r.r.wd / (2.0 * p.drive_q);
    ref_integ_init(&ri, ref4_rhs_v, &r, 4, 16, p.device.sample_rate_hz, y0);
    y = malloc(N * sizeof(double));
    assert_non_null(y);
    mmg_sim_generate(s, y, N);
    for (i = 0; i < N; i++) {
        double ref = ref_integ_step(&ri, i, 0);
        err = fmax(err, fabs(y[i] - ref));
        amp = fmax(amp, fabs(ref));
    }
    print_message("eq4 from rest vs RK4: %.3e relative\n", err / amp);
    CHECK_LE(err / amp, 1e-9);
    /* drive Q and orientation change during the drive transient */
    p.drive_q = 120.0;
    p.heading_rad = -35.0 * DEG;
    assert_int_equal(mmg_sim_update(s, &p), MMG_OK);
    ref7_from(&p, &r.r);
    r.ag = r.r.wd / (2.0 * p.drive_q);
    mmg_sim_generate(s, y, N);
    err = 0.0;
    for (i = 0; i < N; i++) {
        double ref = ref_integ_step(&ri, N + i, 0);
        err = fmax(err, fabs(y[i] - ref));
        amp = fmax(amp, fabs(ref));
    }
    print_message("eq4 through a drive-Q update vs RK4: %.3e relative\n", err / amp);
    CHECK_LE(err / amp, 1e-9);
    free(y);
    mmg_sim_destroy(s);
}

/* Once the drive and sense transients have decayed, eq. (4) is eq. (7).
 * With sense and drive Q of 300 the slowest transient, the pumped sense
 * axis's slow Floquet mode, decays at a − ε = 20.9 − 3.1 s⁻¹ and the drive's
 * at a_γ = 20.9 s⁻¹: from 2 s on they are below e^{−35} = 6e-16 of their
 * start. Bound 1e-12 relative (rounding of two evaluations of the same Hill
 * solution). Started in the steady state, the two plants produce the same
 * bits (eq. (4) has no drive transient then, and shares eq. (7)'s path). */
static void eq4_reduces_to_eq7(void **st)
{
    mmg_sim_params p = eq4_params(), q;
    mmg_sim *s4, *s7;
    size_t chunk = 100000, k, i; /* 1 s */
    double *a = malloc(chunk * sizeof(double)), *b = malloc(chunk * sizeof(double));
    double err = 0.0, amp = 0.0;
    (void)st;
    assert_non_null(a);
    assert_non_null(b);
    p.device.sense_q = 300.0;
    p.drive_q = 300.0;
    q = p;
    q.plant = MMG_SIM_PLANT_EQ7;
    assert_int_equal(mmg_sim_create(&p, &s4), MMG_OK);
    assert_int_equal(mmg_sim_create(&q, &s7), MMG_OK);
    for (k = 0; k < 3; k++) { /* compared: the third second */
        mmg_sim_generate(s4, a, chunk);
        mmg_sim_generate(s7, b, chunk);
    }
    for (i = 0; i < chunk; i++) {
        err = fmax(err, fabs(a[i] - b[i]));
        amp = fmax(amp, fabs(b[i]));
    }
    CHECK_LE(err / amp, 1e-12);
    mmg_sim_destroy(s4);
    mmg_sim_destroy(s7);

    p.start_at_rest = q.start_at_rest = 0;
    assert_int_equal(mmg_sim_create(&p, &s4), MMG_OK);
    assert_int_equal(mmg_sim_create(&q, &s7), MMG_OK);
    mmg_sim_generate(s4, a, 5000);
    mmg_sim_generate(s7, b, 5000);
    assert_memory_equal(a, b, 5000 * sizeof(double));
    mmg_sim_destroy(s4);
    mmg_sim_destroy(s7);
    free(a);
    free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(drive_startup_transient),
        cmocka_unit_test(eq4_vs_rk4),
        cmocka_unit_test(eq4_reduces_to_eq7),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
