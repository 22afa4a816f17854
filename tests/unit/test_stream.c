/* Streaming semantics of the public API (linked statically so that
 * -Wl,--wrap can count allocations made by the library). */
#include <stdlib.h>
#include <string.h>

#include "mmg/mmg.h"
#include "stream_io.h"
#include "testutil.h"

/* ---- allocation counting (see meson.build: --wrap=malloc,...) ---------- */
void *__real_malloc(size_t n);
void *__real_calloc(size_t a, size_t b);
void *__real_realloc(void *p, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t a, size_t b);
void *__wrap_realloc(void *p, size_t n);
static long g_allocs;
void *__wrap_malloc(size_t n)
{
    g_allocs++;
    return __real_malloc(n);
}
void *__wrap_calloc(size_t a, size_t b)
{
    g_allocs++;
    return __real_calloc(a, b);
}
void *__wrap_realloc(void *p, size_t n)
{
    g_allocs++;
    return __real_realloc(p, n);
}

static int g_argc;
static char **g_argv;
static stream_info g_info;
static stream_data g_data;
static double *g_f64; /* the same samples, as doubles */

static int setup(void **st)
{
    const char *path = stream_path(g_argc, g_argv, "short");
    uint64_t i;
    (void)st;
    if (!path || stream_read(path, &g_info, &g_data) != 0 || !g_data.f32)
        return -1;
    g_f64 = __real_malloc((size_t)g_info.n * sizeof(double));
    for (i = 0; i < g_info.n; i++)
        g_f64[i] = (double)g_data.f32[i];
    return 0;
}

static int teardown(void **st)
{
    (void)st;
    stream_free(&g_data);
    free(g_f64);
    return 0;
}

static mmg *make(void)
{
    mmg *h;
    assert_int_equal(mmg_create(&g_info.p.dev, &h), MMG_OK);
    return h;
}

static void get(const mmg *h, mmg_azimuth *az)
{
    memset(az, 0, sizeof(*az));
    az->struct_size = sizeof(*az);
    assert_int_equal(mmg_get_azimuth(h, az), MMG_OK);
}

/* Feed [from, to) in chunks: size c, or pseudo-random sizes if c == 0. */
static void feed(mmg *h, const float *x, size_t from, size_t to, size_t c, uint64_t *rng)
{
    size_t i = from;
    while (i < to) {
        size_t k = c;
        if (!k) {
            *rng ^= *rng << 13, *rng ^= *rng >> 7, *rng ^= *rng << 17;
            k = 1 + (size_t)(*rng % 300);
        }
        if (k > to - i)
            k = to - i;
        assert_int_equal(mmg_feed_samples(h, x + i, k), MMG_OK);
        i += k;
    }
}

/* Bit-identical results for any chunking, f32 or f64, with a position
 * change and an attitude change at arbitrary sample boundaries. */
static void chunking_invariance(void **st)
{
    static const size_t chunks[] = {1, 7, 50, 777, 4096, 0};
    size_t n = (size_t)g_info.n, cut = n / 2 + 13, k;
    mmg_azimuth ref, az;
    mmg *h;
    uint64_t rng = 5;
    (void)st;
    h = make();
    assert_int_equal(mmg_feed_samples(h, g_data.f32, cut), MMG_OK);
    mmg_set_position(h, 0.25);
    mmg_set_attitude(h, 0.01, -0.02);
    assert_int_equal(mmg_feed_samples(h, g_data.f32 + cut, n - cut), MMG_OK);
    get(h, &ref);
    mmg_destroy(h);
    assert_int_equal(ref.samples, n);
    for (k = 0; k < sizeof(chunks) / sizeof(chunks[0]); k++) {
        h = make();
        feed(h, g_data.f32, 0, cut, chunks[k], &rng);
        mmg_set_position(h, 0.25);
        mmg_set_attitude(h, 0.01, -0.02);
        feed(h, g_data.f32, cut, n, chunks[k], &rng);
        get(h, &az);
        assert_memory_equal(&az, &ref, sizeof(az));
        mmg_destroy(h);
    }
    /* double input of the same values */
    h = make();
    assert_int_equal(mmg_feed_samples_f64(h, g_f64, cut), MMG_OK);
    mmg_set_position(h, 0.25);
    mmg_set_attitude(h, 0.01, -0.02);
    for (k = cut; k < n; k += 333)
        mmg_feed_samples_f64(h, g_f64 + k, k + 333 <= n ? 333 : n - k);
    get(h, &az);
    assert_memory_equal(&az, &ref, sizeof(az));
    mmg_destroy(h);
}

/* Non-finite and out-of-range samples are counted, flagged and treated as
 * missing: the clock advances, the estimate stays finite and unbiased. */
static void non_finite_samples(void **st)
{
    size_t n = (size_t)g_info.n, i;
    float *x = malloc(n * sizeof(float));
    mmg_azimuth clean, az;
    mmg *h;
    unsigned long long injected = 0;
    uint64_t r = 77;
    (void)st;
    h = make();
    mmg_feed_samples(h, g_data.f32, n);
    get(h, &clean);
    mmg_destroy(h);
    memcpy(x, g_data.f32, n * sizeof(float));
    for (i = 0; i < 200; i++) { /* scattered NaN, ±Inf, huge */
        size_t at;
        r ^= r << 13, r ^= r >> 7, r ^= r << 17;
        at = (size_t)(r % n);
        if (isfinite(x[at]) && fabsf(x[at]) < 1e30f) {
            x[at] = i % 4 == 0 ? NAN : i % 4 == 1 ? INFINITY : i % 4 == 2 ? -INFINITY : 3e38f;
            injected++;
        }
    }
    for (i = 300000; i < 301000; i++) /* a 10 ms NaN run */
        if (isfinite(x[i]) && fabsf(x[i]) < 1e30f) {
            x[i] = NAN;
            injected++;
        }
    h = make();
    for (i = 0; i < n; i += 1001)
        mmg_feed_samples(h, x + i, i + 1001 <= n ? 1001 : n - i);
    get(h, &az);
    assert_int_equal(az.rejected, injected);
    assert_int_equal(az.samples, n);
    assert_true(az.flags & MMG_FLAG_REJECTED);
    assert_true(isfinite(az.azimuth_rad) && isfinite(az.sigma_rad));
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, g_info.p.heading)), 3.0 * az.sigma_rad);
    /* each lost sample excludes the 3 CIC outputs whose window holds it, and
     * the 10 ms run excludes a filter settling time (0.67 s) after it:
     * about 20 % of this 6 s stream. The estimate stays consistent with the
     * clean one, and its σ grows accordingly (it is not faked). */
    CHECK_LE(fabs(angle_diff(az.azimuth_rad, clean.azimuth_rad)), 2.0 * az.sigma_rad);
    CHECK_LE(clean.sigma_rad * 1.02, az.sigma_rad);
    CHECK_LE((double)clean.used * 0.7, (double)az.used);
    CHECK_LE((double)az.used, (double)clean.used * 0.9);
    mmg_destroy(h);
    /* an all-NaN stream: no estimate, no crash */
    for (i = 0; i < n; i++)
        x[i] = NAN;
    h = make();
    mmg_feed_samples(h, x, n);
    get(h, &az);
    assert_int_equal(az.state, MMG_STATE_SETTLING);
    assert_true(isnan(az.azimuth_rad));
    assert_int_equal(az.rejected, n);
    mmg_destroy(h);
    free(x);
}

/* Regression (found by the Python/Rust bindings' tests): whole blocks of
 * non-finite samples must be counted for double input as for float input,
 * whatever path (scalar or block) the front end takes. */
static void nan_blocks_are_counted_f32_and_f64(void **st)
{
    static const size_t runs[] = {1, 49, 50, 51, 1000, 12345};
    size_t k, i;
    (void)st;
    for (k = 0; k < sizeof(runs) / sizeof(runs[0]); k++) {
        size_t n = runs[k];
        double *d = malloc((n + 100) * sizeof(double));
        float *f = malloc((n + 100) * sizeof(float));
        mmg_azimuth a32, a64;
        mmg *h32 = make(), *h64 = make();
        for (i = 0; i < n + 100; i++) {
            int bad = i >= 37 && i < 37 + n;
            d[i] = bad ? (i % 3 ? (double)NAN : (i % 2 ? (double)INFINITY : 1e300)) : g_f64[i];
            f[i] = bad ? (i % 3 ? NAN : INFINITY) : g_data.f32[i];
        }
        mmg_feed_samples_f64(h64, d, n + 100);
        mmg_feed_samples(h32, f, n + 100);
        get(h64, &a64);
        get(h32, &a32);
        assert_int_equal(a64.rejected, n);
        assert_int_equal(a32.rejected, n);
        assert_int_equal(a64.samples, n + 100);
        mmg_destroy(h32);
        mmg_destroy(h64);
        free(d);
        free(f);
    }
}

/* After reset a handle behaves exactly like a fresh one. */
static void reset_equivalence(void **st)
{
    size_t n = (size_t)g_info.n;
    mmg_azimuth fresh, again;
    mmg *h;
    (void)st;
    h = make();
    mmg_feed_samples(h, g_data.f32, n);
    get(h, &fresh);
    mmg_feed_samples(h, g_data.f32, n / 3);
    mmg_set_position(h, 1.0);
    mmg_set_attitude(h, 0.1, 0.1);
    mmg_feed_samples(h, g_data.f32, n / 3);
    assert_int_equal(mmg_reset(h), MMG_OK);
    mmg_feed_samples(h, g_data.f32, n);
    get(h, &again);
    assert_memory_equal(&fresh, &again, sizeof(fresh));
    assert_int_equal(mmg_reset(NULL), MMG_E_NULL);
    mmg_destroy(h);
}

/* A handle in caller memory gives the same bits as a heap handle, and
 * nothing allocates after create: feed, position, attitude, estimate,
 * reset, output reading. */
static void caller_memory_and_no_allocation(void **st)
{
    size_t n = (size_t)g_info.n, fp;
    mmg_config c = g_info.p.dev;
    mmg_azimuth heap_az, mem_az;
    mmg *h;
    void *buf;
    mmg_output outs[16];
    size_t got;
    (void)st;
    h = make();
    mmg_feed_samples(h, g_data.f32, n);
    get(h, &heap_az);
    mmg_destroy(h);

    c.output_ring = 64;
    fp = mmg_footprint(&c);
    buf = aligned_alloc(MMG_ALIGNMENT, fp);
    g_allocs = 0;
    assert_int_equal(mmg_create_in(buf, fp, &c, &h), MMG_OK);
    mmg_feed_samples(h, g_data.f32, n / 2);
    mmg_feed_samples_f64(h, g_f64 + n / 2, 10);
    mmg_feed_samples(h, g_data.f32 + n / 2 + 10, n - n / 2 - 10);
    get(h, &mem_az);
    mmg_read_output(h, outs, 16, &got);
    mmg_set_position(h, 0.5);
    mmg_set_attitude(h, 0.01, 0.02);
    mmg_feed_samples(h, g_data.f32, 1000);
    get(h, &mem_az);
    mmg_reset(h);
    mmg_feed_samples(h, g_data.f32, n);
    get(h, &mem_az);
    assert_int_equal(g_allocs, 0);
    /* the ring does not change the estimate */
    assert_memory_equal(&heap_az, &mem_az, sizeof(mem_az));
    free(buf);
}

/* Every rejected call leaves the handle byte-for-byte unchanged. */
static void errors_change_nothing(void **st)
{
    mmg_config c = g_info.p.dev;
    size_t fp = mmg_footprint(&c);
    unsigned char *buf = aligned_alloc(MMG_ALIGNMENT, fp), *snap = malloc(fp);
    mmg *h;
    mmg_azimuth az;
    unsigned char junk[300];
    size_t got;
    int k;
    (void)st;
    assert_int_equal(mmg_create_in(buf, fp, &c, &h), MMG_OK);
    for (k = 0; k < 8; k++) { /* eight positions with data: every slot taken */
        if (k)
            assert_int_equal(mmg_set_position(h, 0.1 * k), MMG_OK);
        mmg_feed_samples(h, g_data.f32, 200000);
    }
    assert_int_equal(mmg_set_position(h, 0.0), MMG_OK); /* revisit: the eighth record closes */
    memcpy(snap, buf, fp);
    assert_int_equal(mmg_feed_samples(h, NULL, 5), MMG_E_NULL);
    assert_int_equal(mmg_feed_samples_f64(h, NULL, 5), MMG_E_NULL);
    assert_int_equal(mmg_feed_samples(NULL, g_data.f32, 5), MMG_E_NULL);
    assert_int_equal(mmg_feed_samples(h, NULL, 0), MMG_OK);
    assert_int_equal(mmg_set_position(h, (double)NAN), MMG_E_RANGE);
    assert_int_equal(mmg_set_position(h, 1e4), MMG_E_RANGE);
    assert_int_equal(mmg_set_position(h, 2.5), MMG_E_POSITIONS); /* a ninth distinct angle */
    assert_int_equal(mmg_set_position(NULL, 0.0), MMG_E_NULL);
    assert_int_equal(mmg_set_attitude(h, 0.1, 0.0), MMG_E_POSITIONS); /* would be a ninth */
    assert_int_equal(mmg_set_attitude(h, 2.0, 0.0), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(h, 0.0, (double)NAN), MMG_E_RANGE);
    assert_int_equal(mmg_set_attitude(NULL, 0.0, 0.0), MMG_E_NULL);
    az.struct_size = 1;
    assert_int_equal(mmg_get_azimuth(h, &az), MMG_E_STRUCT_SIZE);
    assert_int_equal(mmg_get_azimuth(h, NULL), MMG_E_NULL);
    assert_int_equal(mmg_get_azimuth(NULL, &az), MMG_E_NULL);
    memset(junk, 0x5a, sizeof(junk));
    assert_int_equal(mmg_load_calibration(h, junk, sizeof(junk)), MMG_E_CAL_MAGIC);
    assert_int_equal(mmg_load_calibration(h, NULL, 10), MMG_E_NULL);
    assert_int_equal(mmg_load_calibration(h, junk, 3), MMG_E_CAL_TRUNCATED);
    assert_int_equal(mmg_set_temperature(h, 20.0), MMG_E_NO_CALIBRATION);
    assert_int_equal(mmg_set_temperature(h, (double)NAN), MMG_E_RANGE);
    assert_int_equal(mmg_read_output(h, NULL, 3, &got), MMG_E_NULL);
    assert_int_equal(mmg_read_output(h, NULL, 0, NULL), MMG_E_NULL);
    assert_memory_equal(buf, snap, fp);
    /* revisiting a known angle is fine */
    assert_int_equal(mmg_set_position(h, 0.3), MMG_OK);
    free(buf);
    free(snap);
}

/* SETTLING → ESTIMATING/CONVERGED; position settling is flagged; the
 * output ring carries the decimated z at f_s/N. */
static void states_and_outputs(void **st)
{
    mmg_config c = g_info.p.dev;
    mmg *h;
    mmg_azimuth az;
    mmg_output o[8];
    size_t got, k;
    (void)st;
    c.output_ring = 8;
    assert_int_equal(mmg_create(&c, &h), MMG_OK);
    get(h, &az);
    assert_int_equal(az.state, MMG_STATE_SETTLING);
    assert_true(isnan(az.azimuth_rad));
    assert_true(isinf(az.sigma_rad));
    assert_true(az.flags & MMG_FLAG_POSITION_SETTLING);
    assert_true(az.settle_remaining_s > 0.5 && az.settle_remaining_s < 2.0);
    mmg_feed_samples(h, g_data.f32, 50000); /* 0.5 s: still settling */
    get(h, &az);
    assert_int_equal(az.state, MMG_STATE_SETTLING);
    mmg_feed_samples(h, g_data.f32 + 50000, (size_t)g_info.n - 50000);
    get(h, &az);
    assert_int_not_equal(az.state, MMG_STATE_SETTLING);
    assert_false(az.flags & MMG_FLAG_POSITION_SETTLING);
    CHECK_CLOSE(az.elapsed_s, (double)g_info.n / c.sample_rate_hz, 1e-12);
    assert_int_equal(mmg_read_output(h, o, 8, &got), MMG_OK);
    assert_int_equal(got, 8);
    for (k = 1; k < got; k++)
        CHECK_CLOSE(o[k].t_s - o[k - 1].t_s, 50.0 / c.sample_rate_hz, 1e-12);
    assert_true(mmg_output_dropped(h) > 0);
    assert_int_equal(mmg_read_output(h, o, 8, &got), MMG_OK);
    assert_int_equal(got, 0);
    mmg_set_position(h, 1.5707963267948966);
    get(h, &az);
    assert_true(az.flags & MMG_FLAG_POSITION_SETTLING);
    /* the finished position still gives an azimuth while the new one settles */
    assert_int_not_equal(az.state, MMG_STATE_SETTLING);
    mmg_destroy(h);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(chunking_invariance),
        cmocka_unit_test(non_finite_samples),
        cmocka_unit_test(nan_blocks_are_counted_f32_and_f64),
        cmocka_unit_test(reset_equivalence),
        cmocka_unit_test(caller_memory_and_no_allocation),
        cmocka_unit_test(errors_change_nothing),
        cmocka_unit_test(states_and_outputs),
    };
    g_argc = argc;
    g_argv = argv;
    return cmocka_run_group_tests_name("stream", tests, setup, teardown);
}
