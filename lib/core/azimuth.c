/* mmg_get_azimuth: solve the current segment, merge it with the finished
 * positions, fit the heading. Reads the handle only. */
#include <math.h>
#include <string.h>

#include "core/internal.h"

MMG_API int mmg_get_azimuth(const mmg *h, mmg_azimuth *out)
{
    mmg_azimuth a;
    mmg_positions pos;
    mmg_pos_fit fit;
    mmg_seg_est est;
    size_t n;
    int have_est = 0, cur;

    if (!h || !out)
        return MMG_E_NULL;
    n = out->struct_size;
    if (n != MMG_AZIMUTH_SIZE_V0 && n != sizeof(mmg_azimuth))
        return MMG_E_STRUCT_SIZE;

    memset(&a, 0, sizeof(a));
    a.struct_size = n;
    a.samples = h->samples;
    a.rejected = h->rejected;
    a.elapsed_s = (double)h->samples / h->cfg.sample_rate_hz;
    a.azimuth_rad = a.azimuth_alt_rad = (double)NAN;
    a.sigma_rad = HUGE_VAL;
    a.rate_rad_s = a.quadrature_rad_s = a.center = a.swing = (double)NAN;
    a.rate_sigma_rad_s = a.quadrature_sigma_rad_s = HUGE_VAL;
    a.feedthrough_re = a.feedthrough_im = (double)NAN;
    if (h->rejected)
        a.flags |= MMG_FLAG_REJECTED;
    if (h->table.loaded)
        a.flags |= MMG_FLAG_CALIBRATED;
    if (h->out_index < h->seg_first) {
        a.flags |= MMG_FLAG_POSITION_SETTLING;
        a.settle_remaining_s = (double)(h->seg_first - h->out_index) * h->t_dec;
    }

    pos = h->pos;
    if (h->seg_started && mmg_segment_estimate(&h->lsq, &h->gains, h->chain.noise_kappa, &est) == 0) {
        have_est = 1;
        mmg_positions_add(&pos, h->beta, h->roll, h->pitch, est.rate, est.rate_var, est.n);
        a.rate_rad_s = est.rate;
        a.rate_sigma_rad_s = sqrt(est.rate_var);
        a.quadrature_rad_s = est.quad;
        a.quadrature_sigma_rad_s = sqrt(est.quad_var);
        a.center = est.center;
        a.swing = est.swing;
        if (h->cfg.method == MMG_METHOD_MODEL) {
            a.feedthrough_re = est.feedthrough.re;
            a.feedthrough_im = est.feedthrough.im;
        } else {
            a.feedthrough_re = a.feedthrough_im = 0.0;
        }
        a.mismatch_chi2 = est.mismatch_chi2;
        if (est.mismatch)
            a.flags |= MMG_FLAG_MODEL_MISMATCH;
        a.used = est.n;
    } else {
        /* still settling here: report what earlier visits of this position gave */
        cur = mmg_positions_find(&h->pos, h->beta, h->roll, h->pitch);
        if (cur >= 0 && h->pos.rec[cur].w > 0.0) {
            a.rate_rad_s = h->pos.rec[cur].wr / h->pos.rec[cur].w;
            a.rate_sigma_rad_s = sqrt(1.0 / h->pos.rec[cur].w);
        }
    }
    (void)have_est;

    if (mmg_positions_fit(&pos, h->cfg.latitude_rad, &fit) == 0 && isfinite(fit.psi)) {
        a.azimuth_rad = fit.psi;
        a.azimuth_alt_rad = fit.psi_alt;
        a.sigma_rad = fit.sigma;
        a.flags |= fit.flags;
        a.positions = fit.distinct;
        a.bias_rad_s = fit.bias;
        a.bias_sigma_rad_s = fit.bias_sigma;
        a.state = fit.sigma <= h->cfg.target_sigma_rad ? MMG_STATE_CONVERGED : MMG_STATE_ESTIMATING;
    } else {
        a.state = MMG_STATE_SETTLING;
        a.positions = fit.distinct;
    }
    memcpy(out, &a, n == sizeof(mmg_azimuth) ? n : MMG_AZIMUTH_SIZE_V0);
    return MMG_OK;
}
