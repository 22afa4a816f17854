/* Fuzz target (b): a valid configuration, then an arbitrary program of
 * feeds (float and double, raw bytes or a synthetic gyro-like signal with
 * NaN, ±Inf, huge values and denormals sprinkled in, any chunk sizes),
 * interleaved with set_position, set_attitude, reset, get_azimuth,
 * read_output and a few calls that must fail.
 *
 * The program runs twice:
 *   A: heap handle (mmg_create), every feed as one call;
 *   B: handle in caller memory (mmg_create_in), every feed split into
 *      pseudo-random pieces, float feeds optionally converted to double.
 * Everything A and B observe (return codes, mmg_azimuth structs, ring
 * outputs) goes into a transcript; the two transcripts must be identical
 * byte for byte (memcmp): results do not depend on the chunking, the
 * sample type of equal values, or where the handle lives.
 *
 * Per call, beyond not crashing:
 *   - get_azimuth never fails, and its output is finite or explicitly
 *     flagged (fz_check_azimuth); samples and rejected match the harness's
 *     own count of what it fed;
 *   - in run B every call that fails, and every get_azimuth, leaves the
 *     handle memory byte-identical;
 *   - ring outputs are finite with increasing time stamps.
 *
 * Input layout: byte 0 = preset and run options, then op records. */
#include <float.h>

#include "fuzz_common.h"

#define MAX_SAMPLES_PER_RUN (1u << 19)
#define SYN_MAX 16384u
#define AZ_V0 (offsetof(mmg_azimuth, positions) + sizeof(unsigned))

/* Valid configurations. Presets 1–3 settle in tens of milliseconds at
 * 20 kHz, so that short programs reach the estimator and the azimuth fit. */
static void preset(int k, mmg_config *c)
{
    mmg_config_init(c);
    if (k == 0)
        return; /* the default profile */
    c->sample_rate_hz = 20000.0;
    c->sense_q = 50.0;
    c->pump_freq_hz = 4020.0;
    c->pump_depth = 0.01;
    c->position_settle_s = 0.0;
    c->target_sigma_rad = 0.5;
    if (k == 2) {
        c->method = MMG_METHOD_CENTER;
        c->output_ring = 8;
        c->decimation = 5;
        c->filter_order = 2;
        c->filter_cutoff_hz = 100.0;
    } else if (k == 3) {
        c->drive_phase_rad = 0.7;
        c->pump_phase_rad = -1.1;
        c->latitude_rad = -0.9;
        c->output_ring = 1;
        c->sense_freq_hz = 2010.0;
    }
}

typedef struct tr { /* transcript */
    unsigned char *b;
    size_t n, cap;
} tr;

static void tr_put(tr *t, const void *p, size_t n)
{
    if (!n)
        return;
    if (t->n + n > t->cap) {
        size_t nc = t->cap ? 2 * t->cap : 65536;
        while (nc < t->n + n)
            nc *= 2;
        t->b = realloc(t->b, nc);
        FZ_CHECK(t->b != NULL, "oom");
        t->cap = nc;
    }
    memcpy(t->b + t->n, p, n);
    t->n += n;
}

static void tr_code(tr *t, int rc) { tr_put(t, &rc, sizeof(rc)); }

typedef struct run {
    mmg *h;
    unsigned char *mem, *snap; /* B: the handle's memory and a copy of it */
    size_t fp;
    int b;                     /* this is run B */
    int f32_as_f64;
    uint64_t rng;              /* B: piece sizes */
    unsigned long long fed, bad, total;
    double last_t;             /* last ring time stamp since reset */
    unsigned long long dropped;
    tr t;
} run;

static void snap(run *r)
{
    if (r->b)
        memcpy(r->snap, r->mem, r->fp);
}

static void unchanged(const run *r, const char *what, int rc)
{
    if (r->b)
        FZ_CHECK(memcmp(r->snap, r->mem, r->fp) == 0, "%s (rc %d) changed the handle", what, rc);
}

static size_t piece(run *r, size_t left)
{
    uint64_t x = fz_rng(&r->rng);
    size_t k;
    switch (x & 3u) {
    case 0: k = 1; break;
    case 1: k = 1 + (size_t)((x >> 8) % 7u); break;
    case 2: k = 1 + (size_t)((x >> 8) % 300u); break;
    default: k = 1 + (size_t)((x >> 8) % 5000u); break;
    }
    return k < left ? k : left;
}

static void count(run *r, const double *xd, const float *xf, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        r->bad += (unsigned long long)fz_bad_sample(xd ? xd[i] : (double)xf[i]);
    r->fed += n;
    r->total += n;
}

static void feed32(run *r, const float *x, size_t n)
{
    int rc;
    count(r, NULL, x, n);
    if (!r->b) {
        rc = mmg_feed_samples(r->h, x, n);
        FZ_CHECK(rc == MMG_OK, "feed %zu floats: %d", n, rc);
        return;
    }
    while (n) {
        size_t k = piece(r, n), i;
        if (r->f32_as_f64) {
            double tmp[5000];
            for (i = 0; i < k; i++)
                tmp[i] = (double)x[i];
            rc = mmg_feed_samples_f64(r->h, tmp, k);
        } else {
            rc = mmg_feed_samples(r->h, x, k);
        }
        FZ_CHECK(rc == MMG_OK, "feed piece: %d", rc);
        x += k;
        n -= k;
    }
}

static void feed64(run *r, const double *x, size_t n)
{
    int rc;
    count(r, x, NULL, n);
    if (!r->b) {
        rc = mmg_feed_samples_f64(r->h, x, n);
        FZ_CHECK(rc == MMG_OK, "feed %zu doubles: %d", n, rc);
        return;
    }
    while (n) {
        size_t k = piece(r, n);
        rc = mmg_feed_samples_f64(r->h, x, k);
        FZ_CHECK(rc == MMG_OK, "feed piece: %d", rc);
        x += k;
        n -= k;
    }
}

static const double dspecial[] = {(double)NAN, (double)INFINITY, -(double)INFINITY, DBL_MAX, -DBL_MAX,
                                  1e-310, -1e-310, DBL_TRUE_MIN, DBL_MIN, 0.0, -0.0, 1e30, -1e30,
                                  1.0000000000000002e30, 1e29, 1e-300};
static const float fspecial[] = {NAN, INFINITY, -INFINITY, FLT_MAX, -FLT_MAX, 1e-40f, -1e-40f,
                                 FLT_TRUE_MIN, FLT_MIN, 0.0f, -0.0f, 1e30f, 9.9e29f, -1e30f, 1e-38f};
#define NDS (sizeof(dspecial) / sizeof(dspecial[0]))
#define NFS (sizeof(fspecial) / sizeof(fspecial[0]))

/* A carrier at the drive frequency whose in-phase and quadrature parts
 * beat at Δ (what a pumped gyro's sense pickoff looks like), plus noise,
 * by exact-enough rotations; deterministic, so both runs see the same bits. */
static void synth(const mmg_config *c, fz *f, double *xd, float *xf, size_t n)
{
    double amp = ldexp(1.0, (int)(int8_t)fz_u8(f) / 8);
    double beat = (double)fz_u8(f) / 255.0, noise = (double)fz_u8(f) / 64.0;
    unsigned dens = fz_u8(f); /* special values per 4096 samples */
    uint64_t seed = fz_u64(f);
    double w = FZ_TWO_PI * c->drive_freq_hz / c->sample_rate_hz;
    double wb = FZ_TWO_PI * (c->pump_freq_hz - 2.0 * c->drive_freq_hz) / c->sample_rate_hz;
    size_t i;
    for (i = 0; i < n; i++) {
        double t = (double)i;
        double env_i = 1.0 + beat * cos(wb * t), env_q = 0.3 + beat * sin(wb * t);
        double nz = ((double)(fz_rng(&seed) >> 11) * 0x1p-53 - 0.5) * noise;
        double v = amp * (env_i * sin(w * t) + env_q * cos(w * t) + nz);
        if (xd)
            xd[i] = v;
        else
            xf[i] = (float)v;
    }
    if (dens) {
        size_t m = n * dens / 4096u + 1u;
        for (i = 0; i < m; i++) {
            uint64_t x = fz_rng(&seed);
            size_t at = (size_t)(x % n);
            if (xd)
                xd[at] = dspecial[(x >> 40) % NDS];
            else
                xf[at] = fspecial[(x >> 40) % NFS];
        }
    }
}

static void get_az(run *r)
{
    mmg_azimuth a;
    int rc;
    snap(r);
    memset(&a, 0, sizeof(a));
    a.struct_size = sizeof(a);
    rc = mmg_get_azimuth(r->h, &a);
    FZ_CHECK(rc == MMG_OK, "get_azimuth after a successful create returned %d", rc);
    unchanged(r, "get_azimuth", rc);
    fz_check_azimuth(&a, r->fed, r->bad);
    tr_put(&r->t, &a, sizeof(a));
}

static double pick_angle(fz *f)
{
    static const double angles[] = {0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469,
                                    0.7853981633974483, -1.5707963267948966, 6.283185307179586, 1e-10,
                                    1e3, -1e3, 1.0000000000000002e3, (double)NAN, (double)INFINITY,
                                    2.0, 0.3, -0.3};
    unsigned k = fz_u8(f);
    if (k >= 240)
        return fz_f64(f);
    return angles[k % (sizeof(angles) / sizeof(angles[0]))];
}

static double pick_tilt(fz *f)
{
    static const double tilts[] = {0.0, 0.01, -0.01, 0.1, -0.1, 1.5, -1.5, 1.5707963267948966,
                                   -1.5707963267948966, 1.5707963267948963, (double)NAN, 5e-5};
    unsigned k = fz_u8(f);
    if (k >= 240)
        return fz_f64(f);
    return tilts[k % (sizeof(tilts) / sizeof(tilts[0]))];
}

static void program(run *r, const mmg_config *c, const uint8_t *data, size_t size, double *xd, float *xf)
{
    fz f = {data, size};
    int ops = 0, rc;
    while (f.n && ops++ < 400 && r->total < MAX_SAMPLES_PER_RUN) {
        unsigned op = fz_u8(&f);
        switch (op % 12u) {
        case 0: { /* raw floats from the input */
            size_t n = fz_u8(&f), i;
            for (i = 0; i < n; i++)
                xf[i] = fz_f32(&f);
            feed32(r, xf, n);
            break;
        }
        case 1: { /* raw doubles from the input */
            size_t n = fz_u8(&f), i;
            for (i = 0; i < n; i++)
                xd[i] = fz_f64(&f);
            feed64(r, xd, n);
            break;
        }
        case 2:
        case 3: { /* synthetic signal, 16 .. 16384 samples */
            size_t n = ((size_t)fz_u16(&f) % (SYN_MAX / 16u) + 1u) * 16u;
            if (op & 0x80) {
                synth(c, &f, xd, NULL, n);
                feed64(r, xd, n);
            } else {
                synth(c, &f, NULL, xf, n);
                feed32(r, xf, n);
            }
            break;
        }
        case 4: {
            double b = pick_angle(&f);
            snap(r);
            rc = mmg_set_position(r->h, b);
            FZ_CHECK(rc == MMG_OK || rc == MMG_E_RANGE || rc == MMG_E_POSITIONS, "set_position %d", rc);
            FZ_CHECK((rc == MMG_E_RANGE) == (!isfinite(b) || fabs(b) > 1e3), "set_position(%g): %d", b, rc);
            if (rc != MMG_OK)
                unchanged(r, "set_position", rc);
            tr_code(&r->t, rc);
            break;
        }
        case 5: {
            double ro = pick_tilt(&f), pi = pick_tilt(&f);
            int range = !(fabs(ro) < 1.5707963267948966) || !(fabs(pi) < 1.5707963267948966);
            snap(r);
            rc = mmg_set_attitude(r->h, ro, pi);
            FZ_CHECK(rc == MMG_OK || rc == MMG_E_RANGE || rc == MMG_E_POSITIONS, "set_attitude %d", rc);
            FZ_CHECK((rc == MMG_E_RANGE) == range, "set_attitude(%g, %g): %d", ro, pi, rc);
            if (rc != MMG_OK)
                unchanged(r, "set_attitude", rc);
            tr_code(&r->t, rc);
            break;
        }
        case 6:
            rc = mmg_reset(r->h);
            FZ_CHECK(rc == MMG_OK, "reset %d", rc);
            r->fed = r->bad = 0;
            r->last_t = -1.0;
            r->dropped = 0;
            break;
        case 7:
        case 8:
            get_az(r);
            break;
        case 9: { /* ring */
            mmg_output o[16];
            size_t cap = fz_u8(&f) % 17u, got = 99, i;
            unsigned long long d;
            rc = mmg_read_output(r->h, o, cap, &got);
            FZ_CHECK(rc == MMG_OK && got <= cap && (c->output_ring > 0 || got == 0),
                     "read_output rc %d got %zu cap %zu", rc, got, cap);
            for (i = 0; i < got; i++) {
                FZ_CHECK(isfinite(o[i].t_s) && isfinite(o[i].z_re) && isfinite(o[i].z_im) &&
                             isfinite(o[i].beta_rad),
                         "ring output %zu not finite", i);
                FZ_CHECK(o[i].t_s > r->last_t, "ring time %g after %g", o[i].t_s, r->last_t);
                r->last_t = o[i].t_s;
            }
            d = mmg_output_dropped(r->h);
            FZ_CHECK(d >= r->dropped, "dropped count went back");
            r->dropped = d;
            tr_put(&r->t, o, got * sizeof(o[0]));
            tr_put(&r->t, &d, sizeof(d));
            break;
        }
        case 10: { /* calls that must fail and change nothing */
            mmg_azimuth a;
            size_t got;
            unsigned char junk[200];
            memset(junk, fz_u8(&f), sizeof(junk));
            snap(r);
            FZ_CHECK(mmg_feed_samples(r->h, NULL, 3) == MMG_E_NULL, "feed NULL");
            FZ_CHECK(mmg_feed_samples_f64(r->h, NULL, 3) == MMG_E_NULL, "feed NULL");
            FZ_CHECK(mmg_set_temperature(r->h, 25.0) == MMG_E_NO_CALIBRATION, "temperature");
            FZ_CHECK(mmg_set_temperature(r->h, (double)NAN) == MMG_E_RANGE, "temperature NaN");
            rc = mmg_load_calibration(r->h, junk, sizeof(junk));
            FZ_CHECK(rc <= MMG_E_CAL_MAGIC && rc >= MMG_E_TEMPERATURE, "junk table: %d", rc);
            FZ_CHECK(mmg_read_output(r->h, NULL, 2, &got) == MMG_E_NULL, "read_output NULL");
            a.struct_size = fz_u8(&f);
            {
                size_t sz = a.struct_size;
                int known = sz == AZ_V0 || sz == sizeof(a);
                FZ_CHECK(mmg_get_azimuth(r->h, &a) == (known ? MMG_OK : MMG_E_STRUCT_SIZE),
                         "get_azimuth with struct_size %zu", sz);
            }
            unchanged(r, "failing calls", rc);
            break;
        }
        default: { /* the old azimuth layout: the pinned prefix, and nothing past it */
            mmg_azimuth full;
            unsigned char *old = malloc(AZ_V0); /* exactly the old size: ASan sees a write past it */
            size_t sz = AZ_V0;
            FZ_CHECK(old != NULL, "oom");
            memset(&full, 0, sizeof(full));
            full.struct_size = sizeof(full);
            memset(old, 0, AZ_V0);
            memcpy(old, &sz, sizeof(sz));
            FZ_CHECK(mmg_get_azimuth(r->h, (mmg_azimuth *)(void *)old) == MMG_OK &&
                         mmg_get_azimuth(r->h, &full) == MMG_OK,
                     "get_azimuth");
            FZ_CHECK(memcmp(old + sizeof(size_t), (unsigned char *)&full + sizeof(size_t),
                            AZ_V0 - sizeof(size_t)) == 0,
                     "old layout differs from the full one's prefix");
            free(old);
            break;
        }
        }
    }
    get_az(r);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    mmg_config c;
    run a, b;
    double *xd;
    float *xf;
    unsigned hdr;
    uint64_t h = 1469598103934665603u;
    size_t i;

    if (size < 1)
        return 0;
    hdr = data[0];
    preset((int)(hdr & 3u), &c);
    for (i = 0; i < size; i++) /* FNV-1a of the input seeds B's chunking */
        h = (h ^ data[i]) * 1099511628211u;

    memset(&a, 0, sizeof(a));
    memset(&b, 0, sizeof(b));
    a.last_t = b.last_t = -1.0;
    FZ_CHECK(mmg_create(&c, &a.h) == MMG_OK, "create preset %u", hdr & 3u);
    b.b = 1;
    b.f32_as_f64 = (hdr >> 2) & 1;
    b.rng = h;
    b.fp = mmg_footprint(&c);
    b.mem = aligned_alloc(MMG_ALIGNMENT, b.fp);
    b.snap = malloc(b.fp);
    xd = malloc(SYN_MAX * sizeof(double));
    xf = malloc(SYN_MAX * sizeof(float));
    FZ_CHECK(b.mem && b.snap && xd && xf, "oom");
    /* the ring part is written only as outputs arrive: define it, so that
     * the handle comparisons read defined bytes (valgrind) */
    memset(b.mem, 0, b.fp);
    FZ_CHECK(mmg_create_in(b.mem, b.fp, &c, &b.h) == MMG_OK, "create_in");

    program(&a, &c, data + 1, size - 1, xd, xf);
    program(&b, &c, data + 1, size - 1, xd, xf);

    FZ_CHECK(a.total == b.total, "runs fed %llu and %llu samples", a.total, b.total);
    if (a.t.n != b.t.n || memcmp(a.t.b, b.t.b, a.t.n) != 0) {
        size_t k = 0, n = a.t.n < b.t.n ? a.t.n : b.t.n;
        while (k < n && a.t.b[k] == b.t.b[k])
            k++;
        FZ_CHECK(0, "chunked run differs from the one-call run: transcripts %zu / %zu bytes, first "
                    "difference at byte %zu (mmg_azimuth is %zu bytes)",
                 a.t.n, b.t.n, k, sizeof(mmg_azimuth));
    }
    mmg_destroy(a.h);
    mmg_destroy(b.h);
    free(a.t.b);
    free(b.t.b);
    free(b.mem);
    free(b.snap);
    free(xd);
    free(xf);
    return 0;
}
