/* Recording sidecars and sample streams (see recording.h and
 * docs/recording-format.md). */
#include "recording.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define PI 3.14159265358979323846

#if defined(__GNUC__)
#define PRINTF_LIKE(a, b) __attribute__((format(printf, a, b)))
#else
#define PRINTF_LIKE(a, b)
#endif

PRINTF_LIKE(3, 4)
static int set_err(char *err, size_t cap, const char *fmt, ...)
{
    if (err && cap) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, cap, fmt, ap);
        va_end(ap);
    }
    return -1;
}

/* An error about node i: "line L: <msg>" (json.h). */
#define node_err(doc, i, err, cap, ...) mmg_json_fail(doc, i, err, cap, NULL, __VA_ARGS__)

/* ---- typed member access ---------------------------------------------- */

static int get_double(const mmg_json_doc *doc, size_t i, const char *name, double *out, char *err,
                      size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    if (!nd || nd->type != MMG_JSON_NUMBER)
        return node_err(doc, i, err, cap, "\"%s\" must be a number, not %s", name,
                        nd ? mmg_json_type_name(nd->type) : "missing");
    *out = nd->number;
    return 0;
}

/* A non-negative integer, exactly (the token is read, not the double, so
 * seeds and sample counts beyond 2^53 survive). */
static int get_u64(const mmg_json_doc *doc, size_t i, const char *name, unsigned long long *out,
                   char *err, size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    char tok[MMG_JSON_MAX_NUMBER + 1];
    size_t k;
    int digits = 1;
    if (!nd || nd->type != MMG_JSON_NUMBER)
        return node_err(doc, i, err, cap, "\"%s\" must be a number, not %s", name,
                        nd ? mmg_json_type_name(nd->type) : "missing");
    if (nd->tok_len == 0 || nd->tok_len > MMG_JSON_MAX_NUMBER || nd->tok_off > doc->len ||
        doc->len - nd->tok_off < nd->tok_len)
        return node_err(doc, i, err, cap, "\"%s\": bad number", name);
    memcpy(tok, doc->text + nd->tok_off, nd->tok_len);
    tok[nd->tok_len] = '\0';
    for (k = 0; k < nd->tok_len; k++)
        if (tok[k] < '0' || tok[k] > '9')
            digits = 0;
    if (digits) {
        char *end = NULL;
        unsigned long long v;
        errno = 0;
        v = strtoull(tok, &end, 10);
        if (errno == ERANGE || !end || *end)
            return node_err(doc, i, err, cap, "\"%s\" = %s does not fit in 64 bits", name, tok);
        *out = v;
        return 0;
    }
    /* 1e6 or 3.0: fine if integral and exactly representable */
    if (!(nd->number >= 0.0) || nd->number != floor(nd->number) || nd->number > 9007199254740992.0)
        return node_err(doc, i, err, cap, "\"%s\" = %s is not a non-negative integer (at most 2^53 in "
                        "exponent form)", name, tok);
    *out = (unsigned long long)nd->number;
    return 0;
}

static int get_int(const mmg_json_doc *doc, size_t i, const char *name, long lo, long hi, int *out,
                   char *err, size_t cap)
{
    double v = 0.0;
    if (get_double(doc, i, name, &v, err, cap))
        return -1;
    if (v != floor(v) || v < (double)lo || v > (double)hi)
        return node_err(doc, i, err, cap, "\"%s\" = %.17g must be an integer in [%ld, %ld]", name, v, lo,
                        hi);
    *out = (int)v;
    return 0;
}

static int get_bool(const mmg_json_doc *doc, size_t i, const char *name, int *out, char *err, size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    if (!nd || nd->type != MMG_JSON_BOOL)
        return node_err(doc, i, err, cap, "\"%s\" must be true or false, not %s", name,
                        nd ? mmg_json_type_name(nd->type) : "missing");
    *out = nd->boolean;
    return 0;
}

static int get_string(const mmg_json_doc *doc, size_t i, const char *name, char *out, size_t outcap,
                      char *err, size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    if (!nd || nd->type != MMG_JSON_STRING)
        return node_err(doc, i, err, cap, "\"%s\" must be a string, not %s", name,
                        nd ? mmg_json_type_name(nd->type) : "missing");
    if (nd->str_len + 1 > outcap)
        return node_err(doc, i, err, cap, "\"%s\" is longer than %lu bytes", name,
                        (unsigned long)(outcap - 1));
    memcpy(out, mmg_json_string(doc, i), nd->str_len + 1);
    return 0;
}

static int get_vec3(const mmg_json_doc *doc, size_t i, const char *name, double out[3], char *err,
                    size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    size_t c;
    int k = 0;
    if (!nd || nd->type != MMG_JSON_ARRAY || nd->count != 3)
        return node_err(doc, i, err, cap, "\"%s\" must be an array of 3 numbers", name);
    for (c = nd->child; c != MMG_JSON_NONE && k < 3; c = doc->nodes[c].next, k++)
        if (get_double(doc, c, name, &out[k], err, cap))
            return -1;
    return 0;
}

/* Duplicate members are an error: which one would win is a guess. */
static int check_duplicates(const mmg_json_doc *doc, size_t obj, const char *where, char *err, size_t cap)
{
    const mmg_json_node *o = mmg_json_node_at(doc, obj);
    size_t a, b, n = 0;
    if (!o || o->type != MMG_JSON_OBJECT)
        return 0;
    /* objects here are small (tens of members): quadratic is fine, but cap it
     * so that a hostile object of 10^6 members cannot take minutes */
    for (a = o->child; a != MMG_JSON_NONE; a = doc->nodes[a].next, n++) {
        if (n > 256)
            return node_err(doc, a, err, cap, "%s has more than 256 members", where);
        for (b = doc->nodes[a].next; b != MMG_JSON_NONE; b = doc->nodes[b].next)
            if (strcmp(mmg_json_key(doc, a), mmg_json_key(doc, b)) == 0)
                return node_err(doc, b, err, cap, "duplicate field \"%s%s%s\"", where, *where ? "." : "",
                                mmg_json_key(doc, b));
    }
    return 0;
}

/* ---- config ------------------------------------------------------------ */

enum { F_DBL, F_INT, F_METHOD };
typedef struct cfg_field {
    const char *name;
    int kind;
    size_t off;
} cfg_field;

#define D(f) {#f, F_DBL, offsetof(mmg_config, f)}
#define I(f) {#f, F_INT, offsetof(mmg_config, f)}
/* Every field of mmg_config but struct_size, in declaration order. */
static const cfg_field cfg_fields[] = {
    D(sample_rate_hz), D(drive_freq_hz),   D(drive_phase_rad),   D(sense_freq_hz),
    D(sense_q),        D(pump_freq_hz),    D(pump_depth),        D(pump_phase_rad),
    D(scale_factor),   D(latitude_rad),    {"method", F_METHOD, offsetof(mmg_config, method)},
    D(target_sigma_rad), D(position_settle_s), D(filter_cutoff_hz), I(filter_order),
    I(decimation),     I(output_ring),
};
#undef D
#undef I
#define NFIELDS (sizeof(cfg_fields) / sizeof(cfg_fields[0]))

int mmg_rec_config_from_json(const mmg_json_doc *doc, size_t obj, mmg_config *cfg, const char *where,
                             char *err, size_t errcap)
{
    const mmg_json_node *o = mmg_json_node_at(doc, obj);
    size_t c;
    char name[160];
    if (!o || o->type != MMG_JSON_OBJECT)
        return node_err(doc, obj, err, errcap, "\"%s\" must be an object", where);
    if (check_duplicates(doc, obj, where, err, errcap))
        return -1;
    for (c = o->child; c != MMG_JSON_NONE; c = doc->nodes[c].next) {
        const char *key = mmg_json_key(doc, c);
        size_t k;
        snprintf(name, sizeof(name), "%s.%s", where, key);
        for (k = 0; k < NFIELDS; k++)
            if (strcmp(key, cfg_fields[k].name) == 0)
                break;
        if (k == NFIELDS)
            return node_err(doc, c, err, errcap, "unknown field \"%s\"", name);
        if (cfg_fields[k].kind == F_DBL) {
            double v;
            if (get_double(doc, c, name, &v, err, errcap))
                return -1;
            memcpy((char *)cfg + cfg_fields[k].off, &v, sizeof(v));
        } else if (cfg_fields[k].kind == F_INT) {
            int v = 0;
            if (get_int(doc, c, name, -1000000000L, 1000000000L, &v, err, errcap))
                return -1;
            memcpy((char *)cfg + cfg_fields[k].off, &v, sizeof(v));
        } else {
            const char *s = mmg_json_string(doc, c);
            const mmg_json_node *nd = mmg_json_node_at(doc, c);
            if (!nd || nd->type != MMG_JSON_STRING || (strcmp(s, "model") && strcmp(s, "center")))
                return node_err(doc, c, err, errcap, "\"%s\" must be \"model\" or \"center\"", name);
            cfg->method = strcmp(s, "model") == 0 ? MMG_METHOD_MODEL : MMG_METHOD_CENTER;
        }
    }
    return 0;
}

static void indent_to(FILE *f, int n)
{
    while (n-- > 0)
        fputc(' ', f);
}

void mmg_rec_write_config(FILE *f, const mmg_config *cfg, int indent)
{
    size_t k;
    fputs("{\n", f);
    for (k = 0; k < NFIELDS; k++) {
        const cfg_field *fd = &cfg_fields[k];
        indent_to(f, indent + 2);
        fprintf(f, "\"%s\": ", fd->name);
        if (fd->kind == F_DBL) {
            double v;
            memcpy(&v, (const char *)cfg + fd->off, sizeof(v));
            mmg_json_write_number(f, v);
        } else if (fd->kind == F_INT) {
            int v;
            memcpy(&v, (const char *)cfg + fd->off, sizeof(v));
            fprintf(f, "%d", v);
        } else {
            fputs(cfg->method == MMG_METHOD_CENTER ? "\"center\"" : "\"model\"", f);
        }
        fputs(k + 1 < NFIELDS ? ",\n" : "\n", f);
    }
    indent_to(f, indent);
    fputc('}', f);
}

/* ---- sidecar ------------------------------------------------------------ */

void mmg_rec_sidecar_init(mmg_rec_sidecar *sc)
{
    memset(sc, 0, sizeof(*sc));
    sc->version = MMG_REC_VERSION;
    sc->encoding = MMG_REC_F32LE;
    mmg_config_init(&sc->config);
    sc->sample_rate_hz = sc->config.sample_rate_hz;
    sc->nevents = 1;
    sc->truth.start_at_rest = 1;
}

const char *mmg_rec_encoding_name(int encoding) { return encoding == MMG_REC_CSV ? "csv" : "f32le"; }

static const char *plant_name(int p) { return p == 2 ? "eq3" : p == 1 ? "eq4" : "eq7"; }

static int parse_truth(const mmg_json_doc *doc, size_t obj, mmg_rec_truth *t, char *err, size_t cap)
{
    const mmg_json_node *o = mmg_json_node_at(doc, obj);
    size_t c;
    static const struct {
        const char *name;
        size_t off;
    } dbl[] = {
        {"heading_rad", offsetof(mmg_rec_truth, heading_rad)},
        {"noise_sigma", offsetof(mmg_rec_truth, noise_sigma)},
        {"force_noise_density", offsetof(mmg_rec_truth, force_noise_density)},
        {"quadrature_rad_s", offsetof(mmg_rec_truth, quadrature_rad_s)},
        {"feedthrough_re", offsetof(mmg_rec_truth, feedthrough_re)},
        {"feedthrough_im", offsetof(mmg_rec_truth, feedthrough_im)},
        {"dc_offset", offsetof(mmg_rec_truth, dc_offset)},
        {"bias_rad_s", offsetof(mmg_rec_truth, bias_rad_s)},
        {"drive_q", offsetof(mmg_rec_truth, drive_q)},
        {"drive_amplitude_rad", offsetof(mmg_rec_truth, drive_amplitude_rad)},
        {"beta_freq_hz", offsetof(mmg_rec_truth, beta_freq_hz)},
        {"beta_q", offsetof(mmg_rec_truth, beta_q)},
        {"beta_pump_ratio", offsetof(mmg_rec_truth, beta_pump_ratio)},
    };
    if (!o || o->type != MMG_JSON_OBJECT)
        return node_err(doc, obj, err, cap, "\"truth\" must be an object");
    if (check_duplicates(doc, obj, "truth", err, cap))
        return -1;
    t->present = 1;
    for (c = o->child; c != MMG_JSON_NONE; c = doc->nodes[c].next) {
        const char *key = mmg_json_key(doc, c);
        char name[160];
        size_t k;
        snprintf(name, sizeof(name), "truth.%s", key);
        for (k = 0; k < sizeof(dbl) / sizeof(dbl[0]); k++)
            if (strcmp(key, dbl[k].name) == 0)
                break;
        if (k < sizeof(dbl) / sizeof(dbl[0])) {
            double v;
            if (get_double(doc, c, name, &v, err, cap))
                return -1;
            memcpy((char *)t + dbl[k].off, &v, sizeof(v));
        } else if (!strcmp(key, "plant")) {
            const char *s = mmg_json_string(doc, c);
            if (!strcmp(s, "eq7"))
                t->plant = 0;
            else if (!strcmp(s, "eq4"))
                t->plant = 1;
            else if (!strcmp(s, "eq3"))
                t->plant = 2;
            else
                return node_err(doc, c, err, cap, "\"truth.plant\" must be \"eq7\", \"eq4\" or \"eq3\"");
        } else if (!strcmp(key, "start_at_rest")) {
            if (get_bool(doc, c, name, &t->start_at_rest, err, cap))
                return -1;
        } else if (!strcmp(key, "seed")) {
            if (get_u64(doc, c, name, &t->seed, err, cap))
                return -1;
        } else if (!strcmp(key, "inertia")) {
            if (get_vec3(doc, c, name, t->inertia, err, cap))
                return -1;
        } else if (!strcmp(key, "base_rate")) {
            if (get_vec3(doc, c, name, t->base_rate, err, cap))
                return -1;
        } else if (!strcmp(key, "base_rate_dot")) {
            if (get_vec3(doc, c, name, t->base_rate_dot, err, cap))
                return -1;
        } else {
            return node_err(doc, c, err, cap, "unknown field \"%s\"", name);
        }
    }
    return 0;
}

static int parse_positions(const mmg_json_doc *doc, size_t arr, mmg_rec_sidecar *sc, char *err, size_t cap)
{
    const mmg_json_node *a = mmg_json_node_at(doc, arr);
    size_t c, k = 0;
    if (!a || a->type != MMG_JSON_ARRAY)
        return node_err(doc, arr, err, cap, "\"positions\" must be an array");
    if (a->count > MMG_REC_MAX_EVENTS)
        return node_err(doc, arr, err, cap, "more than %d position events", MMG_REC_MAX_EVENTS);
    for (c = a->child; c != MMG_JSON_NONE; c = doc->nodes[c].next, k++) {
        const mmg_json_node *o = mmg_json_node_at(doc, c);
        mmg_rec_event *e = &sc->events[k];
        size_t m;
        int have_index = 0, have_beta = 0;
        char name[64];
        if (!o || o->type != MMG_JSON_OBJECT)
            return node_err(doc, c, err, cap, "positions[%lu] must be an object", (unsigned long)k);
        snprintf(name, sizeof(name), "positions[%lu]", (unsigned long)k);
        if (check_duplicates(doc, c, name, err, cap))
            return -1;
        memset(e, 0, sizeof(*e));
        for (m = o->child; m != MMG_JSON_NONE; m = doc->nodes[m].next) {
            const char *key = mmg_json_key(doc, m);
            char fname[96];
            snprintf(fname, sizeof(fname), "positions[%lu].%s", (unsigned long)k, key);
            if (!strcmp(key, "index")) {
                if (get_u64(doc, m, fname, &e->index, err, cap))
                    return -1;
                have_index = 1;
            } else if (!strcmp(key, "beta_rad")) {
                if (get_double(doc, m, fname, &e->beta_rad, err, cap))
                    return -1;
                have_beta = 1;
            } else if (!strcmp(key, "roll_rad")) {
                if (get_double(doc, m, fname, &e->roll_rad, err, cap))
                    return -1;
            } else if (!strcmp(key, "pitch_rad")) {
                if (get_double(doc, m, fname, &e->pitch_rad, err, cap))
                    return -1;
            } else if (!strcmp(key, "truth_rate_rad_s")) {
                if (get_double(doc, m, fname, &e->truth_rate_rad_s, err, cap))
                    return -1;
                e->has_truth_rate = 1;
            } else {
                return node_err(doc, m, err, cap, "unknown field \"%s\"", fname);
            }
        }
        if (!have_index || !have_beta)
            return node_err(doc, c, err, cap, "positions[%lu] needs \"index\" and \"beta_rad\"",
                            (unsigned long)k);
        /* the runtime's own limits (mmg_set_position / mmg_set_attitude) */
        if (fabs(e->beta_rad) > 1e3)
            return node_err(doc, c, err, cap, "positions[%lu].beta_rad = %g is beyond |beta| <= 1e3",
                            (unsigned long)k, e->beta_rad);
        if (!(fabs(e->roll_rad) < PI / 2) || !(fabs(e->pitch_rad) < PI / 2))
            return node_err(doc, c, err, cap, "positions[%lu]: roll and pitch must be within +-90 deg",
                            (unsigned long)k);
        if (k > 0 && e->index <= sc->events[k - 1].index)
            return node_err(doc, c, err, cap,
                            "positions[%lu].index = %llu does not follow positions[%lu].index = %llu",
                            (unsigned long)k, e->index, (unsigned long)(k - 1), sc->events[k - 1].index);
    }
    sc->nevents = k;
    return 0;
}

int mmg_rec_parse_sidecar(const char *text, size_t len, mmg_rec_sidecar *out, char *err, size_t errcap)
{
    mmg_json_doc doc;
    char jerr[256], msg[448];
    size_t top = 0, c, i;
    int rc = -1, have_cfg_rate = 0;
    unsigned seen = 0;
    static const char *const known[] = {"format",  "version", "generator", "comment",   "data",  "encoding",
                                        "sample_rate_hz", "samples", "config", "positions", "truth"};
    enum { NKNOWN = sizeof(known) / sizeof(known[0]) };
    const mmg_json_node *o;

    if (err && errcap)
        err[0] = '\0';
    if (!out)
        return set_err(err, errcap, "sidecar: no output struct");
    mmg_rec_sidecar_init(out);
    out->nevents = 0;
    if (!text && len)
        return set_err(err, errcap, "sidecar: no text");
    if (len > MMG_REC_MAX_SIDECAR)
        return set_err(err, errcap, "sidecar: larger than %lu bytes", (unsigned long)MMG_REC_MAX_SIDECAR);
    if (mmg_json_parse(&doc, text, len, jerr, sizeof(jerr)) != 0)
        return set_err(err, errcap, "sidecar is not valid JSON: %s", jerr);
    o = mmg_json_node_at(&doc, top);
    msg[0] = '\0';
    if (!o || o->type != MMG_JSON_OBJECT) {
        set_err(msg, sizeof(msg), "the top level must be an object");
        goto done;
    }
    if (check_duplicates(&doc, top, "", msg, sizeof(msg)))
        goto done;
    /* format and version first: a newer sidecar with new fields should say
     * "unsupported version", not "unknown field" */
    c = mmg_json_member(&doc, top, "format");
    if (c == MMG_JSON_NONE) {
        set_err(msg, sizeof(msg), "missing \"format\": \"%s\" (is this a recording sidecar?)", MMG_REC_FORMAT);
        goto done;
    }
    if (strcmp(mmg_json_string(&doc, c), MMG_REC_FORMAT) != 0) {
        node_err(&doc, c, msg, sizeof(msg), "\"format\" must be \"%s\"", MMG_REC_FORMAT);
        goto done;
    }
    c = mmg_json_member(&doc, top, "version");
    {
        unsigned long long v;
        if (c == MMG_JSON_NONE) {
            set_err(msg, sizeof(msg), "missing field \"version\"");
            goto done;
        }
        if (get_u64(&doc, c, "version", &v, msg, sizeof(msg)))
            goto done;
        if (v != MMG_REC_VERSION) {
            node_err(&doc, c, msg, sizeof(msg), "unsupported version %llu (this tool reads version %d)", v,
                     MMG_REC_VERSION);
            goto done;
        }
        out->version = (unsigned)v;
    }
    for (c = o->child; c != MMG_JSON_NONE; c = doc.nodes[c].next) {
        const char *key = mmg_json_key(&doc, c);
        for (i = 0; i < NKNOWN; i++)
            if (strcmp(key, known[i]) == 0)
                break;
        if (i == NKNOWN) {
            node_err(&doc, c, msg, sizeof(msg), "unknown field \"%s\"", key);
            goto done;
        }
        seen |= 1u << i;
        switch (i) {
        case 0:
        case 1:
            break; /* done above */
        case 2:
            if (get_string(&doc, c, "generator", out->generator, sizeof(out->generator), msg, sizeof(msg)))
                goto done;
            break;
        case 3:
            if (get_string(&doc, c, "comment", out->comment, sizeof(out->comment), msg, sizeof(msg)))
                goto done;
            break;
        case 4:
            if (get_string(&doc, c, "data", out->data, sizeof(out->data), msg, sizeof(msg)))
                goto done;
            if (!out->data[0]) {
                node_err(&doc, c, msg, sizeof(msg), "\"data\" is empty");
                goto done;
            }
            break;
        case 5: {
            const char *s = mmg_json_string(&doc, c);
            if (!strcmp(s, "f32le"))
                out->encoding = MMG_REC_F32LE;
            else if (!strcmp(s, "csv"))
                out->encoding = MMG_REC_CSV;
            else {
                node_err(&doc, c, msg, sizeof(msg), "\"encoding\" must be \"f32le\" or \"csv\"");
                goto done;
            }
            break;
        }
        case 6:
            if (get_double(&doc, c, "sample_rate_hz", &out->sample_rate_hz, msg, sizeof(msg)))
                goto done;
            if (!(out->sample_rate_hz > 0.0)) {
                node_err(&doc, c, msg, sizeof(msg), "\"sample_rate_hz\" must be positive");
                goto done;
            }
            break;
        case 7:
            if (get_u64(&doc, c, "samples", &out->samples, msg, sizeof(msg)))
                goto done;
            break;
        case 8:
            have_cfg_rate = mmg_json_member(&doc, c, "sample_rate_hz") != MMG_JSON_NONE;
            if (mmg_rec_config_from_json(&doc, c, &out->config, "config", msg, sizeof(msg)))
                goto done;
            break;
        case 9:
            if (parse_positions(&doc, c, out, msg, sizeof(msg)))
                goto done;
            break;
        case 10:
            if (parse_truth(&doc, c, &out->truth, msg, sizeof(msg)))
                goto done;
            break;
        }
    }
    for (i = 4; i <= 8; i++)
        if (!(seen & (1u << i))) {
            set_err(msg, sizeof(msg), "missing field \"%s\"", known[i]);
            goto done;
        }
    if (!(seen & (1u << 9))) {
        /* no "positions": the whole recording is at beta = 0, level */
        out->nevents = 1;
        memset(&out->events[0], 0, sizeof(out->events[0]));
    }
    if (!have_cfg_rate)
        out->config.sample_rate_hz = out->sample_rate_hz;
    else if (out->config.sample_rate_hz != out->sample_rate_hz) {
        set_err(msg, sizeof(msg), "disagrees with itself: sample_rate_hz = %.17g but "
                "config.sample_rate_hz = %.17g", out->sample_rate_hz, out->config.sample_rate_hz);
        goto done;
    }
    for (i = 0; i < out->nevents; i++)
        if (out->events[i].index >= out->samples && !(out->events[i].index == 0 && out->samples == 0)) {
            set_err(msg, sizeof(msg), "positions[%lu].index = %llu is beyond the %llu samples",
                    (unsigned long)i, out->events[i].index, out->samples);
            goto done;
        }
    rc = 0;
done:
    if (rc) {
        char *q;
        set_err(err, errcap, "sidecar%s%s", strncmp(msg, "line ", 5) == 0 ? " " : ": ", msg);
        /* one line, whatever the names in the input contain */
        for (q = err; err && errcap && *q; q++)
            if ((unsigned char)*q < 0x20)
                *q = '?';
    }
    mmg_json_free(&doc);
    return rc;
}

int mmg_rec_write_sidecar(FILE *f, const mmg_rec_sidecar *sc)
{
    size_t i;
    fprintf(f, "{\n  \"format\": \"%s\",\n  \"version\": %d,\n", MMG_REC_FORMAT, MMG_REC_VERSION);
    if (sc->generator[0]) {
        fputs("  \"generator\": ", f);
        mmg_json_write_string(f, sc->generator);
        fputs(",\n", f);
    }
    if (sc->comment[0]) {
        fputs("  \"comment\": ", f);
        mmg_json_write_string(f, sc->comment);
        fputs(",\n", f);
    }
    fputs("  \"data\": ", f);
    mmg_json_write_string(f, sc->data);
    fprintf(f, ",\n  \"encoding\": \"%s\",\n  \"sample_rate_hz\": ", mmg_rec_encoding_name(sc->encoding));
    mmg_json_write_number(f, sc->sample_rate_hz);
    fprintf(f, ",\n  \"samples\": %llu,\n  \"config\": ", sc->samples);
    mmg_rec_write_config(f, &sc->config, 2);
    fputs(",\n  \"positions\": [", f);
    for (i = 0; i < sc->nevents; i++) {
        const mmg_rec_event *e = &sc->events[i];
        fprintf(f, "%s\n    {\"index\": %llu, \"beta_rad\": ", i ? "," : "", e->index);
        mmg_json_write_number(f, e->beta_rad);
        fputs(", \"roll_rad\": ", f);
        mmg_json_write_number(f, e->roll_rad);
        fputs(", \"pitch_rad\": ", f);
        mmg_json_write_number(f, e->pitch_rad);
        if (e->has_truth_rate) {
            fputs(", \"truth_rate_rad_s\": ", f);
            mmg_json_write_number(f, e->truth_rate_rad_s);
        }
        fputc('}', f);
    }
    fputs(sc->nevents ? "\n  ]" : "]", f);
    if (sc->truth.present) {
        const mmg_rec_truth *t = &sc->truth;
        int k;
        fputs(",\n  \"truth\": {\n    \"heading_rad\": ", f);
        mmg_json_write_number(f, t->heading_rad);
        fprintf(f, ",\n    \"plant\": \"%s\",\n    \"start_at_rest\": %s,\n    \"noise_sigma\": ",
                plant_name(t->plant), t->start_at_rest ? "true" : "false");
        mmg_json_write_number(f, t->noise_sigma);
        fputs(",\n    \"force_noise_density\": ", f);
        mmg_json_write_number(f, t->force_noise_density);
        fputs(",\n    \"quadrature_rad_s\": ", f);
        mmg_json_write_number(f, t->quadrature_rad_s);
        fputs(",\n    \"feedthrough_re\": ", f);
        mmg_json_write_number(f, t->feedthrough_re);
        fputs(",\n    \"feedthrough_im\": ", f);
        mmg_json_write_number(f, t->feedthrough_im);
        fputs(",\n    \"dc_offset\": ", f);
        mmg_json_write_number(f, t->dc_offset);
        fputs(",\n    \"bias_rad_s\": ", f);
        mmg_json_write_number(f, t->bias_rad_s);
        fprintf(f, ",\n    \"seed\": %llu,\n    \"drive_q\": ", t->seed);
        mmg_json_write_number(f, t->drive_q);
        fputs(",\n    \"drive_amplitude_rad\": ", f);
        mmg_json_write_number(f, t->drive_amplitude_rad);
        {
            const char *names[3] = {"inertia", "base_rate", "base_rate_dot"};
            const double *v[3] = {t->inertia, t->base_rate, t->base_rate_dot};
            int j;
            for (j = 0; j < 3; j++) {
                fprintf(f, ",\n    \"%s\": [", names[j]);
                for (k = 0; k < 3; k++) {
                    if (k)
                        fputs(", ", f);
                    mmg_json_write_number(f, v[j][k]);
                }
                fputc(']', f);
            }
        }
        fputs(",\n    \"beta_freq_hz\": ", f);
        mmg_json_write_number(f, t->beta_freq_hz);
        fputs(",\n    \"beta_q\": ", f);
        mmg_json_write_number(f, t->beta_q);
        fputs(",\n    \"beta_pump_ratio\": ", f);
        mmg_json_write_number(f, t->beta_pump_ratio);
        fputs("\n  }", f);
    }
    fputs("\n}\n", f);
    return ferror(f) ? -1 : 0;
}

/* ---- files ------------------------------------------------------------ */

int mmg_rec_read_file(const char *path, size_t max, char **buf, size_t *len, char *err, size_t errcap)
{
    FILE *f;
    char *b = NULL;
    size_t n = 0, cap = 0;
    int is_stdin = strcmp(path, "-") == 0;
    *buf = NULL;
    *len = 0;
    f = is_stdin ? stdin : fopen(path, "rb");
    if (!f)
        return set_err(err, errcap, "cannot open %s: %s", path, strerror(errno));
    for (;;) {
        size_t got;
        if (cap - n < 4096) {
            size_t nc = cap ? 2 * cap : 8192;
            char *nb;
            if (nc > max + 1 + 8192)
                nc = max + 1 + 8192;
            nb = realloc(b, nc);
            if (!nb) {
                free(b);
                if (!is_stdin)
                    fclose(f);
                return set_err(err, errcap, "%s: out of memory", path);
            }
            b = nb;
            cap = nc;
        }
        got = fread(b + n, 1, cap - n - 1, f);
        n += got;
        if (n > max) {
            free(b);
            if (!is_stdin)
                fclose(f);
            return set_err(err, errcap, "%s is larger than %lu bytes", path, (unsigned long)max);
        }
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        free(b);
        if (!is_stdin)
            fclose(f);
        return set_err(err, errcap, "cannot read %s", path);
    }
    if (!is_stdin)
        fclose(f);
    b[n] = '\0';
    *buf = b;
    *len = n;
    return 0;
}

long long mmg_rec_file_size(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return -1;
    return (long long)st.st_size;
}

/* ---- sample streams ------------------------------------------------------ */

int mmg_rec_reader_open(mmg_rec_reader *r, const char *path, int encoding, char *err, size_t errcap)
{
    memset(r, 0, sizeof(*r));
    r->encoding = encoding;
    if (strcmp(path, "-") == 0) {
        r->f = stdin;
    } else {
        r->f = fopen(path, "rb");
        if (!r->f)
            return set_err(err, errcap, "cannot open %s: %s", path, strerror(errno));
        r->own = 1;
    }
    return 0;
}

long mmg_rec_read_f32(mmg_rec_reader *r, float *buf, size_t n)
{
    size_t got, k;
    if (r->encoding != MMG_REC_F32LE) {
        set_err(r->err, sizeof(r->err), "internal: not an f32le stream");
        return -1;
    }
    if (n > (size_t)1 << 24)
        n = (size_t)1 << 24;
    if (r->rawcap < 4 * n) {
        unsigned char *nr = realloc(r->raw, 4 * n);
        if (!nr) {
            set_err(r->err, sizeof(r->err), "out of memory");
            return -1;
        }
        r->raw = nr;
        r->rawcap = 4 * n;
    }
    got = fread(r->raw, 1, 4 * n, r->f);
    if (ferror(r->f)) {
        set_err(r->err, sizeof(r->err), "read error after %llu samples", r->count);
        return -1;
    }
    if (got % 4) {
        set_err(r->err, sizeof(r->err),
                "truncated: the data ends %lu byte(s) into float32 sample %llu (not a whole number of samples)",
                (unsigned long)(got % 4), r->count + got / 4);
        return -1;
    }
    for (k = 0; k < got / 4; k++) {
        const unsigned char *b = r->raw + 4 * k;
        uint32_t u = (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
        memcpy(&buf[k], &u, sizeof(float));
    }
    r->count += got / 4;
    if (got < 4 * n)
        r->eof = 1;
    return (long)(got / 4);
}

long mmg_rec_read_f64(mmg_rec_reader *r, double *buf, size_t n)
{
    size_t k = 0;
    char line[256];
    if (r->encoding != MMG_REC_CSV) {
        set_err(r->err, sizeof(r->err), "internal: not a CSV stream");
        return -1;
    }
    if (n > (size_t)1 << 24)
        n = (size_t)1 << 24;
    while (k < n && !r->eof) {
        size_t m = 0;
        int c, too_long = 0, nul = 0;
        char *s, *end;
        double v;
        /* one line, byte by byte: a NUL byte or an over-long line must be
         * reported, not silently cut */
        while ((c = getc(r->f)) != EOF && c != '\n') {
            if (c == 0)
                nul = 1;
            if (m + 1 < sizeof(line))
                line[m++] = (char)c;
            else
                too_long = 1;
        }
        if (c == EOF) {
            if (ferror(r->f)) {
                set_err(r->err, sizeof(r->err), "read error at line %llu", r->line + 1);
                return -1;
            }
            r->eof = 1;
            if (m == 0 && !too_long)
                break;
        }
        r->line++;
        line[m] = '\0';
        if (nul) {
            set_err(r->err, sizeof(r->err), "line %llu: NUL byte (is this a binary file? use --format f32)",
                    r->line);
            return -1;
        }
        if (too_long) {
            set_err(r->err, sizeof(r->err), "line %llu: longer than %lu characters", r->line,
                    (unsigned long)(sizeof(line) - 1));
            return -1;
        }
        s = line;
        while (*s == ' ' || *s == '\t' || *s == '\r')
            s++;
        if (*s == '\0' || *s == '#')
            continue;
        errno = 0;
        v = strtod(s, &end);
        if (end == s) {
            set_err(r->err, sizeof(r->err), "line %llu: not a number: '%.40s'", r->line, s);
            return -1;
        }
        while (*end == ' ' || *end == '\t' || *end == '\r')
            end++;
        if (*end) {
            set_err(r->err, sizeof(r->err), "line %llu: one sample per line expected, found '%.40s' after it",
                    r->line, end);
            return -1;
        }
        buf[k++] = v; /* overflow gives +-inf: a non-finite sample, as "nan" is */
    }
    r->count += k;
    return (long)k;
}

void mmg_rec_reader_close(mmg_rec_reader *r)
{
    if (r->own && r->f)
        fclose(r->f);
    free(r->raw);
    memset(r, 0, sizeof(*r));
}

int mmg_rec_write_f32le(FILE *f, const float *s, size_t n)
{
    unsigned char b[4096];
    size_t i = 0;
    while (i < n) {
        size_t k = 0;
        for (; i < n && k + 4 <= sizeof(b); i++, k += 4) {
            uint32_t u;
            memcpy(&u, &s[i], sizeof(u));
            b[k] = (unsigned char)(u & 0xFF);
            b[k + 1] = (unsigned char)((u >> 8) & 0xFF);
            b[k + 2] = (unsigned char)((u >> 16) & 0xFF);
            b[k + 3] = (unsigned char)(u >> 24);
        }
        if (fwrite(b, 1, k, f) != k)
            return -1;
    }
    return 0;
}

int mmg_rec_write_csv(FILE *f, const float *s, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (fprintf(f, "%.9g\n", (double)s[i]) < 0)
            return -1;
    return 0;
}

/* ---- paths --------------------------------------------------------------- */

int mmg_rec_has_ext(const char *path, const char *ext)
{
    size_t a = strlen(path), b = strlen(ext);
    return a > b && strcmp(path + a - b, ext) == 0;
}

int mmg_rec_strip_ext(const char *path, char *out, size_t cap)
{
    const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
    size_t n = strlen(path);
    if (dot && (!slash || dot > slash + 1))
        n = (size_t)(dot - path);
    if (n + 1 > cap)
        return -1;
    memcpy(out, path, n);
    out[n] = '\0';
    return 0;
}

int mmg_rec_join_dir(const char *sidecar, const char *name, char *out, size_t cap)
{
    const char *slash = strrchr(sidecar, '/');
    size_t d = slash ? (size_t)(slash - sidecar + 1) : 0, n = strlen(name);
    if (name[0] == '/')
        d = 0;
    if (d + n + 1 > cap)
        return -1;
    memcpy(out, sidecar, d);
    memcpy(out + d, name, n + 1);
    return 0;
}
