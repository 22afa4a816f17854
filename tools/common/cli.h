/* Command-line helpers shared by the tools: one-line errors, number and
 * list parsing, the device-configuration flags, progress output. */
#ifndef MMG_TOOLS_CLI_H
#define MMG_TOOLS_CLI_H

#include <stdio.h>

#include "mmg/mmg.h"

#define CLI_PI 3.14159265358979323846
#define CLI_DEG (CLI_PI / 180.0)
/** Earth rate ω_E, rad/s (DESIGN section 2). */
#define CLI_WE 7.2921150e-5

/* Exit codes, the same in every tool (docs/tools.md). */
#define EXIT_USAGE 2 /* bad command line */
#define EXIT_DATA 3  /* bad input file: recording, sidecar, table, model */
#define EXIT_CHECK 4 /* a requested check failed (mmg-azimuth --check-truth) */

/** The tool's name, for messages ("mmg-azimuth"). */
extern const char *cli_prog;

#if defined(__GNUC__)
#define CLI_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define CLI_PRINTF(a, b)
#endif

/** Print "prog: message\n" on stderr (one line: newlines in the message become spaces). */
void cli_error(const char *fmt, ...) CLI_PRINTF(1, 2);
/** Print "prog: warning: message\n" on stderr. */
void cli_warn(const char *fmt, ...) CLI_PRINTF(1, 2);

/**
 * Iterate over the command line. Accepts "--name value" and "--name=value".
 * Call with *i starting at 1. Returns 0 at the end, 1 with *name set (and
 * *inline_val to the text after '=', or NULL). Positional arguments come
 * back with *name = NULL and *inline_val = the argument.
 */
int cli_next(int argc, char **argv, int *i, const char **name, const char **inline_val);
/** The option's value: the inline one, or the next argument (consumed). NULL (and an error printed) if missing. */
const char *cli_value(int argc, char **argv, int *i, const char *name, const char *inline_val);

/** Parse a finite double; on failure print "prog: --opt: bad number 'v'" and return -1. */
int cli_double(const char *opt, const char *v, double *out);
int cli_int(const char *opt, const char *v, long lo, long hi, long *out);
int cli_u64(const char *opt, const char *v, unsigned long long *out);
/** Comma-separated list of finite doubles, 1..cap values. Returns the count or -1. */
int cli_list(const char *opt, const char *v, double *out, int cap);

/**
 * If `name` is a device-configuration flag (see cli_config_help), apply it to cfg and return 1
 * (-1 on a bad value, with the error printed); return 0 for any other option. Angles are in
 * degrees on the command line, radians in cfg.
 */
int cli_config_option(const char *name, const char *value, mmg_config *cfg);
/** 1 if name is a device-configuration flag (it takes a value). */
int cli_is_config_option(const char *name);
/** The help text block describing the device-configuration flags. */
void cli_config_help(FILE *f);
/** Validate cfg with mmg_config_check(); on failure print "prog: config: <reason>" and return -1. */
int cli_check_config(const mmg_config *cfg);

const char *cli_state_name(int state);
/** Flags as "AMBIGUOUS|TILT|..." ("none" if 0). */
void cli_flags_str(unsigned flags, char *out, size_t cap);
/** Name of an MMG_E_* code ("MMG_E_CAL_CRC"). */
const char *cli_err_name(int err);

#endif
