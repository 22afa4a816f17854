#include "dsp/frontend.h"

#include <math.h>
#include <string.h>

#include "dsp/nco.h"

#define PI 3.14159265358979323846
#define SAMPLE_MAX 1e30

static double choose2(double k) { return k >= 2.0 ? 0.5 * k * (k - 1.0) : 0.0; }

double mmg_cic3_tap(int n, int i)
{
    /* bounded compositions i = a+b+c, 0 <= a,b,c < n (inclusion–exclusion) */
    double di = (double)i, dn = (double)n;
    if (i < 0 || i > 3 * n - 3)
        return 0.0;
    return choose2(di + 2.0) - 3.0 * choose2(di - dn + 2.0) + 3.0 * choose2(di - 2.0 * dn + 2.0) -
           choose2(di - 3.0 * dn + 2.0);
}

size_t mmg_frontend_table_bytes(int n) { return 2u * (size_t)n * sizeof(double); }

void mmg_frontend_reset(mmg_frontend *fe)
{
    fe->j = 0;
    fe->missing = 0;
    fe->taint = 0;
    memset(fe->acc, 0, sizeof(fe->acc));
    fe->pend1 = mmg_c(0.0, 0.0);
    fe->pend2 = mmg_c(0.0, 0.0);
    fe->block = 0;
    fe->blk_phase = mmg_u128_make(0, 0);
    fe->anchor = mmg_cexpi(-fe->phi_d);
}

void mmg_frontend_init(mmg_frontend *fe, int n, mmg_u128 inc, double phi_d, double *table)
{
    double norm = 2.0 / ((double)n * (double)n * (double)n);
    int s, j;
    fe->n = n;
    fe->phi_d = phi_d;
    for (j = 0; j < n; j++) {
        double th = mmg_nco_angle(mmg_nco_phase_at(inc, (uint64_t)j));
        table[j] = cos(th);
        table[n + j] = -sin(th);
    }
    fe->pc = table;
    fe->ps = table + n;
    /* Block b feeds output b+s with weight h[sN + N − 1 − j]: a quadratic in
     * j on each segment. Fit it exactly from j = 0, 1, 2 (integer values, so
     * the halves below are exact). */
    for (s = 0; s < 3; s++) {
        double v0 = mmg_cic3_tap(n, s * n + n - 1);
        double v1 = n > 1 ? mmg_cic3_tap(n, s * n + n - 2) : v0;
        double v2 = n > 2 ? mmg_cic3_tap(n, s * n + n - 3) : v1;
        double c1 = 0.5 * (-3.0 * v0 + 4.0 * v1 - v2);
        double c2 = 0.5 * (v0 - 2.0 * v1 + v2);
        if (n == 1) {
            c1 = 0.0;
            c2 = 0.0;
        } else if (n == 2) {
            c2 = 0.0;
            c1 = v1 - v0;
        }
        fe->w[s][0] = v0 * norm;
        fe->w[s][1] = c1 * norm;
        fe->w[s][2] = c2 * norm;
    }
    fe->blk_inc = mmg_u128_mul(inc, (uint64_t)n);
    fe->anchor_step = mmg_cexpi(-mmg_nco_angle(fe->blk_inc));
    mmg_frontend_reset(fe);
}

mmg_cplx mmg_frontend_block_end(mmg_frontend *fe, int *tainted)
{
    double M[6];
    mmg_cplx P[3], y;
    int k, s;
    for (k = 0; k < 6; k++) {
        M[k] = (fe->acc[k][0] + fe->acc[k][1]) + (fe->acc[k][2] + fe->acc[k][3]);
        fe->acc[k][0] = fe->acc[k][1] = fe->acc[k][2] = fe->acc[k][3] = 0.0;
    }
    for (s = 0; s < 3; s++) {
        mmg_cplx q = mmg_c(fe->w[s][0] * M[0] + fe->w[s][1] * M[2] + fe->w[s][2] * M[4],
                           fe->w[s][0] * M[1] + fe->w[s][1] * M[3] + fe->w[s][2] * M[5]);
        P[s] = mmg_cmul(q, fe->anchor);
    }
    y = mmg_cadd(fe->pend1, P[0]);
    fe->pend1 = mmg_cadd(fe->pend2, P[1]);
    fe->pend2 = P[2];
    if (fe->missing)
        fe->taint |= 7u;
    *tainted = (int)(fe->taint & 1u);
    fe->taint >>= 1;
    fe->missing = 0;
    fe->j = 0;
    fe->block++;
    fe->blk_phase = mmg_u128_add(fe->blk_phase, fe->blk_inc);
    if (fe->block % MMG_FE_REANCHOR == 0)
        fe->anchor = mmg_cexpi(-(mmg_nco_angle(fe->blk_phase) + fe->phi_d));
    else
        fe->anchor = mmg_cmul(fe->anchor, fe->anchor_step);
    return y;
}

/* One sample into its lane. Kept identical between the block loop and the
 * tail loop: the product order x·p, then ·j, then ·j again. */
#define FE_ACCUMULATE(fe, jj, xv)                                                       \
    do {                                                                                \
        int lane_ = (jj) & (MMG_FE_LANES - 1);                                          \
        double dj_ = (double)(jj);                                                      \
        double ur_ = (xv) * (fe)->pc[jj], ui_ = (xv) * (fe)->ps[jj];                    \
        (fe)->acc[0][lane_] += ur_;                                                     \
        (fe)->acc[1][lane_] += ui_;                                                     \
        ur_ *= dj_;                                                                     \
        ui_ *= dj_;                                                                     \
        (fe)->acc[2][lane_] += ur_;                                                     \
        (fe)->acc[3][lane_] += ui_;                                                     \
        ur_ *= dj_;                                                                     \
        ui_ *= dj_;                                                                     \
        (fe)->acc[4][lane_] += ur_;                                                     \
        (fe)->acc[5][lane_] += ui_;                                                     \
    } while (0)

#define FE_RUN_BODY(T)                                                                  \
    size_t bad = 0, i;                                                                  \
    int j = fe->j;                                                                      \
    for (i = 0; i < k; i++, j++) {                                                      \
        double xv = (double)x[i];                                                       \
        if (!(fabs(xv) <= SAMPLE_MAX)) {                                                \
            bad++;                                                                      \
            continue;                                                                   \
        }                                                                               \
        FE_ACCUMULATE(fe, j, xv);                                                       \
    }                                                                                   \
    fe->j = j;                                                                          \
    if (bad)                                                                            \
        fe->missing = 1;                                                                \
    return bad

size_t mmg_frontend_run_f32(mmg_frontend *fe, const float *x, size_t k) { FE_RUN_BODY(float); }

size_t mmg_frontend_run_f64(mmg_frontend *fe, const double *x, size_t k) { FE_RUN_BODY(double); }

mmg_cplx mmg_cic3_response(int n, double f, double fs)
{
    double w = 2.0 * PI * f / fs;
    mmg_cplx num, den, r;
    if (fabs(sin(0.5 * w)) < 1e-300)
        return mmg_c(1.0, 0.0); /* at a multiple of fs the boxcar sums n ones */
    /* Σ_{k<n} e^{−iwk} = e^{−iw(n−1)/2} sin(nw/2)/sin(w/2), avoids cancellation */
    num = mmg_cexpi(-0.5 * w * (double)(n - 1));
    r = mmg_cscale(num, sin(0.5 * w * (double)n) / ((double)n * sin(0.5 * w)));
    den = mmg_cmul(r, r);
    return mmg_cmul(den, r);
}
