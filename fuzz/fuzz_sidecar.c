/* Fuzz target (d): the recording sidecar parser of the command-line tools,
 * mmg_rec_parse_sidecar() (tools/common/recording.c, docs/recording-
 * format.md), on arbitrary bytes.
 *
 * Invariants beyond not crashing, reading out of bounds or leaking:
 *   - it returns 0 or -1; on -1 the reason is non-empty and NUL-terminated
 *     inside the buffer (canaries after it stay untouched);
 *   - on 0 the struct obeys the format's rules: version 1, a known
 *     encoding, sample_rate_hz equal to config.sample_rate_hz, at most
 *     MMG_REC_MAX_EVENTS events with strictly increasing indices below the
 *     sample count, every double finite, every string terminated;
 *   - round trip: what mmg_rec_write_sidecar() writes parses again, to the
 *     same values (compared bit for bit), and writing that again gives the
 *     same text (the written form is a fixed point);
 *   - the parsed configuration goes through mmg_config_check(), and one it
 *     accepts can be created. */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include <stdio.h>

#include "fuzz_common.h"
#include "recording.h"

static void check_string(const char *s, size_t cap, const char *what)
{
    FZ_CHECK(memchr(s, 0, cap) != NULL, "%s not terminated within %zu bytes", what, cap);
}

static void check_finite(double x, const char *what)
{
    FZ_CHECK(isfinite(x), "%s = %g", what, x);
}

static void check_sidecar(const mmg_rec_sidecar *sc)
{
    const mmg_config *c = &sc->config;
    size_t i;
    FZ_CHECK(sc->version == MMG_REC_VERSION, "version %u", sc->version);
    FZ_CHECK(sc->encoding == MMG_REC_F32LE || sc->encoding == MMG_REC_CSV, "encoding %d", sc->encoding);
    check_string(sc->data, sizeof(sc->data), "data");
    check_string(sc->generator, sizeof(sc->generator), "generator");
    check_string(sc->comment, sizeof(sc->comment), "comment");
    FZ_CHECK(sc->sample_rate_hz > 0.0 && sc->sample_rate_hz == c->sample_rate_hz,
             "sample_rate_hz %g vs config %g", sc->sample_rate_hz, c->sample_rate_hz);
    check_finite(c->drive_freq_hz, "config.drive_freq_hz");
    check_finite(c->drive_phase_rad, "config.drive_phase_rad");
    check_finite(c->sense_freq_hz, "config.sense_freq_hz");
    check_finite(c->sense_q, "config.sense_q");
    check_finite(c->pump_freq_hz, "config.pump_freq_hz");
    check_finite(c->pump_depth, "config.pump_depth");
    check_finite(c->pump_phase_rad, "config.pump_phase_rad");
    check_finite(c->scale_factor, "config.scale_factor");
    check_finite(c->latitude_rad, "config.latitude_rad");
    check_finite(c->target_sigma_rad, "config.target_sigma_rad");
    check_finite(c->position_settle_s, "config.position_settle_s");
    check_finite(c->filter_cutoff_hz, "config.filter_cutoff_hz");
    FZ_CHECK(c->struct_size == sizeof(mmg_config), "config.struct_size %zu", c->struct_size);
    FZ_CHECK(sc->nevents <= MMG_REC_MAX_EVENTS, "%zu events", sc->nevents);
    for (i = 0; i < sc->nevents; i++) {
        const mmg_rec_event *e = &sc->events[i];
        FZ_CHECK(i == 0 || e->index > sc->events[i - 1].index, "event %zu index %llu", i, e->index);
        FZ_CHECK(e->index < sc->samples || (e->index == 0 && sc->samples == 0),
                 "event %zu at %llu of %llu samples", i, e->index, sc->samples);
        check_finite(e->beta_rad, "beta_rad");
        check_finite(e->roll_rad, "roll_rad");
        check_finite(e->pitch_rad, "pitch_rad");
        if (e->has_truth_rate)
            check_finite(e->truth_rate_rad_s, "truth_rate_rad_s");
    }
}

/* The values that must survive a write and a parse, compared bit for bit. */
static void same_values(const mmg_rec_sidecar *a, const mmg_rec_sidecar *b)
{
    size_t i;
#define SAME(field) FZ_CHECK(memcmp(&a->field, &b->field, sizeof(a->field)) == 0, "round trip changed " #field)
    SAME(version);
    SAME(encoding);
    SAME(sample_rate_hz);
    SAME(samples);
    SAME(nevents);
    SAME(truth.present);
    FZ_CHECK(strcmp(a->data, b->data) == 0, "round trip changed data");
    FZ_CHECK(strcmp(a->generator, b->generator) == 0, "round trip changed generator");
    FZ_CHECK(strcmp(a->comment, b->comment) == 0, "round trip changed comment");
    SAME(config.sample_rate_hz);
    SAME(config.drive_freq_hz);
    SAME(config.drive_phase_rad);
    SAME(config.sense_freq_hz);
    SAME(config.sense_q);
    SAME(config.pump_freq_hz);
    SAME(config.pump_depth);
    SAME(config.pump_phase_rad);
    SAME(config.scale_factor);
    SAME(config.latitude_rad);
    SAME(config.method);
    SAME(config.target_sigma_rad);
    SAME(config.position_settle_s);
    SAME(config.filter_cutoff_hz);
    SAME(config.filter_order);
    SAME(config.decimation);
    SAME(config.output_ring);
    for (i = 0; i < a->nevents; i++) {
        SAME(events[i].index);
        SAME(events[i].beta_rad);
        SAME(events[i].roll_rad);
        SAME(events[i].pitch_rad);
        SAME(events[i].has_truth_rate);
        if (a->events[i].has_truth_rate)
            SAME(events[i].truth_rate_rad_s);
    }
    if (a->truth.present) {
        SAME(truth.heading_rad);
        SAME(truth.plant);
        SAME(truth.seed);
        SAME(truth.noise_sigma);
        SAME(truth.inertia);
        SAME(truth.base_rate);
        SAME(truth.base_rate_dot);
    }
#undef SAME
}

static char *write_text(const mmg_rec_sidecar *sc, size_t *len)
{
    char *text = NULL;
    FILE *f = open_memstream(&text, len);
    FZ_CHECK(f != NULL, "open_memstream");
    FZ_CHECK(mmg_rec_write_sidecar(f, sc) == 0, "write_sidecar failed");
    FZ_CHECK(fclose(f) == 0 && text != NULL, "memstream");
    return text;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    mmg_rec_sidecar *a = malloc(sizeof(*a)), *b = malloc(sizeof(*b));
    char err[300];
    size_t k, cap = size ? 40u + data[0] : 200u; /* a capacity the input chooses, 40..295 */
    int rc;

    FZ_CHECK(a && b, "oom");
    memset(err, 0x7e, sizeof(err));
    rc = mmg_rec_parse_sidecar((const char *)data, size, a, err, cap);
    FZ_CHECK(rc == 0 || rc == -1, "parse returned %d", rc);
    for (k = cap; k < sizeof(err); k++)
        FZ_CHECK(err[k] == 0x7e, "reason written past cap %zu", cap);
    if (rc != 0) {
        FZ_CHECK(memchr(err, 0, cap) != NULL && err[0] != 0, "no terminated reason for a refusal");
    } else {
        size_t n1, n2;
        char *t1, *t2, msg[256];
        check_sidecar(a);
        t1 = write_text(a, &n1);
        rc = mmg_rec_parse_sidecar(t1, n1, b, err, sizeof(err));
        FZ_CHECK(rc == 0, "the written sidecar does not parse: %s\n%.*s", err, (int)(n1 < 2000 ? n1 : 2000), t1);
        check_sidecar(b);
        same_values(a, b);
        t2 = write_text(b, &n2);
        FZ_CHECK(n1 == n2 && memcmp(t1, t2, n1) == 0, "write(parse(write(x))) != write(x)");
        free(t1);
        free(t2);
        /* the configuration is not validated by the parser: the library does it */
        rc = mmg_config_check(&a->config, msg, sizeof(msg));
        FZ_CHECK(rc == MMG_OK || rc == MMG_E_CONFIG || rc == MMG_E_THRESHOLD, "config_check %d", rc);
        if (rc == MMG_OK) {
            mmg *h = NULL;
            FZ_CHECK(mmg_create(&a->config, &h) == MMG_OK, "create of a checked config");
            mmg_destroy(h);
        }
    }
    free(a);
    free(b);
    return 0;
}
