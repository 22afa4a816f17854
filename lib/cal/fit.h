/* Internal pieces of mmg_cal_fit (fit_demod.c, fit.c). */
#ifndef MMG_CAL_FIT_H
#define MMG_CAL_FIT_H

#include <stddef.h>

#include "common/cplx.h"
#include "mmg/cal.h"

/* One segment's observation: compensated DC and beat coefficients of the
 * demodulated output z = c0 + c1·e^{iΔt} (+ c2·e^{−iΔt}) and their complex
 * variances E|δ|². */
typedef struct mmg_fit_obs {
    double rate;     /* known Φ̇y, rad/s */
    int pump;        /* pump on */
    mmg_cplx c0, c1;
    double v0, v1;
    size_t n;        /* outputs used */
} mmg_fit_obs;

/* Stage 1 for one run: fills obs[0..r->nsegments). Returns MMG_OK or an
 * error with a reason in msg. */
int mmg_fit_demod_run(const mmg_config *cfg, const mmg_cal_run *r, size_t run_index,
                      mmg_fit_obs *obs, char *msg, size_t cap);

#endif
