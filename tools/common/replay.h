/* Replaying a recording, shared by mmg-azimuth and mmg-allan: their common
 * options (the recording, sidecar, format, config flags), where the sidecar
 * and the data are, the sidecar parsed, the data's size checked against it
 * before any work, and the loop that feeds the samples to the library. */
#ifndef MMG_TOOLS_REPLAY_H
#define MMG_TOOLS_REPLAY_H

#include "recording.h"

typedef struct mmg_replay {
    mmg_rec_sidecar *sc;   /* heap; defaults (one event at 0, β = 0) without a sidecar */
    int have_sidecar;
    char sidecar_path[MMG_REC_PATH_MAX + 8];
    char data_path[2 * MMG_REC_PATH_MAX + 8];
    int encoding;
    unsigned long long expected; /* samples the data must hold */
    int have_expected;
    mmg_rec_reader rd;           /* the data, while rd_open (mmg_replay_open_data) */
    int rd_open;
} mmg_replay;

/**
 * Locate and parse. input: NAME.f32 / NAME.csv (sidecar NAME.json), the sidecar itself (.json), or
 * "-" (stdin). sidecar: explicit path or NULL; no_sidecar: config from flags only; encoding: -1 or a
 * forced MMG_REC_* (must match the sidecar). Returns 0, or an exit code (EXIT_USAGE / EXIT_DATA) with
 * the one-line reason in err. Release with mmg_replay_free().
 */
int mmg_replay_open(mmg_replay *r, const char *input, const char *sidecar, int no_sidecar, int encoding,
                    int quiet, char *err, size_t cap);
/**
 * For a data file: its size against the sidecar (truncated, not a whole number of float32
 * samples, more samples than the sidecar says, empty). Sets expected for f32 files without a
 * sidecar. Returns 0 or EXIT_DATA with err.
 */
int mmg_replay_check_size(mmg_replay *r, char *err, size_t cap);
/** Open the data for reading (r->rd). Returns 0, or EXIT_DATA with err. */
int mmg_replay_open_data(mmg_replay *r, char *err, size_t cap);
void mmg_replay_close_data(mmg_replay *r);
/** Close the data (if open) and release. */
void mmg_replay_free(mmg_replay *r);
/** "stdin" or the data path, for messages. */
const char *mmg_replay_data_name(const mmg_replay *r);

/* ---- the recording options of both tools ------------------------------- */

/** Most device-configuration flags on one command line. */
#define MMG_REPLAY_MAX_FLAGS 32

/**
 * RECORDING (the first positional argument), --sidecar FILE, --no-sidecar, --format f32|csv, --json,
 * --quiet (-q), --allow-nan and the device-configuration flags (cli_config_help). The flags are
 * checked when parsed and applied over the sidecar's config once it is read (mmg_replay_opts_apply).
 */
typedef struct mmg_replay_opts {
    const char *input;   /* RECORDING, or NULL */
    const char *sidecar; /* --sidecar, or NULL */
    int no_sidecar;
    int encoding;        /* --format: -1 or MMG_REC_* */
    int json, quiet, allow_nan;
    mmg_config checked;  /* the flags applied to the defaults: their values are checked on the spot */
    int nflags;
    char flag_names[MMG_REPLAY_MAX_FLAGS][32]; /* own copies: cli_next's buffer is reused */
    const char *flag_val[MMG_REPLAY_MAX_FLAGS];
} mmg_replay_opts;

void mmg_replay_opts_init(mmg_replay_opts *o);
/**
 * One argument from cli_next(). Returns 1 for the first positional argument or a recording option
 * (consumed, its value included: cli_value()); 0 for anything else (a further positional argument,
 * the tool's own options: nothing consumed); -1 on an error, printed: exit with EXIT_USAGE.
 */
int mmg_replay_opts_parse(mmg_replay_opts *o, int argc, char **argv, int *i, const char *name,
                          const char *inline_val);
/**
 * *cfg = the opened recording's config (the sidecar's, or the defaults) with the flags applied in
 * the order given. With a sidecar, `overridden` (may be NULL) gets the names of the flags that
 * override it, space-separated, as many as fit in cap; "" without a sidecar or flags. Returns 0, or
 * -1 on a bad value (printed).
 */
int mmg_replay_opts_apply(const mmg_replay_opts *o, const mmg_replay *r, mmg_config *cfg, char *overridden,
                          size_t cap);

/* ---- feeding the samples ------------------------------------------------ */

/** Samples the library rejects (non-finite or |s| > 1e30, as mmg_feed_samples), in runs. */
typedef struct mmg_replay_nan {
    unsigned long long samples, runs, longest, first, cur;
} mmg_replay_nan;

/**
 * The replay loop, one run of samples at a time:
 *
 *     mmg_replay_feed_init(&f, fbuf, dbuf, BLOCK, cfg.sample_rate_hz, "the sidecar");
 *     while ((rc = mmg_replay_next(&rp, &f)) > 0) {
 *         ... announce the position events f.ev .. f.ev + f.due - 1 (they are at sample f.fed) ...
 *         mmg_replay_feed_run(&rp, &f, h);
 *         ... read the outputs, show progress ...
 *     }
 *     if (rc < 0) return EXIT_DATA;
 *
 * A run never crosses a position event nor a multiple of `poll` samples. The data are never read
 * past the expected count (an excess sample is reported, not fed).
 */
typedef struct mmg_replay_feed {
    float *fbuf;             /* f32 data: block samples */
    double *dbuf;            /* CSV data: block samples */
    size_t block;
    size_t poll;             /* samples between polls: f_s / 100, at least 1 */
    const char *expected_by; /* who gives the expected count, in messages: "the sidecar", "--samples" */
    int tty;                 /* a progress line is open on stderr: end it before an error */
    unsigned long long fed;  /* samples fed so far */
    size_t ev;               /* the next position event */
    size_t due;              /* events ev .. ev + due - 1 are at sample `fed`: announce them before the run */
    size_t n;                /* the run's length */
    size_t off, got;         /* the run's start in the buffer, the samples in it */
    mmg_replay_nan nan;
} mmg_replay_feed;

void mmg_replay_feed_init(mmg_replay_feed *f, float *fbuf, double *dbuf, size_t block, double sample_rate_hz,
                          const char *expected_by);
/** The next run (reading a block of r->rd when needed): 1, 0 at the end of the data, or -1 (bad data, printed). */
int mmg_replay_next(mmg_replay *r, mmg_replay_feed *f);
/** Feed the run to h, counting the rejected samples, and step past it and the due events. */
void mmg_replay_feed_run(const mmg_replay *r, mmg_replay_feed *f, mmg *h);
/** After the loop: -1 (printed) if fewer samples than expected were fed, else 0. */
int mmg_replay_check_end(const mmg_replay *r, const mmg_replay_feed *f);

#endif
