/* The integer-phase NCO is exact: proved with integer arithmetic, not by
 * running 1e10 samples.
 *
 * For f = Mf·2^ef and fs = Ms·2^es (Ms odd), frac(f/fs)·2^128 equals
 * (Mf·2^S mod Ms·2^128)/Ms with S = ef − es + 128. The increment is correct
 * iff D = Mf·2^S − inc·Ms ≡ ε (mod Ms·2^128) with |ε| <= Ms/2. Since Ms is
 * odd, by the Chinese remainder theorem it suffices that D ≡ ε mod 2^128
 * (the low 128 bits, computed with unsigned __int128) and D ≡ ε mod Ms
 * (ε = centred residue of Mf·2^S mod Ms, by square-and-multiply). Then the
 * phase error after n samples is n·|ε|/(Ms·2^128) cycles. This method
 * shares nothing with the library's bit-serial long division. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "dsp/frontend.h"
#include "dsp/nco.h"
#include "testutil.h"

__extension__ typedef unsigned __int128 u128;
__extension__ typedef __int128 s128;

static u128 to128(mmg_u128 a) { return ((u128)a.hi << 64) | a.lo; }

static void split_odd(double x, uint64_t *m, int *e)
{
    int ex;
    double fr = frexp(fabs(x), &ex);
    uint64_t mm = (uint64_t)ldexp(fr, 53);
    int ee = ex - 53;
    while (mm && !(mm & 1u)) {
        mm >>= 1;
        ee++;
    }
    *m = mm;
    *e = ee;
}

static uint64_t mulmod(uint64_t a, uint64_t b, uint64_t m) { return (uint64_t)(((u128)a * b) % m); }

static uint64_t pow2mod(long s, uint64_t m)
{
    uint64_t r = 1 % m, base = 2 % m;
    while (s > 0) {
        if (s & 1)
            r = mulmod(r, base, m);
        base = mulmod(base, base, m);
        s >>= 1;
    }
    return r;
}

/* Returns the exact residual ε (in units of 1/Ms of 2^-128 cycle); fails
 * the test if inc is not round(frac(f/fs)·2^128). */
static double check_increment(double f, double fs)
{
    mmg_u128 inc;
    uint64_t mf, ms, em;
    int ef, es;
    long S;
    u128 low, D;
    s128 eps_low, eps_mod;
    assert_int_equal(mmg_nco_increment(f, fs, &inc), 0);
    split_odd(f, &mf, &ef);
    split_odd(fs, &ms, &es);
    S = (long)ef - (long)es + 128;
    assert_true(S >= 0);
    low = S < 128 ? ((u128)mf << S) : 0;
    D = low - to128(inc) * (u128)ms; /* mod 2^128 */
    eps_low = (s128)D;
    em = mulmod(mf % ms, pow2mod(S, ms), ms);
    eps_mod = (s128)em;
    if (2 * em > ms)
        eps_mod -= (s128)ms;
    if (eps_low != eps_mod) {
        print_error("f=%.17g fs=%.17g: increment is not the rounded exact ratio\n", f, fs);
        fail();
    }
    assert_true(2 * (eps_mod < 0 ? -eps_mod : eps_mod) <= (s128)ms);
    return (double)eps_mod / (double)ms; /* |.| <= 1/2 */
}

static uint64_t rng = 0x1234567;
static uint64_t next64(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}
static double urand(void) { return (double)(next64() >> 11) * 0x1p-53; }

/* 1e10 samples at any configured rate and frequency: error << 1e-9 rad. */
static void increment_is_exact(void **st)
{
    static const double fixed[][2] = {{2000.0, 100000.0}, {4000.5, 100000.0}, {2100.7, 96000.0},
                                      {4201.77, 96000.0}, {1.0 / 3.0, 1.0}, {12345.678901234, 99999.999},
                                      {0.5, 1.0}, {7.0, 1e9}};
    size_t i;
    (void)st;
    for (i = 0; i < sizeof(fixed) / sizeof(fixed[0]); i++) {
        double eps = check_increment(fixed[i][0], fixed[i][1]);
        /* phase error after 1e10 samples, rad: 1e10·|ε|·2^-128·2π */
        double err = 1e10 * fabs(eps) * 0x1p-128 * 2.0 * PI;
        CHECK_LE(err, 1e-9);
        CHECK_LE(err, 1e-27);
    }
    for (i = 0; i < 20000; i++) {
        /* random doubles with full 53-bit mantissas over the allowed ranges */
        double fs = 1e3 * pow(10.0, 6.0 * urand());
        double f = fs * (1e-6 + 0.4999 * urand());
        double eps = check_increment(f, fs);
        CHECK_LE(1e10 * fabs(eps) * 0x1p-128 * 2.0 * PI, 1e-9);
    }
}

static void negative_frequency_wraps(void **st)
{
    mmg_u128 a, b;
    (void)st;
    assert_int_equal(mmg_nco_increment(0.37, 100000.0, &a), 0);
    assert_int_equal(mmg_nco_increment(-0.37, 100000.0, &b), 0);
    assert_true(to128(a) + to128(b) == 0);
    assert_int_equal(mmg_nco_increment((double)NAN, 1.0, &a), -1);
    assert_int_equal(mmg_nco_increment(1.0, 0.0, &a), -1);
    assert_int_equal(mmg_nco_increment(1.0, -1.0, &a), -1);
    assert_int_equal(mmg_nco_increment((double)INFINITY, 1.0, &a), -1);
    assert_int_equal(mmg_nco_increment(0.0, 1.0, &a), 0);
    assert_true(to128(a) == 0);
}

/* phase_at(n) = n·inc mod 2^128, equal to n repeated additions. */
static void phase_jump_equals_stepping(void **st)
{
    mmg_u128 inc, acc = mmg_u128_make(0, 0);
    uint64_t n;
    (void)st;
    mmg_nco_increment(2100.7, 96000.0, &inc);
    for (n = 0; n < 1000000; n++)
        acc = mmg_u128_add(acc, inc);
    assert_true(mmg_u128_eq(acc, mmg_nco_phase_at(inc, 1000000)));
    assert_true(to128(mmg_nco_phase_at(inc, 10000000000ull)) == to128(inc) * (u128)10000000000ull);
    for (n = 0; n < 1000; n++) {
        uint64_t k = next64();
        assert_true(to128(mmg_nco_phase_at(inc, k)) == to128(inc) * (u128)k);
    }
}

/* The angle of a phase: error below 2^-53 cycle (vs long double). */
static void angle_conversion(void **st)
{
    int i;
    (void)st;
    for (i = 0; i < 100000; i++) {
        mmg_u128 ph = mmg_u128_make(next64(), next64());
        long double c = (long double)(s128)to128(ph) * 0x1p-128L; /* signed cycles */
        double got = mmg_nco_cycles(ph);
        double diff = (double)((long double)got - c);
        if (fabs(diff) > 0.5) /* rounding across the ±1/2 wrap */
            diff -= copysign(1.0, diff);
        CHECK_LE(fabs(diff), 0x1p-53);
    }
}

/* The mixer's block anchors follow the exact phase: after many blocks the
 * anchor equals e^{−i(2π·phase(bN) + φd)} (recurrence re-anchored every
 * 64 blocks: error < 64 rounding steps). */
static void mixer_anchor_exact(void **st)
{
    mmg_frontend fe;
    mmg_u128 inc;
    double *tab = malloc(mmg_frontend_table_bytes(37));
    int b;
    (void)st;
    mmg_nco_increment(2100.7, 96000.0, &inc);
    mmg_frontend_init(&fe, 37, inc, 0.7, tab);
    for (b = 0; b < 20000; b++) {
        int t;
        long double c = (long double)(s128)to128(mmg_nco_phase_at(inc, (uint64_t)b * 37u)) * 0x1p-128L;
        double th = (double)(2.0L * 3.14159265358979323846264L * c) + 0.7;
        CHECK_CLOSE(fe.anchor.re, cos(th), 1e-13);
        CHECK_CLOSE(fe.anchor.im, -sin(th), 1e-13);
        fe.j = 37;
        mmg_frontend_block_end(&fe, &t);
    }
    /* and at 1e10 samples (block index far out): jump the exact phase */
    fe.block = 10000000000ull / 37u / 64u * 64u;
    fe.blk_phase = mmg_nco_phase_at(inc, fe.block * 37u);
    fe.block -= 1;
    fe.blk_phase = mmg_u128_sub(fe.blk_phase, fe.blk_inc);
    fe.j = 37;
    {
        int t;
        long double c = (long double)(s128)to128(mmg_nco_phase_at(inc, (fe.block + 1) * 37u)) * 0x1p-128L;
        double th = (double)(2.0L * 3.14159265358979323846264L * c) + 0.7;
        mmg_frontend_block_end(&fe, &t);
        CHECK_CLOSE(fe.anchor.re, cos(th), 1e-15);
        CHECK_CLOSE(fe.anchor.im, -sin(th), 1e-15);
    }
    free(tab);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(increment_is_exact),
        cmocka_unit_test(negative_frequency_wraps),
        cmocka_unit_test(phase_jump_equals_stepping),
        cmocka_unit_test(angle_conversion),
        cmocka_unit_test(mixer_anchor_exact),
    };
    return cmocka_run_group_tests_name("nco", tests, NULL, NULL);
}
