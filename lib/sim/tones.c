#include "sim/tones.h"

#include <math.h>

#define TWO_PI 6.283185307179586476925286766559

/* seeding factors and recurrence coefficient for per-sample angle δ */
static void form_of(double delta, double *fl, double *lam, double *cf, double *sn)
{
    double c2 = sin(0.5 * delta), k2 = cos(0.5 * delta);
    *sn = sin(delta);
    if (fabs(delta) <= 0.5 * 3.14159265358979323846) {
        *fl = 1.0;
        *cf = 2.0 * c2 * c2;
    } else {
        /* sum form: λ' = 4 cos²(δ/2) */
        *fl = -1.0;
        *cf = 2.0 * k2 * k2;
    }
    *lam = 2.0 * *cf;
}

void mmg_sim_bank_init(mmg_sim_bank *b, int n, const mmg_cplx *amp, const int *kd, const int *kp,
                       mmg_u128 inc_d, mmg_u128 inc_p)
{
    int i;
    b->n = n;
    for (i = 0; i < n; i++) {
        mmg_u128 inc = mmg_u128_mul(inc_d, (uint64_t)kd[i]);
        if (kp[i] >= 0)
            inc = mmg_u128_add(inc, mmg_u128_mul(inc_p, (uint64_t)kp[i]));
        else
            inc = mmg_u128_sub(inc, mmg_u128_mul(inc_p, (uint64_t)(-kp[i])));
        form_of(mmg_sim_angle(inc), &b->fl[i], &b->lam[i], &b->cf[i], &b->sn[i]);
        b->amp[i] = amp[i];
        b->kd[i] = kd[i];
        b->kp[i] = kp[i];
        b->x[i] = b->d[i] = 0.0;
    }
}

/* x = Re T and, difference form, d = x_n − x_{n−1} = Re(T(1 − e^{−iδ})),
 * 1 − e^{−iδ} = 2sin²(δ/2) + i sin δ; sum form, d = x_n + x_{n−1} =
 * Re(T(1 + e^{−iδ})), 1 + e^{−iδ} = 2cos²(δ/2) − i sin δ. No cancellation. */
static void seed_one(mmg_cplx T, double fl, double cf, double sn, double *x, double *d)
{
    *x = T.re;
    *d = fl < 0.0 ? T.re * cf + T.im * sn : T.re * cf - T.im * sn;
}

void mmg_sim_bank_seed(mmg_sim_bank *b, mmg_cplx E, const mmg_cplx *pw)
{
    int i;
    for (i = 0; i < b->n; i++) {
        mmg_cplx ph = b->kp[i] >= 0 ? pw[b->kp[i]] : mmg_cconj(pw[-b->kp[i]]);
        mmg_cplx T;
        if (b->kd[i] == 1)
            ph = mmg_cmul(ph, E);
        T = mmg_cmul(b->amp[i], ph);
        seed_one(T, b->fl[i], b->cf[i], b->sn[i], &b->x[i], &b->d[i]);
    }
}

void mmg_sim_ttab_init(mmg_sim_ttab *t, const mmg_sim_tab *tab, mmg_u128 inc_p)
{
    int j, e;
    t->J = tab->J;
    for (j = 1; j <= tab->J; j++) {
        form_of(mmg_sim_angle(mmg_u128_mul(inc_p, (uint64_t)j)), &t->fl[j], &t->lam[j], &t->cf[j],
                &t->sn[j]);
        for (e = 0; e < MMG_SIM_TAB_E; e++)
            t->x[j][e] = t->d[j][e] = 0.0;
    }
}

void mmg_sim_ttab_seed(mmg_sim_ttab *t, const mmg_sim_tab *tab, const mmg_cplx *pw)
{
    int j, e;
    for (j = 1; j <= t->J; j++) {
        for (e = 0; e < MMG_SIM_TAB_E; e++) {
            mmg_cplx T = mmg_cmul(mmg_c(tab->re[j - 1][e], tab->im[j - 1][e]), pw[j]);
            seed_one(T, t->fl[j], t->cf[j], t->sn[j], &t->x[j][e], &t->d[j][e]);
        }
    }
}
