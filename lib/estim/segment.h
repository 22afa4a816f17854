/* From one position segment's regression to the reported quantities. */
#ifndef MMG_ESTIM_SEGMENT_H
#define MMG_ESTIM_SEGMENT_H

#include <stdint.h>

#include "common/cplx.h"
#include "estim/lsq.h"

typedef struct mmg_seg_est {
    double rate, rate_var;  /* Φ̇y, rad/s, and its variance */
    double quad, quad_var;  /* quadrature, rad/s */
    mmg_cplx feedthrough;   /* b_f (MODEL; 0 for CENTER), output units */
    mmg_cplx dc, beat, mirror; /* compensated z coefficients at 0, +Δ, −Δ */
    double center, swing;   /* U_x = −Im z: centre and beat amplitude */
    double mismatch_chi2;   /* χ² (2 dof) of the e^{−iΔt} coefficient */
    int mismatch;           /* significant and above rounding level */
    uint64_t n;
} mmg_seg_est;

/* Returns 0, or -1 if the segment cannot be solved yet. */
int mmg_segment_estimate(const mmg_lsq *s, const mmg_lsq_gains *current, double kappa,
                         mmg_seg_est *out);

#endif
