#include "dsp/frontend.h"

#include <float.h>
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

size_t mmg_frontend_table_bytes(int n) { return 8u * (size_t)((n + 3) / 4) * sizeof(double); }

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
    int s, j, len = 4 * ((n + 3) / 4);
    fe->n = n;
    fe->phi_d = phi_d;
    for (j = 0; j < len; j++) {
        double th = j < n ? mmg_nco_angle(mmg_nco_phase_at(inc, (uint64_t)j)) : 0.0;
        table[j] = j < n ? cos(th) : 0.0; /* past N: zero steps of the last group */
        table[len + j] = j < n ? -sin(th) : 0.0;
    }
    fe->pc = table;
    fe->ps = table + len;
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

/* One lane step (the per-sample path, the block-end padding and, lane by
 * lane, the full-block loop all do exactly this). */
#define FE_STEP(a, l, ur, ui)                                                           \
    do {                                                                                \
        (a)[0][l] += (ur);                                                              \
        (a)[1][l] += (ui);                                                              \
        (a)[2][l] += (a)[0][l];                                                         \
        (a)[3][l] += (a)[1][l];                                                         \
        (a)[4][l] += (a)[2][l];                                                         \
        (a)[5][l] += (a)[3][l];                                                         \
    } while (0)

/* Fold the lane integrators (padded to G steps) into y_b; advance to the
 * next block. */
static mmg_cplx fe_finish(mmg_frontend *fe, const double a[6][MMG_FE_LANES], int *tainted)
{
    const double g = (double)((fe->n + 3) / 4);
    const double g4 = 4.0 * g, g8 = 8.0 * g, g16 = 16.0 * g * g, g32 = 32.0 * g + 16.0;
    double S[6], M[6];
    mmg_cplx P[3], y;
    int k, s;
    for (k = 0; k < 6; k++)
        S[k] = (a[k][0] + a[k][1]) + (a[k][2] + a[k][3]);
    for (k = 0; k < 2; k++) {
        /* Σ l·A, Σ l²·A, Σ l·B over lanes l = 0..3 */
        double ta = (a[k][1] + 2.0 * a[k][2]) + 3.0 * a[k][3];
        double ua = (a[k][1] + 4.0 * a[k][2]) + 9.0 * a[k][3];
        double tb = (a[2 + k][1] + 2.0 * a[2 + k][2]) + 3.0 * a[2 + k][3];
        M[k] = S[k];
        M[2 + k] = (g4 * S[k] - 4.0 * S[2 + k]) + ta;
        M[4 + k] = ((g16 * S[k] - g32 * S[2 + k]) + 32.0 * S[4 + k]) + ((g8 * ta - 8.0 * tb) + ua);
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

mmg_cplx mmg_frontend_block_end(mmg_frontend *fe, int *tainted)
{
    mmg_cplx y;
    int l;
    /* lanes without a sample in the last group take a zero step */
    for (l = (fe->n & 3) ? (fe->n & 3) : MMG_FE_LANES; l < MMG_FE_LANES; l++)
        FE_STEP(fe->acc, l, 0.0, 0.0);
    y = fe_finish(fe, (const double(*)[MMG_FE_LANES])fe->acc, tainted);
    memset(fe->acc, 0, sizeof(fe->acc));
    return y;
}

/* The per-sample path. A rejected sample takes a zero step (the
 * integrators still advance); a flushed one (subnormal double) is mixed
 * as 0.0, exactly like the full-block loop does it. */
#define FE_RUN_BODY(FLUSH)                                                              \
    size_t bad = 0, i;                                                                  \
    int j = fe->j;                                                                      \
    for (i = 0; i < k; i++, j++) {                                                      \
        double xv = (double)x[i], ur = 0.0, ui = 0.0;                                   \
        if (!(fabs(xv) <= SAMPLE_MAX)) {                                                \
            bad++;                                                                      \
        } else {                                                                        \
            if (FLUSH && !(fabs(xv) >= DBL_MIN))                                        \
                xv = 0.0;                                                               \
            ur = xv * fe->pc[j];                                                        \
            ui = xv * fe->ps[j];                                                        \
        }                                                                               \
        FE_STEP(fe->acc, j & (MMG_FE_LANES - 1), ur, ui);                               \
    }                                                                                   \
    fe->j = j;                                                                          \
    if (bad)                                                                            \
        fe->missing = 1;                                                                \
    return bad

size_t mmg_frontend_run_f32(mmg_frontend *fe, const float *x, size_t k) { FE_RUN_BODY(0); }

size_t mmg_frontend_run_f64(mmg_frontend *fe, const double *x, size_t k) { FE_RUN_BODY(1); }

/* The full-block loop: the 4 lanes side by side in local arrays (kept in
 * vector registers), the same per-lane operations as FE_STEP. It also sums
 * |x| per lane: a sum of non-negative terms rounds monotonically, so a sum
 * <= 1e30 proves every sample finite and in range (NaN and Inf stick). */
#if defined(__GNUC__) || defined(__clang__)
#define FE_ALIGNED(p) ((const double *)__builtin_assume_aligned((p), 16))
#else
#define FE_ALIGNED(p) (p)
#endif

#define FE_GROUP(XP, OFF, T, FLUSH)                                                     \
    do {                                                                                \
        int l_;                                                                         \
        for (l_ = 0; l_ < MMG_FE_LANES; l_++) {                                         \
            T xt_ = (XP)[l_];                                                           \
            double xv_ = (double)xt_;                                                   \
            double ur_, ui_;                                                            \
            sa[l_] += FE_ABS_##T(xt_);                                                  \
            if (FLUSH)                                                                  \
                xv_ = fabs(xv_) >= DBL_MIN ? xv_ : 0.0;                                 \
            ur_ = xv_ * pc[(OFF) + l_];                                                 \
            ui_ = xv_ * ps[(OFF) + l_];                                                 \
            ar[l_] += ur_;                                                              \
            ai[l_] += ui_;                                                              \
            br[l_] += ar[l_];                                                           \
            bi[l_] += ai[l_];                                                           \
            cr[l_] += br[l_];                                                           \
            ci[l_] += bi[l_];                                                           \
        }                                                                               \
    } while (0)

#define FE_ABS_float(v) fabsf(v)
#define FE_ABS_double(v) fabs(v)

#define FE_BLOCK_BODY(T, FLUSH, RUN)                                                    \
    const int n = fe->n, full = n / MMG_FE_LANES, rem = n % MMG_FE_LANES;              \
    size_t bad;                                                                         \
    if (fe->j == 0 && ((uintptr_t)fe->pc & 15u) == 0 && ((uintptr_t)fe->ps & 15u) == 0) { \
        const double *pc = FE_ALIGNED(fe->pc), *ps = FE_ALIGNED(fe->ps);                \
        double ar[MMG_FE_LANES] = {0}, ai[MMG_FE_LANES] = {0}, br[MMG_FE_LANES] = {0};  \
        double bi[MMG_FE_LANES] = {0}, cr[MMG_FE_LANES] = {0}, ci[MMG_FE_LANES] = {0};  \
        T sa[MMG_FE_LANES] = {0};                                                       \
        int g, l;                                                                       \
        for (g = 0; g < full; g++)                                                      \
            FE_GROUP(x + MMG_FE_LANES * g, MMG_FE_LANES * g, T, FLUSH);                 \
        if (rem) {                                                                      \
            T xt[MMG_FE_LANES] = {0};                                                   \
            for (l = 0; l < rem; l++)                                                   \
                xt[l] = x[MMG_FE_LANES * full + l];                                     \
            FE_GROUP(xt, MMG_FE_LANES * full, T, FLUSH);                                \
        }                                                                               \
        if ((double)((sa[0] + sa[1]) + (sa[2] + sa[3])) <= SAMPLE_MAX) {                \
            double a[6][MMG_FE_LANES];                                                  \
            for (l = 0; l < MMG_FE_LANES; l++) {                                        \
                a[0][l] = ar[l];                                                        \
                a[1][l] = ai[l];                                                        \
                a[2][l] = br[l];                                                        \
                a[3][l] = bi[l];                                                        \
                a[4][l] = cr[l];                                                        \
                a[5][l] = ci[l];                                                        \
            }                                                                           \
            *y = fe_finish(fe, (const double(*)[MMG_FE_LANES])a, tainted);              \
            return 0;                                                                   \
        }                                                                               \
    }                                                                                   \
    bad = RUN(fe, x, (size_t)(n - fe->j));                                              \
    *y = mmg_frontend_block_end(fe, tainted);                                           \
    return bad

size_t mmg_frontend_block_f32(mmg_frontend *fe, const float *x, mmg_cplx *y, int *tainted)
{
    FE_BLOCK_BODY(float, 0, mmg_frontend_run_f32);
}

size_t mmg_frontend_block_f64(mmg_frontend *fe, const double *x, mmg_cplx *y, int *tainted)
{
    FE_BLOCK_BODY(double, 1, mmg_frontend_run_f64);
}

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
