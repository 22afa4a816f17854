#include "model/floquet.h"

#include <math.h>

static void rhs(const mmg_sense *p, double sn, const double y[4], double dy[4])
{
    double k = p->w0 * p->w0 * (1.0 + p->m * sn);
    dy[0] = y[1];
    dy[1] = -2.0 * p->a * y[1] - k * y[0];
    dy[2] = y[3];
    dy[3] = -2.0 * p->a * y[3] - k * y[2];
}

#define REANCHOR 64 /* half-steps between exact sin/cos of the pump phase */

int mmg_floquet_compute_n(const mmg_sense *p, int steps, mmg_floquet *out)
{
    double T, h, y[4] = {1.0, 0.0, 0.0, 1.0};
    double k1[4], k2[4], k3[4], k4[4], tmp[4];
    double tr, det, disc, ref, sn0, sn1, sn2;
    mmg_cplx ph, rot;
    int i, s, half = 0;

    if (!(p->wm > 0.0) || !(p->w0 > 0.0) || !(p->a >= 0.0) || steps < 4)
        return -1;
    T = 2.0 * 3.14159265358979323846 / p->wm;
    h = T / (double)steps;
    /* sin(ω_m t − φp) at the RK4 stage times (every half step): a rotating
     * phasor instead of 4 sin() calls per step, re-anchored exactly every
     * REANCHOR half steps so its error stays at a few ulp */
    rot = mmg_cexpi(0.5 * p->wm * h);
    ph = mmg_cexpi(-p->phi_p);
    sn0 = ph.im;
    for (s = 0; s < steps; s++) {
        mmg_cplx next;
        half++;
        next = half % REANCHOR ? mmg_cmul(ph, rot) : mmg_cexpi(0.5 * p->wm * h * (double)half - p->phi_p);
        sn1 = next.im;
        half++;
        ph = half % REANCHOR ? mmg_cmul(next, rot) : mmg_cexpi(0.5 * p->wm * h * (double)half - p->phi_p);
        sn2 = ph.im;
        rhs(p, sn0, y, k1);
        for (i = 0; i < 4; i++)
            tmp[i] = y[i] + 0.5 * h * k1[i];
        rhs(p, sn1, tmp, k2);
        for (i = 0; i < 4; i++)
            tmp[i] = y[i] + 0.5 * h * k2[i];
        rhs(p, sn1, tmp, k3);
        for (i = 0; i < 4; i++)
            tmp[i] = y[i] + h * k3[i];
        rhs(p, sn2, tmp, k4);
        for (i = 0; i < 4; i++)
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        sn0 = sn2;
    }
    out->M[0][0] = y[0];
    out->M[1][0] = y[1];
    out->M[0][1] = y[2];
    out->M[1][1] = y[3];
    out->steps = steps;
    tr = y[0] + y[3];
    det = y[0] * y[3] - y[2] * y[1];
    ref = exp(-2.0 * p->a * T); /* Liouville: det M = exp(−∫ 2a dt) */
    out->det_error = fabs(det - ref) / ref;
    disc = 0.25 * tr * tr - det;
    if (disc >= 0.0) {
        double r = sqrt(disc);
        /* the larger-magnitude root first, the other from det (no cancellation) */
        double m1 = 0.5 * tr + (tr >= 0.0 ? r : -r);
        double m2 = m1 != 0.0 ? det / m1 : 0.0;
        out->mu[0] = mmg_c(m1, 0.0);
        out->mu[1] = mmg_c(m2, 0.0);
    } else {
        double r = sqrt(-disc);
        out->mu[0] = mmg_c(0.5 * tr, r);
        out->mu[1] = mmg_c(0.5 * tr, -r);
    }
    out->mu_max = mmg_cabs(out->mu[0]);
    if (mmg_cabs(out->mu[1]) > out->mu_max)
        out->mu_max = mmg_cabs(out->mu[1]);
    return 0;
}

int mmg_floquet_compute(const mmg_sense *p, mmg_floquet *out)
{
    double T, n;
    if (!(p->wm > 0.0) || !(p->w0 > 0.0))
        return -1;
    T = 2.0 * 3.14159265358979323846 / p->wm;
    n = ceil(p->w0 * T / 0.004);
    if (n < 64.0)
        n = 64.0;
    if (n > 1e6)
        return -1;
    return mmg_floquet_compute_n(p, (int)n, out);
}

double mmg_threshold_first_order(const mmg_sense *p)
{
    double det = 0.5 * p->wm - p->w0;
    return 4.0 / p->w0 * sqrt(p->a * p->a + det * det);
}
