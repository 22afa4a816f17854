/* The per-sample loops of the eq. (7)/(4) engine (lin.c sets it up): every
 * MMG_SIM_TONE_ANCHOR samples the tones are re-seeded from the exact phases
 * and decayed parts are dropped; in between, each sample costs one step of
 * every recurrence (tones.h) plus the homogeneous 2x2 update and the noise
 * draws. */
#include <math.h>
#include <string.h>

#include "sim/sim_internal.h"
#include "sim/v2.h"

static void anchor(mmg_sim *s)
{
    mmg_sim_lin *L = &s->lin;
    if (L->tr_on && mmg_cabs(mmg__sim_lin_drive_w(s, L, s->md.a_g)) <= L->tr_thr) {
        L->tr_on = 0;
        L->W = mmg_c(0.0, 0.0);
        L->ntr = 0;
    }
    if (L->h_on && !(s->md.force_gain > 0.0) &&
        fabs(L->xh[0]) + fabs(L->xh[1]) <= L->h_thr) {
        L->h_on = 0;
        L->xh[0] = L->xh[1] = 0.0;
    }
    mmg__sim_lin_tones_seed(s, L, s->md.a_g);
}

#if defined(__GNUC__)
#define MMG_SIM_FORCE_INLINE static inline __attribute__((always_inline))
#else
#define MMG_SIM_FORCE_INLINE static inline
#endif

#define NVMAX 5 /* vectors of the fast path: up to 9 steady-state tones + the feedthrough */

/* one step of the tones of a vector: t = d − λx, d = σt, x = σx + d; with
 * every σ = +1 (DO, the common case: all angles within ±π/2) the products
 * by σ are left out, which changes no bit (multiplying by 1 is exact) */
#define TONE_STEP(x, d, lam, sg)                                                        \
    do {                                                                                \
        if (DO) {                                                                       \
            d = mmg_v2_sub(d, mmg_v2_mul(lam, x));                                      \
            x = mmg_v2_add(x, d);                                                       \
        } else {                                                                        \
            mmg_v2 t_ = mmg_v2_sub(d, mmg_v2_mul(lam, x));                              \
            d = mmg_v2_mul(sg, t_);                                                     \
            x = mmg_v2_add(mmg_v2_mul(sg, x), d);                                       \
        }                                                                               \
    } while (0)

/* Samples up to the next anchor. Per sample: the steady-state tones, the
 * drive-transient tones (eq. (4), while it lasts), the propagator entries
 * and the noise draws, then every recurrence one step. The fast path keeps
 * the tone states in pairs (v2.h) of fixed number (NV pairs, the last lane
 * the feedthrough if FB; JJ <= 3 harmonics; all known at compile time) so
 * that they stay in registers; unused lanes hold zero tones. The summation order is fixed (a tree over the
 * pairs), so the result is the same with or without vector instructions. */
MMG_SIM_FORCE_INLINE void run_fast(mmg_sim *s, double *restrict out, size_t n, const int JJ,
                                   const int DO, const int NV, const int FB)
{
    mmg_sim_lin *L = &s->lin;
    const mmg_sim_bank *ssb = &L->ssb, *fbb = &L->fbb;
    mmg_sim_ttab *tt = &L->tt;
    const mmg_sim_tab *tab = &L->tab;
    mmg_cplx W = L->W, Wlast = W;
    const mmg_cplx sW = L->wstep;
    const int tr_on = L->tr_on, h_on = L->h_on, ntr = L->ntr, nss = ssb->n;
    const double sig = s->p.noise_sigma, g = s->md.force_gain, dc = s->p.dc_offset;
    const int noise = g > 0.0;
    double x0 = L->xh[0], x1 = L->xh[1], alpha = s->last_alpha;
    double lane[4][2 * NVMAX];
    mmg_v2 vx[NVMAX], vd[NVMAX], vl[NVMAX], vs[NVMAX];
    const int nlane = 2 * NV, nssl = 2 * NV - FB; /* lanes, steady-state lanes */
    mmg_v2 tx[3][4], td[3][4], tl[3], ts[3];
    const mmg_v2 c01 = mmg_v2_set(tab->c0[0], tab->c0[1]), c23 = mmg_v2_set(tab->c0[2], tab->c0[3]);
    const mmg_v2 c45 = mmg_v2_set(tab->c0[4], tab->c0[5]), c6 = mmg_v2_set(tab->c0[6], 0.0);
    size_t i;
    int k;

    /* lanes 0..nssl−1: steady-state tones, then the feedthrough; zero tones elsewhere */
    for (k = 0; k < nlane; k++) {
        const mmg_sim_bank *b = k < nssl ? ssb : fbb;
        int m = k < nssl ? k : 0;
        int use = k < nssl ? k < nss : fbb->n > 0;
        lane[0][k] = use ? b->x[m] : 0.0;
        lane[1][k] = use ? b->d[m] : 0.0;
        lane[2][k] = use ? b->lam[m] : 0.0;
        lane[3][k] = use ? b->fl[m] : 1.0;
    }
    /* The vector arrays are only ever indexed by constants (the macros
     * below unroll every loop over them), so the compiler keeps them in
     * registers. */
#define LOAD_SS(k)                                                                      \
    do {                                                                                \
        vx[k] = mmg_v2_set(lane[0][2 * (k)], lane[0][2 * (k) + 1]);                     \
        vd[k] = mmg_v2_set(lane[1][2 * (k)], lane[1][2 * (k) + 1]);                     \
        vl[k] = mmg_v2_set(lane[2][2 * (k)], lane[2][2 * (k) + 1]);                     \
        vs[k] = mmg_v2_set(lane[3][2 * (k)], lane[3][2 * (k) + 1]);                     \
    } while (0)
#define LOAD_T(j)                                                                       \
    do {                                                                                \
        if (JJ > (j)) {                                                                 \
            const double *x_ = tt->x[(j) + 1], *d_ = tt->d[(j) + 1];                    \
            tl[j] = mmg_v2_set(tt->lam[(j) + 1], tt->lam[(j) + 1]);                     \
            ts[j] = mmg_v2_set(tt->fl[(j) + 1], tt->fl[(j) + 1]);                       \
            tx[j][0] = mmg_v2_set(x_[0], x_[1]);                                        \
            tx[j][1] = mmg_v2_set(x_[2], x_[3]);                                        \
            tx[j][2] = mmg_v2_set(x_[4], x_[5]);                                        \
            tx[j][3] = mmg_v2_set(x_[6], 0.0);                                          \
            td[j][0] = mmg_v2_set(d_[0], d_[1]);                                        \
            td[j][1] = mmg_v2_set(d_[2], d_[3]);                                        \
            td[j][2] = mmg_v2_set(d_[4], d_[5]);                                        \
            td[j][3] = mmg_v2_set(d_[6], 0.0);                                          \
        }                                                                               \
    } while (0)
#define STEP_SS(k) TONE_STEP(vx[k], vd[k], vl[k], vs[k])
#define STEP_T(j, q0, q1)                                                               \
    do {                                                                                \
        if (JJ > (j)) {                                                                 \
            TONE_STEP(tx[j][q0], td[j][q0], tl[j], ts[j]);                              \
            TONE_STEP(tx[j][q1], td[j][q1], tl[j], ts[j]);                              \
        }                                                                               \
    } while (0)
#define ACC_T(f, q)                                                                     \
    do {                                                                                \
        if (JJ > 0)                                                                     \
            f = mmg_v2_add(f, tx[0][q]);                                                \
        if (JJ > 1)                                                                     \
            f = mmg_v2_add(f, tx[1][q]);                                                \
        if (JJ > 2)                                                                     \
            f = mmg_v2_add(f, tx[2][q]);                                                \
    } while (0)
    LOAD_SS(0);
    LOAD_SS(1);
    LOAD_SS(2);
    LOAD_SS(3);
    if (NV == 5)
        LOAD_SS(4);
    else
        vx[4] = vd[4] = vl[4] = vs[4] = mmg_v2_set(0.0, 0.0);
    LOAD_T(0);
    LOAD_T(1);
    LOAD_T(2);
    for (i = 0; i < n; i++) {
        double a, y;
        mmg_v2 sum = mmg_v2_add(mmg_v2_add(vx[0], vx[1]), mmg_v2_add(vx[2], vx[3]));
        a = mmg_v2_lo(sum) + mmg_v2_hi(sum);
        if (NV == 5)
            a += mmg_v2_lo(vx[4]);
        if (tr_on) {
            for (k = 0; k < ntr; k++) {
                a += L->trT[k].re;
                L->trT[k] = mmg_cmul(L->trT[k], L->trR[k]);
            }
            Wlast = W;
            W = mmg_cmul(W, sW);
        }
        if (h_on)
            a += x0;
        alpha = a;
        y = (FB ? a + mmg_v2_hi(vx[NV - 1]) : a) + dc;
        if (sig > 0.0)
            y += sig * mmg_sim_rng_normal(&s->rng_pick);
        out[i] = y;
        if (h_on) {
            /* Φ(θ_n) (and L(θ_n)): mean plus the harmonic tones */
            mmg_v2 f01 = c01, f23 = c23;
            double n0, n1;
            ACC_T(f01, 0);
            ACC_T(f23, 1);
            n0 = mmg_v2_lo(f01) * x0 + mmg_v2_hi(f01) * x1;
            n1 = mmg_v2_lo(f23) * x0 + mmg_v2_hi(f23) * x1;
            if (noise) {
                mmg_v2 f45 = c45, f6 = c6;
                double z1 = mmg_sim_rng_normal(&s->rng_force);
                double z2 = mmg_sim_rng_normal(&s->rng_force);
                ACC_T(f45, 2);
                ACC_T(f6, 3);
                n0 += g * (mmg_v2_lo(f45) * z1);
                n1 += g * (mmg_v2_hi(f45) * z1 + mmg_v2_lo(f6) * z2);
                STEP_T(0, 2, 3);
                STEP_T(1, 2, 3);
                STEP_T(2, 2, 3);
            }
            x0 = n0;
            x1 = n1;
            STEP_T(0, 0, 1);
            STEP_T(1, 0, 1);
            STEP_T(2, 0, 1);
        }
        STEP_SS(0);
        STEP_SS(1);
        STEP_SS(2);
        STEP_SS(3);
        if (NV == 5)
            STEP_SS(4);
    }
#define STORE_SS(k)                                                                     \
    do {                                                                                \
        lane[0][2 * (k)] = mmg_v2_lo(vx[k]);                                            \
        lane[0][2 * (k) + 1] = mmg_v2_hi(vx[k]);                                        \
        lane[1][2 * (k)] = mmg_v2_lo(vd[k]);                                            \
        lane[1][2 * (k) + 1] = mmg_v2_hi(vd[k]);                                        \
    } while (0)
    STORE_SS(0);
    STORE_SS(1);
    STORE_SS(2);
    STORE_SS(3);
    if (NV == 5)
        STORE_SS(4);
    for (k = 0; k < nss; k++) {
        L->ssb.x[k] = lane[0][k];
        L->ssb.d[k] = lane[1][k];
    }
    if (FB && fbb->n > 0) {
        L->fbb.x[0] = lane[0][nlane - 1];
        L->fbb.d[0] = lane[1][nlane - 1];
    }
#define STORE_T(j)                                                                      \
    do {                                                                                \
        if (JJ > (j)) {                                                                 \
            double *x_ = tt->x[(j) + 1], *d_ = tt->d[(j) + 1];                          \
            x_[0] = mmg_v2_lo(tx[j][0]), x_[1] = mmg_v2_hi(tx[j][0]);                   \
            x_[2] = mmg_v2_lo(tx[j][1]), x_[3] = mmg_v2_hi(tx[j][1]);                   \
            x_[4] = mmg_v2_lo(tx[j][2]), x_[5] = mmg_v2_hi(tx[j][2]);                   \
            x_[6] = mmg_v2_lo(tx[j][3]);                                                \
            d_[0] = mmg_v2_lo(td[j][0]), d_[1] = mmg_v2_hi(td[j][0]);                   \
            d_[2] = mmg_v2_lo(td[j][1]), d_[3] = mmg_v2_hi(td[j][1]);                   \
            d_[4] = mmg_v2_lo(td[j][2]), d_[5] = mmg_v2_hi(td[j][2]);                   \
            d_[6] = mmg_v2_lo(td[j][3]);                                                \
        }                                                                               \
    } while (0)
    if (h_on) {
        STORE_T(0);
        STORE_T(1);
        STORE_T(2);
    }
#undef LOAD_SS
#undef LOAD_T
#undef STEP_SS
#undef STEP_T
#undef ACC_T
#undef STORE_SS
#undef STORE_T
    L->W = W;
    L->xh[0] = x0;
    L->xh[1] = x1;
    s->n += n;
    if (n > 0) {
        /* truth of the last sample; the drive from its exact phase */
        mmg_cplx ed = mmg_cmul(mmg_sim_phasor_exact(&s->ph_d, s->n - 1),
                               mmg_cexpi(s->md.dev.drive_phase_rad));
        s->last_alpha = alpha;
        s->last_drive = ed.re + (tr_on ? Wlast.re : 0.0);
    }
}

/* Any number of tones and harmonics: the same arithmetic on the arrays of
 * the banks (slower; needed only for strong pumping at low sample rates). */
static void run_generic(mmg_sim *s, double *restrict out, size_t n)
{
    mmg_sim_lin *L = &s->lin;
    mmg_sim_bank *ssb = &L->ssb, *fbb = &L->fbb;
    mmg_sim_ttab *tt = &L->tt;
    const mmg_sim_tab *tab = &L->tab;
    mmg_cplx W = L->W, Wlast = W;
    const mmg_cplx sW = L->wstep;
    const int tr_on = L->tr_on, h_on = L->h_on, ntr = L->ntr, J = tab->J;
    const double sig = s->p.noise_sigma, g = s->md.force_gain, dc = s->p.dc_offset;
    const int noise = g > 0.0, ne = noise ? 7 : 4;
    double x0 = L->xh[0], x1 = L->xh[1], alpha = s->last_alpha;
    size_t i;
    int k, j, e;

    for (i = 0; i < n; i++) {
        double a = mmg_sim_bank_sum(ssb), y;
        if (tr_on) {
            for (k = 0; k < ntr; k++) {
                a += L->trT[k].re;
                L->trT[k] = mmg_cmul(L->trT[k], L->trR[k]);
            }
            Wlast = W;
            W = mmg_cmul(W, sW);
        }
        if (h_on)
            a += x0;
        alpha = a;
        y = a + mmg_sim_bank_sum(fbb) + dc;
        if (sig > 0.0)
            y += sig * mmg_sim_rng_normal(&s->rng_pick);
        out[i] = y;
        if (h_on) {
            double f[MMG_SIM_TAB_E], n0, n1;
            for (e = 0; e < ne; e++) {
                f[e] = tab->c0[e];
                for (j = 1; j <= J; j++)
                    f[e] += tt->x[j][e];
            }
            n0 = f[0] * x0 + f[1] * x1;
            n1 = f[2] * x0 + f[3] * x1;
            if (noise) {
                double z1 = mmg_sim_rng_normal(&s->rng_force);
                double z2 = mmg_sim_rng_normal(&s->rng_force);
                n0 += g * (f[4] * z1);
                n1 += g * (f[5] * z1 + f[6] * z2);
            }
            x0 = n0;
            x1 = n1;
            for (j = 1; j <= J; j++)
                for (e = 0; e < ne; e++) {
                    double t = tt->d[j][e] - tt->lam[j] * tt->x[j][e];
                    tt->d[j][e] = tt->fl[j] * t;
                    tt->x[j][e] = tt->fl[j] * tt->x[j][e] + tt->d[j][e];
                }
        }
        mmg_sim_bank_step(ssb);
        mmg_sim_bank_step(fbb);
    }
    L->W = W;
    L->xh[0] = x0;
    L->xh[1] = x1;
    s->n += n;
    if (n > 0) {
        mmg_cplx ed = mmg_cmul(mmg_sim_phasor_exact(&s->ph_d, s->n - 1),
                               mmg_cexpi(s->md.dev.drive_phase_rad));
        s->last_alpha = alpha;
        s->last_drive = ed.re + (tr_on ? Wlast.re : 0.0);
    }
}

/* all tones of the fast path in difference form (σ = +1)? */
static int all_difference_form(const mmg_sim_lin *L)
{
    int k;
    for (k = 0; k < L->ssb.n; k++)
        if (L->ssb.fl[k] != 1.0)
            return 0;
    for (k = 0; k < L->fbb.n; k++)
        if (L->fbb.fl[k] != 1.0)
            return 0;
    for (k = 1; k <= L->tt.J; k++)
        if (L->tt.fl[k] != 1.0)
            return 0;
    return 1;
}

static void run_block(mmg_sim *s, double *out, size_t n)
{
    const mmg_sim_lin *L = &s->lin;
    if (L->ssb.n <= 2 * NVMAX - 1 && L->tab.J <= 3) {
        int d = all_difference_form(L);
        /* the default profile: 8 steady-state tones, no feedthrough, J = 2,
         * all in difference form */
        if (d && L->tab.J == 2 && L->ssb.n <= 8 && L->fbb.n == 0) {
            run_fast(s, out, n, 2, 1, 4, 0);
            return;
        }
        switch (L->tab.J * 2 + d) {
        case 0: run_fast(s, out, n, 0, 0, 5, 1); return;
        case 1: run_fast(s, out, n, 0, 1, 5, 1); return;
        case 2: run_fast(s, out, n, 1, 0, 5, 1); return;
        case 3: run_fast(s, out, n, 1, 1, 5, 1); return;
        case 4: run_fast(s, out, n, 2, 0, 5, 1); return;
        case 5: run_fast(s, out, n, 2, 1, 5, 1); return;
        case 6: run_fast(s, out, n, 3, 0, 5, 1); return;
        default: run_fast(s, out, n, 3, 1, 5, 1); return;
        }
    }
    run_generic(s, out, n);
}

void mmg__sim_lin_run(mmg_sim *s, double *out, size_t n)
{
    size_t i = 0;
    while (i < n) {
        uint64_t off = s->n % MMG_SIM_TONE_ANCHOR;
        size_t blk = (size_t)(MMG_SIM_TONE_ANCHOR - off);
        if (off == 0)
            anchor(s);
        if (blk > n - i)
            blk = n - i;
        run_block(s, out + i, blk);
        i += blk;
    }
}
