/* The overlapping Allan deviation (tools/common/allan.c) against the
 * theory: white rate noise has slope −1/2 and ARW N = σ·√τ0; a rate random
 * walk has slope +1/2 and K = σ_step/√τ0. Acceptance: slopes within ±0.05. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "allan.h"

static uint64_t rng_state;

/* splitmix64: a fixed, portable stream, so the test is the same everywhere */
static uint64_t next_u64(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double uniform(void) { return ((double)(next_u64() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

static double gauss(void)
{
    /* Box–Muller, one value per call (simple beats fast here) */
    double u = uniform(), v = uniform();
    return sqrt(-2.0 * log(u)) * cos(2.0 * 3.14159265358979323846 * v);
}

static int failures = 0;

static void expect(int ok, const char *what, double got, double want, double tol)
{
    printf("%-58s %12.6g (want %.6g +- %.3g) %s\n", what, got, want, tol, ok ? "ok" : "FAIL");
    if (!ok)
        failures++;
}

int main(void)
{
    enum { N = 1 << 20, MAXP = 256 };
    const double tau0 = 0.01, sigma = 2.5e-6;
    double *y = malloc(N * sizeof(double));
    mmg_allan_point p[MAXP];
    mmg_allan_terms t;
    long np;
    size_t k;
    double s;
    if (!y)
        return 1;

    /* white rate noise */
    rng_state = 12345;
    for (k = 0; k < N; k++)
        y[k] = 1e-4 + sigma * gauss(); /* an offset too: it must not matter */
    np = mmg_allan_overlapping(y, N, tau0, 10, p, MAXP);
    if (np < 40) {
        printf("FAIL: only %ld points\n", np);
        return 1;
    }
    /* the exact identity at m = 1: σ²(τ0) = ½·mean((y[k+1] − y[k])²) */
    {
        double acc = 0.0;
        for (k = 0; k + 1 < N; k++)
            acc += (y[k + 1] - y[k]) * (y[k + 1] - y[k]);
        acc = sqrt(acc / (2.0 * (double)(N - 1)));
        expect(fabs(p[0].adev / acc - 1.0) < 1e-9, "white: adev(tau0) equals the direct formula", p[0].adev, acc,
               1e-9 * acc);
    }
    s = mmg_allan_slope(p, (size_t)np, tau0, tau0 * N / 16.0);
    expect(fabs(s + 0.5) <= 0.05, "white noise: log-log slope over tau0 ... n·tau0/16", s, -0.5, 0.05);
    mmg_allan_terms_fit(p, (size_t)np, N, 0.0, &t);
    expect(fabs(t.arw / (sigma * sqrt(tau0)) - 1.0) < 0.03, "white noise: ARW N = sigma·sqrt(tau0)", t.arw,
           sigma * sqrt(tau0), 0.03 * sigma * sqrt(tau0));
    expect(t.bi_at_end == 1, "white noise: no bias-instability minimum (upper bound)", t.bi_at_end, 1, 0);

    /* rate random walk: y is the running sum of white steps */
    rng_state = 777;
    y[0] = 0.0;
    for (k = 1; k < N; k++)
        y[k] = y[k - 1] + sigma * gauss();
    np = mmg_allan_overlapping(y, N, tau0, 10, p, MAXP);
    /* from m = 10 up: at m = 1 the discrete walk has σ² = σ²_step·(2m² + 1)/(6m), not m/3 */
    s = mmg_allan_slope(p, (size_t)np, 10.0 * tau0, tau0 * N / 64.0);
    expect(fabs(s - 0.5) <= 0.05, "rate random walk: log-log slope over 10·tau0 ... n·tau0/64", s, 0.5, 0.05);
    mmg_allan_terms_fit(p, (size_t)np, N, 10.0 * tau0, &t);
    expect(fabs(t.rrw / (sigma / sqrt(tau0)) - 1.0) < 0.15, "rate random walk: K = sigma_step/sqrt(tau0)", t.rrw,
           sigma / sqrt(tau0), 0.15 * sigma / sqrt(tau0));

    /* the input checks */
    expect(mmg_allan_overlapping(y, 2, tau0, 10, p, MAXP) == -1, "n < 3 is refused", 0, 0, 0);
    expect(mmg_allan_overlapping(y, 100, 0.0, 10, p, MAXP) == -1, "tau0 = 0 is refused", 0, 0, 0);
    expect(mmg_allan_overlapping(y, 100, tau0, 0, p, MAXP) == -1, "per_decade = 0 is refused", 0, 0, 0);
    free(y);
    printf("%s\n", failures ? "FAILED" : "all passed");
    return failures ? 1 : 0;
}
