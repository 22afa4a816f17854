/* mmg-sim: simulate a run with libmmg-cal's time-domain simulator and write
 * a recording (raw little-endian float32 or CSV, plus a JSON sidecar; see
 * docs/recording-format.md). */
#define _XOPEN_SOURCE 700 /* realpath() */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "mmg/mmg.h"
#include "mmg/sim.h"
#include "recording.h"

#define MAX_POS 64

static void usage(FILE *f)
{
    fputs("usage: mmg-sim [options] -o NAME\n"
          "Simulate the sense pickoff stream of the MMG (libmmg-cal simulator) and write a\n"
          "recording: NAME.f32 (little-endian float32 samples; NAME.csv with --csv) and the\n"
          "sidecar NAME.json (sample rate, full config, positions with sample indices, truth).\n"
          "\n"
          "Run:\n"
          "  -o NAME                output name (an .f32/.csv/.json extension is replaced);\n"
          "                         '-o -' writes the samples to stdout (see --sidecar)\n"
          "  --csv                  write CSV (one sample per line) instead of float32\n"
          "  --sidecar FILE         sidecar path (default NAME.json; with -o - it is written\n"
          "                         before the samples, with \"data\": \"-\")\n"
          "  --heading DEG          true heading psi of the body reference axis (default 0)\n"
          "  --duration S           length, s (default: positions x dwell, or 10 s)\n"
          "  --positions LIST       turntable angles beta, deg, e.g. 0,90,180,270 (default 0)\n"
          "  --dwell S              seconds per position (default: duration / positions, or 30);\n"
          "                         a duration longer than the schedule repeats it\n"
          "  --attitude ROLL,PITCH  body roll and pitch, deg (default 0,0)\n"
          "  --plant eq7|eq4|eq3    plant model (default eq7, the normalized sense equation)\n"
          "  --start-steady         start in the periodic steady state (default: from rest)\n"
          "  --seed N               noise seed (default 1)\n"
          "  --comment TEXT         free text stored in the sidecar\n"
          "  --quiet                no summary on stderr\n"
          "\n"
          "Noise and error terms (default 0):\n"
          "  --noise SIGMA          white pickoff noise, output units per sample\n"
          "  --force-noise D        white force noise density, (output units/s^2)/sqrt(Hz)\n"
          "  --quadrature Q         quadrature, in units of the Earth rate (7.292115e-5 rad/s)\n"
          "  --feedthrough RE,IM    drive feedthrough b_f, output units\n"
          "  --dc-offset D          DC offset, output units\n"
          "  --bias B               mechanical rate bias, in units of the Earth rate\n"
          "\n"
          "Plant eq4/eq3 (see mmg/sim.h):\n"
          "  --drive-q Q            drive-mode quality factor (default 1000)\n"
          "  --inertia A,B,C        principal moments of inertia (default 1,1,1)\n"
          "  --base-rate X,Y,Z      base angular rate in body axes, deg/s (default 0,0,0)\n"
          "  --base-rate-dot X,Y,Z  its derivative, deg/s^2 (default 0,0,0; eq3 only)\n"
          "  --beta-freq HZ         beta-axis natural frequency (default: the sense frequency)\n"
          "  --beta-q Q             beta-axis quality factor (default: the sense Q)\n"
          "  --beta-pump-ratio R    beta-axis pump depth / pump depth (default 1)\n"
          "  --drive-amplitude DEG  physical drive amplitude gamma0 (default 0.573, i.e. 0.01 rad)\n"
          "\n",
          f);
    cli_config_help(f);
    fputs("\nExit status: 0 ok, 1 simulator or I/O failure, 2 bad command line.\n"
          "Example: mmg-sim --heading 30 --positions 0,90,180,270 --dwell 30 --noise 0.01 -o run\n",
          f);
}

static int vec3(const char *opt, const char *v, double out[3], double scale)
{
    double t[3];
    int k;
    if (cli_list(opt, v, t, 3) != 3) {
        cli_error("%s wants three comma-separated numbers", opt);
        return -1;
    }
    for (k = 0; k < 3; k++)
        out[k] = t[k] * scale;
    return 0;
}

/* The data file's name as the sidecar records it: relative to the
 * sidecar's directory. Its bare name when both are side by side (the
 * usual case: the pair can then be moved together), else its absolute path. */
static int data_name(const char *data_path, const char *side_path, char *out, size_t cap)
{
    char dir[MMG_REC_PATH_MAX + 8], *rd = NULL, *rs = NULL;
    const char *sslash = strrchr(side_path, '/');
    int rc = -1;
    snprintf(dir, sizeof(dir), "%.*s", sslash ? (int)(sslash - side_path) : 1, sslash ? side_path : ".");
    if (sslash == side_path)
        snprintf(dir, sizeof(dir), "/");
    rd = realpath(data_path, NULL);
    rs = realpath(dir, NULL);
    if (rd && rs) {
        const char *rslash = strrchr(rd, '/');
        size_t dl = (size_t)(rslash - rd);
        if ((dl == strlen(rs) && strncmp(rd, rs, dl) == 0) || (dl == 0 && strcmp(rs, "/") == 0))
            rc = snprintf(out, cap, "%s", rslash + 1) < (int)cap ? 0 : -1;
        else
            rc = snprintf(out, cap, "%s", rd) < (int)cap ? 0 : -1;
    }
    free(rd);
    free(rs);
    return rc;
}

/* Allocations live here so that every exit path releases them (atexit):
 * valgrind's leak check runs on the tools in CI. */
static struct {
    mmg_sim *sim;
    mmg_rec_sidecar *sc;
    float *buf;
    FILE *fd;
} G;

static void cleanup(void)
{
    if (G.fd && G.fd != stdout)
        fclose(G.fd);
    mmg_sim_destroy(G.sim);
    free(G.sc);
    free(G.buf);
    memset(&G, 0, sizeof(G));
}

int main(int argc, char **argv)
{
    mmg_sim_params sp;
    mmg_sim *sim = NULL;
    mmg_rec_sidecar *sc;
    double heading = 0.0, duration = -1.0, dwell = -1.0, pos[MAX_POS] = {0.0}, roll = 0.0, pitch = 0.0;
    int npos = 1, csv = 0, quiet = 0, to_stdout = 0, rc;
    const char *out_name = NULL, *sidecar_path = NULL, *comment = NULL, *name, *iv;
    char base[MMG_REC_PATH_MAX], data_path[MMG_REC_PATH_MAX + 8], side_path[MMG_REC_PATH_MAX + 8];
    unsigned long long total, done, nsched, next_event;
    size_t ev = 0;
    FILE *fd = NULL, *fs = NULL;
    float *buf = NULL;
    const size_t chunk = 65536;
    int i = 1;

    cli_prog = "mmg-sim";
    mmg_sim_params_init(&sp);
    while (cli_next(argc, argv, &i, &name, &iv)) {
        const char *v;
        double x;
        if (!name) {
            cli_error("unexpected argument '%s' (see --help)", iv);
            return EXIT_USAGE;
        }
        if (!strcmp(name, "--help") || !strcmp(name, "-h")) {
            usage(stdout);
            return 0;
        }
        if (!strcmp(name, "--csv")) {
            csv = 1;
            continue;
        }
        if (!strcmp(name, "--quiet") || !strcmp(name, "-q")) {
            quiet = 1;
            continue;
        }
        if (!strcmp(name, "--start-steady")) {
            sp.start_at_rest = 0;
            continue;
        }
        v = cli_value(argc, argv, &i, name, iv);
        if (!v)
            return EXIT_USAGE;
        rc = cli_config_option(name, v, &sp.device);
        if (rc < 0)
            return EXIT_USAGE;
        if (rc > 0)
            continue;
        if (!strcmp(name, "-o") || !strcmp(name, "--output")) {
            out_name = v;
        } else if (!strcmp(name, "--sidecar")) {
            sidecar_path = v;
        } else if (!strcmp(name, "--comment")) {
            comment = v;
        } else if (!strcmp(name, "--heading")) {
            if (cli_double(name, v, &heading))
                return EXIT_USAGE;
            heading *= CLI_DEG;
        } else if (!strcmp(name, "--duration")) {
            if (cli_double(name, v, &duration))
                return EXIT_USAGE;
            if (!(duration > 0.0 && duration <= 86400.0)) {
                cli_error("--duration: want 0 < S <= 86400, got %s", v);
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--dwell")) {
            if (cli_double(name, v, &dwell))
                return EXIT_USAGE;
            if (!(dwell > 0.0 && dwell <= 86400.0)) {
                cli_error("--dwell: want 0 < S <= 86400, got %s", v);
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--positions")) {
            npos = cli_list(name, v, pos, MAX_POS);
            if (npos < 0)
                return EXIT_USAGE;
        } else if (!strcmp(name, "--attitude")) {
            double t[2];
            if (cli_list(name, v, t, 2) != 2) {
                cli_error("--attitude wants ROLL,PITCH in degrees");
                return EXIT_USAGE;
            }
            roll = t[0] * CLI_DEG;
            pitch = t[1] * CLI_DEG;
        } else if (!strcmp(name, "--plant")) {
            if (!strcmp(v, "eq7"))
                sp.plant = MMG_SIM_PLANT_EQ7;
            else if (!strcmp(v, "eq4"))
                sp.plant = MMG_SIM_PLANT_EQ4;
            else if (!strcmp(v, "eq3"))
                sp.plant = MMG_SIM_PLANT_EQ3;
            else {
                cli_error("--plant: want eq7, eq4 or eq3, got '%s'", v);
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--seed")) {
            unsigned long long s;
            if (cli_u64(name, v, &s))
                return EXIT_USAGE;
            sp.seed = (uint64_t)s;
        } else if (!strcmp(name, "--feedthrough")) {
            double t[2];
            if (cli_list(name, v, t, 2) != 2) {
                cli_error("--feedthrough wants RE,IM");
                return EXIT_USAGE;
            }
            sp.feedthrough_re = t[0];
            sp.feedthrough_im = t[1];
        } else if (!strcmp(name, "--inertia")) {
            if (vec3(name, v, sp.inertia, 1.0))
                return EXIT_USAGE;
        } else if (!strcmp(name, "--base-rate")) {
            if (vec3(name, v, sp.base_rate, CLI_DEG))
                return EXIT_USAGE;
        } else if (!strcmp(name, "--base-rate-dot")) {
            if (vec3(name, v, sp.base_rate_dot, CLI_DEG))
                return EXIT_USAGE;
        } else {
            /* the scalar options */
            static const char *const scal[] = {"--noise",   "--force-noise", "--quadrature",      "--dc-offset",
                                               "--bias",    "--drive-q",     "--beta-freq",       "--beta-q",
                                               "--beta-pump-ratio", "--drive-amplitude"};
            size_t k;
            for (k = 0; k < sizeof(scal) / sizeof(scal[0]); k++)
                if (!strcmp(name, scal[k]))
                    break;
            if (k == sizeof(scal) / sizeof(scal[0])) {
                cli_error("unknown option '%s' (see --help)", name);
                return EXIT_USAGE;
            }
            if (cli_double(name, v, &x))
                return EXIT_USAGE;
            switch (k) {
            case 0: sp.noise_sigma = x; break;
            case 1: sp.force_noise_density = x; break;
            case 2: sp.quadrature_rad_s = x * CLI_WE; break;
            case 3: sp.dc_offset = x; break;
            case 4: sp.bias_rad_s = x * CLI_WE; break;
            case 5: sp.drive_q = x; break;
            case 6: sp.beta_freq_hz = x; break;
            case 7: sp.beta_q = x; break;
            case 8: sp.beta_pump_ratio = x; break;
            default: sp.drive_amplitude_rad = x * CLI_DEG; break;
            }
        }
    }
    if (!out_name) {
        cli_error("no output: give -o NAME (see --help)");
        return EXIT_USAGE;
    }
    to_stdout = strcmp(out_name, "-") == 0;
    if (to_stdout && !sidecar_path) {
        cli_error("-o - needs --sidecar FILE (the samples go to stdout, the sidecar to FILE)");
        return EXIT_USAGE;
    }
    if (cli_check_config(&sp.device))
        return EXIT_USAGE;
    /* schedule: npos positions of dwell seconds, repeated to fill the duration */
    if (dwell < 0.0)
        dwell = duration > 0.0 ? duration / npos : (npos > 1 ? 30.0 : 10.0);
    if (duration < 0.0)
        duration = dwell * npos;
    total = (unsigned long long)llround(duration * sp.device.sample_rate_hz);
    nsched = (unsigned long long)llround(dwell * sp.device.sample_rate_hz);
    if (total == 0 || nsched == 0) {
        cli_error("the run is shorter than one sample");
        return EXIT_USAGE;
    }
    if ((total + nsched - 1) / nsched > MMG_REC_MAX_EVENTS) {
        cli_error("%llu position events: at most %d (use a longer --dwell)", (total + nsched - 1) / nsched,
                  MMG_REC_MAX_EVENTS);
        return EXIT_USAGE;
    }
    if (!(fabs(roll) < CLI_PI / 2) || !(fabs(pitch) < CLI_PI / 2)) {
        cli_error("--attitude: roll and pitch must be within +-90 deg");
        return EXIT_USAGE;
    }

    sp.heading_rad = heading;
    sp.beta_rad = pos[0] * CLI_DEG;
    sp.roll_rad = roll;
    sp.pitch_rad = pitch;
    atexit(cleanup);
    rc = mmg_sim_create(&sp, &G.sim);
    sim = G.sim;
    if (rc != MMG_OK) {
        char msg[256];
        if (mmg_config_check(&sp.device, msg, sizeof(msg)) != MMG_OK)
            cli_error("simulator: %s", msg);
        else
            cli_error("simulator: %s (%s)", mmg_strerror(rc), cli_err_name(rc));
        return EXIT_USAGE;
    }

    sc = G.sc = malloc(sizeof(*sc));
    buf = G.buf = malloc(chunk * sizeof(float));
    if (!sc || !buf) {
        cli_error("out of memory");
        return 1;
    }
    mmg_rec_sidecar_init(sc);
    snprintf(sc->generator, sizeof(sc->generator), "mmg-sim %u.%u.%u", mmg_version() / 10000,
             mmg_version() / 100 % 100, mmg_version() % 100);
    if (comment)
        snprintf(sc->comment, sizeof(sc->comment), "%s", comment);
    sc->encoding = csv ? MMG_REC_CSV : MMG_REC_F32LE;
    sc->sample_rate_hz = sp.device.sample_rate_hz;
    sc->samples = total;
    sc->config = sp.device;
    sc->config.output_ring = 0; /* a replay option, not a property of the recording */
    sc->nevents = (size_t)((total + nsched - 1) / nsched);
    for (ev = 0; ev < sc->nevents; ev++) {
        mmg_rec_event *e = &sc->events[ev];
        e->index = ev * nsched;
        e->beta_rad = pos[ev % (size_t)npos] * CLI_DEG;
        e->roll_rad = roll;
        e->pitch_rad = pitch;
    }
    {
        mmg_rec_truth *t = &sc->truth;
        t->present = 1;
        t->heading_rad = heading;
        t->plant = sp.plant;
        t->start_at_rest = sp.start_at_rest;
        t->noise_sigma = sp.noise_sigma;
        t->force_noise_density = sp.force_noise_density;
        t->quadrature_rad_s = sp.quadrature_rad_s;
        t->feedthrough_re = sp.feedthrough_re;
        t->feedthrough_im = sp.feedthrough_im;
        t->dc_offset = sp.dc_offset;
        t->bias_rad_s = sp.bias_rad_s;
        t->seed = (unsigned long long)sp.seed;
        t->drive_q = sp.drive_q;
        t->drive_amplitude_rad = sp.drive_amplitude_rad;
        memcpy(t->inertia, sp.inertia, sizeof(t->inertia));
        memcpy(t->base_rate, sp.base_rate, sizeof(t->base_rate));
        memcpy(t->base_rate_dot, sp.base_rate_dot, sizeof(t->base_rate_dot));
        t->beta_freq_hz = sp.beta_freq_hz;
        t->beta_q = sp.beta_q;
        t->beta_pump_ratio = sp.beta_pump_ratio;
    }

    /* file names */
    if (to_stdout) {
        snprintf(sc->data, sizeof(sc->data), "-");
        snprintf(side_path, sizeof(side_path), "%s", sidecar_path);
    } else {
        if (mmg_rec_strip_ext(out_name, base, sizeof(base))) {
            cli_error("output name too long");
            return EXIT_USAGE;
        }
        snprintf(data_path, sizeof(data_path), "%s%s", base, csv ? ".csv" : ".f32");
        if (sidecar_path)
            snprintf(side_path, sizeof(side_path), "%s", sidecar_path);
        else
            snprintf(side_path, sizeof(side_path), "%s.json", base);
        /* sc->data is set once the data file exists (data_name()) */
    }

    if (to_stdout) {
        /* the sidecar first, so that a reader at the other end of a pipe can
         * start: the truth rates are the simulator's at each orientation */
        for (ev = 0; ev < sc->nevents; ev++) {
            mmg_sim_truth tr;
            const mmg_rec_event *e = &sc->events[ev];
            mmg_sim_set_orientation(sim, heading, e->beta_rad, e->roll_rad, e->pitch_rad);
            tr.struct_size = sizeof(tr);
            mmg_sim_get_truth(sim, &tr);
            sc->events[ev].truth_rate_rad_s = tr.rate_rad_s;
            sc->events[ev].has_truth_rate = 1;
        }
        mmg_sim_set_orientation(sim, heading, sc->events[0].beta_rad, roll, pitch);
        fs = fopen(side_path, "w");
        if (!fs || mmg_rec_write_sidecar(fs, sc) || fclose(fs)) {
            cli_error("cannot write %s: %s", side_path, strerror(errno));
            return 1;
        }
        fs = NULL;
        fd = stdout;
    } else {
        fd = G.fd = fopen(data_path, "wb");
        if (!fd) {
            cli_error("cannot create %s: %s", data_path, strerror(errno));
            return 1;
        }
        if (data_name(data_path, side_path, sc->data, sizeof(sc->data))) {
            cli_error("cannot name %s relative to %s", data_path, side_path);
            return 1;
        }
    }

    ev = 0;
    next_event = 0;
    for (done = 0; done < total;) {
        size_t n = (size_t)(total - done < chunk ? total - done : chunk);
        if (ev < sc->nevents && done == next_event) {
            const mmg_rec_event *e = &sc->events[ev];
            mmg_sim_truth tr;
            if (ev > 0 && (rc = mmg_sim_set_orientation(sim, heading, e->beta_rad, e->roll_rad, e->pitch_rad))) {
                cli_error("simulator: %s", mmg_strerror(rc));
                return 1;
            }
            if (!to_stdout) {
                tr.struct_size = sizeof(tr);
                mmg_sim_get_truth(sim, &tr);
                sc->events[ev].truth_rate_rad_s = tr.rate_rad_s;
                sc->events[ev].has_truth_rate = 1;
            }
            ev++;
            next_event = ev < sc->nevents ? sc->events[ev].index : total;
        }
        if (ev < sc->nevents && next_event - done < n)
            n = (size_t)(next_event - done);
        mmg_sim_generate_f32(sim, buf, n);
        if ((csv ? mmg_rec_write_csv(fd, buf, n) : mmg_rec_write_f32le(fd, buf, n)) != 0) {
            cli_error("cannot write %s: %s", to_stdout ? "stdout" : data_path, strerror(errno));
            return 1;
        }
        done += n;
    }
    G.fd = NULL;
    if (fflush(fd) || (!to_stdout && fclose(fd))) {
        cli_error("cannot write %s: %s", to_stdout ? "stdout" : data_path, strerror(errno));
        return 1;
    }
    if (!to_stdout) {
        /* written last: a run that failed half-way leaves no sidecar that
         * would claim samples that are not there */
        fs = fopen(side_path, "w");
        if (!fs || mmg_rec_write_sidecar(fs, sc) || fclose(fs)) {
            cli_error("cannot write %s: %s", side_path, strerror(errno));
            return 1;
        }
    }
    if (!quiet)
        fprintf(stderr, "mmg-sim: %llu samples (%.3f s at %.0f Hz), %lu position event(s), heading %.4f deg -> %s%s%s\n",
                total, (double)total / sp.device.sample_rate_hz, sp.device.sample_rate_hz,
                (unsigned long)sc->nevents, heading / CLI_DEG, to_stdout ? "stdout" : data_path,
                " + ", side_path);
    return 0;
}
