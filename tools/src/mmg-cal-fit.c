/* `mmg-cal fit PLAN.json`: identify f0, Q, m, φ_p and the scale factor
 * from calibration recordings (mmg_cal_fit), one fit per temperature point
 * of the plan (docs/cal-fit-format.md), then write the calibration table
 * the runtime loads and, optionally, the temperature model behind it. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cal_fit_cmd.h"
#include "calmodel.h"
#include "cli.h"
#include "fitplan.h"
#include "json.h"
#include "mmg/cal.h"
#include "recording.h"
#include "replay.h"

#define MAX_FLAGS 64
#define SINGLE_POINT_HALF_RANGE 0.5 /* °C: a one-temperature table claims no more */

/* parameter names, in mmg_cal_fit_result order (f0, Q, m, φ_p, scale) */
#define pname mmg_calmodel_names

/* One recording, loaded whole. */
typedef struct loaded {
    char path[2 * MMG_REC_PATH_MAX + 8];
    mmg_rec_sidecar *sc; /* heap */
    float *f32;
    double *f64;
    size_t n;
} loaded;

typedef struct fit_job {
    mmg_fitplan plan;
    const char *plan_path;
    size_t nrec;
    loaded *rec;              /* nrec, in plan order (points, then runs) */
    mmg_config nominal;
    mmg_cal_fit_result *res;  /* one per point */
} fit_job;

static void free_job(fit_job *j)
{
    size_t k;
    for (k = 0; k < j->nrec; k++) {
        free(j->rec[k].sc);
        free(j->rec[k].f32);
        free(j->rec[k].f64);
    }
    free(j->rec);
    free(j->res);
    mmg_fitplan_free(&j->plan);
}

/* Read a recording (sidecar + data) whole into memory. */
static int load_recording(const char *plan_path, const mmg_fitplan_run *run, loaded *out)
{
    mmg_replay rp;
    char err[1280], path[2 * MMG_REC_PATH_MAX + 8];
    long got;
    int rc;
    if (mmg_rec_join_dir(plan_path, run->recording, path, sizeof(path))) {
        cli_error("%s line %u: recording path too long", plan_path, run->line);
        return EXIT_DATA;
    }
    snprintf(out->path, sizeof(out->path), "%s", path);
    if (!mmg_rec_has_ext(path, ".json")) {
        cli_error("%s line %u: \"recording\" must name a sidecar (.json), got %s", plan_path, run->line, path);
        return EXIT_DATA;
    }
    rc = mmg_replay_open(&rp, path, NULL, 0, -1, 1, err, sizeof(err));
    if (!rc)
        rc = mmg_replay_check_size(&rp, err, sizeof(err));
    if (!rc && strcmp(rp.data_path, "-") == 0) {
        snprintf(err, sizeof(err), "%s: the data of a calibration recording must be a file, not stdin", path);
        rc = EXIT_DATA;
    }
    if (!rc && (rp.expected == 0 || rp.expected > ((unsigned long long)1 << 32))) {
        snprintf(err, sizeof(err), "%s: %llu samples (want 1 ... 2^32)", path, rp.expected);
        rc = EXIT_DATA;
    }
    if (!rc)
        rc = mmg_replay_open_data(&rp, err, sizeof(err));
    if (rc) {
        cli_error("%s", err);
        mmg_replay_free(&rp);
        return rc;
    }
    out->n = (size_t)rp.expected;
    if (rp.encoding == MMG_REC_F32LE)
        out->f32 = malloc(out->n * sizeof(float) + sizeof(float));
    else
        out->f64 = malloc(out->n * sizeof(double) + sizeof(double));
    if (!out->f32 && !out->f64) {
        cli_error("%s: out of memory for %lu samples", path, (unsigned long)out->n);
        mmg_replay_free(&rp);
        return 1;
    }
    /* one sample more than expected: an excess is detected, not ignored */
    got = out->f32 ? mmg_rec_read_f32(&rp.rd, out->f32, out->n + 1) : mmg_rec_read_f64(&rp.rd, out->f64, out->n + 1);
    if (got < 0 || (size_t)got != out->n) {
        if (got < 0)
            cli_error("%s: %s", mmg_replay_data_name(&rp), rp.rd.err);
        else
            cli_error("%s: %s: %ld samples, the sidecar says %lu", mmg_replay_data_name(&rp),
                      (size_t)got < out->n ? "truncated" : "the sidecar disagrees with the data", got,
                      (unsigned long)out->n);
        mmg_replay_free(&rp);
        return EXIT_DATA;
    }
    out->sc = rp.sc; /* keep the sidecar */
    rp.sc = NULL;
    mmg_replay_free(&rp);
    return 0;
}

/* The fit takes these from the nominal configuration as known: every
 * recording must have been made with them. */
static int check_known(const fit_job *j, const loaded *r)
{
    static const struct {
        const char *name;
        size_t off;
    } known[] = {{"sample_rate_hz", offsetof(mmg_config, sample_rate_hz)},
                 {"drive_freq_hz", offsetof(mmg_config, drive_freq_hz)},
                 {"drive_phase_rad", offsetof(mmg_config, drive_phase_rad)},
                 {"pump_freq_hz", offsetof(mmg_config, pump_freq_hz)}};
    size_t k;
    for (k = 0; k < sizeof(known) / sizeof(known[0]); k++) {
        double a, b;
        memcpy(&a, (const char *)&r->sc->config + known[k].off, sizeof(a));
        memcpy(&b, (const char *)&j->nominal + known[k].off, sizeof(b));
        if (a != b) {
            cli_error("%s: config.%s = %.17g contradicts the nominal %.17g (the fit takes it as known; "
                      "calibrate recordings of one setup together)",
                      r->path, known[k].name, a, b);
            return EXIT_DATA;
        }
    }
    return 0;
}

/* The segments of one run, resolved against its recording. */
static int resolve_segments(const fit_job *j, const mmg_fitplan_run *run, const loaded *r, mmg_cal_segment *seg)
{
    int sidecar_on = r->sc->config.pump_depth > 0.0;
    size_t k;
    for (k = 0; k < run->nseg; k++) {
        const mmg_fitplan_segment *s = &run->seg[k];
        unsigned long long first = run->whole ? 0 : s->first, count = run->whole ? r->n : s->count;
        if (first > r->n || count > r->n - first) {
            cli_error("%s line %u: segment %lu [%llu, %llu) is outside the recording's %lu samples", j->plan_path,
                      run->line, (unsigned long)k, first, first + count, (unsigned long)r->n);
            return EXIT_DATA;
        }
        if (s->pump != MMG_FITPLAN_PUMP_SIDECAR && s->pump != sidecar_on) {
            cli_error("%s line %u: segment %lu says pump_on %s but %s was recorded with pump_depth %g",
                      j->plan_path, run->line, (unsigned long)k, s->pump ? "true" : "false", r->path,
                      r->sc->config.pump_depth);
            return EXIT_DATA;
        }
        seg[k].first = (size_t)first;
        seg[k].count = (size_t)count;
        seg[k].rate_rad_s = s->rate_rad_s;
        seg[k].pump_on = sidecar_on;
    }
    return 0;
}

static int fit_point(fit_job *j, size_t p, size_t rec0, int quiet)
{
    const mmg_fitplan_point *pt = &j->plan.points[p];
    mmg_cal_run *runs = calloc(pt->nruns, sizeof(*runs));
    mmg_cal_segment *seg = calloc(pt->nruns * MMG_FITPLAN_MAX_SEGMENTS, sizeof(*seg));
    mmg_cal_fit_result *f = &j->res[p];
    size_t k;
    int rc = 0;
    if (!runs || !seg) {
        free(runs);
        free(seg);
        cli_error("out of memory");
        return 1;
    }
    for (k = 0; k < pt->nruns && !rc; k++) {
        const loaded *r = &j->rec[rec0 + k];
        mmg_cal_segment *s = seg + k * MMG_FITPLAN_MAX_SEGMENTS;
        rc = resolve_segments(j, &pt->runs[k], r, s);
        runs[k].struct_size = sizeof(runs[k]);
        runs[k].samples_f32 = r->f32;
        runs[k].samples_f64 = r->f64;
        runs[k].n = r->n;
        runs[k].segments = s;
        runs[k].nsegments = pt->runs[k].nseg;
    }
    if (!rc) {
        if (!quiet)
            fprintf(stderr, "mmg-cal: fitting t = %g deg C: %lu recordings...\n", pt->t_celsius,
                    (unsigned long)pt->nruns);
        f->struct_size = sizeof(*f);
        rc = mmg_cal_fit(&j->nominal, runs, pt->nruns, f);
        if (rc != MMG_OK) {
            /* the message names the run and segment in the point's order */
            cli_error("fit at t = %g deg C: %s (%s)%s%s", pt->t_celsius, mmg_strerror(rc), cli_err_name(rc),
                      f->message[0] ? ": " : "", f->message);
            rc = rc == MMG_E_NOMEM ? 1 : EXIT_DATA;
        }
    }
    free(runs);
    free(seg);
    return rc;
}

static void print_text(const fit_job *j)
{
    static const char *const unit[MMG_CAL_NPARAMS] = {"Hz", "", "", "rad", "/(rad/s)"};
    const double *nom[MMG_CAL_NPARAMS] = {&j->nominal.sense_freq_hz, &j->nominal.sense_q, &j->nominal.pump_depth,
                                          &j->nominal.pump_phase_rad, &j->nominal.scale_factor};
    size_t p;
    int k;
    for (p = 0; p < j->plan.npoints; p++) {
        const mmg_cal_fit_result *f = &j->res[p];
        const double est[MMG_CAL_NPARAMS] = {f->f0_hz, f->q, f->pump_depth, f->pump_phase_rad, f->scale};
        printf("t = %g deg C: %d iterations, chi2/dof = %.3f (chi2 %.4g, %u dof), rcond %.3g\n",
               j->plan.points[p].t_celsius, f->iterations, f->dof ? f->chi2 / f->dof : 0.0, f->chi2, f->dof,
               f->rcond);
        printf("  %-16s %22s %12s %22s\n", "parameter", "estimate", "1-sigma", "minus nominal");
        for (k = 0; k < MMG_CAL_NPARAMS; k++)
            printf("  %-16s %22.12g %12.3g %+22.6g %s\n", pname[k], est[k], f->sigma[k], est[k] - *nom[k],
                   unit[k]);
        printf("  %-16s %+22.6g %12.3g   rad/s (%+.4f omega_E)\n", "quadrature", f->quadrature_rad_s,
               f->nuisance_sigma[0], f->quadrature_rad_s / CLI_WE);
        printf("  %-16s %+22.6g %12.3g   rad/s (%+.4f omega_E)\n", "rate offset", f->bias_rad_s,
               f->nuisance_sigma[1], f->bias_rad_s / CLI_WE);
        printf("  %-16s %+.6g%+.6gi (sigma %.3g, %.3g)\n", "feedthrough", f->feedthrough[0], f->feedthrough[1],
               f->nuisance_sigma[2], f->nuisance_sigma[3]);
    }
}

static void num_json(FILE *o, const char *key, double v, const char *after)
{
    fprintf(o, "\"%s\": ", key);
    mmg_json_write_number(o, v);
    fputs(after, o);
}

static void print_json(const fit_job *j, const char *table)
{
    size_t p;
    int a, b;
    fputs("{\n  \"points\": [", stdout);
    for (p = 0; p < j->plan.npoints; p++) {
        const mmg_cal_fit_result *f = &j->res[p];
        const double est[MMG_CAL_NPARAMS] = {f->f0_hz, f->q, f->pump_depth, f->pump_phase_rad, f->scale};
        printf("%s\n    {", p ? "," : "");
        num_json(stdout, "t", j->plan.points[p].t_celsius, ", ");
        for (a = 0; a < MMG_CAL_NPARAMS; a++)
            num_json(stdout, pname[a], est[a], ", ");
        fputs("\"sigma\": {", stdout);
        for (a = 0; a < MMG_CAL_NPARAMS; a++)
            num_json(stdout, pname[a], f->sigma[a], a + 1 < MMG_CAL_NPARAMS ? ", " : "}, ");
        fputs("\"cov\": [", stdout);
        for (a = 0; a < MMG_CAL_NPARAMS; a++) {
            fputs(a ? ", [" : "[", stdout);
            for (b = 0; b < MMG_CAL_NPARAMS; b++) {
                mmg_json_write_number(stdout, f->cov[a][b]);
                fputs(b + 1 < MMG_CAL_NPARAMS ? ", " : "]", stdout);
            }
        }
        fputs("], ", stdout);
        num_json(stdout, "quadrature_rad_s", f->quadrature_rad_s, ", ");
        num_json(stdout, "bias_rad_s", f->bias_rad_s, ", ");
        fputs("\"feedthrough\": [", stdout);
        mmg_json_write_number(stdout, f->feedthrough[0]);
        fputs(", ", stdout);
        mmg_json_write_number(stdout, f->feedthrough[1]);
        fputs("], \"nuisance_sigma\": [", stdout);
        for (a = 0; a < 4; a++) {
            mmg_json_write_number(stdout, f->nuisance_sigma[a]);
            fputs(a < 3 ? ", " : "], ", stdout);
        }
        num_json(stdout, "chi2", f->chi2, ", ");
        printf("\"dof\": %u, ", f->dof);
        num_json(stdout, "rcond", f->rcond, ", ");
        printf("\"iterations\": %d}", f->iterations);
    }
    fputs("\n  ],\n  \"table\": ", stdout);
    if (table)
        mmg_json_write_string(stdout, table);
    else
        fputs("null", stdout);
    fputs("\n}\n", stdout);
}

/* The fitted points as a temperature-model file (calmodel.h), turned into
 * an mmg_cal_model by mmg_calmodel_finish: constant over a small range for
 * one point, tabulated (interpolated by the runtime) for several. */
static void make_model(const fit_job *j, mmg_calmodel_file *mf)
{
    size_t n = j->plan.npoints, p;
    int q;
    memset(mf, 0, sizeof(*mf));
    mf->config = j->nominal;
    mf->have_t_ref = 1;
    mf->t_ref = j->plan.points[0].t_celsius;
    for (p = 0; p < n; p++) {
        const mmg_cal_fit_result *f = &j->res[p];
        const double est[MMG_CAL_NPARAMS] = {f->f0_hz, f->q, f->pump_depth, f->pump_phase_rad, f->scale};
        mf->t[p] = j->plan.points[p].t_celsius;
        for (q = 0; q < MMG_CAL_NPARAMS; q++) {
            mf->pts[q][p] = est[q];
            mf->pts_have[q][p] = 1;
            if (n == 1) { /* constant polynomials */
                mf->poly[q][0] = est[q];
                mf->poly_n[q] = 1;
            }
        }
    }
    if (n == 1) {
        mf->have_range = 1;
        mf->t_min = j->plan.have_range ? j->plan.t_min : mf->t_ref - SINGLE_POINT_HALF_RANGE;
        mf->t_max = j->plan.have_range ? j->plan.t_max : mf->t_ref + SINGLE_POINT_HALF_RANGE;
    } else {
        mf->npoints = (unsigned)n;
    }
    mmg_calmodel_finish(mf);
}

/* The model as an mmg-cal-model file (docs/cal-model-format.md), so that
 * `mmg-cal build` rebuilds the same table. */
static int write_model(const char *path, const mmg_calmodel_file *mf)
{
    FILE *f = fopen(path, "w");
    unsigned p;
    int q;
    if (!f) {
        cli_error("cannot write %s: %s", path, strerror(errno));
        return 1;
    }
    fprintf(f, "{\n  \"format\": \"%s\",\n  \"version\": %d,\n  \"comment\": ", MMG_CALMODEL_FORMAT,
            MMG_CALMODEL_VERSION);
    mmg_json_write_string(f, "fitted by mmg-cal fit");
    fputs(",\n  \"config\": ", f);
    mmg_rec_write_config(f, &mf->config, 2);
    fputs(",\n  ", f);
    num_json(f, "t_ref", mf->t_ref, ",\n  ");
    if (mf->npoints == 0) {
        num_json(f, "t_min", mf->t_min, ", ");
        num_json(f, "t_max", mf->t_max, ",\n  ");
        for (q = 0; q < MMG_CAL_NPARAMS; q++) {
            fprintf(f, "\"%s\": [", pname[q]);
            mmg_json_write_number(f, mf->poly[q][0]);
            fputs(q + 1 < MMG_CAL_NPARAMS ? "],\n  " : "]\n", f);
        }
    } else {
        fputs("\"points\": [", f);
        for (p = 0; p < mf->npoints; p++) {
            fprintf(f, "%s\n    {", p ? "," : "");
            num_json(f, "t", mf->t[p], ", ");
            for (q = 0; q < MMG_CAL_NPARAMS; q++)
                num_json(f, pname[q], mf->pts[q][p], q + 1 < MMG_CAL_NPARAMS ? ", " : "}");
        }
        fputs("\n  ]\n", f);
    }
    fputs("}\n", f);
    if (fclose(f)) {
        cli_error("cannot write %s: %s", path, strerror(errno));
        return 1;
    }
    return 0;
}

/* Nominal = the first recording's config (pump depth and phase from the
 * first pumped one), then the plan's "config", then the command line. */
static int nominal_config(fit_job *j, char flag_names[][32], const char *const *flag_val, int nflags)
{
    char err[512];
    size_t k;
    int f;
    j->nominal = j->rec[0].sc->config;
    for (k = 0; k < j->nrec && !(j->nominal.pump_depth > 0.0); k++)
        if (j->rec[k].sc->config.pump_depth > 0.0) {
            j->nominal.pump_depth = j->rec[k].sc->config.pump_depth;
            j->nominal.pump_phase_rad = j->rec[k].sc->config.pump_phase_rad;
        }
    if (mmg_fitplan_apply_config(&j->plan, &j->nominal, err, sizeof(err))) {
        cli_error("%s: %s", j->plan_path, err);
        return EXIT_DATA;
    }
    for (f = 0; f < nflags; f++)
        cli_config_option(flag_names[f], flag_val[f], &j->nominal);
    if (!(j->nominal.pump_depth > 0.0)) {
        cli_error("%s: no recording has the pump on and no nominal pump depth is given (config.pump_depth)",
                  j->plan_path);
        return EXIT_DATA;
    }
    return cli_check_config(&j->nominal) ? EXIT_DATA : 0;
}

int mmg_cal_cmd_fit(int argc, char **argv)
{
    const char *table = NULL, *model_out = NULL, *name, *iv;
    static char flag_names[MAX_FLAGS][32];
    const char *flag_val[MAX_FLAGS];
    int nflags = 0, i = 2, json = 0, quiet = 0, rc = 0;
    char *text = NULL, err[512];
    size_t len, p, k, r;
    fit_job *j = calloc(1, sizeof(*j));
    if (!j) {
        cli_error("out of memory");
        return 1;
    }
    while (cli_next(argc, argv, &i, &name, &iv)) {
        const char *v;
        if (!name) {
            if (j->plan_path) {
                cli_error("fit: one plan file only");
                free(j);
                return EXIT_USAGE;
            }
            j->plan_path = iv;
            continue;
        }
        if (!strcmp(name, "--json") || !strcmp(name, "--quiet") || !strcmp(name, "-q")) {
            *(name[2] == 'j' ? &json : &quiet) = 1;
            continue;
        }
        v = cli_value(argc, argv, &i, name, iv);
        if (!v) {
            free(j);
            return EXIT_USAGE;
        }
        if (!strcmp(name, "-o") || !strcmp(name, "--output")) {
            table = v;
        } else if (!strcmp(name, "--model-out")) {
            model_out = v;
        } else if (cli_is_config_option(name) && nflags < MAX_FLAGS) {
            mmg_config scratch;
            mmg_config_init(&scratch);
            if (cli_config_option(name, v, &scratch) < 0) {
                free(j);
                return EXIT_USAGE;
            }
            snprintf(flag_names[nflags], sizeof(flag_names[nflags]), "%s", name);
            flag_val[nflags++] = v;
        } else {
            cli_error("fit: %s '%s' (see --help)", cli_is_config_option(name) ? "too many config flags at"
                                                                               : "unknown option",
                      name);
            free(j);
            return EXIT_USAGE;
        }
    }
    if (!j->plan_path) {
        cli_error("fit: usage: mmg-cal fit PLAN.json [-o TABLE] [--model-out MODEL.json] [--json]");
        free(j);
        return EXIT_USAGE;
    }
    if (mmg_rec_read_file(j->plan_path, (size_t)1 << 24, &text, &len, err, sizeof(err))) {
        cli_error("%s", err);
        free(j);
        return EXIT_DATA;
    }
    if (mmg_fitplan_parse(text, len, &j->plan, err, sizeof(err))) {
        cli_error("%s: %s", j->plan_path, err);
        free(j);
        return EXIT_DATA;
    }
    for (p = 0; p < j->plan.npoints; p++)
        j->nrec += j->plan.points[p].nruns;
    j->rec = calloc(j->nrec, sizeof(*j->rec));
    j->res = calloc(j->plan.npoints, sizeof(*j->res));
    if (!j->rec || !j->res) {
        cli_error("out of memory");
        rc = 1;
    }
    for (p = 0, r = 0; p < j->plan.npoints && !rc; p++)
        for (k = 0; k < j->plan.points[p].nruns && !rc; k++, r++)
            rc = load_recording(j->plan_path, &j->plan.points[p].runs[k], &j->rec[r]);
    if (!rc)
        rc = nominal_config(j, flag_names, flag_val, nflags);
    for (r = 0; r < j->nrec && !rc; r++)
        rc = check_known(j, &j->rec[r]);
    for (p = 0, r = 0; p < j->plan.npoints && !rc; r += j->plan.points[p].nruns, p++)
        rc = fit_point(j, p, r, quiet);
    if (!rc) {
        mmg_calmodel_file *mf = malloc(sizeof(*mf)); /* ~200 KB: not on the stack */
        if (!mf) {
            cli_error("out of memory");
            rc = 1;
        } else {
            make_model(j, mf);
            if (table)
                rc = mmg_calmodel_write_table(&mf->config, &mf->model, table, "the fitted model", quiet);
            if (!rc && model_out)
                rc = write_model(model_out, mf);
            free(mf);
        }
    }
    if (!rc) {
        if (json)
            print_json(j, table);
        else
            print_text(j);
    }
    free_job(j);
    free(j);
    return rc;
}
