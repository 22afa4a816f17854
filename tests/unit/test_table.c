/* Calibration tables: builder, format robustness, interpolation, and what
 * a table buys on a drifting device. */
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "model/plant.h"
#include "stream_io.h"
#include "table/table.h"
#include "testutil.h"

static int g_argc;
static char **g_argv;

/* f0(T) = 2000 + 0.1·dT Hz, Q(T) = 1000 − 2·dT, other fields constant. */
static void drift_model(const mmg_config *c, mmg_cal_model *m, unsigned grid, double tmin, double tmax)
{
    assert_int_equal(mmg_cal_model_init(c, m), MMG_OK);
    m->t_ref = 25.0;
    m->f0_hz[1] = 0.1;
    m->q[1] = -2.0;
    m->t_min = tmin;
    m->t_max = tmax;
    m->grid = grid;
}

static unsigned char *build(const mmg_config *c, const mmg_cal_model *m, size_t *len)
{
    unsigned char *b;
    assert_int_equal(mmg_cal_table_build(c, m, NULL, 0, len), MMG_OK);
    b = malloc(*len);
    assert_int_equal(mmg_cal_table_build(c, m, b, *len, len), MMG_OK);
    return b;
}

static void builder_and_reader(void **st)
{
    mmg_config c;
    mmg_cal_model m;
    mmg_cal_table_info info;
    mmg_cal_point pt;
    mmg_cal_response r;
    unsigned char *b;
    size_t len;
    mmg *h;
    mmg_azimuth az;
    (void)st;
    mmg_config_init(&c);
    drift_model(&c, &m, 11, 15.0, 35.0);
    b = build(&c, &m, &len);
    assert_int_equal(len, mmg_cal_table_size(11));
    assert_int_equal(len, 128 + 11 * 128 + 4);
    info.struct_size = sizeof(info);
    assert_int_equal(mmg_cal_table_check(b, len, &info), MMG_OK);
    assert_int_equal(info.points, 11);
    CHECK_CLOSE(info.t_min, 15.0, 0);
    CHECK_CLOSE(info.t_max, 35.0, 0);
    CHECK_CLOSE(info.t_ref, 25.0, 0);
    CHECK_CLOSE(info.pump_freq_hz, 4000.5, 0);
    /* the point at 27 °C holds the exact response of the model there */
    pt.struct_size = sizeof(pt);
    assert_int_equal(mmg_cal_table_point(b, len, 6, &pt), MMG_OK);
    CHECK_CLOSE(pt.t_celsius, 27.0, 1e-12);
    CHECK_CLOSE(pt.f0_hz, 2000.2, 1e-9);
    CHECK_CLOSE(pt.q, 996.0, 1e-9);
    c.sense_freq_hz = 2000.2;
    c.sense_q = 996.0;
    r.struct_size = sizeof(r);
    assert_int_equal(mmg_cal_steady(&c, &r), MMG_OK);
    CHECK_CLOSE(pt.beat_r[0], r.beat_r[0], 0);
    CHECK_CLOSE(pt.beat_r[1], r.beat_r[1], 0);
    CHECK_CLOSE(pt.floquet_max, r.floquet_max, 0);
    assert_int_equal(mmg_cal_table_point(b, len, 11, &pt), MMG_E_RANGE);
    /* load: the handle now runs the table's model at t_ref */
    mmg_config_init(&c);
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
    assert_int_equal(mmg_load_calibration(h, b, len), MMG_OK);
    az.struct_size = sizeof(az);
    mmg_get_azimuth(h, &az);
    assert_true(az.flags & MMG_FLAG_CALIBRATED);
    assert_int_equal(mmg_set_temperature(h, 35.0), MMG_OK);
    assert_int_equal(mmg_set_temperature(h, 35.0001), MMG_E_TEMPERATURE);
    assert_int_equal(mmg_set_temperature(h, 14.9), MMG_E_TEMPERATURE);
    assert_int_equal(mmg_set_temperature(h, (double)NAN), MMG_E_RANGE);
    mmg_destroy(h);
    /* a table for another pump frequency is refused */
    c.pump_freq_hz = 4000.6;
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
    assert_int_equal(mmg_load_calibration(h, b, len), MMG_E_CAL_MISMATCH);
    mmg_destroy(h);
    free(b);
    /* builder errors */
    mmg_config_init(&c);
    drift_model(&c, &m, 1, 15.0, 35.0);
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_CONFIG);
    drift_model(&c, &m, 4, 35.0, 15.0);
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_CONFIG);
    drift_model(&c, &m, 4, 25.0, 35.0);
    m.pump_depth[1] = 0.0002; /* reaches m_th = 0.00206 above ~30 °C */
    {
        unsigned char buf[2000];
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, sizeof(buf), &len), MMG_E_THRESHOLD);
        m.pump_depth[1] = 0.0;
        assert_int_equal(mmg_cal_table_build(&c, &m, buf, 10, &len), MMG_E_BUFFER);
        assert_int_equal(len, mmg_cal_table_size(4));
    }
    assert_int_equal(mmg_cal_table_build(NULL, &m, NULL, 0, &len), MMG_E_NULL);
    m.struct_size = 3;
    assert_int_equal(mmg_cal_table_build(&c, &m, NULL, 0, &len), MMG_E_STRUCT_SIZE);
    assert_int_equal(mmg_cal_table_size(1), 0);
    assert_int_equal(mmg_cal_table_size(5000), 0);
}

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v, p[1] = (unsigned char)(v >> 8), p[2] = (unsigned char)(v >> 16),
    p[3] = (unsigned char)(v >> 24);
}

static void reseal(unsigned char *b, size_t len) { put_u32(b + len - 4, mmg_crc32(b, len - 4)); }

/* Any single corrupted byte, at every position and with several patterns,
 * is refused with a calibration error, and the handle stays byte-identical. */
static void corruption_at_every_byte(void **st)
{
    static const unsigned char pats[] = {0x01, 0x80, 0xff, 0x5a};
    mmg_config c;
    mmg_cal_model m;
    unsigned char *b, *buf, *snap;
    size_t len, fp, i, k;
    mmg *h;
    (void)st;
    mmg_config_init(&c);
    drift_model(&c, &m, 2, 20.0, 30.0);
    b = build(&c, &m, &len);
    fp = mmg_footprint(&c);
    buf = aligned_alloc(MMG_ALIGNMENT, fp);
    snap = malloc(fp);
    assert_int_equal(mmg_create_in(buf, fp, &c, &h), MMG_OK);
    memcpy(snap, buf, fp);
    for (i = 0; i < len; i++)
        for (k = 0; k < sizeof(pats); k++) {
            int rc;
            b[i] ^= pats[k];
            rc = mmg_load_calibration(h, b, len);
            if (rc == MMG_OK || rc > MMG_E_CAL_MAGIC || rc < MMG_E_TEMPERATURE) {
                print_error("byte %zu ^ 0x%02x: load returned %d\n", i, pats[k], rc);
                fail();
            }
            assert_int_equal(mmg_cal_table_check(b, len, NULL), rc);
            assert_memory_equal(buf, snap, fp);
            b[i] ^= pats[k];
        }
    /* every truncation, zero length included */
    for (i = 0; i < len; i++) {
        int rc = mmg_load_calibration(h, b, i);
        assert_true(rc == MMG_E_CAL_TRUNCATED || (i >= 8 && i < 12 && rc == MMG_E_CAL_TRUNCATED));
    }
    assert_memory_equal(buf, snap, fp);
    assert_int_equal(mmg_load_calibration(h, b, len), MMG_OK);
    free(b);
    free(buf);
    free(snap);
}

/* Hand-made tables with a valid CRC but bad content get distinct codes. */
static void distinct_codes(void **st)
{
    mmg_config c;
    mmg_cal_model m;
    unsigned char *b, *x, *big;
    size_t len;
    mmg *h;
    (void)st;
    mmg_config_init(&c);
    drift_model(&c, &m, 3, 20.0, 30.0);
    b = build(&c, &m, &len);
    x = malloc(len + 64);
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
#define FRESH() memcpy(x, b, len)
    FRESH();
    x[0] = 'X';
    assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_MAGIC);
    FRESH();
    put_u32(x + 8, 2);
    reseal(x, len);
    assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_VERSION);
    FRESH();
    assert_int_equal(mmg_load_calibration(h, x, len - 1), MMG_E_CAL_TRUNCATED);
    FRESH();
    memset(x + len, 0, 64);
    assert_int_equal(mmg_load_calibration(h, x, len + 64), MMG_E_CAL_FIELD); /* trailing bytes */
    FRESH();
    x[len - 1] ^= 1;
    assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_CRC);
    FRESH();
    x[100] = 1; /* reserved byte */
    reseal(x, len);
    assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_FIELD);
    FRESH();
    { /* temperatures not increasing */
        double t = 35.0;
        memcpy(x + 128 + 128, &t, 8);
        reseal(x, len);
        assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_FIELD);
    }
    FRESH();
    { /* a stored response that is not the model's */
        double v;
        memcpy(&v, x + 128 + 8 * MMG_TP_BEATR, 8);
        v *= 1.000001;
        memcpy(x + 128 + 8 * MMG_TP_BEATR, &v, 8);
        reseal(x, len);
        assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_FIELD);
    }
    FRESH();
    { /* an unstable grid point: pump depth above threshold */
        double v = 0.003;
        memcpy(x + 128 + 8 * MMG_TP_M, &v, 8);
        reseal(x, len);
        assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_THRESHOLD);
    }
    FRESH();
    put_u32(x + 20, 4096 + 1); /* too many points, consistent length */
    put_u32(x + 16, (uint32_t)(128 + 4097 * 128 + 4));
    big = calloc(1, 128 + 4097 * 128 + 4);
    memcpy(big, x, 128);
    reseal(big, 128 + 4097 * 128 + 4);
    assert_int_equal(mmg_load_calibration(h, big, 128 + 4097 * 128 + 4), MMG_E_CAL_FIELD);
    /* a huge length claimed in the header: truncated */
    FRESH();
    put_u32(x + 16, 0xffffffffu);
    assert_int_equal(mmg_load_calibration(h, x, len), MMG_E_CAL_TRUNCATED);
    FRESH();
    assert_int_equal(mmg_load_calibration(h, x, 0), MMG_E_CAL_TRUNCATED);
    assert_int_equal(mmg_load_calibration(h, x, len), MMG_OK);
#undef FRESH
    mmg_destroy(h);
    free(big);
    free(x);
    free(b);
}

/* Interpolation between grid points: cubic Hermite of the physical
 * parameters with slopes from the local 4-point cubic, then an exact Hill
 * solve. It reproduces cubic parameter curves exactly (to rounding); for a
 * quartic curve the parameter error stays below h^4·max|f^(4)|/12 = 2·c4·h^4
 * on a grid of step h (0.98 of it measured here, worst in the end
 * intervals; stated in docs/calibration-format.md). */
static void interpolation_error(void **st)
{
    mmg_config c;
    mmg_cal_model m;
    unsigned char *b;
    size_t len;
    mmg *h;
    double T;
    int cubic;
    (void)st;
    mmg_config_init(&c);
    for (cubic = 0; cubic < 2; cubic++) {
        double hgrid = 2.5, worst = 0.0;
        drift_model(&c, &m, 9, 15.0, 35.0); /* h = 2.5 °C */
        m.f0_hz[2] = 2e-3;                   /* quadratic part */
        m.f0_hz[3] = 1e-4;                   /* cubic part: still exact */
        if (cubic) {
            /* a quartic curve as tabulated points (the polynomial model stops at dT^3) */
            static double tp[9], fp[9], qp[9], mp[9], pp[9], sp[9];
            int j;
            for (j = 0; j < 9; j++) {
                double dT = 15.0 + 2.5 * j - 25.0;
                tp[j] = 25.0 + dT;
                fp[j] = 2000 + 0.1 * dT + 2e-3 * dT * dT + 1e-4 * dT * dT * dT + 1e-5 * dT * dT * dT * dT;
                qp[j] = 1000 - 2 * dT;
                mp[j] = c.pump_depth;
                pp[j] = 0.0;
                sp[j] = 100.0;
            }
            m.npoints = 9;
            m.t_pts = tp, m.f0_pts = fp, m.q_pts = qp, m.m_pts = mp, m.phase_pts = pp, m.scale_pts = sp;
        }
        b = build(&c, &m, &len);
        assert_int_equal(mmg_create(&c, &h), MMG_OK);
        assert_int_equal(mmg_load_calibration(h, b, len), MMG_OK);
        for (T = 15.0; T <= 35.0; T += 0.37) {
            double dT = T - 25.0;
            double f0 = 2000 + 0.1 * dT + 2e-3 * dT * dT + 1e-4 * dT * dT * dT + (cubic ? 1e-5 * pow(dT, 4) : 0);
            assert_int_equal(mmg_set_temperature(h, T), MMG_OK);
            worst = fmax(worst, fabs(h->plant.p.w0 / (2 * PI) - f0));
            /* Q is linear: exact */
            CHECK_CLOSE(h->plant.p.w0 / (2 * h->plant.p.a), 1000 - 2 * dT, 1e-9);
        }
        printf("# f0 interpolation error, %s model, h = %.1f: %.3e Hz (bound %.3e)\n",
               cubic ? "quartic" : "cubic", hgrid, worst, cubic ? 2e-5 * pow(hgrid, 4) : 1e-9);
        CHECK_LE(worst, cubic ? 2e-5 * pow(hgrid, 4) : 1e-9);
        /* and the plant is Hill's at the interpolated parameters */
        {
            mmg_plant pl;
            mmg_sense p = h->plant.p;
            assert_int_equal(mmg_plant_build(&p, 0.0, 100.0, &pl), 0);
            CHECK_CLOSE(pl.g_beat.re, h->gains.g_beat.re, 0);
        }
        mmg_destroy(h);
        free(b);
    }
}

/* The sense frequency drifts 0.2 Hz over 60 s (f0 = 2000 + 0.1·(T − 25)
 * Hz, T from 25 to 27 °C). With the table and temperature updates every
 * 0.1 s the heading is unbiased (3σ); with the fixed nominal model it is
 * off by tens of degrees (DESIGN error budget: 0.2 Hz reads 58°). */
static void table_fixes_drift(void **st)
{
    const char *path = stream_path(g_argc, g_argv, "drift");
    stream_info info;
    stream_data d;
    mmg_cal_model m;
    unsigned char *b;
    size_t len, step, i;
    int with;
    double sigma_with = 0.0;
    (void)st;
    assert_non_null(path);
    assert_int_equal(stream_read(path, &info, &d), 0);
    drift_model(&info.p.dev, &m, 21, 20.0, 30.0);
    m.q[1] = 0.0;
    b = build(&info.p.dev, &m, &len);
    step = (size_t)(info.drift_step_s * info.p.dev.sample_rate_hz);
    for (with = 1; with >= 0; with--) {
        mmg *h;
        mmg_azimuth az;
        double err;
        size_t k;
        assert_int_equal(mmg_create(&info.p.dev, &h), MMG_OK);
        if (with)
            assert_int_equal(mmg_load_calibration(h, b, len), MMG_OK);
        for (i = 0, k = 0; i < info.n; i += step, k++) {
            size_t n = i + step <= info.n ? step : (size_t)info.n - i;
            if (with) /* f0 of step k is 2000 + drift·step·k: T = 25 + that/0.1 */
                assert_int_equal(
                    mmg_set_temperature(h, 25.0 + info.drift_hz_per_s * info.drift_step_s * (double)k / 0.1),
                    MMG_OK);
            mmg_feed_samples(h, d.f32 + i, n);
        }
        az.struct_size = sizeof(az);
        mmg_get_azimuth(h, &az);
        err = angle_diff(az.azimuth_rad, info.p.heading);
        printf("# drift, %s table: psi %.3f deg (true %.3f) err %+.3f deg sigma %.3f deg flags 0x%x\n",
               with ? "with" : "without", az.azimuth_rad / DEG, info.p.heading / DEG, err / DEG,
               az.sigma_rad / DEG, az.flags);
        if (with) {
            CHECK_LE(fabs(err), 3.0 * az.sigma_rad);
            sigma_with = az.sigma_rad;
        } else {
            /* biased by far more than the calibrated run's uncertainty (its
             * own σ is inflated by the misfit of the wrong model) */
            CHECK_LE(20.0 * sigma_with, fabs(err));
            CHECK_LE(3.0 * az.sigma_rad, fabs(err));
        }
        mmg_destroy(h);
    }
    free(b);
    stream_free(&d);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(builder_and_reader),   cmocka_unit_test(corruption_at_every_byte),
        cmocka_unit_test(distinct_codes),       cmocka_unit_test(interpolation_error),
        cmocka_unit_test(table_fixes_drift),
    };
    g_argc = argc;
    g_argv = argv;
    return cmocka_run_group_tests_name("table", tests, NULL, NULL);
}
