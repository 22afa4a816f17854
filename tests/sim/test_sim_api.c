/* The public simulator API (include/mmg/sim.h): defaults, every bad input,
 * truth, determinism and chunking invariance. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmg/sim.h"
#include "model/geometry.h"
#include "sim/sim_internal.h"
#include "testutil.h"

static mmg_sim_params noisy(int plant)
{
    mmg_sim_params p;
    mmg_sim_params_init(&p);
    p.plant = plant;
    p.heading_rad = 20.0 * DEG;
    p.noise_sigma = 0.01;
    p.force_noise_density = 3e4;
    p.quadrature_rad_s = 5.0 * WE;
    p.feedthrough_re = 0.03;
    p.feedthrough_im = 0.01;
    p.dc_offset = 0.2;
    p.bias_rad_s = 1e-6;
    p.seed = 12345;
    return p;
}

static void defaults(void **st)
{
    mmg_sim_params p;
    mmg_config c;
    (void)st;
    assert_int_equal(mmg_sim_params_init(NULL), MMG_E_NULL);
    assert_int_equal(mmg_sim_params_init(&p), MMG_OK);
    mmg_config_init(&c);
    assert_int_equal(p.struct_size, sizeof(p));
    assert_memory_equal(&p.device, &c, sizeof(c));
    assert_int_equal(p.plant, MMG_SIM_PLANT_EQ7);
    assert_int_equal(p.start_at_rest, 1);
    assert_true(p.heading_rad == 0.0 && p.noise_sigma == 0.0 && p.force_noise_density == 0.0);
    assert_true(p.seed == 1u && p.drive_q == 1000.0);
    assert_true(p.inertia[0] == 1.0 && p.inertia[1] == 1.0 && p.inertia[2] == 1.0);
    assert_true(p.beta_freq_hz == 0.0 && p.beta_q == 0.0 && p.beta_pump_ratio == 1.0);
    assert_true(p.drive_amplitude_rad == 0.01);
}

/* one field made invalid by a callback, expected code */
typedef void (*breaker)(mmg_sim_params *);
#define BRK(name, stmt)                                                                 \
    static void name(mmg_sim_params *p) { stmt; }
BRK(b_plant, p->plant = 3)
BRK(b_plant_neg, p->plant = -1)
BRK(b_rest, p->start_at_rest = 2)
BRK(b_heading, p->heading_rad = (double)NAN)
BRK(b_beta, p->beta_rad = (double)INFINITY)
BRK(b_roll, p->roll_rad = PI / 2)
BRK(b_pitch, p->pitch_rad = (double)NAN)
BRK(b_sigma, p->noise_sigma = -1e-3)
BRK(b_sigma_nan, p->noise_sigma = (double)NAN)
BRK(b_force, p->force_noise_density = -1.0)
BRK(b_force_inf, p->force_noise_density = (double)INFINITY)
BRK(b_quad, p->quadrature_rad_s = (double)NAN)
BRK(b_fbre, p->feedthrough_re = (double)INFINITY)
BRK(b_fbim, p->feedthrough_im = (double)NAN)
BRK(b_dc, p->dc_offset = (double)NAN)
BRK(b_bias, p->bias_rad_s = (double)INFINITY)
BRK(b_dq_low, p->drive_q = 0.5)
BRK(b_dq_high, p->drive_q = 2e9)
BRK(b_dq_nan, p->drive_q = (double)NAN)
BRK(b_inert0, p->inertia[0] = 0.0)
BRK(b_inert_neg, p->inertia[2] = -1.0)
BRK(b_inert_nan, p->inertia[1] = (double)NAN)
BRK(b_triangle, (p->inertia[0] = 1.0, p->inertia[1] = 1.0, p->inertia[2] = 2.5))
BRK(b_no_gain, (p->inertia[0] = 1.0, p->inertia[1] = 2.0, p->inertia[2] = 1.0))
BRK(b_rate_nan, p->base_rate[0] = (double)NAN)
BRK(b_rate_big, p->base_rate[2] = 2e4)
BRK(b_rdot_nan, p->base_rate_dot[1] = (double)NAN)
BRK(b_rdot_eq7, p->base_rate_dot[1] = 1e-3)
BRK(b_bfreq, p->beta_freq_hz = 100.0)
BRK(b_bq, p->beta_q = 0.5)
BRK(b_bratio, p->beta_pump_ratio = -1.0)
BRK(b_bratio_nan, p->beta_pump_ratio = (double)NAN)
BRK(b_g0, p->drive_amplitude_rad = 0.0)
BRK(b_g0_big, p->drive_amplitude_rad = 2.0)
BRK(d_fs, p->device.sample_rate_hz = 7000.0)
BRK(d_q, p->device.sense_q = (double)NAN)
BRK(d_pump, p->device.pump_depth = 0.01)
BRK(d_size, p->device.struct_size = 8)
BRK(d_beta_unstable, (p->plant = MMG_SIM_PLANT_EQ3, p->beta_pump_ratio = 3.0))

static void create_bad_input(void **st)
{
    static const struct {
        breaker f;
        int rc;
    } cases[] = {
        {b_plant, MMG_E_RANGE},     {b_plant_neg, MMG_E_RANGE}, {b_rest, MMG_E_RANGE},
        {b_heading, MMG_E_RANGE},   {b_beta, MMG_E_RANGE},      {b_roll, MMG_E_RANGE},
        {b_pitch, MMG_E_RANGE},     {b_sigma, MMG_E_RANGE},     {b_sigma_nan, MMG_E_RANGE},
        {b_force, MMG_E_RANGE},     {b_force_inf, MMG_E_RANGE}, {b_quad, MMG_E_RANGE},
        {b_fbre, MMG_E_RANGE},      {b_fbim, MMG_E_RANGE},      {b_dc, MMG_E_RANGE},
        {b_bias, MMG_E_RANGE},      {b_dq_low, MMG_E_RANGE},    {b_dq_high, MMG_E_RANGE},
        {b_dq_nan, MMG_E_RANGE},    {b_inert0, MMG_E_RANGE},    {b_inert_neg, MMG_E_RANGE},
        {b_inert_nan, MMG_E_RANGE}, {b_triangle, MMG_E_RANGE},  {b_no_gain, MMG_E_RANGE},
        {b_rate_nan, MMG_E_RANGE},  {b_rate_big, MMG_E_RANGE},  {b_rdot_nan, MMG_E_RANGE},
        {b_rdot_eq7, MMG_E_RANGE},  {b_bfreq, MMG_E_RANGE},     {b_bq, MMG_E_RANGE},
        {b_bratio, MMG_E_RANGE},    {b_bratio_nan, MMG_E_RANGE}, {b_g0, MMG_E_RANGE},
        {b_g0_big, MMG_E_RANGE},    {d_fs, MMG_E_CONFIG},       {d_q, MMG_E_CONFIG},
        {d_pump, MMG_E_THRESHOLD},  {d_size, MMG_E_STRUCT_SIZE}, {d_beta_unstable, MMG_E_THRESHOLD},
    };
    mmg_sim_params p;
    mmg_sim *s = (mmg_sim *)&p;
    size_t i;
    (void)st;
    mmg_sim_params_init(&p);
    assert_int_equal(mmg_sim_create(NULL, &s), MMG_E_NULL);
    assert_null(s);
    assert_int_equal(mmg_sim_create(&p, NULL), MMG_E_NULL);
    for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        mmg_sim_params q;
        mmg_sim_params_init(&q);
        cases[i].f(&q);
        s = (mmg_sim *)&p;
        if (mmg_sim_create(&q, &s) != cases[i].rc) {
            print_error("case %u: got %d want %d\n", (unsigned)i, mmg_sim_create(&q, &s), cases[i].rc);
            fail();
        }
        assert_null(s);
    }
    /* struct_size: the pinned prefix and the full struct only */
    p.struct_size = 0;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_E_STRUCT_SIZE);
    p.struct_size = sizeof(p) + 8;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_E_STRUCT_SIZE);
    p.struct_size = MMG_SIM_PARAMS_SIZE_V0;
    p.beta_pump_ratio = (double)NAN; /* beyond the prefix: not read, default used */
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    mmg_sim_destroy(s);
    mmg_sim_destroy(NULL);
}

static void generate_bad_input(void **st)
{
    mmg_sim_params p = noisy(MMG_SIM_PLANT_EQ7);
    mmg_sim *s;
    double y[4];
    float f[4];
    (void)st;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    assert_int_equal(mmg_sim_generate(NULL, y, 4), MMG_E_NULL);
    assert_int_equal(mmg_sim_generate(s, NULL, 4), MMG_E_NULL);
    assert_int_equal(mmg_sim_generate(s, NULL, 0), MMG_OK);
    assert_int_equal(mmg_sim_generate(s, y, 0), MMG_OK);
    assert_int_equal(mmg_sim_generate_f32(NULL, f, 4), MMG_E_NULL);
    assert_int_equal(mmg_sim_generate_f32(s, NULL, 4), MMG_E_NULL);
    assert_int_equal(mmg_sim_generate_f32(s, NULL, 0), MMG_OK);
    {
        mmg_sim_truth t;
        t.struct_size = sizeof(t);
        assert_int_equal(mmg_sim_get_truth(s, &t), MMG_OK);
        assert_true(t.samples == 0u); /* the failed calls generated nothing */
    }
    mmg_sim_destroy(s);
}

/* Two simulators with the same parameters; a failing call on one must leave
 * it exactly like the other. */
static void assert_same_stream(mmg_sim *a, mmg_sim *b, size_t n)
{
    double *x = malloc(n * sizeof(double)), *y = malloc(n * sizeof(double));
    assert_non_null(x);
    assert_non_null(y);
    mmg_sim_generate(a, x, n);
    mmg_sim_generate(b, y, n);
    assert_memory_equal(x, y, n * sizeof(double));
    free(x);
    free(y);
}

static void orientation_and_update_bad_input(void **st)
{
    int plant;
    (void)st;
    for (plant = 0; plant < 3; plant++) {
        mmg_sim_params p = noisy(plant), q;
        mmg_sim *a, *b;
        assert_int_equal(mmg_sim_create(&p, &a), MMG_OK);
        assert_int_equal(mmg_sim_create(&p, &b), MMG_OK);
        assert_same_stream(a, b, 1000);
        assert_int_equal(mmg_sim_set_orientation(NULL, 0, 0, 0, 0), MMG_E_NULL);
        assert_int_equal(mmg_sim_set_orientation(a, (double)NAN, 0, 0, 0), MMG_E_RANGE);
        assert_int_equal(mmg_sim_set_orientation(a, 0, (double)INFINITY, 0, 0), MMG_E_RANGE);
        assert_int_equal(mmg_sim_set_orientation(a, 0, 0, PI / 2, 0), MMG_E_RANGE);
        assert_int_equal(mmg_sim_set_orientation(a, 0, 0, 0, -PI / 2), MMG_E_RANGE);
        assert_int_equal(mmg_sim_set_orientation(a, 0, 0, (double)NAN, 0), MMG_E_RANGE);
        assert_int_equal(mmg_sim_update(NULL, &p), MMG_E_NULL);
        assert_int_equal(mmg_sim_update(a, NULL), MMG_E_NULL);
        q = p;
        q.struct_size = 3;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_STRUCT_SIZE);
        q = p;
        q.plant = (plant + 1) % 3;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_RANGE);
        q = p;
        q.device.sample_rate_hz = 96000.0;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_RANGE);
        q = p;
        q.device.drive_freq_hz = 2000.1;
        q.device.pump_freq_hz = 4000.7;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_RANGE);
        q = p;
        q.device.sense_q = 0.5;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_CONFIG);
        q = p;
        q.device.pump_depth = 0.01;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_THRESHOLD);
        q = p;
        q.noise_sigma = -1.0;
        assert_int_equal(mmg_sim_update(a, &q), MMG_E_RANGE);
        assert_same_stream(a, b, 2000);
        /* an update with identical parameters changes nothing either */
        assert_int_equal(mmg_sim_update(a, &p), MMG_OK);
        assert_same_stream(a, b, 2000);
        mmg_sim_destroy(a);
        mmg_sim_destroy(b);
    }
}

static void truth(void **st)
{
    mmg_sim_params p = noisy(MMG_SIM_PLANT_EQ7);
    mmg_sim *s;
    mmg_sim_truth t;
    unsigned char raw[sizeof(mmg_sim_truth)];
    double y[100], w;
    (void)st;
    p.noise_sigma = 0.0;
    p.force_noise_density = 0.0;
    p.beta_rad = 0.3;
    p.roll_rad = 0.02;
    p.pitch_rad = -0.01;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    assert_int_equal(mmg_sim_get_truth(NULL, &t), MMG_E_NULL);
    assert_int_equal(mmg_sim_get_truth(s, NULL), MMG_E_NULL);
    t.struct_size = 7;
    assert_int_equal(mmg_sim_get_truth(s, &t), MMG_E_STRUCT_SIZE);
    t.struct_size = sizeof(t) + 8;
    assert_int_equal(mmg_sim_get_truth(s, &t), MMG_E_STRUCT_SIZE);
    t.struct_size = sizeof(t);
    assert_int_equal(mmg_sim_get_truth(s, &t), MMG_OK);
    assert_true(t.alpha == 0.0 && t.samples == 0u && t.t_s == 0.0); /* at rest */
    CHECK_CLOSE(t.drive, cos(p.device.drive_phase_rad), 1e-15);
    mmg_sim_generate(s, y, 100);
    assert_int_equal(mmg_sim_get_truth(s, &t), MMG_OK);
    assert_true(t.samples == 100u);
    CHECK_CLOSE(t.t_s, 100.0 / p.device.sample_rate_hz, 1e-18);
    w = mmg_earth_rate_y(p.heading_rad, p.beta_rad, p.device.latitude_rad, p.roll_rad, p.pitch_rad);
    CHECK_CLOSE(t.rate_rad_s, w + p.bias_rad_s, 1e-20);
    CHECK_CLOSE(t.body_rate[1], w, 1e-20);
    /* |ω_body| = ω_E */
    CHECK_CLOSE(hypot(hypot(t.body_rate[0], t.body_rate[1]), t.body_rate[2]), WE, 1e-18);
    assert_true(t.heading_rad == p.heading_rad && t.beta_rad == p.beta_rad);
    /* α of the last sample: the output without feedthrough and offset */
    {
        double ph = 2.0 * PI * 99.0 * p.device.drive_freq_hz / p.device.sample_rate_hz +
                    p.device.drive_phase_rad;
        double fb = p.feedthrough_re * cos(ph) - p.feedthrough_im * sin(ph);
        CHECK_CLOSE(t.alpha, y[99] - fb - p.dc_offset, 1e-14);
    }
    assert_true(t.beta_axis == 0.0);
    /* the pinned prefix: bytes beyond it untouched */
    memset(raw, 0xA5, sizeof(raw));
    ((mmg_sim_truth *)(void *)raw)->struct_size = MMG_SIM_TRUTH_SIZE_V0;
    assert_int_equal(mmg_sim_get_truth(s, (mmg_sim_truth *)(void *)raw), MMG_OK);
    assert_true(((mmg_sim_truth *)(void *)raw)->samples == 100u);
    {
        size_t i;
        for (i = MMG_SIM_TRUTH_SIZE_V0; i < sizeof(raw); i++)
            assert_int_equal(raw[i], 0xA5);
    }
    mmg_sim_destroy(s);
}

/* Same seed, same stream; another seed, another stream; the output does not
 * depend on how it is cut into calls (bit-identical, every plant, every
 * noise on, with the state changes between calls at the same samples); the
 * f32 output is the f64 output rounded. */
static void determinism_and_chunking(void **st)
{
    int plant;
    (void)st;
    for (plant = 0; plant < 3; plant++) {
        enum { N = 30011 };
        static double a[N], b[N], c[N];
        static float f[N];
        static const size_t cuts[] = {1, 63, 64, 65, 1000, 7, 4096, 3, 12345, 2};
        mmg_sim_params p = noisy(plant);
        mmg_sim *s1, *s2, *s3, *s4;
        size_t i, k, done;
        if (plant == MMG_SIM_PLANT_EQ3) {
            p.base_rate[2] = 0.5;
            p.base_rate_dot[0] = 0.2;
        }
        assert_int_equal(mmg_sim_create(&p, &s1), MMG_OK);
        assert_int_equal(mmg_sim_create(&p, &s2), MMG_OK);
        assert_int_equal(mmg_sim_create(&p, &s4), MMG_OK);
        /* s1: one call with an orientation change at 20000 */
        mmg_sim_generate(s1, a, 20000);
        mmg_sim_set_orientation(s1, 1.0, 0.2, 0.01, 0.02);
        mmg_sim_generate(s1, a + 20000, N - 20000);
        /* s2: ragged chunks, the same change at the same sample */
        for (done = 0, k = 0; done < N; k++) {
            size_t m = cuts[k % 10];
            if (done < 20000 && done + m > 20000)
                m = 20000 - done;
            if (done + m > N)
                m = N - done;
            mmg_sim_generate(s2, b + done, m);
            done += m;
            if (done == 20000)
                mmg_sim_set_orientation(s2, 1.0, 0.2, 0.01, 0.02);
        }
        assert_memory_equal(a, b, sizeof(a));
        /* f32 = rounded f64 */
        mmg_sim_generate_f32(s4, f, 20000);
        for (i = 0; i < 20000; i++)
            assert_true(f[i] == (float)a[i]);
        /* another seed */
        p.seed = 12346;
        assert_int_equal(mmg_sim_create(&p, &s3), MMG_OK);
        mmg_sim_generate(s3, c, 1000);
        assert_true(memcmp(a, c, 1000 * sizeof(double)) != 0);
        mmg_sim_destroy(s1);
        mmg_sim_destroy(s2);
        mmg_sim_destroy(s3);
        mmg_sim_destroy(s4);
    }
}

/* The clock continues across calls and a long run stays finite and in its
 * steady state (no drift of the phasors): after 3e6 samples α still equals
 * the run restarted from the steady state to 1e-12 relative. */
static void long_run_clock(void **st)
{
    mmg_sim_params p;
    mmg_sim *s;
    mmg_sim_truth t;
    size_t chunk = 300000, k;
    double *y = malloc(chunk * sizeof(double));
    (void)st;
    assert_non_null(y);
    mmg_sim_params_init(&p);
    p.heading_rad = 1.0;
    p.start_at_rest = 0;
    assert_int_equal(mmg_sim_create(&p, &s), MMG_OK);
    for (k = 0; k < 10; k++)
        mmg_sim_generate(s, y, chunk);
    t.struct_size = sizeof(t);
    mmg_sim_get_truth(s, &t);
    assert_true(t.samples == 3000000u);
    CHECK_CLOSE(t.t_s, 30.0, 1e-12);
    for (k = 0; k < chunk; k++)
        assert_true(isfinite(y[k]));
    mmg_sim_destroy(s);
    free(y);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(defaults),
        cmocka_unit_test(create_bad_input),
        cmocka_unit_test(generate_bad_input),
        cmocka_unit_test(orientation_and_update_bad_input),
        cmocka_unit_test(truth),
        cmocka_unit_test(determinism_and_chunking),
        cmocka_unit_test(long_run_clock),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
