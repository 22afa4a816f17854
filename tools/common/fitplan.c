/* The calibration plan of `mmg-cal fit` (see fitplan.h and
 * docs/cal-fit-format.md). */
#include "fitplan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "plan line L: ..." errors (json.h) */
#define fail(doc, i, err, cap, ...) mmg_json_fail(doc, i, err, cap, "plan", __VA_ARGS__)
#define num(doc, i, name, out, err, cap) mmg_json_get_number(doc, i, "plan", name, out, err, cap)

/* A sample index or count: an exact non-negative integer below 2^53. */
static int index_num(const mmg_json_doc *doc, size_t i, const char *name, unsigned long long *out, char *err,
                     size_t cap)
{
    double v = 0.0;
    if (num(doc, i, name, &v, err, cap))
        return -1;
    if (!(v >= 0.0) || v != floor(v) || v > 9007199254740992.0)
        return fail(doc, i, err, cap, "\"%s\" must be a whole number of samples >= 0, got %g", name, v);
    *out = (unsigned long long)v;
    return 0;
}

static int boolean(const mmg_json_doc *doc, size_t i, const char *name, int *out, char *err, size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    if (!nd || nd->type != MMG_JSON_BOOL)
        return fail(doc, i, err, cap, "\"%s\" must be true or false", name);
    *out = nd->boolean;
    return 0;
}

/* Index of key in names[0..n), or -1; duplicates and unknown keys are errors. */
static int member_index(const mmg_json_doc *doc, size_t c, const char *const *names, int n, unsigned *seen,
                        const char *where, char *err, size_t cap)
{
    const char *key = mmg_json_key(doc, c);
    int k;
    for (k = 0; k < n; k++)
        if (strcmp(key, names[k]) == 0)
            break;
    if (k == n)
        return fail(doc, c, err, cap, "unknown field \"%s%s%s\"", where, *where ? "." : "", key);
    if (*seen & (1u << k))
        return fail(doc, c, err, cap, "duplicate field \"%s%s%s\"", where, *where ? "." : "", key);
    *seen |= 1u << k;
    return k;
}

static int parse_segment(const mmg_json_doc *doc, size_t node, const char *where, mmg_fitplan_segment *s,
                         char *err, size_t cap)
{
    static const char *const names[] = {"first", "count", "rate_rad_s", "pump_on"};
    const mmg_json_node *o = mmg_json_node_at(doc, node);
    char name[256];
    unsigned seen = 0;
    size_t c;
    if (!o || o->type != MMG_JSON_OBJECT)
        return fail(doc, node, err, cap, "%s must be an object", where);
    s->pump = MMG_FITPLAN_PUMP_SIDECAR;
    for (c = o->child; c != MMG_JSON_NONE; c = doc->nodes[c].next) {
        int k = member_index(doc, c, names, 4, &seen, where, err, cap), rc = 0;
        if (k < 0)
            return -1;
        snprintf(name, sizeof(name), "%s.%s", where, names[k]);
        if (k == 0)
            rc = index_num(doc, c, name, &s->first, err, cap);
        else if (k == 1)
            rc = index_num(doc, c, name, &s->count, err, cap);
        else if (k == 2)
            rc = num(doc, c, name, &s->rate_rad_s, err, cap);
        else
            rc = boolean(doc, c, name, &s->pump, err, cap);
        if (rc)
            return -1;
    }
    if ((seen & 7u) != 7u)
        return fail(doc, node, err, cap, "%s needs \"first\", \"count\" and \"rate_rad_s\"", where);
    if (s->count == 0)
        return fail(doc, node, err, cap, "%s.count must be > 0", where);
    return 0;
}

static int parse_run(const mmg_json_doc *doc, size_t node, const char *where, mmg_fitplan_run *r, char *err,
                     size_t cap)
{
    /* a whole-recording run gives rate_rad_s (and pump_on) itself; a run
     * of several stretches gives "segments" */
    static const char *const names[] = {"recording", "rate_rad_s", "pump_on", "segments"};
    const mmg_json_node *o = mmg_json_node_at(doc, node);
    char name[160];
    unsigned seen = 0;
    size_t c;
    if (!o || o->type != MMG_JSON_OBJECT)
        return fail(doc, node, err, cap, "%s must be an object", where);
    r->line = o->line;
    r->seg[0].pump = MMG_FITPLAN_PUMP_SIDECAR;
    for (c = o->child; c != MMG_JSON_NONE; c = doc->nodes[c].next) {
        int k = member_index(doc, c, names, 4, &seen, where, err, cap);
        const mmg_json_node *v = mmg_json_node_at(doc, c);
        if (k < 0)
            return -1;
        snprintf(name, sizeof(name), "%s.%s", where, names[k]);
        if (k == 0) {
            if (v->type != MMG_JSON_STRING || v->str_len == 0 || v->str_len >= sizeof(r->recording))
                return fail(doc, c, err, cap, "\"%s\" must be the path of a recording's sidecar (.json)", name);
            memcpy(r->recording, mmg_json_string(doc, c), v->str_len + 1);
        } else if (k == 1) {
            if (num(doc, c, name, &r->seg[0].rate_rad_s, err, cap))
                return -1;
        } else if (k == 2) {
            if (boolean(doc, c, name, &r->seg[0].pump, err, cap))
                return -1;
        } else {
            size_t e;
            if (v->type != MMG_JSON_ARRAY || v->count < 1 || v->count > MMG_FITPLAN_MAX_SEGMENTS)
                return fail(doc, c, err, cap, "\"%s\" must be an array of 1 to %d segments", name,
                            MMG_FITPLAN_MAX_SEGMENTS);
            for (e = v->child; e != MMG_JSON_NONE; e = doc->nodes[e].next, r->nseg++) {
                char w[200];
                snprintf(w, sizeof(w), "%.160s[%lu]", name, (unsigned long)r->nseg);
                if (parse_segment(doc, e, w, &r->seg[r->nseg], err, cap))
                    return -1;
            }
        }
    }
    if (!(seen & 1u))
        return fail(doc, node, err, cap, "%s needs \"recording\"", where);
    if (seen & 8u) {
        if (seen & 6u)
            return fail(doc, node, err, cap,
                        "%s: \"segments\" excludes \"rate_rad_s\" and \"pump_on\" (give them per segment)", where);
    } else {
        if (!(seen & 2u))
            return fail(doc, node, err, cap, "%s needs \"rate_rad_s\" (the whole recording) or \"segments\"",
                        where);
        r->whole = 1;
        r->nseg = 1;
    }
    return 0;
}

static int parse_point(const mmg_json_doc *doc, size_t node, unsigned idx, mmg_fitplan_point *p, char *err,
                       size_t cap)
{
    static const char *const names[] = {"t", "runs"};
    const mmg_json_node *o = mmg_json_node_at(doc, node);
    char where[64];
    unsigned seen = 0;
    size_t c;
    snprintf(where, sizeof(where), "points[%u]", idx);
    if (!o || o->type != MMG_JSON_OBJECT)
        return fail(doc, node, err, cap, "points[%u] must be an object", idx);
    for (c = o->child; c != MMG_JSON_NONE; c = doc->nodes[c].next) {
        int k = member_index(doc, c, names, 2, &seen, where, err, cap);
        const mmg_json_node *v = mmg_json_node_at(doc, c);
        size_t e;
        if (k < 0)
            return -1;
        if (k == 0) {
            if (num(doc, c, "t", &p->t_celsius, err, cap))
                return -1;
            if (!(fabs(p->t_celsius) <= 1000.0))
                return fail(doc, c, err, cap, "%s.t must be a temperature in deg C within +-1000", where);
            continue;
        }
        if (v->type != MMG_JSON_ARRAY || v->count < 1 || v->count > MMG_FITPLAN_MAX_RUNS)
            return fail(doc, c, err, cap, "%s.runs must be an array of 1 to %d runs", where, MMG_FITPLAN_MAX_RUNS);
        p->runs = calloc(v->count, sizeof(*p->runs));
        if (!p->runs)
            return fail(doc, c, err, cap, "out of memory");
        for (e = v->child; e != MMG_JSON_NONE; e = doc->nodes[e].next, p->nruns++) {
            char w[96];
            snprintf(w, sizeof(w), "%s.runs[%lu]", where, (unsigned long)p->nruns);
            if (parse_run(doc, e, w, &p->runs[p->nruns], err, cap))
                return -1;
        }
    }
    if (seen != 3u)
        return fail(doc, node, err, cap, "points[%u] needs \"t\" (deg C) and \"runs\"", idx);
    return 0;
}

static int parse_top(mmg_fitplan *plan, char *err, size_t cap)
{
    static const char *const names[] = {"format", "version", "comment", "config", "t_min", "t_max", "points"};
    const mmg_json_doc *doc = &plan->doc;
    const mmg_json_node *o = mmg_json_node_at(doc, 0);
    unsigned seen = 0;
    size_t c;
    double v = 0.0;
    if (!o || o->type != MMG_JSON_OBJECT)
        return fail(doc, 0, err, cap, "the top level must be an object");
    c = mmg_json_member(doc, 0, "format");
    if (c == MMG_JSON_NONE || strcmp(mmg_json_string(doc, c), MMG_FITPLAN_FORMAT) != 0)
        return fail(doc, c == MMG_JSON_NONE ? 0 : c, err, cap, "\"format\" must be \"%s\"", MMG_FITPLAN_FORMAT);
    c = mmg_json_member(doc, 0, "version");
    if (c == MMG_JSON_NONE || num(doc, c, "version", &v, err, cap) || v != MMG_FITPLAN_VERSION)
        return fail(doc, c == MMG_JSON_NONE ? 0 : c, err, cap, "\"version\" must be %d", MMG_FITPLAN_VERSION);
    for (c = o->child; c != MMG_JSON_NONE; c = doc->nodes[c].next) {
        int k = member_index(doc, c, names, 7, &seen, "", err, cap);
        const mmg_json_node *nd = mmg_json_node_at(doc, c);
        if (k < 0)
            return -1;
        if (k == 2) {
            if (nd->type != MMG_JSON_STRING)
                return fail(doc, c, err, cap, "\"comment\" must be a string");
            snprintf(plan->comment, sizeof(plan->comment), "%s", mmg_json_string(doc, c));
        } else if (k == 3) {
            mmg_config probe; /* validate the members now; they are applied later */
            mmg_config_init(&probe);
            if (mmg_rec_config_from_json(doc, c, &probe, "config", err, cap))
                return -1;
            plan->have_config = 1;
            plan->config_node = c;
        } else if (k == 4 || k == 5) {
            if (num(doc, c, names[k], k == 4 ? &plan->t_min : &plan->t_max, err, cap))
                return -1;
        } else if (k == 6) {
            size_t e;
            if (nd->type != MMG_JSON_ARRAY || nd->count < 1 || nd->count > MMG_FITPLAN_MAX_POINTS)
                return fail(doc, c, err, cap, "\"points\" must be an array of 1 to %d temperature points",
                            MMG_FITPLAN_MAX_POINTS);
            for (e = nd->child; e != MMG_JSON_NONE; e = doc->nodes[e].next) {
                size_t idx = plan->npoints++; /* counted first: its runs are freed on failure */
                mmg_fitplan_point *p = &plan->points[idx];
                if (parse_point(doc, e, (unsigned)idx, p, err, cap))
                    return -1;
                if (idx > 0 && !(p->t_celsius > plan->points[idx - 1].t_celsius))
                    return fail(doc, e, err, cap, "points[%lu].t = %g does not increase (previous %g)",
                                (unsigned long)idx, p->t_celsius, plan->points[idx - 1].t_celsius);
            }
        }
    }
    if (!(seen & 64u))
        return fail(doc, 0, err, cap, "needs \"points\" (temperature points with their runs)");
    if (((seen >> 4) & 1u) != ((seen >> 5) & 1u))
        return fail(doc, 0, err, cap, "give both \"t_min\" and \"t_max\", or neither");
    plan->have_range = (seen >> 4) & 1u;
    if (plan->have_range) {
        double t = plan->points[0].t_celsius;
        if (plan->npoints > 1)
            return fail(doc, 0, err, cap,
                        "\"t_min\"/\"t_max\" are for a single point; with several the points span the table");
        if (!(plan->t_min <= t && t <= plan->t_max && plan->t_max > plan->t_min))
            return fail(doc, 0, err, cap, "need t_min <= t = %g <= t_max and t_max > t_min", t);
    }
    return 0;
}

int mmg_fitplan_parse(char *text, size_t len, mmg_fitplan *plan, char *err, size_t errcap)
{
    char jerr[256];
    if (err && errcap)
        err[0] = '\0';
    memset(plan, 0, sizeof(*plan));
    plan->text = text;
    if (mmg_json_parse(&plan->doc, text, len, jerr, sizeof(jerr))) {
        if (err && errcap)
            snprintf(err, errcap, "plan is not valid JSON: %s", jerr);
        mmg_fitplan_free(plan);
        return -1;
    }
    if (parse_top(plan, err, errcap)) {
        char *q;
        for (q = err; err && errcap && *q; q++) /* one line, whatever the names contain */
            if ((unsigned char)*q < 0x20)
                *q = '?';
        mmg_fitplan_free(plan);
        return -1;
    }
    return 0;
}

int mmg_fitplan_apply_config(const mmg_fitplan *plan, mmg_config *cfg, char *err, size_t errcap)
{
    if (!plan->have_config)
        return 0;
    return mmg_rec_config_from_json(&plan->doc, plan->config_node, cfg, "config", err, errcap);
}

void mmg_fitplan_free(mmg_fitplan *plan)
{
    size_t k;
    for (k = 0; k < plan->npoints; k++)
        free(plan->points[k].runs);
    mmg_json_free(&plan->doc);
    free(plan->text);
    memset(plan, 0, sizeof(*plan));
}
