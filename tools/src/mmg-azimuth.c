/* mmg-azimuth: replay a recording (or stdin) through libmmg and report the
 * true-north azimuth. Reads the config and the position events from the
 * sidecar (or flags), shows progress on stderr, prints a human-readable
 * result or --json. A bad recording gives one line on stderr and exit 3. */
#define _POSIX_C_SOURCE 200809L /* isatty, fileno, clock_gettime */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "mmg/mmg.h"
#include "recording.h"
#include "replay.h"

#define MAX_POS 64
#define BLOCK 65536

static void usage(FILE *f)
{
    fputs("usage: mmg-azimuth [options] RECORDING\n"
          "Replay a recording through libmmg and report the true-north azimuth.\n"
          "RECORDING is NAME.f32 or NAME.csv (the sidecar NAME.json is read), the sidecar\n"
          "NAME.json itself, or '-' for stdin (with --sidecar FILE or --no-sidecar).\n"
          "\n"
          "Input:\n"
          "  --sidecar FILE         read the config, positions and truth from FILE\n"
          "  --no-sidecar           no sidecar: the config is the default profile plus the\n"
          "                         flags below, positions from --positions/--dwell\n"
          "  --format f32|csv       sample encoding without a sidecar (default: from the\n"
          "                         extension, .csv = csv, else f32 little-endian)\n"
          "  --samples N            expected sample count without a sidecar (checked)\n"
          "  --positions LIST       turntable angles beta, deg, one every --dwell seconds\n"
          "                         (replaces the sidecar's position events)\n"
          "  --dwell S              seconds per position (default 30)\n"
          "  --attitude ROLL,PITCH  body roll and pitch, deg, for every position\n"
          "  --allow-nan            replay non-finite samples as missing (the library's\n"
          "                         behaviour) and only warn; default: refuse the recording\n"
          "  --calibration TABLE    load a calibration table (mmg-cal build)\n"
          "  --temperature C        device temperature for the table, deg C\n"
          "\n"
          "Output:\n"
          "  --json                 the result as one JSON object on stdout\n"
          "  --check-truth K        exit 4 unless |error| <= K sigma against the sidecar's\n"
          "                         truth (either branch when the result is AMBIGUOUS)\n"
          "  --dump-ux FILE         write every decimated output z(t) as CSV\n"
          "                         t_s,ux,z_re,z_im,beta_rad with ux = U_x = -Im z\n"
          "                         (the paper's filtered output, chain gain at DC removed)\n"
          "  --dump-every K         keep every K-th output in the dump (default 1)\n"
          "  --progress-every S     when stderr is not a terminal, a progress line every S\n"
          "                         seconds of data (default 10; 0 = none). A terminal gets\n"
          "                         a one-line progress bar.\n"
          "  --quiet                no progress, no notes\n"
          "\n",
          f);
    cli_config_help(f);
    fputs("\nConfig flags given with a sidecar override its values (a note says which).\n"
          "A pipe: mmg-sim ... -o - --sidecar S.json | mmg-azimuth - --sidecar S.json\n"
          "\n"
          "Exit status: 0 ok; 1 library or I/O failure; 2 bad command line; 3 bad recording\n"
          "(truncated, non-finite samples without --allow-nan, sidecar missing, invalid or\n"
          "disagreeing with the data); 4 --check-truth failed.\n"
          "Example: mmg-sim --heading 30 -o run && mmg-azimuth run.f32\n",
          f);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wrap2pi(double a)
{
    double r = fmod(a, 2.0 * CLI_PI);
    return r < 0.0 ? r + 2.0 * CLI_PI : r;
}

/* Degrees for display in [0, 360): a heading a hair below 2π must not print as "360.000". */
static double disp_deg(double rad)
{
    double d = rad / CLI_DEG;
    return d >= 359.9995 ? d - 360.0 : d;
}

static void progress(int tty, double frac, double t, const mmg_azimuth *az, int final)
{
    char head[64];
    if (az->state == MMG_STATE_SETTLING || !isfinite(az->azimuth_rad))
        snprintf(head, sizeof(head), "heading --");
    else
        snprintf(head, sizeof(head), "heading %7.3f deg +- %.3f", disp_deg(az->azimuth_rad),
                 az->sigma_rad / CLI_DEG);
    if (tty) {
        char bar[31];
        int k, w = frac >= 0.0 ? (int)(frac * 30.0 + 0.5) : 0;
        for (k = 0; k < 30; k++)
            bar[k] = k < w ? '#' : '.';
        bar[30] = '\0';
        if (frac >= 0.0)
            fprintf(stderr, "\r[%s] %5.1f%% %8.1f s  %s  %-10s", bar, 100.0 * frac, t, head,
                    cli_state_name(az->state));
        else
            fprintf(stderr, "\r%8.1f s  %s  %-10s", t, head, cli_state_name(az->state));
        if (final)
            fputc('\n', stderr);
    } else {
        if (frac >= 0.0)
            fprintf(stderr, "mmg-azimuth: %5.1f%%  t = %.1f s  %s  %s\n", 100.0 * frac, t, head,
                    cli_state_name(az->state));
        else
            fprintf(stderr, "mmg-azimuth: t = %.1f s  %s  %s\n", t, head, cli_state_name(az->state));
    }
    fflush(stderr);
}

static void json_num(const char *key, double v, int comma)
{
    printf("  \"%s\": ", key);
    mmg_json_write_number(stdout, v);
    if (comma)
        fputs(",\n", stdout);
}

/* Everything allocated lives here so that every exit path, early ones
 * included, releases it (atexit): valgrind's leak check is part of CI. */
static struct {
    mmg_replay rp;
    mmg *h;
    void *cal_blob;
    FILE *dump;
    float *fbuf;
    double *dbuf;
    mmg_output *obuf;
} G;

static void cleanup(void)
{
    if (G.dump)
        fclose(G.dump);
    mmg_destroy(G.h);
    free(G.cal_blob);
    mmg_replay_free(&G.rp);
    free(G.fbuf);
    free(G.dbuf);
    free(G.obuf);
    memset(&G, 0, sizeof(G));
}

int main(int argc, char **argv)
{
    mmg_rec_sidecar *sc = NULL;
    mmg_config cfg;
    mmg *h = NULL;
    mmg_azimuth az;
    mmg_replay_nan ns;
    mmg_replay_feed feed;
    const char *input, *dump_path = NULL, *cal_path = NULL, *name, *iv;
    char err[512];
    char overridden[512] = "";
    int encoding, npos = 0, have_att = 0;
    int tty, rc, i = 1, have_sidecar = 0;
    double pos[MAX_POS], dwell = 30.0, roll = 0.0, pitch = 0.0, progress_every = 10.0, check_k = -1.0;
    double temperature = (double)NAN, t_conv = -1.0, last_wall = 0.0, next_line = 0.0;
    long dump_every = 1;
    unsigned long long expected = 0, fed = 0, dumped = 0, nout = 0;
    int have_expected = 0;
    size_t ev = 0;
    size_t cal_len = 0;
    FILE *dump = NULL;
    float *fbuf = NULL;
    double *dbuf = NULL;
    mmg_output *obuf = NULL;
    const size_t ocap = 4096;
    mmg_replay_opts ro;

    cli_prog = "mmg-azimuth";
    mmg_replay_opts_init(&ro);
    while (cli_next(argc, argv, &i, &name, &iv)) {
        const char *v;
        /* RECORDING, --sidecar, --no-sidecar, --format, --json, --quiet, --allow-nan, config flags */
        if ((rc = mmg_replay_opts_parse(&ro, argc, argv, &i, name, iv)) < 0)
            return EXIT_USAGE;
        if (rc > 0)
            continue;
        if (!name) {
            cli_error("more than one recording given ('%s' and '%s')", ro.input, iv);
            return EXIT_USAGE;
        }
        if (!strcmp(name, "--help") || !strcmp(name, "-h")) {
            usage(stdout);
            return 0;
        }
        v = cli_value(argc, argv, &i, name, iv);
        if (!v)
            return EXIT_USAGE;
        if (!strcmp(name, "--samples")) {
            if (cli_u64(name, v, &expected))
                return EXIT_USAGE;
            have_expected = 1;
        } else if (!strcmp(name, "--positions")) {
            npos = cli_list(name, v, pos, MAX_POS);
            if (npos < 0)
                return EXIT_USAGE;
        } else if (!strcmp(name, "--dwell")) {
            if (cli_double(name, v, &dwell))
                return EXIT_USAGE;
            if (!(dwell > 0.0)) {
                cli_error("--dwell must be positive");
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--attitude")) {
            double t[2];
            if (cli_list(name, v, t, 2) != 2 || !(fabs(t[0]) < 90.0) || !(fabs(t[1]) < 90.0)) {
                cli_error("--attitude wants ROLL,PITCH in degrees, each within +-90");
                return EXIT_USAGE;
            }
            roll = t[0] * CLI_DEG;
            pitch = t[1] * CLI_DEG;
            have_att = 1;
        } else if (!strcmp(name, "--calibration"))
            cal_path = v;
        else if (!strcmp(name, "--temperature")) {
            if (cli_double(name, v, &temperature))
                return EXIT_USAGE;
        } else if (!strcmp(name, "--check-truth")) {
            if (cli_double(name, v, &check_k))
                return EXIT_USAGE;
            if (!(check_k > 0.0)) {
                cli_error("--check-truth wants a positive number of sigmas");
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--dump-ux"))
            dump_path = v;
        else if (!strcmp(name, "--dump-every")) {
            if (cli_int(name, v, 1, 1000000, &dump_every))
                return EXIT_USAGE;
        } else if (!strcmp(name, "--progress-every")) {
            if (cli_double(name, v, &progress_every))
                return EXIT_USAGE;
            if (progress_every < 0.0) {
                cli_error("--progress-every must be >= 0");
                return EXIT_USAGE;
            }
        } else {
            cli_error("unknown option '%s' (see --help)", name);
            return EXIT_USAGE;
        }
    }
    input = ro.input;
    if (!input) {
        cli_error("no recording given (see --help)");
        return EXIT_USAGE;
    }
    if (!isnan(temperature) && !cal_path) {
        cli_error("--temperature needs --calibration TABLE");
        return EXIT_USAGE;
    }

    atexit(cleanup);
    fbuf = G.fbuf = malloc(BLOCK * sizeof(float));
    dbuf = G.dbuf = malloc(BLOCK * sizeof(double));
    obuf = G.obuf = malloc(ocap * sizeof(mmg_output));
    if (!fbuf || !dbuf || !obuf) {
        cli_error("out of memory");
        return 1;
    }

    /* ---- where the sidecar and the data are ---- */
    if (strcmp(input, "-") == 0 && ro.sidecar) {
        /* in `mmg-sim -o - --sidecar S | mmg-azimuth - --sidecar S` both
         * start at once; mmg-sim writes S before the first sample, so once
         * a byte has arrived S is complete */
        int c = getc(stdin);
        if (c != EOF)
            ungetc(c, stdin);
    }
    rc = mmg_replay_open(&G.rp, input, ro.sidecar, ro.no_sidecar, ro.encoding, ro.quiet, err, sizeof(err));
    if (rc) {
        cli_error("%s", err);
        return rc;
    }
    sc = G.rp.sc;
    have_sidecar = G.rp.have_sidecar;
    encoding = G.rp.encoding;
    if (have_expected && have_sidecar && expected != G.rp.expected) {
        cli_error("--samples %llu contradicts the sidecar's %llu", expected, G.rp.expected);
        return EXIT_USAGE;
    }
    if (have_expected && !have_sidecar) {
        G.rp.expected = expected;
        G.rp.have_expected = 1;
    }
    if (mmg_replay_opts_apply(&ro, &G.rp, &cfg, overridden, sizeof(overridden)))
        return EXIT_USAGE;
    if (overridden[0] && !ro.quiet)
        cli_warn("%s overrides the sidecar", overridden);
    if (npos > 0) {
        /* positions from the flags: one every dwell seconds from sample 0 */
        unsigned long long step = (unsigned long long)llround(dwell * cfg.sample_rate_hz);
        int k;
        if (step == 0) {
            cli_error("--dwell is shorter than one sample");
            return EXIT_USAGE;
        }
        for (k = 0; k < npos; k++) {
            memset(&sc->events[k], 0, sizeof(sc->events[k]));
            sc->events[k].index = (unsigned long long)k * step;
            sc->events[k].beta_rad = pos[k] * CLI_DEG;
        }
        sc->nevents = (size_t)npos;
    }
    if (have_att) {
        size_t k;
        for (k = 0; k < sc->nevents; k++) {
            sc->events[k].roll_rad = roll;
            sc->events[k].pitch_rad = pitch;
        }
    }
    if (have_sidecar && cfg.sample_rate_hz != sc->sample_rate_hz) {
        cli_error("--sample-rate %.17g contradicts the recording's sample_rate_hz %.17g", cfg.sample_rate_hz,
                  sc->sample_rate_hz);
        return EXIT_USAGE;
    }
    if (dump_path)
        cfg.output_ring = (int)ocap * 4;
    if (cli_check_config(&cfg))
        return have_sidecar && !overridden[0] ? EXIT_DATA : EXIT_USAGE;

    /* ---- the data against the sidecar, before any work ---- */
    rc = mmg_replay_check_size(&G.rp, err, sizeof(err));
    if (rc) {
        cli_error("%s", err);
        return rc;
    }
    expected = G.rp.expected;
    have_expected = G.rp.have_expected;
    if (mmg_replay_open_data(&G.rp, err, sizeof(err))) {
        cli_error("%s", err);
        return EXIT_DATA;
    }

    /* ---- the handle ---- */
    rc = mmg_create(&cfg, &G.h);
    h = G.h;
    if (rc != MMG_OK) {
        cli_error("mmg_create: %s (%s)", mmg_strerror(rc), cli_err_name(rc));
        return 1;
    }
    if (cal_path) {
        char *blob;
        rc = mmg_rec_read_file(cal_path, (size_t)1 << 26, &blob, &cal_len, err, sizeof(err));
        if (rc) {
            cli_error("%s", err);
            return EXIT_DATA;
        }
        G.cal_blob = blob;
        rc = mmg_load_calibration(h, G.cal_blob, cal_len);
        if (rc != MMG_OK) {
            cli_error("%s: %s (%s)", cal_path, mmg_strerror(rc), cli_err_name(rc));
            return EXIT_DATA;
        }
        if (!isnan(temperature) && (rc = mmg_set_temperature(h, temperature)) != MMG_OK) {
            cli_error("--temperature %g: %s (%s)", temperature, mmg_strerror(rc), cli_err_name(rc));
            return EXIT_DATA;
        }
    }
    if (dump_path) {
        dump = G.dump = fopen(dump_path, "w");
        if (!dump) {
            cli_error("cannot create %s: %s", dump_path, strerror(errno));
            return 1;
        }
        fprintf(dump, "# mmg-azimuth decimated output of %s: U_x = -Im z (chain gain at DC removed)\n"
                      "t_s,ux,z_re,z_im,beta_rad\n", input);
    }

    tty = !ro.quiet && isatty(fileno(stderr));
    if (ro.quiet)
        progress_every = 0.0;
    next_line = progress_every;
    az.struct_size = sizeof(az);
    mmg_get_azimuth(h, &az);
    last_wall = now_s();

    /* ---- replay ---- */
    mmg_replay_feed_init(&feed, fbuf, dbuf, BLOCK, cfg.sample_rate_hz, have_sidecar ? "the sidecar" : "--samples");
    feed.tty = tty;
    while ((rc = mmg_replay_next(&G.rp, &feed)) > 0) {
        size_t k;
        /* position events exactly at their sample index */
        for (ev = feed.ev; ev < feed.ev + feed.due; ev++) {
            const mmg_rec_event *e = &sc->events[ev];
            /* at sample 0 the handle already is at beta = 0, level:
             * announcing it again would only add settling */
            if (!(feed.fed == 0 && e->beta_rad == 0.0)) {
                rc = mmg_set_position(h, e->beta_rad);
                if (rc != MMG_OK) {
                    cli_error("position event %lu (sample %llu, beta %.3f deg): %s", (unsigned long)ev, e->index,
                              e->beta_rad / CLI_DEG, mmg_strerror(rc));
                    return rc == MMG_E_POSITIONS ? EXIT_DATA : 1;
                }
            }
            if (e->roll_rad != 0.0 || e->pitch_rad != 0.0 || ev > 0) {
                rc = mmg_set_attitude(h, e->roll_rad, e->pitch_rad);
                if (rc != MMG_OK) {
                    cli_error("position event %lu: attitude: %s", (unsigned long)ev, mmg_strerror(rc));
                    return rc == MMG_E_POSITIONS ? EXIT_DATA : 1;
                }
            }
        }
        mmg_replay_feed_run(&G.rp, &feed, h);
        fed = feed.fed;
        if (fed % feed.poll == 0) {
            double t = (double)fed / cfg.sample_rate_hz;
            mmg_get_azimuth(h, &az);
            if (t_conv < 0.0 && az.state == MMG_STATE_CONVERGED)
                t_conv = az.elapsed_s;
            if (tty) {
                double w = now_s();
                if (w - last_wall >= 0.1) {
                    last_wall = w;
                    progress(1, have_expected ? (double)fed / (double)expected : -1.0, t, &az, 0);
                }
            } else if (progress_every > 0.0 && t >= next_line) {
                next_line += progress_every * floor((t - next_line) / progress_every + 1.0);
                progress(0, have_expected ? (double)fed / (double)expected : -1.0, t, &az, 0);
            }
        }
        if (dump) {
            size_t got_out;
            do {
                mmg_read_output(h, obuf, ocap, &got_out);
                for (k = 0; k < got_out; k++, nout++)
                    if (nout % (unsigned long long)dump_every == 0) {
                        fprintf(dump, "%.9f,%.9g,%.9g,%.9g,%.9g\n", obuf[k].t_s, -obuf[k].z_im, obuf[k].z_re,
                                obuf[k].z_im, obuf[k].beta_rad);
                        dumped++;
                    }
            } while (got_out == ocap);
        }
    }
    if (rc < 0)
        return EXIT_DATA;
    fed = feed.fed;
    ev = feed.ev;
    ns = feed.nan;
    mmg_replay_close_data(&G.rp);
    mmg_get_azimuth(h, &az);
    if (t_conv < 0.0 && az.state == MMG_STATE_CONVERGED)
        t_conv = az.elapsed_s;
    if (tty)
        progress(1, 1.0, (double)fed / cfg.sample_rate_hz, &az, 1);

    if (mmg_replay_check_end(&G.rp, &feed))
        return EXIT_DATA;
    if (fed == 0) {
        cli_error("%s: no samples", mmg_replay_data_name(&G.rp));
        return EXIT_DATA;
    }
    if (ev < sc->nevents) {
        cli_error("position event %lu at sample %llu is beyond the %llu samples", (unsigned long)ev,
                  sc->events[ev].index, fed);
        return EXIT_DATA;
    }
    if (dump) {
        if (mmg_output_dropped(h))
            cli_warn("%llu outputs were lost from the ring", mmg_output_dropped(h));
        G.dump = NULL;
        if (fclose(dump)) {
            cli_error("cannot write %s: %s", dump_path, strerror(errno));
            return 1;
        }
    }
    if (ns.samples) {
        if (!ro.allow_nan) {
            cli_error("%llu non-finite or out-of-range samples in %llu run(s) (longest %llu, first at sample "
                      "%llu): refusing the recording (--allow-nan replays them as missing)",
                      ns.samples, ns.runs, ns.longest, ns.first);
            return EXIT_DATA;
        }
        if (!ro.quiet)
            cli_warn("%llu non-finite or out-of-range samples in %llu run(s) (longest %llu, first at sample %llu) "
                     "were treated as missing; the library rejected %llu",
                     ns.samples, ns.runs, ns.longest, ns.first, az.rejected);
    }

    /* ---- result ---- */
    {
        const mmg_rec_truth *t = &sc->truth;
        double err_rad = (double)NAN, err_alt = (double)NAN, err_used = (double)NAN, nsig = (double)NAN;
        int truth_ok = 1;
        char fl[256];
        cli_flags_str(az.flags, fl, sizeof(fl));
        if (t->present && az.state != MMG_STATE_SETTLING) {
            err_rad = remainder(az.azimuth_rad - wrap2pi(t->heading_rad), 2.0 * CLI_PI);
            err_alt = remainder(az.azimuth_alt_rad - wrap2pi(t->heading_rad), 2.0 * CLI_PI);
            err_used = err_rad;
            if ((az.flags & MMG_FLAG_AMBIGUOUS) && fabs(err_alt) < fabs(err_rad))
                err_used = err_alt;
            nsig = fabs(err_used) / az.sigma_rad;
        }
        if (check_k > 0.0) {
            if (!t->present) {
                cli_error("--check-truth: the recording has no truth");
                return EXIT_DATA;
            }
            truth_ok = az.state != MMG_STATE_SETTLING && isfinite(nsig) && nsig <= check_k;
        }
        if (ro.json) {
            printf("{\n  \"input\": ");
            mmg_json_write_string(stdout, input);
            printf(",\n  \"encoding\": \"%s\",\n  \"samples\": %llu,\n", mmg_rec_encoding_name(encoding), fed);
            json_num("sample_rate_hz", cfg.sample_rate_hz, 1);
            json_num("duration_s", (double)fed / cfg.sample_rate_hz, 1);
            printf("  \"method\": \"%s\",\n  \"state\": \"%s\",\n  \"flags\": \"%s\",\n",
                   cfg.method == MMG_METHOD_CENTER ? "center" : "model", cli_state_name(az.state), fl);
            json_num("azimuth_deg", az.azimuth_rad / CLI_DEG, 1);
            json_num("sigma_deg", az.sigma_rad / CLI_DEG, 1);
            json_num("azimuth_alt_deg", az.azimuth_alt_rad / CLI_DEG, 1);
            json_num("azimuth_rad", az.azimuth_rad, 1);
            json_num("sigma_rad", az.sigma_rad, 1);
            json_num("rate_rad_s", az.rate_rad_s, 1);
            json_num("rate_sigma_rad_s", az.rate_sigma_rad_s, 1);
            json_num("quadrature_rad_s", az.quadrature_rad_s, 1);
            json_num("quadrature_sigma_rad_s", az.quadrature_sigma_rad_s, 1);
            json_num("feedthrough_re", az.feedthrough_re, 1);
            json_num("feedthrough_im", az.feedthrough_im, 1);
            json_num("bias_rad_s", az.bias_rad_s, 1);
            json_num("bias_sigma_rad_s", az.bias_sigma_rad_s, 1);
            json_num("center", az.center, 1);
            json_num("swing", az.swing, 1);
            json_num("mismatch_chi2", az.mismatch_chi2, 1);
            json_num("elapsed_s", az.elapsed_s, 1);
            json_num("time_to_target_s", t_conv >= 0.0 ? t_conv : (double)NAN, 1);
            json_num("target_sigma_deg", cfg.target_sigma_rad / CLI_DEG, 1);
            printf("  \"positions\": %u,\n  \"position_events\": %lu,\n  \"used\": %llu,\n  \"rejected\": %llu,\n",
                   az.positions, (unsigned long)sc->nevents, az.used, az.rejected);
            printf("  \"nonfinite\": {\"samples\": %llu, \"runs\": %llu, \"longest\": %llu}", ns.samples, ns.runs,
                   ns.longest);
            if (dump)
                printf(",\n  \"dumped_outputs\": %llu", dumped);
            if (t->present) {
                printf(",\n  \"truth\": {\"heading_deg\": ");
                mmg_json_write_number(stdout, t->heading_rad / CLI_DEG);
                printf(", \"error_deg\": ");
                mmg_json_write_number(stdout, err_used / CLI_DEG);
                printf(", \"error_sigma\": ");
                mmg_json_write_number(stdout, nsig);
                printf("}");
            }
            printf("\n}\n");
        } else {
            printf("recording   %s: %s, %llu samples, %.3f s at %.0f Hz, %lu position event(s)\n", input,
                   mmg_rec_encoding_name(encoding), fed, (double)fed / cfg.sample_rate_hz, cfg.sample_rate_hz,
                   (unsigned long)sc->nevents);
            printf("method      %s\n", cfg.method == MMG_METHOD_CENTER ? "center of oscillations (the paper's)"
                                                                       : "bias-rejecting regression (model)");
            if (az.state == MMG_STATE_SETTLING) {
                printf("heading     no estimate yet: still settling after %.3f s\n", az.elapsed_s);
            } else {
                printf("heading     %.3f deg +- %.3f deg (1 sigma)", disp_deg(az.azimuth_rad), az.sigma_rad / CLI_DEG);
                if (az.flags & MMG_FLAG_AMBIGUOUS)
                    printf("   [or %.3f deg: single direction, ambiguous]", disp_deg(az.azimuth_alt_rad));
                printf("\n");
            }
            printf("state       %s", cli_state_name(az.state));
            if (t_conv >= 0.0)
                printf(" (sigma <= %.3f deg after %.1f s)\n", cfg.target_sigma_rad / CLI_DEG, t_conv);
            else
                printf(" (sigma <= %.3f deg not reached)\n", cfg.target_sigma_rad / CLI_DEG);
            printf("positions   %u direction(s)%s\n", az.positions,
                   (az.flags & MMG_FLAG_BIAS_ESTIMATED) ? ", mechanical bias estimated" : "");
            if (az.state != MMG_STATE_SETTLING) {
                printf("rate        %.6e rad/s +- %.2e (%.4f Earth rates)\n", az.rate_rad_s, az.rate_sigma_rad_s,
                       az.rate_rad_s / CLI_WE);
                printf("quadrature  %.6e rad/s +- %.2e (%.3f Earth rates)\n", az.quadrature_rad_s,
                       az.quadrature_sigma_rad_s, az.quadrature_rad_s / CLI_WE);
                if (az.flags & MMG_FLAG_BIAS_ESTIMATED)
                    printf("bias        %.6e rad/s +- %.2e\n", az.bias_rad_s, az.bias_sigma_rad_s);
                if (cfg.method == MMG_METHOD_MODEL)
                    printf("feedthrough %.6f %+.6fi output units\n", az.feedthrough_re, az.feedthrough_im);
                printf("U_x         center %.6g, swing %.6g output units\n", az.center, az.swing);
            }
            printf("samples     %llu used by the current position, %llu rejected\n", az.used, az.rejected);
            printf("flags       %s\n", fl);
            if (t->present && az.state != MMG_STATE_SETTLING)
                printf("truth       heading %.3f deg: error %+.3f deg (%.2f sigma)%s\n", t->heading_rad / CLI_DEG,
                       err_used / CLI_DEG, nsig, err_used != err_rad ? ", on the other branch" : "");
        }
        if (!truth_ok) {
            if (az.state == MMG_STATE_SETTLING)
                cli_error("--check-truth: no estimate (still settling)");
            else
                cli_error("--check-truth: error %+.4f deg is %.2f sigma (sigma %.4f deg), more than %g", err_used / CLI_DEG,
                          nsig, az.sigma_rad / CLI_DEG, check_k);
            return EXIT_CHECK;
        }
    }
    if (fflush(stdout) || ferror(stdout)) {
        cli_error("cannot write the result: %s", strerror(errno));
        return 1;
    }
    return 0;
}
