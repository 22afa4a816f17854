/* Temperature-model file of `mmg-cal build` (see calmodel.h and
 * docs/cal-model-format.md). */
#include "calmodel.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

#include "json.h"
#include "recording.h"

const char *const mmg_calmodel_names[MMG_CALMODEL_NQ] = {"f0_hz", "q", "pump_depth", "pump_phase_rad", "scale"};

/* "model line L: ..." errors (json.h) */
#define fail(doc, i, err, cap, ...) mmg_json_fail(doc, i, err, cap, "model", __VA_ARGS__)
#define num(doc, i, name, out, err, cap) mmg_json_get_number(doc, i, "model", name, out, err, cap)

static int qindex(const char *key)
{
    int k;
    for (k = 0; k < MMG_CALMODEL_NQ; k++)
        if (strcmp(key, mmg_calmodel_names[k]) == 0)
            return k;
    return -1;
}

static int parse_points(const mmg_json_doc *doc, size_t arr, mmg_calmodel_file *out, char *err, size_t cap)
{
    const mmg_json_node *a = mmg_json_node_at(doc, arr);
    size_t c;
    unsigned k = 0;
    if (!a || a->type != MMG_JSON_ARRAY)
        return fail(doc, arr, err, cap, "\"points\" must be an array of objects");
    if (a->count < 2 || a->count > MMG_CALMODEL_MAX_POINTS)
        return fail(doc, arr, err, cap, "\"points\" needs 2 … %d points, has %lu", MMG_CALMODEL_MAX_POINTS,
                    (unsigned long)a->count);
    for (c = a->child; c != MMG_JSON_NONE; c = doc->nodes[c].next, k++) {
        const mmg_json_node *o = mmg_json_node_at(doc, c);
        size_t m;
        int have_t = 0;
        unsigned seen = 0;
        if (!o || o->type != MMG_JSON_OBJECT)
            return fail(doc, c, err, cap, "points[%u] must be an object", k);
        for (m = o->child; m != MMG_JSON_NONE; m = doc->nodes[m].next) {
            const char *key = mmg_json_key(doc, m);
            char name[96];
            int q = qindex(key);
            snprintf(name, sizeof(name), "points[%u].%s", k, key);
            if (!strcmp(key, "t")) {
                if (have_t)
                    return fail(doc, m, err, cap, "duplicate field \"%s\"", name);
                if (num(doc, m, name, &out->t[k], err, cap))
                    return -1;
                have_t = 1;
            } else if (q >= 0) {
                if (seen & (1u << q))
                    return fail(doc, m, err, cap, "duplicate field \"%s\"", name);
                seen |= 1u << q;
                if (num(doc, m, name, &out->pts[q][k], err, cap))
                    return -1;
                out->pts_have[q][k] = 1;
            } else {
                return fail(doc, m, err, cap, "unknown field \"%s\"", name);
            }
        }
        if (!have_t)
            return fail(doc, c, err, cap, "points[%u] needs \"t\" (temperature, deg C)", k);
        if (k > 0 && !(out->t[k] > out->t[k - 1]))
            return fail(doc, c, err, cap, "points[%u].t = %g does not increase (previous %g)", k, out->t[k],
                        out->t[k - 1]);
    }
    out->npoints = k;
    return 0;
}

int mmg_calmodel_parse(const char *text, size_t len, mmg_calmodel_file *out, char *err, size_t errcap)
{
    mmg_json_doc doc;
    char jerr[256];
    size_t c, top = 0;
    unsigned seen = 0;
    int rc = -1, poly_given = 0;
    const mmg_json_node *o;
    static const char *const known[] = {"format", "version", "comment", "config", "t_ref",
                                        "t_min",  "t_max",   "grid",    "points"};
    enum { NKNOWN = sizeof(known) / sizeof(known[0]) };

    if (err && errcap)
        err[0] = '\0';
    if (!out)
        return -1;
    memset(out, 0, sizeof(*out));
    mmg_config_init(&out->config);
    if (mmg_json_parse(&doc, text, len, jerr, sizeof(jerr))) {
        if (err && errcap)
            snprintf(err, errcap, "model is not valid JSON: %s", jerr);
        return -1;
    }
    o = mmg_json_node_at(&doc, top);
    if (!o || o->type != MMG_JSON_OBJECT) {
        fail(&doc, top, err, errcap, "the top level must be an object");
        goto done;
    }
    c = mmg_json_member(&doc, top, "format");
    if (c == MMG_JSON_NONE || strcmp(mmg_json_string(&doc, c), MMG_CALMODEL_FORMAT) != 0) {
        fail(&doc, c == MMG_JSON_NONE ? top : c, err, errcap, "\"format\" must be \"%s\"", MMG_CALMODEL_FORMAT);
        goto done;
    }
    c = mmg_json_member(&doc, top, "version");
    {
        double v = 0.0;
        if (c == MMG_JSON_NONE || num(&doc, c, "version", &v, err, errcap) || v != MMG_CALMODEL_VERSION) {
            fail(&doc, c == MMG_JSON_NONE ? top : c, err, errcap, "\"version\" must be %d", MMG_CALMODEL_VERSION);
            goto done;
        }
    }
    for (c = o->child; c != MMG_JSON_NONE; c = doc.nodes[c].next) {
        const char *key = mmg_json_key(&doc, c);
        const mmg_json_node *nd = mmg_json_node_at(&doc, c);
        size_t i;
        int q = qindex(key);
        unsigned bit;
        for (i = 0; i < NKNOWN; i++)
            if (strcmp(key, known[i]) == 0)
                break;
        if (i == NKNOWN && q < 0) {
            fail(&doc, c, err, errcap, "unknown field \"%s\"", key);
            goto done;
        }
        bit = i < NKNOWN ? 1u << i : 1u << (NKNOWN + (unsigned)q);
        if (seen & bit) {
            fail(&doc, c, err, errcap, "duplicate field \"%s\"", key);
            goto done;
        }
        seen |= bit;
        if (q >= 0) {
            size_t e;
            int k = 0;
            if (!nd || nd->type != MMG_JSON_ARRAY || nd->count < 1 || nd->count > 4) {
                fail(&doc, c, err, errcap, "\"%s\" must be an array of 1 to 4 polynomial coefficients", key);
                goto done;
            }
            for (e = nd->child; e != MMG_JSON_NONE && k < 4; e = doc.nodes[e].next, k++)
                if (num(&doc, e, key, &out->poly[q][k], err, errcap))
                    goto done;
            out->poly_n[q] = k;
            poly_given = 1;
            continue;
        }
        switch (i) {
        case 2: {
            if (!nd || nd->type != MMG_JSON_STRING) {
                fail(&doc, c, err, errcap, "\"comment\" must be a string");
                goto done;
            }
            snprintf(out->comment, sizeof(out->comment), "%s", mmg_json_string(&doc, c));
            break;
        }
        case 3:
            if (mmg_rec_config_from_json(&doc, c, &out->config, "config", err, errcap))
                goto done;
            break;
        case 4:
            if (num(&doc, c, "t_ref", &out->t_ref, err, errcap))
                goto done;
            out->have_t_ref = 1;
            break;
        case 5:
            if (num(&doc, c, "t_min", &out->t_min, err, errcap))
                goto done;
            break;
        case 6:
            if (num(&doc, c, "t_max", &out->t_max, err, errcap))
                goto done;
            break;
        case 7: {
            double g = 0.0;
            if (num(&doc, c, "grid", &g, err, errcap))
                goto done;
            if (g != floor(g) || g < 2 || g > MMG_CALMODEL_MAX_POINTS) {
                fail(&doc, c, err, errcap, "\"grid\" must be an integer in [2, %d]", MMG_CALMODEL_MAX_POINTS);
                goto done;
            }
            out->grid = (unsigned)g;
            out->have_grid = 1;
            break;
        }
        case 8:
            if (parse_points(&doc, c, out, err, errcap))
                goto done;
            break;
        default:
            break;
        }
    }
    if (((seen >> 5) & 1u) != ((seen >> 6) & 1u)) {
        fail(&doc, top, err, errcap, "give both \"t_min\" and \"t_max\", or neither");
        goto done;
    }
    out->have_range = (seen >> 5) & 1u;
    if (out->npoints && (poly_given || out->have_range || out->have_grid)) {
        fail(&doc, top, err, errcap,
             "\"points\" (a tabulated model) excludes the polynomial fields, \"t_min\", \"t_max\" and \"grid\"");
        goto done;
    }
    if (out->have_range && !(out->t_max > out->t_min)) {
        fail(&doc, top, err, errcap, "\"t_max\" must be above \"t_min\"");
        goto done;
    }
    rc = 0;
done:
    mmg_json_free(&doc);
    if (rc && err) {
        char *q;
        for (q = err; errcap && *q; q++) /* one line, whatever the input's names contain */
            if ((unsigned char)*q < 0x20)
                *q = '?';
    }
    return rc;
}

void mmg_calmodel_finish(mmg_calmodel_file *out)
{
    mmg_cal_model *m = &out->model;
    double *poly[MMG_CALMODEL_NQ];
    double cfgv[MMG_CALMODEL_NQ];
    int q, k;
    unsigned i;
    mmg_cal_model_init(&out->config, m);
    poly[0] = m->f0_hz;
    poly[1] = m->q;
    poly[2] = m->pump_depth;
    poly[3] = m->pump_phase_rad;
    poly[4] = m->scale;
    cfgv[0] = out->config.sense_freq_hz;
    cfgv[1] = out->config.sense_q;
    cfgv[2] = out->config.pump_depth;
    cfgv[3] = out->config.pump_phase_rad;
    cfgv[4] = out->config.scale_factor;
    if (out->have_t_ref)
        m->t_ref = out->t_ref;
    if (out->have_range) {
        m->t_min = out->t_min;
        m->t_max = out->t_max;
    }
    if (out->have_grid)
        m->grid = out->grid;
    for (q = 0; q < MMG_CALMODEL_NQ; q++)
        if (out->poly_n[q] > 0)
            for (k = 0; k < 4; k++)
                poly[q][k] = k < out->poly_n[q] ? out->poly[q][k] : 0.0;
    m->npoints = out->npoints;
    if (out->npoints) {
        for (q = 0; q < MMG_CALMODEL_NQ; q++)
            for (i = 0; i < out->npoints; i++)
                if (!out->pts_have[q][i])
                    out->pts[q][i] = cfgv[q];
        m->t_pts = out->t;
        m->f0_pts = out->pts[0];
        m->q_pts = out->pts[1];
        m->m_pts = out->pts[2];
        m->phase_pts = out->pts[3];
        m->scale_pts = out->pts[4];
    }
}

int mmg_calmodel_write_table(const mmg_config *cfg, const mmg_cal_model *m, const char *path, const char *source,
                             int quiet)
{
    size_t len = 0;
    void *buf;
    FILE *f;
    int rc = mmg_cal_table_build(cfg, m, NULL, 0, &len);
    if (rc == MMG_E_BUFFER || rc == MMG_OK) {
        buf = malloc(len ? len : 1);
        if (!buf) {
            cli_error("out of memory");
            return 1;
        }
        rc = mmg_cal_table_build(cfg, m, buf, len, &len);
    } else {
        buf = NULL;
    }
    if (rc != MMG_OK) {
        cli_error("%s: cannot build the table: %s (%s)", source, mmg_strerror(rc), cli_err_name(rc));
        free(buf);
        return EXIT_DATA;
    }
    f = fopen(path, "wb");
    if (!f || fwrite(buf, 1, len, f) != len || fclose(f)) {
        cli_error("cannot write %s: %s", path, strerror(errno));
        free(buf);
        return 1;
    }
    if (!quiet) {
        mmg_cal_table_info info;
        info.struct_size = sizeof(info);
        mmg_cal_table_check(buf, len, &info);
        fprintf(stderr, "mmg-cal: %s: %u points over %g ... %g deg C (t_ref %g), %lu bytes\n", path, info.points,
                info.t_min, info.t_max, info.t_ref, (unsigned long)len);
    }
    free(buf);
    return 0;
}
