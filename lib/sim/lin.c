/* Exact engine for eq. (7) and eq. (4).
 *
 * Both plants are linear in α with a coefficient periodic in the pump phase,
 * so the solution splits exactly into
 *   α = α_ss + α_tr + α_h:
 * - α_ss, the periodic steady state of Hill's method (lib/model/hill.h) for
 *   the current forcing, evaluated at every sample as Re(E_n Σ C_k P_n^k)
 *   with exact-phase phasors E_n = e^{iΩt_n}, P_n = e^{iω_m t_n};
 * - α_tr (eq. (4) only), the response to the drive's start-up transient
 *   g_h = Re W(t), W ∝ e^{st}, s = −a_γ + iω_γd: Re(W_n Σ C'_k P_n^k) with the
 *   complex-exponent Hill solution (hillc.h);
 * - α_h, the homogeneous remainder that makes the initial conditions (rest,
 *   or continuity after a change of the forcing or of the plant) hold, plus
 *   the response to the force noise: propagated sample by sample with the
 *   exact transition matrix Φ(θ_n) and noise factor L(θ_n) of proptab.h.
 * Nothing is integrated numerically at run time; the only errors are
 * rounding (phasor recurrences re-anchored every MMG_SIM_ANCHOR samples,
 * tables exact to ~1e-16) and the truncations at 1e-17 … 1e-20 relative
 * stated where they are made. */
#include <math.h>
#include <string.h>

#include "sim/sim_internal.h"

#define TWO_PI 6.283185307179586476925286766559

/* A component is dropped once it has decayed below this fraction of its
 * size when it was (re)started or of the steady-state amplitude, whichever
 * is larger: far below double rounding of the signal, and it keeps the
 * state out of the (slow) subnormal range. */
#define DROP 1e-20

void mmg__sim_poly_set(mmg_sim_poly *pl, const mmg_cplx *A, int K, mmg_cplx scale)
{
    double big = 0.0;
    int k, Ke = 0;
    for (k = -K; k <= K; k++)
        if (mmg_cabs(A[k + K]) > big)
            big = mmg_cabs(A[k + K]);
    /* harmonics below 1e-18 of the largest change nothing in double */
    for (k = 1; k <= K; k++)
        if (mmg_cabs(A[K + k]) > 1e-18 * big || mmg_cabs(A[K - k]) > 1e-18 * big)
            Ke = k;
    memset(pl, 0, sizeof(*pl));
    pl->K = Ke;
    for (k = -Ke; k <= Ke; k++)
        pl->C[k + Ke] = mmg_cmul(scale, A[k + K]);
    pl->c0 = pl->C[Ke];
    for (k = 1; k <= Ke; k++) {
        mmg_cplx cp = pl->C[Ke + k], cm = pl->C[Ke - k];
        pl->u[k] = cp.re + cm.re;
        pl->v[k] = cm.im - cp.im;
        pl->x[k] = cp.im + cm.im;
        pl->y[k] = cp.re - cm.re;
    }
}

/* Re(Z Σ C_k P^k) and its time derivative Re(Z Σ (s + ikω_m) C_k P^k),
 * Z ∝ e^{st}: the slow, direct form used at (re)starts. */
void mmg__sim_poly_state(const mmg_sim_poly *pl, mmg_cplx Z, mmg_cplx s, mmg_cplx P, double wm,
                         double *x, double *xdot)
{
    mmg_cplx sum = mmg_c(0.0, 0.0), dsum = mmg_c(0.0, 0.0), pk = mmg_c(1.0, 0.0);
    int k, K = pl->K;
    for (k = 0; k <= K; k++) {
        mmg_cplx t = mmg_cmul(pl->C[K + k], pk);
        sum = mmg_cadd(sum, t);
        dsum = mmg_cadd(dsum, mmg_cmul(mmg_c(s.re, s.im + (double)k * wm), t));
        if (k > 0) {
            mmg_cplx tm = mmg_cmul(pl->C[K - k], mmg_cconj(pk));
            sum = mmg_cadd(sum, tm);
            dsum = mmg_cadd(dsum, mmg_cmul(mmg_c(s.re, s.im - (double)k * wm), tm));
        }
        pk = mmg_cmul(pk, P);
    }
    *x = mmg_cmul(Z, sum).re;
    *xdot = mmg_cmul(Z, dsum).re;
}

static inline mmg_cplx poly_fast(const mmg_sim_poly *pl, const mmg_cplx *pw)
{
    double sr = pl->c0.re, si = pl->c0.im;
    int k;
    for (k = 1; k <= pl->K; k++) {
        sr += pl->u[k] * pw[k].re + pl->v[k] * pw[k].im;
        si += pl->x[k] * pw[k].re + pl->y[k] * pw[k].im;
    }
    return mmg_c(sr, si);
}

/* Complex forcing amplitude of eq. (7): F_r sin(Ωt+φd) + F_q cos(Ωt+φd) = Re(F̂ e^{iΩt}). */
static mmg_cplx forcing_hat(const mmg_sim_model *md)
{
    return mmg_cmul(mmg_c(md->Fq, -md->Fr), mmg_cexpi(md->dev.drive_phase_rad));
}

/* Everything of the engine that depends on the model and parameters but
 * not on the state: steady-state and transient polynomials, tables. */
static int build(mmg_sim_lin *L, const mmg_sim_model *md, const mmg_sim_params *p, double h,
                 int plant)
{
    mmg_sim_axis ax;
    mmg_cplx Hp;
    if (mmg_hill_solve(&md->sa, &L->hill) != 0)
        return MMG_E_NUMERIC;
    mmg__sim_poly_set(&L->ss, L->hill.A, L->hill.K, forcing_hat(md));
    L->bfe = mmg_cmul(mmg_c(p->feedthrough_re, p->feedthrough_im),
                      mmg_cexpi(md->dev.drive_phase_rad));
    ax.w0 = md->sa.w0;
    ax.a = md->sa.a;
    ax.m = md->sa.m;
    ax.wm = md->sa.wm;
    ax.phi_p = md->sa.phi_p;
    ax.h = h;
    if (mmg_sim_tab_build(&ax, &L->tab) != 0)
        return MMG_E_NUMERIC;
    if (plant == MMG_SIM_PLANT_EQ4) {
        L->s = mmg_c(-md->a_g, md->w_gd);
        if (mmg_sim_hill_solve(&md->sa, L->s, &L->hb) != 0)
            return MMG_E_NUMERIC;
        /* forcing from g_h: F_r·(−g_h'/Ω) + F_q·g_h = Re(W·(F_q − F_r s/Ω)) */
        Hp = mmg_csub(mmg_c(md->Fq, 0.0), mmg_cscale(L->s, md->Fr / md->wd));
        mmg__sim_poly_set(&L->tr, L->hb.B, L->hb.K, Hp);
    }
    return MMG_OK;
}

static double ss_amplitude(const mmg_sim_poly *pl)
{
    double a = 0.0;
    int k;
    for (k = 0; k <= 2 * pl->K; k++)
        a += mmg_cabs(pl->C[k]);
    return a;
}

/* α and α' of the particular part (steady state + drive transient) at the
 * current sample, with the phasors the fast path uses. */
static void particular(const mmg_sim *s, const mmg_sim_lin *L, const mmg_sim_model *md,
                       double *x, double *xd)
{
    double a, ad;
    mmg__sim_poly_state(&L->ss, s->ph_d.z, mmg_c(0.0, md->wd), s->ph_p.z, md->sa.wm, x, xd);
    if (L->tr_on) {
        mmg__sim_poly_state(&L->tr, L->W, L->s, s->ph_p.z, md->sa.wm, &a, &ad);
        *x += a;
        *xd += ad;
    }
}

/* Start the drive transient W at the current sample from g_h, g_h'. */
static void start_drive(mmg_sim *s, mmg_sim_lin *L, const mmg_sim_model *md, double gh, double ghd)
{
    if (gh == 0.0 && ghd == 0.0) {
        L->tr_on = 0;
        L->W = mmg_c(0.0, 0.0);
        return;
    }
    /* Re W = g_h, Re(sW) = −a_γ Re W − ω_γd Im W = g_h' */
    L->Wc = mmg_c(gh, -(ghd + md->a_g * gh) / md->w_gd);
    L->W = L->Wc;
    L->nc = s->n;
    mmg_sim_phasor_init(&L->wph, md->w_gd / TWO_PI, s->fs, s->n);
    L->wstep = mmg_cscale(L->wph.step, exp(-md->a_g * s->h));
    L->tr_thr = DROP * mmg_cabs(L->Wc);
    L->tr_on = 1;
}

static void set_h_threshold(mmg_sim_lin *L)
{
    double nx = fabs(L->xh[0]) + fabs(L->xh[1]);
    double amp = ss_amplitude(&L->ss);
    L->h_thr = DROP * (nx > amp ? nx : amp);
    if (L->h_thr < 1e-300)
        L->h_thr = 1e-300;
}

int mmg__sim_lin_setup(mmg_sim *s, int from_rest)
{
    mmg_sim_lin *L = &s->lin;
    const mmg_sim_model *md = &s->md;
    double x, xd;
    int rc;

    memset(L, 0, sizeof(*L));
    rc = build(L, md, &s->p, s->h, s->p.plant);
    if (rc != MMG_OK)
        return rc;
    if (s->p.plant == MMG_SIM_PLANT_EQ4 && from_rest) {
        /* γ = γ' = 0: g_h = −g_ss(0), g_h' = −g_ss'(0), g_ss = cos(Ωt + φd) */
        double pd = md->dev.drive_phase_rad;
        start_drive(s, L, md, -cos(pd), md->wd * sin(pd));
    }
    if (from_rest) {
        particular(s, L, md, &x, &xd);
        L->xh[0] = -x;
        L->xh[1] = -xd / md->sa.w0;
        L->h_on = 1;
    }
    if (md->force_gain > 0.0)
        L->h_on = 1;
    set_h_threshold(L);
    return MMG_OK;
}

double mmg__sim_lin_alpha_now(const mmg_sim *s)
{
    double x, xd;
    particular(s, &s->lin, &s->md, &x, &xd);
    return x + (s->lin.h_on ? s->lin.xh[0] : 0.0);
}

double mmg__sim_lin_drive_now(const mmg_sim *s)
{
    mmg_cplx e = mmg_cmul(s->ph_d.z, mmg_cexpi(s->md.dev.drive_phase_rad));
    return e.re + (s->lin.tr_on ? s->lin.W.re : 0.0);
}

int mmg__sim_lin_change(mmg_sim *s, const mmg_sim_model *nmd, const mmg_sim_params *np)
{
    mmg_sim_lin *L = &s->lin, nl;
    const mmg_sim_model *omd = &s->md;
    double xo, xdo, xn, xdn, vh;
    int rc;

    /* old particular solution and drive at the current sample */
    particular(s, L, omd, &xo, &xdo);
    vh = L->xh[1];

    nl = *L;
    rc = build(&nl, nmd, np, s->h, np->plant);
    if (rc != MMG_OK)
        return rc;
    if (nmd->sa.wm != omd->sa.wm) {
        /* pump phase is ω_m t_n − φ_p with the new ω_m: re-anchor exactly */
        if (mmg_sim_phasor_init(&s->ph_p, nmd->dev.pump_freq_hz, s->fs, 0) != 0)
            return MMG_E_RANGE;
        mmg_sim_phasor_anchor(&s->ph_p, s->n);
    }
    if (np->plant == MMG_SIM_PLANT_EQ4) {
        /* the drive state (γ, γ') is continuous */
        mmg_cplx eo = mmg_cmul(s->ph_d.z, mmg_cexpi(omd->dev.drive_phase_rad));
        mmg_cplx en = mmg_cmul(s->ph_d.z, mmg_cexpi(nmd->dev.drive_phase_rad));
        double g = eo.re, gd = -omd->wd * eo.im;
        if (L->tr_on) {
            g += L->W.re;
            gd += mmg_cmul(L->s, L->W).re;
        }
        if (nmd->a_g != omd->a_g || nmd->dev.drive_phase_rad != omd->dev.drive_phase_rad ||
            !L->tr_on)
            start_drive(s, &nl, nmd, g - en.re, gd + nmd->wd * en.im);
    }
    *L = nl;
    particular(s, L, nmd, &xn, &xdn);
    /* α_h and α_h' continue; the stored velocity is scaled by ω0 */
    if (nmd->sa.w0 != omd->sa.w0)
        vh *= omd->sa.w0 / nmd->sa.w0;
    L->xh[0] += xo - xn;
    L->xh[1] = vh + (xdo - xdn) / nmd->sa.w0;
    if (xo != xn || xdo != xdn || nmd->force_gain > 0.0)
        L->h_on = 1;
    set_h_threshold(L);
    return MMG_OK;
}

static void anchor(mmg_sim *s)
{
    mmg_sim_lin *L = &s->lin;
    mmg_sim_phasor_anchor(&s->ph_d, s->n);
    mmg_sim_phasor_anchor(&s->ph_p, s->n);
    if (L->tr_on) {
        double dt = (double)(s->n - L->nc) / s->fs;
        L->W = mmg_cmul(L->Wc, mmg_cscale(mmg_sim_phasor_exact(&L->wph, s->n), exp(-s->md.a_g * dt)));
        if (mmg_cabs(L->W) <= L->tr_thr) {
            L->tr_on = 0;
            L->W = mmg_c(0.0, 0.0);
        }
    }
    if (L->h_on && !(s->md.force_gain > 0.0) &&
        fabs(L->xh[0]) + fabs(L->xh[1]) <= L->h_thr) {
        L->h_on = 0;
        L->xh[0] = L->xh[1] = 0.0;
    }
}

/* Samples up to the next anchor. Per sample: powers of P, the steady
 * polynomial, the transient polynomial (eq. (4), while it lasts), the
 * propagator entries, the noise draws. */
static void run_block(mmg_sim *s, double *out, size_t n)
{
    mmg_sim_lin *L = &s->lin;
    const mmg_sim_poly *ss = &L->ss, *tr = &L->tr;
    const mmg_sim_tab *tab = &L->tab;
    mmg_cplx E = s->ph_d.z, P = s->ph_p.z, W = L->W, Elast = E, Wlast = W;
    const mmg_cplx sE = s->ph_d.step, sP = s->ph_p.step, sW = L->wstep, bfe = L->bfe;
    const int tr_on = L->tr_on, h_on = L->h_on;
    const double sig = s->p.noise_sigma, g = s->md.force_gain, dc = s->p.dc_offset;
    const int noise = g > 0.0;
    double x0 = L->xh[0], x1 = L->xh[1], alpha = s->last_alpha;
    mmg_cplx pw[MMG_SIM_PMAX + 1];
    int kmax = ss->K, k;
    size_t i;

    if (tr_on && tr->K > kmax)
        kmax = tr->K;
    if (h_on && tab->J > kmax)
        kmax = tab->J;
    for (i = 0; i < n; i++) {
        mmg_cplx S;
        double y;
        pw[1] = P;
        for (k = 2; k <= kmax; k++)
            pw[k] = mmg_cmul(pw[k - 1], P);
        S = poly_fast(ss, pw);
        alpha = E.re * S.re - E.im * S.im;
        Wlast = W;
        if (tr_on) {
            mmg_cplx T = poly_fast(tr, pw);
            alpha += W.re * T.re - W.im * T.im;
            W = mmg_cmul(W, sW);
        }
        if (h_on)
            alpha += x0;
        y = alpha + (E.re * bfe.re - E.im * bfe.im) + dc;
        if (sig > 0.0)
            y += sig * mmg_sim_rng_normal(&s->rng_pick);
        out[i] = y;
        if (h_on) {
            double f[MMG_SIM_TAB_E], n0, n1;
            if (noise) {
                double z1, z2;
                mmg_sim_tab_eval(tab, pw, 0, 7, f);
                z1 = mmg_sim_rng_normal(&s->rng_force);
                z2 = mmg_sim_rng_normal(&s->rng_force);
                n0 = f[0] * x0 + f[1] * x1 + g * (f[4] * z1);
                n1 = f[2] * x0 + f[3] * x1 + g * (f[5] * z1 + f[6] * z2);
            } else {
                mmg_sim_tab_eval(tab, pw, 0, 4, f);
                n0 = f[0] * x0 + f[1] * x1;
                n1 = f[2] * x0 + f[3] * x1;
            }
            x0 = n0;
            x1 = n1;
        }
        Elast = E;
        E = mmg_cmul(E, sE);
        P = mmg_cmul(P, sP);
    }
    s->ph_d.z = E;
    s->ph_p.z = P;
    L->W = W;
    L->xh[0] = x0;
    L->xh[1] = x1;
    if (n > 0) {
        mmg_cplx e = mmg_cmul(Elast, mmg_cexpi(s->md.dev.drive_phase_rad));
        s->last_alpha = alpha;
        s->last_drive = e.re + (tr_on ? Wlast.re : 0.0);
    }
    s->n += n;
}

void mmg__sim_lin_run(mmg_sim *s, double *out, size_t n)
{
    size_t i = 0;
    while (i < n) {
        uint64_t off = s->n % MMG_SIM_ANCHOR;
        size_t blk = (size_t)(MMG_SIM_ANCHOR - off);
        if (off == 0)
            anchor(s);
        if (blk > n - i)
            blk = n - i;
        run_block(s, out + i, blk);
        i += blk;
    }
}
