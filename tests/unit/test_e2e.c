/* End-to-end acceptance of the core runtime on synthetic streams from the
 * independent generator (tests/support/synth.c, written at build time by
 * tests/gen_stream.c). CRLBs come from the Fisher information of the same
 * measurement model, computed by the generator. */
#include <stdlib.h>
#include <string.h>

#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "stream_io.h"
#include "testutil.h"

static int g_argc;
static char **g_argv;

typedef struct run_opts {
    int method;          /* MMG_METHOD_* */
    int tell_attitude;   /* pass attitude events to the library */
    size_t chunk;        /* feed chunk (0 = whole segments) */
} run_opts;

static void load(const char *name, stream_info *info, stream_data *d)
{
    const char *path = stream_path(g_argc, g_argv, name);
    if (!path) {
        print_error("stream %s not given on the command line\n", name);
        fail();
    }
    assert_int_equal(stream_read(path, info, d), 0);
}

static void feed(mmg *h, const stream_data *d, uint64_t from, uint64_t to, size_t chunk)
{
    uint64_t i = from;
    while (i < to) {
        size_t k = (size_t)(to - i);
        if (chunk && k > chunk)
            k = chunk;
        if (d->f32)
            assert_int_equal(mmg_feed_samples(h, d->f32 + i, k), MMG_OK);
        else
            assert_int_equal(mmg_feed_samples_f64(h, d->f64 + i, k), MMG_OK);
        i += k;
    }
}

/* Replay a stream with its position/attitude schedule. */
static void run(const stream_info *info, const stream_data *d, const run_opts *o, mmg_azimuth *az)
{
    mmg_config cfg = info->p.dev;
    mmg *h;
    uint64_t at = 0;
    int e;
    cfg.method = o->method;
    assert_int_equal(mmg_create(&cfg, &h), MMG_OK);
    for (e = 0; e < info->nev; e++) {
        feed(h, d, at, info->ev[e].at, o->chunk);
        at = info->ev[e].at;
        if (at > 0 || info->ev[e].beta != 0.0)
            assert_int_equal(mmg_set_position(h, info->ev[e].beta), MMG_OK);
        if (info->ev[e].attitude && o->tell_attitude)
            assert_int_equal(mmg_set_attitude(h, info->ev[e].roll, info->ev[e].pitch), MMG_OK);
    }
    feed(h, d, at, info->n, o->chunk);
    az->struct_size = sizeof(*az);
    assert_int_equal(mmg_get_azimuth(h, az), MMG_OK);
    mmg_destroy(h);
}

static void run_named(const char *name, const run_opts *o, stream_info *info, mmg_azimuth *az)
{
    stream_data d;
    load(name, info, &d);
    run(info, &d, o, az);
    stream_free(&d);
}

static const run_opts MODEL = {MMG_METHOD_MODEL, 1, 0};
static const run_opts CENTER = {MMG_METHOD_CENTER, 1, 0};

static void report(const char *what, const stream_info *info, const mmg_azimuth *az)
{
    printf("# %-12s psi %.4f deg (true %.4f) err %+.4f deg sigma %.4f deg crlb %.4f deg "
           "state %d flags 0x%x\n",
           what, az->azimuth_rad / DEG, info->p.heading / DEG,
           angle_diff(az->azimuth_rad, info->p.heading) / DEG, az->sigma_rad / DEG,
           info->crlb_model / DEG, az->state, az->flags);
}

/* Acceptance: default profile, single position, σ = 0.01, q = 10 ω_E,
 * b_f = 0.02 + 0.01i, heading 30°, 60 s. */
static void default_single_position(void **st)
{
    stream_info info;
    mmg_azimuth az;
    double err;
    (void)st;
    run_named("single60", &MODEL, &info, &az);
    report("single60", &info, &az);
    err = angle_diff(az.azimuth_rad, info.p.heading);
    CHECK_LE(fabs(err), 3.0 * az.sigma_rad);
    CHECK_LE(az.sigma_rad, 1.3 * info.crlb_model);
    assert_true(az.flags & MMG_FLAG_AMBIGUOUS);
    assert_false(az.flags & MMG_FLAG_MODEL_MISMATCH);
    assert_int_equal(az.positions, 1);
    /* feedthrough and quadrature are estimated too (3σ-consistent) */
    CHECK_CLOSE(az.quadrature_rad_s, info.p.quad, 3.0 * az.quadrature_sigma_rad_s);
    CHECK_CLOSE(az.feedthrough_re, info.p.fb_re, 1e-3);
    CHECK_CLOSE(az.feedthrough_im, info.p.fb_im, 1e-3);
}

/* Acceptance: 8 seeds at 0.5°, 20 s each: RMS <= 1.5 CRLB, mean σ in 0.7..1.5 CRLB. */
static void monte_carlo_efficiency(void **st)
{
    double se2 = 0.0, ss = 0.0, crlb = 0.0;
    int k;
    (void)st;
    for (k = 1; k <= 8; k++) {
        char name[16];
        stream_info info;
        mmg_azimuth az;
        double err;
        snprintf(name, sizeof(name), "mc%d", k);
        run_named(name, &MODEL, &info, &az);
        err = angle_diff(az.azimuth_rad, info.p.heading);
        se2 += err * err;
        ss += az.sigma_rad;
        crlb = info.crlb_model;
        printf("# mc%d err %+.4f deg sigma %.4f deg\n", k, err / DEG, az.sigma_rad / DEG);
    }
    printf("# monte carlo: rms %.4f deg, mean sigma %.4f deg, crlb %.4f deg\n", sqrt(se2 / 8) / DEG,
           ss / 8 / DEG, crlb / DEG);
    CHECK_LE(sqrt(se2 / 8.0), 1.5 * crlb);
    CHECK_LE(0.7 * crlb, ss / 8.0);
    CHECK_LE(ss / 8.0, 1.5 * crlb);
}

/* Acceptance: quadrature 100 ω_E, σ = 0.002: error <= 3σ (the averaged
 * closed form would be off by about 0.9°, see test_model). */
static void large_quadrature(void **st)
{
    stream_info info;
    mmg_azimuth az;
    (void)st;
    run_named("largeq", &MODEL, &info, &az);
    report("largeq", &info, &az);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
    CHECK_LE(az.sigma_rad, 1.3 * info.crlb_model);
    /* noise-free: the exact model leaves no bias (1e-6 rad is 5e4 times
     * below the noise σ above; float-free f64 stream) */
    run_named("largeq_clean", &MODEL, &info, &az);
    report("largeq_clean", &info, &az);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 1e-6);
}

/* Acceptance: 0/90/180/270°, 30 s each, from rest, heading 137°, bias 0.5 ω_E. */
static void four_positions_with_bias(void **st)
{
    stream_info info;
    mmg_azimuth az;
    double err;
    (void)st;
    run_named("four", &MODEL, &info, &az);
    report("four", &info, &az);
    err = angle_diff(az.azimuth_rad, info.p.heading);
    assert_false(az.flags & MMG_FLAG_AMBIGUOUS);
    assert_true(az.flags & MMG_FLAG_BIAS_ESTIMATED);
    assert_int_equal(az.positions, 4);
    CHECK_LE(fabs(err), 3.0 * az.sigma_rad);
    CHECK_LE(fabs(err), 1.0 * DEG);
    CHECK_CLOSE(az.bias_rad_s, info.p.bias, 3.0 * az.bias_sigma_rad_s);
}

/* Two positions 90° apart, no bias: atan2, unambiguous. */
static void two_positions(void **st)
{
    stream_info info;
    mmg_azimuth az;
    (void)st;
    run_named("two", &MODEL, &info, &az);
    report("two", &info, &az);
    assert_false(az.flags & MMG_FLAG_AMBIGUOUS);
    assert_false(az.flags & MMG_FLAG_BIAS_ESTIMATED);
    assert_int_equal(az.positions, 2);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
}

/* Two positions cannot remove a mechanical bias: the heading moves exactly
 * as the two-equation fit predicts, ψ̂ = atan2(v − b, u − b) with
 * u = ω_N cos ψ, v = ω_N sin ψ (documented limitation). */
static void two_positions_bias_is_not_removed(void **st)
{
    stream_info info;
    mmg_azimuth az;
    double wn, u, v, pred;
    (void)st;
    run_named("two_bias", &MODEL, &info, &az);
    report("two_bias", &info, &az);
    wn = WE * cos(info.p.dev.latitude_rad);
    u = wn * cos(info.p.heading);
    v = wn * sin(info.p.heading);
    pred = atan2(v - info.p.bias, u - info.p.bias);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, pred)), 3.0 * az.sigma_rad);
    CHECK_LE(5.0 * az.sigma_rad, fabs(angle_diff(az.azimuth_rad, info.p.heading)));
}

/* 0°/180° (maytagging): the half difference cancels the bias; the heading
 * stays two-fold ambiguous. */
static void opposite_positions_cancel_bias(void **st)
{
    stream_info info;
    mmg_azimuth az;
    (void)st;
    run_named("maytag", &MODEL, &info, &az);
    report("maytag", &info, &az);
    assert_true(az.flags & MMG_FLAG_AMBIGUOUS);
    assert_true(az.flags & MMG_FLAG_BIAS_ESTIMATED);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
    CHECK_CLOSE(az.bias_rad_s, info.p.bias, 3.0 * az.bias_sigma_rad_s);
}

/* Feedthrough 5× and 10× the Earth-rate signal: MODEL unbiased; CENTER
 * biased by exactly −Im(b_f/g_dc) in rate (g_dc from mmg_cal_steady). */
static void feedthrough_rejection(void **st)
{
    static const char *names[2] = {"fb5", "fb10"};
    int k;
    (void)st;
    for (k = 0; k < 2; k++) {
        stream_info info;
        mmg_azimuth m, c;
        mmg_cal_response r;
        double gre, gim, den, bre, bim, leak, rate_true;
        run_named(names[k], &MODEL, &info, &m);
        report(names[k], &info, &m);
        CHECK_LE(fabs(angle_diff(m.azimuth_rad, info.p.heading)), 3.0 * m.sigma_rad);
        run_named(names[k], &CENTER, &info, &c);
        report("  (CENTER)", &info, &c);
        CHECK_LE(5.0 * c.sigma_rad, fabs(angle_diff(c.azimuth_rad, info.p.heading)));
        /* predicted CENTER rate: Φ̇y − Im(b_f / g_dc), g_dc = dc_q·forcing_per_rate */
        r.struct_size = sizeof(r);
        assert_int_equal(mmg_cal_steady(&info.p.dev, &r), MMG_OK);
        gre = r.dc_q[0] * r.forcing_per_rate;
        gim = r.dc_q[1] * r.forcing_per_rate;
        den = gre * gre + gim * gim;
        bre = (info.p.fb_re * gre + info.p.fb_im * gim) / den;
        bim = (info.p.fb_im * gre - info.p.fb_re * gim) / den;
        (void)bre;
        leak = -bim;
        rate_true = -WE * cos(info.p.dev.latitude_rad) * sin(info.p.heading);
        CHECK_CLOSE(c.rate_rad_s, rate_true + leak, 3.0 * c.rate_sigma_rad_s);
    }
}

/* Detuned, high-Q profile, non-integer f_s/f_drive (45.7), non-zero drive
 * and pump phases, a DC offset, float input in odd chunks. */
static void detuned_profile(void **st)
{
    stream_info info;
    mmg_azimuth az;
    run_opts o = MODEL;
    (void)st;
    o.chunk = 777;
    run_named("detuned", &o, &info, &az);
    report("detuned", &info, &az);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
    CHECK_LE(az.sigma_rad, 1.3 * info.crlb_model);
    assert_false(az.flags & MMG_FLAG_MODEL_MISMATCH);
}

static void southern_latitude(void **st)
{
    stream_info info;
    mmg_azimuth az;
    (void)st;
    run_named("south", &MODEL, &info, &az);
    report("south", &info, &az);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
    CHECK_LE(az.sigma_rad, 1.3 * info.crlb_model);
}

/* Roll 3°, pitch −2°: compensated when the attitude is given; ignoring it
 * biases the heading through the vertical Earth-rate component. */
static void tilt_compensation(void **st)
{
    stream_info info;
    mmg_azimuth az;
    run_opts o = MODEL;
    (void)st;
    run_named("tilt", &o, &info, &az);
    report("tilt", &info, &az);
    assert_true(az.flags & MMG_FLAG_TILT);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
    o.tell_attitude = 0;
    run_named("tilt", &o, &info, &az);
    report("tilt (level)", &info, &az);
    CHECK_LE(5.0 * az.sigma_rad, fabs(angle_diff(az.azimuth_rad, info.p.heading)));
    /* four positions, each with its own attitude, with a bias */
    run_named("four_tilt", &MODEL, &info, &az);
    report("four_tilt", &info, &az);
    assert_false(az.flags & MMG_FLAG_AMBIGUOUS);
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 3.0 * az.sigma_rad);
}

/* Noise-free default profile at several headings: exact to 1e-7 rad
 * (float-free f64 streams; the remaining error is the 1e-7 filter and
 * transient leftovers, far below any noise). */
static void noise_free_headings(void **st)
{
    static const char *names[] = {"cleanm80", "cleanm30", "clean0", "clean45", "clean85"};
    size_t k;
    (void)st;
    for (k = 0; k < sizeof(names) / sizeof(names[0]); k++) {
        stream_info info;
        mmg_azimuth az;
        run_named(names[k], &MODEL, &info, &az);
        report(names[k], &info, &az);
        CHECK_LE(fabs(angle_diff(az.azimuth_rad, info.p.heading)), 1e-7);
        CHECK_CLOSE(az.rate_rad_s,
                    -WE * cos(info.p.dev.latitude_rad) * sin(info.p.heading), 1e-12);
        assert_int_equal(az.state, MMG_STATE_CONVERGED);
    }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(default_single_position),
        cmocka_unit_test(monte_carlo_efficiency),
        cmocka_unit_test(large_quadrature),
        cmocka_unit_test(four_positions_with_bias),
        cmocka_unit_test(two_positions),
        cmocka_unit_test(two_positions_bias_is_not_removed),
        cmocka_unit_test(opposite_positions_cancel_bias),
        cmocka_unit_test(feedthrough_rejection),
        cmocka_unit_test(detuned_profile),
        cmocka_unit_test(southern_latitude),
        cmocka_unit_test(tilt_compensation),
        cmocka_unit_test(noise_free_headings),
    };
    g_argc = argc;
    g_argv = argv;
    return cmocka_run_group_tests_name("e2e", tests, NULL, NULL);
}
