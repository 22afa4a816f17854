#include "estim/segment.h"

#include <math.h>
#include <string.h>

#include "mmg/mmg.h"

/* χ² (2 dof) above which the e^{−iΔt} coefficient is called significant:
 * a false alarm about once in 3e6 fits. */
#define MISMATCH_CHI2 30.0
/* ...and it must exceed this fraction of the signal, so that rounding in a
 * noise-free stream is not mistaken for a model error. */
#define MISMATCH_FLOOR 1e-6

int mmg_segment_estimate(const mmg_lsq *s, const mmg_lsq_gains *current, double kappa,
                         mmg_seg_est *out)
{
    mmg_lsq_fit f;
    mmg_cplx w;
    double a, b, c, det;

    memset(out, 0, sizeof(*out));
    if (mmg_lsq_solve(s, current, kappa, &f) != 0)
        return -1;
    out->n = f.n;
    out->quad = f.theta[MMG_LSQ_Q];
    out->rate = f.theta[MMG_LSQ_RATE];
    out->quad_var = f.cov[MMG_LSQ_Q][MMG_LSQ_Q];
    out->rate_var = f.cov[MMG_LSQ_RATE][MMG_LSQ_RATE];
    w = mmg_c(out->quad, out->rate);
    out->mirror = mmg_c(f.theta[MMG_LSQ_C2], f.theta[MMG_LSQ_C2 + 1]);
    out->dc = mmg_cmul(f.g_dc, mmg_cconj(w));
    if (s->method == MMG_METHOD_CENTER) {
        out->feedthrough = mmg_c(0.0, 0.0);
        out->beat = mmg_c(f.theta[MMG_LSQ_C0], f.theta[MMG_LSQ_C0 + 1]);
    } else {
        out->feedthrough = mmg_c(f.theta[MMG_LSQ_C0], f.theta[MMG_LSQ_C0 + 1]);
        out->dc = mmg_cadd(out->dc, out->feedthrough);
        out->beat = mmg_cmul(f.g_beat, w);
    }
    out->center = -out->dc.im;
    out->swing = mmg_cabs(mmg_csub(out->beat, mmg_cconj(out->mirror)));
    /* χ² = c2ᵀ C⁻¹ c2 with the 2×2 covariance of (Re c2, Im c2) */
    a = f.cov[MMG_LSQ_C2][MMG_LSQ_C2];
    b = f.cov[MMG_LSQ_C2][MMG_LSQ_C2 + 1];
    c = f.cov[MMG_LSQ_C2 + 1][MMG_LSQ_C2 + 1];
    det = a * c - b * b;
    if (det > 0.0) {
        double x = out->mirror.re, y = out->mirror.im;
        out->mismatch_chi2 = (c * x * x - 2.0 * b * x * y + a * y * y) / det;
    } else if (mmg_cabs2(out->mirror) > 0.0) {
        out->mismatch_chi2 = HUGE_VAL; /* noise-free: any mirror term is significant */
    }
    {
        double scale = mmg_cabs(out->dc) + mmg_cabs(out->beat);
        out->mismatch = out->mismatch_chi2 > MISMATCH_CHI2 &&
                        mmg_cabs(out->mirror) > MISMATCH_FLOOR * scale;
    }
    return 0;
}
