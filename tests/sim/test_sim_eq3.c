/* Eq. (3), the full linearized 3-DOF model: its reduction to eq. (4), an
 * energy invariant of its gyroscopic structure, and an RK4 integration of
 * the equations as docs/simulator.md states them. */
#include <stdio.h>
#include <stdlib.h>

#include "sim/sim_internal.h"
#include "simref.h"
#include "testutil.h"

static mmg_sim_params eq3_params(void)
{
    mmg_sim_params p;
    mmg_sim_params_init(&p);
    p.plant = MMG_SIM_PLANT_EQ3;
    p.heading_rad = 30.0 * DEG;
    p.quadrature_rad_s = 8.0 * WE;
    p.device.drive_phase_rad = 0.25;
    p.device.pump_phase_rad = 0.5;
    return p;
}

static double body_rate(const mmg_sim_params *p, int i)
{
    mmg_sim *s;
    mmg_sim_truth t;
    assert_int_equal(mmg_sim_create(p, &s), MMG_OK);
    t.struct_size = sizeof(t);
    assert_int_equal(mmg_sim_get_truth(s, &t), MMG_OK);
    mmg_sim_destroy(s);
    return t.body_rate[i];
}

/* With the x and z body rates cancelled (p = r = 0) the β axis is not forced
 * and stays exactly 0, and eq. (3) is eq. (4) plus one term eq. (4) lacks:
 * the drive's back-action (A+C−B)/C·q·ȧ/κ_g. (i) Rate carried by the bias
 * (q = 0, no back-action): the Taylor engine must match the exact engine of
 * eq. (4) to its truncation and rounding (1e-19 per step, ~1e-13 after 2e5
 * steps); bound 1e-11. (ii) Earth rate in q: the back-action perturbs the
 * drive by |q|·max|ȧ|/κ_g / (2a_γΩ) = 2e-5·700/1257/1.6e5 = 7e-11 relative,
 * and α with it; bound 1e-9. */
static void reduces_to_eq4(void **st)
{
    int c;
    (void)st;
    for (c = 0; c < 2; c++) {
        mmg_sim_params p = eq3_params(), q;
        mmg_sim *s3, *s4;
        mmg_sim_truth t;
        size_t N = 100000, i;
        double *a = malloc(N * sizeof(double)), *b = malloc(N * sizeof(double));
        double err = 0.0, amp = 0.0, wx = body_rate(&p, 0), wy = body_rate(&p, 1),
               wz = body_rate(&p, 2);
        assert_non_null(a);
        assert_non_null(b);
        p.base_rate[0] = -wx;
        p.base_rate[2] = -wz;
        if (c == 0) {
            p.base_rate[1] = -wy;
            p.bias_rad_s = wy;
        }
        q = p;
        q.plant = MMG_SIM_PLANT_EQ4;
        q.base_rate[0] = q.base_rate[2] = 0.0;
        assert_int_equal(mmg_sim_create(&p, &s3), MMG_OK);
        assert_int_equal(mmg_sim_create(&q, &s4), MMG_OK);
        mmg_sim_generate(s3, a, N);
        mmg_sim_generate(s4, b, N);
        for (i = 0; i < N; i++) {
            err = fmax(err, fabs(a[i] - b[i]));
            amp = fmax(amp, fabs(b[i]));
        }
        t.struct_size = sizeof(t);
        mmg_sim_get_truth(s3, &t);
        assert_true(t.beta_axis == 0.0);
        assert_true(t.body_rate[0] == 0.0 && t.body_rate[2] == 0.0);
        print_message("eq3 vs eq4 (%s): %.3e relative\n", c == 0 ? "no back-action" : "Earth rate",
                      err / amp);
        CHECK_LE(err / amp, c == 0 ? 1e-11 : 1e-9);
        mmg_sim_destroy(s3);
        mmg_sim_destroy(s4);
        free(a);
        free(b);
    }
}

/* Gyroscopic terms do no work: with equal inertias (no centrifugal terms),
 * no pump and constant rates, the energy
 *   E = ½Σ J(θ̇² + ω²θ²) over α, β, γ (physical angles α = a/G_p, β = b/G_p,
 *   γ = γ0 g)
 * changes only by the dampings and the drive torque:
 *   dE/dt = −Σ 2a_i J θ̇_i² + M_γ γ̇.
 * E plus the integral of that loss (trapezoid rule over the samples; its
 * error on the 2Ω ripple of the loss is ~(2Ωh)²/12 of one ripple period's
 * integral, a/Ω·E: 3e-10·E) must stay constant. All Q are 1e7, so the loss
 * is visible (2aT = 2.5e-5 over T = 0.02 s) and the trapezoid error small.
 * A coupling of the wrong sign or scale would change E at a rate ~|Φ̇|·E,
 * i.e. by ~0.1·E here. Bound 2e-9. */
static void gyroscopic_energy(void **st)
{
    mmg_sim_params p = eq3_params();
    mmg_sim *s;
    double e0 = 0.0, emax = 0.0, loss = 0.0, prev = 0.0, y, h, lost_total = 0.0;
    size_t N = 2000, i;
    (void)st;
    p.device.pump_depth = 0.0;
    p.device.sense_q = 1e7;
    p.drive_q = 1e7;
    p.quadrature_rad_s = 0.0;
    p.base_rate[0] = 3.0;
    p.base_rate[1] = -4.0;
    p.base_rate[2] = 5.0;
    p.start_at_rest = 0;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    h = 1.0 / p.device.sample_rate_hz;
    for (i = 0; i <= N; i++) {
        const double *x = s->e3.y;
        double G = s->e3.G, g0 = s->e3.gam0;
        double wa = s->md.sa.w0, wb = s->md.sb.w0, W = s->md.wd, aa = s->md.sa.a,
               ab = s->md.sb.a, ag = s->md.a_g;
        double al = x[0] / G, ald = x[1] / G, be = x[2] / G, bed = x[3] / G;
        double ga = g0 * x[4], gad = g0 * x[5];
        double t = (double)i * h;
        double M = -2.0 * ag * W * sin(W * t + p.device.drive_phase_rad) * g0; /* torque / C */
        double E = 0.5 * (ald * ald + wa * wa * al * al + bed * bed + wb * wb * be * be + gad * gad +
                          W * W * ga * ga);
        double rate = 2.0 * aa * ald * ald + 2.0 * ab * bed * bed + 2.0 * ag * gad * gad - M * gad;
        if (i == 0)
            e0 = E;
        else
            loss += 0.5 * h * (prev + rate);
        prev = rate;
        emax = fmax(emax, fabs(E + loss - e0) / e0);
        lost_total = loss / e0;
        mmg_sim_generate(s, &y, 1);
    }
    print_message("eq3 energy balance with |Φ̇| = 7 rad/s: %.3e relative (dissipated %.2e)\n", emax,
                  lost_total);
    CHECK_LE(emax, 2e-9);
    assert_true(lost_total > 1e-5); /* the balance is not trivially satisfied */
    mmg_sim_destroy(s);
}

/* The Taylor engine against RK4 + Richardson (16/32 sub-steps, error ~1e-13)
 * of the equations exactly as documented, with everything on: unequal
 * inertias, large ramping base rates, both axes pumped, the β axis detuned,
 * quadrature and bias, from rest. Bound 1e-9 relative on a and on b. */
static void eq3_vs_rk4(void **st)
{
    mmg_sim_params p = eq3_params();
    mmg_sim *s;
    ref3 e;
    ref_integ ri;
    double y0[6] = {0, 0, 0, 0, 0, 0}, err_a = 0.0, amp_a = 0.0, err_b = 0.0, amp_b = 0.0;
    size_t N = 5000, i;
    mmg_sim_truth t;
    (void)st;
    p.inertia[0] = 1.0;
    p.inertia[1] = 1.3;
    p.inertia[2] = 1.8;
    p.base_rate[0] = 0.3;
    p.base_rate[1] = -0.2;
    p.base_rate[2] = 0.5;
    p.base_rate_dot[0] = 0.1;
    p.base_rate_dot[1] = 0.05;
    p.base_rate_dot[2] = -0.2;
    p.beta_freq_hz = 2010.0;
    p.beta_q = 800.0;
    p.beta_pump_ratio = 0.7;
    p.bias_rad_s = 1e-4;
    p.drive_q = 200.0;
    p.drive_amplitude_rad = 0.02;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    t.struct_size = sizeof(t);
    mmg_sim_get_truth(s, &t);
    e.wa = 2.0 * PI * p.device.sense_freq_hz;
    e.aa = e.wa / (2.0 * p.device.sense_q);
    e.ma = p.device.pump_depth;
    e.wb = 2.0 * PI * p.beta_freq_hz;
    e.ab = e.wb / (2.0 * p.beta_q);
    e.mb = p.device.pump_depth * p.beta_pump_ratio;
    e.wm = 2.0 * PI * p.device.pump_freq_hz;
    e.php = p.device.pump_phase_rad;
    e.W = 2.0 * PI * p.device.drive_freq_hz;
    e.phd = p.device.drive_phase_rad;
    e.ag = e.W / (2.0 * p.drive_q);
    e.A = p.inertia[0];
    e.B = p.inertia[1];
    e.C = p.inertia[2];
    e.kap = p.device.scale_factor * hypot(e.wa * e.wa - e.W * e.W, 2.0 * e.aa * e.W);
    e.kg = e.kap * e.A / ((e.A + e.C - e.B) * e.W);
    e.gam0 = p.drive_amplitude_rad;
    e.G = e.kg / e.gam0;
    e.Fq = e.kap * p.quadrature_rad_s;
    e.bias = p.bias_rad_s;
    for (i = 0; i < 3; i++) {
        e.p0[i] = t.body_rate[i];
        e.pd[i] = p.base_rate_dot[i];
    }
    e.t0 = 0.0;
    ref_integ_init(&ri, ref3_rhs_v, &e, 6, 16, p.device.sample_rate_hz, y0);
    for (i = 0; i < N; i++) {
        double y, ra, rb;
        double rv[6];
        /* reference a and b at sample i (Richardson), before the step */
        for (int j = 0; j < 6; j++)
            rv[j] = (16.0 * ri.yf[j] - ri.yc[j]) / 15.0;
        ra = rv[0];
        rb = rv[2];
        (void)ref_integ_step(&ri, i, 0);
        mmg_sim_generate(s, &y, 1);
        mmg_sim_get_truth(s, &t);
        err_a = fmax(err_a, fabs(t.alpha - ra));
        amp_a = fmax(amp_a, fabs(ra));
        err_b = fmax(err_b, fabs(t.beta_axis - rb));
        amp_b = fmax(amp_b, fabs(rb));
    }
    print_message("eq3 vs RK4: a %.3e, b %.3e relative (b/a amplitude %.2f)\n", err_a / amp_a,
                  err_b / amp_b, amp_b / amp_a);
    CHECK_LE(err_a / amp_a, 1e-9);
    CHECK_LE(err_b / amp_b, 1e-9);
    mmg_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reduces_to_eq4),
        cmocka_unit_test(gyroscopic_energy),
        cmocka_unit_test(eq3_vs_rk4),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
