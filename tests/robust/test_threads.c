/* Threads: four threads, each with its own handle, feed the same stream
 * concurrently (different chunkings, positions, attitudes, a shared
 * calibration table) and must give exactly the bits of the serial run.
 * Then four threads read one shared handle with mmg_get_azimuth (a pure
 * reader, mmg.h), and four threads run the libmmg-cal solvers. Built
 * normally it checks determinism; under ThreadSanitizer
 * (tools/ci/50-tsan.sh) any data race in the library fails the test
 * (TSan exits non-zero). */
#define _POSIX_C_SOURCE 200809L /* pthread barriers, sched_yield */
#include <pthread.h>
#include <sched.h>
#include <stdlib.h>
#include <string.h>

#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "stream_io.h"
#include "testutil.h"

#define NTHREADS 4
#define NSNAP 12 /* azimuth snapshots per job */

static stream_info g_info;
static stream_data g_data;
static unsigned char *g_table;
static size_t g_table_len;
static pthread_barrier_t g_barrier;

typedef struct job {
    int id;
    mmg_azimuth snap[NSNAP];
    mmg_cal_response resp;
    unsigned char table[1024];
    size_t table_len;
    int rc; /* first failing return code, or 0 */
} job;

static void note(job *j, int rc)
{
    if (rc != MMG_OK && j->rc == 0)
        j->rc = rc;
}

/* Job j: chunk sizes, a position change at 40 % with an attitude for odd
 * j, a calibration table (read-only, shared by all handles) for j = 3. */
static void run_job(job *j)
{
    static const size_t chunk[NTHREADS] = {1, 97, 4096, 0};
    size_t n = (size_t)g_info.n, i = 0, cut = n * 2 / 5, next_snap = n / NSNAP;
    uint64_t rng = (uint64_t)j->id + 1u;
    int s = 0;
    unsigned calls = 0;
    mmg *h;
    double *tmp = malloc(4096 * sizeof(double));
    note(j, mmg_create(&g_info.p.dev, &h));
    if (j->rc) {
        free(tmp);
        return;
    }
    if (j->id == 3)
        note(j, mmg_load_calibration(h, g_table, g_table_len));
    while (i < n) {
        size_t k = chunk[j->id];
        if (!k) {
            rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
            k = 1 + (size_t)(rng % 4000);
        }
        if (i < cut && i + k > cut)
            k = cut - i;
        if (k > n - i)
            k = n - i;
        if (i + k > next_snap && next_snap > i)
            k = next_snap - i;
        if (j->id == 2) { /* the same values as doubles */
            size_t q;
            for (q = 0; q < k; q++)
                tmp[q] = (double)g_data.f32[i + q];
            note(j, mmg_feed_samples_f64(h, tmp, k));
        } else {
            note(j, mmg_feed_samples(h, g_data.f32 + i, k));
        }
        i += k;
        /* TSan (clang 14, runtime v3) resets its shadow state every few
         * thousand events and only sees a race whose two accesses fall
         * between two resets; on a loaded machine a thread may run a whole
         * time slice alone. Yielding interleaves the threads finely: an
         * injected global counter in lib/ was then reported in 10 of 10
         * runs (without: 4 of 10). */
        if (++calls % 16u == 0)
            sched_yield();
        if (i == cut) {
            note(j, mmg_set_position(h, 0.5 * (double)(j->id + 1)));
            if (j->id & 1)
                note(j, mmg_set_attitude(h, 0.01 * (double)j->id, -0.02));
            if (j->id == 3)
                note(j, mmg_set_temperature(h, 30.0));
        }
        if (i == next_snap && s < NSNAP) {
            memset(&j->snap[s], 0, sizeof(j->snap[s]));
            j->snap[s].struct_size = sizeof(j->snap[s]);
            note(j, mmg_get_azimuth(h, &j->snap[s]));
            s++;
            next_snap += n / NSNAP;
        }
    }
    mmg_destroy(h);
    free(tmp);
    /* libmmg-cal: the exact solver and the table builder */
    {
        mmg_config c = g_info.p.dev;
        mmg_cal_model m;
        c.sense_freq_hz += 0.1 * (double)j->id;
        memset(&j->resp, 0, sizeof(j->resp));
        j->resp.struct_size = sizeof(j->resp);
        note(j, mmg_cal_steady(&c, &j->resp));
        note(j, mmg_cal_model_init(&c, &m));
        m.grid = 3;
        m.q[1] = -0.5 * (double)j->id;
        note(j, mmg_cal_table_build(&c, &m, j->table, sizeof(j->table), &j->table_len));
    }
}

static void *thread_main(void *arg)
{
    job *j = arg;
    pthread_barrier_wait(&g_barrier); /* start together: maximal overlap */
    run_job(j);
    return NULL;
}

typedef struct reader {
    const mmg *h;
    mmg_azimuth out[50];
} reader;

static void *reader_main(void *arg)
{
    reader *r = arg;
    int k;
    pthread_barrier_wait(&g_barrier);
    for (k = 0; k < 50; k++) {
        memset(&r->out[k], 0, sizeof(r->out[k]));
        r->out[k].struct_size = sizeof(r->out[k]);
        if (mmg_get_azimuth(r->h, &r->out[k]) != MMG_OK)
            r->out[k].struct_size = 0;
    }
    return NULL;
}

static int setup(void **st)
{
    (void)st;
    return 0;
}

static void concurrent_handles_match_serial(void **st)
{
    static job serial[NTHREADS], par[NTHREADS];
    pthread_t th[NTHREADS];
    int t, rep;
    (void)st;
    for (t = 0; t < NTHREADS; t++) {
        memset(&serial[t], 0, sizeof(serial[t]));
        serial[t].id = t;
        run_job(&serial[t]);
        assert_int_equal(serial[t].rc, 0);
    }
    printf("# serial: job 0 azimuth %.4f deg, state %d, %llu samples\n",
           serial[0].snap[NSNAP - 1].azimuth_rad / DEG, serial[0].snap[NSNAP - 1].state,
           serial[0].snap[NSNAP - 1].samples);
    assert_int_not_equal(serial[0].snap[NSNAP - 1].state, MMG_STATE_SETTLING);
    for (rep = 0; rep < 2; rep++) {
        assert_int_equal(pthread_barrier_init(&g_barrier, NULL, NTHREADS), 0);
        for (t = 0; t < NTHREADS; t++) {
            memset(&par[t], 0, sizeof(par[t]));
            par[t].id = t;
            assert_int_equal(pthread_create(&th[t], NULL, thread_main, &par[t]), 0);
        }
        for (t = 0; t < NTHREADS; t++)
            assert_int_equal(pthread_join(th[t], NULL), 0);
        pthread_barrier_destroy(&g_barrier);
        for (t = 0; t < NTHREADS; t++) {
            assert_int_equal(par[t].rc, 0);
            assert_memory_equal(par[t].snap, serial[t].snap, sizeof(serial[t].snap));
            assert_memory_equal(&par[t].resp, &serial[t].resp, sizeof(serial[t].resp));
            assert_int_equal(par[t].table_len, serial[t].table_len);
            assert_memory_equal(par[t].table, serial[t].table, serial[t].table_len);
        }
    }
}

/* mmg_get_azimuth only reads the handle: concurrent readers are allowed. */
static void concurrent_readers(void **st)
{
    static reader r[NTHREADS];
    pthread_t th[NTHREADS];
    mmg_azimuth ref;
    mmg *h;
    int t, k;
    (void)st;
    assert_int_equal(mmg_create(&g_info.p.dev, &h), MMG_OK);
    assert_int_equal(mmg_feed_samples(h, g_data.f32, (size_t)g_info.n), MMG_OK);
    memset(&ref, 0, sizeof(ref));
    ref.struct_size = sizeof(ref);
    assert_int_equal(mmg_get_azimuth(h, &ref), MMG_OK);
    assert_int_equal(pthread_barrier_init(&g_barrier, NULL, NTHREADS), 0);
    for (t = 0; t < NTHREADS; t++) {
        r[t].h = h;
        assert_int_equal(pthread_create(&th[t], NULL, reader_main, &r[t]), 0);
    }
    for (t = 0; t < NTHREADS; t++)
        assert_int_equal(pthread_join(th[t], NULL), 0);
    pthread_barrier_destroy(&g_barrier);
    for (t = 0; t < NTHREADS; t++)
        for (k = 0; k < 50; k++)
            assert_memory_equal(&r[t].out[k], &ref, sizeof(ref));
    mmg_destroy(h);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(concurrent_handles_match_serial),
        cmocka_unit_test(concurrent_readers),
    };
    const char *path = stream_path(argc, argv, "short");
    mmg_cal_model m;
    int rc;
    if (!path || stream_read(path, &g_info, &g_data) != 0 || !g_data.f32) {
        fprintf(stderr, "test_threads: need the 'short' stream (float samples) as an argument\n");
        return 1;
    }
    /* the shared, read-only table of job 3 */
    if (mmg_cal_model_init(&g_info.p.dev, &m) != MMG_OK)
        return 1;
    m.t_min = 20.0;
    m.t_max = 40.0;
    m.grid = 5;
    m.f0_hz[1] = 0.01;
    if (mmg_cal_table_build(&g_info.p.dev, &m, NULL, 0, &g_table_len) != MMG_OK ||
        !(g_table = malloc(g_table_len)) ||
        mmg_cal_table_build(&g_info.p.dev, &m, g_table, g_table_len, &g_table_len) != MMG_OK)
        return 1;
    rc = cmocka_run_group_tests_name("threads", tests, setup, NULL);
    stream_free(&g_data);
    free(g_table);
    return rc;
}
