#include "estim/chol.h"

#include <math.h>

int mmg_chol(double *M, int p, double min_pivot)
{
    int i, j, k;
    for (i = 0; i < p; i++) {
        for (j = 0; j <= i; j++) {
            double v = M[i * p + j];
            for (k = 0; k < j; k++)
                v -= M[i * p + k] * M[j * p + k];
            if (i == j) {
                if (!(v > min_pivot))
                    return -1;
                M[i * p + i] = sqrt(v);
            } else {
                M[i * p + j] = v / M[j * p + j];
            }
        }
    }
    return 0;
}

void mmg_chol_solve(const double *L, int p, double *x)
{
    int i, k;
    for (i = 0; i < p; i++) {
        for (k = 0; k < i; k++)
            x[i] -= L[i * p + k] * x[k];
        x[i] /= L[i * p + i];
    }
    for (i = p - 1; i >= 0; i--) {
        for (k = i + 1; k < p; k++)
            x[i] -= L[k * p + i] * x[k];
        x[i] /= L[i * p + i];
    }
}
