/* The temperature-model file of `mmg-cal build` (docs/cal-model-format.md):
 * a small JSON file that becomes an mmg_cal_model (and the mmg_config the
 * table is built for). */
#ifndef MMG_TOOLS_CALMODEL_H
#define MMG_TOOLS_CALMODEL_H

#include <stddef.h>

#include "mmg/cal.h"

#define MMG_CALMODEL_FORMAT "mmg-cal-model"
#define MMG_CALMODEL_VERSION 1
#define MMG_CALMODEL_MAX_POINTS 4096

/* The five model quantities, in this order everywhere. */
#define MMG_CALMODEL_NQ 5
extern const char *const mmg_calmodel_names[MMG_CALMODEL_NQ]; /* f0_hz q pump_depth pump_phase_rad scale */

typedef struct mmg_calmodel_file {
    mmg_config config;        /* the runtime configuration the table is for (defaults + "config") */
    char comment[512];
    /* what the file gives; the rest comes from the config (mmg_calmodel_finish) */
    int have_t_ref, have_range, have_grid;
    double t_ref, t_min, t_max;
    unsigned grid;
    double poly[MMG_CALMODEL_NQ][4]; /* polynomial coefficients c0..c3 in (T − t_ref) */
    int poly_n[MMG_CALMODEL_NQ];     /* coefficients given (0 = constant at the config value) */
    unsigned npoints;                /* tabulated model: points (0 = polynomials) */
    double t[MMG_CALMODEL_MAX_POINTS];
    double pts[MMG_CALMODEL_NQ][MMG_CALMODEL_MAX_POINTS];
    unsigned char pts_have[MMG_CALMODEL_NQ][MMG_CALMODEL_MAX_POINTS];
    mmg_cal_model model;             /* set by mmg_calmodel_finish(); points into this struct */
} mmg_calmodel_file;

/**
 * Parse a model file from memory into out (config starts at mmg_config_init(), then the file's
 * "config" object). Never crashes on any input. Returns 0, or -1 with a one-line reason in err.
 */
int mmg_calmodel_parse(const char *text, size_t len, mmg_calmodel_file *out, char *err, size_t errcap);
/** Build out->model from what the file gave and out->config (after any command-line overrides).
 *  The model points into out: do not copy the struct afterwards. */
void mmg_calmodel_finish(mmg_calmodel_file *out);
/**
 * Build the table of model m for cfg (mmg_cal_table_build) and write it to path. Errors are
 * printed as one line naming `source` (what the model came from); unless quiet, a summary goes
 * to stderr. Returns the exit status: 0, EXIT_DATA (the model gives no table) or 1 (I/O, memory).
 */
int mmg_calmodel_write_table(const mmg_config *cfg, const mmg_cal_model *m, const char *path, const char *source,
                             int quiet);

#endif
