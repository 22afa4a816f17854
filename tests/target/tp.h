/* Minimal test harness shared by the target image and its host build.
 *
 * No stdio: on the target, newlib's printf would pull in malloc (stdio
 * buffers), and the image must link without any heap. Output goes through
 * tp_write() (semihosting SYS_WRITE on the target, semihost.c; stdout on
 * the host); numbers are formatted here. Lines:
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

/* Double precision in software (Cortex-M4F: single-precision FPU only).
 * libgcc's soft-float __aeabi_dsub (gcc 12.2, also in current GCC sources)
 * is not correctly rounded when the exponents differ by exactly 33 and
 * the result needs a one-bit left normalization (e.g. 1.0 - 0x1.265f56c18f9a6p-33:
 * 0x3fefffffffed9a0a instead of 0x3fefffffffed9a0b): the guard bit is
 * taken from a word it has already folded into the sticky bit. So on such
 * targets even the test stream may differ from the host's in rare last
 * bits, and its hashes are reported, not required to match. */
#if defined(__arm__) && !(defined(__ARM_FP) && (__ARM_FP & 8))
#define TP_SOFT_DOUBLE 1
#else
#define TP_SOFT_DOUBLE 0
#endif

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
void tp_value_info_u64(const char *name, uint64_t v); /* reported, never compared strictly */
/* a hash of the test stream: exact, except with software double (above) */
void tp_value_hash(const char *name, uint64_t v);
int tp_summary(void);          /* prints the totals; returns the exit status */
unsigned tp_failed(void);

/* test groups (tests/target/t_*.c) */
void t_config(void);
void t_nco(void);
void t_create(void);
void t_e2e(void);
void t_bench(void);
void t_inside(void);

/* the second end-to-end profile (t_e2e.c) */
struct mmg_config;
void tp_profile_b(struct mmg_config *c);

#endif
