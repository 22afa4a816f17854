/* Cholesky factorization of small real symmetric positive-definite
 * matrices (row-major p×p, in place) and the matching solve. */
#ifndef MMG_ESTIM_CHOL_H
#define MMG_ESTIM_CHOL_H

/* M = L·Lᵀ, L written into the lower triangle of M. Returns 0, or -1 if a
 * pivot is not above min_pivot (the direction is not determined). The
 * caller chooses the scale: an equilibrated matrix with a relative
 * tolerance, or tol·max(diag) when the columns share one scale. */
int mmg_chol(double *M, int p, double min_pivot);

/* Solve L·Lᵀ·x = b in place (x holds b on entry). */
void mmg_chol_solve(const double *L, int p, double *x);

#endif
