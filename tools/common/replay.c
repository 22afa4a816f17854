/* Replaying a recording (see replay.h). */
#include "replay.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int mmg_replay_open(mmg_replay *r, const char *input, const char *sidecar, int no_sidecar, int encoding,
                    int quiet, char *err, size_t cap)
{
    (void)quiet; /* reserved for notes; errors are always reported */
    memset(r, 0, sizeof(*r));
    r->sc = malloc(sizeof(*r->sc));
    if (!r->sc) {
        snprintf(err, cap, "out of memory");
        return 1;
    }
    mmg_rec_sidecar_init(r->sc);
    if (no_sidecar && sidecar) {
        snprintf(err, cap, "--sidecar and --no-sidecar exclude each other");
        return EXIT_USAGE;
    }
    snprintf(r->data_path, sizeof(r->data_path), "%s", input);
    if (!no_sidecar && !sidecar) {
        if (strcmp(input, "-") == 0) {
            snprintf(err, cap, "reading stdin: give --sidecar FILE, or --no-sidecar with the config flags");
            return EXIT_USAGE;
        }
        if (mmg_rec_has_ext(input, ".json")) {
            sidecar = input;
            r->data_path[0] = '\0'; /* named by the sidecar */
        } else {
            char base[MMG_REC_PATH_MAX];
            if (mmg_rec_strip_ext(input, base, sizeof(base))) {
                snprintf(err, cap, "path too long: %s", input);
                return EXIT_USAGE;
            }
            snprintf(r->sidecar_path, sizeof(r->sidecar_path), "%s.json", base);
            if (mmg_rec_file_size(r->sidecar_path) < 0) {
                snprintf(err, cap, "%s: no sidecar %s (give --sidecar FILE, or --no-sidecar to take the config "
                         "from the flags)", input, r->sidecar_path);
                return EXIT_DATA;
            }
            sidecar = r->sidecar_path;
        }
    }
    if (sidecar) {
        char *text, msg[448];
        size_t len;
        int rc;
        if (sidecar != r->sidecar_path)
            snprintf(r->sidecar_path, sizeof(r->sidecar_path), "%s", sidecar);
        if (mmg_rec_read_file(r->sidecar_path, MMG_REC_MAX_SIDECAR, &text, &len, msg, sizeof(msg))) {
            snprintf(err, cap, "%s", msg);
            return EXIT_DATA;
        }
        rc = mmg_rec_parse_sidecar(text, len, r->sc, msg, sizeof(msg));
        free(text);
        if (rc) {
            snprintf(err, cap, "%s: %s", r->sidecar_path, msg);
            return EXIT_DATA;
        }
        r->have_sidecar = 1;
        if (!r->data_path[0]) {
            if (strcmp(r->sc->data, "-") == 0)
                snprintf(r->data_path, sizeof(r->data_path), "-");
            else if (mmg_rec_join_dir(r->sidecar_path, r->sc->data, r->data_path, sizeof(r->data_path))) {
                snprintf(err, cap, "%s: data path too long", r->sidecar_path);
                return EXIT_DATA;
            }
        }
        if (encoding >= 0 && encoding != r->sc->encoding) {
            snprintf(err, cap, "--format %s contradicts the sidecar's encoding \"%s\"", mmg_rec_encoding_name(encoding),
                     mmg_rec_encoding_name(r->sc->encoding));
            return EXIT_USAGE;
        }
        r->encoding = r->sc->encoding;
        r->expected = r->sc->samples;
        r->have_expected = 1;
    } else {
        r->encoding = encoding >= 0 ? encoding : mmg_rec_has_ext(input, ".csv") ? MMG_REC_CSV : MMG_REC_F32LE;
        r->sc->encoding = r->encoding;
    }
    return 0;
}

int mmg_replay_check_size(mmg_replay *r, char *err, size_t cap)
{
    long long size;
    if (strcmp(r->data_path, "-") == 0)
        return 0; /* a stream: counted while reading */
    size = mmg_rec_file_size(r->data_path);
    if (size < 0) {
        FILE *t = fopen(r->data_path, "rb");
        snprintf(err, cap, "cannot open %s: %s", r->data_path, t ? "not a regular file" : strerror(errno));
        if (t)
            fclose(t);
        return EXIT_DATA;
    }
    if (size == 0) {
        snprintf(err, cap, "%s: no samples (empty file)%s", r->data_path,
                 r->have_expected && r->expected ? "; truncated: the sidecar says there are samples" : "");
        return EXIT_DATA;
    }
    if (r->encoding == MMG_REC_F32LE) {
        unsigned long long have = (unsigned long long)size / 4u;
        const char *says = r->have_sidecar ? "the sidecar says" : "--samples says";
        if (size % 4) {
            snprintf(err, cap, "%s: truncated: %lld bytes is not a whole number of float32 samples%s", r->data_path,
                     size, r->have_sidecar ? "" : " (is it CSV? use --format csv)");
            return EXIT_DATA;
        }
        if (r->have_expected && have < r->expected) {
            snprintf(err, cap, "%s: truncated: %llu samples in the file, %s %llu", r->data_path, have, says,
                     r->expected);
            return EXIT_DATA;
        }
        if (r->have_expected && have > r->expected) {
            snprintf(err, cap, "%s: %s the data: %llu samples in the file, %s %llu", r->data_path,
                     r->have_sidecar ? "the sidecar disagrees with" : "--samples disagrees with", have, says,
                     r->expected);
            return EXIT_DATA;
        }
        r->expected = have;
        r->have_expected = 1;
    }
    return 0;
}

int mmg_replay_open_data(mmg_replay *r, char *err, size_t cap)
{
    if (mmg_rec_reader_open(&r->rd, r->data_path, r->encoding, err, cap))
        return EXIT_DATA;
    r->rd_open = 1;
    return 0;
}

void mmg_replay_close_data(mmg_replay *r)
{
    if (r->rd_open)
        mmg_rec_reader_close(&r->rd);
    r->rd_open = 0;
}

void mmg_replay_free(mmg_replay *r)
{
    mmg_replay_close_data(r);
    free(r->sc);
    r->sc = NULL;
}

const char *mmg_replay_data_name(const mmg_replay *r)
{
    return strcmp(r->data_path, "-") ? r->data_path : "stdin";
}

/* ---- the recording options of both tools ------------------------------- */

void mmg_replay_opts_init(mmg_replay_opts *o)
{
    memset(o, 0, sizeof(*o));
    o->encoding = -1;
    mmg_config_init(&o->checked);
}

int mmg_replay_opts_parse(mmg_replay_opts *o, int argc, char **argv, int *i, const char *name,
                          const char *inline_val)
{
    const char *v;
    if (!name) {
        if (o->input)
            return 0; /* the tool's message */
        o->input = inline_val;
        return 1;
    }
    if (!strcmp(name, "--no-sidecar")) {
        o->no_sidecar = 1;
        return 1;
    }
    if (!strcmp(name, "--json")) {
        o->json = 1;
        return 1;
    }
    if (!strcmp(name, "--quiet") || !strcmp(name, "-q")) {
        o->quiet = 1;
        return 1;
    }
    if (!strcmp(name, "--allow-nan")) {
        o->allow_nan = 1;
        return 1;
    }
    if (!cli_is_config_option(name) && strcmp(name, "--sidecar") && strcmp(name, "--format"))
        return 0;
    v = cli_value(argc, argv, i, name, inline_val);
    if (!v)
        return -1;
    if (cli_is_config_option(name)) {
        /* applied after the sidecar is read; validate the value now */
        if (cli_config_option(name, v, &o->checked) < 0)
            return -1;
        if (o->nflags == MMG_REPLAY_MAX_FLAGS) {
            cli_error("too many config flags");
            return -1;
        }
        snprintf(o->flag_names[o->nflags], sizeof(o->flag_names[o->nflags]), "%s", name);
        o->flag_val[o->nflags++] = v;
        return 1;
    }
    if (!strcmp(name, "--sidecar")) {
        o->sidecar = v;
        return 1;
    }
    /* --format */
    if (!strcmp(v, "f32") || !strcmp(v, "f32le"))
        o->encoding = MMG_REC_F32LE;
    else if (!strcmp(v, "csv"))
        o->encoding = MMG_REC_CSV;
    else {
        cli_error("--format: want f32 or csv, got '%s'", v);
        return -1;
    }
    return 1;
}

int mmg_replay_opts_apply(const mmg_replay_opts *o, const mmg_replay *r, mmg_config *cfg, char *overridden,
                          size_t cap)
{
    int k;
    *cfg = r->sc->config;
    if (overridden && cap)
        overridden[0] = '\0';
    /* the flags override, in the order given */
    for (k = 0; k < o->nflags; k++) {
        if (cli_config_option(o->flag_names[k], o->flag_val[k], cfg) < 0)
            return -1;
        if (overridden && r->have_sidecar && strlen(overridden) + strlen(o->flag_names[k]) + 2 < cap) {
            strcat(overridden, overridden[0] ? " " : "");
            strcat(overridden, o->flag_names[k]);
        }
    }
    return 0;
}

/* ---- feeding the samples ------------------------------------------------ */

void mmg_replay_feed_init(mmg_replay_feed *f, float *fbuf, double *dbuf, size_t block, double sample_rate_hz,
                          const char *expected_by)
{
    memset(f, 0, sizeof(*f));
    f->fbuf = fbuf;
    f->dbuf = dbuf;
    f->block = block;
    f->poll = sample_rate_hz / 100.0 >= 1.0 ? (size_t)(sample_rate_hz / 100.0) : 1;
    f->expected_by = expected_by;
}

int mmg_replay_next(mmg_replay *r, mmg_replay_feed *f)
{
    const mmg_rec_sidecar *sc = r->sc;
    size_t n;
    if (f->off >= f->got) {
        long got;
        size_t want = f->block;
        f->off = f->got = 0;
        /* never read past the expected end: the excess is reported, not fed */
        if (r->have_expected && r->expected - f->fed < (unsigned long long)want - 1u)
            want = (size_t)(r->expected - f->fed) + 1u; /* + 1: an excess sample is detected, not fed */
        got = r->encoding == MMG_REC_F32LE ? mmg_rec_read_f32(&r->rd, f->fbuf, want)
                                           : mmg_rec_read_f64(&r->rd, f->dbuf, want);
        if (got < 0) {
            if (f->tty)
                fputc('\n', stderr);
            cli_error("%s: %s", mmg_replay_data_name(r), r->rd.err);
            return -1;
        }
        if (got == 0)
            return 0;
        if (r->have_expected && f->fed + (unsigned long long)got > r->expected) {
            if (f->tty)
                fputc('\n', stderr);
            cli_error("%s: %s disagrees with the data: more than the %llu samples it says", mmg_replay_data_name(r),
                      f->expected_by, r->expected);
            return -1;
        }
        f->got = (size_t)got;
    }
    /* position events exactly at their sample index */
    for (f->due = 0; f->ev + f->due < sc->nevents && sc->events[f->ev + f->due].index == f->fed; f->due++)
        ;
    n = f->got - f->off;
    if (f->ev + f->due < sc->nevents && sc->events[f->ev + f->due].index - f->fed < n)
        n = (size_t)(sc->events[f->ev + f->due].index - f->fed);
    if (f->poll - (size_t)(f->fed % f->poll) < n)
        n = f->poll - (size_t)(f->fed % f->poll);
    f->n = n;
    return 1;
}

static void count_bad(mmg_replay_nan *ns, unsigned long long index, int bad)
{
    if (bad) {
        if (ns->cur == 0) {
            ns->runs++;
            if (ns->samples == 0)
                ns->first = index;
        }
        ns->samples++;
        ns->cur++;
        if (ns->cur > ns->longest)
            ns->longest = ns->cur;
    } else {
        ns->cur = 0;
    }
}

/* The library's own rejection rule (mmg_feed_samples): non-finite or |s| > 1e30. */
static int is_bad(double s) { return !(fabs(s) <= 1e30); }

void mmg_replay_feed_run(const mmg_replay *r, mmg_replay_feed *f, mmg *h)
{
    size_t k;
    if (r->encoding == MMG_REC_F32LE) {
        for (k = 0; k < f->n; k++)
            count_bad(&f->nan, f->fed + k, is_bad((double)f->fbuf[f->off + k]));
        mmg_feed_samples(h, f->fbuf + f->off, f->n);
    } else {
        for (k = 0; k < f->n; k++)
            count_bad(&f->nan, f->fed + k, is_bad(f->dbuf[f->off + k]));
        mmg_feed_samples_f64(h, f->dbuf + f->off, f->n);
    }
    f->off += f->n;
    f->fed += f->n;
    f->ev += f->due;
    f->due = 0;
}

int mmg_replay_check_end(const mmg_replay *r, const mmg_replay_feed *f)
{
    if (r->have_expected && f->fed < r->expected) {
        cli_error("%s: truncated: %llu samples, %s says %llu", mmg_replay_data_name(r), f->fed, f->expected_by,
                  r->expected);
        return -1;
    }
    return 0;
}
