/* The JSON parser and the sidecar reader/writer (tools/common): exact
 * round trip, strictness, and a short deterministic mutation fuzz of
 * mmg_rec_parse_sidecar() (every mutant must parse or give a one-line error;
 * under ASan/valgrind this is the crash check; the libFuzzer target of
 * issue 6 (d) runs the same entry point for longer). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calmodel.h"
#include "cli.h"
#include "fitplan.h"
#include "json.h"
#include "recording.h"

static int failures = 0;

#define CHECK(cond, ...)                                                                                           \
    do {                                                                                                           \
        if (!(cond)) {                                                                                             \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                                                            \
            printf(__VA_ARGS__);                                                                                   \
            printf("\n");                                                                                          \
            failures++;                                                                                            \
        }                                                                                                          \
    } while (0)

static uint64_t rs = 42;
static uint64_t rnd(void)
{
    uint64_t z = (rs += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static char *write_mem(const mmg_rec_sidecar *sc, size_t *len)
{
    FILE *f = tmpfile();
    char *buf;
    long n;
    if (!f)
        return NULL;
    mmg_rec_write_sidecar(f, sc);
    n = ftell(f);
    rewind(f);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf)
        buf[n] = '\0';
    *len = (size_t)n;
    return buf;
}

static int parse_ok(const char *text)
{
    mmg_json_doc d;
    char err[256];
    int rc = mmg_json_parse(&d, text, strlen(text), err, sizeof(err));
    mmg_json_free(&d);
    return rc == 0;
}

static void json_cases(void)
{
    static const char *good[] = {"{}", "[]", "0", "-0.5e+3", "\"a\\u00e9\\ud83d\\ude00\"", "[1,[2,{\"a\":null}]]",
                                 "\xEF\xBB\xBF{\"k\": true}", " \n\t{ \"a\" : [ ] }\r\n"};
    static const char *bad[] = {"", " ", "{", "[1,]", "{\"a\":1,}", "01", "1.", ".5", "1e", "+1", "NaN", "Infinity",
                                "1e999", "-1e400", "\"abc", "\"\\x\"", "\"\\u12\"", "\"\\ud800\"", "\"\\udc00\"",
                                "\"\\u0000\"", "\"\x01\"", "\"\xC0\xAF\"", "\"\xED\xA0\x80\"", "\"\xF5\x80\x80\x80\"",
                                "{} x", "{\"a\" 1}", "{1:2}", "tru", "nul", "[1 2]", "truex"};
    size_t k;
    char deep[300];
    for (k = 0; k < sizeof(good) / sizeof(good[0]); k++)
        CHECK(parse_ok(good[k]), "should parse: %s", good[k]);
    for (k = 0; k < sizeof(bad) / sizeof(bad[0]); k++)
        CHECK(!parse_ok(bad[k]), "should fail: %s", bad[k]);
    memset(deep, '[', 200);
    deep[200] = '\0';
    CHECK(!parse_ok(deep), "200 levels of nesting must be refused");
    {
        /* embedded NUL in the input */
        mmg_json_doc d;
        char err[128];
        CHECK(mmg_json_parse(&d, "{\"a\":1}\0x", 9, err, sizeof(err)) != 0, "a NUL after the value is text");
        mmg_json_free(&d);
        CHECK(mmg_json_parse(&d, NULL, 0, err, sizeof(err)) != 0 && strstr(err, "empty"), "NULL input: %s", err);
    }
    {
        /* numbers keep their token: 2^64 - 1 exactly */
        mmg_rec_sidecar *sc = malloc(sizeof(*sc));
        const char *txt = "{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x.f32\",\"encoding\":\"f32le\","
                          "\"sample_rate_hz\":100000,\"samples\":10,\"config\":{},"
                          "\"truth\":{\"seed\":18446744073709551615}}";
        char err[256];
        CHECK(sc && mmg_rec_parse_sidecar(txt, strlen(txt), sc, err, sizeof(err)) == 0, "seed sidecar: %s", err);
        if (sc)
            CHECK(sc->truth.seed == 18446744073709551615ull, "seed %llu", sc->truth.seed);
        free(sc);
    }
}

static void roundtrip(void)
{
    mmg_rec_sidecar *a = malloc(sizeof(*a)), *b = malloc(sizeof(*b));
    char err[256], *text;
    size_t len, k;
    if (!a || !b)
        return;
    mmg_rec_sidecar_init(a);
    snprintf(a->data, sizeof(a->data), "dir with \"quotes\"/run\\1.f32");
    snprintf(a->generator, sizeof(a->generator), "test");
    snprintf(a->comment, sizeof(a->comment), "line1\nline2\ttab \xC3\xA9");
    a->samples = 123456789012ull;
    a->config.drive_phase_rad = 0.1 + 1e-17 * 3;
    a->config.latitude_rad = -0.97371918968763649;
    a->config.method = MMG_METHOD_CENTER;
    a->config.filter_order = 6;
    a->config.output_ring = 0;
    a->nevents = 5;
    for (k = 0; k < a->nevents; k++) {
        a->events[k].index = k * 1000003ull;
        a->events[k].beta_rad = -1.2345678901234567 * (double)k;
        a->events[k].roll_rad = 1e-300 * (double)k;
        a->events[k].pitch_rad = k == 2 ? -0.0 : 0.3;
        a->events[k].has_truth_rate = (int)(k & 1);
        a->events[k].truth_rate_rad_s = k & 1 ? -7.2921150e-5 / 3.0 : 0.0;
    }
    a->truth.present = 1;
    a->truth.heading_rad = 2.5;
    a->truth.plant = 2;
    a->truth.seed = 9007199254740993ull; /* 2^53 + 1: not a double */
    a->truth.inertia[2] = 1.5;
    a->truth.base_rate_dot[1] = -3e-9;
    text = write_mem(a, &len);
    CHECK(text != NULL, "write");
    if (!text)
        return;
    CHECK(mmg_rec_parse_sidecar(text, len, b, err, sizeof(err)) == 0, "parse back: %s", err);
    CHECK(!strcmp(a->data, b->data) && !strcmp(a->comment, b->comment), "strings");
    CHECK(b->samples == a->samples && b->nevents == a->nevents, "counts");
    CHECK(!memcmp(&a->config, &b->config, sizeof(a->config)), "config bit-exact");
    for (k = 0; k < a->nevents; k++)
        CHECK(!memcmp(&a->events[k], &b->events[k], sizeof(a->events[k])), "event %lu bit-exact", (unsigned long)k);
    CHECK(b->truth.seed == a->truth.seed && b->truth.heading_rad == a->truth.heading_rad &&
              b->truth.plant == 2 && b->truth.inertia[2] == 1.5 && b->truth.base_rate_dot[1] == -3e-9,
          "truth");
    CHECK(signbit(b->events[2].pitch_rad), "-0.0 keeps its sign");

    /* mutation fuzz: flips, insertions, deletions, truncations */
    {
        const int iters = getenv("MMG_FUZZ_ITERS") ? atoi(getenv("MMG_FUZZ_ITERS")) : 3000;
        char *m = malloc(len + 64);
        int it, parsed = 0;
        static const char alphabet[] = "{}[]\",:0123456789.eE+-truefalsnl \\u\x80\xff";
        for (it = 0; m && it < iters; it++) {
            size_t n = len, j, nm = 1 + (size_t)(rnd() % 4);
            memcpy(m, text, len);
            for (j = 0; j < nm; j++) {
                size_t pos = n ? (size_t)(rnd() % n) : 0;
                switch (rnd() % 4) {
                case 0:
                    if (n)
                        m[pos] = (char)(rnd() & 0xFF);
                    break;
                case 1:
                    if (n)
                        m[pos] = alphabet[rnd() % (sizeof(alphabet) - 1)];
                    break;
                case 2:
                    if (n + 1 < len + 64) {
                        memmove(m + pos + 1, m + pos, n - pos);
                        m[pos] = alphabet[rnd() % (sizeof(alphabet) - 1)];
                        n++;
                    }
                    break;
                default:
                    n = pos; /* truncate */
                }
            }
            err[0] = '\0';
            if (mmg_rec_parse_sidecar(m, n, b, err, sizeof(err)) == 0)
                parsed++;
            else
                CHECK(err[0] && !strchr(err, '\n'), "iteration %d: no one-line reason ('%s')", it, err);
        }
        printf("mutation fuzz: %d mutants, %d still valid sidecars, every other one refused with a reason\n", iters,
               parsed);
        free(m);
    }
    free(text);
    free(a);
    free(b);
}

static void sidecar_errors(void)
{
    static const struct {
        const char *text, *expect;
    } cases[] = {
        {"[]", "top level"},
        {"{\"version\":1}", "format"},
        {"{\"format\":\"mmg-recording\",\"version\":2}", "unsupported version 2"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{},\"bogus\":1}",
         "unknown field \"bogus\""},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{\"pump\":1}}",
         "unknown field \"config.pump\""},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{\"sample_rate_hz\":5e4}}",
         "disagrees"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":10,\"config\":{},\"positions\":[{\"index\":5,\"beta_rad\":0},{\"index\":5,\"beta_rad\":1}]}",
         "does not follow"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":10,\"config\":{},\"positions\":[{\"index\":10,\"beta_rad\":0}]}",
         "beyond the 10 samples"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1e30,\"config\":{}}",
         "not a non-negative integer"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"samples\":2,\"config\":{}}",
         "duplicate field"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f64\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{}}",
         "encoding"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{}}",
         "missing field \"data\""},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{\"filter_order\":2.5}}",
         "integer"},
        {"{\"format\":\"mmg-recording\",\"version\":1,\"data\":\"x\",\"encoding\":\"f32le\",\"sample_rate_hz\":1e5,"
         "\"samples\":1,\"config\":{\"method\":\"fast\"}}",
         "\"model\" or \"center\""},
    };
    size_t k;
    mmg_rec_sidecar *sc = malloc(sizeof(*sc));
    if (!sc)
        return;
    for (k = 0; k < sizeof(cases) / sizeof(cases[0]); k++) {
        char err[512] = "";
        int rc = mmg_rec_parse_sidecar(cases[k].text, strlen(cases[k].text), sc, err, sizeof(err));
        CHECK(rc != 0 && strstr(err, cases[k].expect), "case %lu: rc %d, '%s' lacks '%s'", (unsigned long)k, rc, err,
              cases[k].expect);
    }
    free(sc);
}

static void model_cases(void)
{
    mmg_calmodel_file *m = malloc(sizeof(*m));
    char err[512];
    const char *good = "{\"format\":\"mmg-cal-model\",\"version\":1,\"t_ref\":20,\"t_min\":-10,\"t_max\":50,"
                       "\"grid\":7,\"f0_hz\":[2000,-0.02,1e-5],\"q\":[900]}";
    const char *pts = "{\"format\":\"mmg-cal-model\",\"version\":1,\"points\":[{\"t\":0,\"f0_hz\":2000.5},"
                      "{\"t\":10,\"f0_hz\":2000.2,\"q\":990}]}";
    if (!m)
        return;
    CHECK(mmg_calmodel_parse(good, strlen(good), m, err, sizeof(err)) == 0, "model: %s", err);
    mmg_calmodel_finish(m);
    CHECK(m->model.grid == 7 && m->model.t_ref == 20 && m->model.f0_hz[1] == -0.02 && m->model.q[0] == 900 &&
              m->model.q[1] == 0 && m->model.scale[0] == 100,
          "polynomial model");
    CHECK(mmg_calmodel_parse(pts, strlen(pts), m, err, sizeof(err)) == 0, "points: %s", err);
    mmg_calmodel_finish(m);
    CHECK(m->model.npoints == 2 && m->model.q_pts[0] == 1000 && m->model.q_pts[1] == 990 &&
              m->model.f0_pts[1] == 2000.2,
          "tabulated model");
    {
        const char *bad[] = {"{\"format\":\"mmg-cal-model\",\"version\":1,\"f0\":[1]}",
                             "{\"format\":\"mmg-cal-model\",\"version\":1,\"f0_hz\":[]}",
                             "{\"format\":\"mmg-cal-model\",\"version\":1,\"f0_hz\":[1,2,3,4,5]}",
                             "{\"format\":\"mmg-cal-model\",\"version\":1,\"t_min\":5}",
                             "{\"format\":\"mmg-cal-model\",\"version\":1,\"points\":[{\"t\":1},{\"t\":1}]}",
                             "{\"format\":\"mmg-cal-model\",\"version\":1,\"points\":[{\"t\":1},{\"t\":2}],\"grid\":3}",
                             "{\"format\":\"mmg-cal-model\",\"version\":3}",
                             "{\"format\":\"other\",\"version\":1}"};
        size_t k;
        for (k = 0; k < sizeof(bad) / sizeof(bad[0]); k++)
            CHECK(mmg_calmodel_parse(bad[k], strlen(bad[k]), m, err, sizeof(err)) != 0 && err[0],
                  "bad model %lu accepted", (unsigned long)k);
    }
    free(m);
}

/* Regression (MMG_E_? in messages): cli_err_name() lacked the calibration
 * fit codes, so `mmg-cal fit` printed "MMG_E_?"; every code the library
 * names (mmg_strerror) must have its MMG_E_* name. */
static void error_names(void)
{
    int code;
    for (code = 0; code >= -100; code--)
        if (strcmp(mmg_strerror(code), "unknown error") != 0)
            CHECK(strcmp(cli_err_name(code), "MMG_E_?") != 0, "code %d (%s) has no name", code, mmg_strerror(code));
}

/* The `mmg-cal fit` plan parser: a good plan, and every byte mutation of
 * it parses or fails with one line (no crash, no leak under valgrind). */
static void fitplan_cases(void)
{
    static const char good[] =
        "{\"format\": \"mmg-cal-fit\", \"version\": 1, \"config\": {\"sense_q\": 990},\n"
        " \"points\": [{\"t\": 20, \"runs\": [{\"recording\": \"a.json\", \"rate_rad_s\": 0.001},\n"
        "   {\"recording\": \"b.json\", \"segments\": [{\"first\": 0, \"count\": 100, \"rate_rad_s\": -1e-3,"
        " \"pump_on\": false}, {\"first\": 100, \"count\": 5, \"rate_rad_s\": 0}]}]},\n"
        "  {\"t\": 30, \"runs\": [{\"recording\": \"c.json\", \"rate_rad_s\": 0, \"pump_on\": true}]}]}";
    mmg_fitplan *plan = malloc(sizeof(*plan));
    mmg_config cfg;
    char err[512];
    size_t len = strlen(good), k;
    int m;
    char *text = malloc(len + 1);
    if (!plan || !text) {
        CHECK(0, "out of memory");
        free(plan);
        free(text);
        return;
    }
    memcpy(text, good, len + 1);
    CHECK(mmg_fitplan_parse(text, len, plan, err, sizeof(err)) == 0, "good plan refused: %s", err);
    CHECK(plan->npoints == 2 && plan->points[0].nruns == 2 && plan->points[1].nruns == 1, "plan shape");
    CHECK(plan->points[0].runs[0].whole && plan->points[0].runs[0].seg[0].rate_rad_s == 0.001 &&
              plan->points[0].runs[0].seg[0].pump == MMG_FITPLAN_PUMP_SIDECAR,
          "whole-recording run");
    CHECK(!plan->points[0].runs[1].whole && plan->points[0].runs[1].nseg == 2 &&
              plan->points[0].runs[1].seg[0].pump == 0 && plan->points[0].runs[1].seg[1].first == 100,
          "segments");
    CHECK(plan->points[1].runs[0].seg[0].pump == 1 && plan->points[1].t_celsius == 30.0, "second point");
    mmg_config_init(&cfg);
    CHECK(mmg_fitplan_apply_config(plan, &cfg, err, sizeof(err)) == 0 && cfg.sense_q == 990.0, "config");
    mmg_fitplan_free(plan);
    for (k = 0; k < 3000; k++) {
        size_t n = len;
        text = malloc(len + 1);
        if (!text)
            break;
        memcpy(text, good, len + 1);
        for (m = 0; m < 1 + (int)(rnd() % 3); m++) {
            size_t at = (size_t)(rnd() % len);
            switch (rnd() % 3) {
            case 0: text[at] = (char)(rnd() & 0xff); break;
            case 1: text[at] = "{}[],:\"0-e.tfn "[rnd() % 15]; break;
            default: n = at; break; /* truncate */
            }
        }
        err[0] = '\0';
        if (mmg_fitplan_parse(text, n, plan, err, sizeof(err)) == 0)
            mmg_fitplan_free(plan);
        else
            CHECK(err[0] != '\0' && strchr(err, '\n') == NULL, "mutant %lu: no one-line reason", (unsigned long)k);
    }
    free(plan);
}

int main(void)
{
    error_names();
    fitplan_cases();
    json_cases();
    roundtrip();
    sidecar_errors();
    model_cases();
    printf("%s\n", failures ? "FAILED" : "all passed");
    return failures ? 1 : 0;
}
