/* Long-run numerics of the regression sums (lib/estim/lsq.h, ksum.h), white
 * box. A day at 100 kHz is 8.64e9 raw samples; the front end's block sums
 * restart every N = 50 samples, so the only accumulators that grow for the
 * whole day are the regression's, over 1.728e8 decimated outputs. This test
 * feeds mmg_lsq exactly that many outputs of a realistic (noisy) default-
 * profile z and checks, against a double-double reference of the very same
 * terms:
 *   1. every two-level sum is within the bound of docs/robustness.md,
 *        |S_hat − S| <= γ_255·Σ|x| + 2u·|S| + (reference error),
 *      at checkpoints N/64, N/8 and N (the bound does not grow with N);
 *   2. the fitted rate from the library's sums equals the fit from the
 *      exact sums to a tiny fraction of its own statistical σ (no bias);
 *   3. the transient-regressor sums (plain doubles) freeze once the modes
 *      decay, and match the closed-form geometric sums.
 * argv[1] = number of outputs (default 1.728e8; sanitizer builds pass a
 * tenth, and under valgrind a hundredth is used: the checks are per-term
 * bounds, so a smaller N tests the same property, docs/robustness.md). */
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "estim/lsq.h"
#include "model/plant.h"
#include "testutil.h"

#if defined(__has_include)
#if __has_include(<valgrind/valgrind.h>)
#include <valgrind/valgrind.h>
#endif
#endif
#ifndef RUNNING_ON_VALGRIND
#define RUNNING_ON_VALGRIND 0
#endif

#define U 0x1p-53 /* unit roundoff of binary64 */

static uint64_t g_n = 172800000u;

/* double-double accumulator: (hi, lo) renormalized after every term, so
 * that its error is O(u²) per term (1e-23 relative over a day) */
typedef struct dd {
    double hi, lo;
} dd;

static inline void dd_add(dd *a, double x)
{
    double s = a->hi + x, bp = s - a->hi;
    double e = (a->hi - (s - bp)) + (x - bp);
    double lo = a->lo + e;
    a->hi = s + lo;
    a->lo = lo - (a->hi - s);
}

typedef struct ref {
    dd sum[MMG_LSQ_NACC];
    double abs[MMG_LSQ_NACC];   /* Σ|x|, for the bound */
    double plain[MMG_LSQ_NACC]; /* naive running double sum, for comparison */
} ref;

static inline void ref_add(ref *r, int k, double x)
{
    dd_add(&r->sum[k], x);
    r->abs[k] += fabs(x);
    r->plain[k] += x;
}

/* the same terms, the same arithmetic, as mmg_lsq_add */
static inline void ref_terms(ref *r, mmg_cplx z, mmg_cplx e)
{
    mmg_cplx ec = mmg_cconj(e), t;
    ref_add(r, MMG_LSQ_E1, e.re);
    ref_add(r, MMG_LSQ_E1 + 1, e.im);
    t = mmg_cmul(e, e);
    ref_add(r, MMG_LSQ_E2, t.re);
    ref_add(r, MMG_LSQ_E2 + 1, t.im);
    ref_add(r, MMG_LSQ_R0, z.re);
    ref_add(r, MMG_LSQ_R0 + 1, z.im);
    t = mmg_cmul(ec, z);
    ref_add(r, MMG_LSQ_R1, t.re);
    ref_add(r, MMG_LSQ_R1 + 1, t.im);
    t = mmg_cmul(e, z);
    ref_add(r, MMG_LSQ_R2, t.re);
    ref_add(r, MMG_LSQ_R2 + 1, t.im);
    ref_add(r, MMG_LSQ_ZZ, mmg_cabs2(z));
}

static const char *acc_name(int k)
{
    static const char *names[MMG_LSQ_NACC] = {"Σe.re", "Σe.im", "Σe².re", "Σe².im", "Σz.re", "Σz.im",
                                              "Σēz.re", "Σēz.im", "Σez.re", "Σez.im", "Σ|z|²"};
    return names[k];
}

/* Check 1 at a checkpoint; returns the worst error/bound ratio. */
static double check_sums(const mmg_lsq *s, const ref *r, uint64_t n)
{
    double worst = 0.0, worst_plain = 0.0;
    int k;
    for (k = 0; k < MMG_LSQ_NACC; k++) {
        double exact = r->sum[k].hi + r->sum[k].lo, got = mmg_ksum_value(&s->acc[k]);
        double gamma = 256.0 * U / (1.0 - 256.0 * U);
        double m = (double)(n / MMG_KSUM_BLOCK + 1);
        /* docs/robustness.md: γ_B·Σ|x| + 2u|S| + 2M²u²·Σ|x|, plus the
         * double-double reference's own error (< 4n·u²·Σ|x|) */
        double bound = gamma * r->abs[k] + 2.0 * U * fabs(exact) +
                       (2.0 * m * m + 4.0 * (double)n) * U * U * r->abs[k];
        double err = fabs(got - exact), perr = fabs(r->plain[k] - exact);
        double ratio = bound > 0.0 ? err / bound : (err > 0.0 ? HUGE_VAL : 0.0);
        if (!(err <= bound)) {
            print_error("%s after %llu outputs: two-level sum off by %.3e, bound %.3e (Σ|x| = %.6e)\n",
                        acc_name(k), (unsigned long long)n, err, bound, r->abs[k]);
            fail();
        }
        if (ratio > worst)
            worst = ratio;
        if (r->abs[k] > 0.0 && perr / r->abs[k] > worst_plain)
            worst_plain = perr / r->abs[k];
    }
    printf("# %11llu outputs: worst two-level error = %.3f of its bound; worst naive-sum error "
           "%.2e of Σ|x| (two-level bound %.2e of Σ|x|)\n",
           (unsigned long long)n, worst, worst_plain, 256.0 * U);
    return worst;
}

/* A copy of the regression state with the sums replaced by exact ones. */
static void exact_state(const mmg_lsq *s, const ref *r, mmg_lsq *x)
{
    int k;
    *x = *s;
    for (k = 0; k < MMG_LSQ_NACC; k++) {
        x->acc[k].hi = r->sum[k].hi;
        x->acc[k].lo = r->sum[k].lo;
        x->acc[k].in = 0.0;
    }
}

static double gauss(uint64_t *st)
{
    /* Irwin–Hall(12) − 6: unit variance, deterministic, cheap */
    double a = 0.0;
    int i;
    for (i = 0; i < 12; i++) {
        uint64_t x = *st;
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        *st = x;
        a += (double)(x >> 11) * 0x1p-53;
    }
    return a - 6.0;
}

static void day_of_outputs(void **st)
{
    mmg_config c;
    mmg_sense p;
    mmg_plant pl;
    mmg_lsq_gains g;
    mmg_cplx gstep[2], w, bf, c2, tr[2], *tab;
    mmg_lsq *s = malloc(sizeof(*s)), *xs = malloc(sizeof(*xs));
    ref *r = calloc(1, sizeof(*r));
    mmg_lsq_fit fit, fit_x;
    const double t_dec = 50.0 / 100000.0; /* N = 50 at 100 kHz: 2 kHz outputs */
    const unsigned period = 4000;         /* Δ·T_dec = 0.5 Hz · 0.5 ms = 1/4000 cycle: exact table */
    const double sigma = 3e-3;            /* output noise: σ_rate after a day ≈ 1e-9 rad/s */
    uint64_t k, rng = 12345, freeze_at = 0, check1, check2;
    double frozen[MMG_LSQ_NTR], worst = 0.0, drate, rate_sd;
    int j;
    (void)st;
    assert_non_null(s);
    assert_non_null(xs);
    assert_non_null(r);

    /* the default profile's plant: its gains and homogeneous modes */
    mmg_config_init(&c);
    mmg__config_sense(&c, &p);
    assert_int_equal(mmg_plant_build(&p, 0.0, c.scale_factor, &pl), 0);
    g.H[0] = mmg_c(0.999, 0.0);
    g.H[1] = mmg_cscale(mmg_cexpi(-0.05), 0.98);
    g.H[2] = mmg_cconj(g.H[1]);
    g.g_dc = pl.g_dc;
    g.g_beat = pl.g_beat;
    for (j = 0; j < 2; j++)
        gstep[j] = j < pl.ntr ? mmg_cexp(mmg_cscale(pl.lambda[j], t_dec)) : mmg_c(0.0, 0.0);
    printf("# plant: %d transient modes, slowest decay %.3f /s; %llu outputs (%.2f h at 100 kHz)\n",
           pl.ntr, pl.slow_rate, (unsigned long long)g_n, (double)g_n * t_dec / 3600.0);

    tab = malloc(period * sizeof(*tab));
    for (k = 0; k < period; k++)
        tab[k] = mmg_cexpi(6.283185307179586476925286766559 * (double)k / (double)period);

    /* truth: quadrature, rate (Earth-rate scale), feedthrough, mirror term, transients */
    w = mmg_c(1e-4, 3e-5);
    bf = mmg_c(0.5, -0.3);
    c2 = mmg_c(1e-6, -2e-6);
    tr[0] = mmg_c(0.2, 0.1);
    tr[1] = mmg_c(-0.05, 0.3);

    mmg_lsq_start(s, MMG_METHOD_MODEL, pl.ntr, gstep);
    check1 = g_n / 64;
    check2 = g_n / 8;
    for (k = 0; k < g_n; k++) {
        mmg_cplx e = tab[k % period], z;
        /* z = H0·b_f + H0·g_dc·conj(w) + HΔ·g_beat·w·e + H−Δ·c2·ē + Σ t_j g_j + noise */
        z = mmg_cadd(mmg_cmul(g.H[0], bf), mmg_cmul(mmg_cmul(g.H[0], g.g_dc), mmg_cconj(w)));
        z = mmg_cadd(z, mmg_cmul(mmg_cmul(mmg_cmul(g.H[1], g.g_beat), w), e));
        z = mmg_cadd(z, mmg_cmul(mmg_cmul(g.H[2], c2), mmg_cconj(e)));
        for (j = 0; j < pl.ntr; j++)
            z = mmg_cadd(z, mmg_cmul(tr[j], s->g[j]));
        z = mmg_cadd(z, mmg_c(sigma * gauss(&rng), sigma * gauss(&rng)));
        mmg_lsq_add(s, z, e);
        ref_terms(r, z, e);
        mmg_lsq_tick(s);
        if (!freeze_at && pl.ntr && !s->alive) {
            freeze_at = k + 1;
            memcpy(frozen, s->tacc, sizeof(frozen));
        }
        if (k + 1 == check1 || k + 1 == check2) {
            double wr = check_sums(s, r, k + 1);
            worst = wr > worst ? wr : worst;
        }
    }
    worst = fmax(worst, check_sums(s, r, g_n));

    /* 2: the fit from the library's sums vs the fit from exact sums */
    exact_state(s, r, xs);
    assert_int_equal(mmg_lsq_solve(s, &g, 1.0, &fit), 0);
    assert_int_equal(mmg_lsq_solve(xs, &g, 1.0, &fit_x), 0);
    drate = fabs(fit.theta[MMG_LSQ_RATE] - fit_x.theta[MMG_LSQ_RATE]);
    rate_sd = sqrt(fit.cov[MMG_LSQ_RATE][MMG_LSQ_RATE]);
    printf("# rate: fitted %.12e rad/s (true %.12e), statistical sigma %.3e; library sums vs "
           "exact sums differ by %.3e rad/s = %.2e sigma\n",
           fit.theta[MMG_LSQ_RATE], w.im, rate_sd, drate, drate / rate_sd);
    CHECK_LE(drate, 1e-3 * rate_sd);
    CHECK_LE(fabs(fit.theta[MMG_LSQ_RATE] - w.im), 6.0 * rate_sd); /* and the fit is right */
    CHECK_LE(fabs(fit.theta[MMG_LSQ_Q] - fit_x.theta[MMG_LSQ_Q]),
             1e-3 * sqrt(fit.cov[MMG_LSQ_Q][MMG_LSQ_Q]));

    /* 3: transient sums froze, and equal the closed-form geometric sums */
    if (pl.ntr) {
        double rho2 = mmg_cabs2(gstep[0]), geo, err, bnd;
        assert_true(freeze_at > 0);
        assert_memory_equal(frozen, s->tacc, sizeof(frozen));
        /* Σ_{k<K} |g|^{2k} = (1 − ρ^{2K}) / (1 − ρ²), ρ^{2K} < 1e-40: negligible */
        geo = -1.0 / expm1(log(rho2));
        err = fabs(s->tacc[MMG_LSQ_G11] - geo);
        bnd = 2.0 * (double)freeze_at * U * geo + 1e-30;
        printf("# transient sums froze after %llu outputs (%.2f s); Σ|g1|² = %.15e, closed form "
               "%.15e, error %.2e (bound %.2e)\n",
               (unsigned long long)freeze_at, (double)freeze_at * t_dec, s->tacc[MMG_LSQ_G11], geo,
               err, bnd);
        CHECK_LE(err, bnd);
    }
    printf("# worst two-level sum error over all checkpoints: %.3f of the bound\n", worst);
    /* The bound is a proven worst case; the real error is far below it
     * (0.001 of it measured, at every N from 2.7e5 to 1.728e8). A 50x
     * margin over that catches a lost compensation, which the worst-case
     * bound alone would not: with a plain outer sum the ratio was 0.033 at
     * 2.7e5 outputs and 0.15 at 1.7e7, growing with N. */
    CHECK_LE(worst, 0.02);
    free(tab);
    free(s);
    free(xs);
    free(r);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(day_of_outputs)};
    if (argc > 1)
        g_n = strtoull(argv[1], NULL, 10);
    if (RUNNING_ON_VALGRIND)
        g_n /= 100; /* memcheck is ~50x slower; the bound is per term, not per count */
    if (g_n < 4096)
        g_n = 4096;
    return cmocka_run_group_tests_name("longrun", tests, NULL, NULL);
}
