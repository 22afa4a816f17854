/* Bad inputs of every public function (docs/robustness.md, "Bad-input
 * catalogue"): the rows that tests/unit/test_config.c, test_stream.c and
 * test_table.c do not already pin. Public API only; linked statically with
 * -Wl,--wrap=malloc so that mmg_create's allocation can be made to fail.
 *
 * Every failing call on a handle is made on a handle in caller memory and
 * the memory is compared before and after: "a failing call changes
 * nothing" (mmg.h). */
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "testutil.h"

/* ---- allocation failure injection (meson.build: --wrap=malloc) --------- */
void *__real_malloc(size_t n);
void *__wrap_malloc(size_t n);
static int g_fail_malloc;
void *__wrap_malloc(size_t n)
{
    if (g_fail_malloc)
        return NULL;
    return __real_malloc(n);
}

#define CFG_V0 (offsetof(mmg_config, target_sigma_rad) + sizeof(double))
#define AZ_V0 (offsetof(mmg_azimuth, positions) + sizeof(unsigned))
#define RESP_V0 (offsetof(mmg_cal_response, floquet_max) + sizeof(double))
#define HALF_PI 1.5707963267948966

/* A handle in caller memory, with a snapshot for "changes nothing". */
typedef struct cm {
    unsigned char *mem, *snap;
    size_t fp;
    mmg *h;
} cm;

static void cm_open(cm *c, const mmg_config *cfg)
{
    c->fp = mmg_footprint(cfg);
    assert_true(c->fp > 0);
    c->mem = aligned_alloc(MMG_ALIGNMENT, c->fp);
    c->snap = malloc(c->fp);
    assert_non_null(c->mem);
    assert_non_null(c->snap);
    memset(c->mem, 0, c->fp); /* the ring part is written lazily: define it for memcmp */
    assert_int_equal(mmg_create_in(c->mem, c->fp, cfg, &c->h), MMG_OK);
}

static void cm_snap(cm *c) { memcpy(c->snap, c->mem, c->fp); }
static void cm_same(const cm *c) { assert_memory_equal(c->snap, c->mem, c->fp); }
static void cm_close(cm *c)
{
    free(c->mem);
    free(c->snap);
}

static void feed_signal(mmg *h, size_t n)
{
    float *x = malloc(n * sizeof(float));
    size_t i;
    assert_non_null(x);
    for (i = 0; i < n; i++)
        x[i] = (float)(0.3 * sin(0.1256637061435917 * (double)i) + 0.1 * cos(1e-4 * (double)i));
    assert_int_equal(mmg_feed_samples(h, x, n), MMG_OK);
    free(x);
}

static void az_get(const mmg *h, mmg_azimuth *a)
{
    memset(a, 0, sizeof(*a));
    a->struct_size = sizeof(*a);
    assert_int_equal(mmg_get_azimuth(h, a), MMG_OK);
}

/* ---- mmg_config_check / mmg_create / mmg_create_in / mmg_footprint ------ */

typedef struct dfield {
    const char *name;
    size_t off;
} dfield;
#define DF(n) {#n, offsetof(mmg_config, n)}
static const dfield dfields[] = {
    DF(sample_rate_hz), DF(drive_freq_hz), DF(drive_phase_rad), DF(sense_freq_hz), DF(sense_q),
    DF(pump_freq_hz), DF(pump_depth), DF(pump_phase_rad), DF(scale_factor), DF(latitude_rad),
    DF(target_sigma_rad), DF(position_settle_s), DF(filter_cutoff_hz),
};
#undef DF

static void expect_config(const mmg_config *c, int want, const char *field, const char *what)
{
    char msg[300];
    mmg *h = (mmg *)(uintptr_t)1; /* must be reset to NULL on failure */
    int rc = mmg_config_check(c, msg, sizeof(msg));
    if (rc != want) {
        print_error("%s: config_check returned %d, want %d (\"%s\")\n", what, rc, want, msg);
        fail();
    }
    if (want != MMG_OK && field && !strstr(msg, field)) {
        print_error("%s: message \"%s\" does not name %s\n", what, msg, field);
        fail();
    }
    if (want == MMG_OK)
        assert_string_equal(msg, "");
    assert_int_equal(mmg_create(c, &h), want);
    if (want == MMG_OK) {
        assert_non_null(h);
        mmg_destroy(h);
        assert_true(mmg_footprint(c) > 0);
    } else {
        assert_null(h);
        assert_int_equal(mmg_footprint(c), 0);
        {
            _Alignas(MMG_ALIGNMENT) static unsigned char buf[1 << 16];
            mmg *hi = (mmg *)(uintptr_t)1;
            assert_int_equal(mmg_create_in(buf, sizeof(buf), c, &hi), want);
            assert_null(hi);
        }
    }
}

/* Every double field: NaN, +Inf and −Inf are refused, naming the field. */
static void config_nonfinite_every_field(void **st)
{
    const double bad[3] = {(double)NAN, (double)INFINITY, -(double)INFINITY};
    size_t i, k;
    (void)st;
    for (i = 0; i < sizeof(dfields) / sizeof(dfields[0]); i++)
        for (k = 0; k < 3; k++) {
            mmg_config c;
            mmg_config_init(&c);
            memcpy((unsigned char *)&c + dfields[i].off, &bad[k], sizeof(double));
            expect_config(&c, MMG_E_CONFIG, dfields[i].name, dfields[i].name);
        }
}

typedef struct bound {
    const char *what, *field;
    int expect;
    void (*apply)(mmg_config *);
} bound;

#define B(name, body)                                                                   \
    static void name(mmg_config *c) { body; }
B(fs_4x, c->sample_rate_hz = 8000.0)
B(fs_below_4x, c->sample_rate_hz = nextafter(8000.0, 0.0))
B(fs_above_1e9, c->sample_rate_hz = nextafter(1e9, 2e9))
B(drive_neg, c->drive_freq_hz = -2000.0)
B(dphase_max, c->drive_phase_rad = 1e3)
B(dphase_min, c->drive_phase_rad = -1e3)
B(dphase_over, c->drive_phase_rad = nextafter(-1e3, -2e3))
B(sense_lo, c->sense_freq_hz = 1000.0)
B(sense_below, c->sense_freq_hz = nextafter(1000.0, 0.0))
B(sense_hi, c->sense_freq_hz = 3000.0)
B(sense_above, c->sense_freq_hz = nextafter(3000.0, 4000.0))
B(q_one, c->sense_q = 1.0)
B(q_below_one, c->sense_q = nextafter(1.0, 0.0))
B(q_max, { c->sense_q = 1e9; c->pump_depth = 1e-4; })
B(q_above_max, c->sense_q = nextafter(1e9, 2e9))
B(pump_hi, c->pump_freq_hz = 4200.0)
B(pump_above, c->pump_freq_hz = nextafter(4200.0, 5000.0))
B(pump_lo, c->pump_freq_hz = 3800.0)
B(pump_below, c->pump_freq_hz = nextafter(3800.0, 0.0))
B(depth_center_zero, { c->method = MMG_METHOD_CENTER; c->pump_depth = 0.0; })
B(depth_at_threshold, {
    double mth = 0.0;
    assert_int_equal(mmg_threshold(c, &mth), MMG_OK);
    c->pump_depth = mth;
})
B(pphase_over, c->pump_phase_rad = 1000.5)
B(scale_min, c->scale_factor = -1e-30)
B(scale_max, c->scale_factor = 1e30)
B(scale_below, c->scale_factor = 9.9e-31)
B(scale_above, c->scale_factor = -1.1e30)
B(lat_edge, c->latitude_rad = -(HALF_PI - 1e-6))
B(lat_inside, c->latitude_rad = -(HALF_PI - 2e-6))
B(method_neg, c->method = -1)
B(method_two, c->method = 2)
B(target_tiny, c->target_sigma_rad = DBL_TRUE_MIN)
B(target_neg, c->target_sigma_rad = -1.0)
B(settle_zero, c->position_settle_s = -0.0)
B(settle_max, c->position_settle_s = 3600.0)
B(settle_over, c->position_settle_s = nextafter(3600.0, 4000.0))
B(cutoff_2delta, c->filter_cutoff_hz = 1.0)
B(cutoff_just_over, c->filter_cutoff_hz = 1.01)
B(cutoff_quarter, c->filter_cutoff_hz = 500.0)
B(cutoff_over_quarter, c->filter_cutoff_hz = nextafter(500.0, 600.0))
B(cutoff_neg, c->filter_cutoff_hz = -10.0)
B(order_two, c->filter_order = 2)
B(order_eight, c->filter_order = 8)
B(order_ten, c->filter_order = 10)
B(order_one, c->filter_order = 1)
B(order_neg, c->filter_order = -2)
B(decim_one, c->decimation = 1)
B(decim_neg, c->decimation = -1)
B(decim_over, c->decimation = 4097)
B(decim_intmin, c->decimation = INT_MIN)
B(ring_max, c->output_ring = 1 << 20)
B(ring_over, c->output_ring = (1 << 20) + 1)
B(ring_intmax, c->output_ring = INT_MAX)
#undef B

/* The documented bounds, exactly at and just past each one. */
static void config_bounds(void **st)
{
    static const bound cases[] = {
        {"fs = 4 x drive", NULL, MMG_OK, fs_4x},
        {"fs below 4 x drive", "sample_rate_hz", MMG_E_CONFIG, fs_below_4x},
        {"fs above 1e9", "sample_rate_hz", MMG_E_CONFIG, fs_above_1e9},
        {"negative drive", "drive_freq_hz", MMG_E_CONFIG, drive_neg},
        {"drive phase 1e3", NULL, MMG_OK, dphase_max},
        {"drive phase -1e3", NULL, MMG_OK, dphase_min},
        {"drive phase past -1e3", "drive_phase_rad", MMG_E_CONFIG, dphase_over},
        {"sense 0.5 x drive", NULL, MMG_OK, sense_lo},
        {"sense below 0.5 x drive", "sense_freq_hz", MMG_E_CONFIG, sense_below},
        {"sense 1.5 x drive", NULL, MMG_OK, sense_hi},
        {"sense above 1.5 x drive", "sense_freq_hz", MMG_E_CONFIG, sense_above},
        {"Q = 1", NULL, MMG_OK, q_one},
        {"Q below 1", "sense_q", MMG_E_CONFIG, q_below_one},
        {"Q = 1e9", NULL, MMG_OK, q_max},
        {"Q above 1e9", "sense_q", MMG_E_CONFIG, q_above_max},
        {"pump at 2 drive + drive/10", NULL, MMG_OK, pump_hi},
        {"pump past 2 drive + drive/10", "pump_freq_hz", MMG_E_CONFIG, pump_above},
        {"pump at 2 drive - drive/10", NULL, MMG_OK, pump_lo},
        {"pump past 2 drive - drive/10", "pump_freq_hz", MMG_E_CONFIG, pump_below},
        {"CENTER with depth 0", NULL, MMG_OK, depth_center_zero},
        {"depth at m_th", "m_th", MMG_E_THRESHOLD, depth_at_threshold},
        {"pump phase past 1e3", "pump_phase_rad", MMG_E_CONFIG, pphase_over},
        {"scale -1e-30", NULL, MMG_OK, scale_min},
        {"scale 1e30", NULL, MMG_OK, scale_max},
        {"scale below 1e-30", "scale_factor", MMG_E_CONFIG, scale_below},
        {"scale above 1e30", "scale_factor", MMG_E_CONFIG, scale_above},
        {"latitude at the pole margin", "latitude_rad", MMG_E_CONFIG, lat_edge},
        {"latitude inside the margin", NULL, MMG_OK, lat_inside},
        {"method -1", "method", MMG_E_CONFIG, method_neg},
        {"method 2", "method", MMG_E_CONFIG, method_two},
        {"target sigma denormal", NULL, MMG_OK, target_tiny},
        {"target sigma negative", "target_sigma_rad", MMG_E_CONFIG, target_neg},
        {"settle -0", NULL, MMG_OK, settle_zero},
        {"settle 3600", NULL, MMG_OK, settle_max},
        {"settle past 3600", "position_settle_s", MMG_E_CONFIG, settle_over},
        {"cutoff = 2 |delta|", "filter_cutoff_hz", MMG_E_CONFIG, cutoff_2delta},
        {"cutoff just above 2 |delta|", NULL, MMG_OK, cutoff_just_over},
        {"cutoff drive/4", NULL, MMG_OK, cutoff_quarter},
        {"cutoff past drive/4", "filter_cutoff_hz", MMG_E_CONFIG, cutoff_over_quarter},
        {"cutoff negative", "filter_cutoff_hz", MMG_E_CONFIG, cutoff_neg},
        {"order 2", NULL, MMG_OK, order_two},
        {"order 8", NULL, MMG_OK, order_eight},
        {"order 10", "filter_order", MMG_E_CONFIG, order_ten},
        {"order 1", "filter_order", MMG_E_CONFIG, order_one},
        {"order -2", "filter_order", MMG_E_CONFIG, order_neg},
        {"decimation 1", NULL, MMG_OK, decim_one},
        {"decimation -1", "decimation", MMG_E_CONFIG, decim_neg},
        {"decimation 4097", "decimation", MMG_E_CONFIG, decim_over},
        {"decimation INT_MIN", "decimation", MMG_E_CONFIG, decim_intmin},
        {"ring 2^20", NULL, MMG_OK, ring_max},
        {"ring 2^20 + 1", "output_ring", MMG_E_CONFIG, ring_over},
        {"ring INT_MAX", "output_ring", MMG_E_CONFIG, ring_intmax},
    };
    size_t i;
    (void)st;
    for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        mmg_config c;
        mmg_config_init(&c);
        cases[i].apply(&c);
        expect_config(&c, cases[i].expect, cases[i].field, cases[i].what);
    }
}

/* msg may be NULL with any cap; cap 1 gives ""; success empties msg. */
static void config_message_buffer(void **st)
{
    mmg_config c;
    char msg[8];
    (void)st;
    mmg_config_init(&c);
    c.sense_q = -1.0;
    assert_int_equal(mmg_config_check(&c, NULL, 1000), MMG_E_CONFIG);
    memset(msg, 'x', sizeof(msg));
    assert_int_equal(mmg_config_check(&c, msg, 1), MMG_E_CONFIG);
    assert_int_equal(msg[0], '\0');
    assert_int_equal(msg[1], 'x');
    memset(msg, 'x', sizeof(msg));
    c.sense_q = 1000.0;
    assert_int_equal(mmg_config_check(&c, msg, sizeof(msg)), MMG_OK);
    assert_string_equal(msg, "");
    c.struct_size = 0;
    assert_int_equal(mmg_config_check(&c, msg, sizeof(msg)), MMG_E_STRUCT_SIZE);
    assert_int_equal(strlen(msg), sizeof(msg) - 1); /* truncated, terminated */
    {
        /* the reason prints the value; a subnormal one must print too (the
         * old formatter divided by 10^-324 = 0: undefined, UBSan aborts) */
        char big[200];
        mmg_config_init(&c);
        c.target_sigma_rad = -DBL_TRUE_MIN;
        assert_int_equal(mmg_config_check(&c, big, sizeof(big)), MMG_E_CONFIG);
        if (!strstr(big, "e-324")) {
            print_error("message \"%s\" does not show the value\n", big);
            fail();
        }
    }
}

/* ---- struct_size: older, smaller structs accepted; larger unknown refused */

static void struct_size_config(void **st)
{
    mmg_config c;
    unsigned char *old;
    size_t v0 = CFG_V0;
    mmg *h = NULL;
    double m1, m2;
    size_t fp_default;
    static const size_t bad[] = {0, 1, CFG_V0 - 1, CFG_V0 + 1, sizeof(mmg_config) - 1,
                                 sizeof(mmg_config) + 1, sizeof(mmg_config) + 8, SIZE_MAX};
    size_t i;
    (void)st;
    mmg_config_init(&c);
    fp_default = mmg_footprint(&c);
    assert_int_equal(mmg_threshold(&c, &m1), MMG_OK);

    /* the old layout in an allocation of exactly its size (ASan builds see
     * any read past it), with garbage where the newer fields would be */
    old = malloc(CFG_V0);
    assert_non_null(old);
    memcpy(old, &c, CFG_V0);
    memcpy(old, &v0, sizeof(v0));
#define OLD ((const mmg_config *)(const void *)old)
    assert_int_equal(mmg_config_check(OLD, NULL, 0), MMG_OK);
    assert_int_equal(mmg_footprint(OLD), fp_default); /* ring/filter fields took their defaults */
    assert_int_equal(mmg_threshold(OLD, &m2), MMG_OK);
    assert_true(m1 == m2);
    assert_int_equal(mmg_create(OLD, &h), MMG_OK);
    mmg_destroy(h);
    {
        mmg_cal_model m;
        assert_int_equal(mmg_cal_model_init(OLD, &m), MMG_OK);
    }
#undef OLD
    free(old);

    c.output_ring = 1000; /* garbage past the old prefix in a full-size struct: ignored */
    c.decimation = -7;
    c.struct_size = CFG_V0;
    assert_int_equal(mmg_footprint(&c), fp_default);

    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        mmg_cal_model m;
        mmg_cal_response r;
        size_t len;
        _Alignas(MMG_ALIGNMENT) static unsigned char buf[8192];
        mmg_config_init(&c);
        c.struct_size = bad[i];
        h = (mmg *)(uintptr_t)1;
        assert_int_equal(mmg_config_check(&c, NULL, 0), MMG_E_STRUCT_SIZE);
        assert_int_equal(mmg_create(&c, &h), MMG_E_STRUCT_SIZE);
        assert_null(h);
        h = (mmg *)(uintptr_t)1;
        assert_int_equal(mmg_create_in(buf, sizeof(buf), &c, &h), MMG_E_STRUCT_SIZE);
        assert_null(h);
        assert_int_equal(mmg_footprint(&c), 0);
        assert_int_equal(mmg_threshold(&c, &m1), MMG_E_STRUCT_SIZE);
        assert_int_equal(mmg_cal_model_init(&c, &m), MMG_E_STRUCT_SIZE);
        r.struct_size = sizeof(r);
        assert_int_equal(mmg_cal_steady(&c, &r), MMG_E_STRUCT_SIZE);
        mmg_config_init(&c);
        assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
        c.struct_size = bad[i];
        assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_STRUCT_SIZE);
    }
}

/* The old mmg_azimuth is filled up to its size and not one byte further;
 * every other size is refused before anything is written. */
static void struct_size_azimuth(void **st)
{
    mmg_config c;
    mmg *h;
    mmg_azimuth full;
    unsigned char buf[sizeof(mmg_azimuth) + 64];
    static const size_t bad[] = {0, sizeof(size_t), AZ_V0 - 1, AZ_V0 + 1, AZ_V0 + 4,
                                 sizeof(mmg_azimuth) - 8, sizeof(mmg_azimuth) + 1,
                                 sizeof(mmg_azimuth) + 8, SIZE_MAX};
    size_t i, k, sz;
    (void)st;
    mmg_config_init(&c);
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
    feed_signal(h, 30000);
    az_get(h, &full);

    memset(buf, 0xa5, sizeof(buf));
    sz = AZ_V0;
    memcpy(buf, &sz, sizeof(sz));
    assert_int_equal(mmg_get_azimuth(h, (mmg_azimuth *)(void *)buf), MMG_OK);
    assert_memory_equal(buf, &sz, sizeof(sz)); /* struct_size kept */
    assert_memory_equal(buf + sizeof(size_t), (unsigned char *)&full + sizeof(size_t),
                        AZ_V0 - sizeof(size_t));
    for (k = AZ_V0; k < sizeof(buf); k++)
        assert_int_equal(buf[k], 0xa5);

    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        memset(buf, 0xa5, sizeof(buf));
        memcpy(buf, &bad[i], sizeof(bad[i]));
        assert_int_equal(mmg_get_azimuth(h, (mmg_azimuth *)(void *)buf), MMG_E_STRUCT_SIZE);
        for (k = sizeof(size_t); k < sizeof(buf); k++)
            assert_int_equal(buf[k], 0xa5);
    }
    mmg_destroy(h);
}

/* libmmg-cal structs: mmg_cal_response has a pinned old layout; the
 * others only their current one. */
static void struct_size_cal(void **st)
{
    mmg_config c;
    mmg_cal_response full;
    unsigned char buf[sizeof(mmg_cal_response) + 32];
    mmg_cal_model m;
    mmg_cal_table_info info;
    mmg_cal_point pt;
    unsigned char *t;
    size_t len, sz, k;
    (void)st;
    mmg_config_init(&c);
    full.struct_size = sizeof(full);
    assert_int_equal(mmg_cal_steady(&c, &full), MMG_OK);
    memset(buf, 0xa5, sizeof(buf));
    sz = RESP_V0;
    memcpy(buf, &sz, sizeof(sz));
    assert_int_equal(mmg_cal_steady(&c, (mmg_cal_response *)(void *)buf), MMG_OK);
    assert_memory_equal(buf + sizeof(size_t), (unsigned char *)&full + sizeof(size_t),
                        RESP_V0 - sizeof(size_t));
    for (k = RESP_V0; k < sizeof(buf); k++)
        assert_int_equal(buf[k], 0xa5);
    sz = sizeof(mmg_cal_response) + 8;
    memcpy(buf, &sz, sizeof(sz));
    assert_int_equal(mmg_cal_steady(&c, (mmg_cal_response *)(void *)buf), MMG_E_STRUCT_SIZE);
    sz = RESP_V0 + 1;
    memcpy(buf, &sz, sizeof(sz));
    assert_int_equal(mmg_cal_steady(&c, (mmg_cal_response *)(void *)buf), MMG_E_STRUCT_SIZE);

    assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_OK);
    t = malloc(len);
    assert_int_equal(mmg_cal_table_build(&c, &m, t, len, &len), MMG_OK);
    m.struct_size = sizeof(m) + 8;
    assert_int_equal(mmg_cal_table_build(&c, &m, t, len, &len), MMG_E_STRUCT_SIZE);
    info.struct_size = sizeof(info) + 8;
    assert_int_equal(mmg_cal_table_check(t, len, &info), MMG_E_STRUCT_SIZE);
    info.struct_size = sizeof(info) - 8;
    assert_int_equal(mmg_cal_table_check(t, len, &info), MMG_E_STRUCT_SIZE);
    info.struct_size = sizeof(info);
    assert_int_equal(mmg_cal_table_check(t, len, &info), MMG_OK);
    pt.struct_size = sizeof(pt) + 8;
    assert_int_equal(mmg_cal_table_point(t, len, 0, &pt), MMG_E_STRUCT_SIZE);
    pt.struct_size = 0;
    assert_int_equal(mmg_cal_table_point(t, len, 0, &pt), MMG_E_STRUCT_SIZE);
    free(t);
}

/* ---- lifecycle ------------------------------------------------------------ */

static void create_out_of_memory(void **st)
{
    mmg_config c;
    mmg *h = (mmg *)(uintptr_t)1;
    (void)st;
    mmg_config_init(&c);
    g_fail_malloc = 1;
    assert_int_equal(mmg_create(&c, &h), MMG_E_NOMEM);
    g_fail_malloc = 0;
    assert_null(h);
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
    mmg_destroy(h);
}

static void destroy_and_reset(void **st)
{
    mmg_config c;
    cm m;
    mmg_azimuth a, b;
    (void)st;
    mmg_config_init(&c);
    cm_open(&m, &c);
    feed_signal(m.h, 5000);
    mmg_destroy(m.h); /* caller memory: releases nothing */
    mmg_destroy(m.h); /* twice is harmless for caller memory */
    mmg_destroy(NULL);
    assert_int_equal(mmg_reset(NULL), MMG_E_NULL);
    /* reset right after create is a no-op on the results */
    assert_int_equal(mmg_create_in(m.mem, m.fp, &c, &m.h), MMG_OK);
    az_get(m.h, &a);
    assert_int_equal(mmg_reset(m.h), MMG_OK);
    az_get(m.h, &b);
    assert_memory_equal(&a, &b, sizeof(a));
    cm_close(&m);
}

/* ---- feeding ---------------------------------------------------------------- */

/* The rejection bound is |s| <= 1e30 on the value as a double: 1e30 is
 * accepted, the next double is not; the float nearest 1e30 is above it.
 * Denormals, zeros of either sign and FLT_MAX-scale values follow the
 * same rule; rejected samples are counted and flagged. */
static void feed_sample_bounds(void **st)
{
    mmg_config c;
    cm m;
    mmg_azimuth a;
    const double d[] = {1e30, -1e30, nextafter(1e30, 2e30), -nextafter(1e30, 2e30), 1e-310, -0.0,
                        DBL_TRUE_MIN, DBL_MAX, -(double)NAN, (double)INFINITY};
    const int d_bad[] = {0, 0, 1, 1, 0, 0, 0, 1, 1, 1};
    const float f[] = {1e30f, 9.9e29f, FLT_MAX, 1e-40f, FLT_TRUE_MIN, -0.0f, NAN, -INFINITY};
    const int f_bad[] = {1, 0, 1, 0, 0, 0, 1, 1};
    unsigned long long want = 0;
    size_t i;
    (void)st;
    mmg_config_init(&c);
    cm_open(&m, &c);
    for (i = 0; i < sizeof(d) / sizeof(d[0]); i++) {
        assert_int_equal(mmg_feed_samples_f64(m.h, &d[i], 1), MMG_OK);
        want += (unsigned long long)d_bad[i];
        az_get(m.h, &a);
        if (a.rejected != want) {
            print_error("double %g: rejected %llu, want %llu\n", d[i], a.rejected, want);
            fail();
        }
    }
    for (i = 0; i < sizeof(f) / sizeof(f[0]); i++) {
        assert_int_equal(mmg_feed_samples(m.h, &f[i], 1), MMG_OK);
        want += (unsigned long long)f_bad[i];
        az_get(m.h, &a);
        if (a.rejected != want) {
            print_error("float %g: rejected %llu, want %llu\n", (double)f[i], a.rejected, want);
            fail();
        }
    }
    assert_int_equal(a.samples, sizeof(d) / sizeof(d[0]) + sizeof(f) / sizeof(f[0]));
    assert_true(a.flags & MMG_FLAG_REJECTED);
    /* NULL with n = 0 is fine; NULL handle or NULL data with n > 0 is not */
    cm_snap(&m);
    assert_int_equal(mmg_feed_samples(m.h, NULL, 0), MMG_OK);
    assert_int_equal(mmg_feed_samples_f64(m.h, NULL, 0), MMG_OK);
    assert_int_equal(mmg_feed_samples_f64(NULL, d, 1), MMG_E_NULL);
    assert_int_equal(mmg_feed_samples(NULL, f, 1), MMG_E_NULL);
    assert_int_equal(mmg_feed_samples(NULL, NULL, 0), MMG_E_NULL);
    cm_same(&m);
    cm_close(&m);
}

/* ---- positions and attitude --------------------------------------------------- */

static void position_and_attitude_bounds(void **st)
{
    mmg_config c;
    cm m;
    (void)st;
    mmg_config_init(&c);
    cm_open(&m, &c);
    cm_snap(&m);
    assert_int_equal(mmg_set_position(m.h, (double)INFINITY), MMG_E_RANGE);
    assert_int_equal(mmg_set_position(m.h, -(double)INFINITY), MMG_E_RANGE);
    assert_int_equal(mmg_set_position(m.h, -(double)NAN), MMG_E_RANGE);
    assert_int_equal(mmg_set_position(m.h, nextafter(1e3, 2e3)), MMG_E_RANGE);
    assert_int_equal(mmg_set_position(m.h, -nextafter(1e3, 2e3)), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(m.h, HALF_PI, 0.0), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(m.h, 0.0, -HALF_PI), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(m.h, (double)INFINITY, 0.0), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(m.h, 0.0, -(double)INFINITY), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(NULL, 0.0, 0.0), MMG_E_NULL);
    assert_int_equal(mmg_set_position(NULL, 0.0), MMG_E_NULL);
    cm_same(&m);
    assert_int_equal(mmg_set_position(m.h, 1e3), MMG_OK);
    assert_int_equal(mmg_set_position(m.h, -1e3), MMG_OK);
    assert_int_equal(mmg_set_attitude(m.h, nextafter(HALF_PI, 0.0), -nextafter(HALF_PI, 0.0)), MMG_OK);
    cm_close(&m);
}

/* ---- calibration and temperature ------------------------------------------------ */

static unsigned char *make_table(const mmg_config *c, size_t *len)
{
    mmg_cal_model m;
    unsigned char *t;
    assert_int_equal(mmg_cal_model_init(c, &m), MMG_OK);
    m.t_min = 0.0;
    m.t_max = 50.0;
    m.grid = 3;
    m.f0_hz[1] = 0.05;
    assert_int_equal(mmg_cal_table_build(c, &m, NULL, 0, len), MMG_OK);
    t = malloc(*len);
    assert_non_null(t);
    assert_int_equal(mmg_cal_table_build(c, &m, t, *len, len), MMG_OK);
    return t;
}

static void calibration_and_temperature(void **st)
{
    mmg_config c;
    cm m;
    unsigned char *t;
    size_t len;
    mmg_azimuth a;
    (void)st;
    mmg_config_init(&c);
    t = make_table(&c, &len);
    cm_open(&m, &c);
    cm_snap(&m);
    assert_int_equal(mmg_load_calibration(NULL, t, len), MMG_E_NULL);
    assert_int_equal(mmg_load_calibration(m.h, NULL, 0), MMG_E_NULL);
    assert_int_equal(mmg_set_temperature(NULL, 20.0), MMG_E_NULL);
    assert_int_equal(mmg_set_temperature(m.h, (double)INFINITY), MMG_E_RANGE);
    assert_int_equal(mmg_set_temperature(m.h, 25.0), MMG_E_NO_CALIBRATION);
    cm_same(&m);
    assert_int_equal(mmg_load_calibration(m.h, t, len), MMG_OK);
    feed_signal(m.h, 20000);
    cm_snap(&m);
    assert_int_equal(mmg_set_temperature(m.h, nextafter(50.0, 60.0)), MMG_E_TEMPERATURE);
    assert_int_equal(mmg_set_temperature(m.h, nextafter(0.0, -1.0)), MMG_E_TEMPERATURE);
    assert_int_equal(mmg_set_temperature(m.h, -(double)INFINITY), MMG_E_RANGE);
    assert_int_equal(mmg_set_temperature(m.h, (double)NAN), MMG_E_RANGE);
    t[len - 1] ^= 1; /* a corrupt table offered to a calibrated handle */
    assert_int_equal(mmg_load_calibration(m.h, t, len), MMG_E_CAL_CRC);
    t[len - 1] ^= 1;
    assert_int_equal(mmg_load_calibration(m.h, t, len - 1), MMG_E_CAL_TRUNCATED);
    cm_same(&m);
    assert_int_equal(mmg_set_temperature(m.h, 50.0), MMG_OK);
    assert_int_equal(mmg_set_temperature(m.h, 0.0), MMG_OK);
    az_get(m.h, &a);
    assert_true(a.flags & MMG_FLAG_CALIBRATED);
    /* reset keeps the calibration */
    assert_int_equal(mmg_reset(m.h), MMG_OK);
    az_get(m.h, &a);
    assert_true(a.flags & MMG_FLAG_CALIBRATED);
    cm_close(&m);
    free(t);
}

/* A table built for frequencies within the "same configuration" tolerance
 * (1e-12 relative) of the handle's loads, and check and load agree; one
 * further away is MMG_E_CAL_MISMATCH, never MMG_E_CAL_FIELD (not corrupt). */
static void calibration_tolerance(void **st)
{
    static const double rel[] = {1e-15, 1e-14, 1e-13, 5e-13, 1e-11, 1e-9};
    size_t k;
    (void)st;
    for (k = 0; k < sizeof(rel) / sizeof(rel[0]); k++) {
        mmg_config c, d;
        mmg *h;
        size_t len;
        unsigned char *t;
        int rc;
        mmg_config_init(&c);
        d = c;
        d.pump_freq_hz = c.pump_freq_hz * (1.0 + rel[k]);
        t = make_table(&d, &len);
        assert_int_equal(mmg_cal_table_check(t, len, NULL), MMG_OK);
        assert_int_equal(mmg_create(&c, &h), MMG_OK);
        rc = mmg_load_calibration(h, t, len);
        if (rc != (rel[k] < 1e-12 ? MMG_OK : MMG_E_CAL_MISMATCH)) {
            print_error("pump x (1 + %g): load returned %d\n", rel[k], rc);
            fail();
        }
        mmg_destroy(h);
        free(t);
    }
}

/* ---- outputs ---------------------------------------------------------------------- */

static void outputs_and_ring(void **st)
{
    mmg_config c;
    cm m;
    mmg_output o[4];
    size_t got;
    (void)st;
    mmg_config_init(&c); /* no ring */
    cm_open(&m, &c);
    feed_signal(m.h, 5000);
    cm_snap(&m);
    got = 99;
    assert_int_equal(mmg_read_output(m.h, o, 4, &got), MMG_OK);
    assert_int_equal(got, 0);
    got = 99;
    assert_int_equal(mmg_read_output(m.h, NULL, 0, &got), MMG_OK);
    assert_int_equal(got, 0);
    assert_int_equal(mmg_read_output(NULL, o, 4, &got), MMG_E_NULL);
    assert_int_equal(mmg_read_output(m.h, o, 4, NULL), MMG_E_NULL);
    assert_int_equal(mmg_read_output(m.h, NULL, 1, &got), MMG_E_NULL);
    assert_int_equal(mmg_output_dropped(NULL), 0);
    assert_int_equal(mmg_output_dropped(m.h), 0);
    {
        mmg_azimuth a;
        a.struct_size = 0;
        assert_int_equal(mmg_get_azimuth(m.h, &a), MMG_E_STRUCT_SIZE);
        assert_int_equal(mmg_get_azimuth(NULL, NULL), MMG_E_NULL);
    }
    cm_same(&m);
    cm_close(&m);
    /* a ring of one: every output but the last is dropped */
    c.output_ring = 1;
    cm_open(&m, &c);
    feed_signal(m.h, 500); /* 10 outputs at N = 50 */
    assert_int_equal(mmg_read_output(m.h, o, 4, &got), MMG_OK);
    assert_int_equal(got, 1);
    assert_int_equal(mmg_output_dropped(m.h), 9);
    cm_close(&m);
}

/* ---- version, errors, threshold ----------------------------------------------------- */

static void version_strerror_threshold(void **st)
{
    static const int unknown[] = {INT_MIN, INT_MAX, 1, -11, -19, -28, -100};
    mmg_config c;
    double mth = -1.0;
    size_t i;
    (void)st;
    assert_int_equal(mmg_version(), MMG_VERSION_NUMBER);
    for (i = 0; i < sizeof(unknown) / sizeof(unknown[0]); i++)
        assert_string_equal(mmg_strerror(unknown[i]), "unknown error");
    mmg_config_init(&c);
    c.sense_q = 0.0;
    assert_int_equal(mmg_threshold(&c, &mth), MMG_E_RANGE);
    mmg_config_init(&c);
    c.sense_freq_hz = (double)NAN;
    assert_int_equal(mmg_threshold(&c, &mth), MMG_E_RANGE);
    mmg_config_init(&c);
    c.pump_freq_hz = -4000.5;
    assert_int_equal(mmg_threshold(&c, &mth), MMG_E_RANGE);
    mmg_config_init(&c);
    c.sense_freq_hz = 1e13;
    assert_int_equal(mmg_threshold(&c, &mth), MMG_E_RANGE);
    mmg_config_init(&c); /* subnormal frequencies: m_th would be inf·0 = NaN */
    c.sense_freq_hz = 3.5e-310;
    c.pump_freq_hz = 3.4e-310;
    c.sense_q = 2.6e8;
    assert_int_equal(mmg_threshold(&c, &mth), MMG_E_RANGE);
    assert_true(mth == -1.0); /* untouched on failure */
    /* only sense and pump fields are read: an invalid config elsewhere is fine */
    mmg_config_init(&c);
    c.latitude_rad = (double)NAN;
    c.sample_rate_hz = -1.0;
    assert_int_equal(mmg_threshold(&c, &mth), MMG_OK);
    CHECK_CLOSE(mth, 0.00206, 0.000005);
}

/* ---- libmmg-cal ------------------------------------------------------------------------ */

static void cal_steady_inputs(void **st)
{
    mmg_config c;
    mmg_cal_response r;
    (void)st;
    mmg_config_init(&c);
    r.struct_size = sizeof(r);
    assert_int_equal(mmg_cal_steady(NULL, &r), MMG_E_NULL);
    assert_int_equal(mmg_cal_steady(&c, NULL), MMG_E_NULL);
    c.latitude_rad = (double)NAN;
    assert_int_equal(mmg_cal_steady(&c, &r), MMG_E_CONFIG);
    mmg_config_init(&c);
    c.pump_depth = 0.003; /* above threshold: reported, not accepted */
    assert_int_equal(mmg_cal_steady(&c, &r), MMG_E_THRESHOLD);
    assert_int_equal(r.stable, 0);
    assert_true(r.floquet_max >= 1.0);
    assert_true(isnan(r.beat_r[0]) && isnan(r.dc_q[1]));
    CHECK_CLOSE(r.m_th, 0.00206, 0.000005);
}

static void cal_table_inputs(void **st)
{
    mmg_config c;
    mmg_cal_model m;
    mmg_cal_point pt;
    mmg_cal_table_info info;
    size_t len = 12345;
    unsigned char *t;
    static const double tp[3] = {0.0, 20.0, 20.0}, f0[3] = {2000.0, 2000.0, 2000.0},
                        q[3] = {1000.0, 1000.0, 1000.0}, mp[3] = {0.001, 0.001, 0.001},
                        pp[3] = {0.0, 0.0, 0.0}, sp[3] = {100.0, 100.0, 100.0};
    (void)st;
    mmg_config_init(&c);
    assert_int_equal(mmg_cal_model_init(NULL, &m), MMG_E_NULL);
    assert_int_equal(mmg_cal_model_init(&c, NULL), MMG_E_NULL);
    assert_int_equal(mmg_cal_table_size(0), 0);
    assert_int_equal(mmg_cal_table_size(2), 128 + 2 * 128 + 4);
    assert_int_equal(mmg_cal_table_size(4096), 128 + 4096 * 128 + 4);
    assert_int_equal(mmg_cal_table_size(4097), 0);
    assert_int_equal(mmg_cal_table_size(UINT_MAX), 0);

    assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
    assert_int_equal(mmg_cal_table_build(&c, NULL, NULL, 0, &len), MMG_E_NULL);
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, NULL), MMG_E_NULL);
    m.t_ref = (double)NAN;
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_CONFIG);
    assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
    m.t_max = (double)INFINITY;
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_CONFIG);
    assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
    m.grid = 4097;
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_CONFIG);
    {
        unsigned char buf[1000];
        assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
        m.q[2] = (double)NAN; /* a non-finite model value at a grid point */
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_E_CONFIG);
        assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
        m.q[1] = 100.0; /* Q(−40 °C) = 1000 − 100·65 < 1: an invalid grid point */
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_E_CONFIG);
        /* tabulated: NULL arrays, one point, repeated temperature */
        assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
        m.npoints = 3;
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_E_NULL);
        m.t_pts = tp, m.f0_pts = f0, m.q_pts = q, m.m_pts = mp, m.phase_pts = pp, m.scale_pts = sp;
        m.npoints = 1;
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_E_CONFIG);
        m.npoints = 3;
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_E_CONFIG);
        m.npoints = 2;
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_OK);
    }
    mmg_config_init(&c);
    c.sense_q = -1.0; /* the configuration itself is checked */
    assert_int_equal(mmg_cal_model_init(&c, &m), MMG_OK);
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_CONFIG);

    mmg_config_init(&c);
    t = make_table(&c, &len);
    info.struct_size = sizeof(info);
    assert_int_equal(mmg_cal_table_check(NULL, len, &info), MMG_E_NULL);
    assert_int_equal(mmg_cal_table_check(t, 0, NULL), MMG_E_CAL_TRUNCATED);
    pt.struct_size = sizeof(pt);
    assert_int_equal(mmg_cal_table_point(NULL, len, 0, &pt), MMG_E_NULL);
    assert_int_equal(mmg_cal_table_point(t, len, 0, NULL), MMG_E_NULL);
    assert_int_equal(mmg_cal_table_point(t, len, UINT_MAX, &pt), MMG_E_RANGE);
    t[3] ^= 0x20;
    assert_int_equal(mmg_cal_table_point(t, len, 0, &pt), MMG_E_CAL_MAGIC);
    t[3] ^= 0x20;
    assert_int_equal(mmg_cal_table_point(t, len, 2, &pt), MMG_OK);
    CHECK_CLOSE(pt.t_celsius, 50.0, 0);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(config_nonfinite_every_field),
        cmocka_unit_test(config_bounds),
        cmocka_unit_test(config_message_buffer),
        cmocka_unit_test(struct_size_config),
        cmocka_unit_test(struct_size_azimuth),
        cmocka_unit_test(struct_size_cal),
        cmocka_unit_test(create_out_of_memory),
        cmocka_unit_test(destroy_and_reset),
        cmocka_unit_test(feed_sample_bounds),
        cmocka_unit_test(position_and_attitude_bounds),
        cmocka_unit_test(calibration_and_temperature),
        cmocka_unit_test(calibration_tolerance),
        cmocka_unit_test(outputs_and_ring),
        cmocka_unit_test(version_strerror_threshold),
        cmocka_unit_test(cal_steady_inputs),
        cmocka_unit_test(cal_table_inputs),
    };
    return cmocka_run_group_tests_name("robustness", tests, NULL, NULL);
}
