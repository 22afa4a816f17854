#include "estim/positions.h"

#include "estim/chol.h"

#include <math.h>
#include <string.h>

#include "model/geometry.h"

#define TWO_PI 6.283185307179586476925286766559
#define BETA_TOL 1e-9    /* rad: the same turntable angle */
#define ATT_TOL 1e-4     /* rad: attitudes closer than this share a record */
#define VAR_FLOOR (1e-12 * MMG_EARTH_RATE * 1e-12 * MMG_EARTH_RATE)

static double wrap_2pi(double x)
{
    double r = fmod(x, TWO_PI);
    if (r < 0.0)
        r += TWO_PI;
    if (r >= TWO_PI)
        r = 0.0;
    return r;
}

static int same_beta(double a, double b)
{
    double d = fabs(wrap_2pi(a) - wrap_2pi(b));
    return d < BETA_TOL || TWO_PI - d < BETA_TOL;
}

void mmg_positions_clear(mmg_positions *p) { memset(p, 0, sizeof(*p)); }

int mmg_positions_find(const mmg_positions *p, double beta, double roll, double pitch)
{
    int i;
    for (i = 0; i < p->count; i++) {
        const mmg_pos_rec *r = &p->rec[i];
        if (same_beta(r->beta, beta) && fabs(r->roll - roll) < ATT_TOL &&
            fabs(r->pitch - pitch) < ATT_TOL)
            return i;
    }
    return -1;
}

int mmg_positions_room_for(const mmg_positions *p, double b1, double r1, double p1, int have2,
                           double b2, double r2, double p2)
{
    int need = mmg_positions_find(p, b1, r1, p1) < 0 ? 1 : 0;
    if (have2 && mmg_positions_find(p, b2, r2, p2) < 0) {
        int same = same_beta(b1, b2) && fabs(r1 - r2) < ATT_TOL && fabs(p1 - p2) < ATT_TOL;
        if (!(need && same))
            need++;
    }
    return p->count + need <= MMG_MAX_POSITIONS;
}

int mmg_positions_add(mmg_positions *p, double beta, double roll, double pitch, double rate,
                      double var, uint64_t used)
{
    int i;
    if (!(var < HUGE_VAL) || !isfinite(rate) || !(var >= 0.0))
        return 0; /* no information: nothing to merge */
    /* a noise-free stream has zero residual: keep it usable as a weight
     * (1e-12 of Earth rate is far below any real noise) */
    if (var < VAR_FLOOR)
        var = VAR_FLOOR;
    i = mmg_positions_find(p, beta, roll, pitch);
    if (i < 0) {
        if (p->count >= MMG_MAX_POSITIONS)
            return -1;
        i = p->count++;
        memset(&p->rec[i], 0, sizeof(p->rec[i]));
        p->rec[i].beta = wrap_2pi(beta);
        p->rec[i].roll = roll;
        p->rec[i].pitch = pitch;
    }
    p->rec[i].w += 1.0 / var;
    p->rec[i].wr += rate / var;
    p->rec[i].used += used;
    return 0;
}

/* One-direction solve with known ω_N: ω_N (c cos ψ + s sin ψ) = R. */
static void constrained(double R, double var, double c, double s, double wn, mmg_pos_fit *out)
{
    double A = hypot(c, s), gam = atan2(s, c);
    double x = R / (wn * A), sd = sqrt(var), ac;
    double s_lin, s_quad;
    if (fabs(x) > 1.0) {
        out->flags |= MMG_FLAG_OUT_OF_RANGE;
        x = x > 0.0 ? 1.0 : -1.0;
    }
    ac = acos(x);
    out->psi = wrap_2pi(gam + ac);
    out->psi_alt = wrap_2pi(gam - ac);
    out->flags |= MMG_FLAG_AMBIGUOUS;
    /* first-order σ, and near |x| = 1 (where the slope vanishes) the
     * second-order one: R = ρ cos d ≈ ρ(1 − d²/2) */
    s_lin = sqrt(1.0 - x * x) > 0.0 ? sd / (wn * A * sqrt(1.0 - x * x)) : HUGE_VAL;
    s_quad = sqrt(2.0 * sd / (wn * A));
    out->sigma = s_lin < s_quad ? s_lin : s_quad;
}

typedef struct row {
    double beta, R, w, c, s;
} row;

static void sigma_from_cov(double u, double v, double cuu, double cuv, double cvv, double *sig)
{
    double r2 = u * u + v * v;
    double ju = -v / r2, jv = u / r2;
    double var = ju * ju * cuu + 2.0 * ju * jv * cuv + jv * jv * cvv;
    *sig = var > 0.0 ? sqrt(var) : 0.0;
}

/* Weighted LS on columns {c, s[, 1]}; returns 0 and fills out, or -1 if
 * the positions leave a direction undetermined (relative pivot < 1e-6,
 * i.e. less than 1e-3 of the best-determined direction's leverage). */
static int linear_fit(const row *rows, int n, int with_bias, mmg_pos_fit *out)
{
    double M[9] = {0}, b[3] = {0}, x[3], cov[3][3];
    int p = with_bias ? 3 : 2, i, j, k;
    for (k = 0; k < n; k++) {
        double f[3];
        f[0] = rows[k].c;
        f[1] = rows[k].s;
        f[2] = 1.0;
        for (i = 0; i < p; i++) {
            for (j = 0; j < p; j++)
                M[i * p + j] += rows[k].w * f[i] * f[j];
            b[i] += rows[k].w * f[i] * rows[k].R;
        }
    }
    /* No equilibration: the columns c, s, 1 share one scale (|c|, |s| <= 1),
     * and a direction the positions do not excite must show as a small
     * pivot relative to the largest diagonal (per-column scaling would blow
     * a 1e-16 column up to a unit one). */
    {
        double big = 0.0;
        for (i = 0; i < p; i++)
            big = M[i * p + i] > big ? M[i * p + i] : big;
        if (!(big > 0.0) || mmg_chol(M, p, 1e-6 * big) != 0)
            return -1;
    }
    for (i = 0; i < p; i++)
        x[i] = b[i];
    mmg_chol_solve(M, p, x);
    for (k = 0; k < p; k++) {
        double col[3];
        for (i = 0; i < p; i++)
            col[i] = i == k ? 1.0 : 0.0;
        mmg_chol_solve(M, p, col);
        for (i = 0; i < p; i++)
            cov[i][k] = col[i];
    }
    if (!(x[0] * x[0] + x[1] * x[1] > 0.0))
        return -1;
    out->psi = wrap_2pi(atan2(x[1], x[0]));
    out->psi_alt = out->psi;
    sigma_from_cov(x[0], x[1], cov[0][0], cov[0][1], cov[1][1], &out->sigma);
    if (with_bias) {
        out->bias = x[2];
        out->bias_sigma = sqrt(cov[2][2] > 0.0 ? cov[2][2] : 0.0);
        out->flags |= MMG_FLAG_BIAS_ESTIMATED;
    }
    return 0;
}

int mmg_positions_fit(const mmg_positions *p, double latitude, mmg_pos_fit *out)
{
    row rows[MMG_MAX_POSITIONS];
    double dirs[MMG_MAX_POSITIONS];
    double wn = MMG_EARTH_RATE * cos(latitude);
    int n = 0, nd = 0, i, k;

    memset(out, 0, sizeof(*out));
    out->psi = out->psi_alt = (double)NAN;
    out->sigma = HUGE_VAL;
    for (i = 0; i < p->count; i++) {
        const mmg_pos_rec *r = &p->rec[i];
        double vert;
        int seen = 0;
        if (!(r->w > 0.0))
            continue;
        rows[n].beta = r->beta;
        rows[n].w = r->w;
        mmg_geometry_coeffs(r->beta, latitude, r->roll, r->pitch, &rows[n].c, &rows[n].s, &vert);
        rows[n].R = r->wr / r->w - vert;
        if (r->roll != 0.0 || r->pitch != 0.0)
            out->flags |= MMG_FLAG_TILT;
        for (k = 0; k < nd; k++)
            seen |= same_beta(dirs[k], r->beta);
        if (!seen)
            dirs[nd++] = r->beta;
        n++;
    }
    out->distinct = (unsigned)nd;
    if (n == 0)
        return -1;
    if (nd >= 3 && linear_fit(rows, n, 1, out) == 0)
        return 0;
    if (nd >= 2 && linear_fit(rows, n, 0, out) == 0)
        return 0;
    out->flags = out->flags & MMG_FLAG_TILT;
    if (nd >= 2) {
        /* opposite directions: the half difference of the two groups' means
         * cancels a constant bias; group A holds the angle nearest β = 0 */
        double wA = 0, RA = 0, cA = 0, sA = 0, wB = 0, RB = 0, cB = 0, sB = 0;
        double ref = rows[0].beta;
        for (k = 1; k < n; k++) {
            double dk = fmin(rows[k].beta, TWO_PI - rows[k].beta);
            if (dk < fmin(ref, TWO_PI - ref))
                ref = rows[k].beta;
        }
        for (k = 0; k < n; k++) {
            if (same_beta(rows[k].beta, ref)) {
                wA += rows[k].w;
                RA += rows[k].w * rows[k].R;
                cA += rows[k].w * rows[k].c;
                sA += rows[k].w * rows[k].s;
            } else {
                wB += rows[k].w;
                RB += rows[k].w * rows[k].R;
                cB += rows[k].w * rows[k].c;
                sB += rows[k].w * rows[k].s;
            }
        }
        RA /= wA, cA /= wA, sA /= wA, RB /= wB, cB /= wB, sB /= wB;
        constrained(0.5 * (RA - RB), 0.25 * (1.0 / wA + 1.0 / wB), 0.5 * (cA - cB), 0.5 * (sA - sB),
                    wn, out);
        out->bias = 0.5 * (RA + RB) -
                    0.5 * wn * ((cA + cB) * cos(out->psi) + (sA + sB) * sin(out->psi));
        out->bias_sigma = 0.5 * sqrt(1.0 / wA + 1.0 / wB);
        out->flags |= MMG_FLAG_BIAS_ESTIMATED;
        return 0;
    }
    {
        double W = 0, R = 0, c = 0, s = 0;
        for (k = 0; k < n; k++) {
            W += rows[k].w;
            R += rows[k].w * rows[k].R;
            c += rows[k].w * rows[k].c;
            s += rows[k].w * rows[k].s;
        }
        constrained(R / W, 1.0 / W, c / W, s / W, wn, out);
    }
    return 0;
}
