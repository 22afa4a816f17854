/* Minimal test harness shared by the target image and its host build.
 *
 * No stdio: on the target, newlib's printf would pull in malloc (stdio
 * buffers), and the image must link without any heap. Output goes through
 * tp_write() (semihosting write(2) on target, stdout on host); numbers are
 * formatted here. Lines:
 *   ok N <what>            a passed check
 *   FAIL N <what>          a failed check
 *   V <name> <hex> <tol>   a value for the host/target comparison: the
 *                          IEEE bit pattern (or integer) in hex, and
 *                          "exact", a relative tolerance, or "info"
 *   I <text>               information (target-specific, not compared) */
#ifndef MMG_TARGET_TP_H
#define MMG_TARGET_TP_H

#include <stddef.h>
#include <stdint.h>

/* platform layer: tp_io_target.c or tp_io_host.c */
void tp_write(const char *s, size_t n);
const char *tp_platform(void);
/* free-running tick counter; 0 ticks per call where there is none */
int tp_timer_start(void);
uint32_t tp_ticks(void);

/* output */
void tp_puts(const char *s);
void tp_put_int(long long v);
void tp_put_uint(unsigned long long v);
void tp_put_hex64(uint64_t v);
void tp_put_dbl(double x);     /* 9 significant digits */
void tp_put_fix(double x, int decimals);
void tp_nl(void);

/* checks and values */
int tp_check(int cond, const char *what);
void tp_value(const char *name, double x, const char *tol);
void tp_value_u64(const char *name, uint64_t v);
int tp_summary(void);          /* prints the totals; returns the exit status */
unsigned tp_failed(void);

/* test groups (tests/target/t_*.c) */
void t_config(void);
void t_nco(void);
void t_create(void);
void t_e2e(void);
void t_bench(void);

#endif
