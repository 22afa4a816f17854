#include "model/floquet.h"

#include <math.h>

static void rhs(const mmg_sense *p, double t, const double y[4], double dy[4])
{
    double k = p->w0 * p->w0 * (1.0 + p->m * sin(p->wm * t - p->phi_p));
    dy[0] = y[1];
    dy[1] = -2.0 * p->a * y[1] - k * y[0];
    dy[2] = y[3];
    dy[3] = -2.0 * p->a * y[3] - k * y[2];
}

int mmg_floquet_compute_n(const mmg_sense *p, int steps, mmg_floquet *out)
{
    double T, h, y[4] = {1.0, 0.0, 0.0, 1.0};
    double k1[4], k2[4], k3[4], k4[4], tmp[4];
    double tr, det, disc, ref;
    int i, s;

    if (!(p->wm > 0.0) || !(p->w0 > 0.0) || !(p->a >= 0.0) || steps < 4)
        return -1;
    T = 2.0 * 3.14159265358979323846 / p->wm;
    h = T / (double)steps;
    for (s = 0; s < steps; s++) {
        double t = (double)s * h;
        rhs(p, t, y, k1);
        for (i = 0; i < 4; i++)
            tmp[i] = y[i] + 0.5 * h * k1[i];
        rhs(p, t + 0.5 * h, tmp, k2);
        for (i = 0; i < 4; i++)
            tmp[i] = y[i] + 0.5 * h * k2[i];
        rhs(p, t + 0.5 * h, tmp, k3);
        for (i = 0; i < 4; i++)
            tmp[i] = y[i] + h * k3[i];
        rhs(p, t + h, tmp, k4);
        for (i = 0; i < 4; i++)
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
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
