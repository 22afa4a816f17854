/* Engine of the full linearized 3-DOF model, eq. (3) (docs/simulator.md
 * derives it from Euler's equations).
 *
 * Coordinates: a = G_p·α and b = G_p·β in output units (G_p the pickoff
 * gain implied by scale_factor), g = γ/γ0. With the body rates p, q, r
 * (Earth + base, ramping at ṗ, q̇, ṙ), inertias A, B, C, κ = scale·|D(Ω)|,
 * κ_g = G_p·γ0 = κA/((A + C − B)Ω):
 *
 *  ä = −2a_α ȧ − ω_α²(1 + m sin θ)a − (C−B)/A (r² − q²) a
 *      + (A+B−C)/A r ḃ + (ṙ − (C−B)/A pq) b
 *      − (κ/Ω)(q + b_m) ġ + (F_q − κ_g (q̇ − (C−B)/A pr)) g − G_p (ṗ + (C−B)/A qr)
 *  b̈ = −2a_β ḃ − ω_β²(1 + m_β sin θ)b − (A−C)/B (p² − r²) b
 *      − (A+B−C)/B r ȧ − (ṙ − (A−C)/B pq) a
 *      + κ_g (B+C−A)/B p ġ + κ_g (ṗ − (A−C)/B rq) g − G_p (q̇ + (A−C)/B rp)
 *  g̈ = −2a_γ ġ − Ω² g − (B−A)/C (q² − p²) g − 2a_γΩ sin(Ωt + φ_d)
 *      + (A+C−B)/C q ȧ/κ_g − (C+B−A)/C p ḃ/κ_g
 *      + (q̇ − (B−A)/C pr) a/κ_g − (ṗ − (B−A)/C qr) b/κ_g − (ṙ + (B−A)/C pq)/γ0
 *
 * integrated sample by sample by a Taylor-series method: every coefficient
 * is a polynomial (rates ramp linearly) or a sinusoid (pump, drive) whose
 * Taylor coefficients are exact, so the only error is the truncation of the
 * series, made below 1e-19 relative per sub-step. The force noise of the α
 * and β axes is added per sample from the exact noise factors of the
 * uncoupled pumped axes (proptab.h); within one sample the base-rate
 * couplings change that covariance by O(|Φ̇|·h) relative, which is neglected. */
#include <math.h>
#include <string.h>

#include "sim/sim_internal.h"

/* coefficient polynomials: product of linear polynomials (v, slope) */
static void mul1(const double x[2], const double y[2], double out[3])
{
    out[0] = x[0] * y[0];
    out[1] = x[0] * y[1] + x[1] * y[0];
    out[2] = x[1] * y[1];
}

static void lin_comb(double out[3], double c0, double ka, const double pa[3], double kb,
                     const double pb[3])
{
    int l;
    for (l = 0; l < 3; l++)
        out[l] = ka * pa[l] + kb * pb[l];
    out[0] += c0;
}

/* Coefficients of the equations at sample n, as polynomials in u = t − t_n. */
static void coeffs(mmg_sim *s, uint64_t n)
{
    mmg_sim_eq3 *e = &s->e3;
    const mmg_sim_model *md = &s->md;
    double A = e->iA, B = e->iB, C = e->iC, W = md->wd, kg = e->kg, G = e->G;
    double w[3], P[2], Q[2], R[2], Qb[2];
    double pp[3], qq[3], rr[3], pq[3], pr[3], qr[3];
    double cba = (C - B) / A, acb = (A - C) / B, bac = (B - A) / C;
    double pd, qd, rd, zero3[3] = {0.0, 0.0, 0.0};

    mmg__sim_body_rate(s, n, w);
    pd = e->rdot[0];
    qd = e->rdot[1];
    rd = e->rdot[2];
    P[0] = w[0], P[1] = pd;
    Q[0] = w[1], Q[1] = qd;
    R[0] = w[2], R[1] = rd;
    Qb[0] = w[1] + s->p.bias_rad_s, Qb[1] = qd;
    mul1(P, P, pp);
    mul1(Q, Q, qq);
    mul1(R, R, rr);
    mul1(P, Q, pq);
    mul1(P, R, pr);
    mul1(Q, R, qr);
    memset(e->cv, 0, sizeof(e->cv));
    memset(e->cx, 0, sizeof(e->cx));
    memset(e->f, 0, sizeof(e->f));
    /* a-equation */
    e->cv[0][0][0] = -2.0 * md->sa.a;
    lin_comb(e->cx[0][0], -md->sa.w0 * md->sa.w0, -cba, rr, cba, qq);
    e->cv[0][1][0] = (A + B - C) / A * R[0];
    e->cv[0][1][1] = (A + B - C) / A * R[1];
    lin_comb(e->cx[0][1], rd, -cba, pq, 0.0, zero3);
    e->cv[0][2][0] = -(md->kappa / W) * Qb[0];
    e->cv[0][2][1] = -(md->kappa / W) * Qb[1];
    lin_comb(e->cx[0][2], md->Fq - kg * qd, kg * cba, pr, 0.0, zero3);
    lin_comb(e->f[0], -G * pd, -G * cba, qr, 0.0, zero3);
    /* b-equation */
    e->cv[1][0][0] = -(A + B - C) / B * R[0];
    e->cv[1][0][1] = -(A + B - C) / B * R[1];
    lin_comb(e->cx[1][0], -rd, acb, pq, 0.0, zero3);
    e->cv[1][1][0] = -2.0 * md->sb.a;
    lin_comb(e->cx[1][1], -md->sb.w0 * md->sb.w0, -acb, pp, acb, rr);
    e->cv[1][2][0] = kg * (B + C - A) / B * P[0];
    e->cv[1][2][1] = kg * (B + C - A) / B * P[1];
    lin_comb(e->cx[1][2], kg * pd, -kg * acb, qr, 0.0, zero3);
    lin_comb(e->f[1], -G * qd, -G * acb, pr, 0.0, zero3);
    /* g-equation (drive) */
    e->cv[2][0][0] = (A + C - B) / C * Q[0] / kg;
    e->cv[2][0][1] = (A + C - B) / C * Q[1] / kg;
    lin_comb(e->cx[2][0], qd / kg, -bac / kg, pr, 0.0, zero3);
    e->cv[2][1][0] = -(C + B - A) / C * P[0] / kg;
    e->cv[2][1][1] = -(C + B - A) / C * P[1] / kg;
    lin_comb(e->cx[2][1], -pd / kg, bac / kg, qr, 0.0, zero3);
    e->cv[2][2][0] = -2.0 * md->a_g;
    lin_comb(e->cx[2][2], -W * W, -bac, qq, bac, pp);
    lin_comb(e->f[2], -rd / e->gam0, -bac / e->gam0, pq, 0.0, zero3);
}

/* Sub-steps and order: ω_max·h_s <= 0.5 and (ω_max h_s)^(p+1)/(p+1)! <= 1e-19. */
static void choose_steps(mmg_sim *s)
{
    mmg_sim_eq3 *e = &s->e3;
    const mmg_sim_model *md = &s->md;
    double wmax = md->sa.w0 * sqrt(1.0 + fabs(md->sa.m));
    double x, term;
    double w[3];
    int k;
    if (md->sb.w0 * sqrt(1.0 + fabs(md->sb.m)) > wmax)
        wmax = md->sb.w0 * sqrt(1.0 + fabs(md->sb.m));
    if (md->wd > wmax)
        wmax = md->wd;
    if (md->sa.wm > wmax)
        wmax = md->sa.wm;
    mmg__sim_body_rate(s, s->n, w);
    wmax += 2.0 * (md->sa.a + md->sb.a + md->a_g) + fabs(w[0]) + fabs(w[1]) + fabs(w[2]);
    e->ns = (int)ceil(wmax * s->h / 0.5);
    if (e->ns < 1)
        e->ns = 1;
    e->hs = s->h / (double)e->ns;
    x = wmax * e->hs;
    term = 1.0;
    for (k = 1; k < MMG_SIM_E3_ORDER; k++) {
        term *= x / (double)k;
        if (term * x / (double)(k + 1) <= 1e-19)
            break;
    }
    e->order = k;
    term = 1.0;
    for (k = 0; k <= MMG_SIM_E3_ORDER; k++) {
        e->wpow[0][k] = term;
        term *= md->wd * e->hs / (double)(k + 1);
    }
    term = 1.0;
    for (k = 0; k <= MMG_SIM_E3_ORDER; k++) {
        e->wpow[1][k] = term;
        term *= md->sa.wm * e->hs / (double)(k + 1);
    }
    e->sub_d = mmg_cexpi(md->wd * e->hs);
    e->sub_p = mmg_cexpi(md->sa.wm * e->hs);
}

static int build(mmg_sim *s)
{
    mmg_sim_eq3 *e = &s->e3;
    const mmg_sim_model *md = &s->md;
    mmg_sim_axis ax;
    double A, B, C;
    int i;

    A = e->iA = s->p.inertia[0];
    B = e->iB = s->p.inertia[1];
    C = e->iC = s->p.inertia[2];
    e->gam0 = s->p.drive_amplitude_rad;
    /* K_α = (A + C − B)γ0Ω/A; G_p = κ/K_α; κ_g = G_p γ0 */
    e->kg = md->kappa * A / ((A + C - B) * md->wd);
    e->G = e->kg / e->gam0;
    for (i = 0; i < 3; i++)
        e->rdot[i] = s->p.base_rate_dot[i];
    e->ramp = e->rdot[0] != 0.0 || e->rdot[1] != 0.0 || e->rdot[2] != 0.0;
    e->epd = mmg_cexpi(md->dev.drive_phase_rad);
    e->emp = mmg_cexpi(-md->sa.phi_p);
    choose_steps(s);
    ax.w0 = md->sa.w0;
    ax.a = md->sa.a;
    ax.m = md->sa.m;
    ax.wm = md->sa.wm;
    ax.phi_p = md->sa.phi_p;
    ax.h = s->h;
    if (mmg_sim_tab_build(&ax, &e->tab_a) != 0)
        return MMG_E_NUMERIC;
    ax.w0 = md->sb.w0;
    ax.a = md->sb.a;
    ax.m = md->sb.m;
    if (mmg_sim_tab_build(&ax, &e->tab_b) != 0)
        return MMG_E_NUMERIC;
    coeffs(s, s->n);
    return MMG_OK;
}

/* Decoupled periodic steady state of one pumped axis forced by the drive
 * through velocity (cv) and displacement (cx) couplings. */
static int axis_steady(const mmg_sim *s, const mmg_sense *sp, double cv, double cx, double *x,
                       double *xd)
{
    mmg_hill hl;
    mmg_sim_poly pl;
    const mmg_sim_model *md = &s->md;
    /* cv·ġ + cx·g with g = cos(Ωt+φd): F_r = −Ω·cv, F_q = cx */
    mmg_cplx F = mmg_cmul(mmg_c(cx, md->wd * cv), mmg_cexpi(md->dev.drive_phase_rad));
    if (mmg_hill_solve(sp, &hl) != 0)
        return MMG_E_NUMERIC;
    mmg__sim_poly_set(&pl, hl.A, hl.K, F);
    mmg__sim_poly_state(&pl, s->ph_d.z, mmg_c(0.0, md->wd), s->ph_p.z, sp->wm, x, xd);
    return MMG_OK;
}

int mmg__sim_eq3_setup(mmg_sim *s, int from_rest)
{
    mmg_sim_eq3 *e = &s->e3;
    int rc, i;
    memset(e, 0, sizeof(*e));
    for (i = 0; i < 3; i++)
        e->base0[i] = s->p.base_rate[i];
    e->n_set = s->n;
    rc = build(s);
    if (rc != MMG_OK)
        return rc;
    if (!from_rest) {
        mmg_cplx g = mmg_cmul(s->ph_d.z, e->epd);
        e->y[4] = g.re;
        e->y[5] = -s->md.wd * g.im;
        rc = axis_steady(s, &s->md.sa, e->cv[0][2][0], e->cx[0][2][0], &e->y[0], &e->y[1]);
        if (rc == MMG_OK)
            rc = axis_steady(s, &s->md.sb, e->cv[1][2][0], e->cx[1][2][0], &e->y[2], &e->y[3]);
        if (rc != MMG_OK)
            return rc;
    }
    s->last_alpha = e->y[0];
    s->last_drive = e->y[4];
    s->last_beta = e->y[2];
    return MMG_OK;
}

int mmg__sim_eq3_change(mmg_sim *s, const mmg_sim_model *nmd, const mmg_sim_params *np,
                        int restart_ramp)
{
    mmg_sim_eq3 *e = &s->e3;
    int i;
    if (restart_ramp) {
        /* mmg_sim_update: the base rate restarts its ramp here */
        for (i = 0; i < 3; i++)
            e->base0[i] = np->base_rate[i];
        e->n_set = s->n;
    }
    if (nmd->sa.wm != s->md.sa.wm) {
        if (mmg_sim_phasor_init(&s->ph_p, nmd->dev.pump_freq_hz, s->fs, 0) != 0)
            return MMG_E_RANGE;
        mmg_sim_phasor_anchor(&s->ph_p, s->n);
    }
    s->md = *nmd;
    s->p = *np;
    return build(s);
}

/* One Taylor sub-step of length h_s from u0 (offset in the sample). */
static void substep(mmg_sim_eq3 *e, const mmg_sim_model *md, double u0, mmg_cplx D, mmg_cplx Th)
{
    enum { P = MMG_SIM_E3_ORDER + 1 };
    double Z[3][P], V[3][P], sig[P], drv[P];
    double cvs[3][3][3], cxs[3][3][3], fs[3][3];
    double hs = e->hs, ga = md->sa.w0 * md->sa.w0 * md->sa.m, gb = md->sb.w0 * md->sb.w0 * md->sb.m;
    double dA = -2.0 * md->a_g * md->wd;
    int deg = e->ramp ? 2 : 0, K = e->order, i, j, k, l;

    /* re-expand the coefficient polynomials about u0 and scale by h_s^l */
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            const double *v = e->cv[i][j], *x = e->cx[i][j];
            cvs[i][j][0] = v[0] + u0 * (v[1] + u0 * v[2]);
            cvs[i][j][1] = (v[1] + 2.0 * u0 * v[2]) * hs;
            cvs[i][j][2] = v[2] * hs * hs;
            cxs[i][j][0] = x[0] + u0 * (x[1] + u0 * x[2]);
            cxs[i][j][1] = (x[1] + 2.0 * u0 * x[2]) * hs;
            cxs[i][j][2] = x[2] * hs * hs;
        }
        fs[i][0] = e->f[i][0] + u0 * (e->f[i][1] + u0 * e->f[i][2]);
        fs[i][1] = (e->f[i][1] + 2.0 * u0 * e->f[i][2]) * hs;
        fs[i][2] = e->f[i][2] * hs * hs;
    }
    /* sin θ and the drive torque −2a_γΩ sin(Ωt + φd), Taylor coefficients times h_s^k */
    for (k = 0; k <= K; k++) {
        double ps, ds;
        switch (k & 3) {
        case 0: ps = Th.im, ds = D.im; break;
        case 1: ps = Th.re, ds = D.re; break;
        case 2: ps = -Th.im, ds = -D.im; break;
        default: ps = -Th.re, ds = -D.re; break;
        }
        sig[k] = e->wpow[1][k] * ps;
        drv[k] = dA * e->wpow[0][k] * ds;
    }
    for (i = 0; i < 3; i++) {
        Z[i][0] = e->y[2 * i];
        V[i][0] = e->y[2 * i + 1];
    }
    for (k = 0; k < K; k++) {
        double c = hs / (double)(k + 1);
        int lmax = deg < k ? deg : k;
        for (i = 0; i < 3; i++) {
            double acc = k <= deg ? fs[i][k] : 0.0;
            for (l = 0; l <= lmax; l++)
                for (j = 0; j < 3; j++)
                    acc += cvs[i][j][l] * V[j][k - l] + cxs[i][j][l] * Z[j][k - l];
            if (i < 2) {
                double cs = 0.0, gm = i == 0 ? ga : gb;
                for (l = 0; l <= k; l++)
                    cs += sig[l] * Z[i][k - l];
                acc -= gm * cs;
            } else {
                acc += drv[k];
            }
            V[i][k + 1] = c * acc;
            Z[i][k + 1] = c * V[i][k];
        }
    }
    for (i = 0; i < 3; i++) {
        double zs = 0.0, vs = 0.0;
        for (k = K; k >= 0; k--) {
            zs += Z[i][k];
            vs += V[i][k];
        }
        e->y[2 * i] = zs;
        e->y[2 * i + 1] = vs;
    }
}

void mmg__sim_eq3_run(mmg_sim *s, double *out, size_t n)
{
    mmg_sim_eq3 *e = &s->e3;
    const mmg_sim_model *md = &s->md;
    const double sig = s->p.noise_sigma, g = md->force_gain, dc = s->p.dc_offset;
    const mmg_cplx bfe = mmg_cmul(mmg_c(s->p.feedthrough_re, s->p.feedthrough_im), e->epd);
    mmg_cplx pw[MMG_SIM_TAB_J + 1];
    size_t i;
    int k, sub;

    for (i = 0; i < n; i++) {
        mmg_cplx E, P, D, Th;
        double y;
        if (s->n % MMG_SIM_ANCHOR == 0) {
            mmg_sim_phasor_anchor(&s->ph_d, s->n);
            mmg_sim_phasor_anchor(&s->ph_p, s->n);
        }
        E = s->ph_d.z;
        P = s->ph_p.z;
        s->last_alpha = e->y[0];
        s->last_beta = e->y[2];
        s->last_drive = e->y[4];
        y = e->y[0] + (E.re * bfe.re - E.im * bfe.im) + dc;
        if (sig > 0.0)
            y += sig * mmg_sim_rng_normal(&s->rng_pick);
        out[i] = y;
        if (e->ramp)
            coeffs(s, s->n);
        D = mmg_cmul(E, e->epd);
        Th = mmg_cmul(P, e->emp);
        for (sub = 0; sub < e->ns; sub++) {
            substep(e, md, (double)sub * e->hs, D, Th);
            D = mmg_cmul(D, e->sub_d);
            Th = mmg_cmul(Th, e->sub_p);
        }
        if (g > 0.0) {
            double fa[3], fb[3], z1, z2, z3, z4;
            int J = e->tab_a.J > e->tab_b.J ? e->tab_a.J : e->tab_b.J;
            pw[1] = P;
            for (k = 2; k <= J; k++)
                pw[k] = mmg_cmul(pw[k - 1], P);
            mmg_sim_tab_eval(&e->tab_a, pw, 4, 3, fa);
            mmg_sim_tab_eval(&e->tab_b, pw, 4, 3, fb);
            z1 = mmg_sim_rng_normal(&s->rng_force);
            z2 = mmg_sim_rng_normal(&s->rng_force);
            z3 = mmg_sim_rng_normal(&s->rng_force_b);
            z4 = mmg_sim_rng_normal(&s->rng_force_b);
            e->y[0] += g * fa[0] * z1;
            e->y[1] += g * (fa[1] * z1 + fa[2] * z2) * md->sa.w0;
            e->y[2] += g * fb[0] * z3;
            e->y[3] += g * (fb[1] * z3 + fb[2] * z4) * md->sb.w0;
        }
        mmg_sim_phasor_next(&s->ph_d);
        mmg_sim_phasor_next(&s->ph_p);
        s->n++;
    }
}
