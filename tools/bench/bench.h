/* mmg-bench helpers: timing, the comparison chains, the accuracy check,
 * the simulator against GSL (also bench/sim_vs_gsl's). Not part of any
 * library. */
#ifndef MMG_TOOLS_BENCH_H
#define MMG_TOOLS_BENCH_H

#include <stddef.h>
#include <stdint.h>

/* ---- util.c ---------------------------------------------------------- */
double mb_now(void);                       /* process CPU time, s */
double mb_median(double *v, int n);        /* sorts v */
/* .text section size of an ELF file, or -1 */
long mb_elf_text_size(const char *path);
/* xorshift64 in [0, 1) */
double mb_uniform(uint64_t *s);

/* ---- naive.c: the textbook double chain -------------------------------
 * Per-sample NCO (phase accumulated in double, sin and cos per sample),
 * mixer 2x·e^{−iθ}, order-4 Butterworth as two full-rate biquads
 * (bilinear, prewarped) on I and Q, keep every n-th output. */
typedef struct mb_naive {
    double b[2][5]; /* b0 b1 b2 a1 a2 per section */
    double w[2][2][2];
    double ph, dph;
    int n, cnt;
    size_t nout;
    double sink;    /* keeps the outputs observable */
} mb_naive;

void mb_naive_init(mb_naive *c, double fs, double fd, double phid, double fc, int n);
/* feeds k samples; with out != NULL stores the decimated outputs (re, im)
 * and their sample indices */
void mb_naive_run_f32(mb_naive *c, const float *x, size_t k);
void mb_naive_run_f64(mb_naive *c, const double *x, size_t k, double *out, uint64_t *idx,
                      uint64_t first);
/* complex gain of the biquads at baseband frequency f (Hz) */
void mb_naive_gain(const mb_naive *c, double f, double fs, double *re, double *im);

/* ---- liquid_chain.c: liquid-dsp's equivalent (optional) ----------------
 * nco_crcf mixer, iirfilt_crcf 4th-order Butterworth (SOS) on I and Q,
 * decimation by 100. Returns the time for k samples, or -1 when liquid is
 * not built in. */
int mb_liquid_available(void);
double mb_liquid_run(const float *x, size_t k, double fs, double fd, double fc);

/* ---- sim_gsl.c: simulator against GSL rk8pd (optional) ----------------
 * The case: eq. (7), default profile, heading 30 deg, quadrature 10 w_E
 * (Hill's steady state solved once). mb_simgsl_compare fills the medians
 * and minima of `runs` interleaved timings for n samples (n >= 1000, runs
 * <= 32) with the simulator and with rk8pd at abs = rel tolerance 1e-12,
 * one driver_apply per sample, started from rest or on Hill's state, and
 * both errors against Hill's steady state (relative, last tenth). Each
 * returns 0, or -1 (NULL) on a failure or when GSL is not built in. */
typedef struct mb_simgsl {
    double sim_s, gsl_s;         /* medians, seconds for n samples */
    double sim_min_s, gsl_min_s; /* the fastest runs */
    double sim_err, gsl_err;     /* max |x − Hill| / max |Hill| over the last tenth */
    long gsl_steps;              /* rk8pd steps over the n samples */
    size_t n;
} mb_simgsl;
typedef struct mb_simgsl_case mb_simgsl_case;
mb_simgsl_case *mb_simgsl_case_new(void);
void mb_simgsl_case_free(mb_simgsl_case *c);
int mb_simgsl_compare(mb_simgsl_case *c, size_t n, int runs, int from_rest, mb_simgsl *out);
/* mmg-bench's form: started on Hill's state */
int mb_simgsl_run(size_t n, int runs, mb_simgsl *out);
double mb_sim_rate(size_t n, int runs); /* simulator alone, samples/s (median) */

/* ---- accuracy.c: libmmg against the naive chain -----------------------
 * A noise-free model signal s = Re((D + B e^{iΔt} + M e^{−iΔt}) e^{iθ}),
 * both chains, each output divided by its chain's exact gain, least squares
 * for (D, B, M) over the settled part: the largest relative difference of
 * the libmmg and naive coefficients, and of each against the truth. */
typedef struct mb_accuracy {
    double lib_vs_naive, lib_vs_truth, naive_vs_truth;
    int chunk_identical;       /* azimuth bits equal for chunk 4096, 1, 7, N, random, f64 */
} mb_accuracy;
int mb_accuracy_run(int profile2, double seconds, mb_accuracy *out);

/* the two profiles: 0 default (100 kHz, 2000 Hz), 1 (96 kHz, 2100.7 Hz) */
struct mmg_config;
void mb_profile(int which, struct mmg_config *c);

#endif
