/* mmg_cal_fit stage 2: Levenberg–Marquardt on the plant parameters with
 * Hill's exact gains as the model, the linear nuisances (quadrature, rate
 * offset, feedthrough) solved by variable projection at every step.
 *
 * Per segment k with known rate R_k (DESIGN section 2, rate units):
 *   c0_k = b_f + g_dc(p, pump_k)·(q − i(R_k + b))
 *   c1_k = g_beat(p)·(q + i(R_k + b))            (pump-on segments)
 * p = (f0, ln Q, m/m_nominal, φ_p, ln scale). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cal/fit.h"
#include "common/msg.h"
#include "core/internal.h"
#include "model/floquet.h"
#include "model/hill.h"
#include "model/plant.h"

#define NP MMG_CAL_NPARAMS
#define NB 4 /* q, b, b_f re, b_f im */
#define NT (NP + NB)
#define CHI2_LIMIT 25.0
#define RCOND_LIMIT 1e-13

typedef struct fit_ctx {
    const mmg_config *cfg;
    const mmg_fit_obs *obs;
    size_t nobs;
    size_t nres; /* real residuals */
    double m0;   /* nominal pump depth (scale of the m parameter) */
} fit_ctx;

static void physical(const fit_ctx *c, const double x[NP], double *f0, double *q, double *m,
                     double *ph, double *s)
{
    *f0 = x[0];
    *q = exp(x[1]);
    *m = x[2] * c->m0;
    *ph = x[3];
    *s = exp(x[4]);
}

/* gains of the plant at x, pump on and off; -1 outside the valid range */
static int gains(const fit_ctx *c, const double x[NP], mmg_cplx *gd_on, mmg_cplx *gb_on,
                 mmg_cplx *gd_off)
{
    mmg_config k = *c->cfg;
    mmg_sense p;
    mmg_hill hill;
    double f0, q, m, ph, s, fpr;
    physical(c, x, &f0, &q, &m, &ph, &s);
    if (!(f0 >= 0.5 * k.drive_freq_hz && f0 <= 1.5 * k.drive_freq_hz) || !(q >= 1.0 && q <= 1e9) ||
        !(m >= 0.0) || !isfinite(ph) || !isfinite(s))
        return -1;
    k.sense_freq_hz = f0;
    k.sense_q = q;
    k.pump_depth = m;
    k.pump_phase_rad = ph;
    mmg__config_sense(&k, &p);
    if (!(m < mmg_threshold_first_order(&p)))
        return -1;
    fpr = mmg_plant_forcing(&p, s);
    if (mmg_hill_solve(&p, &hill) != 0)
        return -1;
    *gd_on = mmg_cscale(mmg_hill_coef(&hill, 0), fpr);
    *gb_on = mmg_cscale(mmg_cmul(mmg_cconj(mmg_hill_coef(&hill, -1)), mmg_cexpi(-2.0 * k.drive_phase_rad)), fpr);
    p.m = 0.0;
    if (mmg_hill_solve(&p, &hill) != 0)
        return -1;
    *gd_off = mmg_cscale(mmg_hill_coef(&hill, 0), fpr);
    return 0;
}

/* Rows of the linear model for the nuisances, per real residual: value =
 * A·β + const; weights folded in. Fills A (nres × NB) and y (= data − const). */
static void linear_rows(const fit_ctx *c, mmg_cplx gd_on, mmg_cplx gb_on, mmg_cplx gd_off, double *A,
                        double *y)
{
    const mmg_cplx I = mmg_c(0.0, 1.0), mI = mmg_c(0.0, -1.0);
    size_t k, row = 0;
    for (k = 0; k < c->nobs; k++) {
        const mmg_fit_obs *o = &c->obs[k];
        mmg_cplx gd = o->pump ? gd_on : gd_off;
        double w0 = sqrt(2.0 / o->v0), w1 = o->pump ? sqrt(2.0 / o->v1) : 0.0;
        /* c0 = g_d q + (−i g_d) b + b_re + i b_im − i g_d R */
        mmg_cplx col[NB], cst, d;
        int j, part;
        col[0] = gd;
        col[1] = mmg_cmul(mI, gd);
        col[2] = mmg_c(1.0, 0.0);
        col[3] = I;
        cst = mmg_cscale(mmg_cmul(mI, gd), o->rate);
        d = mmg_csub(o->c0, cst);
        for (part = 0; part < 2; part++, row++) {
            for (j = 0; j < NB; j++)
                A[row * NB + (size_t)j] = w0 * (part ? col[j].im : col[j].re);
            y[row] = w0 * (part ? d.im : d.re);
        }
        if (!o->pump)
            continue;
        /* c1 = g_b q + (i g_b) b + i g_b R */
        col[0] = gb_on;
        col[1] = mmg_cmul(I, gb_on);
        col[2] = col[3] = mmg_c(0.0, 0.0);
        cst = mmg_cscale(mmg_cmul(I, gb_on), o->rate);
        d = mmg_csub(o->c1, cst);
        for (part = 0; part < 2; part++, row++) {
            for (j = 0; j < NB; j++)
                A[row * NB + (size_t)j] = w1 * (part ? col[j].im : col[j].re);
            y[row] = w1 * (part ? d.im : d.re);
        }
    }
}

/* Small dense symmetric solve (Gauss–Jordan with partial pivoting);
 * returns -1 if singular. inv receives the inverse when non-NULL. */
static int solve_sym(double *M, int n, double *b, double *inv)
{
    double W[NT * 2 * NT];
    int i, j, k, w = 2 * n;
    for (i = 0; i < n; i++)
        for (j = 0; j < w; j++)
            W[i * w + j] = j < n ? M[i * n + j] : (j - n == i ? 1.0 : 0.0);
    for (k = 0; k < n; k++) {
        int piv = k;
        double big = fabs(W[k * w + k]);
        for (i = k + 1; i < n; i++)
            if (fabs(W[i * w + k]) > big)
                big = fabs(W[i * w + k]), piv = i;
        if (!(big > 0.0))
            return -1;
        if (piv != k)
            for (j = 0; j < w; j++) {
                double t = W[k * w + j];
                W[k * w + j] = W[piv * w + j];
                W[piv * w + j] = t;
            }
        for (i = 0; i < n; i++) {
            double f;
            if (i == k)
                continue;
            f = W[i * w + k] / W[k * w + k];
            for (j = k; j < w; j++)
                W[i * w + j] -= f * W[k * w + j];
        }
    }
    if (b) {
        double x[NT];
        for (i = 0; i < n; i++) {
            x[i] = 0.0;
            for (j = 0; j < n; j++)
                x[i] += W[i * w + n + j] / W[i * w + i] * b[j];
        }
        memcpy(b, x, (size_t)n * sizeof(double));
    }
    if (inv)
        for (i = 0; i < n; i++)
            for (j = 0; j < n; j++)
                inv[i * n + j] = W[i * w + n + j] / W[i * w + i];
    return 0;
}

/* Projected residual r(x) (length nres) and the nuisances; -1 if invalid. */
static int residual(const fit_ctx *c, const double x[NP], double *r, double beta[NB], double *A)
{
    mmg_cplx gd_on, gb_on, gd_off;
    double N[NB * NB], g[NB];
    size_t i;
    int j, k;
    if (gains(c, x, &gd_on, &gb_on, &gd_off) != 0)
        return -1;
    linear_rows(c, gd_on, gb_on, gd_off, A, r);
    for (j = 0; j < NB; j++) {
        g[j] = 0.0;
        for (k = 0; k < NB; k++) {
            double s = 0.0;
            for (i = 0; i < c->nres; i++)
                s += A[i * NB + (size_t)j] * A[i * NB + (size_t)k];
            N[j * NB + k] = s;
        }
        for (i = 0; i < c->nres; i++)
            g[j] += A[i * NB + (size_t)j] * r[i];
    }
    if (solve_sym(N, NB, g, NULL) != 0)
        return -1;
    for (j = 0; j < NB; j++)
        beta[j] = g[j];
    for (i = 0; i < c->nres; i++)
        for (j = 0; j < NB; j++)
            r[i] -= A[i * NB + (size_t)j] * beta[j];
    return 0;
}

static double sumsq(const double *r, size_t n)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < n; i++)
        s += r[i] * r[i];
    return s;
}

/* Eigenvalues of a symmetric matrix (cyclic Jacobi); V receives the
 * eigenvectors as columns. */
static void jacobi_eig(double *S, int n, double *ev, double *V)
{
    int i, j, k, sweep;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            V[i * n + j] = i == j;
    for (sweep = 0; sweep < 60; sweep++) {
        double off = 0.0;
        for (i = 0; i < n; i++)
            for (j = i + 1; j < n; j++)
                off += S[i * n + j] * S[i * n + j];
        if (off < 1e-300)
            break;
        for (i = 0; i < n; i++)
            for (j = i + 1; j < n; j++) {
                double aij = S[i * n + j], th, t, cs, sn;
                if (fabs(aij) < 1e-300)
                    continue;
                th = (S[j * n + j] - S[i * n + i]) / (2.0 * aij);
                t = (th >= 0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
                cs = 1.0 / sqrt(t * t + 1.0);
                sn = t * cs;
                for (k = 0; k < n; k++) {
                    double a = S[k * n + i], b = S[k * n + j];
                    S[k * n + i] = cs * a - sn * b;
                    S[k * n + j] = sn * a + cs * b;
                }
                for (k = 0; k < n; k++) {
                    double a = S[i * n + k], b = S[j * n + k];
                    S[i * n + k] = cs * a - sn * b;
                    S[j * n + k] = sn * a + cs * b;
                }
                for (k = 0; k < n; k++) {
                    double a = V[k * n + i], b = V[k * n + j];
                    V[k * n + i] = cs * a - sn * b;
                    V[k * n + j] = sn * a + cs * b;
                }
            }
    }
    for (i = 0; i < n; i++)
        ev[i] = S[i * n + i];
}

static const char *pname(int k)
{
    /* a char matrix, not pointers: no relocations, so it stays in .rodata */
    static const char n[NT][20] = {"f0", "Q", "pump depth", "pump phase", "scale factor",
                                   "quadrature", "rate offset", "feedthrough (re)", "feedthrough (im)"};
    return n[k];
}

/* Full Jacobian (nres × NT, weighted) of the un-projected model at (x, β). */
static int full_jacobian(const fit_ctx *c, const double x[NP], const double beta[NB], double *J,
                         double *A, double *tmp)
{
    static const double hstep[NP] = {1e-7, 1e-7, 1e-7, 1e-7, 1e-7};
    double xp[NP], y0[1];
    size_t i;
    int k, j;
    (void)y0;
    /* nuisance columns: −A (residual = y − Aβ) */
    if (residual(c, x, tmp, (double[NB]){0}, A) != 0)
        return -1;
    for (i = 0; i < c->nres; i++)
        for (j = 0; j < NB; j++)
            J[i * NT + NP + (size_t)j] = A[i * NB + (size_t)j];
    for (k = 0; k < NP; k++) {
        double *rp = tmp, *rm = tmp + c->nres, bdummy[NB];
        mmg_cplx gd_on, gb_on, gd_off;
        int s;
        for (s = 0; s < 2; s++) {
            double *rr = s ? rm : rp;
            memcpy(xp, x, sizeof(xp));
            xp[k] += s ? -hstep[k] : hstep[k];
            if (gains(c, xp, &gd_on, &gb_on, &gd_off) != 0)
                return -1;
            linear_rows(c, gd_on, gb_on, gd_off, A, rr);
            for (i = 0; i < c->nres; i++) {
                double model = 0.0;
                for (j = 0; j < NB; j++)
                    model += A[i * NB + (size_t)j] * beta[j];
                rr[i] = model - rr[i]; /* model value (incl. the known-rate constant) */
            }
        }
        (void)bdummy;
        for (i = 0; i < c->nres; i++)
            J[i * NT + (size_t)k] = (rp[i] - rm[i]) / (2.0 * hstep[k]);
    }
    return 0;
}

MMG_API int mmg_cal_fit(const mmg_config *nominal, const mmg_cal_run *runs, size_t nruns,
                        mmg_cal_fit_result *out)
{
    mmg_cal_fit_result res;
    mmg_config cfg;
    fit_ctx c;
    mmg_fit_obs *obs = NULL;
    double *A = NULL, *r = NULL, *rt = NULL, *J = NULL, *tmp = NULL;
    double x[NP], beta[NB], chi2, lambda = 1e-3;
    size_t nobs = 0, i, k, nres = 0;
    int rc, it, done_iter = 0, distinct_on = 0, have_off = 0;
    double first_on_rate = 0.0;
    mmg_msg m;

    if (!nominal || !runs || !out)
        return MMG_E_NULL;
    if (out->struct_size != sizeof(*out))
        return MMG_E_STRUCT_SIZE;
    memset(&res, 0, sizeof(res));
    res.struct_size = sizeof(res);
    mmg_msg_init(&m, res.message, sizeof(res.message));
#define FAIL(code)                                                                      \
    do {                                                                                \
        rc = (code);                                                                    \
        goto done;                                                                      \
    } while (0)
    rc = mmg__config_import(nominal, &cfg);
    if (rc != MMG_OK)
        return rc;
    cfg.method = MMG_METHOD_CENTER;
    if (mmg__config_validate(&cfg, NULL, NULL, res.message, sizeof(res.message)) != MMG_OK) {
        memcpy(out, &res, sizeof(res));
        return MMG_E_CONFIG;
    }
    if (!(cfg.pump_depth > 0.0)) {
        mmg_msg_str(&m, "the nominal pump depth must be > 0 (pump-on segments use it)");
        FAIL(MMG_E_CONFIG);
    }
    if (nruns == 0) {
        mmg_msg_str(&m, "no runs");
        FAIL(MMG_E_RANGE);
    }
    for (i = 0; i < nruns; i++) {
        const mmg_cal_run *rr = &runs[i];
        if (rr->struct_size != sizeof(*rr))
            FAIL(MMG_E_STRUCT_SIZE);
        if ((!rr->samples_f32 == !rr->samples_f64) || !rr->segments || rr->nsegments == 0) {
            mmg_msg_str(&m, "run ");
            mmg_msg_int(&m, (long)i);
            mmg_msg_str(&m, ": give exactly one of samples_f32/samples_f64, and >= 1 segment");
            FAIL(MMG_E_NULL);
        }
        /* the chain treats a non-finite sample as missing, which would bias
         * the segment's coefficients: a calibration run must be complete */
        for (k = 0; k < rr->n; k++)
            if (rr->samples_f32 ? !isfinite(rr->samples_f32[k]) : !isfinite(rr->samples_f64[k])) {
                mmg_msg_str(&m, "run ");
                mmg_msg_int(&m, (long)i);
                mmg_msg_str(&m, ": sample ");
                mmg_msg_int(&m, (long)k);
                mmg_msg_str(&m, " is not finite (calibration runs must be complete)");
                FAIL(MMG_E_RANGE);
            }
        for (k = 0; k < rr->nsegments; k++) {
            const mmg_cal_segment *s = &rr->segments[k];
            size_t j;
            if (s->first > rr->n || s->count > rr->n - s->first || !isfinite(s->rate_rad_s)) {
                mmg_msg_str(&m, "run ");
                mmg_msg_int(&m, (long)i);
                mmg_msg_str(&m, " segment ");
                mmg_msg_int(&m, (long)k);
                mmg_msg_str(&m, ": outside the run or non-finite rate");
                FAIL(MMG_E_RANGE);
            }
            for (j = 0; j < k; j++) {
                const mmg_cal_segment *o = &rr->segments[j];
                if (s->first < o->first + o->count && o->first < s->first + s->count) {
                    mmg_msg_str(&m, "run ");
                    mmg_msg_int(&m, (long)i);
                    mmg_msg_str(&m, ": segments overlap");
                    FAIL(MMG_E_RANGE);
                }
            }
            if (s->pump_on) {
                if (distinct_on == 0) {
                    distinct_on = 1;
                    first_on_rate = s->rate_rad_s;
                } else if (fabs(s->rate_rad_s - first_on_rate) > 1e-3 * 7.2921150e-5) {
                    distinct_on = 2;
                }
            } else {
                have_off = 1;
            }
            nobs++;
        }
    }
    if (distinct_on < 2 || !have_off) {
        mmg_msg_str(&m, distinct_on < 2 ? "needs pump-on segments at two or more different known rates "
                                          "(to separate quadrature and rate offset from the gains)"
                                        : "needs a pump-off segment at a known rate (to separate the "
                                          "scale factor and Q from the pump depth)");
        res.unidentified = distinct_on < 2 ? (MMG_CAL_P_F0 | MMG_CAL_P_Q | MMG_CAL_P_M |
                                               MMG_CAL_P_PHASE | MMG_CAL_P_SCALE)
                                            : (MMG_CAL_P_Q | MMG_CAL_P_M | MMG_CAL_P_SCALE);
        FAIL(MMG_E_UNIDENTIFIABLE);
    }

    obs = calloc(nobs, sizeof(*obs));
    if (!obs)
        FAIL(MMG_E_NOMEM);
    for (i = 0, k = 0; i < nruns; k += runs[i].nsegments, i++) {
        rc = mmg_fit_demod_run(&cfg, &runs[i], i, obs + k, res.message, sizeof(res.message));
        if (rc != MMG_OK)
            goto done;
    }
    for (i = 0; i < nobs; i++)
        nres += obs[i].pump ? 4u : 2u;
    c.cfg = &cfg;
    c.obs = obs;
    c.nobs = nobs;
    c.nres = nres;
    c.m0 = cfg.pump_depth;
    if (nres <= NT) {
        mmg_msg_str(&m, "too few segments for 9 unknowns");
        FAIL(MMG_E_UNIDENTIFIABLE);
    }
    A = malloc(nres * NB * sizeof(double));
    r = malloc(nres * sizeof(double));
    rt = malloc(nres * sizeof(double));
    J = malloc(nres * NT * sizeof(double));
    tmp = malloc(2 * nres * sizeof(double));
    if (!A || !r || !rt || !J || !tmp)
        FAIL(MMG_E_NOMEM);

    x[0] = cfg.sense_freq_hz;
    x[1] = log(cfg.sense_q);
    x[2] = 1.0;
    x[3] = cfg.pump_phase_rad;
    x[4] = log(cfg.scale_factor);
    if (cfg.scale_factor < 0.0) {
        mmg_msg_str(&m, "negative scale factors are not supported by the fit");
        FAIL(MMG_E_CONFIG);
    }
    if (residual(&c, x, r, beta, A) != 0) {
        mmg_msg_str(&m, "the nominal parameters are outside the valid range");
        FAIL(MMG_E_NO_CONVERGENCE);
    }
    chi2 = sumsq(r, nres);
    for (it = 0; it < 200 && !done_iter; it++) {
        /* Jacobian of the projected residual (variable projection), central differences */
        double JtJ[NP * NP], g[NP], step[NP], xt[NP], bt[NB], chi2t;
        static const double h[NP] = {1e-7, 1e-7, 1e-7, 1e-7, 1e-7};
        int a, b, accepted = 0;
        for (a = 0; a < NP; a++) {
            double *rp = tmp, *rm = tmp + nres;
            memcpy(xt, x, sizeof(xt));
            xt[a] += h[a];
            if (residual(&c, xt, rp, bt, A) != 0)
                FAIL(MMG_E_NO_CONVERGENCE);
            xt[a] = x[a] - h[a];
            if (residual(&c, xt, rm, bt, A) != 0)
                FAIL(MMG_E_NO_CONVERGENCE);
            for (i = 0; i < nres; i++)
                J[i * NT + (size_t)a] = (rp[i] - rm[i]) / (2.0 * h[a]);
        }
        for (a = 0; a < NP; a++) {
            g[a] = 0.0;
            for (i = 0; i < nres; i++)
                g[a] += J[i * NT + (size_t)a] * r[i];
            for (b = 0; b < NP; b++) {
                double s = 0.0;
                for (i = 0; i < nres; i++)
                    s += J[i * NT + (size_t)a] * J[i * NT + (size_t)b];
                JtJ[a * NP + b] = s;
            }
        }
        while (lambda < 1e12) {
            double M[NP * NP];
            for (a = 0; a < NP; a++)
                for (b = 0; b < NP; b++)
                    M[a * NP + b] = JtJ[a * NP + b] * (a == b ? 1.0 + lambda : 1.0);
            for (a = 0; a < NP; a++)
                step[a] = -g[a];
            if (solve_sym(M, NP, step, NULL) == 0) {
                for (a = 0; a < NP; a++)
                    xt[a] = x[a] + step[a];
                if (residual(&c, xt, rt, bt, A) == 0 && (chi2t = sumsq(rt, nres)) <= chi2) {
                    double rel = (chi2 - chi2t) / (chi2 > 0.0 ? chi2 : 1.0);
                    memcpy(x, xt, sizeof(x));
                    memcpy(r, rt, nres * sizeof(double));
                    memcpy(beta, bt, sizeof(beta));
                    chi2 = chi2t;
                    lambda = lambda > 1e-9 ? lambda * 0.3 : lambda;
                    accepted = 1;
                    if (rel < 1e-13)
                        done_iter = 1; /* converged */
                    break;
                }
            }
            lambda *= 10.0;
        }
        if (!accepted) {
            /* no downhill step left: at the minimum if the gradient is tiny */
            double gn = 0.0;
            for (a = 0; a < NP; a++)
                gn += g[a] * g[a] / (JtJ[a * NP + a] > 0.0 ? JtJ[a * NP + a] : 1.0);
            if (gn > 1e-6 * (chi2 + 1.0)) {
                mmg_msg_str(&m, "Levenberg-Marquardt made no progress (chi2 = ");
                mmg_msg_dbl(&m, chi2);
                mmg_msg_str(&m, ")");
                FAIL(MMG_E_NO_CONVERGENCE);
            }
            break;
        }
    }
    res.iterations = it;
    if (!done_iter && it >= 200) {
        mmg_msg_str(&m, "no convergence in 200 Levenberg-Marquardt iterations");
        FAIL(MMG_E_NO_CONVERGENCE);
    }

    /* covariance and identifiability from the full Jacobian at the solution */
    {
        double F[NT * NT], Fn[NT * NT], V[NT * NT], ev[NT], cov[NT * NT], dsc[NT], f0, q, mm, ph, s;
        double emax = 0.0, emin = HUGE_VAL, infl;
        int a, b, imin = 0;
        if (full_jacobian(&c, x, beta, J, A, tmp) != 0)
            FAIL(MMG_E_NO_CONVERGENCE);
        for (a = 0; a < NT; a++)
            for (b = 0; b < NT; b++) {
                double sum = 0.0;
                for (i = 0; i < nres; i++)
                    sum += J[i * NT + (size_t)a] * J[i * NT + (size_t)b];
                F[a * NT + b] = sum;
            }
        for (a = 0; a < NT; a++)
            dsc[a] = F[a * NT + a] > 0.0 ? 1.0 / sqrt(F[a * NT + a]) : 0.0;
        for (a = 0; a < NT; a++)
            for (b = 0; b < NT; b++)
                Fn[a * NT + b] = F[a * NT + b] * dsc[a] * dsc[b];
        jacobi_eig(Fn, NT, ev, V);
        for (a = 0; a < NT; a++) {
            if (ev[a] > emax)
                emax = ev[a];
            if (ev[a] < emin)
                emin = ev[a], imin = a;
        }
        res.rcond = emax > 0.0 ? emin / emax : 0.0;
        if (!(res.rcond > RCOND_LIMIT)) {
            mmg_msg_str(&m, "not identifiable from these runs:");
            for (a = 0; a < NT; a++)
                if (fabs(V[a * NT + imin]) > 0.3) {
                    mmg_msg_str(&m, " ");
                    mmg_msg_str(&m, pname(a));
                    if (a < NP)
                        res.unidentified |= 1u << a;
                }
            mmg_msg_str(&m, " (add rates or a pump-off run; see docs/calibration.md)");
            FAIL(MMG_E_UNIDENTIFIABLE);
        }
        if (solve_sym(F, NT, NULL, cov) != 0)
            FAIL(MMG_E_UNIDENTIFIABLE);
        res.dof = (unsigned)(nres - NT);
        res.chi2 = chi2;
        infl = chi2 / (double)res.dof > 1.0 ? sqrt(chi2 / (double)res.dof) : 1.0;
        physical(&c, x, &f0, &q, &mm, &ph, &s);
        res.f0_hz = f0;
        res.q = q;
        res.pump_depth = mm;
        res.pump_phase_rad = ph;
        res.scale = s;
        {
            /* d(physical)/d(x): f0 1, Q = e^x → Q, m = m0·x, φ 1, S = e^x → S */
            double dj[NP];
            dj[0] = 1.0;
            dj[1] = q;
            dj[2] = c.m0;
            dj[3] = 1.0;
            dj[4] = s;
            for (a = 0; a < NP; a++) {
                for (b = 0; b < NP; b++)
                    res.cov[a][b] = cov[a * NT + b] * dj[a] * dj[b] * infl * infl;
                res.sigma[a] = sqrt(res.cov[a][a]);
            }
        }
        res.quadrature_rad_s = beta[0];
        res.bias_rad_s = beta[1];
        res.feedthrough[0] = beta[2];
        res.feedthrough[1] = beta[3];
        for (a = 0; a < NB; a++)
            res.nuisance_sigma[a] = sqrt(cov[(NP + a) * NT + NP + a]) * infl;
        if (chi2 / (double)res.dof > CHI2_LIMIT) {
            mmg_msg_str(&m, "the runs contradict each other or the model: chi2/dof = ");
            mmg_msg_dbl(&m, chi2 / (double)res.dof);
            FAIL(MMG_E_INCONSISTENT);
        }
    }
    rc = MMG_OK;
done:
#undef FAIL
    free(obs);
    free(A);
    free(r);
    free(rt);
    free(J);
    free(tmp);
    memcpy(out, &res, sizeof(res));
    return rc;
}
