/* mmg-demo: the main job. Simulates the default profile at Kazan with
 * libmmg-cal's simulator and runs the paper's centre-of-oscillations
 * method and the bias-rejecting regression side by side on the same
 * stream, printing headings, σ, states and the time to reach the target σ. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmg/mmg.h"
#include "mmg/sim.h"

#define DEG (3.14159265358979323846 / 180.0)
#define WE 7.2921150e-5

typedef struct opts {
    double seconds, heading_deg, sigma, quad_we, fb_re, fb_im;
    unsigned long long seed;
} opts;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: mmg-demo [options]\n"
            "Simulate the default profile (Kazan, 55.79 N) and estimate true north with the\n"
            "paper's centre-of-oscillations method and the bias-rejecting method.\n"
            "  --seconds S        stream length (default 60)\n"
            "  --heading DEG      true heading (default 30)\n"
            "  --noise SIGMA      white pickoff noise per sample (default 0.005)\n"
            "  --quadrature Q     quadrature in units of Earth rate (default 10)\n"
            "  --feedthrough R,I  drive feedthrough, output units (default 0,0; try 0.02,0.01)\n"
            "  --seed N           noise seed (default 1)\n"
            "  --help             this text\n");
}

static int parse(int argc, char **argv, opts *o)
{
    int i;
    o->seconds = 60.0;
    o->heading_deg = 30.0;
    o->sigma = 0.005;
    o->quad_we = 10.0;
    o->fb_re = o->fb_im = 0.0;
    o->seed = 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            exit(0);
        }
        if (!v) {
            fprintf(stderr, "mmg-demo: %s needs a value (see --help)\n", a);
            return -1;
        }
        if (!strcmp(a, "--seconds"))
            o->seconds = strtod(v, &end);
        else if (!strcmp(a, "--heading"))
            o->heading_deg = strtod(v, &end);
        else if (!strcmp(a, "--noise"))
            o->sigma = strtod(v, &end);
        else if (!strcmp(a, "--quadrature"))
            o->quad_we = strtod(v, &end);
        else if (!strcmp(a, "--seed"))
            o->seed = strtoull(v, &end, 10);
        else if (!strcmp(a, "--feedthrough")) {
            int used = 0;
            if (sscanf(v, "%lf,%lf%n", &o->fb_re, &o->fb_im, &used) != 2 || v[used] != '\0') {
                fprintf(stderr, "mmg-demo: --feedthrough wants RE,IM, got '%s'\n", v);
                return -1;
            }
            i++;
            continue;
        } else {
            fprintf(stderr, "mmg-demo: unknown option '%s' (see --help)\n", a);
            return -1;
        }
        if (!end || *end) {
            fprintf(stderr, "mmg-demo: bad value '%s' for %s\n", v, a);
            return -1;
        }
        i++;
    }
    if (!(o->seconds > 1.0 && o->seconds <= 3600.0) || !(o->sigma >= 0.0) || !isfinite(o->heading_deg)) {
        fprintf(stderr, "mmg-demo: need 1 < seconds <= 3600, noise >= 0, a finite heading\n");
        return -1;
    }
    return 0;
}

static const char *state_name(int s)
{
    return s == MMG_STATE_CONVERGED ? "CONVERGED" : s == MMG_STATE_ESTIMATING ? "ESTIMATING" : "SETTLING";
}

int main(int argc, char **argv)
{
    opts o;
    mmg_sim_params sp;
    mmg_sim *sim;
    mmg *h[2];
    mmg_azimuth az[2];
    double conv[2] = {-1.0, -1.0}, mth;
    const char *label[2] = {"bias-rejecting regression (MODEL)", "centre of oscillations (paper)"};
    float *buf;
    size_t chunk, total, done;
    int k, rc;

    if (parse(argc, argv, &o) != 0)
        return 2;
    mmg_sim_params_init(&sp);
    sp.heading_rad = o.heading_deg * DEG;
    sp.noise_sigma = o.sigma;
    sp.quadrature_rad_s = o.quad_we * WE;
    sp.feedthrough_re = o.fb_re;
    sp.feedthrough_im = o.fb_im;
    sp.seed = o.seed;
    rc = mmg_sim_create(&sp, &sim);
    if (rc != MMG_OK) {
        fprintf(stderr, "mmg-demo: simulator: %s\n", mmg_strerror(rc));
        return 1;
    }
    for (k = 0; k < 2; k++) {
        mmg_config c = sp.device;
        c.method = k == 0 ? MMG_METHOD_MODEL : MMG_METHOD_CENTER;
        rc = mmg_create(&c, &h[k]);
        if (rc != MMG_OK) {
            fprintf(stderr, "mmg-demo: %s\n", mmg_strerror(rc));
            return 1;
        }
    }
    mmg_threshold(&sp.device, &mth);
    printf("libmmg %u.%u.%u demo: default profile, f_s %.0f kHz, drive %.0f Hz, sense %.0f Hz / Q %.0f,\n",
           mmg_version() / 10000, mmg_version() / 100 % 100, mmg_version() % 100,
           sp.device.sample_rate_hz / 1e3, sp.device.drive_freq_hz, sp.device.sense_freq_hz,
           sp.device.sense_q);
    printf("  pump %.1f Hz, depth %.4f (%.0f %% of m_th), latitude %.2f deg (Kazan)\n",
           sp.device.pump_freq_hz, sp.device.pump_depth, 100.0 * sp.device.pump_depth / mth,
           sp.device.latitude_rad / DEG);
    printf("truth: heading %.3f deg, quadrature %.1f x Earth rate, feedthrough %.3f%+.3fi,\n"
           "  pickoff noise %.4f per sample, %.0f s from rest, seed %llu\n\n",
           o.heading_deg, o.quad_we, o.fb_re, o.fb_im, o.sigma, o.seconds, o.seed);

    chunk = (size_t)(0.1 * sp.device.sample_rate_hz); /* poll every 0.1 s of data */
    total = (size_t)(o.seconds * sp.device.sample_rate_hz);
    buf = malloc(chunk * sizeof(float));
    if (!buf)
        return 1;
    for (done = 0; done < total; done += chunk) {
        size_t n = total - done < chunk ? total - done : chunk;
        mmg_sim_generate_f32(sim, buf, n);
        for (k = 0; k < 2; k++) {
            mmg_feed_samples(h[k], buf, n);
            az[k].struct_size = sizeof(az[k]);
            mmg_get_azimuth(h[k], &az[k]);
            if (conv[k] < 0.0 && az[k].state == MMG_STATE_CONVERGED)
                conv[k] = az[k].elapsed_s;
        }
    }
    printf("%-36s %10s %9s %9s  %-10s %s\n", "method", "heading", "sigma", "error", "state",
           "time to sigma <= 0.1 deg");
    for (k = 0; k < 2; k++) {
        double err = remainder(az[k].azimuth_rad - o.heading_deg * DEG, 2.0 * 3.14159265358979323846);
        char t[32];
        if (conv[k] >= 0.0)
            snprintf(t, sizeof(t), "%.1f s", conv[k]);
        else
            snprintf(t, sizeof(t), "not in %.0f s", o.seconds);
        printf("%-36s %9.3f° %8.3f° %+8.3f°  %-10s %s%s\n", label[k], az[k].azimuth_rad / DEG,
               az[k].sigma_rad / DEG, err / DEG, state_name(az[k].state), t,
               (az[k].flags & MMG_FLAG_OUT_OF_RANGE) ? " (rate beyond Earth rate!)" : "");
    }
    printf("\nSingle position: the heading is read on the branch |psi + beta| <= 90 deg"
           " (flag AMBIGUOUS).\n");
    if (o.fb_re != 0.0 || o.fb_im != 0.0)
        printf("With feedthrough the paper's method is biased; the beat-term regression is not.\n");
    else
        printf("Try --feedthrough 0.02,0.01: the paper's method is then biased, the regression is not.\n");
    printf("Your own runs: mmg-sim -o run && mmg-azimuth run.f32 (docs/tools.md).\n");
    free(buf);
    for (k = 0; k < 2; k++)
        mmg_destroy(h[k]);
    mmg_sim_destroy(sim);
    return 0;
}
