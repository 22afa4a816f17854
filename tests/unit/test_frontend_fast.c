/* The front end's fast paths give the bits of the scalar path.
 *
 * lib/dsp/frontend.c has three ways through a block: the per-sample loop
 * (mmg_frontend_run_* + block_end, any chunking), the full-block loop in
 * portable C (vectorized by the compiler) and, on x86-64 CPUs with AVX2,
 * the same C built for AVX2. All three must produce bit-identical CIC3
 * outputs and state, for float and double input of the same values, with
 * rejected, out-of-range and subnormal samples. The outputs must also be
 * the exact CIC3 demodulation (against a long-double direct convolution).
 * No timing here: mmg-bench measures speed. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "dsp/frontend.h"
#include "dsp/nco.h"
#include "testutil.h"

#define NBLK 40
#define NMAX 600

typedef struct prof {
    double fs, fd, phid;
} prof;

static const prof profiles[] = {{100000.0, 2000.0, 0.0}, {96000.0, 2100.7, 0.7}, {1e6, 12345.678, -2.5}};
static const int sizes[] = {4, 5, 6, 7, 8, 9, 13, 37, 48, 50, 64, 101, 512};

static uint64_t rng = 0x9e3779b97f4a7c15ull;

static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static double unit(void) { return (double)(next() >> 11) * 0x1p-53; }

/* a stream of float-representable samples: noise, a tone near the drive,
 * exact zeros and negative zeros */
static void fill(float *x, size_t n, double fd, double fs)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double v = 0.4 * cos(2.0 * PI * fd / fs * (double)i + 0.3) + 0.05 * (unit() - 0.5);
        uint64_t r = next() % 64;
        x[i] = r == 0 ? 0.0f : r == 1 ? -0.0f : (float)v;
    }
}

typedef struct out {
    mmg_cplx y[NBLK];
    int t[NBLK];
    size_t bad;
    mmg_frontend fe; /* final state */
} out;

static void *table_for(int n)
{
    void *t = aligned_alloc(16, (mmg_frontend_table_bytes(n) + 15u) & ~(size_t)15u);
    assert_non_null(t);
    return t;
}

static void init(mmg_frontend *fe, int n, const prof *p, double *tab)
{
    mmg_u128 inc;
    assert_int_equal(mmg_nco_increment(p->fd, p->fs, &inc), 0);
    mmg_frontend_init(fe, n, inc, p->phid, tab);
}

/* path 0: one block at a time through run + block_end */
static void run_scalar(out *o, int n, const prof *p, double *tab, const float *xf, const double *xd)
{
    int b;
    init(&o->fe, n, p, tab);
    o->bad = 0;
    for (b = 0; b < NBLK; b++) {
        o->bad += xf ? mmg_frontend_run_f32(&o->fe, xf + (size_t)b * (size_t)n, (size_t)n)
                     : mmg_frontend_run_f64(&o->fe, xd + (size_t)b * (size_t)n, (size_t)n);
        o->y[b] = mmg_frontend_block_end(&o->fe, &o->t[b]);
    }
}

/* path 1: random chunks across block boundaries (sample path only) */
static void run_chunks(out *o, int n, const prof *p, double *tab, const float *xf, const double *xd)
{
    size_t total = (size_t)NBLK * (size_t)n, i = 0;
    int b = 0;
    init(&o->fe, n, p, tab);
    o->bad = 0;
    while (i < total) {
        size_t k = 1 + next() % (size_t)(n + 3), room = (size_t)(n - o->fe.j);
        if (k > room)
            k = room;
        o->bad += xf ? mmg_frontend_run_f32(&o->fe, xf + i, k) : mmg_frontend_run_f64(&o->fe, xd + i, k);
        i += k;
        if (o->fe.j == n) {
            o->y[b] = mmg_frontend_block_end(&o->fe, &o->t[b]);
            b++;
        }
    }
    assert_int_equal(b, NBLK);
}

/* path 2: whole blocks in batches of random size, fast loop vec = 0 or 1 */
static void run_blocks(out *o, int n, const prof *p, double *tab, const float *xf, const double *xd,
                       int vec)
{
    int b = 0;
    init(&o->fe, n, p, tab);
    o->fe.vec = (unsigned char)vec;
    o->bad = 0;
    while (b < NBLK) {
        size_t nb = 1 + next() % 5;
        if (nb > (size_t)(NBLK - b))
            nb = (size_t)(NBLK - b);
        o->bad += xf ? mmg_frontend_blocks_f32(&o->fe, xf + (size_t)b * (size_t)n, nb, o->y + b, o->t + b)
                     : mmg_frontend_blocks_f64(&o->fe, xd + (size_t)b * (size_t)n, nb, o->y + b, o->t + b);
        b += (int)nb;
    }
}

static void same(const out *a, const out *b, const char *what, int n)
{
    int k;
    if (memcmp(a->y, b->y, sizeof(a->y)) != 0 || memcmp(a->t, b->t, sizeof(a->t)) != 0) {
        for (k = 0; k < NBLK; k++)
            if (memcmp(&a->y[k], &b->y[k], sizeof(a->y[k])) != 0 || a->t[k] != b->t[k])
                break;
        print_error("%s, N = %d: block %d differs: %.17g %.17g vs %.17g %.17g\n", what, n, k,
                    a->y[k].re, a->y[k].im, b->y[k].re, b->y[k].im);
        fail();
    }
    assert_int_equal(a->bad, b->bad);
    /* the state the next block starts from */
    assert_memory_equal(&a->fe.pend1, &b->fe.pend1, sizeof(mmg_cplx));
    assert_memory_equal(&a->fe.pend2, &b->fe.pend2, sizeof(mmg_cplx));
    assert_memory_equal(&a->fe.anchor, &b->fe.anchor, sizeof(mmg_cplx));
    assert_memory_equal(a->fe.acc, b->fe.acc, sizeof(a->fe.acc));
    assert_int_equal(a->fe.block, b->fe.block);
    assert_int_equal(a->fe.taint, b->fe.taint);
}

/* every path, f32 and f64, against path 0 on f32 */
static void all_paths(int n, const prof *p, const float *xf, const double *xd, int have_avx2)
{
    static out ref, o;
    double *tab = table_for(n);
    run_scalar(&ref, n, p, tab, xf, NULL);
    run_scalar(&o, n, p, tab, NULL, xd);
    same(&ref, &o, "f64 per sample", n);
    run_chunks(&o, n, p, tab, xf, NULL);
    same(&ref, &o, "f32 chunks", n);
    run_chunks(&o, n, p, tab, NULL, xd);
    same(&ref, &o, "f64 chunks", n);
    run_blocks(&o, n, p, tab, xf, NULL, 0);
    same(&ref, &o, "f32 blocks (portable)", n);
    run_blocks(&o, n, p, tab, NULL, xd, 0);
    same(&ref, &o, "f64 blocks (portable)", n);
    if (have_avx2) {
        run_blocks(&o, n, p, tab, xf, NULL, 1);
        same(&ref, &o, "f32 blocks (AVX2)", n);
        run_blocks(&o, n, p, tab, NULL, xd, 1);
        same(&ref, &o, "f64 blocks (AVX2)", n);
    }
    free(tab);
}

static int avx2_available(void)
{
    mmg_frontend fe;
    double *tab = table_for(4);
    mmg_u128 inc;
    mmg_nco_increment(1.0, 8.0, &inc);
    mmg_frontend_init(&fe, 4, inc, 0.0, tab);
    free(tab);
    return fe.vec;
}

static float xf[NBLK * NMAX];
static double xd[NBLK * NMAX];

static void widen(size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        xd[i] = (double)xf[i];
}

static void clean_streams(void **st)
{
    int have = avx2_available();
    size_t p, s;
    (void)st;
    print_message("AVX2 build in use: %s\n", have ? "yes" : "no (portable loop only)");
    for (p = 0; p < sizeof(profiles) / sizeof(profiles[0]); p++)
        for (s = 0; s < sizeof(sizes) / sizeof(sizes[0]); s++) {
            int n = sizes[s];
            fill(xf, (size_t)NBLK * (size_t)n, profiles[p].fd, profiles[p].fs);
            widen((size_t)NBLK * (size_t)n);
            all_paths(n, &profiles[p], xf, xd, have);
        }
}

/* NaN, ±Inf, out of range (3e38f; 1e31 as double), exactly ±1e30 (in
 * range), and a block of 9e29 whose |x| sum passes 1e30 (valid samples:
 * the fast loop hands the block to the scalar path) */
static void rejected_and_range(void **st)
{
    int have = avx2_available(), n, pass;
    (void)st;
    for (pass = 0; pass < 2; pass++) {
        for (n = 4; n <= 64; n += (n < 12 ? 1 : 19)) {
            size_t total = (size_t)NBLK * (size_t)n, i;
            fill(xf, total, 2000.0, 100000.0);
            for (i = 0; i < 12; i++) {
                size_t at = (size_t)(next() % total);
                xf[at] = i % 5 == 0 ? NAN : i % 5 == 1 ? INFINITY : i % 5 == 2 ? -INFINITY
                       : i % 5 == 3 ? 3e38f : (i & 1 ? 1e30f : -1e30f);
            }
            for (i = 0; i < (size_t)n; i++)
                xf[(size_t)(NBLK / 2) * (size_t)n + i] = 9e29f;
            widen(total);
            if (pass) /* a double out of range that no float is */
                xd[total / 3] = 1e31, xf[total / 3] = NAN;
            if (!pass)
                all_paths(n, &profiles[1], xf, xd, have);
            else {
                /* 1e31 vs NaN: both rejected, same bits */
                static out a, b;
                double *tab = table_for(n);
                run_scalar(&a, n, &profiles[0], tab, xf, NULL);
                run_blocks(&b, n, &profiles[0], tab, NULL, xd, have);
                same(&a, &b, "f64 1e31 vs f32 NaN", n);
                free(tab);
            }
        }
    }
    {
        /* counts and taint: every rejected sample is counted once, and
         * marks its block and the two after it */
        static out a;
        double *tab = table_for(50);
        size_t total = (size_t)NBLK * 50u;
        fill(xf, total, 2000.0, 100000.0);
        xf[50 * 10 + 3] = NAN;
        xf[50 * 10 + 9] = INFINITY;
        xf[50 * 30] = 3e38f;
        widen(total);
        run_blocks(&a, 50, &profiles[0], tab, xf, NULL, have);
        assert_int_equal(a.bad, 3);
        assert_int_equal(a.t[9], 0);
        assert_true(a.t[10] && a.t[11] && a.t[12]);
        assert_int_equal(a.t[13], 0);
        assert_true(a.t[30] && a.t[31] && a.t[32]);
        free(tab);
    }
}

/* Subnormal doubles are taken as 0: the same bits as zeros there, on
 * every path (and no float is a subnormal double). */
static void subnormal_doubles(void **st)
{
    static double xz[NBLK * NMAX];
    static out a, b;
    /* up to 256 samples a block takes the fast loop on a flushed copy;
     * beyond, the per-sample path */
    static const int ns[] = {4, 5, 6, 7, 8, 9, 13, 37, 50, 101, 256, 257, 300};
    int have = avx2_available(), vec;
    size_t q;
    (void)st;
    for (q = 0; q < sizeof(ns) / sizeof(ns[0]); q++) {
        int n = ns[q];
        size_t total = (size_t)NBLK * (size_t)n, i;
        double *tab = table_for(n);
        fill(xf, total, 2100.7, 96000.0);
        widen(total);
        memcpy(xz, xd, total * sizeof(double));
        for (i = 0; i < total; i += 1 + next() % 7) {
            double v = (next() & 1 ? 1.0 : -1.0) * 0x1p-1074 * (double)(1 + next() % 100000);
            xd[i] = i % 97 == 0 ? 0x1p-1022 * 0.999 : v; /* just below DBL_MIN too */
            xz[i] = 0.0;
        }
        for (i = (size_t)n; i < 2u * (size_t)n; i++) /* a whole block of them */
            xd[i] = 1e-310, xz[i] = 0.0;
        run_scalar(&a, n, &profiles[1], tab, NULL, xz);
        run_scalar(&b, n, &profiles[1], tab, NULL, xd);
        same(&a, &b, "subnormal -> 0 (per sample)", n);
        run_chunks(&b, n, &profiles[1], tab, NULL, xd);
        same(&a, &b, "subnormal -> 0 (chunks)", n);
        for (vec = 0; vec <= have; vec++) {
            run_blocks(&b, n, &profiles[1], tab, NULL, xd, vec);
            same(&a, &b, vec ? "subnormal -> 0 (AVX2)" : "subnormal -> 0 (portable)", n);
        }
        free(tab);
    }
}

/* The fold of the lane integrators is the exact CIC3 demodulation: y_b
 * against the direct convolution Σ_i h_i·2·x·e^{−iθ} / N³ in long double,
 * θ from the library's exact NCO phase. */
static void exact_cic3(void **st)
{
    static const int ns[] = {4, 7, 37, 50, 101, 512};
    size_t s;
    (void)st;
    for (s = 0; s < sizeof(ns) / sizeof(ns[0]); s++) {
        int n = ns[s], b, i;
        const prof *p = &profiles[1];
        size_t total = (size_t)NBLK * (size_t)n;
        static out o;
        mmg_u128 inc;
        double *tab = table_for(n), scale = 0.0;
        long double n3 = (long double)n * n * n;
        fill(xf, total, p->fd, p->fs);
        run_blocks(&o, n, p, tab, xf, NULL, avx2_available());
        mmg_nco_increment(p->fd, p->fs, &inc);
        for (i = 0; i < 3 * n - 2; i++)
            scale += mmg_cic3_tap(n, i) / (double)n3;
        for (b = 2; b < NBLK; b++) {
            long double re = 0.0L, im = 0.0L;
            int64_t last = (int64_t)b * n + n - 1;
            for (i = 0; i <= 3 * n - 3; i++) {
                int64_t k = last - i;
                double th = mmg_nco_angle(mmg_nco_phase_at(inc, (uint64_t)k)) + p->phid;
                long double w = 2.0L * (long double)mmg_cic3_tap(n, i) / n3 * (long double)xf[k];
                re += w * cosl((long double)th);
                im -= w * sinl((long double)th);
            }
            /* |x| <= 0.5: the terms sum to at most 2·0.5 = 1 in magnitude */
            CHECK_CLOSE(o.y[b].re, (double)re, 1e-14);
            CHECK_CLOSE(o.y[b].im, (double)im, 1e-14);
        }
        CHECK_CLOSE(scale, 1.0, 1e-12);
        free(tab);
    }
}

/* the table holds the phasor for j < N and zeros up to the group end */
static void table_layout(void **st)
{
    int n;
    (void)st;
    for (n = 1; n <= 13; n++) {
        int len = 4 * ((n + 3) / 4), j;
        mmg_frontend fe;
        mmg_u128 inc;
        double *tab = table_for(n);
        assert_int_equal(mmg_frontend_table_bytes(n), 2u * (size_t)len * sizeof(double));
        mmg_nco_increment(2100.7, 96000.0, &inc);
        mmg_frontend_init(&fe, n, inc, 0.0, tab);
        assert_ptr_equal(fe.pc, tab);
        assert_ptr_equal(fe.ps, tab + len);
        for (j = 0; j < len; j++) {
            if (j < n) {
                double th = mmg_nco_angle(mmg_nco_phase_at(inc, (uint64_t)j));
                CHECK_CLOSE(fe.pc[j], cos(th), 0.0);
                CHECK_CLOSE(fe.ps[j], -sin(th), 0.0);
            } else {
                CHECK_CLOSE(fe.pc[j], 0.0, 0.0);
                CHECK_CLOSE(fe.ps[j], 0.0, 0.0);
            }
        }
        free(tab);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_layout),
        cmocka_unit_test(clean_streams),
        cmocka_unit_test(rejected_and_range),
        cmocka_unit_test(subnormal_doubles),
        cmocka_unit_test(exact_cic3),
    };
    return cmocka_run_group_tests_name("frontend_fast", tests, NULL, NULL);
}
