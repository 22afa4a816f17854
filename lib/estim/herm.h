/* Cholesky factorization and solves for small Hermitian positive-definite
 * systems (p <= MMG_HERM_MAX), row-major p×p. */
#ifndef MMG_ESTIM_HERM_H
#define MMG_ESTIM_HERM_H

#include "common/cplx.h"

#define MMG_HERM_MAX 5

/* G = L L^H. The matrix is first equilibrated by the diagonal: scale[i] =
 * 1/sqrt(G_ii) is returned and L factors diag(scale)·G·diag(scale).
 * Returns 0, or -1 if a pivot falls below tol (relative), i.e. the
 * regressors are numerically collinear. */
int mmg_herm_factor(const mmg_cplx *G, int p, double tol, mmg_cplx *L, double *scale);

/* Solve G x = b with a factor from mmg_herm_factor. */
void mmg_herm_solve(const mmg_cplx *L, const double *scale, int p, const mmg_cplx *b, mmg_cplx *x);

#endif
