/* Fuzz target (c): the calibration-table reader, through
 * mmg_cal_table_check, mmg_cal_table_point, mmg_load_calibration and, on a
 * table that loads, mmg_set_temperature over its axis and a short stream.
 *
 * Input: byte 0 = options, the rest is the table.
 *   bit 0: recompute the CRC-32 after the fuzzer's edits, and
 *   bit 1: make the length and point-count fields agree with the input,
 *          so that mutations get past the format checks to the field,
 *          model and interpolation code behind them;
 *   bit 2: the handle uses the second configuration (TBL_CFG1) instead of
 *          the default profile (the corpus has tables for both);
 *   bits 3–7: seed of the temperatures tried.
 *
 * Invariants beyond not crashing:
 *   - documented codes only; check and load agree (a format error is the
 *     same code from both; a table that loads also passes the check);
 *   - a rejected table leaves the handle byte-identical (it lives in a
 *     caller buffer made by mmg_create_in, compared with memcmp), before
 *     and after a successful load;
 *   - a rejected temperature leaves the handle byte-identical; one inside
 *     the axis is never MMG_E_TEMPERATURE, one outside always is;
 *   - decoded points are finite with increasing temperatures, and
 *     get_azimuth works and reports MMG_FLAG_CALIBRATED after a load. */
#include "fuzz_common.h"
#include "fuzz_table_cfg.h"
#include "mmg/cal.h"

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

/* CRC-32 (IEEE 802.3), written out again rather than borrowed from lib/. */
static uint32_t crc32(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

static int format_error(int rc)
{
    return rc == MMG_E_CAL_MAGIC || rc == MMG_E_CAL_VERSION || rc == MMG_E_CAL_TRUNCATED ||
           rc == MMG_E_CAL_CRC;
}

static int table_code(int rc)
{
    return rc == MMG_OK || (rc <= MMG_E_CAL_MAGIC && rc >= MMG_E_CAL_MISMATCH) || rc == MMG_E_THRESHOLD;
}

typedef struct hbuf {
    unsigned char *mem, *snap;
    size_t fp;
    mmg *h;
} hbuf;

static void try_temperature(hbuf *hb, double t, double tmin, double tmax)
{
    int rc;
    memcpy(hb->snap, hb->mem, hb->fp);
    rc = mmg_set_temperature(hb->h, t);
    FZ_CHECK(rc == MMG_OK || rc == MMG_E_TEMPERATURE || rc == MMG_E_RANGE || rc == MMG_E_CAL_FIELD ||
                 rc == MMG_E_THRESHOLD || rc == MMG_E_NUMERIC,
             "set_temperature(%.17g): %d", t, rc);
    if (!isfinite(t))
        FZ_CHECK(rc == MMG_E_RANGE, "set_temperature(%g): %d", t, rc);
    else if (t >= tmin && t <= tmax)
        FZ_CHECK(rc != MMG_E_TEMPERATURE, "%.17g inside [%.17g, %.17g] refused", t, tmin, tmax);
    else
        FZ_CHECK(rc == MMG_E_TEMPERATURE, "%.17g outside [%.17g, %.17g]: %d", t, tmin, tmax, rc);
    if (rc != MMG_OK)
        FZ_CHECK(memcmp(hb->snap, hb->mem, hb->fp) == 0, "rejected temperature %.17g (rc %d) changed the handle", t, rc);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    unsigned flags;
    unsigned char *b, *b2;
    size_t len, i;
    mmg_config c;
    mmg_cal_table_info info;
    hbuf hb;
    int rc_check, rc_load, rc;
    uint64_t seed;

    if (size < 1)
        return 0;
    flags = data[0];
    len = size - 1;
    b = malloc(len ? len : 1u); /* exactly len bytes: ASan sees any read past the table */
    FZ_CHECK(b != NULL, "oom");
    memcpy(b, data + 1, len);
    if ((flags & 2u) && len >= 132u) {
        put_u32(b + 16, (uint32_t)len);
        if ((len - 132u) % 128u == 0)
            put_u32(b + 20, (uint32_t)((len - 132u) / 128u));
    }
    if ((flags & 1u) && len >= 4u)
        put_u32(b + len - 4, crc32(b, len - 4));

    /* offline check */
    info.struct_size = sizeof(info);
    rc_check = mmg_cal_table_check(b, len, &info);
    FZ_CHECK(table_code(rc_check), "table_check: %d", rc_check);
    FZ_CHECK(mmg_cal_table_check(b, len, NULL) == rc_check, "table_check without info disagrees");
    info.struct_size = sizeof(info) - 8;
    FZ_CHECK(mmg_cal_table_check(b, len, &info) == MMG_E_STRUCT_SIZE, "info struct_size not checked");
    info.struct_size = sizeof(info);
    if (rc_check == MMG_OK) {
        mmg_cal_point pt;
        double prev = -(double)INFINITY;
        rc = mmg_cal_table_check(b, len, &info);
        FZ_CHECK(rc == MMG_OK && info.points >= 2 && info.t_min < info.t_max && isfinite(info.t_ref),
                 "info: %u points [%g, %g]", info.points, info.t_min, info.t_max);
        for (i = 0; i < info.points && i < 64; i++) {
            pt.struct_size = sizeof(pt);
            rc = mmg_cal_table_point(b, len, (unsigned)i, &pt);
            FZ_CHECK(rc == MMG_OK, "point %zu: %d", i, rc);
            FZ_CHECK(isfinite(pt.t_celsius) && pt.t_celsius > prev && isfinite(pt.f0_hz) &&
                         isfinite(pt.beat_r[0]) && isfinite(pt.floquet_max) && pt.floquet_max < 1.0,
                     "point %zu: t %g f0 %g mu %g", i, pt.t_celsius, pt.f0_hz, pt.floquet_max);
            prev = pt.t_celsius;
        }
        pt.struct_size = sizeof(pt);
        FZ_CHECK(mmg_cal_table_point(b, len, info.points, &pt) == MMG_E_RANGE, "point past the end");
    }

    /* runtime load into a caller-memory handle */
    tbl_cfg((flags >> 2) & 1u, &c);
    hb.fp = mmg_footprint(&c);
    hb.mem = aligned_alloc(MMG_ALIGNMENT, hb.fp);
    hb.snap = malloc(hb.fp);
    FZ_CHECK(hb.mem && hb.snap, "oom");
    memset(hb.mem, 0, hb.fp); /* defined bytes for the comparisons (valgrind) */
    FZ_CHECK(mmg_create_in(hb.mem, hb.fp, &c, &hb.h) == MMG_OK, "create_in");
    memcpy(hb.snap, hb.mem, hb.fp);
    rc_load = mmg_load_calibration(hb.h, b, len);
    FZ_CHECK(table_code(rc_load), "load: %d", rc_load);
    if (format_error(rc_check) || format_error(rc_load))
        FZ_CHECK(rc_load == rc_check, "format error: load %d, check %d", rc_load, rc_check);
    if (rc_load == MMG_OK)
        FZ_CHECK(rc_check == MMG_OK, "loads, but check says %d", rc_check);
    else
        FZ_CHECK(memcmp(hb.snap, hb.mem, hb.fp) == 0, "rejected table (rc %d) changed the handle", rc_load);

    if (rc_load == MMG_OK) {
        mmg_azimuth a;
        float x[3000];
        double lo = info.t_min, hi = info.t_max;
        int k;
        seed = (uint64_t)(flags >> 3) * 0x9e3779b97f4a7c15u + len;
        memset(&a, 0, sizeof(a));
        a.struct_size = sizeof(a);
        FZ_CHECK(mmg_get_azimuth(hb.h, &a) == MMG_OK && (a.flags & MMG_FLAG_CALIBRATED), "calibrated flag");
        try_temperature(&hb, lo, lo, hi);
        try_temperature(&hb, hi, lo, hi);
        try_temperature(&hb, info.t_ref, lo, hi);
        try_temperature(&hb, nextafter(hi, (double)INFINITY), lo, hi);
        try_temperature(&hb, nextafter(lo, -(double)INFINITY), lo, hi);
        try_temperature(&hb, (double)NAN, lo, hi);
        try_temperature(&hb, -(double)INFINITY, lo, hi);
        for (k = 0; k < 6; k++) {
            double u = (double)(fz_rng(&seed) >> 11) * 0x1p-53, t = lo + u * (hi - lo);
            if (!(t >= lo && t <= hi))
                t = lo;
            try_temperature(&hb, t, lo, hi);
        }
        for (i = 0; i < 3000; i++)
            x[i] = (float)(0.3 * sin(0.125 * (double)i) + 0.05 * (double)(fz_rng(&seed) >> 40) * 0x1p-24);
        FZ_CHECK(mmg_feed_samples(hb.h, x, 3000) == MMG_OK, "feed");
        FZ_CHECK(mmg_get_azimuth(hb.h, &a) == MMG_OK && (a.flags & MMG_FLAG_CALIBRATED), "after feed");
        fz_check_azimuth(&a, 3000, 0);

        /* a corrupt table offered to a calibrated handle changes nothing */
        b2 = malloc(len);
        FZ_CHECK(b2 != NULL, "oom");
        memcpy(b2, b, len);
        b2[(size_t)(fz_rng(&seed) % len)] ^= (unsigned char)(1u << (fz_rng(&seed) & 7u));
        memcpy(hb.snap, hb.mem, hb.fp);
        rc = mmg_load_calibration(hb.h, b2, len);
        FZ_CHECK(rc != MMG_OK, "a table with a flipped bit loaded");
        FZ_CHECK(memcmp(hb.snap, hb.mem, hb.fp) == 0, "rejected table (rc %d) changed a calibrated handle", rc);
        free(b2);
    }
    mmg_destroy(hb.h);
    free(hb.mem);
    free(hb.snap);
    free(b); /* the handle referenced b: freed only after its last use */
    return 0;
}
