/* The averaged (first-order slow-envelope) closed form of eq. (7)'s steady
 * state, DESIGN section 2. About 1e-4 relative error at Q = 1000: kept for
 * insight and as an independent cross-check of Hill's method, never used by
 * the estimator. */
#ifndef MMG_MODEL_AVERAGED_H
#define MMG_MODEL_AVERAGED_H

#include "model/hill.h"

/* Demodulated output z = dc + beat·e^{iΔt} for forcing F_r sin(Ωt+φd) +
 * F_q cos(Ωt+φd) (output units/s²). phi_d is the drive phase. */
void mmg_averaged_response(const mmg_sense *p, double phi_d, double F_r, double F_q,
                           mmg_cplx *dc, mmg_cplx *beat);

#endif
