#include "estim/herm.h"

#include <math.h>

int mmg_herm_factor(const mmg_cplx *G, int p, double tol, mmg_cplx *L, double *scale)
{
    int i, j, k;
    for (i = 0; i < p; i++) {
        double d = G[i * p + i].re;
        if (!(d > 0.0) || !(d < HUGE_VAL))
            return -1;
        scale[i] = 1.0 / sqrt(d);
    }
    for (i = 0; i < p; i++) {
        for (j = 0; j < p; j++)
            L[i * p + j] = mmg_c(0.0, 0.0);
    }
    for (i = 0; i < p; i++) {
        double d = G[i * p + i].re * scale[i] * scale[i];
        for (k = 0; k < i; k++)
            d -= mmg_cabs2(L[i * p + k]);
        if (!(d > tol))
            return -1;
        d = sqrt(d);
        L[i * p + i] = mmg_c(d, 0.0);
        for (j = i + 1; j < p; j++) {
            mmg_cplx v = mmg_cscale(G[j * p + i], scale[j] * scale[i]);
            for (k = 0; k < i; k++)
                v = mmg_csub(v, mmg_cmulc(L[j * p + k], L[i * p + k]));
            L[j * p + i] = mmg_cscale(v, 1.0 / d);
        }
    }
    return 0;
}

void mmg_herm_solve(const mmg_cplx *L, const double *scale, int p, const mmg_cplx *b, mmg_cplx *x)
{
    mmg_cplx y[MMG_HERM_MAX];
    int i, k;
    for (i = 0; i < p; i++) {
        mmg_cplx v = mmg_cscale(b[i], scale[i]);
        for (k = 0; k < i; k++)
            v = mmg_csub(v, mmg_cmul(L[i * p + k], y[k]));
        y[i] = mmg_cscale(v, 1.0 / L[i * p + i].re);
    }
    for (i = p - 1; i >= 0; i--) {
        mmg_cplx v = y[i];
        for (k = i + 1; k < p; k++)
            v = mmg_csub(v, mmg_cmul(mmg_cconj(L[k * p + i]), x[k]));
        x[i] = mmg_cscale(v, 1.0 / L[i * p + i].re);
    }
    for (i = 0; i < p; i++)
        x[i] = mmg_cscale(x[i], scale[i]);
}
