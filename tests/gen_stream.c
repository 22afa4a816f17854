/* Build-time generator of the end-to-end test streams:
 *   gen_stream NAME OUTFILE
 * Every stream is defined here, with its truth, position schedule and the
 * Cramér–Rao bounds (computed from the Fisher information of the same
 * measurement model, never hard-coded). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stream_io.h"

#define DEG (3.14159265358979323846 / 180.0)
#define WE 7.2921150e-5

static void base(stream_info *s, const char *name)
{
    memset(s, 0, sizeof(*s));
    snprintf(s->name, sizeof(s->name), "%s", name);
    synth_default(&s->p);
    s->p.from_rest = 1;
    s->p.sigma = 0.01;
    s->p.quad = 10.0 * WE;
    s->p.fb_re = 0.02;
    s->p.fb_im = 0.01;
}

static void seconds(stream_info *s, double t) { s->n = (uint64_t)(t * s->p.dev.sample_rate_hz); }

static void positions(stream_info *s, const double *deg, int k, double dwell)
{
    int i;
    for (i = 0; i < k; i++) {
        s->ev[i].at = (uint64_t)(i * dwell * s->p.dev.sample_rate_hz);
        s->ev[i].beta = deg[i] * DEG;
    }
    s->nev = k;
    seconds(s, k * dwell);
}

/* Earth-rate signal amplitude in output units: scale·ω_E·cos L (unpumped). */
static double earth_amp(const stream_info *s)
{
    return s->p.dev.scale_factor * WE * cos(s->p.dev.latitude_rad);
}

static int define(const char *name, stream_info *s)
{
    if (strcmp(name, "single60") == 0) { /* acceptance: default, single position */
        base(s, name);
        s->p.heading = 30.0 * DEG;
        seconds(s, 60.0);
    } else if (strncmp(name, "mc", 2) == 0) { /* Monte Carlo: seeds mc1..mc8 */
        base(s, name);
        s->p.heading = 0.5 * DEG;
        s->p.seed = 1000u + (uint64_t)atoi(name + 2);
        seconds(s, 20.0);
    } else if (strcmp(name, "largeq") == 0) {
        base(s, name);
        s->p.heading = 30.0 * DEG;
        s->p.quad = 100.0 * WE;
        s->p.sigma = 0.002;
        seconds(s, 60.0);
    } else if (strcmp(name, "largeq_clean") == 0) {
        base(s, name);
        s->p.heading = 30.0 * DEG;
        s->p.quad = 100.0 * WE;
        s->p.sigma = 0.0;
        seconds(s, 12.0);
    } else if (strcmp(name, "four") == 0) {
        static const double b[4] = {0, 90, 180, 270};
        base(s, name);
        s->p.heading = 137.0 * DEG;
        s->p.bias = 0.5 * WE;
        positions(s, b, 4, 30.0);
    } else if (strcmp(name, "two") == 0) {
        static const double b[2] = {0, 90};
        base(s, name);
        s->p.heading = 40.0 * DEG;
        positions(s, b, 2, 30.0);
    } else if (strcmp(name, "two_bias") == 0) {
        static const double b[2] = {0, 90};
        base(s, name);
        s->p.heading = 40.0 * DEG;
        s->p.bias = 0.5 * WE;
        positions(s, b, 2, 30.0);
    } else if (strcmp(name, "maytag") == 0) {
        static const double b[2] = {0, 180};
        base(s, name);
        s->p.heading = 20.0 * DEG;
        s->p.bias = 0.5 * WE;
        positions(s, b, 2, 30.0);
    } else if (strcmp(name, "fb5") == 0 || strcmp(name, "fb10") == 0) {
        double k = strcmp(name, "fb5") == 0 ? 5.0 : 10.0;
        base(s, name);
        s->p.heading = 10.0 * DEG;
        s->p.fb_re = k * earth_amp(s) * cos(30.0 * DEG);
        s->p.fb_im = k * earth_amp(s) * sin(30.0 * DEG);
        seconds(s, 20.0);
    } else if (strcmp(name, "detuned") == 0) { /* high Q, detuned, non-integer fs/fd, phases */
        base(s, name);
        s->p.dev.sample_rate_hz = 96000.0;
        s->p.dev.drive_freq_hz = 2100.7;
        s->p.dev.sense_freq_hz = 2101.5;
        s->p.dev.sense_q = 5000.0;
        s->p.dev.pump_freq_hz = 2.0 * 2100.7 + 0.37;
        s->p.dev.pump_depth = 0.0007;
        s->p.dev.drive_phase_rad = 0.7;
        s->p.dev.pump_phase_rad = -1.1;
        s->p.dev.scale_factor = 37.0;
        s->p.heading = -20.0 * DEG;
        s->p.quad = 7.0 * WE;
        s->p.fb_re = 0.01;
        s->p.fb_im = -0.03;
        s->p.dc = 0.3;
        s->p.sigma = 0.003;
        seconds(s, 40.0);
    } else if (strcmp(name, "south") == 0) {
        base(s, name);
        s->p.dev.latitude_rad = -33.9 * DEG;
        s->p.heading = -45.0 * DEG;
        seconds(s, 30.0);
    } else if (strcmp(name, "tilt") == 0) {
        base(s, name);
        s->p.heading = 25.0 * DEG;
        s->p.roll = 3.0 * DEG;
        s->p.pitch = -2.0 * DEG;
        s->nev = 1;
        s->ev[0].at = 0;
        s->ev[0].attitude = 1;
        s->ev[0].roll = s->p.roll;
        s->ev[0].pitch = s->p.pitch;
        seconds(s, 30.0);
    } else if (strcmp(name, "four_tilt") == 0) {
        static const double b[4] = {0, 90, 180, 270};
        static const double r[4] = {2.0, -1.5, 0.5, 3.0}, pt[4] = {-1.0, 2.5, 1.0, -2.0};
        int i;
        base(s, name);
        s->p.heading = 250.0 * DEG;
        s->p.bias = -0.3 * WE;
        positions(s, b, 4, 25.0);
        for (i = 0; i < 4; i++) {
            s->ev[i].attitude = 1;
            s->ev[i].roll = r[i] * DEG;
            s->ev[i].pitch = pt[i] * DEG;
        }
        s->p.roll = s->ev[0].roll;
        s->p.pitch = s->ev[0].pitch;
    } else if (strncmp(name, "clean", 5) == 0) { /* noise-free at heading cleanN (deg, m = minus) */
        const char *h = name + 5;
        double deg = (h[0] == 'm' ? -1.0 : 1.0) * atof(h[0] == 'm' ? h + 1 : h);
        base(s, name);
        s->p.heading = deg * DEG;
        s->p.sigma = 0.0;
        seconds(s, 10.0);
    } else if (strcmp(name, "drift") == 0) { /* sense frequency drifts 0.2 Hz in 60 s */
        base(s, name);
        s->p.heading = 10.0 * DEG;
        s->drift_hz_per_s = 0.2 / 60.0;
        s->drift_step_s = 0.1;
        seconds(s, 60.0);
    } else if (strncmp(name, "cal_", 4) == 0) {
        /* calibration runs of a device whose φp, m and f0 are off nominal
         * (DESIGN error budget: +0.02 rad, +3 %, +0.2 Hz), Q and scale off too:
         * cal_on  — pump on, rate table at −R, 0, +R (R = 100 ω_E), 20 s each
         * cal_off — pump off, −R, +R, 20 s each
         * cal_use — the same device at heading 5°, level, 60 s */
        double R = 100.0 * WE;
        base(s, name);
        s->p.dev.sense_freq_hz = 2000.2;
        s->p.dev.sense_q = 990.0;
        s->p.dev.pump_depth = 0.00103;
        s->p.dev.pump_phase_rad = 0.02;
        s->p.dev.scale_factor = 100.5;
        if (strcmp(name, "cal_use") == 0) {
            s->p.heading = 5.0 * DEG;
            seconds(s, 60.0);
        } else {
            int on = strcmp(name, "cal_on") == 0, k;
            double rates[3] = {-R, on ? 0.0 : R, R};
            int nseg = on ? 3 : 2;
            for (k = 0; k < nseg; k++) {
                s->ev[k].at = (uint64_t)(k * 20.0 * s->p.dev.sample_rate_hz);
                s->ev[k].kind = 1;
                s->ev[k].rate = rates[k];
                s->ev[k].pump_on = on;
            }
            s->nev = nseg;
            s->p.rate_override = rates[0];
            seconds(s, nseg * 20.0);
        }
    } else if (strcmp(name, "short") == 0) { /* small stream for stream-semantics tests */
        base(s, name);
        s->p.heading = 15.0 * DEG;
        seconds(s, 6.0);
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    stream_info s;
    synth g;
    double *x;
    uint64_t i;
    int e;
    if (argc != 3 || define(argv[1], &s) != 0) {
        fprintf(stderr, "usage: gen_stream NAME OUTFILE (unknown stream '%s')\n", argc > 1 ? argv[1] : "");
        return 2;
    }
    /* float storage where the noise dwarfs float rounding (1e-7 relative) */
    s.f32 = s.p.sigma >= 1e-3 && strcmp(s.name, "largeq") != 0;
    x = malloc((size_t)s.n * sizeof(double));
    i = 0;
    if (!x)
        return 1;
    synth_init(&g, &s.p);
    if (s.drift_hz_per_s != 0.0) { /* drift: f0 staircase, no position events */
        uint64_t step = (uint64_t)(s.drift_step_s * s.p.dev.sample_rate_hz), k;
        for (i = 0, k = 0; i < s.n; i += step, k++) {
            synth_set_sense(&g, s.p.dev.sense_freq_hz + s.drift_hz_per_s * s.drift_step_s * (double)k,
                            s.p.dev.sense_q);
            synth_generate(&g, x + i, (size_t)(i + step <= s.n ? step : s.n - i));
        }
        i = s.n;
    }
    for (e = 0; i < s.n;) {
        uint64_t next = s.n;
        if (e < s.nev && s.ev[e].at == i && s.ev[e].kind == 1) {
            if (i == 0 && !s.ev[e].pump_on) /* start pump-off runs in their own steady state */
                synth_set_pump(&g, 0.0);
            synth_set_rate(&g, s.ev[e].rate);
            e++;
            continue;
        }
        if (e < s.nev && s.ev[e].at == i) {
            if (s.ev[e].attitude)
                synth_set_attitude(&g, s.ev[e].roll, s.ev[e].pitch);
            if (i > 0 || s.ev[e].beta != 0.0)
                synth_set_beta(&g, s.ev[e].beta);
            e++;
            continue;
        }
        if (e < s.nev)
            next = s.ev[e].at;
        synth_generate(&g, x + i, (size_t)(next - i));
        i = next;
    }
    {
        /* CRLB over the first position's samples */
        uint64_t n1 = s.nev > 1 ? s.ev[1].at : s.n;
        if (s.p.sigma > 0.0 && !isfinite(s.p.rate_override)) {
            s.crlb_model = synth_crlb_heading(&s.p, n1, 4);
            s.crlb_known = synth_crlb_heading(&s.p, n1, 2);
        }
    }
    if (stream_write(argv[2], &s, x) != 0) {
        fprintf(stderr, "gen_stream: cannot write %s\n", argv[2]);
        return 1;
    }
    free(x);
    return 0;
}
