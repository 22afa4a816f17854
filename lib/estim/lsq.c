#include "estim/lsq.h"

#include "estim/chol.h"

#include <math.h>
#include <string.h>

#define NB 5 /* complex basis functions */

static void piece_clear(mmg_lsq *s)
{
    s->pn = 0;
    s->fill = 0;
    memset(s->acc, 0, sizeof(s->acc));
    memset(s->tacc, 0, sizeof(s->tacc));
}

void mmg_lsq_start(mmg_lsq *s, int method, int ntr, const mmg_cplx *gstep)
{
    int j;
    memset(s, 0, sizeof(*s));
    s->method = method;
    s->ntr = ntr;
    s->alive = ntr > 0;
    for (j = 0; j < 2; j++) {
        s->g[j] = j < ntr ? mmg_c(1.0, 0.0) : mmg_c(0.0, 0.0);
        s->gstep[j] = j < ntr ? gstep[j] : mmg_c(0.0, 0.0);
    }
}

static inline void tacc2(double *a, mmg_cplx v)
{
    a[0] += v.re;
    a[1] += v.im;
}

static inline void acc2(mmg_ksum *a, mmg_cplx v)
{
    a[0].in += v.re;
    a[1].in += v.im;
}

void mmg_lsq_add(mmg_lsq *s, mmg_cplx z, mmg_cplx e)
{
    mmg_ksum *a = s->acc;
    mmg_cplx ec = mmg_cconj(e);
    acc2(a + MMG_LSQ_E1, e);
    acc2(a + MMG_LSQ_E2, mmg_cmul(e, e));
    acc2(a + MMG_LSQ_R0, z);
    acc2(a + MMG_LSQ_R1, mmg_cmul(ec, z));
    acc2(a + MMG_LSQ_R2, mmg_cmul(e, z));
    a[MMG_LSQ_ZZ].in += mmg_cabs2(z);
    if (s->alive) {
        double *t = s->tacc;
        int j;
        for (j = 0; j < 2; j++) {
            mmg_cplx g = s->g[j];
            tacc2(t + MMG_LSQ_T + 6 * j, g);
            tacc2(t + MMG_LSQ_T + 6 * j + 2, mmg_cmul(ec, g));
            tacc2(t + MMG_LSQ_T + 6 * j + 4, mmg_cmul(e, g));
        }
        t[MMG_LSQ_G11] += mmg_cabs2(s->g[0]);
        t[MMG_LSQ_G22] += mmg_cabs2(s->g[1]);
        tacc2(t + MMG_LSQ_G12, mmg_cmulc(s->g[1], s->g[0]));
        tacc2(t + MMG_LSQ_R3, mmg_cmulc(z, s->g[0]));
        tacc2(t + MMG_LSQ_R4, mmg_cmulc(z, s->g[1]));
    }
    s->pn++;
    if (++s->fill == MMG_KSUM_BLOCK) {
        int k;
        for (k = 0; k < MMG_LSQ_NACC; k++)
            mmg_ksum_flush(&a[k]);
        s->fill = 0;
    }
}

static mmg_cplx val2(const mmg_ksum *a, int idx)
{
    return mmg_c(mmg_ksum_value(&a[idx]), mmg_ksum_value(&a[idx + 1]));
}

static mmg_cplx tval2(const double *t, int idx) { return mmg_c(t[idx], t[idx + 1]); }

/* Gram matrix G[m][m'] = Σ conj(φ_m) φ_m' and r[m] = Σ conj(φ_m) z of a piece. */
static void piece_gram(const mmg_lsq *s, mmg_cplx G[NB][NB], mmg_cplx r[NB])
{
    const mmg_ksum *a = s->acc;
    const double *t = s->tacc;
    double n = (double)s->pn;
    int i, k;
    for (i = 0; i < NB; i++)
        for (k = 0; k < NB; k++)
            G[i][k] = mmg_c(0.0, 0.0);
#define SETH(i_, k_, v_)                                                                \
    do {                                                                                \
        mmg_cplx v__ = (v_);                                                            \
        G[i_][k_] = v__;                                                                \
        G[k_][i_] = mmg_cconj(v__);                                                     \
    } while (0)
    SETH(0, 0, mmg_c(n, 0.0));
    SETH(1, 1, mmg_c(n, 0.0));
    SETH(2, 2, mmg_c(n, 0.0));
    SETH(0, 1, val2(a, MMG_LSQ_E1));
    SETH(0, 2, mmg_cconj(val2(a, MMG_LSQ_E1)));
    SETH(1, 2, mmg_cconj(val2(a, MMG_LSQ_E2)));
    r[0] = val2(a, MMG_LSQ_R0);
    r[1] = val2(a, MMG_LSQ_R1);
    r[2] = val2(a, MMG_LSQ_R2);
    r[3] = tval2(t, MMG_LSQ_R3);
    r[4] = tval2(t, MMG_LSQ_R4);
    for (k = 0; k < 2; k++) {
        int c = 3 + k;
        SETH(0, c, tval2(t, MMG_LSQ_T + 6 * k));
        SETH(1, c, tval2(t, MMG_LSQ_T + 6 * k + 2));
        SETH(2, c, tval2(t, MMG_LSQ_T + 6 * k + 4));
        SETH(c, c, mmg_c(t[k == 0 ? MMG_LSQ_G11 : MMG_LSQ_G22], 0.0));
    }
    SETH(3, 4, tval2(t, MMG_LSQ_G12));
#undef SETH
}

/* The real regressors as combinations of the basis: X_k = Σ_m T[k][m] φ_m. */
static int regressors(const mmg_lsq *s, const mmg_lsq_gains *g, mmg_cplx T[MMG_LSQ_PMAX][NB])
{
    const mmg_cplx I = mmg_c(0.0, 1.0);
    mmg_cplx D = mmg_cmul(g->H[0], g->g_dc), B = mmg_cmul(g->H[1], g->g_beat);
    int p = 6 + 2 * s->ntr, k, m;
    for (k = 0; k < MMG_LSQ_PMAX; k++)
        for (m = 0; m < NB; m++)
            T[k][m] = mmg_c(0.0, 0.0);
    /* DC = g_dc·(q − iΦ̇y) */
    T[MMG_LSQ_Q][0] = D;
    T[MMG_LSQ_RATE][0] = mmg_cmul(mmg_c(0.0, -1.0), D);
    if (s->method == 1) { /* CENTER: free beat coefficient */
        T[MMG_LSQ_C0][1] = g->H[1];
        T[MMG_LSQ_C0 + 1][1] = mmg_cmul(I, g->H[1]);
    } else { /* MODEL: beat = g_beat·(q + iΦ̇y), free feedthrough at DC */
        T[MMG_LSQ_Q][1] = B;
        T[MMG_LSQ_RATE][1] = mmg_cmul(I, B);
        T[MMG_LSQ_C0][0] = g->H[0];
        T[MMG_LSQ_C0 + 1][0] = mmg_cmul(I, g->H[0]);
    }
    T[MMG_LSQ_C2][2] = g->H[2];
    T[MMG_LSQ_C2 + 1][2] = mmg_cmul(I, g->H[2]);
    for (k = 0; k < s->ntr; k++) {
        T[MMG_LSQ_TR + 2 * k][3 + k] = mmg_c(1.0, 0.0);
        T[MMG_LSQ_TR + 2 * k + 1][3 + k] = I;
    }
    return p;
}

#define PK(i, j) ((i) * MMG_LSQ_PMAX - ((i) * ((i) - 1)) / 2 + ((j) - (i))) /* i <= j */

/* Add a piece (sums + gains) into packed normal equations. */
static void fold(const mmg_lsq *s, const mmg_lsq_gains *g, double *A, double *b, double *zz)
{
    mmg_cplx G[NB][NB], r[NB], T[MMG_LSQ_PMAX][NB], GT[NB][MMG_LSQ_PMAX];
    int p, k, l, m, mm;
    if (s->pn == 0)
        return;
    piece_gram(s, G, r);
    p = regressors(s, g, T);
    for (m = 0; m < NB; m++)
        for (l = 0; l < p; l++) {
            mmg_cplx v = mmg_c(0.0, 0.0);
            for (mm = 0; mm < NB; mm++)
                v = mmg_cadd(v, mmg_cmul(G[m][mm], T[l][mm]));
            GT[m][l] = v;
        }
    for (k = 0; k < p; k++) {
        double bk = 0.0;
        for (l = k; l < p; l++) {
            double v = 0.0;
            for (m = 0; m < NB; m++)
                v += mmg_cmulc(GT[m][l], T[k][m]).re; /* Re conj(T_km)·(G T_l)_m */
            A[PK(k, l)] += v;
        }
        for (m = 0; m < NB; m++)
            bk += mmg_cmulc(r[m], T[k][m]).re;
        b[k] += bk;
    }
    *zz += mmg_ksum_value(&s->acc[MMG_LSQ_ZZ]);
}

void mmg_lsq_new_gains(mmg_lsq *s, const mmg_lsq_gains *old)
{
    fold(s, old, s->A, s->b, &s->zz);
    s->n += s->pn;
    s->gsum_dc = mmg_cadd(s->gsum_dc, mmg_cscale(old->g_dc, (double)s->pn));
    s->gsum_beat = mmg_cadd(s->gsum_beat, mmg_cscale(old->g_beat, (double)s->pn));
    piece_clear(s);
}

int mmg_lsq_solve(const mmg_lsq *s, const mmg_lsq_gains *current, double kappa, mmg_lsq_fit *out)
{
    double A[MMG_LSQ_PMAX * (MMG_LSQ_PMAX + 1) / 2], b[MMG_LSQ_PMAX], zz;
    double M[MMG_LSQ_PMAX * MMG_LSQ_PMAX], sc[MMG_LSQ_PMAX], x[MMG_LSQ_PMAX];
    double n, dof, fitted;
    int p = 6 + 2 * s->ntr, i, k;

    memset(out, 0, sizeof(*out));
    memset(M, 0, sizeof(M));
    out->p = p;
    memcpy(A, s->A, sizeof(A));
    memcpy(b, s->b, sizeof(b));
    zz = s->zz;
    fold(s, current, A, b, &zz);
    out->n = s->n + s->pn;
    n = (double)out->n;
    if (n > 0.0) {
        out->g_dc = mmg_cscale(mmg_cadd(s->gsum_dc, mmg_cscale(current->g_dc, (double)s->pn)), 1.0 / n);
        out->g_beat =
            mmg_cscale(mmg_cadd(s->gsum_beat, mmg_cscale(current->g_beat, (double)s->pn)), 1.0 / n);
    }
    if (kappa < 1.0)
        kappa = 1.0;
    dof = n - 0.5 * (double)p * kappa; /* p/2 complex regressors */
    if (!(dof >= kappa))
        return -1;
    for (i = 0; i < p; i++) {
        double d = A[PK(i, i)];
        if (!(d > 0.0) || !(d < HUGE_VAL))
            return -1;
        sc[i] = 1.0 / sqrt(d);
    }
    for (i = 0; i < p; i++)
        for (k = 0; k < p; k++)
            M[i * p + k] = (i <= k ? A[PK(i, k)] : A[PK(k, i)]) * sc[i] * sc[k];
    if (mmg_chol(M, p, 1e-12) != 0) /* equilibrated: relative pivot */
        return -1;
    for (i = 0; i < p; i++)
        x[i] = b[i] * sc[i];
    mmg_chol_solve(M, p, x);
    fitted = 0.0;
    for (i = 0; i < p; i++) {
        out->theta[i] = x[i] * sc[i];
        fitted += out->theta[i] * b[i];
    }
    out->rss = zz - fitted;
    if (out->rss < 0.0)
        out->rss = 0.0; /* rounding in a noise-free stream */
    out->sigma_y2 = out->rss / dof;
    /* complex circular noise: each real component carries σ_y²/2 */
    for (k = 0; k < p; k++) {
        double col[MMG_LSQ_PMAX];
        for (i = 0; i < p; i++)
            col[i] = i == k ? 1.0 : 0.0;
        mmg_chol_solve(M, p, col);
        for (i = 0; i < p; i++)
            out->cov[i][k] = col[i] * sc[i] * sc[k] * 0.5 * out->sigma_y2 * kappa;
    }
    return 0;
}
