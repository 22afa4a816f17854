#include "sim/hillc.h"

static mmg_cplx diag(const mmg_sense *p, mmg_cplx s, int k)
{
    mmg_cplx sig = mmg_c(s.re, s.im + (double)k * p->wm);
    mmg_cplx d = mmg_cmul(sig, sig);
    d.re += p->w0 * p->w0 + 2.0 * p->a * sig.re;
    d.im += 2.0 * p->a * sig.im;
    return d;
}

static int solve_K(const mmg_sense *p, mmg_cplx s, int K, mmg_cplx *B)
{
    mmg_cplx cl, cu, ratio[2 * MMG_HILL_KMAX + 1], D0, D1, det;
    double g = 0.5 * p->w0 * p->w0 * p->m;
    int k;

    cl = mmg_cmul(mmg_c(0.0, -g), mmg_cexpi(-p->phi_p)); /* multiplies B_{k−1} */
    cu = mmg_cmul(mmg_c(0.0, g), mmg_cexpi(p->phi_p));   /* multiplies B_{k+1} */
    ratio[2 * K] = mmg_c(0.0, 0.0);
    for (k = K; k >= 1; k--) { /* B_k = ρ_k B_{k−1} */
        mmg_cplx den = diag(p, s, k);
        if (k < K)
            den = mmg_cadd(den, mmg_cmul(cu, ratio[k + 1 + K]));
        if (mmg_cabs2(den) == 0.0)
            return -1;
        ratio[k + K] = mmg_cdiv(mmg_cscale(cl, -1.0), den);
    }
    for (k = -K; k <= -2; k++) { /* B_k = σ_k B_{k+1} */
        mmg_cplx den = diag(p, s, k);
        if (k > -K)
            den = mmg_cadd(den, mmg_cmul(cl, ratio[k - 1 + K]));
        if (mmg_cabs2(den) == 0.0)
            return -1;
        ratio[k + K] = mmg_cdiv(mmg_cscale(cu, -1.0), den);
    }
    D0 = diag(p, s, 0);
    if (K >= 1)
        D0 = mmg_cadd(D0, mmg_cmul(cu, ratio[1 + K]));
    D1 = diag(p, s, -1);
    if (K >= 2)
        D1 = mmg_cadd(D1, mmg_cmul(cl, ratio[-2 + K]));
    det = mmg_csub(mmg_cmul(D0, D1), mmg_cmul(cl, cu));
    if (mmg_cabs2(det) == 0.0)
        return -1;
    B[K] = mmg_cdiv(D1, det);
    B[K - 1] = mmg_cdiv(mmg_cscale(cu, -1.0), det);
    for (k = 1; k <= K; k++)
        B[k + K] = mmg_cmul(ratio[k + K], B[k - 1 + K]);
    for (k = -2; k >= -K; k--)
        B[k + K] = mmg_cmul(ratio[k + K], B[k + 1 + K]);
    return 0;
}

int mmg_sim_hill_solve(const mmg_sense *p, mmg_cplx s, mmg_sim_hill *out)
{
    int K, i;
    for (K = 2; K <= MMG_HILL_KMAX; K += 2) {
        double big = 0.0, tail;
        if (solve_K(p, s, K, out->B) != 0)
            return -1;
        out->K = K;
        for (i = 0; i <= 2 * K; i++) {
            double v = mmg_cabs(out->B[i]);
            if (!(v < 1e300))
                return -1;
            if (v > big)
                big = v;
        }
        tail = mmg_cabs(out->B[0]);
        if (mmg_cabs(out->B[2 * K]) > tail)
            tail = mmg_cabs(out->B[2 * K]);
        if (tail <= 1e-17 * big)
            return 0;
    }
    return -1;
}
