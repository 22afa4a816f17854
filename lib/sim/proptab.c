#include "sim/proptab.h"

#include <math.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559
#define KMAX 40

/* Taylor coefficients (times h_s^k) of sin(θ + ω_m u) on a sub-step. */
static void sin_series(double theta, double wh, double *sig)
{
    double S = sin(theta), C = cos(theta), fk = 1.0;
    int k;
    for (k = 0; k <= KMAX; k++) {
        double v;
        switch (k & 3) {
        case 0: v = S; break;
        case 1: v = C; break;
        case 2: v = -S; break;
        default: v = -C; break;
        }
        sig[k] = fk * v;
        fk *= wh / (double)(k + 1);
    }
}

static double conv(const double *sig, const double *y, int k)
{
    double s = 0.0;
    int j;
    for (j = 0; j <= k; j++)
        s += sig[j] * y[k - j];
    return s;
}

static double amax(const double *v, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; i++)
        if (fabs(v[i]) > m)
            m = fabs(v[i]);
    return m;
}

void mmg_sim_tab_node(const mmg_sim_axis *ax, double theta, double out[MMG_SIM_TAB_E])
{
    /* state: fundamental matrix columns (x1, v1), (x2, v2) and Q11, Q12, Q22 */
    double st[7] = {1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
    double w0 = ax->w0, a = ax->a, m = ax->m;
    double weff = w0 * (1.0 + fabs(m)) + 2.0 * a + ax->wm;
    int ns = (int)ceil(weff * ax->h / 0.5), s, k, i;
    double hs, qt = 1.0 / (w0 * w0);
    double L00, L10, d;

    if (ns < 1)
        ns = 1;
    hs = ax->h / (double)ns;
    for (s = 0; s < ns; s++) {
        double sig[KMAX + 1];
        double T[7][KMAX + 1];
        double sum[7];
        int small = 0;
        sin_series(theta + ax->wm * hs * (double)s, ax->wm * hs, sig);
        for (i = 0; i < 7; i++) {
            T[i][0] = st[i];
            sum[i] = st[i];
        }
        for (k = 0; k < KMAX; k++) {
            double c = hs / (double)(k + 1);
            double tmax, nX, nQ, tQ;
            /* x' = ω0 v ;  v' = −2a v − ω0 (1 + m sin θ) x */
            T[0][k + 1] = c * w0 * T[1][k];
            T[1][k + 1] = c * (-2.0 * a * T[1][k] - w0 * T[0][k] - w0 * m * conv(sig, T[0], k));
            T[2][k + 1] = c * w0 * T[3][k];
            T[3][k + 1] = c * (-2.0 * a * T[3][k] - w0 * T[2][k] - w0 * m * conv(sig, T[2], k));
            /* Q' = AQ + QAᵀ + b bᵀ, b = (0, 1/ω0) */
            T[4][k + 1] = c * 2.0 * w0 * T[5][k];
            T[5][k + 1] = c * (w0 * T[6][k] - w0 * T[4][k] - w0 * m * conv(sig, T[4], k) -
                               2.0 * a * T[5][k]);
            T[6][k + 1] = c * (-2.0 * w0 * T[5][k] - 2.0 * w0 * m * conv(sig, T[5], k) -
                               4.0 * a * T[6][k] + (k == 0 ? qt : 0.0));
            for (i = 0; i < 7; i++)
                sum[i] += T[i][k + 1];
            {
                double tx[4] = {T[0][k + 1], T[1][k + 1], T[2][k + 1], T[3][k + 1]};
                double tq[3] = {T[4][k + 1], T[5][k + 1], T[6][k + 1]};
                tmax = amax(tx, 4);
                tQ = amax(tq, 3);
                nX = amax(sum, 4);
                nQ = amax(sum + 4, 3);
            }
            if (k >= 3 && tmax <= 1e-22 * nX && tQ <= 1e-22 * nQ) {
                if (++small >= 2)
                    break;
            } else {
                small = 0;
            }
        }
        for (i = 0; i < 7; i++)
            st[i] = sum[i];
    }
    /* Φ row-major: [[x1, x2], [v1, v2]] */
    out[0] = st[0];
    out[1] = st[2];
    out[2] = st[1];
    out[3] = st[3];
    /* Cholesky of Q: positive definite for w0 > 0, h > 0 */
    L00 = sqrt(st[4]);
    L10 = st[5] / L00;
    d = st[6] - L10 * L10;
    out[4] = L00;
    out[5] = L10;
    out[6] = d > 0.0 ? sqrt(d) : 0.0;
}

/* Largest |c_j| over j in [j0, j1] for the entries of one family. */
static double band_max(const mmg_cplx (*c)[MMG_SIM_TAB_E], int j0, int j1, int e0, int e1)
{
    double m = 0.0;
    int j, e;
    for (j = j0; j <= j1; j++)
        for (e = e0; e < e1; e++)
            if (mmg_cabs(c[j][e]) > m)
                m = mmg_cabs(c[j][e]);
    return m;
}

int mmg_sim_tab_build(const mmg_sim_axis *ax, mmg_sim_tab *t)
{
    static const int fam[3] = {0, 4, 7};
    double f[MMG_SIM_TAB_NMAX][MMG_SIM_TAB_E];
    mmg_cplx c[MMG_SIM_TAB_NMAX / 2 + 1][MMG_SIM_TAB_E];
    int N, i, j, e, fm;

    if (!(ax->w0 > 0.0) || !(ax->a >= 0.0) || !(ax->h > 0.0) || !(ax->wm > 0.0) ||
        !isfinite(ax->m) || !isfinite(ax->phi_p) || !isfinite(ax->w0 * ax->h))
        return -1;
    memset(t, 0, sizeof(*t));
    for (N = 32; N <= MMG_SIM_TAB_NMAX; N *= 2) {
        double scale[2];
        int ok = 1, J = 0;
        for (i = 0; i < N; i++)
            mmg_sim_tab_node(ax, TWO_PI * (double)i / (double)N, f[i]);
        for (j = 0; j <= N / 2; j++) {
            double sr[MMG_SIM_TAB_E] = {0}, si[MMG_SIM_TAB_E] = {0};
            for (i = 0; i < N; i++) {
                double ang = TWO_PI * (double)((i * j) % N) / (double)N;
                double cr = cos(ang), ci = sin(ang);
                for (e = 0; e < MMG_SIM_TAB_E; e++) {
                    sr[e] += f[i][e] * cr;
                    si[e] -= f[i][e] * ci;
                }
            }
            for (e = 0; e < MMG_SIM_TAB_E; e++)
                c[j][e] = mmg_c(sr[e] / (double)N, si[e] / (double)N);
        }
        for (fm = 0; fm < 2; fm++) {
            double tol;
            int jf = 0;
            scale[fm] = band_max((const mmg_cplx(*)[MMG_SIM_TAB_E])c, 0, 0, fam[fm], fam[fm + 1]);
            /* 1e-15: 30x above the rounding floor of the DFT (node values carry
             * ~2e-16 relative error, averaged over N >= 32 nodes) */
            tol = 1e-15 * scale[fm];
            /* the spectrum must have fallen below it by N/4 (no aliasing) */
            if (band_max((const mmg_cplx(*)[MMG_SIM_TAB_E])c, N / 4, N / 2, fam[fm],
                         fam[fm + 1]) > tol)
                ok = 0;
            for (j = 1; j <= N / 2; j++)
                if (band_max((const mmg_cplx(*)[MMG_SIM_TAB_E])c, j, j, fam[fm], fam[fm + 1]) >
                    tol)
                    jf = j;
            if (jf > J)
                J = jf;
        }
        if (!ok)
            continue;
        if (J > MMG_SIM_TAB_J)
            return -2;
        t->J = J;
        t->nodes = N;
        for (e = 0; e < MMG_SIM_TAB_E; e++)
            t->c0[e] = c[0][e].re;
        {
            mmg_cplx rot1 = mmg_cexpi(-ax->phi_p), rot = rot1;
            for (j = 1; j <= J; j++, rot = mmg_cmul(rot, rot1))
            for (e = 0; e < MMG_SIM_TAB_E; e++) {
                mmg_cplx v = mmg_cscale(mmg_cmul(c[j][e], rot), 2.0);
                t->re[j - 1][e] = v.re;
                t->im[j - 1][e] = v.im;
            }
        }
        return 0;
    }
    return -2;
}
