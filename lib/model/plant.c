#include "model/plant.h"

#include <math.h>
#include <string.h>

double mmg_plant_forcing(const mmg_sense *p, double scale)
{
    return scale * mmg_cabs(mmg_c(p->w0 * p->w0 - p->wd * p->wd, 2.0 * p->a * p->wd));
}

int mmg_plant_build(const mmg_sense *p, double phi_d, double scale, mmg_plant *out)
{
    return mmg_plant_build_fl(p, phi_d, scale, out, NULL);
}

int mmg_plant_build_fl(const mmg_sense *p, double phi_d, double scale, mmg_plant *out,
                       mmg_floquet *flo)
{
    mmg_hill hill;
    mmg_floquet fl;
    mmg_cplx a0, am1, rot;
    double Tp = 2.0 * 3.14159265358979323846 / p->wm;
    double Delta = p->wm - 2.0 * p->wd;
    int j;

    /* padding and the unused mode slot too: the plant is copied into the
     * handle, whose bytes must be fully defined (memcmp of handles, and
     * valgrind's view of them) */
    memset(out, 0, sizeof(*out));
    out->p = *p;
    out->phi_d = phi_d;
    out->scale = scale;
    out->forcing_per_rate = mmg_plant_forcing(p, scale);
    out->m_th = mmg_threshold_first_order(p);

    if (mmg_floquet_compute(p, &fl) != 0)
        return -1;
    if (flo)
        *flo = fl;
    out->floquet_max = fl.mu_max;
    if (!(fl.mu_max < 1.0))
        return -2;

    if (mmg_hill_solve(p, &hill) != 0)
        return -1;
    out->harmonics = hill.K;
    a0 = mmg_hill_coef(&hill, 0);
    am1 = mmg_hill_coef(&hill, -1);
    rot = mmg_cexpi(-2.0 * phi_d);
    /* F_q = 1 is F̂ = e^{iφd}; z = (A0 + conj(A−1) e^{iΔt}) e^{−iφd}; DC is
     * linear in F_q − iF_r, the beat linear in F_q + iF_r */
    out->g_dc = mmg_cscale(a0, out->forcing_per_rate);
    out->g_beat = mmg_cscale(mmg_cmul(mmg_cconj(am1), rot), out->forcing_per_rate);

    /* Homogeneous modes: α_h = e^{νt}·q(t), q anti-periodic over T_p when
     * −μ = e^{νT_p} is near the positive real axis; demodulated at Ω such a
     * mode is g·e^{(ν + iΔ/2)t}. Modes with Re(−μ) <= 0 sit near ±ω_m/2
     * away from baseband and are removed by the low-pass. */
    out->ntr = 0;
    out->slow_rate = p->a;
    for (j = 0; j < 2; j++) {
        mmg_cplx negmu = mmg_cscale(fl.mu[j], -1.0);
        mmg_cplx nu;
        if (!(negmu.re > 0.0) || mmg_cabs(negmu) == 0.0)
            continue;
        nu = mmg_cscale(mmg_clog(negmu), 1.0 / Tp);
        out->lambda[out->ntr] = mmg_c(nu.re, nu.im + 0.5 * Delta);
        if (out->ntr == 0 || -nu.re < out->slow_rate)
            out->slow_rate = -nu.re;
        out->ntr++;
    }
    if (out->ntr == 0)
        out->slow_rate = p->a;
    return 0;
}

void mmg_plant_unit_response(const mmg_plant *pl, mmg_cplx resp[4])
{
    double k = 1.0 / pl->forcing_per_rate;
    resp[2] = mmg_cscale(pl->g_dc, k);                          /* D, F_q = 1 */
    resp[3] = mmg_cscale(pl->g_beat, k);                        /* B, F_q = 1 */
    resp[0] = mmg_cmul(mmg_c(0.0, -1.0), resp[2]);              /* D, F_r = 1: F_q − iF_r = −i */
    resp[1] = mmg_cmul(mmg_c(0.0, 1.0), resp[3]);               /* B, F_r = 1: F_q + iF_r = +i */
}

int mmg_plant_drift(mmg_plant *pl, const mmg_sense *p_lo, double k_lo, const mmg_sense *p_hi,
                    double k_hi, double h, double tdot)
{
    mmg_hill lo, hi;
    mmg_cplx dA[2 * MMG_HILL_KMAX + 1], A1[2 * MMG_HILL_KMAX + 1], rot;
    int K = pl->harmonics, k;
    if (tdot == 0.0)
        return 0;
    if (mmg_hill_solve(p_lo, &lo) != 0 || mmg_hill_solve(p_hi, &hi) != 0)
        return -1;
    for (k = -K; k <= K; k++) {
        mmg_cplx a = mmg_cscale(mmg_hill_coef(&hi, k), k_hi);
        mmg_cplx b = mmg_cscale(mmg_hill_coef(&lo, k), k_lo);
        dA[k + K] = mmg_cscale(mmg_csub(a, b), tdot / h);
    }
    if (mmg_hill_drift_correction(&pl->p, K, dA, A1) != 0)
        return -1;
    /* same mapping as the steady gains (F_q = 1 ⇔ F̂ = e^{iφd}), per rad/s */
    rot = mmg_cexpi(-2.0 * pl->phi_d);
    pl->g_dc = mmg_cadd(pl->g_dc, A1[K]);
    pl->g_beat = mmg_cadd(pl->g_beat, mmg_cmul(mmg_cconj(A1[K - 1]), rot));
    return 0;
}
