/* mmg-cal: the offline module on the command line.
 *   mmg-cal steady [config flags] [--json]     exact steady state (mmg_cal_steady)
 *   mmg-cal build MODEL.json -o TABLE          calibration table from a temperature model
 *   mmg-cal show TABLE [--json]                header and points of a table
 *   mmg-cal check TABLE                        validate a table (exit 0, or 3 with the error)
 *   mmg-cal fit PLAN.json [-o TABLE]           identify the plant from recordings (mmg-cal-fit.c) */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cal_fit_cmd.h"
#include "calmodel.h"
#include "cli.h"
#include "json.h"
#include "mmg/cal.h"
#include "recording.h"

#define MAX_TABLE ((size_t)1 << 22)

static void usage(FILE *f)
{
    fputs("usage: mmg-cal steady [config flags] [--json]\n"
          "       mmg-cal build MODEL.json -o TABLE [config flags] [--quiet]\n"
          "       mmg-cal show TABLE [--json]\n"
          "       mmg-cal check TABLE\n"
          "       mmg-cal fit PLAN.json [-o TABLE] [--model-out MODEL.json] [--json] [--quiet]\n"
          "               [config flags]\n"
          "\n"
          "steady  the exact (Hill's method) steady state of eq. (7) for a configuration:\n"
          "        z = D + B e^{i Delta t} for unit rate (F_r = 1) and unit quadrature\n"
          "        (F_q = 1) forcing, the gains per rad/s, the Floquet multiplier and the\n"
          "        parametric threshold (mmg_cal_steady).\n"
          "build   a calibration table (docs/calibration-format.md) from a temperature\n"
          "        model (docs/cal-model-format.md); the config flags override the model\n"
          "        file's \"config\" (mmg_cal_table_build).\n"
          "show    print a table's header and every grid point.\n"
          "check   validate a table: exit 0, or 3 with the distinct MMG_E_CAL_* error.\n"
          "fit     identify f0, Q, pump depth, pump phase and scale factor (with quadrature,\n"
          "        rate offset and feedthrough) from calibration recordings listed in a plan\n"
          "        (docs/cal-fit-format.md), one fit per temperature point (mmg_cal_fit);\n"
          "        prints estimates with 1-sigma and the fit report, writes the table with\n"
          "        -o and the temperature model (for `build`) with --model-out. The nominal\n"
          "        config (starting guess) is the first recording's, then the plan's\n"
          "        \"config\", then the config flags. No table is written on any failure.\n"
          "\n",
          f);
    cli_config_help(f);
    fputs("\nExit status: 0 ok; 1 library or I/O failure; 2 bad command line;\n"
          "3 bad input file (model, table, plan or recording; fit: a fit that fails);\n"
          "steady: 3 if the configuration is unstable.\n",
          f);
}

static int sub_help(int argc, char **argv)
{
    int k;
    for (k = 2; k < argc; k++)
        if (!strcmp(argv[k], "--help") || !strcmp(argv[k], "-h"))
            return 1;
    return 0;
}

static double cabs2(const double z[2]) { return hypot(z[0], z[1]); }
static double carg2(const double z[2]) { return atan2(z[1], z[0]); }

static void pair_json(const char *key, const double z[2], double scale, int comma)
{
    printf("  \"%s\": [", key);
    mmg_json_write_number(stdout, z[0] * scale);
    fputs(", ", stdout);
    mmg_json_write_number(stdout, z[1] * scale);
    printf("]%s\n", comma ? "," : "");
}

static void pair_text(const char *label, const double z[2], double scale)
{
    printf("  %-22s %+.9e %+.9ei   |.| %.6e  arg %+8.3f deg\n", label, z[0] * scale, z[1] * scale,
           cabs2(z) * scale, carg2(z) / CLI_DEG);
}

static int cmd_steady(int argc, char **argv)
{
    mmg_config cfg;
    mmg_cal_response r;
    int json = 0, i = 2, rc;
    const char *name, *iv;
    double fpr, a, eps, delta;
    mmg_config_init(&cfg);
    while (cli_next(argc, argv, &i, &name, &iv)) {
        const char *v;
        if (!name) {
            cli_error("steady: unexpected argument '%s'", iv);
            return EXIT_USAGE;
        }
        if (!strcmp(name, "--json")) {
            json = 1;
            continue;
        }
        if (!cli_is_config_option(name)) {
            cli_error("steady: unknown option '%s' (see --help)", name);
            return EXIT_USAGE;
        }
        v = cli_value(argc, argv, &i, name, iv);
        if (!v || cli_config_option(name, v, &cfg) < 0)
            return EXIT_USAGE;
    }
    r.struct_size = sizeof(r);
    rc = mmg_cal_steady(&cfg, &r);
    if (rc != MMG_OK && rc != MMG_E_THRESHOLD) {
        char msg[256];
        if (mmg_config_check(&cfg, msg, sizeof(msg)) != MMG_OK && rc == MMG_E_CONFIG)
            cli_error("config: %s", msg);
        else
            cli_error("mmg_cal_steady: %s (%s)", mmg_strerror(rc), cli_err_name(rc));
        return rc == MMG_E_CONFIG ? EXIT_USAGE : 1;
    }
    fpr = r.forcing_per_rate;
    a = 2.0 * CLI_PI * cfg.sense_freq_hz / (2.0 * cfg.sense_q);
    {
        double w0 = 2.0 * CLI_PI * cfg.sense_freq_hz, W = 2.0 * CLI_PI * cfg.drive_freq_hz;
        eps = w0 * w0 * cfg.pump_depth / (4.0 * W);
    }
    delta = cfg.pump_freq_hz - 2.0 * cfg.drive_freq_hz;
    if (json) {
        /* per-rad/s gains: D_rate = dc_r·fpr, i.e. z per rad/s of Φ̇y */
        printf("{\n  \"stable\": %s,\n", r.stable ? "true" : "false");
        printf("  \"floquet_max\": ");
        mmg_json_write_number(stdout, r.floquet_max);
        printf(",\n  \"multipliers\": [[");
        mmg_json_write_number(stdout, r.multipliers[0][0]);
        fputs(", ", stdout);
        mmg_json_write_number(stdout, r.multipliers[0][1]);
        fputs("], [", stdout);
        mmg_json_write_number(stdout, r.multipliers[1][0]);
        fputs(", ", stdout);
        mmg_json_write_number(stdout, r.multipliers[1][1]);
        printf("]],\n  \"m_th\": ");
        mmg_json_write_number(stdout, r.m_th);
        printf(",\n  \"pump_depth\": ");
        mmg_json_write_number(stdout, cfg.pump_depth);
        printf(",\n  \"harmonics\": %d,\n  \"beat_hz\": ", r.harmonics);
        mmg_json_write_number(stdout, delta);
        printf(",\n  \"a_per_s\": ");
        mmg_json_write_number(stdout, a);
        printf(",\n  \"epsilon_over_a\": ");
        mmg_json_write_number(stdout, eps / a);
        printf(",\n  \"forcing_per_rate\": ");
        mmg_json_write_number(stdout, fpr);
        printf(",\n");
        pair_json("dc_r", r.dc_r, 1.0, 1);
        pair_json("beat_r", r.beat_r, 1.0, 1);
        pair_json("dc_q", r.dc_q, 1.0, 1);
        pair_json("beat_q", r.beat_q, 1.0, 1);
        pair_json("dc_per_rate", r.dc_r, fpr, 1);
        pair_json("beat_per_rate", r.beat_r, fpr, 1);
        pair_json("dc_per_quadrature", r.dc_q, fpr, 1);
        pair_json("beat_per_quadrature", r.beat_q, fpr, 1);
        /* U_x = −Im z: its centre per rad/s of rate is −Im(D_rate) */
        printf("  \"ux_center_per_rate\": ");
        mmg_json_write_number(stdout, -r.dc_r[1] * fpr);
        printf(",\n  \"ux_swing_per_rate\": ");
        mmg_json_write_number(stdout, cabs2(r.beat_r) * fpr);
        printf("\n}\n");
    } else {
        printf("configuration  f_s %.6g Hz, drive %.6g Hz, sense %.6g Hz / Q %.6g, pump %.6g Hz depth %.6g\n"
               "               phase %.4g deg, scale %.6g per rad/s\n",
               cfg.sample_rate_hz, cfg.drive_freq_hz, cfg.sense_freq_hz, cfg.sense_q, cfg.pump_freq_hz,
               cfg.pump_depth, cfg.pump_phase_rad / CLI_DEG, cfg.scale_factor);
        printf("stability      %s: largest Floquet multiplier %.9f; m = %.6g is %.1f %% of m_th = %.6g\n",
               r.stable ? "stable" : "UNSTABLE", r.floquet_max, cfg.pump_depth, 100.0 * cfg.pump_depth / r.m_th,
               r.m_th);
        printf("beat           Delta = %.6g Hz (period %.4g s); a = %.6g 1/s; epsilon/a = %.4f; Hill harmonics +-%d\n",
               delta, 1.0 / fabs(delta), a, eps / a, r.harmonics);
        printf("forcing        %.9e output units/s^2 per rad/s\n", fpr);
        if (r.stable) {
            printf("z = D + B e^{i Delta t} per unit forcing (s^2):\n");
            pair_text("D, rate (F_r = 1)", r.dc_r, 1.0);
            pair_text("B, rate (F_r = 1)", r.beat_r, 1.0);
            pair_text("D, quadrature", r.dc_q, 1.0);
            pair_text("B, quadrature", r.beat_q, 1.0);
            printf("per rad/s (output units per rad/s):\n");
            pair_text("D per rate", r.dc_r, fpr);
            pair_text("B per rate", r.beat_r, fpr);
            pair_text("D per quadrature", r.dc_q, fpr);
            pair_text("B per quadrature", r.beat_q, fpr);
            printf("U_x = -Im z     centre %.6e, swing %.6e output units per rad/s of rate\n", -r.dc_r[1] * fpr,
                   cabs2(r.beat_r) * fpr);
            printf("at the Earth rate: centre %.6e, swing %.6e output units per %.6e rad/s\n",
                   -r.dc_r[1] * fpr * CLI_WE, cabs2(r.beat_r) * fpr * CLI_WE, CLI_WE);
        }
    }
    if (!r.stable) {
        cli_error("the configuration is above the parametric threshold (Floquet multiplier %.6f >= 1 or m >= m_th)",
                  r.floquet_max);
        return EXIT_DATA;
    }
    return 0;
}

static int load_table(const char *path, char **blob, size_t *len)
{
    char err[384];
    if (mmg_rec_read_file(path, MAX_TABLE, blob, len, err, sizeof(err))) {
        cli_error("%s", err);
        return -1;
    }
    return 0;
}

static int cmd_check_show(int argc, char **argv, int show)
{
    const char *path = NULL, *name, *iv;
    int json = 0, i = 2, rc;
    char *blob = NULL;
    size_t len = 0;
    mmg_cal_table_info info;
    unsigned k;
    while (cli_next(argc, argv, &i, &name, &iv)) {
        if (!name) {
            if (path) {
                cli_error("%s: one table only", show ? "show" : "check");
                return EXIT_USAGE;
            }
            path = iv;
        } else if (show && !strcmp(name, "--json")) {
            json = 1;
        } else {
            cli_error("%s: unknown option '%s' (see --help)", show ? "show" : "check", name);
            return EXIT_USAGE;
        }
    }
    if (!path) {
        cli_error("%s: no table given", show ? "show" : "check");
        return EXIT_USAGE;
    }
    if (load_table(path, &blob, &len))
        return EXIT_DATA;
    info.struct_size = sizeof(info);
    rc = mmg_cal_table_check(blob, len, &info);
    if (rc != MMG_OK) {
        const char *why = mmg_strerror(rc);
        /* the library's sentence may already say "calibration table: ..." */
        cli_error("%s: %s%s (%s)", path, strncmp(why, "calibration table", 17) ? "invalid calibration table: " : "",
                  why, cli_err_name(rc));
        free(blob);
        return EXIT_DATA;
    }
    if (!show) {
        printf("%s: valid calibration table, format version %u, %u points over %g ... %g deg C (t_ref %g), "
               "built for f_s %.9g Hz, drive %.9g Hz (phase %.6g deg), pump %.9g Hz\n",
               path, info.version, info.points, info.t_min, info.t_max, info.t_ref, info.sample_rate_hz,
               info.drive_freq_hz, info.drive_phase_rad / CLI_DEG, info.pump_freq_hz);
        free(blob);
        return 0;
    }
    if (json) {
        printf("{\n  \"version\": %u,\n  \"points\": %u,\n  \"t_min\": ", info.version, info.points);
        mmg_json_write_number(stdout, info.t_min);
        printf(",\n  \"t_max\": ");
        mmg_json_write_number(stdout, info.t_max);
        printf(",\n  \"t_ref\": ");
        mmg_json_write_number(stdout, info.t_ref);
        printf(",\n  \"sample_rate_hz\": ");
        mmg_json_write_number(stdout, info.sample_rate_hz);
        printf(",\n  \"drive_freq_hz\": ");
        mmg_json_write_number(stdout, info.drive_freq_hz);
        printf(",\n  \"drive_phase_rad\": ");
        mmg_json_write_number(stdout, info.drive_phase_rad);
        printf(",\n  \"pump_freq_hz\": ");
        mmg_json_write_number(stdout, info.pump_freq_hz);
        printf(",\n  \"grid\": [");
    } else {
        printf("table        %s (%lu bytes), format version %u\n", path, (unsigned long)len, info.version);
        printf("built for    f_s %.9g Hz, drive %.9g Hz, drive phase %.6g deg, pump %.9g Hz\n", info.sample_rate_hz,
               info.drive_freq_hz, info.drive_phase_rad / CLI_DEG, info.pump_freq_hz);
        printf("temperature  %u points over %g ... %g deg C, reference %g deg C\n\n", info.points, info.t_min,
               info.t_max, info.t_ref);
        printf("%9s %14s %12s %12s %11s %12s %12s %12s %10s %10s\n", "T (C)", "f0 (Hz)", "Q", "pump m", "phase(deg)",
               "scale", "|D_r| s^2", "|B_r| s^2", "Floquet", "m/m_th");
    }
    for (k = 0; k < info.points; k++) {
        mmg_cal_point p;
        p.struct_size = sizeof(p);
        rc = mmg_cal_table_point(blob, len, k, &p);
        if (rc != MMG_OK) {
            cli_error("%s: point %u: %s (%s)", path, k, mmg_strerror(rc), cli_err_name(rc));
            free(blob);
            return EXIT_DATA;
        }
        if (json) {
            const double *v[] = {&p.t_celsius, &p.f0_hz, &p.q, &p.pump_depth, &p.pump_phase_rad, &p.scale,
                                 &p.floquet_max, &p.m_th};
            const char *n[] = {"t_celsius", "f0_hz", "q", "pump_depth", "pump_phase_rad", "scale",
                               "floquet_max", "m_th"};
            const double *c[] = {p.dc_r, p.beat_r, p.dc_q, p.beat_q};
            const char *cn[] = {"dc_r", "beat_r", "dc_q", "beat_q"};
            size_t j;
            printf("%s\n    {", k ? "," : "");
            for (j = 0; j < sizeof(v) / sizeof(v[0]); j++) {
                printf("%s\"%s\": ", j ? ", " : "", n[j]);
                mmg_json_write_number(stdout, *v[j]);
            }
            for (j = 0; j < 4; j++) {
                printf(", \"%s\": [", cn[j]);
                mmg_json_write_number(stdout, c[j][0]);
                fputs(", ", stdout);
                mmg_json_write_number(stdout, c[j][1]);
                fputc(']', stdout);
            }
            fputc('}', stdout);
        } else {
            printf("%9.3f %14.6f %12.4f %12.6g %11.5f %12.6g %12.6e %12.6e %10.7f %10.4f\n", p.t_celsius, p.f0_hz, p.q,
                   p.pump_depth, p.pump_phase_rad / CLI_DEG, p.scale, cabs2(p.dc_r), cabs2(p.beat_r), p.floquet_max,
                   p.pump_depth / p.m_th);
        }
    }
    if (json)
        printf("\n  ]\n}\n");
    free(blob);
    return 0;
}

static int cmd_build(int argc, char **argv)
{
    const char *model_path = NULL, *out_path = NULL, *name, *iv;
    mmg_calmodel_file *mf;
    char *text = NULL, err[512];
    size_t len;
    int i = 2, rc, quiet = 0;
    static char flag_names[64][32];
    const char *flag_val[64];
    int nflags = 0, k;
    while (cli_next(argc, argv, &i, &name, &iv)) {
        const char *v;
        if (!name) {
            if (model_path) {
                cli_error("build: one model file only");
                return EXIT_USAGE;
            }
            model_path = iv;
            continue;
        }
        if (!strcmp(name, "--quiet") || !strcmp(name, "-q")) {
            quiet = 1;
            continue;
        }
        v = cli_value(argc, argv, &i, name, iv);
        if (!v)
            return EXIT_USAGE;
        if (!strcmp(name, "-o") || !strcmp(name, "--output")) {
            out_path = v;
        } else if (cli_is_config_option(name)) {
            mmg_config scratch;
            mmg_config_init(&scratch);
            if (cli_config_option(name, v, &scratch) < 0)
                return EXIT_USAGE;
            if (nflags == 64) {
                cli_error("build: too many config flags");
                return EXIT_USAGE;
            }
            snprintf(flag_names[nflags], sizeof(flag_names[nflags]), "%s", name);
            flag_val[nflags++] = v;
        } else {
            cli_error("build: unknown option '%s' (see --help)", name);
            return EXIT_USAGE;
        }
    }
    if (!model_path || !out_path) {
        cli_error("build: usage: mmg-cal build MODEL.json -o TABLE");
        return EXIT_USAGE;
    }
    if (mmg_rec_read_file(model_path, (size_t)1 << 24, &text, &len, err, sizeof(err))) {
        cli_error("%s", err);
        return EXIT_DATA;
    }
    mf = malloc(sizeof(*mf));
    if (!mf) {
        free(text);
        cli_error("out of memory");
        return 1;
    }
    rc = mmg_calmodel_parse(text, len, mf, err, sizeof(err));
    free(text);
    if (rc) {
        cli_error("%s: %s", model_path, err);
        free(mf);
        return EXIT_DATA;
    }
    for (k = 0; k < nflags; k++)
        cli_config_option(flag_names[k], flag_val[k], &mf->config);
    if (cli_check_config(&mf->config)) {
        free(mf);
        return EXIT_DATA;
    }
    mmg_calmodel_finish(mf);
    rc = mmg_calmodel_write_table(&mf->config, &mf->model, out_path, model_path, quiet);
    free(mf);
    return rc;
}

int main(int argc, char **argv)
{
    cli_prog = "mmg-cal";
    if (argc < 2) {
        cli_error("no command: steady, build, show, check or fit (see --help)");
        return EXIT_USAGE;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help") ||
        ((!strcmp(argv[1], "steady") || !strcmp(argv[1], "build") || !strcmp(argv[1], "show") ||
          !strcmp(argv[1], "check") || !strcmp(argv[1], "fit")) &&
         sub_help(argc, argv))) {
        usage(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "steady"))
        return cmd_steady(argc, argv);
    if (!strcmp(argv[1], "build"))
        return cmd_build(argc, argv);
    if (!strcmp(argv[1], "show"))
        return cmd_check_show(argc, argv, 1);
    if (!strcmp(argv[1], "check"))
        return cmd_check_show(argc, argv, 0);
    if (!strcmp(argv[1], "fit"))
        return mmg_cal_cmd_fit(argc, argv);
    cli_error("unknown command '%s': steady, build, show, check or fit (see --help)", argv[1]);
    return EXIT_USAGE;
}
