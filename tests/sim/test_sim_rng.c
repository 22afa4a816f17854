/* The simulator's random numbers: bit-exact reference values and the
 * statistics of the Gaussian generator. */
#include <stdio.h>
#include <stdlib.h>

#include "sim/rng.h"
#include "testutil.h"

/* Reference values computed independently by tests/sim/prng_reference.py
 * (Python standard library: SplitMix64, xoshiro256++ and the ziggurat written
 * again from the published algorithms, Python floats being IEEE doubles),
 * output pasted here:
 *   /usr/bin/python3 tests/sim/prng_reference.py lib/sim/rng_tables.h */
static const uint64_t ref_u64[3][6] = {
    /* xoshiro256++ seed 0x1 stream 0 */
    {UINT64_C(0xcfc5d07f6f03c29b), UINT64_C(0xbf424132963fe08d), UINT64_C(0x19a37d5757aaf520),
     UINT64_C(0xbf08119f05cd56d6), UINT64_C(0x2f47184b86186fa4), UINT64_C(0x97299fcae7202345)},
    /* xoshiro256++ seed 0x0 stream 0 */
    {UINT64_C(0x53175d61490b23df), UINT64_C(0x61da6f3dc380d507), UINT64_C(0x5c0fdf91ec9a7bfc),
     UINT64_C(0x02eebf8c3bbe5e1a), UINT64_C(0x7eca04ebaf4a5eea), UINT64_C(0x0543c37757f08d9a)},
    /* xoshiro256++ seed 0xdeadbeefcafef00d stream 2 */
    {UINT64_C(0xd6e64d10df465016), UINT64_C(0x0c35eed5260bb417), UINT64_C(0xa1a5ee80bd64f01f),
     UINT64_C(0x0e61b4e73c3c1648), UINT64_C(0x828f58b31ddb5692), UINT64_C(0xc02ef3b404f9f583)},
};
static const uint64_t ref_seed[3] = {1u, 0u, UINT64_C(0xdeadbeefcafef00d)};
static const unsigned ref_stream[3] = {0, 0, 2};

/* normals, seed 1 stream 0, draws 0..7 */
static const double ref_norm[8] = {0x1.19600e9ed227ep+0,  0x1.14ebf0dd06ec7p+0,
                                   -0x1.eb637b0d91f70p-3, 0x1.5f13b854ff751p-1,
                                   -0x1.e943385bc4790p-3, -0x1.2b5371e045411p+0,
                                   -0x1.7e79e286cf4c5p+1, -0x1.7ffcd5eac64acp-4};
/* seed 42 stream 1: draws beyond r (tail) as (index, value) */
static const struct {
    int i;
    double v;
} ref_tail[4] = {{7746, -0x1.d8c452d3777edp+1},
                 {22804, -0x1.f3c8270762fd0p+1},
                 {22923, -0x1.fc9010725d052p+1},
                 {23037, 0x1.e9ce012307708p+1}};
/* seed 42 stream 1: sum of draws 0..199999, and draw 199999 */
static const double ref_sum = 0x1.40d415c8bc3eap+8;
static const double ref_last = 0x1.500c94a6e3c13p-2;
/* exp_neg at -6.5, -3.25, -1.0, -0.34, -0.001, 0.0 */
static const double ref_exp_t[6] = {-6.5, -3.25, -1.0, -0.34, -0.001, 0.0};
static const double ref_exp[6] = {0x1.8a1e18a954ffap-10, 0x1.3da368521902dp-5, 0x1.78b56362cef38p-2,
                                  0x1.6c6d28e50ebb6p-1,  0x1.ff7cfe56f1a9ep-1, 0x1.0000000000000p+0};
/* log_u53 at 1, 2, 3, 1048576, 4503599627382841, 9007199254740991, 9007199254740992 */
static const uint64_t ref_log_m[7] = {1u, 2u, 3u, 1048576u, UINT64_C(4503599627382841),
                                      UINT64_C(9007199254740991), UINT64_C(9007199254740992)};
static const double ref_log[7] = {-0x1.25e4f7b2737fap+5, -0x1.205966f2b4f12p+5, -0x1.1d1b02751cfe2p+5,
                                  -0x1.6dfb516f20bbfp+4, -0x1.62e42fef9d97dp-1, -0x1.0000000000000p-53,
                                  0x0.0p+0};

/* Same seed, same bits, on every platform (the C code uses integer and
 * correctly rounded IEEE operations only): exact equality. */
static void reference_values(void **st)
{
    mmg_sim_rng g;
    double sum = 0.0, v = 0.0;
    int c, i, t = 0;
    (void)st;
    for (c = 0; c < 3; c++) {
        mmg_sim_rng_seed(&g, ref_seed[c], ref_stream[c]);
        for (i = 0; i < 6; i++)
            assert_true(mmg_sim_rng_u64(&g) == ref_u64[c][i]);
    }
    mmg_sim_rng_seed(&g, 1, 0);
    for (i = 0; i < 8; i++)
        assert_true(mmg_sim_rng_normal(&g) == ref_norm[i]);
    mmg_sim_rng_seed(&g, 42, 1);
    for (i = 0; i < 200000; i++) {
        v = mmg_sim_rng_normal(&g);
        sum += v;
        if (t < 4 && i == ref_tail[t].i) {
            assert_true(v == ref_tail[t].v);
            t++;
        }
    }
    assert_int_equal(t, 4);
    assert_true(sum == ref_sum);
    assert_true(v == ref_last);
    for (i = 0; i < 6; i++)
        assert_true(mmg_sim_exp_neg(ref_exp_t[i]) == ref_exp[i]);
    for (i = 0; i < 7; i++)
        assert_true(mmg_sim_log_u53(ref_log_m[i]) == ref_log[i]);
}

/* The libm-free exp and log against libm: within 4 ulp over their ranges
 * (Taylor/atanh truncation < 1e-18, a dozen roundings of ~1/2 ulp). */
static void helpers_accuracy(void **st)
{
    int i;
    (void)st;
    for (i = 0; i <= 8000; i++) {
        double t = -8.0 * i / 8000.0, e = exp(t);
        CHECK_LE(fabs(mmg_sim_exp_neg(t) - e), 4.0 * 0x1p-52 * e);
    }
    for (i = 0; i < 2000; i++) {
        uint64_t m = ((uint64_t)1 << (i % 54)) + (uint64_t)i * UINT64_C(2654435761) % ((uint64_t)1 << 40);
        double l;
        if (m > ((uint64_t)1 << 53))
            m = (uint64_t)1 << 53;
        l = log((double)m * 0x1p-53);
        CHECK_LE(fabs(mmg_sim_log_u53(m) - l), 4.0 * 0x1p-52 * fmax(fabs(l), 1.0));
    }
}

/* Moments and distribution of 1e6 deviates (seed 7). With N = 1e6 the
 * standard errors are: mean 1e-3, variance √(2/N) = 1.4e-3, fourth moment
 * √(96/N) = 9.8e-3, each tested at 4σ; tail beyond the ziggurat's base edge
 * r = 3.654 (every one a tail draw): expected N·erfc(r/√2) = 258, Poisson
 * σ = 16, tested at ±4σ; Kolmogorov–Smirnov D·√N < 1.95 (p = 0.001). */
static void normal_statistics(void **st)
{
    enum { N = 1000000 };
    double *x = malloc(N * sizeof(double)), s1 = 0, s2 = 0, s4 = 0, ks = 0.0, lag = 0.0;
    mmg_sim_rng g;
    long tail = 0, bins[40] = {0};
    int i;
    (void)st;
    assert_non_null(x);
    mmg_sim_rng_seed(&g, 7, 0);
    for (i = 0; i < N; i++) {
        double v = mmg_sim_rng_normal(&g);
        x[i] = v;
        s1 += v;
        s2 += v * v;
        s4 += v * v * v * v;
        if (fabs(v) > 3.6541528853610088)
            tail++;
        if (i > 0)
            lag += v * x[i - 1];
        if (v > -5.0 && v < 5.0)
            bins[(int)((v + 5.0) * 4.0)]++;
    }
    s1 /= N;
    s2 /= N;
    s4 /= N;
    lag /= N;
    CHECK_LE(fabs(s1), 4e-3);
    CHECK_LE(fabs(s2 - 1.0), 4.0 * 1.42e-3);
    CHECK_LE(fabs(s4 - 3.0), 4.0 * 9.8e-3);
    CHECK_LE(fabs(lag), 4e-3); /* lag-1 correlation, σ = 1/√N */
    CHECK_LE(fabs((double)tail - N * erfc(3.6541528853610088 / sqrt(2.0))), 4.0 * 16.1);
    /* KS on the binned CDF (bins of 0.25: D is evaluated at the bin edges) */
    {
        long cum = 0;
        for (i = 0; i < 40; i++) {
            double edge = -5.0 + 0.25 * (i + 1);
            cum += bins[i];
            ks = fmax(ks, fabs((double)cum / N - 0.5 * erfc(-edge / sqrt(2.0))));
        }
    }
    CHECK_LE(ks * sqrt((double)N), 1.95);
    free(x);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reference_values),
        cmocka_unit_test(helpers_accuracy),
        cmocka_unit_test(normal_statistics),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
