/* Shared command-line helpers (see cli.h). */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

const char *cli_prog = "mmg";

CLI_PRINTF(2, 0) static void vline(const char *prefix, const char *fmt, va_list ap)
{
    char msg[1024];
    char *p;
    vsnprintf(msg, sizeof(msg), fmt, ap);
    /* one line, whatever the message contains (file names, JSON errors) */
    for (p = msg; *p; p++)
        if (*p == '\n' || *p == '\r')
            *p = ' ';
    fprintf(stderr, "%s: %s%s\n", cli_prog, prefix, msg);
}

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vline("", fmt, ap);
    va_end(ap);
}

void cli_warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vline("warning: ", fmt, ap);
    va_end(ap);
}

int cli_next(int argc, char **argv, int *i, const char **name, const char **inline_val)
{
    static char buf[128];
    const char *a, *eq;
    if (*i >= argc)
        return 0;
    a = argv[(*i)++];
    *inline_val = NULL;
    if (a[0] != '-' || a[1] == '\0') { /* positional, or "-" for stdin */
        *name = NULL;
        *inline_val = a;
        return 1;
    }
    eq = a[1] == '-' ? strchr(a, '=') : NULL;
    if (eq && (size_t)(eq - a) < sizeof(buf)) {
        memcpy(buf, a, (size_t)(eq - a));
        buf[eq - a] = '\0';
        *name = buf;
        *inline_val = eq + 1;
    } else {
        *name = a;
    }
    return 1;
}

const char *cli_value(int argc, char **argv, int *i, const char *name, const char *inline_val)
{
    if (inline_val)
        return inline_val;
    if (*i >= argc) {
        cli_error("%s needs a value (see --help)", name);
        return NULL;
    }
    return argv[(*i)++];
}

int cli_double(const char *opt, const char *v, double *out)
{
    char *end = NULL;
    double x;
    errno = 0;
    x = strtod(v, &end);
    if (!end || end == v || *end || !isfinite(x)) {
        cli_error("%s: bad number '%s'", opt, v);
        return -1;
    }
    *out = x;
    return 0;
}

int cli_int(const char *opt, const char *v, long lo, long hi, long *out)
{
    char *end = NULL;
    long x;
    errno = 0;
    x = strtol(v, &end, 10);
    if (!end || end == v || *end || errno == ERANGE || x < lo || x > hi) {
        cli_error("%s: want an integer in [%ld, %ld], got '%s'", opt, lo, hi, v);
        return -1;
    }
    *out = x;
    return 0;
}

int cli_u64(const char *opt, const char *v, unsigned long long *out)
{
    char *end = NULL;
    unsigned long long x;
    errno = 0;
    if (v[0] == '-' || v[0] == '\0') {
        cli_error("%s: want a non-negative integer, got '%s'", opt, v);
        return -1;
    }
    x = strtoull(v, &end, 10);
    if (!end || *end || errno == ERANGE) {
        cli_error("%s: want a non-negative integer, got '%s'", opt, v);
        return -1;
    }
    *out = x;
    return 0;
}

int cli_list(const char *opt, const char *v, double *out, int cap)
{
    int n = 0;
    const char *p = v;
    for (;;) {
        char item[64];
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (n >= cap) {
            cli_error("%s: at most %d values", opt, cap);
            return -1;
        }
        if (len == 0 || len >= sizeof(item)) {
            cli_error("%s: bad list '%s' (want comma-separated numbers)", opt, v);
            return -1;
        }
        memcpy(item, p, len);
        item[len] = '\0';
        if (cli_double(opt, item, &out[n]))
            return -1;
        n++;
        if (!comma)
            break;
        p = comma + 1;
    }
    return n;
}

/* ---- device configuration flags --------------------------------------- */

enum { K_DBL, K_DEG, K_INT, K_METHOD };
typedef struct cfg_flag {
    const char *name, *arg, *help;
    int kind;
    size_t off;
} cfg_flag;

static const cfg_flag cfg_flags[] = {
    {"--sample-rate", "HZ", "sense ADC sample rate f_s", K_DBL, offsetof(mmg_config, sample_rate_hz)},
    {"--drive-freq", "HZ", "drive frequency", K_DBL, offsetof(mmg_config, drive_freq_hz)},
    {"--drive-phase", "DEG", "drive phase", K_DEG, offsetof(mmg_config, drive_phase_rad)},
    {"--sense-freq", "HZ", "sense natural frequency f0", K_DBL, offsetof(mmg_config, sense_freq_hz)},
    {"--sense-q", "Q", "sense quality factor", K_DBL, offsetof(mmg_config, sense_q)},
    {"--pump-freq", "HZ", "pump frequency", K_DBL, offsetof(mmg_config, pump_freq_hz)},
    {"--pump-depth", "M", "pump depth m", K_DBL, offsetof(mmg_config, pump_depth)},
    {"--pump-phase", "DEG", "pump phase", K_DEG, offsetof(mmg_config, pump_phase_rad)},
    {"--scale-factor", "S", "output units per rad/s (unpumped)", K_DBL, offsetof(mmg_config, scale_factor)},
    {"--latitude", "DEG", "geodetic latitude", K_DEG, offsetof(mmg_config, latitude_rad)},
    {"--method", "NAME", "model (bias-rejecting) or center (the paper's)", K_METHOD,
     offsetof(mmg_config, method)},
    {"--target-sigma", "DEG", "sigma at which the state becomes CONVERGED", K_DEG,
     offsetof(mmg_config, target_sigma_rad)},
    {"--position-settle", "S", "extra settling after a position change", K_DBL,
     offsetof(mmg_config, position_settle_s)},
    {"--filter-cutoff", "HZ", "low-pass cutoff (0 = automatic)", K_DBL, offsetof(mmg_config, filter_cutoff_hz)},
    {"--filter-order", "N", "Butterworth order (0 = automatic)", K_INT, offsetof(mmg_config, filter_order)},
    {"--decimation", "N", "CIC decimation factor (0 = automatic)", K_INT, offsetof(mmg_config, decimation)},
};
#define NFLAGS (sizeof(cfg_flags) / sizeof(cfg_flags[0]))

int cli_is_config_option(const char *name)
{
    size_t k;
    for (k = 0; k < NFLAGS; k++)
        if (strcmp(name, cfg_flags[k].name) == 0)
            return 1;
    return 0;
}

int cli_config_option(const char *name, const char *value, mmg_config *cfg)
{
    size_t k;
    for (k = 0; k < NFLAGS; k++) {
        const cfg_flag *f = &cfg_flags[k];
        if (strcmp(name, f->name) != 0)
            continue;
        if (f->kind == K_METHOD) {
            if (!strcmp(value, "model"))
                cfg->method = MMG_METHOD_MODEL;
            else if (!strcmp(value, "center") || !strcmp(value, "centre"))
                cfg->method = MMG_METHOD_CENTER;
            else {
                cli_error("--method: want model or center, got '%s'", value);
                return -1;
            }
        } else if (f->kind == K_INT) {
            long v;
            int iv;
            if (cli_int(name, value, 0, 1000000, &v))
                return -1;
            iv = (int)v;
            memcpy((char *)cfg + f->off, &iv, sizeof(iv));
        } else {
            double v;
            if (cli_double(name, value, &v))
                return -1;
            if (f->kind == K_DEG)
                v *= CLI_DEG;
            memcpy((char *)cfg + f->off, &v, sizeof(v));
        }
        return 1;
    }
    return 0;
}

void cli_config_help(FILE *out)
{
    mmg_config d;
    size_t k;
    mmg_config_init(&d);
    fputs("Device configuration (defaults: mmg_config_init, the default profile; angles in degrees):\n", out);
    for (k = 0; k < NFLAGS; k++) {
        const cfg_flag *f = &cfg_flags[k];
        char left[40], def[40];
        snprintf(left, sizeof(left), "%s %s", f->name, f->arg);
        if (f->kind == K_METHOD)
            snprintf(def, sizeof(def), "%s", d.method == MMG_METHOD_CENTER ? "center" : "model");
        else if (f->kind == K_INT) {
            int v;
            memcpy(&v, (const char *)&d + f->off, sizeof(v));
            snprintf(def, sizeof(def), "%d", v);
        } else {
            double v;
            memcpy(&v, (const char *)&d + f->off, sizeof(v));
            snprintf(def, sizeof(def), "%.10g", f->kind == K_DEG ? v / CLI_DEG : v);
        }
        fprintf(out, "  %-24s %s (default %s)\n", left, f->help, def);
    }
}

int cli_check_config(const mmg_config *cfg)
{
    char msg[256];
    int rc = mmg_config_check(cfg, msg, sizeof(msg));
    if (rc != MMG_OK) {
        cli_error("config: %s", msg[0] ? msg : mmg_strerror(rc));
        return -1;
    }
    return 0;
}

const char *cli_state_name(int s)
{
    return s == MMG_STATE_CONVERGED ? "CONVERGED" : s == MMG_STATE_ESTIMATING ? "ESTIMATING" : "SETTLING";
}

void cli_flags_str(unsigned flags, char *out, size_t cap)
{
    static const struct {
        unsigned bit;
        const char *name;
    } names[] = {
        {MMG_FLAG_AMBIGUOUS, "AMBIGUOUS"},           {MMG_FLAG_REJECTED, "REJECTED"},
        {MMG_FLAG_MODEL_MISMATCH, "MODEL_MISMATCH"}, {MMG_FLAG_OUT_OF_RANGE, "OUT_OF_RANGE"},
        {MMG_FLAG_TILT, "TILT"},                     {MMG_FLAG_BIAS_ESTIMATED, "BIAS_ESTIMATED"},
        {MMG_FLAG_POSITION_SETTLING, "POSITION_SETTLING"}, {MMG_FLAG_CALIBRATED, "CALIBRATED"},
    };
    size_t k, len = 0;
    if (!cap)
        return;
    out[0] = '\0';
    for (k = 0; k < sizeof(names) / sizeof(names[0]); k++)
        if (flags & names[k].bit) {
            int w = snprintf(out + len, cap - len, "%s%s", len ? "|" : "", names[k].name);
            if (w < 0 || (size_t)w >= cap - len)
                return;
            len += (size_t)w;
        }
    if (!len)
        snprintf(out, cap, "none");
}

const char *cli_err_name(int err)
{
    switch (err) {
    case MMG_OK: return "MMG_OK";
    case MMG_E_NULL: return "MMG_E_NULL";
    case MMG_E_STRUCT_SIZE: return "MMG_E_STRUCT_SIZE";
    case MMG_E_RANGE: return "MMG_E_RANGE";
    case MMG_E_CONFIG: return "MMG_E_CONFIG";
    case MMG_E_THRESHOLD: return "MMG_E_THRESHOLD";
    case MMG_E_NOMEM: return "MMG_E_NOMEM";
    case MMG_E_BUFFER: return "MMG_E_BUFFER";
    case MMG_E_ALIGN: return "MMG_E_ALIGN";
    case MMG_E_POSITIONS: return "MMG_E_POSITIONS";
    case MMG_E_NUMERIC: return "MMG_E_NUMERIC";
    case MMG_E_CAL_MAGIC: return "MMG_E_CAL_MAGIC";
    case MMG_E_CAL_VERSION: return "MMG_E_CAL_VERSION";
    case MMG_E_CAL_TRUNCATED: return "MMG_E_CAL_TRUNCATED";
    case MMG_E_CAL_CRC: return "MMG_E_CAL_CRC";
    case MMG_E_CAL_FIELD: return "MMG_E_CAL_FIELD";
    case MMG_E_CAL_MISMATCH: return "MMG_E_CAL_MISMATCH";
    case MMG_E_NO_CALIBRATION: return "MMG_E_NO_CALIBRATION";
    case MMG_E_TEMPERATURE: return "MMG_E_TEMPERATURE";
    case MMG_E_UNIDENTIFIABLE: return "MMG_E_UNIDENTIFIABLE";
    case MMG_E_NO_CONVERGENCE: return "MMG_E_NO_CONVERGENCE";
    case MMG_E_INCONSISTENT: return "MMG_E_INCONSISTENT";
    default: return "MMG_E_?";
    }
}
