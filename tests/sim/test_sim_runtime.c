/* End to end through the public libraries: a simulated stream fed to the
 * runtime gives back the simulated heading. */
#include <stdio.h>
#include <stdlib.h>

#include "mmg/mmg.h"
#include "mmg/sim.h"
#include "testutil.h"

/* Feed n samples of s to h in blocks of 4096 (the runtime is chunking-
 * invariant; blocks keep the buffer small). */
static void pipe_stream(mmg_sim *s, mmg *h, size_t n, int f32)
{
    enum { B = 4096 };
    static double y[B];
    static float f[B];
    size_t done = 0;
    while (done < n) {
        size_t m = n - done < B ? n - done : B;
        if (f32) {
            assert_int_equal(mmg_sim_generate_f32(s, f, m), MMG_OK);
            assert_int_equal(mmg_feed_samples(h, f, m), MMG_OK);
        } else {
            assert_int_equal(mmg_sim_generate(s, y, m), MMG_OK);
            assert_int_equal(mmg_feed_samples_f64(h, y, m), MMG_OK);
        }
        done += m;
    }
}

/* Default profile, true heading 30° (single position: the |ψ| <= 90°
 * branch is reported), pickoff noise σ = 0.003, a little force noise
 * (density 2: σ_α = S/√(8aω0²) = 1.1e-5, in the signal band, against a
 * signal of 2e-3), quadrature 5·ω_E, feedthrough and offset (which the
 * MODEL method rejects), 12 s.
 * The runtime's azimuth must be within 3 of its own σ of the truth, and its
 * σ plausible: the Cramér–Rao bound scales as σ/√T from 0.145° at
 * σ = 0.01, 60 s, so ~0.1° here; accepted 0.02° … 0.5°. The rate must match
 * the truth within 3 of its σ. The f32 path is checked on the same stream. */
static void runtime_recovers_heading(void **st)
{
    int f32;
    (void)st;
    for (f32 = 0; f32 < 2; f32++) {
        mmg_sim_params p;
        mmg_sim *s;
        mmg_sim_truth t;
        mmg_config c;
        mmg *h;
        mmg_azimuth az;
        double err;
        mmg_sim_params_init(&p);
        p.heading_rad = 30.0 * DEG;
        p.noise_sigma = 0.003;
        p.force_noise_density = 2.0;
        p.quadrature_rad_s = 5.0 * WE;
        p.feedthrough_re = 0.02;
        p.feedthrough_im = -0.015;
        p.dc_offset = 0.1;
        p.seed = 2024;
        assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
        mmg_config_init(&c);
        assert_int_equal(mmg_create(&c, &h), MMG_OK);
        pipe_stream(s, h, 1200000, f32);
        az.struct_size = sizeof(az);
        assert_int_equal(mmg_get_azimuth(h, &az), MMG_OK);
        t.struct_size = sizeof(t);
        assert_int_equal(mmg_sim_get_truth(s, &t), MMG_OK);
        err = angle_diff(az.azimuth_rad, p.heading_rad);
        print_message("%s: azimuth %.4f deg (true 30), sigma %.4f deg, rate %.4g (true %.4g) +- %.2g\n",
                      f32 ? "f32" : "f64", az.azimuth_rad / DEG, az.sigma_rad / DEG, az.rate_rad_s,
                      t.rate_rad_s, az.rate_sigma_rad_s);
        assert_int_not_equal(az.state, MMG_STATE_SETTLING);
        CHECK_LE(fabs(err), 3.0 * az.sigma_rad);
        CHECK_LE(0.02 * DEG, az.sigma_rad);
        CHECK_LE(az.sigma_rad, 0.5 * DEG);
        CHECK_LE(fabs(az.rate_rad_s - t.rate_rad_s), 3.0 * az.rate_sigma_rad_s);
        mmg_destroy(h);
        mmg_sim_destroy(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(runtime_recovers_heading),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
