/* Recordings of the command-line tools: raw samples plus a JSON sidecar
 * (docs/recording-format.md is the normative description).
 *
 * A recording is two files:
 *   NAME.f32   little-endian IEEE-754 float32 samples (or NAME.csv: one
 *              decimal sample per line), consecutive on the sample clock;
 *   NAME.json  the sidecar: sample rate, the full mmg_config, the position
 *              events with their sample indices, and (for simulated runs)
 *              the truth.
 *
 * The sidecar parser, mmg_rec_parse_sidecar(), works on a memory buffer and
 * never crashes, reads out of bounds or leaks on any input (it is a libFuzzer
 * target, issue 6 (d)): feed it arbitrary bytes and it either fills the
 * struct or returns -1 with a one-line reason.
 */
#ifndef MMG_TOOLS_RECORDING_H
#define MMG_TOOLS_RECORDING_H

#include <stddef.h>
#include <stdio.h>

#include "json.h"
#include "mmg/mmg.h"

/** Sidecar format version written and understood. */
#define MMG_REC_VERSION 1
/** The "format" member every sidecar carries. */
#define MMG_REC_FORMAT "mmg-recording"
/** Most position events in one recording. */
#define MMG_REC_MAX_EVENTS 1024
/** Largest sidecar accepted, bytes. */
#define MMG_REC_MAX_SIDECAR ((size_t)1 << 20)
/** Longest data-file name in a sidecar, bytes (NUL included). */
#define MMG_REC_PATH_MAX 512

/** Sample encodings (mmg_rec_sidecar::encoding). */
#define MMG_REC_F32LE 0 /* raw little-endian float32 */
#define MMG_REC_CSV 1   /* text, one sample per line */

/** A position event: at sample `index` the body starts moving to β (and
 *  takes this roll/pitch); mmg-azimuth calls mmg_set_position() there. */
typedef struct mmg_rec_event {
    unsigned long long index;
    double beta_rad, roll_rad, pitch_rad;
    /** Truth (simulated recordings): the simulator's Φ̇y at this position, rad/s (bias included). */
    double truth_rate_rad_s;
    int has_truth_rate;
} mmg_rec_event;

/** What the simulator was told (the "truth" object); present = 0 for a real recording. */
typedef struct mmg_rec_truth {
    int present;
    double heading_rad;
    int plant;           /* MMG_SIM_PLANT_* value: 0 eq7, 1 eq4, 2 eq3 */
    int start_at_rest;
    double noise_sigma, force_noise_density;
    double quadrature_rad_s, feedthrough_re, feedthrough_im, dc_offset, bias_rad_s;
    unsigned long long seed;
    double drive_q, drive_amplitude_rad;
    double inertia[3], base_rate[3], base_rate_dot[3];
    double beta_freq_hz, beta_q, beta_pump_ratio;
} mmg_rec_truth;

/** A parsed sidecar. */
typedef struct mmg_rec_sidecar {
    unsigned version;
    /** Data file, as written in the sidecar (relative to the sidecar's directory). */
    char data[MMG_REC_PATH_MAX];
    int encoding;
    double sample_rate_hz;
    unsigned long long samples;
    /** The runtime configuration; fields absent from the sidecar keep mmg_config_init() values.
     *  Not validated by the parser (mmg_config_check() is the caller's, after any overrides). */
    mmg_config config;
    size_t nevents;
    mmg_rec_event events[MMG_REC_MAX_EVENTS];
    mmg_rec_truth truth;
    char generator[128];
    char comment[512];
} mmg_rec_sidecar;

/**
 * Parse a sidecar from memory.
 * @param text    the sidecar bytes (need not be NUL-terminated; may be NULL if len is 0).
 * @param len     their length.
 * @param out     filled on success; on failure its content is unspecified but valid to free-less
 *                discard (it owns no memory).
 * @param err     receives a one-line reason on failure ("sidecar line 7, column 3: unknown field
 *                \"config.foo\""); may be NULL.
 * @param errcap  size of err.
 * @return 0, or -1 on any error: not JSON, a missing or unknown field, a field of the wrong type
 *         or out of range, disagreeing fields (sample_rate_hz vs config.sample_rate_hz), position
 *         events not strictly increasing or beyond the sample count, an unsupported version.
 *         Never crashes; allocates only temporarily (freed before it returns).
 */
int mmg_rec_parse_sidecar(const char *text, size_t len, mmg_rec_sidecar *out, char *err, size_t errcap);

/** Write a sidecar (the inverse of mmg_rec_parse_sidecar: the output parses back to the same values). */
int mmg_rec_write_sidecar(FILE *f, const mmg_rec_sidecar *sc);

/** Fill with defaults: version 1, f32le, mmg_config_init(), one event at index 0, β = 0, no truth. */
void mmg_rec_sidecar_init(mmg_rec_sidecar *sc);

/**
 * Read the members of a JSON object into a config (the sidecar's "config" object, also used by
 * the calibration model file). Fields absent keep their value in cfg; an unknown member, a wrong
 * type or a non-finite/non-integral value is an error. `where` prefixes names in messages.
 */
int mmg_rec_config_from_json(const mmg_json_doc *doc, size_t obj, mmg_config *cfg, const char *where,
                             char *err, size_t errcap);
/** Write cfg as a JSON object (every field), indented by `indent` spaces. */
void mmg_rec_write_config(FILE *f, const mmg_config *cfg, int indent);

/** Read a whole file (or stdin for "-") into a NUL-terminated heap buffer of at most max bytes. */
int mmg_rec_read_file(const char *path, size_t max, char **buf, size_t *len, char *err, size_t errcap);

/** "f32le" / "csv". */
const char *mmg_rec_encoding_name(int encoding);

/* ---- sample streams ---------------------------------------------------- */

typedef struct mmg_rec_reader {
    FILE *f;
    int own;              /* fclose() on close */
    int encoding;
    unsigned long long count;  /* samples delivered so far */
    unsigned long long line;   /* CSV: lines read */
    int eof;
    unsigned char *raw;   /* f32le: byte buffer */
    size_t rawcap;
    char err[256];
} mmg_rec_reader;

/** Open path ("-" = stdin) for reading samples in the given encoding. */
int mmg_rec_reader_open(mmg_rec_reader *r, const char *path, int encoding, char *err, size_t errcap);
/** f32le: read up to n samples as float. Returns the count (0 at the end), or -1 (reason in r->err). */
long mmg_rec_read_f32(mmg_rec_reader *r, float *buf, size_t n);
/** CSV: read up to n samples as double (blank lines and lines starting with '#' are skipped;
 *  "nan", "inf" and values that overflow a double are accepted as non-finite samples). */
long mmg_rec_read_f64(mmg_rec_reader *r, double *buf, size_t n);
void mmg_rec_reader_close(mmg_rec_reader *r);

/** Write n float samples as little-endian float32. Returns 0 or -1 (I/O error). */
int mmg_rec_write_f32le(FILE *f, const float *s, size_t n);
/** Write n float samples as CSV lines ("%.9g": reads back to the same float). */
int mmg_rec_write_csv(FILE *f, const float *s, size_t n);

/** Size of a regular file in bytes, or -1 (not a regular file or no such file). */
long long mmg_rec_file_size(const char *path);

/* ---- paths ------------------------------------------------------------- */

/** Copy path without its extension ("dir/run.f32" -> "dir/run"). Returns 0 or -1 (too long). */
int mmg_rec_strip_ext(const char *path, char *out, size_t cap);
/** out = directory of `sidecar` joined with `name` (name as is if absolute or no directory). */
int mmg_rec_join_dir(const char *sidecar, const char *name, char *out, size_t cap);
/** 1 if path ends with ext (e.g. ".json"), case-sensitive. */
int mmg_rec_has_ext(const char *path, const char *ext);

#endif
