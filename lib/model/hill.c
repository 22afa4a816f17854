#include "model/hill.h"

static mmg_cplx diag(const mmg_sense *p, int k)
{
    double w = p->wd + (double)k * p->wm;
    return mmg_c(p->w0 * p->w0 - w * w, 2.0 * p->a * w);
}

/* Eliminate from both ends towards the resonant pair (k = 0, k = -1):
 * the outer diagonals are large (|d_k| ~ (2kΩ)²) and the couplings small,
 * so this continued-fraction order is stable where plain Thomas elimination
 * through the near-singular centre would not be. */
static int solve_K(const mmg_sense *p, int K, mmg_cplx *A)
{
    mmg_cplx cl, cu, ratio[2 * MMG_HILL_KMAX + 1];
    mmg_cplx D0, D1, det;
    double g = 0.5 * p->w0 * p->w0 * p->m;
    int k;

    /* ω0² m / (2i) = −i·g */
    cl = mmg_cmul(mmg_c(0.0, -g), mmg_cexpi(-p->phi_p));
    cu = mmg_cmul(mmg_c(0.0, g), mmg_cexpi(p->phi_p));

    /* upper side: A_k = ρ_k A_{k-1}, stored at ratio[k + K] */
    ratio[2 * K] = mmg_c(0.0, 0.0);
    for (k = K; k >= 1; k--) {
        mmg_cplx den = diag(p, k);
        if (k < K)
            den = mmg_cadd(den, mmg_cmul(cu, ratio[k + 1 + K]));
        if (mmg_cabs2(den) == 0.0)
            return -1;
        ratio[k + K] = mmg_cdiv(mmg_cscale(cl, -1.0), den);
    }
    /* lower side: A_k = σ_k A_{k+1}, stored at ratio[k + K] */
    for (k = -K; k <= -2; k++) {
        mmg_cplx den = diag(p, k);
        if (k > -K)
            den = mmg_cadd(den, mmg_cmul(cl, ratio[k - 1 + K]));
        if (mmg_cabs2(den) == 0.0)
            return -1;
        ratio[k + K] = mmg_cdiv(mmg_cscale(cu, -1.0), den);
    }
    D0 = diag(p, 0);
    if (K >= 1)
        D0 = mmg_cadd(D0, mmg_cmul(cu, ratio[1 + K]));
    D1 = diag(p, -1);
    if (K >= 2)
        D1 = mmg_cadd(D1, mmg_cmul(cl, ratio[-2 + K]));
    det = mmg_csub(mmg_cmul(D0, D1), mmg_cmul(cl, cu));
    if (mmg_cabs2(det) == 0.0)
        return -1;
    A[K] = mmg_cdiv(D1, det);
    A[K - 1] = mmg_cdiv(mmg_cscale(cu, -1.0), det);
    for (k = 1; k <= K; k++)
        A[k + K] = mmg_cmul(ratio[k + K], A[k - 1 + K]);
    for (k = -2; k >= -K; k--)
        A[k + K] = mmg_cmul(ratio[k + K], A[k + 1 + K]);
    return 0;
}

int mmg_hill_solve_rhs(const mmg_sense *p, int K, const mmg_cplx *b, mmg_cplx *A)
{
    mmg_cplx cl, cu, rho[2 * MMG_HILL_KMAX + 1], tau[2 * MMG_HILL_KMAX + 1];
    mmg_cplx D0, D1, r0, r1, det;
    double g = 0.5 * p->w0 * p->w0 * p->m;
    int k;
    if (K < 1 || K > MMG_HILL_KMAX)
        return -1;
    cl = mmg_cmul(mmg_c(0.0, -g), mmg_cexpi(-p->phi_p));
    cu = mmg_cmul(mmg_c(0.0, g), mmg_cexpi(p->phi_p));
    /* upper side: A_k = ρ_k A_{k-1} + τ_k */
    for (k = K; k >= 1; k--) {
        mmg_cplx den = diag(p, k), num = b[k + K];
        if (k < K) {
            den = mmg_cadd(den, mmg_cmul(cu, rho[k + 1 + K]));
            num = mmg_csub(num, mmg_cmul(cu, tau[k + 1 + K]));
        }
        if (mmg_cabs2(den) == 0.0)
            return -1;
        rho[k + K] = mmg_cdiv(mmg_cscale(cl, -1.0), den);
        tau[k + K] = mmg_cdiv(num, den);
    }
    /* lower side: A_k = ρ_k A_{k+1} + τ_k */
    for (k = -K; k <= -2; k++) {
        mmg_cplx den = diag(p, k), num = b[k + K];
        if (k > -K) {
            den = mmg_cadd(den, mmg_cmul(cl, rho[k - 1 + K]));
            num = mmg_csub(num, mmg_cmul(cl, tau[k - 1 + K]));
        }
        if (mmg_cabs2(den) == 0.0)
            return -1;
        rho[k + K] = mmg_cdiv(mmg_cscale(cu, -1.0), den);
        tau[k + K] = mmg_cdiv(num, den);
    }
    D0 = mmg_cadd(diag(p, 0), mmg_cmul(cu, rho[1 + K]));
    r0 = mmg_csub(b[K], mmg_cmul(cu, tau[1 + K]));
    D1 = diag(p, -1);
    r1 = b[K - 1];
    if (K >= 2) {
        D1 = mmg_cadd(D1, mmg_cmul(cl, rho[-2 + K]));
        r1 = mmg_csub(r1, mmg_cmul(cl, tau[-2 + K]));
    }
    /* [D0 cl; cu D1]·[A0; A−1] = [r0; r1] */
    det = mmg_csub(mmg_cmul(D0, D1), mmg_cmul(cl, cu));
    if (mmg_cabs2(det) == 0.0)
        return -1;
    A[K] = mmg_cdiv(mmg_csub(mmg_cmul(D1, r0), mmg_cmul(cl, r1)), det);
    A[K - 1] = mmg_cdiv(mmg_csub(mmg_cmul(D0, r1), mmg_cmul(cu, r0)), det);
    for (k = 1; k <= K; k++)
        A[k + K] = mmg_cadd(mmg_cmul(rho[k + K], A[k - 1 + K]), tau[k + K]);
    for (k = -2; k >= -K; k--)
        A[k + K] = mmg_cadd(mmg_cmul(rho[k + K], A[k + 1 + K]), tau[k + K]);
    return 0;
}

int mmg_hill_drift_correction(const mmg_sense *p, int K, const mmg_cplx *dA, mmg_cplx *A1)
{
    mmg_cplx rhs[2 * MMG_HILL_KMAX + 1];
    int k;
    for (k = -K; k <= K; k++) {
        double w = p->wd + (double)k * p->wm;
        rhs[k + K] = mmg_cscale(mmg_cmul(mmg_c(2.0 * p->a, 2.0 * w), dA[k + K]), -1.0);
    }
    return mmg_hill_solve_rhs(p, K, rhs, A1);
}

int mmg_hill_solve(const mmg_sense *p, mmg_hill *out)
{
    int K;
    for (K = 2; K <= MMG_HILL_KMAX; K += 2) {
        double big, tail;
        int i;
        if (solve_K(p, K, out->A) != 0)
            return -1;
        out->K = K;
        big = 0.0;
        for (i = 0; i <= 2 * K; i++) {
            double v = mmg_cabs(out->A[i]);
            if (!(v < 1e300))
                return -1;
            if (v > big)
                big = v;
        }
        tail = mmg_cabs(out->A[0]);
        if (mmg_cabs(out->A[2 * K]) > tail)
            tail = mmg_cabs(out->A[2 * K]);
        if (tail <= 1e-17 * big)
            return 0;
    }
    return -1;
}

mmg_cplx mmg_hill_coef(const mmg_hill *h, int k)
{
    if (k < -h->K || k > h->K)
        return mmg_c(0.0, 0.0);
    return h->A[k + h->K];
}
