/* Denormal slowdown measurement (issue 6: "feeding a long run of zeros,
 * then tiny values, must not drop throughput by more than 2x"). This is a
 * measurement, not a test: a timing on a shared CI machine is not a
 * pass/fail criterion. mmg-bench should take it over.
 *
 *   denormal-check [seconds-of-signal-per-phase] [--strict]
 *
 * One default-profile handle is fed, in chunks of 4096 samples, phases of
 * equal length in this order (the order matters: zeros after real data
 * let the IIR and the regression state decay into the subnormal range):
 *   normal f32 | zeros f32 | 1e-40f (subnormal float, a normal double
 *   inside) | normal f64 | zeros f64 | 1e-310 (subnormal double) |
 *   alternating ±1e-310 | normal f64 again.
 * Each phase is timed (best of 3 repetitions on a fresh handle that has
 * gone through the same history) and reported as ns/sample and as the
 * ratio to the normal phase of the same type. --strict exits 1 when a
 * ratio exceeds 2. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mmg/mmg.h"

#define CHUNK 4096

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

enum { NORMAL, ZERO, TINY, ALT };

static void fill_f64(double *x, size_t n, int kind, size_t offset)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double t = (double)(offset + i) * 1e-5; /* 100 kHz */
        switch (kind) {
        case NORMAL:
            x[i] = 0.3 * sin(6.283185307179586 * 2000.0 * t) * (1.0 + 0.2 * cos(3.14159 * t)) +
                   0.01 * sin(1e3 * (double)(i * 7919u % 10007u));
            break;
        case ZERO: x[i] = 0.0; break;
        case TINY: x[i] = 1e-310 * (1.0 + 0.5 * sin(6.283185307179586 * 2000.0 * t)); break;
        default: x[i] = (i & 1) ? 1e-310 : -1e-310; break;
        }
    }
}

typedef struct phase {
    const char *name;
    int f32, kind;
    double ns[3];
} phase;

int main(int argc, char **argv)
{
    phase ph[] = {
        {"normal f32", 1, NORMAL, {0}}, {"zeros f32", 1, ZERO, {0}}, {"1e-40f (subnormal float)", 1, TINY, {0}},
        {"normal f64", 0, NORMAL, {0}}, {"zeros f64", 0, ZERO, {0}}, {"1e-310 (subnormal double)", 0, TINY, {0}},
        {"alternating +-1e-310", 0, ALT, {0}}, {"normal f64 again", 0, NORMAL, {0}},
    };
    const size_t nph = sizeof(ph) / sizeof(ph[0]);
    double seconds = argc > 1 && argv[1][0] != '-' ? atof(argv[1]) : 5.0;
    int strict = argc > 1 && strcmp(argv[argc - 1], "--strict") == 0;
    size_t per = (size_t)(seconds * 100000.0), rep, p, worst_p = 0, i;
    double **xd = calloc(nph, sizeof(*xd)), worst = 0.0;
    float **xf = calloc(nph, sizeof(*xf));
    mmg_config c;
    if (!xd || !xf || per < CHUNK)
        return 2;
    /* every phase's samples are generated before any timing: only the
     * library is timed */
    for (p = 0; p < nph; p++) {
        xd[p] = malloc(per * sizeof(double));
        xf[p] = malloc(per * sizeof(float));
        if (!xd[p] || !xf[p])
            return 2;
        fill_f64(xd[p], per, ph[p].kind, p * per); /* a continuous clock across phases */
        for (i = 0; i < per; i++)
            xf[p][i] = ph[p].kind == TINY ? 1e-40f * (float)(1.0 + 0.5 * sin((double)i)) : (float)xd[p][i];
    }
    mmg_config_init(&c);
    for (rep = 0; rep < 3; rep++) {
        mmg *h;
        if (mmg_create(&c, &h) != MMG_OK)
            return 2;
        for (p = 0; p < nph; p++) {
            size_t done = 0;
            double t0 = now();
            while (done < per) {
                size_t k = per - done < CHUNK ? per - done : CHUNK;
                if (ph[p].f32)
                    mmg_feed_samples(h, xf[p] + done, k);
                else
                    mmg_feed_samples_f64(h, xd[p] + done, k);
                done += k;
            }
            ph[p].ns[rep] = (now() - t0) / (double)per * 1e9;
        }
        {
            mmg_azimuth a;
            memset(&a, 0, sizeof(a));
            a.struct_size = sizeof(a);
            mmg_get_azimuth(h, &a); /* keep the work observable */
            if (rep == 0)
                printf("after the run: state %d, %llu samples, %llu rejected\n", a.state, a.samples,
                       a.rejected);
        }
        mmg_destroy(h);
    }
    printf("%.1f s of 100 kHz samples per phase, best of 3\n", seconds);
    printf("%-28s %12s %8s\n", "phase", "ns/sample", "ratio");
    for (p = 0; p < nph; p++) {
        double best = fmin(ph[p].ns[0], fmin(ph[p].ns[1], ph[p].ns[2]));
        double base_ns = ph[p].f32 ? ph[0].ns[0] : ph[3].ns[0];
        double base = fmin(ph[p].f32 ? ph[0].ns[1] : ph[3].ns[1], base_ns);
        base = fmin(base, ph[p].f32 ? ph[0].ns[2] : ph[3].ns[2]);
        printf("%-28s %12.2f %8.2f\n", ph[p].name, best, best / base);
        if (best / base > worst) {
            worst = best / base;
            worst_p = p;
        }
    }
    printf("worst: %s at %.2fx the normal-data time (limit 2x: %s)\n", ph[worst_p].name, worst,
           worst <= 2.0 ? "ok" : "EXCEEDED");
    for (p = 0; p < nph; p++) {
        free(xd[p]);
        free(xf[p]);
    }
    free(xd);
    free(xf);
    return strict && worst > 2.0 ? 1 : 0;
}
