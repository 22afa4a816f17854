/* Identification of f0, Q, m, φp and the scale factor from calibration
 * recordings (mmg_cal_fit), on streams of the independent generator of a
 * device that is off nominal, and what the fitted table buys. */
#include <stdlib.h>
#include <string.h>

#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "stream_io.h"
#include "testutil.h"

static int g_argc;
static char **g_argv;
static stream_info g_on, g_off, g_use;
static stream_data d_on, d_off, d_use;
static mmg_cal_segment seg_on[3], seg_off[2];

static int load(const char *name, stream_info *info, stream_data *d)
{
    const char *p = stream_path(g_argc, g_argv, name);
    return p && stream_read(p, info, d) == 0 ? 0 : -1;
}

static void segments(const stream_info *s, mmg_cal_segment *seg)
{
    int k;
    for (k = 0; k < s->nev; k++) {
        seg[k].first = (size_t)s->ev[k].at;
        seg[k].count = (size_t)((k + 1 < s->nev ? s->ev[k + 1].at : s->n) - s->ev[k].at);
        /* the known rate: the rate table's, plus the device's (unknown)
         * bias which the fit must find as the rate offset */
        seg[k].rate_rad_s = s->ev[k].rate;
        seg[k].pump_on = s->ev[k].pump_on;
    }
}

static int setup(void **st)
{
    (void)st;
    if (load("cal_on", &g_on, &d_on) || load("cal_off", &g_off, &d_off) || load("cal_use", &g_use, &d_use))
        return -1;
    segments(&g_on, seg_on);
    segments(&g_off, seg_off);
    return 0;
}

static int teardown(void **st)
{
    (void)st;
    stream_free(&d_on);
    stream_free(&d_off);
    stream_free(&d_use);
    return 0;
}

static void runs(mmg_cal_run r[2])
{
    memset(r, 0, 2 * sizeof(r[0]));
    r[0].struct_size = r[1].struct_size = sizeof(r[0]);
    r[0].samples_f32 = d_on.f32;
    r[0].n = (size_t)g_on.n;
    r[0].segments = seg_on;
    r[0].nsegments = 3;
    r[1].samples_f32 = d_off.f32;
    r[1].n = (size_t)g_off.n;
    r[1].segments = seg_off;
    r[1].nsegments = 2;
}

static void fit(mmg_cal_fit_result *f)
{
    mmg_config nominal;
    mmg_cal_run r[2];
    int rc;
    mmg_config_init(&nominal);
    runs(r);
    f->struct_size = sizeof(*f);
    rc = mmg_cal_fit(&nominal, r, 2, f);
    if (rc != MMG_OK)
        print_error("mmg_cal_fit: %s: %s\n", mmg_strerror(rc), f->message);
    assert_int_equal(rc, MMG_OK);
}

/* Acceptance: φp within 2e-4 rad, m within 1e-3 relative, f0 within 2 mHz,
 * Q within 0.5 %, scale within 1e-3, each error within 3 reported σ. */
static void recovers_parameters(void **st)
{
    mmg_cal_fit_result f;
    const mmg_config *t = &g_on.p.dev;
    double err[5], tol[5], want[5];
    int k;
    (void)st;
    fit(&f);
    want[0] = t->sense_freq_hz, want[1] = t->sense_q, want[2] = t->pump_depth;
    want[3] = t->pump_phase_rad, want[4] = t->scale_factor;
    err[0] = f.f0_hz - want[0];
    err[1] = f.q - want[1];
    err[2] = f.pump_depth - want[2];
    err[3] = f.pump_phase_rad - want[3];
    err[4] = f.scale - want[4];
    tol[0] = 2e-3, tol[1] = 0.005 * want[1], tol[2] = 1e-3 * want[2], tol[3] = 2e-4, tol[4] = 1e-3 * want[4];
    printf("# fit: %d iterations, chi2/dof %.3f (%u dof), rcond %.2e\n", f.iterations, f.chi2 / f.dof, f.dof,
           f.rcond);
    for (k = 0; k < 5; k++) {
        static const char *n[5] = {"f0", "Q", "m", "phi_p", "scale"};
        printf("# %-5s true %.9g fit %.9g err %+.3e sigma %.3e (%.2f sigma) limit %.1e\n", n[k], want[k],
               k == 0 ? f.f0_hz : k == 1 ? f.q : k == 2 ? f.pump_depth : k == 3 ? f.pump_phase_rad : f.scale,
               err[k], f.sigma[k], err[k] / f.sigma[k], tol[k]);
        CHECK_LE(fabs(err[k]), tol[k]);
        CHECK_LE(fabs(err[k]), 3.0 * f.sigma[k]);
    }
    CHECK_CLOSE(f.quadrature_rad_s, g_on.p.quad, 3.0 * f.nuisance_sigma[0]);
    CHECK_CLOSE(f.bias_rad_s, g_on.p.bias, 3.0 * f.nuisance_sigma[1]);
    CHECK_CLOSE(f.feedthrough[0], g_on.p.fb_re, 3.0 * f.nuisance_sigma[2]);
    CHECK_CLOSE(f.feedthrough[1], g_on.p.fb_im, 3.0 * f.nuisance_sigma[3]);
}

static double heading(const mmg_config *cfg, const void *table, size_t len, mmg_azimuth *az)
{
    mmg *h;
    assert_int_equal(mmg_create(cfg, &h), MMG_OK);
    if (table)
        assert_int_equal(mmg_load_calibration(h, table, len), MMG_OK);
    mmg_feed_samples(h, d_use.f32, (size_t)g_use.n);
    az->struct_size = sizeof(*az);
    mmg_get_azimuth(h, az);
    mmg_destroy(h);
    return angle_diff(az->azimuth_rad, g_use.p.heading);
}

/* Acceptance: the device with φp +0.02 rad, m +3 %, f0 +0.2 Hz (and Q 1 %,
 * scale 0.5 % off) read with the nominal model is tens of degrees off at
 * heading 5° (or has no solution); with the fitted table it is within 3σ. */
static void fitted_table_fixes_heading(void **st)
{
    mmg_cal_fit_result f;
    mmg_config nominal;
    mmg_azimuth az;
    mmg_cal_model m;
    double tp[2] = {24.0, 26.0}, fp[2], qp[2], mp[2], pp[2], sp[2], err;
    unsigned char *blob;
    size_t len;
    int k;
    (void)st;
    fit(&f);
    mmg_config_init(&nominal);
    err = heading(&nominal, NULL, 0, &az);
    printf("# nominal model: heading %.2f deg (true %.2f): error %+.2f deg%s\n", az.azimuth_rad / DEG,
           g_use.p.heading / DEG, err / DEG, (az.flags & MMG_FLAG_OUT_OF_RANGE) ? " (no solution)" : "");
    assert_true(fabs(err) > 10.0 * DEG || (az.flags & MMG_FLAG_OUT_OF_RANGE));
    for (k = 0; k < 2; k++) {
        fp[k] = f.f0_hz, qp[k] = f.q, mp[k] = f.pump_depth, pp[k] = f.pump_phase_rad, sp[k] = f.scale;
    }
    assert_int_equal(mmg_cal_model_init(&nominal, &m), MMG_OK);
    m.npoints = 2;
    m.t_pts = tp, m.f0_pts = fp, m.q_pts = qp, m.m_pts = mp, m.phase_pts = pp, m.scale_pts = sp;
    assert_int_equal(mmg_cal_table_build(&nominal, &m, NULL, 0, &len), MMG_OK);
    blob = malloc(len);
    assert_int_equal(mmg_cal_table_build(&nominal, &m, blob, len, &len), MMG_OK);
    err = heading(&nominal, blob, len, &az);
    printf("# fitted table: heading %.3f deg, error %+.3f deg (sigma %.3f deg)\n", az.azimuth_rad / DEG,
           err / DEG, az.sigma_rad / DEG);
    CHECK_LE(fabs(err), 3.0 * az.sigma_rad);
    free(blob);
}

/* Unidentifiable combinations, too-short runs, contradicting runs and bad
 * arguments end in a clear error (a message) and no result. */
static void bad_input(void **st)
{
    mmg_config nominal;
    mmg_cal_run r[2];
    mmg_cal_fit_result f;
    mmg_cal_segment one[1], flipped[2], shortseg[3];
    int rc;
    (void)st;
    mmg_config_init(&nominal);
    runs(r);
    f.struct_size = sizeof(f);
    /* only the pump-on run: scale, Q and m cannot be separated */
    rc = mmg_cal_fit(&nominal, r, 1, &f);
    assert_int_equal(rc, MMG_E_UNIDENTIFIABLE);
    assert_true(strstr(f.message, "pump-off") != NULL);
    assert_true(f.unidentified != 0);
    /* a single rate with the pump on */
    one[0] = seg_on[0];
    r[0].segments = one;
    r[0].nsegments = 1;
    rc = mmg_cal_fit(&nominal, r, 2, &f);
    assert_int_equal(rc, MMG_E_UNIDENTIFIABLE);
    assert_true(strstr(f.message, "two or more") != NULL);
    /* too short after settling */
    runs(r);
    memcpy(shortseg, seg_on, sizeof(shortseg));
    shortseg[1].count = 50000; /* 0.5 s */
    r[0].segments = shortseg;
    rc = mmg_cal_fit(&nominal, r, 2, &f);
    assert_int_equal(rc, MMG_E_RANGE);
    assert_true(strstr(f.message, "segment 1") != NULL);
    /* contradicting runs: the pump-off run's rates given with the wrong sign */
    runs(r);
    memcpy(flipped, seg_off, sizeof(flipped));
    flipped[0].rate_rad_s = -seg_off[0].rate_rad_s;
    flipped[1].rate_rad_s = -seg_off[1].rate_rad_s;
    r[1].segments = flipped;
    rc = mmg_cal_fit(&nominal, r, 2, &f);
    printf("# contradicting runs: %s: %s\n", mmg_strerror(rc), f.message);
    assert_true(rc == MMG_E_INCONSISTENT || rc == MMG_E_NO_CONVERGENCE);
    assert_true(f.message[0] != '\0');
    /* bad arguments */
    runs(r);
    assert_int_equal(mmg_cal_fit(NULL, r, 2, &f), MMG_E_NULL);
    assert_int_equal(mmg_cal_fit(&nominal, NULL, 2, &f), MMG_E_NULL);
    assert_int_equal(mmg_cal_fit(&nominal, r, 0, &f), MMG_E_RANGE);
    f.struct_size = 1;
    assert_int_equal(mmg_cal_fit(&nominal, r, 2, &f), MMG_E_STRUCT_SIZE);
    f.struct_size = sizeof(f);
    r[0].samples_f64 = (const double *)(const void *)d_on.f32; /* both given */
    assert_int_equal(mmg_cal_fit(&nominal, r, 2, &f), MMG_E_NULL);
    runs(r);
    shortseg[0].first = (size_t)g_on.n; /* outside */
    shortseg[0].count = 10;
    r[0].segments = shortseg;
    assert_int_equal(mmg_cal_fit(&nominal, r, 2, &f), MMG_E_RANGE);
    nominal.pump_depth = 0.01;
    runs(r);
    assert_int_equal(mmg_cal_fit(&nominal, r, 2, &f), MMG_E_CONFIG);
}

/* Regression (non-finite calibration samples): the chain treats a NaN as a
 * missing sample, which biased the segment coefficients without a word;
 * mmg_cal_fit now refuses the run and names the sample. */
static void nonfinite_sample_refused(void **st)
{
    mmg_config nominal;
    mmg_cal_run r[2];
    mmg_cal_fit_result f;
    float *copy;
    size_t n = (size_t)g_on.n, bad = n / 3;
    int rc;
    (void)st;
    mmg_config_init(&nominal);
    copy = malloc(n * sizeof(*copy));
    assert_non_null(copy);
    memcpy(copy, d_on.f32, n * sizeof(*copy));
    copy[bad] = (float)NAN;
    runs(r);
    r[0].samples_f32 = copy;
    f.struct_size = sizeof(f);
    rc = mmg_cal_fit(&nominal, r, 2, &f);
    assert_int_equal(rc, MMG_E_RANGE);
    assert_non_null(strstr(f.message, "not finite"));
    printf("# NaN at sample %lu: %s\n", (unsigned long)bad, f.message);
    copy[bad] = (float)INFINITY;
    assert_int_equal(mmg_cal_fit(&nominal, r, 2, &f), MMG_E_RANGE);
    free(copy);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(recovers_parameters),
        cmocka_unit_test(fitted_table_fixes_heading),
        cmocka_unit_test(bad_input),
        cmocka_unit_test(nonfinite_sample_refused),
    };
    g_argc = argc;
    g_argv = argv;
    return cmocka_run_group_tests_name("fit", tests, setup, teardown);
}
