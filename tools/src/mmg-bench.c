/* mmg-bench: how fast, how small and how exact libmmg's signal chain is.
 *
 * Everything is measured in one run, on the machine at hand, as medians of
 * repeated runs after a warm-up, and the comparison chains run interleaved
 * with libmmg so that all see the same load of a shared machine:
 *   - mmg_feed_samples / mmg_feed_samples_f64 throughput, default profile
 *     (100 kHz, drive 2000 Hz) and a non-integer one (96 kHz, 2100.7 Hz);
 *   - the same against a naive double chain (per-sample sin/cos NCO,
 *     full-rate biquads, decimation) and liquid-dsp's chain (if built in);
 *   - mmg_create and mmg_cal_steady times, mmg_footprint(), libmmg's .text;
 *   - throughput on zeros and subnormal-range input against normal data;
 *   - demodulated coefficients against the naive chain, azimuth bits
 *     across chunkings;
 *   - the simulator's samples/s, and against GSL rk8pd (if built in).
 * --callgrind-mode runs a fixed workload for valgrind --tool=callgrind
 * (instruction counts are stable where timings are not). Usage: --help. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "core/internal.h"
#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "mmg/sim.h"

#ifndef MMG_BENCH_LIBMMG
#define MMG_BENCH_LIBMMG ""
#endif

#define CHUNK 4096
#define MAXRUNS 31

typedef struct opts {
    int json, callgrind, quick, runs, f64, profile2;
    long warmup;
    const char *lib;
} opts;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: mmg-bench [options]\n"
            "Measure libmmg's signal chain: throughput of mmg_feed_samples (float and double,\n"
            "two profiles) against a naive double chain and liquid-dsp, create/steady times,\n"
            "footprint, .text, subnormal-input slowdown, accuracy, simulator against GSL.\n"
            "  --json              machine-readable output (one JSON object)\n"
            "  --quick             short runs (a smoke test; timings are rough)\n"
            "  --runs N            timed runs per measurement, median reported (default 9, >= 7)\n"
            "  --lib PATH          libmmg shared object for the .text size (default: the build's)\n"
            "  --callgrind-mode    fixed workload for valgrind --tool=callgrind (see below)\n"
            "  --f64               callgrind mode: double input\n"
            "  --profile2          callgrind mode: the 96 kHz / 2100.7 Hz profile\n"
            "  --warmup SAMPLES    callgrind mode: samples fed before the measured part\n"
            "                      (default 2002944, 20 s; 0 measures from create)\n"
            "  --help              this text\n"
            "Callgrind: valgrind --tool=callgrind --toggle-collect=mmg_bench_measured \\\n"
            "             mmg-bench --callgrind-mode\n"
            "  then instructions/sample = Ir (printed by valgrind) / the measured sample count\n"
            "  printed by mmg-bench.\n");
}

static int parse(int argc, char **argv, opts *o)
{
    int i;
    memset(o, 0, sizeof(*o));
    o->runs = 9;
    o->warmup = 2002944;
    o->lib = MMG_BENCH_LIBMMG;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            exit(0);
        } else if (!strcmp(a, "--json"))
            o->json = 1;
        else if (!strcmp(a, "--quick"))
            o->quick = 1;
        else if (!strcmp(a, "--callgrind-mode"))
            o->callgrind = 1;
        else if (!strcmp(a, "--f64"))
            o->f64 = 1;
        else if (!strcmp(a, "--profile2"))
            o->profile2 = 1;
        else if ((!strcmp(a, "--runs") || !strcmp(a, "--lib") || !strcmp(a, "--warmup")) && i + 1 < argc) {
            const char *v = argv[++i];
            char *end = NULL;
            if (!strcmp(a, "--lib"))
                o->lib = v;
            else if (!strcmp(a, "--runs")) {
                o->runs = (int)strtol(v, &end, 10);
                if (*end || o->runs < 1 || o->runs > MAXRUNS) {
                    fprintf(stderr, "mmg-bench: --runs wants 1..%d\n", MAXRUNS);
                    return -1;
                }
            } else {
                o->warmup = strtol(v, &end, 10);
                if (*end || o->warmup < 0) {
                    fprintf(stderr, "mmg-bench: --warmup wants a sample count >= 0\n");
                    return -1;
                }
            }
        } else {
            fprintf(stderr, "mmg-bench: unknown option '%s' (see --help)\n", a);
            return -1;
        }
    }
    if (o->quick && o->runs > 3)
        o->runs = 3;
    return 0;
}

/* ---- data -------------------------------------------------------------- */

/* n samples of the simulator (eq. (7), pickoff noise 0.005) for a profile */
static float *make_signal(int profile2, size_t n, double **xd)
{
    mmg_sim_params p;
    mmg_sim *s;
    float *x = malloc(n * sizeof(float));
    size_t i;
    *xd = malloc(n * sizeof(double));
    if (!x || !*xd)
        return NULL;
    mmg_sim_params_init(&p);
    mb_profile(profile2, &p.device);
    p.heading_rad = 0.5;
    p.noise_sigma = 0.005;
    p.quadrature_rad_s = 10.0 * 7.2921150e-5;
    if (mmg_sim_create(&p, &s) == MMG_OK) {
        mmg_sim_generate_f32(s, x, n);
        mmg_sim_destroy(s);
    } else { /* no simulator: a plain tone with noise */
        uint64_t st = 1;
        for (i = 0; i < n; i++)
            x[i] = (float)(0.3 * cos(2.0 * 3.14159265358979323846 * p.device.drive_freq_hz /
                                     p.device.sample_rate_hz * (double)i) +
                           0.005 * (mb_uniform(&st) - 0.5));
    }
    for (i = 0; i < n; i++)
        (*xd)[i] = (double)x[i];
    return x;
}

static double feed_f32(mmg *h, const float *x, size_t n)
{
    double t0 = mb_now();
    size_t i;
    for (i = 0; i < n; i += CHUNK)
        mmg_feed_samples(h, x + i, n - i < CHUNK ? n - i : CHUNK);
    return mb_now() - t0;
}

static double feed_f64(mmg *h, const double *x, size_t n)
{
    double t0 = mb_now();
    size_t i;
    for (i = 0; i < n; i += CHUNK)
        mmg_feed_samples_f64(h, x + i, n - i < CHUNK ? n - i : CHUNK);
    return mb_now() - t0;
}

/* ---- callgrind mode ------------------------------------------------------ */

/* the measured part: valgrind --toggle-collect=mmg_bench_measured */
__attribute__((noinline)) void mmg_bench_measured(mmg *h, const float *xf, const double *xd, size_t n);
__attribute__((noinline)) void mmg_bench_measured(mmg *h, const float *xf, const double *xd, size_t n)
{
    size_t i;
    for (i = 0; i < n; i += CHUNK) {
        size_t k = n - i < CHUNK ? n - i : CHUNK;
        if (xf)
            mmg_feed_samples(h, xf + i, k);
        else
            mmg_feed_samples_f64(h, xd + i, k);
    }
}

static int callgrind_mode(const opts *o)
{
    const size_t measured = 2002944; /* 489 chunks of 4096: 20 s at 100 kHz */
    size_t warm = (size_t)o->warmup, i;
    mmg_config cfg;
    mmg *h;
    double *xd = NULL;
    float *xf = make_signal(o->profile2, warm + measured, &xd);
    mmg_azimuth az;
    if (!xf)
        return 1;
    mb_profile(o->profile2, &cfg);
    if (mmg_create(&cfg, &h) != MMG_OK)
        return 1;
    for (i = 0; i < warm; i += CHUNK) {
        size_t k = warm - i < CHUNK ? warm - i : CHUNK;
        if (o->f64)
            mmg_feed_samples_f64(h, xd + i, k);
        else
            mmg_feed_samples(h, xf + i, k);
    }
    mmg_bench_measured(h, o->f64 ? NULL : xf + warm, o->f64 ? xd + warm : NULL, measured);
    memset(&az, 0, sizeof(az));
    az.struct_size = sizeof(az);
    mmg_get_azimuth(h, &az);
    printf("callgrind-mode: profile %s, %s input, chunks of %d, %s loop\n",
           o->profile2 ? "96 kHz / 2100.7 Hz" : "default (100 kHz / 2000 Hz)", o->f64 ? "double" : "float",
           CHUNK, h->fe.vec ? "AVX2" : "portable");
    printf("callgrind-mode: warm-up %zu samples, measured %zu samples in mmg_bench_measured\n", warm,
           measured);
    printf("callgrind-mode: azimuth %.6f rad, %llu samples\n", az.azimuth_rad, az.samples);
    mmg_destroy(h);
    free(xf);
    free(xd);
    return 0;
}

/* ---- results ------------------------------------------------------------- */

typedef struct results {
    double lib[2][2];       /* [profile][f32, f64] M samples/s */
    double naive[2], liquid[2];
    double create_us, steady_us;
    size_t footprint[2];
    long text;
    double den_ratio[7], den_ns[7], den_worst;
    mb_accuracy acc[2];
    int acc_ok[2];
    int have_liquid, have_gsl, vec;
    mb_simgsl sg;
    double sim_rate;
    size_t nlib, nnaive, nliquid;
} results;

static const char *den_names[7] = {"normal f32", "zeros f32 (after data)", "1e-40f (subnormal float)",
                                   "normal f64", "zeros f64 (after data)", "1e-310 (subnormal double)",
                                   "alternating +-1e-310"};

/* Throughput, interleaved: libmmg f32, f64, naive, liquid in every round. */
static int throughput(const opts *o, results *r)
{
    int prof;
    r->nlib = o->quick ? 1000000u : 8000000u;
    r->nnaive = o->quick ? 200000u : 2000000u;
    r->nliquid = o->quick ? 100000u : 1000000u;
    for (prof = 0; prof < 2; prof++) {
        mmg_config cfg;
        mmg *h32, *h64;
        mb_naive nv;
        double *xd, t32[MAXRUNS], t64[MAXRUNS], tn[MAXRUNS], tl[MAXRUNS], fc;
        float *xf = make_signal(prof, r->nlib, &xd);
        int k, n;
        if (!xf)
            return -1;
        mb_profile(prof, &cfg);
        if (mmg_create(&cfg, &h32) != MMG_OK || mmg_create(&cfg, &h64) != MMG_OK)
            return -1;
        r->vec = h32->fe.vec;
        fc = h32->chain.fc;
        n = h32->chain.n;
        mb_naive_init(&nv, cfg.sample_rate_hz, cfg.drive_freq_hz, cfg.drive_phase_rad, fc, n);
        /* warm-up: the handles through their start-up (settling, transient
         * regressors), the caches, the clock */
        feed_f32(h32, xf, r->nlib);
        feed_f64(h64, xd, r->nlib);
        mb_naive_run_f32(&nv, xf, r->nnaive);
        if (mb_liquid_available())
            mb_liquid_run(xf, r->nliquid / 4, cfg.sample_rate_hz, cfg.drive_freq_hz, fc);
        for (k = 0; k < o->runs; k++) {
            double t0;
            t32[k] = feed_f32(h32, xf, r->nlib);
            t64[k] = feed_f64(h64, xd, r->nlib);
            t0 = mb_now();
            mb_naive_run_f32(&nv, xf, r->nnaive);
            tn[k] = mb_now() - t0;
            tl[k] = mb_liquid_available()
                        ? mb_liquid_run(xf, r->nliquid, cfg.sample_rate_hz, cfg.drive_freq_hz, fc)
                        : -1.0;
        }
        r->lib[prof][0] = (double)r->nlib / mb_median(t32, o->runs) / 1e6;
        r->lib[prof][1] = (double)r->nlib / mb_median(t64, o->runs) / 1e6;
        r->naive[prof] = (double)r->nnaive / mb_median(tn, o->runs) / 1e6;
        r->liquid[prof] = mb_liquid_available() ? (double)r->nliquid / mb_median(tl, o->runs) / 1e6 : 0.0;
        if (nv.sink == 12345.678)
            printf(" "); /* keeps the naive chain's outputs observable */
        mmg_destroy(h32);
        mmg_destroy(h64);
        free(xf);
        free(xd);
    }
    r->have_liquid = mb_liquid_available();
    return 0;
}

static void create_and_steady(const opts *o, results *r)
{
    mmg_config cfg;
    mmg_cal_response resp;
    double t[MAXRUNS * 8];
    int k, nc = o->quick ? 21 : 8 * o->runs + 1, ns = o->quick ? 7 : 4 * o->runs + 1;
    mb_profile(0, &cfg);
    if (nc > MAXRUNS * 8)
        nc = MAXRUNS * 8;
    if (ns > MAXRUNS * 8)
        ns = MAXRUNS * 8;
    for (k = 0; k < nc; k++) {
        mmg *h;
        double t0 = mb_now();
        int rc = mmg_create(&cfg, &h);
        t[k] = mb_now() - t0;
        if (rc == MMG_OK)
            mmg_destroy(h);
    }
    r->create_us = 1e6 * mb_median(t, nc);
    for (k = 0; k < ns; k++) {
        double t0 = mb_now();
        memset(&resp, 0, sizeof(resp));
        resp.struct_size = sizeof(resp);
        mmg_cal_steady(&cfg, &resp);
        t[k] = mb_now() - t0;
    }
    r->steady_us = 1e6 * mb_median(t, ns);
    r->footprint[0] = mmg_footprint(&cfg);
    mb_profile(1, &cfg);
    r->footprint[1] = mmg_footprint(&cfg);
    r->text = mb_elf_text_size(o->lib);
}

/* Subnormal range: one handle, phases in this order on a continuous clock
 * (zeros after real data let the IIR and the regression state decay
 * towards the subnormal range); median of 3 fresh handles per phase;
 * ratio to the normal phase of the same input type. */
static int denormal(const opts *o, results *r)
{
    const double fs = 100000.0;
    const double sec[7] = {10, 20, 10, 10, 20, 10, 10};
    double ns[7][3];
    size_t len[7], p, i, rep;
    float *xf[7];
    double *xd[7];
    mmg_config cfg;
    mb_profile(0, &cfg);
    for (p = 0; p < 7; p++) {
        double *tmp;
        len[p] = (size_t)(sec[p] * fs * (o->quick ? 0.2 : 1.0));
        xf[p] = NULL;
        xd[p] = NULL;
        if (p == 0 || p == 3) {
            xf[p] = make_signal(0, len[p], &tmp);
            xd[p] = tmp;
        } else {
            xf[p] = malloc(len[p] * sizeof(float));
            xd[p] = malloc(len[p] * sizeof(double));
            if (!xf[p] || !xd[p])
                return -1;
            for (i = 0; i < len[p]; i++) {
                double s = sin(0.0628 * (double)i);
                xf[p][i] = p == 1 || p == 4 ? 0.0f : (float)(1e-40 * (1.0 + 0.5 * s));
                xd[p][i] = p == 1 || p == 4 ? 0.0 : p == 6 ? ((i & 1) ? 1e-310 : -1e-310) : 1e-310 * (1.0 + 0.5 * s);
            }
        }
        if (!xf[p] || !xd[p])
            return -1;
    }
    for (rep = 0; rep < 3; rep++) {
        mmg *h;
        if (mmg_create(&cfg, &h) != MMG_OK)
            return -1;
        for (p = 0; p < 7; p++) {
            double t = p < 3 ? feed_f32(h, xf[p], len[p]) : feed_f64(h, xd[p], len[p]);
            ns[p][rep] = t / (double)len[p] * 1e9;
        }
        mmg_destroy(h);
    }
    r->den_worst = 0.0;
    for (p = 0; p < 7; p++)
        r->den_ns[p] = mb_median(ns[p], 3);
    for (p = 0; p < 7; p++) {
        r->den_ratio[p] = r->den_ns[p] / r->den_ns[p < 3 ? 0 : 3];
        if (r->den_ratio[p] > r->den_worst)
            r->den_worst = r->den_ratio[p];
    }
    for (p = 0; p < 7; p++) {
        free(xf[p]);
        free(xd[p]);
    }
    return 0;
}

static void cpu_name(char *buf, size_t cap)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[256];
    snprintf(buf, cap, "unknown");
    if (!f)
        return;
    while (fgets(line, sizeof(line), f))
        if (!strncmp(line, "model name", 10)) {
            char *c = strchr(line, ':');
            if (c) {
                size_t n;
                snprintf(buf, cap, "%s", c + 2);
                n = strlen(buf);
                if (n && buf[n - 1] == '\n')
                    buf[n - 1] = 0;
            }
            break;
        }
    fclose(f);
}

static void print_text(const opts *o, const results *r)
{
    char cpu[128];
    int p;
    cpu_name(cpu, sizeof(cpu));
    printf("mmg-bench: libmmg %u, %s, compiler %s, full-block loop: %s%s\n", mmg_version(), cpu,
           __VERSION__, r->vec ? "AVX2 build" : "portable build", o->quick ? " (--quick: rough)" : "");
    printf("process CPU time, medians of %d runs after a warm-up; libmmg %zu samples/run, naive %zu,\n"
           "liquid %zu; chunks of %d samples\n\n",
           o->runs, r->nlib, r->nnaive, r->nliquid, CHUNK);
    printf("%-44s %12s %12s\n", "throughput, M samples/s", "default", "96k/2100.7");
    printf("%-44s %12.1f %12.1f\n", "libmmg mmg_feed_samples (float)", r->lib[0][0], r->lib[1][0]);
    printf("%-44s %12.1f %12.1f\n", "libmmg mmg_feed_samples_f64 (double)", r->lib[0][1], r->lib[1][1]);
    printf("%-44s %12.1f %12.1f\n", "naive double chain (sin/cos NCO, biquads)", r->naive[0], r->naive[1]);
    if (r->have_liquid)
        printf("%-44s %12.2f %12.2f\n", "liquid-dsp 1.5 chain (NCO, IIR4, decim 100)", r->liquid[0],
               r->liquid[1]);
    else
        printf("%-44s %12s %12s\n", "liquid-dsp chain", "not built", "not built");
    printf("%-44s %11.1fx %11.1fx\n", "ratio libmmg float / naive", r->lib[0][0] / r->naive[0],
           r->lib[1][0] / r->naive[1]);
    if (r->have_liquid)
        printf("%-44s %11.0fx %11.0fx\n", "ratio libmmg float / liquid", r->lib[0][0] / r->liquid[0],
               r->lib[1][0] / r->liquid[1]);
    printf("\n%-44s %12.1f us\n", "mmg_create (default profile, median)", r->create_us);
    printf("%-44s %12.1f us\n", "mmg_cal_steady (default profile, median)", r->steady_us);
    printf("%-44s %12zu B  (96k/2100.7: %zu B)\n", "mmg_footprint (default profile)", r->footprint[0],
           r->footprint[1]);
    if (r->text >= 0)
        printf("%-44s %12ld B  (%s)\n", "libmmg .text", r->text, o->lib);
    else
        printf("%-44s %12s     (pass --lib PATH to libmmg.so)\n", "libmmg .text", "n/a");
    printf("\n%-44s %12s %8s\n", "subnormal range (after 10 s of data)", "ns/sample", "ratio");
    for (p = 0; p < 7; p++)
        printf("%-44s %12.2f %8.2f\n", den_names[p], r->den_ns[p], r->den_ratio[p]);
    printf("%-44s %21.2f (limit 2)\n", "worst ratio to normal data", r->den_worst);
    printf("\naccuracy (noise-free model signal, coefficients D, B, M fitted on each chain's outputs)\n");
    for (p = 0; p < 2; p++) {
        if (r->acc_ok[p])
            printf("  %-12s libmmg vs naive %.2e rel, libmmg vs truth %.2e, naive vs truth %.2e;\n"
                   "  %-12s azimuth bit-identical across chunkings (4096, 1, 7, N, random, f64): %s\n",
                   p ? "96k/2100.7:" : "default:", r->acc[p].lib_vs_naive, r->acc[p].lib_vs_truth,
                   r->acc[p].naive_vs_truth, "",
                   r->acc[p].chunk_identical == 1 ? "yes" : r->acc[p].chunk_identical == 0 ? "NO" : "n/a");
        else
            printf("  %-12s failed\n", p ? "96k/2100.7:" : "default:");
    }
    printf("\nsimulator (eq. (7), default profile): %.1f M samples/s\n", r->sim_rate / 1e6);
    if (r->have_gsl)
        printf("  against GSL rk8pd, tol 1e-12, %zu samples from Hill's state: simulator %.4f s,\n"
               "  GSL %.3f s, ratio %.0fx; error vs Hill (last tenth): simulator %.2e, GSL %.2e\n",
               r->sg.n, r->sg.sim_s, r->sg.gsl_s, r->sg.gsl_s / r->sg.sim_s, r->sg.sim_err, r->sg.gsl_err);
    else
        printf("  GSL rk8pd comparison: not built (libgsl-dev not found)\n");
}

static void print_json(const opts *o, const results *r)
{
    char cpu[128];
    int p;
    cpu_name(cpu, sizeof(cpu));
    printf("{\n  \"version\": %u,\n  \"cpu\": \"%s\",\n  \"compiler\": \"%s\",\n", mmg_version(), cpu,
           __VERSION__);
    printf("  \"loop\": \"%s\",\n  \"clock\": \"process CPU time\",\n  \"quick\": %s,\n"
           "  \"runs\": %d,\n  \"chunk\": %d,\n",
           r->vec ? "avx2" : "portable", o->quick ? "true" : "false", o->runs, CHUNK);
    printf("  \"msps\": {\"default_f32\": %.3f, \"default_f64\": %.3f, \"profile2_f32\": %.3f, "
           "\"profile2_f64\": %.3f},\n",
           r->lib[0][0], r->lib[0][1], r->lib[1][0], r->lib[1][1]);
    printf("  \"naive_msps\": {\"default\": %.3f, \"profile2\": %.3f},\n", r->naive[0], r->naive[1]);
    if (r->have_liquid)
        printf("  \"liquid_msps\": {\"default\": %.3f, \"profile2\": %.3f},\n", r->liquid[0], r->liquid[1]);
    else
        printf("  \"liquid_msps\": null,\n");
    printf("  \"ratio_vs_naive\": %.3f,\n", r->lib[0][0] / r->naive[0]);
    if (r->have_liquid)
        printf("  \"ratio_vs_liquid\": %.3f,\n", r->lib[0][0] / r->liquid[0]);
    else
        printf("  \"ratio_vs_liquid\": null,\n");
    printf("  \"create_us\": %.3f,\n  \"cal_steady_us\": %.3f,\n", r->create_us, r->steady_us);
    printf("  \"footprint_bytes\": {\"default\": %zu, \"profile2\": %zu},\n", r->footprint[0], r->footprint[1]);
    printf("  \"text_bytes\": %ld,\n", r->text);
    printf("  \"subnormal\": {");
    for (p = 0; p < 7; p++)
        printf("%s\"%s\": {\"ns\": %.3f, \"ratio\": %.3f}", p ? ", " : "", den_names[p], r->den_ns[p],
               r->den_ratio[p]);
    printf("},\n  \"subnormal_worst_ratio\": %.3f,\n", r->den_worst);
    printf("  \"accuracy\": [");
    for (p = 0; p < 2; p++)
        printf("%s{\"profile\": \"%s\", \"lib_vs_naive\": %.3e, \"lib_vs_truth\": %.3e, "
               "\"naive_vs_truth\": %.3e, \"chunk_identical\": %s}",
               p ? ", " : "", p ? "96k/2100.7" : "default", r->acc_ok[p] ? r->acc[p].lib_vs_naive : -1.0,
               r->acc_ok[p] ? r->acc[p].lib_vs_truth : -1.0, r->acc_ok[p] ? r->acc[p].naive_vs_truth : -1.0,
               r->acc_ok[p] && r->acc[p].chunk_identical == 1 ? "true" : "false");
    printf("],\n  \"sim_msps\": %.3f,\n", r->sim_rate / 1e6);
    if (r->have_gsl)
        printf("  \"sim_vs_gsl\": {\"samples\": %zu, \"sim_s\": %.6f, \"gsl_s\": %.6f, \"ratio\": %.2f, "
               "\"sim_err\": %.3e, \"gsl_err\": %.3e}\n}\n",
               r->sg.n, r->sg.sim_s, r->sg.gsl_s, r->sg.gsl_s / r->sg.sim_s, r->sg.sim_err, r->sg.gsl_err);
    else
        printf("  \"sim_vs_gsl\": null\n}\n");
}

int main(int argc, char **argv)
{
    opts o;
    static results r;
    int p;
    if (parse(argc, argv, &o) != 0)
        return 2;
    if (o.callgrind)
        return callgrind_mode(&o);
    if (throughput(&o, &r) != 0) {
        fprintf(stderr, "mmg-bench: throughput measurement failed\n");
        return 1;
    }
    create_and_steady(&o, &r);
    if (denormal(&o, &r) != 0) {
        fprintf(stderr, "mmg-bench: subnormal measurement failed\n");
        return 1;
    }
    for (p = 0; p < 2; p++)
        r.acc_ok[p] = mb_accuracy_run(p, o.quick ? 6.0 : 12.0, &r.acc[p]) == 0;
    r.sim_rate = mb_sim_rate(o.quick ? 200000u : 2000000u, o.quick ? 3 : o.runs);
    r.have_gsl = mb_simgsl_run(o.quick ? 20000u : 200000u, o.quick ? 3 : 7, &r.sg) == 0;
    if (o.json)
        print_json(&o, &r);
    else
        print_text(&o, &r);
    return 0;
}
