/* Configuration, version, errors and handle creation through the public API. */
#include <stdlib.h>
#include <string.h>

#include "mmg/mmg.h"
#include "testutil.h"

static void defaults_are_the_profile(void **st)
{
    mmg_config c;
    (void)st;
    assert_int_equal(mmg_config_init(&c), MMG_OK);
    assert_int_equal(c.struct_size, sizeof(mmg_config));
    CHECK_CLOSE(c.sample_rate_hz, 100000.0, 0);
    CHECK_CLOSE(c.drive_freq_hz, 2000.0, 0);
    CHECK_CLOSE(c.drive_phase_rad, 0.0, 0);
    CHECK_CLOSE(c.sense_freq_hz, 2000.0, 0);
    CHECK_CLOSE(c.sense_q, 1000.0, 0);
    CHECK_CLOSE(c.pump_freq_hz, 4000.5, 0);
    CHECK_CLOSE(c.pump_depth, 0.001, 0);
    CHECK_CLOSE(c.pump_phase_rad, 0.0, 0);
    CHECK_CLOSE(c.scale_factor, 100.0, 0);
    CHECK_CLOSE(c.latitude_rad, 55.79 * DEG, 1e-15);
    assert_int_equal(c.method, MMG_METHOD_MODEL);
    CHECK_CLOSE(c.target_sigma_rad, 0.1 * DEG, 1e-15);
    assert_int_equal(mmg_config_check(&c, NULL, 0), MMG_OK);
    assert_int_equal(mmg_config_init(NULL), MMG_E_NULL);
    {
        double mth;
        assert_int_equal(mmg_threshold(&c, &mth), MMG_OK);
        /* DESIGN section 6: m_th = 0.00206 */
        CHECK_CLOSE(mth, 0.00206, 0.000005);
        assert_int_equal(mmg_threshold(NULL, &mth), MMG_E_NULL);
        assert_int_equal(mmg_threshold(&c, NULL), MMG_E_NULL);
    }
}

static void version_and_errors(void **st)
{
    static const int codes[] = {MMG_OK, MMG_E_NULL, MMG_E_STRUCT_SIZE, MMG_E_RANGE, MMG_E_CONFIG,
                                MMG_E_THRESHOLD, MMG_E_NOMEM, MMG_E_BUFFER, MMG_E_ALIGN,
                                MMG_E_POSITIONS, MMG_E_NUMERIC, MMG_E_CAL_MAGIC, MMG_E_CAL_VERSION,
                                MMG_E_CAL_TRUNCATED, MMG_E_CAL_CRC, MMG_E_CAL_FIELD,
                                MMG_E_CAL_MISMATCH, MMG_E_NO_CALIBRATION, MMG_E_TEMPERATURE,
                                MMG_E_UNIDENTIFIABLE, MMG_E_NO_CONVERGENCE, MMG_E_INCONSISTENT};
    size_t i, j;
    (void)st;
    assert_int_equal(mmg_version(), MMG_VERSION_NUMBER);
    assert_int_equal(MMG_VERSION_NUMBER, 100);
    for (i = 0; i < sizeof(codes) / sizeof(codes[0]); i++) {
        const char *s = mmg_strerror(codes[i]);
        assert_non_null(s);
        assert_string_not_equal(s, "unknown error");
        for (j = 0; j < i; j++) /* distinct texts for distinct codes */
            assert_string_not_equal(s, mmg_strerror(codes[j]));
    }
    assert_string_equal(mmg_strerror(-999), "unknown error");
    assert_string_equal(mmg_strerror(7), "unknown error");
}

typedef struct bad_case {
    const char *field;   /* must appear in the message */
    int expect;
    void (*apply)(mmg_config *);
} bad_case;

#define CASE(name, body)                                                                \
    static void name(mmg_config *c) { body; }
CASE(fs_small, c->sample_rate_hz = 7999.0)
CASE(fs_nan, c->sample_rate_hz = (double)NAN)
CASE(fs_huge, c->sample_rate_hz = 2e9)
CASE(drive_zero, c->drive_freq_hz = 0.0)
CASE(drive_inf, c->drive_freq_hz = (double)INFINITY)
CASE(dphase_big, c->drive_phase_rad = 1e4)
CASE(sense_far, c->sense_freq_hz = 5000.0)
CASE(q_zero, c->sense_q = 0.0)
CASE(q_neg, c->sense_q = -5.0)
CASE(q_nan, c->sense_q = (double)NAN)
CASE(pump_at_2f, c->pump_freq_hz = 4000.0)
CASE(pump_far, c->pump_freq_hz = 4300.0)
CASE(depth_neg, c->pump_depth = -0.001)
CASE(depth_above, c->pump_depth = 0.0021)
CASE(depth_zero_model, c->pump_depth = 0.0)
CASE(pphase_nan, c->pump_phase_rad = (double)NAN)
CASE(scale_zero, c->scale_factor = 0.0)
CASE(lat_pole, c->latitude_rad = PI / 2)
CASE(method_bad, c->method = 7)
CASE(target_zero, c->target_sigma_rad = 0.0)
CASE(settle_neg, c->position_settle_s = -1.0)
CASE(cutoff_low, c->filter_cutoff_hz = 0.5)
CASE(order_odd, c->filter_order = 3)
CASE(decim_big, c->decimation = 5000)
CASE(decim_coarse, c->decimation = 4096)
CASE(ring_neg, c->output_ring = -1)

/* Every field is range-checked, and the reason names the field, its value
 * and the bound. */
static void bad_fields_are_explained(void **st)
{
    static const bad_case cases[] = {
        {"sample_rate_hz", MMG_E_CONFIG, fs_small}, {"sample_rate_hz", MMG_E_CONFIG, fs_nan},
        {"sample_rate_hz", MMG_E_CONFIG, fs_huge}, {"drive_freq_hz", MMG_E_CONFIG, drive_zero},
        {"drive_freq_hz", MMG_E_CONFIG, drive_inf}, {"drive_phase_rad", MMG_E_CONFIG, dphase_big},
        {"sense_freq_hz", MMG_E_CONFIG, sense_far}, {"sense_q", MMG_E_CONFIG, q_zero},
        {"sense_q", MMG_E_CONFIG, q_neg}, {"sense_q", MMG_E_CONFIG, q_nan},
        {"pump_freq_hz", MMG_E_CONFIG, pump_at_2f}, {"pump_freq_hz", MMG_E_CONFIG, pump_far},
        {"pump_depth", MMG_E_CONFIG, depth_neg}, {"m_th", MMG_E_THRESHOLD, depth_above},
        {"pump_depth", MMG_E_CONFIG, depth_zero_model}, {"pump_phase_rad", MMG_E_CONFIG, pphase_nan},
        {"scale_factor", MMG_E_CONFIG, scale_zero}, {"latitude_rad", MMG_E_CONFIG, lat_pole},
        {"method", MMG_E_CONFIG, method_bad}, {"target_sigma_rad", MMG_E_CONFIG, target_zero},
        {"position_settle_s", MMG_E_CONFIG, settle_neg}, {"filter_cutoff_hz", MMG_E_CONFIG, cutoff_low},
        {"filter_order", MMG_E_CONFIG, order_odd}, {"decimation", MMG_E_CONFIG, decim_big},
        {"decimated rate", MMG_E_CONFIG, decim_coarse}, {"output_ring", MMG_E_CONFIG, ring_neg},
    };
    size_t i;
    (void)st;
    for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        mmg_config c;
        char msg[256];
        mmg *h = (mmg *)&c;
        mmg_config_init(&c);
        cases[i].apply(&c);
        assert_int_equal(mmg_config_check(&c, msg, sizeof(msg)), cases[i].expect);
        if (!strstr(msg, cases[i].field)) {
            print_error("case %zu: message \"%s\" does not name %s\n", i, msg, cases[i].field);
            fail();
        }
        assert_int_equal(mmg_create(&c, &h), cases[i].expect);
        assert_null(h);
        assert_int_equal(mmg_footprint(&c), 0);
    }
}

/* The threshold message names m and m_th with their values. */
static void threshold_message(void **st)
{
    mmg_config c;
    char msg[256];
    (void)st;
    mmg_config_init(&c);
    c.pump_depth = 0.003;
    assert_int_equal(mmg_config_check(&c, msg, sizeof(msg)), MMG_E_THRESHOLD);
    assert_non_null(strstr(msg, "pump_depth = 0.003"));
    assert_non_null(strstr(msg, "m_th = 0.00206"));
    /* truncation is safe and NUL-terminated */
    assert_int_equal(mmg_config_check(&c, msg, 5), MMG_E_THRESHOLD);
    assert_int_equal(strlen(msg), 4);
    assert_int_equal(mmg_config_check(&c, msg, 0), MMG_E_THRESHOLD);
    assert_int_equal(mmg_config_check(NULL, msg, sizeof(msg)), MMG_E_NULL);
}

/* An older caller's struct (the pinned DESIGN prefix) is accepted with the
 * later fields defaulted; a larger unknown one is refused. */
static void struct_size_discipline(void **st)
{
    mmg_config c;
    mmg *h;
    mmg_azimuth az;
    size_t v0 = offsetof(mmg_config, target_sigma_rad) + sizeof(double);
    unsigned char big[sizeof(mmg_config) + 16];
    (void)st;
    mmg_config_init(&c);
    c.position_settle_s = -5.0; /* garbage past the old prefix must be ignored */
    c.struct_size = v0;
    assert_int_equal(mmg_config_check(&c, NULL, 0), MMG_OK);
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
    az.struct_size = offsetof(mmg_azimuth, positions) + sizeof(unsigned);
    assert_int_equal(mmg_get_azimuth(h, &az), MMG_OK);
    az.struct_size = sizeof(az) + 8;
    assert_int_equal(mmg_get_azimuth(h, &az), MMG_E_STRUCT_SIZE);
    az.struct_size = 3;
    assert_int_equal(mmg_get_azimuth(h, &az), MMG_E_STRUCT_SIZE);
    mmg_destroy(h);
    c.struct_size = sizeof(mmg_config) + 8;
    assert_int_equal(mmg_config_check(&c, NULL, 0), MMG_E_STRUCT_SIZE);
    assert_int_equal(mmg_create(&c, &h), MMG_E_STRUCT_SIZE);
    c.struct_size = 0;
    assert_int_equal(mmg_config_check(&c, NULL, 0), MMG_E_STRUCT_SIZE);
    c.struct_size = v0 + 4;
    assert_int_equal(mmg_config_check(&c, NULL, 0), MMG_E_STRUCT_SIZE);
    memset(big, 0, sizeof(big));
    mmg_config_init((mmg_config *)(void *)big);
    ((mmg_config *)(void *)big)->struct_size = sizeof(big);
    assert_int_equal(mmg_config_check((mmg_config *)(void *)big, NULL, 0), MMG_E_STRUCT_SIZE);
}

/* Caller memory: alignment and size are checked; the handle lives in the
 * buffer; destroy on it is a no-op. Footprint of the default: <= 4 KiB. */
static void create_in_caller_memory(void **st)
{
    mmg_config c;
    size_t fp;
    unsigned char *buf;
    mmg *h = NULL;
    (void)st;
    mmg_config_init(&c);
    fp = mmg_footprint(&c);
    printf("# footprint of the default profile: %zu bytes\n", fp);
    CHECK_LE((double)fp, 4096.0);
    assert_int_equal(mmg_footprint(NULL), 0);
    buf = aligned_alloc(MMG_ALIGNMENT, fp + 2 * MMG_ALIGNMENT);
    assert_int_equal(mmg_create_in(buf, fp - 1, &c, &h), MMG_E_BUFFER);
    assert_null(h);
    assert_int_equal(mmg_create_in(buf + 8, fp, &c, &h), MMG_E_ALIGN);
    assert_int_equal(mmg_create_in(NULL, fp, &c, &h), MMG_E_NULL);
    assert_int_equal(mmg_create_in(buf, fp, NULL, &h), MMG_E_NULL);
    assert_int_equal(mmg_create_in(buf, fp, &c, NULL), MMG_E_NULL);
    assert_int_equal(mmg_create_in(buf, fp, &c, &h), MMG_OK);
    assert_ptr_equal(h, buf);
    mmg_destroy(h); /* no-op: caller memory */
    mmg_destroy(NULL);
    assert_int_equal(mmg_create(&c, NULL), MMG_E_NULL);
    assert_int_equal(mmg_create(NULL, &h), MMG_E_NULL);
    /* the ring grows the footprint by 32 bytes per entry */
    c.output_ring = 1000;
    CHECK_CLOSE((double)mmg_footprint(&c), (double)fp + 32000.0, 16.0);
    free(buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(defaults_are_the_profile),   cmocka_unit_test(version_and_errors),
        cmocka_unit_test(bad_fields_are_explained),   cmocka_unit_test(threshold_message),
        cmocka_unit_test(struct_size_discipline),     cmocka_unit_test(create_in_caller_memory),
    };
    return cmocka_run_group_tests_name("config", tests, NULL, NULL);
}
