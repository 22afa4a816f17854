/* mmg-allan: overlapping Allan deviation of the demodulated rate channel of
 * a recording, with the angle-random-walk and bias-instability estimates.
 *
 * The rate channel (docs/tools.md): libmmg's decimated, filtered output z(t)
 * (mmg_read_output; chain gain at DC removed) of one position, after the
 * library's settling and the plant's slowest Floquet transient; the beat
 * phasor B·e^{iΔt} fitted by least squares on that stretch is removed and
 * the rest is converted to rate through the exact DC gain of the plant,
 * g_dc = dc_q·forcing_per_rate (mmg_cal_steady), using
 * DC = b_f + g_dc·(q − iΦ̇y):
 *     r(t) = −Im((z(t) − B·e^{iΔt}) / g_dc)      [rad/s]
 * Its mean is Φ̇y + b_m − Im(b_f/g_dc); the constant does not change σ(τ). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "allan.h"
#include "cli.h"
#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "recording.h"
#include "replay.h"

#define BLOCK 65536
#define MAXPTS 512
#define RAD2DEG (180.0 / CLI_PI)

static void usage(FILE *f)
{
    fputs("usage: mmg-allan [options] RECORDING\n"
          "       mmg-allan --series FILE --series-rate HZ [options]\n"
          "Overlapping Allan deviation of the demodulated rate channel of a recording\n"
          "(sidecar and data located as by mmg-azimuth), with the angle random walk (ARW),\n"
          "bias instability and rate random walk read off the curve.\n"
          "\n"
          "The rate channel, rad/s: r(t) = -Im((z(t) - B e^{i Delta t}) / g_dc), with z(t)\n"
          "libmmg's decimated, filtered output (mmg_read_output, chain DC gain removed) of\n"
          "one position, B the beat phasor fitted on that stretch, and\n"
          "g_dc = dc_q * forcing_per_rate the plant's exact DC gain (mmg_cal_steady), from\n"
          "DC = b_f + g_dc (q - i dPhi_y). Its mean is the rate plus the constant\n"
          "-Im(b_f/g_dc), which does not change sigma(tau). Sample period: the decimated\n"
          "output interval. Below ~1/(filter cutoff) the curve shows the low-pass filter.\n"
          "\n"
          "Options:\n"
          "  --sidecar FILE, --no-sidecar, --format f32|csv, --allow-nan   as mmg-azimuth\n"
          "  --position K           use position event K's stretch (default: the longest)\n"
          "  --skip S               extra seconds skipped after the library's settling\n"
          "                         (default: 7 time constants of the plant's slowest\n"
          "                         Floquet mode, from mmg_cal_steady)\n"
          "  --series FILE          a plain rate series instead (CSV, one value per line,\n"
          "                         any unit; '-' = stdin), sampled at --series-rate HZ\n"
          "  --per-decade N         averaging times per decade (default 10)\n"
          "  --tau-min S            read the noise terms only at tau >= S (default: 10/f_c,\n"
          "                         f_c the chain's low-pass cutoff; 0 for --series)\n"
          "  --csv                  the curve as CSV: tau_s,adev,adev_deg_h,slope,terms,rel_err\n"
          "  --json                 curve and estimates as JSON\n"
          "  --dump-rate FILE       write the rate series as CSV t_s,rate_rad_s\n"
          "  --quiet                no notes on stderr\n"
          "\n",
          f);
    cli_config_help(f);
    fputs("\nARW N: sigma(tau) = N/sqrt(tau) fitted where the local slope is -1/2 +- 0.15,\n"
          "  in rad/sqrt(s) and deg/sqrt(h) (x 180/pi x 60).\n"
          "Bias instability: the minimum of sigma(tau) / 0.664, rad/s and deg/h; flagged as\n"
          "  an upper bound when the minimum is the longest tau (not reached).\n"
          "Rate random walk K: sigma(tau) = K sqrt(tau/3) where the slope is +1/2 +- 0.15.\n"
          "Only points with at least 4 independent averages are used for the estimates.\n"
          "\nExit status: 0 ok; 1 library or I/O failure; 2 bad command line; 3 bad recording\n"
          "or too short a stretch (fewer than 16 outputs).\n",
          f);
}

static struct {
    mmg_replay rp;
    mmg *h;
    float *fbuf;
    double *dbuf, *t, *zr, *zi, *rate;
    int *seg;
    mmg_output *obuf;
} G;

static void cleanup(void)
{
    mmg_destroy(G.h);
    mmg_replay_free(&G.rp);
    free(G.fbuf);
    free(G.dbuf);
    free(G.t);
    free(G.zr);
    free(G.zi);
    free(G.rate);
    free(G.seg);
    free(G.obuf);
    memset(&G, 0, sizeof(G));
}

/* Growable arrays of the kept outputs. */
static size_t cap_out = 0, n_out = 0;

static int keep(double t, double zr, double zi, int seg)
{
    if (n_out == cap_out) {
        size_t nc = cap_out ? 2 * cap_out : 65536;
        double *a = realloc(G.t, nc * sizeof(double));
        if (!a)
            return -1;
        G.t = a;
        a = realloc(G.zr, nc * sizeof(double));
        if (!a)
            return -1;
        G.zr = a;
        a = realloc(G.zi, nc * sizeof(double));
        if (!a)
            return -1;
        G.zi = a;
        {
            int *s = realloc(G.seg, nc * sizeof(int));
            if (!s)
                return -1;
            G.seg = s;
        }
        cap_out = nc;
    }
    G.t[n_out] = t;
    G.zr[n_out] = zr;
    G.zi[n_out] = zi;
    G.seg[n_out] = seg;
    n_out++;
    return 0;
}

static int read_series(const char *path, double **out, size_t *n)
{
    mmg_rec_reader rd;
    char err[256];
    size_t cap = 0, k = 0;
    double *y = NULL;
    if (mmg_rec_reader_open(&rd, path, MMG_REC_CSV, err, sizeof(err))) {
        cli_error("%s", err);
        return -1;
    }
    for (;;) {
        long got;
        if (cap - k < BLOCK) {
            size_t nc = cap ? 2 * cap : 4 * BLOCK;
            double *ny = realloc(y, nc * sizeof(double));
            if (!ny) {
                cli_error("out of memory");
                free(y);
                mmg_rec_reader_close(&rd);
                return -1;
            }
            y = ny;
            cap = nc;
        }
        got = mmg_rec_read_f64(&rd, y + k, BLOCK);
        if (got < 0) {
            cli_error("%s: %s", strcmp(path, "-") ? path : "stdin", rd.err);
            free(y);
            mmg_rec_reader_close(&rd);
            return -1;
        }
        if (got == 0)
            break;
        k += (size_t)got;
    }
    mmg_rec_reader_close(&rd);
    {
        size_t j;
        for (j = 0; j < k; j++)
            if (!isfinite(y[j])) {
                cli_error("%s: value %lu is not finite", path, (unsigned long)(j + 1));
                free(y);
                return -1;
            }
    }
    *out = y;
    *n = k;
    return 0;
}

int main(int argc, char **argv)
{
    const char *input, *series = NULL, *dump = NULL, *name, *iv;
    int csv = 0, i = 1, rc;
    long per_decade = 10, position = -1;
    double series_rate = 0.0, skip = -1.0, tau0 = 0.0, tau_lo = -1.0;
    mmg_config cfg;
    mmg_replay_opts ro;
    char err[512];
    mmg_allan_point pts[MAXPTS];
    mmg_allan_terms terms;
    long np;
    size_t n = 0;
    double *y = NULL;
    double gdc[2] = {0.0, 0.0};
    int chosen = -1;

    cli_prog = "mmg-allan";
    mmg_replay_opts_init(&ro);
    while (cli_next(argc, argv, &i, &name, &iv)) {
        const char *v;
        if (name && (!strcmp(name, "--help") || !strcmp(name, "-h"))) {
            usage(stdout);
            return 0;
        }
        if (name && !strcmp(name, "--csv")) {
            csv = 1;
            continue;
        }
        /* RECORDING, --sidecar, --no-sidecar, --format, --json, --quiet, --allow-nan, config flags */
        if ((rc = mmg_replay_opts_parse(&ro, argc, argv, &i, name, iv)) < 0)
            return EXIT_USAGE;
        if (rc > 0)
            continue;
        if (!name) {
            cli_error("more than one recording given");
            return EXIT_USAGE;
        }
        v = cli_value(argc, argv, &i, name, iv);
        if (!v)
            return EXIT_USAGE;
        if (!strcmp(name, "--position")) {
            if (cli_int(name, v, 0, MMG_REC_MAX_EVENTS - 1, &position))
                return EXIT_USAGE;
        } else if (!strcmp(name, "--skip")) {
            if (cli_double(name, v, &skip))
                return EXIT_USAGE;
            if (skip < 0.0) {
                cli_error("--skip must be >= 0");
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--tau-min")) {
            if (cli_double(name, v, &tau_lo))
                return EXIT_USAGE;
            if (tau_lo < 0.0) {
                cli_error("--tau-min must be >= 0");
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--series")) {
            series = v;
        } else if (!strcmp(name, "--series-rate")) {
            if (cli_double(name, v, &series_rate))
                return EXIT_USAGE;
            if (!(series_rate > 0.0)) {
                cli_error("--series-rate must be positive");
                return EXIT_USAGE;
            }
        } else if (!strcmp(name, "--per-decade")) {
            if (cli_int(name, v, 1, 100, &per_decade))
                return EXIT_USAGE;
        } else if (!strcmp(name, "--dump-rate")) {
            dump = v;
        } else {
            cli_error("unknown option '%s' (see --help)", name);
            return EXIT_USAGE;
        }
    }
    input = ro.input;
    atexit(cleanup);
    if (series) {
        if (input) {
            cli_error("--series and a recording exclude each other");
            return EXIT_USAGE;
        }
        if (!(series_rate > 0.0)) {
            cli_error("--series needs --series-rate HZ");
            return EXIT_USAGE;
        }
        if (read_series(series, &y, &n))
            return EXIT_DATA;
        G.rate = y;
        tau0 = 1.0 / series_rate;
    } else {
        mmg_cal_response resp;
        const size_t ocap = 4096;
        size_t k;
        mmg_replay_feed feed;
        int cur_seg = 0;           /* no event at 0: segment 0 is beta = 0 */
        double skip_until = -1.0;  /* set once the library has settled */
        double slow_tau = 0.0;
        if (!input) {
            cli_error("no recording given (see --help)");
            return EXIT_USAGE;
        }
        rc = mmg_replay_open(&G.rp, input, ro.sidecar, ro.no_sidecar, ro.encoding, ro.quiet, err, sizeof(err));
        if (rc) {
            cli_error("%s", err);
            return rc;
        }
        if (mmg_replay_opts_apply(&ro, &G.rp, &cfg, NULL, 0))
            return EXIT_USAGE;
        if (G.rp.have_sidecar && cfg.sample_rate_hz != G.rp.sc->sample_rate_hz) {
            cli_error("--sample-rate contradicts the recording's sample_rate_hz");
            return EXIT_USAGE;
        }
        cfg.output_ring = 1 << 16;
        if (cli_check_config(&cfg))
            return G.rp.have_sidecar && !ro.nflags ? EXIT_DATA : EXIT_USAGE;
        rc = mmg_replay_check_size(&G.rp, err, sizeof(err));
        if (rc) {
            cli_error("%s", err);
            return rc;
        }
        resp.struct_size = sizeof(resp);
        rc = mmg_cal_steady(&cfg, &resp);
        if (rc != MMG_OK) {
            cli_error("mmg_cal_steady: %s (%s)", mmg_strerror(rc), cli_err_name(rc));
            return 1;
        }
        gdc[0] = resp.dc_q[0] * resp.forcing_per_rate;
        gdc[1] = resp.dc_q[1] * resp.forcing_per_rate;
        /* the slowest Floquet mode decays as floquet_max per pump period */
        if (resp.floquet_max > 0.0 && resp.floquet_max < 1.0)
            slow_tau = -1.0 / (cfg.pump_freq_hz * log(resp.floquet_max));
        if (skip < 0.0)
            skip = 7.0 * slow_tau;
        if (tau_lo < 0.0) {
            /* the chain's low-pass (the library's automatic cutoff when 0)
             * shapes the curve below about 2/f_c, and still lowers sigma by
             * ~0.5/(pi f_c tau) relative (4 % at 2/f_c, < 1 % beyond 10/f_c) */
            double fc = cfg.filter_cutoff_hz;
            if (!(fc > 0.0)) {
                fc = 20.0 * fabs(cfg.pump_freq_hz - 2.0 * cfg.drive_freq_hz);
                if (fc > cfg.drive_freq_hz / 8.0)
                    fc = cfg.drive_freq_hz / 8.0;
            }
            tau_lo = 10.0 / fc;
        }
        rc = mmg_create(&cfg, &G.h);
        if (rc != MMG_OK) {
            cli_error("mmg_create: %s (%s)", mmg_strerror(rc), cli_err_name(rc));
            return 1;
        }
        if (mmg_replay_open_data(&G.rp, err, sizeof(err))) {
            cli_error("%s", err);
            return EXIT_DATA;
        }
        G.fbuf = malloc(BLOCK * sizeof(float));
        G.dbuf = malloc(BLOCK * sizeof(double));
        G.obuf = malloc(ocap * sizeof(mmg_output));
        if (!G.fbuf || !G.dbuf || !G.obuf) {
            cli_error("out of memory");
            return 1;
        }
        mmg_replay_feed_init(&feed, G.fbuf, G.dbuf, BLOCK, cfg.sample_rate_hz, "the sidecar");
        while ((rc = mmg_replay_next(&G.rp, &feed)) > 0) {
            size_t j, nread, ev;
            mmg_azimuth az;
            int usable;
            for (ev = feed.ev; ev < feed.ev + feed.due; ev++) {
                const mmg_rec_event *e = &G.rp.sc->events[ev];
                if (!(feed.fed == 0 && e->beta_rad == 0.0) && (rc = mmg_set_position(G.h, e->beta_rad))) {
                    cli_error("position event %lu: %s", (unsigned long)ev, mmg_strerror(rc));
                    return EXIT_DATA;
                }
                if ((e->roll_rad != 0.0 || e->pitch_rad != 0.0 || ev > 0) &&
                    (rc = mmg_set_attitude(G.h, e->roll_rad, e->pitch_rad))) {
                    cli_error("position event %lu: %s", (unsigned long)ev, mmg_strerror(rc));
                    return EXIT_DATA;
                }
                cur_seg = (int)ev;
                skip_until = -1.0; /* set once the library has settled */
            }
            mmg_replay_feed_run(&G.rp, &feed, G.h);
            az.struct_size = sizeof(az);
            mmg_get_azimuth(G.h, &az);
            /* settled: the library uses this position's data now; the
             * plant's own transient is given `skip` more seconds */
            usable = az.state != MMG_STATE_SETTLING && !(az.flags & MMG_FLAG_POSITION_SETTLING);
            if (usable && skip_until < 0.0)
                skip_until = (double)feed.fed / cfg.sample_rate_hz + skip;
            do {
                mmg_read_output(G.h, G.obuf, ocap, &nread);
                for (j = 0; j < nread; j++)
                    if (usable && skip_until >= 0.0 && G.obuf[j].t_s >= skip_until &&
                        keep(G.obuf[j].t_s, G.obuf[j].z_re, G.obuf[j].z_im, cur_seg)) {
                        cli_error("out of memory");
                        return 1;
                    }
            } while (nread == ocap);
        }
        if (rc < 0 || mmg_replay_check_end(&G.rp, &feed))
            return EXIT_DATA;
        if (feed.nan.samples && !ro.allow_nan) {
            cli_error("%llu non-finite or out-of-range samples: refusing the recording (--allow-nan replays them "
                      "as missing)", feed.nan.samples);
            return EXIT_DATA;
        }
        if (mmg_output_dropped(G.h)) {
            cli_error("internal: %llu outputs lost from the ring", mmg_output_dropped(G.h));
            return 1;
        }
        /* the stretch: the requested position event, or the longest */
        {
            size_t cnt[MMG_REC_MAX_EVENTS] = {0}, best = 0;
            for (k = 0; k < n_out; k++)
                if (G.seg[k] >= 0 && G.seg[k] < MMG_REC_MAX_EVENTS)
                    cnt[G.seg[k]]++;
            if (position >= 0) {
                chosen = (int)position;
            } else {
                for (k = 0; k < MMG_REC_MAX_EVENTS; k++)
                    if (cnt[k] > best) {
                        best = cnt[k];
                        chosen = (int)k;
                    }
            }
            if (chosen < 0 || cnt[chosen] < 16) {
                cli_error("%s: position %d has %lu usable outputs after settling and --skip %.3g s: too short "
                          "(need 16)", input, chosen < 0 ? 0 : chosen, chosen < 0 ? 0UL : (unsigned long)cnt[chosen],
                          skip);
                return EXIT_DATA;
            }
        }
        /* fit z = c0 + c1·e^{iΔt} on the stretch, then the rate channel */
        {
            double dw = 2.0 * CLI_PI * (cfg.pump_freq_hz - 2.0 * cfg.drive_freq_hz);
            double sur = 0, sui = 0, szr = 0, szi = 0, swr = 0, swi = 0, N = 0;
            double c1r, c1i, g2 = gdc[0] * gdc[0] + gdc[1] * gdc[1];
            size_t first = (size_t)-1, j = 0;
            for (k = 0; k < n_out; k++) {
                double ur, ui;
                if (G.seg[k] != chosen)
                    continue;
                if (first == (size_t)-1)
                    first = k;
                ur = cos(dw * G.t[k]);
                ui = sin(dw * G.t[k]);
                sur += ur;
                sui += ui;
                szr += G.zr[k];
                szi += G.zi[k];
                /* Σ conj(u)·z */
                swr += ur * G.zr[k] + ui * G.zi[k];
                swi += ur * G.zi[k] - ui * G.zr[k];
                N += 1.0;
            }
            /* normal equations of z = c0 + c1·u, u = e^{iΔt}, |u| = 1:
             *   [N, S_u; conj(S_u), N] [c0; c1] = [S_z; S_w],
             * S_u = Σu, S_z = Σz, S_w = Σconj(u)·z; only c1 (the beat) is needed */
            {
                double det = N * N - (sur * sur + sui * sui); /* N² − |S_u|² */
                double b_r, b_i;
                if (!(det > 1e-9 * N * N)) {
                    cli_error("%s: the stretch is too short to separate the beat", input);
                    return EXIT_DATA;
                }
                b_r = sur * szr + sui * szi; /* conj(S_u)·S_z */
                b_i = sur * szi - sui * szr;
                c1r = (N * swr - b_r) / det;
                c1i = (N * swi - b_i) / det;
            }
            G.rate = malloc((size_t)N * sizeof(double));
            if (!G.rate) {
                cli_error("out of memory");
                return 1;
            }
            for (k = first; k < n_out; k++) {
                double ur, ui, dr, di;
                if (G.seg[k] != chosen)
                    continue;
                ur = cos(dw * G.t[k]);
                ui = sin(dw * G.t[k]);
                dr = G.zr[k] - (c1r * ur - c1i * ui);
                di = G.zi[k] - (c1r * ui + c1i * ur);
                /* (d / g): im part = (di·gr − dr·gi)/|g|² ; the rate is −Im */
                G.rate[j++] = -(di * gdc[0] - dr * gdc[1]) / g2;
            }
            n = j;
            y = G.rate;
            {
                /* the decimated interval, exactly: N/f_s from two neighbours */
                size_t a = first, b = first + 1;
                while (b < n_out && G.seg[b] != chosen)
                    b++;
                tau0 = b < n_out ? G.t[b] - G.t[a] : 0.0;
            }
            if (dump) {
                FILE *f = fopen(dump, "w");
                size_t q = 0;
                if (!f) {
                    cli_error("cannot create %s: %s", dump, strerror(errno));
                    return 1;
                }
                fprintf(f, "# mmg-allan rate channel of %s, position event %d: r = -Im((z - B e^{i Delta t})/g_dc)\n"
                           "t_s,rate_rad_s\n", input, chosen);
                for (k = first; k < n_out; k++)
                    if (G.seg[k] == chosen)
                        fprintf(f, "%.9f,%.12e\n", G.t[k], G.rate[q++]);
                if (fclose(f)) {
                    cli_error("cannot write %s: %s", dump, strerror(errno));
                    return 1;
                }
            }
            if (!ro.quiet)
                fprintf(stderr, "mmg-allan: position event %d: %lu outputs over %.2f s (tau0 %.6g s), g_dc = %.6g%+.6gi "
                                "per rad/s, beat %.4g output units\n",
                        chosen, (unsigned long)n, (double)n * tau0, tau0, gdc[0], gdc[1], hypot(c1r, c1i));
        }
    }

    np = mmg_allan_overlapping(y, n, tau0, (int)per_decade, pts, MAXPTS);
    if (np < 1) {
        cli_error("too few samples for an Allan deviation (%lu)", (unsigned long)n);
        return EXIT_DATA;
    }
    if (tau_lo < 0.0)
        tau_lo = 0.0;
    mmg_allan_terms_fit(pts, (size_t)np, n, tau_lo, &terms);
    if (ro.json) {
        long k;
        printf("{\n  \"samples\": %lu,\n  \"tau0_s\": ", (unsigned long)n);
        mmg_json_write_number(stdout, tau0);
        printf(",\n  \"unit\": \"%s\",\n", series ? "input" : "rad/s");
        if (!series)
            printf("  \"position_event\": %d,\n", chosen);
        printf("  \"arw\": ");
        if (terms.points < 3) /* no fit: null, not a misleading 0 */
            terms.arw = terms.rrw = terms.flicker = (double)NAN;
        mmg_json_write_number(stdout, terms.arw);
        printf(",\n  \"arw_deg_sqrt_h\": ");
        mmg_json_write_number(stdout, terms.arw * RAD2DEG * 60.0);
        printf(",\n  \"fit_points\": %d,\n  \"flicker\": ", terms.points);
        mmg_json_write_number(stdout, terms.flicker);
        printf(",\n  \"rrw\": ");
        mmg_json_write_number(stdout, terms.rrw);
        printf(",\n  \"bias_instability\": ");
        mmg_json_write_number(stdout, terms.bias_instability);
        printf(",\n  \"bias_instability_deg_h\": ");
        mmg_json_write_number(stdout, terms.bias_instability * RAD2DEG * 3600.0);
        printf(",\n  \"bias_instability_tau_s\": ");
        mmg_json_write_number(stdout, terms.tau_min_s);
        printf(",\n  \"bias_instability_upper_bound\": %s,\n  \"tau_min_s\": ", terms.bi_at_end ? "true" : "false");
        mmg_json_write_number(stdout, tau_lo);
        printf(",\n  \"curve\": [");
        for (k = 0; k < np; k++) {
            printf("%s\n    {\"tau_s\": ", k ? "," : "");
            mmg_json_write_number(stdout, pts[k].tau_s);
            printf(", \"adev\": ");
            mmg_json_write_number(stdout, pts[k].adev);
            printf(", \"slope\": ");
            mmg_json_write_number(stdout, pts[k].slope);
            printf(", \"m\": %llu, \"terms\": %llu, \"rel_err\": ", pts[k].m, pts[k].terms);
            mmg_json_write_number(stdout, pts[k].rel_err);
            printf("}");
        }
        printf("\n  ]\n}\n");
    } else if (csv) {
        long k;
        printf("tau_s,adev,adev_deg_h,slope,terms,rel_err\n");
        for (k = 0; k < np; k++)
            printf("%.9g,%.9e,%.9e,%.4f,%llu,%.4f\n", pts[k].tau_s, pts[k].adev, pts[k].adev * RAD2DEG * 3600.0,
                   pts[k].slope, pts[k].terms, pts[k].rel_err);
    } else {
        long k;
        const char *u = series ? "" : " rad/s";
        printf("overlapping Allan deviation of %s%s: %lu samples, tau0 %.6g s\n", series ? "the series " : "the rate channel of ",
               series ? series : input, (unsigned long)n, tau0);
        printf("%12s %14s %14s %8s %10s %8s\n", "tau (s)", series ? "adev" : "adev (rad/s)",
               series ? "" : "adev (deg/h)", "slope", "terms", "rel.err");
        for (k = 0; k < np; k++) {
            if (series)
                printf("%12.6g %14.6e %14s %8.3f %10llu %8.3f\n", pts[k].tau_s, pts[k].adev, "", pts[k].slope,
                       pts[k].terms, pts[k].rel_err);
            else
                printf("%12.6g %14.6e %14.6e %8.3f %10llu %8.3f\n", pts[k].tau_s, pts[k].adev,
                       pts[k].adev * RAD2DEG * 3600.0, pts[k].slope, pts[k].terms, pts[k].rel_err);
        }
        if (terms.points < 3) {
            printf("\nnoise terms: only %d averaging time(s) with tau >= %.4g s and 4 independent averages: "
                   "record longer (or lower --tau-min)\n", terms.points, tau_lo);
        } else {
            printf("\nfit of sigma^2 = N^2/tau + 0.441 B^2 + K^2 tau/3 over %d points with tau >= %.4g s:\n",
                   terms.points, tau_lo);
            printf("angle random walk   N = %.6e%s*sqrt(s)", terms.arw, u);
            if (!series)
                printf(" = %.6e deg/sqrt(h)", terms.arw * RAD2DEG * 60.0);
            printf("\nrate random walk    K = %.6e%s/sqrt(s)%s\n", terms.rrw, u,
                   terms.rrw > 0.0 ? "" : " (not visible)");
            printf("flicker floor       B = %.6e%s%s\n", terms.flicker, u, terms.flicker > 0.0 ? "" : " (not visible)");
        }
        printf("bias instability    %s%.6e%s", terms.bi_at_end ? "< " : "", terms.bias_instability, u);
        if (!series)
            printf(" = %.6e deg/h", terms.bias_instability * RAD2DEG * 3600.0);
        printf(" (min sigma / 0.664 at tau = %.4g s%s)\n", terms.tau_min_s,
               terms.bi_at_end ? "; the minimum is not reached: record longer" : "");
    }
    if (fflush(stdout) || ferror(stdout)) {
        cli_error("cannot write the result: %s", strerror(errno));
        return 1;
    }
    return 0;
}
