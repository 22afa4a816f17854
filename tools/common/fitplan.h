/* The calibration plan of `mmg-cal fit` (docs/cal-fit-format.md): which
 * recordings, which stretches of them, at which known rate and pump state,
 * at which temperature. Parsing only; the tool loads the recordings. */
#ifndef MMG_TOOLS_FITPLAN_H
#define MMG_TOOLS_FITPLAN_H
#include <stddef.h>

#include "json.h"
#include "mmg/cal.h"
#include "recording.h"

#define MMG_FITPLAN_FORMAT "mmg-cal-fit"
#define MMG_FITPLAN_VERSION 1
#define MMG_FITPLAN_MAX_POINTS 64    /* temperature points */
#define MMG_FITPLAN_MAX_RUNS 64      /* recordings per point */
#define MMG_FITPLAN_MAX_SEGMENTS 256 /* segments per recording */

/* Pump state of a segment: given, or taken from the recording's sidecar
 * (pump_depth > 0 means on). */
#define MMG_FITPLAN_PUMP_SIDECAR (-1)

typedef struct mmg_fitplan_segment {
    unsigned long long first, count; /* count 0 with first 0: the whole recording */
    double rate_rad_s;               /* the known sense-axis rate */
    int pump;                        /* 0, 1 or MMG_FITPLAN_PUMP_SIDECAR */
} mmg_fitplan_segment;

typedef struct mmg_fitplan_run {
    char recording[MMG_REC_PATH_MAX]; /* the sidecar, relative to the plan's directory */
    unsigned line;                    /* where the run is in the plan (for messages) */
    size_t nseg;
    int whole;                        /* 1: the whole recording is segment 0 */
    mmg_fitplan_segment seg[MMG_FITPLAN_MAX_SEGMENTS];
} mmg_fitplan_run;

typedef struct mmg_fitplan_point {
    double t_celsius;
    size_t nruns;
    mmg_fitplan_run *runs; /* heap */
} mmg_fitplan_point;

typedef struct mmg_fitplan {
    char comment[512];
    size_t npoints;
    mmg_fitplan_point points[MMG_FITPLAN_MAX_POINTS];
    /* a single point's table range (defaults: t ± 0.5 °C) */
    int have_range;
    double t_min, t_max;
    /* the plan's "config" (applied by mmg_fitplan_apply_config): the doc is kept */
    int have_config;
    size_t config_node;
    mmg_json_doc doc;
    char *text;
} mmg_fitplan;

/**
 * Parse a plan from text (the plan takes ownership of text, a malloc'd
 * buffer, on success and on failure). Never crashes on any input. Returns
 * 0, or -1 with a one-line reason in err (the plan is then empty).
 */
int mmg_fitplan_parse(char *text, size_t len, mmg_fitplan *plan, char *err, size_t errcap);
/** Apply the plan's "config" members onto cfg (no-op without one). 0, or -1 with a reason. */
int mmg_fitplan_apply_config(const mmg_fitplan *plan, mmg_config *cfg, char *err, size_t errcap);
void mmg_fitplan_free(mmg_fitplan *plan);

#endif
