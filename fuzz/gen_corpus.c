/* Writes the seed corpora of the fuzz targets (fuzz/corpus/<target>/).
 *   gen_corpus OUTDIR      (creates OUTDIR/config, OUTDIR/stream, OUTDIR/table)
 * The seeds follow the input layouts documented at the top of each
 * fuzz_<target>.c; the calibration tables are real ones made by
 * mmg_cal_table_build, plus a few broken variants. Regenerate with
 * `ninja -C build fuzz-corpus` after changing a harness's input layout,
 * and commit the result. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_table_cfg.h"
#include "mmg/cal.h"
#include "mmg/mmg.h"
#ifdef MMG_FUZZ_HAVE_REC
#include "recording.h"
#endif

typedef struct out {
    unsigned char b[8192];
    size_t n;
} out;

static void u8(out *o, unsigned v) { o->b[o->n++] = (unsigned char)v; }
static void u16(out *o, unsigned v)
{
    u8(o, v & 0xffu);
    u8(o, (v >> 8) & 0xffu);
}
static void u32(out *o, uint32_t v)
{
    u16(o, v & 0xffffu);
    u16(o, v >> 16);
}
static void u64(out *o, uint64_t v)
{
    u32(o, (uint32_t)v);
    u32(o, (uint32_t)(v >> 32));
}
static void f64(out *o, double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof(u));
    u64(o, u);
}
static void f32(out *o, float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof(u));
    u32(o, u);
}
static void bytes(out *o, const void *p, size_t n)
{
    if (n)
        memcpy(o->b + o->n, p, n);
    o->n += n;
}

static const char *g_root;

static void save(const char *target, const char *name, const out *o)
{
    char path[1024];
    FILE *f;
    snprintf(path, sizeof(path), "%s/%s/%s", g_root, target, name);
    f = fopen(path, "wb");
    if (!f || fwrite(o->b, 1, o->n, f) != o->n || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(1);
    }
}

/* ---- config: mode byte, then edit records (sel, kind, value) ---------- */
enum { F_FS, F_DRIVE, F_DPHASE, F_SENSE, F_Q, F_PUMP, F_DEPTH, F_PPHASE, F_SCALE, F_LAT, F_TARGET,
       F_SETTLE, F_CUTOFF, F_METHOD, F_ORDER, F_DECIM, F_RING, F_SIZE };

static void set_f64(out *o, int field, double v)
{
    u8(o, (unsigned)field);
    u8(o, 0); /* kind 0: raw double */
    f64(o, v);
}

static void set_int(out *o, int field, int v)
{
    u8(o, (unsigned)field);
    u8(o, 0); /* kind 0: raw int32 */
    u32(o, (uint32_t)v);
}

static void config_seeds(void)
{
    out o;
    mmg_config c;
    mmg_config_init(&c);

    o.n = 0; /* the default profile, message capacity 90 */
    u8(&o, 10u << 3);
    save("config", "default", &o);

    o.n = 0; /* the pinned old layout */
    u8(&o, (31u << 3) | 2u | 4u);
    save("config", "old_layout", &o);

    o.n = 0; /* raw overlay of the default struct */
    u8(&o, 1u | (5u << 3));
    bytes(&o, &c, sizeof(c));
    save("config", "raw_default", &o);

    o.n = 0; /* the largest ring, a coarse explicit decimation */
    u8(&o, 20u << 3);
    set_int(&o, F_RING, 1 << 20);
    set_int(&o, F_DECIM, 7);
    save("config", "ring_max", &o);

    o.n = 0; /* CENTER allows pump depth 0 */
    u8(&o, 3u << 3);
    set_int(&o, F_METHOD, MMG_METHOD_CENTER);
    set_f64(&o, F_DEPTH, 0.0);
    save("config", "center_unpumped", &o);

    o.n = 0; /* f_s exactly 4 x drive (kind 5: 32/8 of the drive frequency) */
    u8(&o, 8u << 3);
    u8(&o, F_FS);
    u8(&o, 5);
    u8(&o, F_DRIVE);
    u8(&o, 32);
    save("config", "fs_4x_drive", &o);

    o.n = 0; /* pump depth just below the threshold m_th = 0.00206 */
    u8(&o, 8u << 3);
    set_f64(&o, F_DEPTH, 0.00205);
    save("config", "near_threshold", &o);

    o.n = 0; /* explicit filter */
    u8(&o, 8u << 3);
    set_f64(&o, F_CUTOFF, 100.0);
    set_int(&o, F_ORDER, 8);
    set_int(&o, F_DECIM, 10);
    save("config", "filter_explicit", &o);

    o.n = 0; /* invalid: NaN latitude (kind 1: special 0 = NaN) */
    u8(&o, 30u << 3);
    u8(&o, F_LAT);
    u8(&o, 1);
    u8(&o, 0);
    save("config", "lat_nan", &o);

    o.n = 0; /* invalid: a larger, unknown struct */
    u8(&o, 30u << 3);
    u8(&o, F_SIZE);
    u8(&o, 5); /* sizes[5] = sizeof + 8 */
    save("config", "struct_too_big", &o);

    o.n = 0; /* the fast-settling profile of the stream target */
    u8(&o, 12u << 3);
    set_f64(&o, F_FS, 20000.0);
    set_f64(&o, F_Q, 50.0);
    set_f64(&o, F_PUMP, 4020.0);
    set_f64(&o, F_DEPTH, 0.01);
    set_f64(&o, F_SETTLE, 0.0);
    save("config", "fast", &o);

    o.n = 0; /* above threshold */
    u8(&o, 30u << 3);
    set_f64(&o, F_DEPTH, 0.003);
    save("config", "above_threshold", &o);
}

/* ---- stream: header byte, then ops --------------------------------------- */
static void synth(out *o, unsigned n16, int f64_, int amp, unsigned beat, unsigned noise,
                  unsigned dens, uint64_t seed)
{
    u8(o, f64_ ? 0x82u : 0x02u);
    u16(o, n16 - 1u); /* n = n16·16 samples, n16 <= 1024 */
    u8(o, (unsigned)(amp & 0xff));
    u8(o, beat);
    u8(o, noise);
    u8(o, dens);
    u64(o, seed);
}
#define OP_POS 4u
#define OP_ATT 5u
#define OP_RESET 6u
#define OP_GET 7u
#define OP_RING 9u
#define OP_FAIL 10u
#define OP_OLD 11u

static void stream_seeds(void)
{
    out o;
    int k;

    o.n = 0; /* fast profile: settle, estimate, second position */
    u8(&o, 1);
    synth(&o, 512, 0, 0, 128, 16, 0, 1);
    u8(&o, OP_GET);
    synth(&o, 1024, 0, 0, 128, 16, 0, 2);
    u8(&o, OP_GET);
    u8(&o, OP_POS);
    u8(&o, 1); /* π/2 */
    synth(&o, 1024, 0, 0, 128, 16, 0, 3);
    u8(&o, OP_GET);
    u8(&o, OP_OLD);
    save("stream", "two_positions", &o);

    o.n = 0; /* CENTER with a ring, doubles with sprinkled specials, attitude, reset */
    u8(&o, 2);
    synth(&o, 256, 1, 8, 200, 8, 20, 4);
    u8(&o, OP_RING);
    u8(&o, 16);
    u8(&o, OP_GET);
    u8(&o, OP_ATT);
    u8(&o, 1);
    u8(&o, 2);
    synth(&o, 1024, 1, 8, 200, 8, 0, 5);
    u8(&o, OP_RING);
    u8(&o, 5);
    u8(&o, OP_RESET);
    synth(&o, 1024, 0, -8, 200, 8, 3, 6);
    u8(&o, OP_GET);
    save("stream", "ring_reset", &o);

    o.n = 0; /* raw samples with NaN/Inf/denormal bit patterns, failing calls */
    u8(&o, 3);
    u8(&o, 0);
    u8(&o, 6);
    f32(&o, 1.0f);
    f32(&o, (float)NAN);
    f32(&o, (float)INFINITY);
    f32(&o, 1e-40f);
    f32(&o, -0.0f);
    f32(&o, 3e38f);
    u8(&o, 1);
    u8(&o, 5);
    f64(&o, 1e-310);
    f64(&o, (double)NAN);
    f64(&o, -(double)INFINITY);
    f64(&o, 1e30);
    f64(&o, 1.0000000000000002e30);
    u8(&o, OP_FAIL);
    u8(&o, 0x5a);
    u8(&o, 100); /* the old azimuth size: accepted */
    synth(&o, 1024, 0, 0, 100, 30, 100, 7);
    u8(&o, OP_GET);
    save("stream", "specials", &o);

    o.n = 0; /* eight positions, then a ninth (MMG_E_POSITIONS) and bad angles */
    u8(&o, 1 | 4); /* run B feeds the floats as doubles */
    for (k = 0; k < 9; k++) {
        /* angle table indices of 0, π/2, π, 3π/2, π/4, 1e3, 2, 0.3, then −0.3 */
        static const unsigned distinct[9] = {0, 1, 2, 3, 4, 8, 13, 14, 15};
        u8(&o, OP_POS);
        u8(&o, distinct[k]);
        synth(&o, 600, 0, 0, 128, 16, 0, (uint64_t)(10 + k));
        u8(&o, OP_GET);
    }
    u8(&o, OP_POS);
    u8(&o, 11); /* NaN */
    u8(&o, OP_POS);
    u8(&o, 10); /* 1e3 + ulp */
    u8(&o, OP_ATT);
    u8(&o, 7); /* π/2: out of range */
    u8(&o, 0);
    save("stream", "positions", &o);

    o.n = 0; /* the default profile: still settling after 0.66 s */
    u8(&o, 0);
    for (k = 0; k < 4; k++)
        synth(&o, 1024, 0, 0, 128, 16, 0, (uint64_t)(20 + k));
    u8(&o, OP_GET);
    save("stream", "default_settling", &o);
}

/* ---- table: option byte, then the table --------------------------------- */
static void table_seed(const char *name, unsigned flags, const unsigned char *t, size_t len)
{
    out o;
    o.n = 0;
    u8(&o, flags);
    bytes(&o, t, len);
    save("table", name, &o);
}

static unsigned char *build(const mmg_config *c, const mmg_cal_model *m, size_t *len)
{
    unsigned char *b;
    if (mmg_cal_table_build(c, m, NULL, 0, len) != MMG_OK || !(b = malloc(*len)) ||
        mmg_cal_table_build(c, m, b, *len, len) != MMG_OK) {
        fprintf(stderr, "mmg_cal_table_build failed\n");
        exit(1);
    }
    return b;
}

static void table_seeds(void)
{
    mmg_config c0, c1;
    mmg_cal_model m;
    unsigned char *b;
    size_t len;
    tbl_cfg(0, &c0);
    tbl_cfg(1, &c1);

    mmg_cal_model_init(&c0, &m); /* constant model, 2 points over −40 .. 85 °C */
    b = build(&c0, &m, &len);
    table_seed("const_2pt", 0, b, len);
    table_seed("const_2pt_truncated", 0, b, 100);
    {
        unsigned char *x = malloc(len);
        memcpy(x, b, len);
        x[0] = 'X';
        table_seed("bad_magic", 0, x, len);
        free(x);
    }
    free(b);

    mmg_cal_model_init(&c0, &m); /* drift: f0 +0.1 Hz/°C, Q −2/°C, 11 points over 15 .. 35 °C */
    m.f0_hz[1] = 0.1;
    m.q[1] = -2.0;
    m.t_min = 15.0;
    m.t_max = 35.0;
    m.grid = 11;
    b = build(&c0, &m, &len);
    table_seed("drift_11pt", 7u << 3, b, len);
    b[len - 1] ^= 0x40;
    table_seed("drift_11pt_badcrc", 0, b, len);
    b[len - 1] ^= 0x40;
    {
        /* temperature of point 3 moved: the response columns still match, so
         * with the CRC resealed (option bit 0) it loads with an uneven grid */
        double t = 20.5;
        memcpy(b + 128 + 3 * 128, &t, 8);
        table_seed("drift_11pt_uneven_reseal", 1u | (3u << 3), b, len);
    }
    free(b);

    {
        static const double tp[4] = {0.0, 10.0, 25.0, 50.0}, fp[4] = {1999.0, 1999.6, 2000.0, 2001.0},
                            qp[4] = {1100.0, 1050.0, 1000.0, 900.0}, mp[4] = {0.001, 0.001, 0.001, 0.0011},
                            pp[4] = {0.0, 0.01, 0.0, -0.01}, sp[4] = {100.0, 100.5, 100.0, 99.0};
        mmg_cal_model_init(&c0, &m);
        m.npoints = 4;
        m.t_pts = tp, m.f0_pts = fp, m.q_pts = qp, m.m_pts = mp, m.phase_pts = pp, m.scale_pts = sp;
        m.t_ref = 25.0;
        b = build(&c0, &m, &len);
        table_seed("tabulated_4pt", 1u | 2u | (11u << 3), b, len);
        free(b);
    }

    mmg_cal_model_init(&c1, &m); /* for the second configuration, 3 points */
    m.grid = 3;
    m.t_min = -10.0;
    m.t_max = 60.0;
    m.pump_depth[1] = 1e-6;
    b = build(&c1, &m, &len);
    table_seed("cfg1_3pt", 4u | (5u << 3), b, len);
    table_seed("cfg1_3pt_mismatch", 0, b, len); /* offered to the default-profile handle */
    free(b);

    table_seed("empty", 0, NULL, 0);
}

#ifdef MMG_FUZZ_HAVE_REC
/* ---- sidecar: the JSON text itself -------------------------------------- */
static void sidecar_file(const char *name, const mmg_rec_sidecar *sc, size_t cut)
{
    out o;
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f || mmg_rec_write_sidecar(f, sc) != 0 || fclose(f) != 0 || len > sizeof(o.b)) {
        fprintf(stderr, "cannot write the sidecar %s\n", name);
        exit(1);
    }
    o.n = 0;
    bytes(&o, text, cut && cut < len ? cut : len);
    save("sidecar", name, &o);
    free(text);
}

static void sidecar_text(const char *name, const char *text)
{
    out o;
    o.n = 0;
    bytes(&o, text, strlen(text));
    save("sidecar", name, &o);
}

static void sidecar_seeds(void)
{
    mmg_rec_sidecar *sc = malloc(sizeof(*sc));
    if (!sc)
        exit(1);
    mmg_rec_sidecar_init(sc);
    strcpy(sc->data, "run.f32");
    sc->samples = 600000;
    sidecar_file("default", sc, 0);

    /* a simulated four-position run with truth, CSV, escapes in the strings */
    sc->encoding = MMG_REC_CSV;
    strcpy(sc->data, "dir/run \"one\".csv");
    strcpy(sc->generator, "mmg-sim 0.1.0");
    strcpy(sc->comment, "tab\there, newline\nthere, caf\xc3\xa9, \x01");
    sc->samples = 12000000;
    sc->nevents = 4;
    {
        int k;
        for (k = 0; k < 4; k++) {
            sc->events[k].index = (unsigned long long)k * 3000000u;
            sc->events[k].beta_rad = 1.5707963267948966 * k;
            sc->events[k].roll_rad = k == 2 ? 0.01 : 0.0;
            sc->events[k].pitch_rad = k == 3 ? -0.02 : 0.0;
            sc->events[k].truth_rate_rad_s = -3.0e-5 + 2e-5 * k;
            sc->events[k].has_truth_rate = 1;
        }
    }
    sc->truth.present = 1;
    sc->truth.heading_rad = 2.391;
    sc->truth.plant = 2;
    sc->truth.seed = 18446744073709551615u;
    sc->truth.noise_sigma = 0.01;
    sc->truth.inertia[0] = sc->truth.inertia[1] = sc->truth.inertia[2] = 1.0;
    sc->truth.drive_q = 1000.0;
    sc->truth.drive_amplitude_rad = 0.01;
    sc->config.method = MMG_METHOD_CENTER;
    sc->config.output_ring = 64;
    sc->config.decimation = 25;
    sidecar_file("four_positions_truth", sc, 0);
    sidecar_file("truncated", sc, 700);
    free(sc);

    sidecar_text("doc_example", /* docs/recording-format.md: "..." is an unknown field */
                 "{\n  \"format\": \"mmg-recording\",\n  \"version\": 1,\n  \"data\": \"run.f32\",\n"
                 "  \"encoding\": \"f32le\",\n  \"sample_rate_hz\": 100000,\n  \"samples\": 12000000,\n"
                 "  \"config\": { \"sample_rate_hz\": 100000, \"drive_freq_hz\": 2000, \"...\": 1 }\n}\n");
    sidecar_text("version2", "{\"format\": \"mmg-recording\", \"version\": 2}");
    sidecar_text("not_json", "{\"format\": [1, 2,, 3]");
    sidecar_text("deep", "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]");
    sidecar_text("numbers", "{\"format\": \"mmg-recording\", \"version\": 1, \"samples\": 18446744073709551616, "
                            "\"sample_rate_hz\": 1e999, \"x\": -0.0e-400}");
}
#endif

int main(int argc, char **argv)
{
    static const char *dirs[] = {"config", "stream", "table", "sidecar"};
    size_t i;
    if (argc != 2) {
        fprintf(stderr, "usage: gen_corpus OUTDIR\n");
        return 2;
    }
    g_root = argv[1];
    for (i = 0; i < sizeof(dirs) / sizeof(dirs[0]); i++) {
        char path[1024];
        snprintf(path, sizeof(path), "%s/%s", g_root, dirs[i]);
        if (mkdir(g_root, 0777) != 0 && errno != EEXIST)
            return 1;
        if (mkdir(path, 0777) != 0 && errno != EEXIST)
            return 1;
    }
    config_seeds();
    stream_seeds();
    table_seeds();
#ifdef MMG_FUZZ_HAVE_REC
    sidecar_seeds();
#endif
    return 0;
}
