/* Overlapping Allan deviation (see allan.h). */
#include "allan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

long mmg_allan_overlapping(const double *y, size_t n, double tau0, int per_decade, mmg_allan_point *out,
                           size_t cap)
{
    double *x, mean = 0.0, c = 0.0, s = 0.0;
    size_t k, np = 0;
    unsigned long long last_m = 0;
    int step;
    if (!y || n < 3 || !(tau0 > 0.0) || per_decade < 1 || !out)
        return -1;
    x = malloc((n + 1) * sizeof(double));
    if (!x)
        return -1;
    for (k = 0; k < n; k++)
        mean += y[k];
    mean /= (double)n;
    /* phase x_k in units of y·samples (tau0 applied at the end); Kahan
     * summation: at 10^8 samples plain summation would lose ~4 digits */
    x[0] = 0.0;
    for (k = 0; k < n; k++) {
        double t, v = (y[k] - mean) - c;
        t = s + v;
        c = (t - s) - v;
        s = t;
        x[k + 1] = s;
    }
    for (step = 0; np < cap; step++) {
        unsigned long long m = (unsigned long long)llround(pow(10.0, (double)step / per_decade));
        size_t j, terms;
        double acc = 0.0, tau;
        if (m <= last_m)
            continue;
        if (2 * m > n)
            break;
        last_m = m;
        terms = n - 2 * (size_t)m + 1;
        for (j = 0; j < terms; j++) {
            double d = x[j + 2 * m] - 2.0 * x[j + m] + x[j];
            acc += d * d;
        }
        tau = (double)m * tau0;
        out[np].tau_s = tau;
        out[np].m = m;
        out[np].terms = terms;
        /* x is in y·samples: divide by m² samples² instead of tau² */
        out[np].adev = sqrt(acc / (2.0 * (double)m * (double)m * (double)terms));
        {
            double kind = floor((double)n / (double)m) - 1.0;
            out[np].rel_err = kind >= 1.0 ? 1.0 / sqrt(2.0 * kind) : 1.0;
        }
        out[np].slope = (double)NAN;
        np++;
    }
    free(x);
    for (k = 0; k < np; k++) {
        size_t a = k > 0 ? k - 1 : k, b = k + 1 < np ? k + 1 : k;
        if (a != b && out[a].adev > 0.0 && out[b].adev > 0.0)
            out[k].slope = log(out[b].adev / out[a].adev) / log(out[b].tau_s / out[a].tau_s);
    }
    return (long)np;
}

double mmg_allan_slope(const mmg_allan_point *p, size_t np, double tau_lo, double tau_hi)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    size_t k, n = 0;
    for (k = 0; k < np; k++) {
        double lx, ly;
        if (p[k].tau_s < tau_lo || p[k].tau_s > tau_hi || !(p[k].adev > 0.0))
            continue;
        lx = log(p[k].tau_s);
        ly = log(p[k].adev);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        n++;
    }
    if (n < 2)
        return (double)NAN;
    return ((double)n * sxy - sx * sy) / ((double)n * sxx - sx * sx);
}

/* Solve the weighted least squares for the columns in `mask` (bit j: basis j);
 * returns the weighted residual sum, +inf if a coefficient is negative or
 * the system is singular; var receives the diagonal of the covariance. */
static double wls(const double f[][3], const double *a, const double *w, size_t n, unsigned mask, double x[3],
                  double var[3])
{
    double m[3][7] = {{0}};
    int idx[3], k = 0, i, j, r;
    size_t q;
    double res = 0.0;
    for (j = 0; j < 3; j++)
        if (mask & (1u << j))
            idx[k++] = j;
    for (q = 0; q < n; q++) {
        double ww = 1.0 / (w[q] * w[q]);
        for (i = 0; i < k; i++) {
            for (j = 0; j < k; j++)
                m[i][j] += ww * f[q][idx[i]] * f[q][idx[j]];
            m[i][k] += ww * f[q][idx[i]] * a[q];
        }
    }
    for (i = 0; i < k; i++)
        m[i][k + 1 + i] = 1.0; /* [M | b | I] -> [I | x | M^-1] */
    /* Gauss-Jordan with partial pivoting on a k×k system (k <= 3) */
    for (i = 0; i < k; i++) {
        int piv = i;
        for (r = i + 1; r < k; r++)
            if (fabs(m[r][i]) > fabs(m[piv][i]))
                piv = r;
        if (!(fabs(m[piv][i]) > 0.0))
            return (double)INFINITY;
        if (piv != i)
            for (j = 0; j < 7; j++) {
                double t = m[i][j];
                m[i][j] = m[piv][j];
                m[piv][j] = t;
            }
        for (r = 0; r < k; r++)
            if (r != i) {
                double c = m[r][i] / m[i][i];
                for (j = i; j < 7; j++)
                    m[r][j] -= c * m[i][j];
            }
    }
    x[0] = x[1] = x[2] = 0.0;
    var[0] = var[1] = var[2] = 0.0;
    for (i = 0; i < k; i++) {
        x[idx[i]] = m[i][k] / m[i][i];
        var[idx[i]] = m[i][k + 1 + i] / m[i][i];
        if (!(x[idx[i]] >= 0.0))
            return (double)INFINITY;
    }
    for (q = 0; q < n; q++) {
        double e = (a[q] - x[0] * f[q][0] - x[1] * f[q][1] - x[2] * f[q][2]) / w[q];
        res += e * e;
    }
    return res;
}

void mmg_allan_terms_fit(const mmg_allan_point *p, size_t np, size_t n, double tau_lo, mmg_allan_terms *t)
{
    enum { MAXF = 1024 };
    double f[MAXF][3], a[MAXF], w[MAXF], rel[MAXF], x[3] = {0, 0, 0};
    const double flick = 2.0 * log(2.0) / 3.14159265358979323846;
    size_t k, use = 0, nf = 0;
    int it;
    double minv = (double)INFINITY;
    t->arw = t->flicker = t->rrw = t->bias_instability = t->tau_min_s = 0.0;
    t->points = t->bi_at_end = 0;
    /* only points with at least 4 independent averages: the tail of the
     * curve is too noisy to read a minimum or a trend from */
    for (k = 0; k < np; k++)
        if ((double)p[k].m * 4.0 <= (double)n)
            use = k + 1;
    for (k = 0; k < use && nf < MAXF; k++) {
        if (!(p[k].adev > 0.0) || p[k].tau_s < tau_lo)
            continue;
        f[nf][0] = 1.0 / p[k].tau_s;
        f[nf][1] = 1.0;
        f[nf][2] = p[k].tau_s / 3.0;
        a[nf] = p[k].adev * p[k].adev;
        rel[nf] = 2.0 * p[k].rel_err; /* relative scatter of the variance */
        w[nf] = a[nf] * rel[nf];
        nf++;
        if (p[k].adev < minv) {
            minv = p[k].adev;
            t->tau_min_s = p[k].tau_s;
            t->bi_at_end = k + 1 == use;
        }
    }
    t->points = (int)nf;
    if (isfinite(minv))
        t->bias_instability = minv / sqrt(flick);
    if (nf < 3) /* three terms need three points at least; the caller says so */
        return;
    /* weights from the data first, then from the fitted model: the data's
     * own scatter would favour the points that happen to fall low */
    for (it = 0; it < 4; it++) {
        double best = (double)INFINITY, xb[3] = {0, 0, 0}, vb[3] = {0, 0, 0};
        unsigned mask, bmask = 0;
        /* non-negative least squares by enumerating the subsets of terms */
        for (mask = 1; mask < 8; mask++) {
            double xt[3], vt[3], r = wls((const double(*)[3])f, a, w, nf, mask, xt, vt);
            if (r < best) {
                best = r;
                bmask = mask;
                memcpy(xb, xt, sizeof(xb));
                memcpy(vb, vt, sizeof(vb));
            }
        }
        if (!isfinite(best))
            break;
        /* then drop terms below two standard errors, the weakest first: on
         * a short record a spurious flicker floor would otherwise take a
         * share of the white noise */
        for (;;) {
            int j, weak = -1;
            double wz = 2.0;
            if (bmask == 1u || bmask == 2u || bmask == 4u)
                break;
            for (j = 0; j < 3; j++)
                if ((bmask & (1u << j)) && vb[j] > 0.0 && xb[j] / sqrt(vb[j]) < wz) {
                    wz = xb[j] / sqrt(vb[j]);
                    weak = j;
                }
            if (weak < 0)
                break;
            bmask &= ~(1u << weak);
            if (!isfinite(wls((const double(*)[3])f, a, w, nf, bmask, xb, vb)))
                break;
        }
        memcpy(x, xb, sizeof(x));
        for (k = 0; k < nf; k++) {
            double mdl = x[0] * f[k][0] + x[1] * f[k][1] + x[2] * f[k][2];
            if (mdl > 0.0)
                w[k] = mdl * rel[k];
        }
    }
    t->arw = sqrt(x[0]);
    t->flicker = sqrt(x[1] / flick);
    t->rrw = sqrt(x[2]);
}
