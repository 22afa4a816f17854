/* Shared pieces of the libFuzzer harnesses: a byte consumer that never
 * reads past the input (missing bytes read as zero, so every input is a
 * valid program for the harness), the invariant check that aborts with a
 * message (libFuzzer and the replay runner both treat abort() as a
 * finding), and the checks every mmg_azimuth must pass.
 *
 * Built twice: with clang -fsanitize=fuzzer (libFuzzer supplies main) and,
 * in every other build, with standalone_main.c, which replays the
 * committed corpus as an ordinary test. */
#ifndef MMG_FUZZ_COMMON_H
#define MMG_FUZZ_COMMON_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmg/mmg.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FZ_CHECK(cond, ...)                                                             \
    do {                                                                                \
        if (!(cond)) {                                                                  \
            fprintf(stderr, "invariant violated at %s:%d: %s\n  ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                               \
            fputc('\n', stderr);                                                        \
            abort();                                                                    \
        }                                                                               \
    } while (0)

typedef struct fz {
    const uint8_t *p;
    size_t n;
} fz;

static inline uint8_t fz_u8(fz *f)
{
    if (!f->n)
        return 0;
    f->n--;
    return *f->p++;
}

static inline uint16_t fz_u16(fz *f)
{
    uint16_t lo = fz_u8(f);
    return (uint16_t)(lo | (uint16_t)(fz_u8(f) << 8));
}

static inline uint32_t fz_u32(fz *f)
{
    uint32_t v = fz_u16(f);
    return v | ((uint32_t)fz_u16(f) << 16);
}

static inline uint64_t fz_u64(fz *f)
{
    uint64_t v = fz_u32(f);
    return v | ((uint64_t)fz_u32(f) << 32);
}

/* Any bit pattern, NaNs and infinities included. */
static inline double fz_f64(fz *f)
{
    uint64_t u = fz_u64(f);
    double d;
    memcpy(&d, &u, sizeof(d));
    return d;
}

static inline float fz_f32(fz *f)
{
    uint32_t u = fz_u32(f);
    float x;
    memcpy(&x, &u, sizeof(x));
    return x;
}

/* xorshift64: deterministic pseudo-random choices derived from the input */
static inline uint64_t fz_rng(uint64_t *s)
{
    uint64_t x = *s ? *s : 0x9e3779b97f4a7c15u;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    *s = x;
    return x;
}

/* A sample the library must reject (non-finite or |x| > 1e30). */
static inline int fz_bad_sample(double x) { return !(fabs(x) <= 1e30); }

static inline int fz_known_code(int rc)
{
    return rc == MMG_OK || (rc <= MMG_E_NULL && rc >= MMG_E_NUMERIC) ||
           (rc <= MMG_E_CAL_MAGIC && rc >= MMG_E_TEMPERATURE);
}

#define FZ_ALL_FLAGS 0x00ffu
#define FZ_TWO_PI 6.283185307179586476925286766559

/* "Outputs finite or explicitly flagged": every field of a full-size
 * result is finite, except the documented not-available values. While
 * SETTLING the azimuth is NaN and its σ +inf; the per-position fields are
 * NaN (σ +inf) until the current position has an estimate (used == 0 and
 * no earlier visit); mismatch_chi2 is +inf for a noise-free segment. */
static inline void fz_check_azimuth(const mmg_azimuth *a, unsigned long long samples,
                                    unsigned long long rejected)
{
    FZ_CHECK(a->struct_size == sizeof(*a), "struct_size %zu", a->struct_size);
    FZ_CHECK(a->state == MMG_STATE_SETTLING || a->state == MMG_STATE_ESTIMATING ||
                 a->state == MMG_STATE_CONVERGED,
             "state %d", a->state);
    FZ_CHECK((a->flags & ~FZ_ALL_FLAGS) == 0, "flags 0x%x", a->flags);
    FZ_CHECK(a->samples == samples, "samples %llu, fed %llu", a->samples, samples);
    FZ_CHECK(a->rejected == rejected, "rejected %llu, expected %llu", a->rejected, rejected);
    FZ_CHECK(!!(a->flags & MMG_FLAG_REJECTED) == (rejected > 0), "REJECTED flag 0x%x, %llu rejected",
             a->flags, rejected);
    FZ_CHECK(isfinite(a->elapsed_s) && a->elapsed_s >= 0.0, "elapsed %g", a->elapsed_s);
    FZ_CHECK(isfinite(a->settle_remaining_s) && a->settle_remaining_s >= 0.0, "settle %g",
             a->settle_remaining_s);
    FZ_CHECK(a->positions <= MMG_MAX_POSITIONS, "positions %u", a->positions);
    FZ_CHECK(a->used <= samples, "used %llu > samples %llu", a->used, samples);
    if (a->state == MMG_STATE_SETTLING) {
        FZ_CHECK(isnan(a->azimuth_rad) && isnan(a->azimuth_alt_rad), "settling azimuth %g",
                 a->azimuth_rad);
        FZ_CHECK(isinf(a->sigma_rad) && a->sigma_rad > 0.0, "settling sigma %g", a->sigma_rad);
    } else {
        FZ_CHECK(a->azimuth_rad >= 0.0 && a->azimuth_rad < FZ_TWO_PI, "azimuth %.17g", a->azimuth_rad);
        FZ_CHECK(a->azimuth_alt_rad >= 0.0 && a->azimuth_alt_rad < FZ_TWO_PI, "alt %.17g",
                 a->azimuth_alt_rad);
        FZ_CHECK(isfinite(a->sigma_rad) && a->sigma_rad >= 0.0, "sigma %g", a->sigma_rad);
        FZ_CHECK(a->positions >= 1, "estimate from %u positions", a->positions);
        FZ_CHECK(isfinite(a->bias_rad_s) && isfinite(a->bias_sigma_rad_s) && a->bias_sigma_rad_s >= 0.0,
                 "bias %g sigma %g", a->bias_rad_s, a->bias_sigma_rad_s);
    }
    if (a->used > 0) {
        /* the current position's segment was solved: its numbers exist */
        FZ_CHECK(isfinite(a->rate_rad_s) && isfinite(a->rate_sigma_rad_s), "rate %g sigma %g",
                 a->rate_rad_s, a->rate_sigma_rad_s);
        FZ_CHECK(isfinite(a->quadrature_rad_s) && isfinite(a->quadrature_sigma_rad_s), "quad %g %g",
                 a->quadrature_rad_s, a->quadrature_sigma_rad_s);
        FZ_CHECK(isfinite(a->center) && isfinite(a->swing) && a->swing >= 0.0, "center %g swing %g",
                 a->center, a->swing);
        FZ_CHECK(isfinite(a->feedthrough_re) && isfinite(a->feedthrough_im), "feedthrough %g %g",
                 a->feedthrough_re, a->feedthrough_im);
        FZ_CHECK(!isnan(a->mismatch_chi2) && a->mismatch_chi2 >= 0.0, "chi2 %g", a->mismatch_chi2);
    } else {
        /* no solved segment here: NaN (σ +inf), or an earlier visit's rate */
        FZ_CHECK(isnan(a->rate_rad_s) || isfinite(a->rate_rad_s), "rate %g", a->rate_rad_s);
        FZ_CHECK(isnan(a->rate_rad_s) == isinf(a->rate_sigma_rad_s), "rate %g sigma %g",
                 a->rate_rad_s, a->rate_sigma_rad_s);
        FZ_CHECK(isnan(a->quadrature_rad_s) && isnan(a->center) && isnan(a->swing),
                 "unsolved segment reports quad %g center %g swing %g", a->quadrature_rad_s,
                 a->center, a->swing);
        FZ_CHECK(a->mismatch_chi2 == 0.0, "chi2 %g", a->mismatch_chi2);
    }
    FZ_CHECK(!(a->flags & MMG_FLAG_BIAS_ESTIMATED) || a->state != MMG_STATE_SETTLING,
             "bias flag while settling");
}

#endif
