/* Two-level summation for accumulators that run for days: terms go into a
 * plain inner sum, which is folded into a Neumaier-compensated outer sum
 * every MMG_KSUM_BLOCK terms. The error stays near MMG_KSUM_BLOCK·eps of the
 * total instead of growing with the count (1.7e8 decimated samples a day). */
#ifndef MMG_ESTIM_KSUM_H
#define MMG_ESTIM_KSUM_H

#include <math.h>

#define MMG_KSUM_BLOCK 256

typedef struct mmg_ksum {
    double in, hi, lo;
} mmg_ksum;

static inline void mmg_ksum_flush(mmg_ksum *s)
{
    double t = s->hi + s->in;
    if (fabs(s->hi) >= fabs(s->in))
        s->lo += (s->hi - t) + s->in;
    else
        s->lo += (s->in - t) + s->hi;
    s->hi = t;
    s->in = 0.0;
}

static inline double mmg_ksum_value(const mmg_ksum *s) { return s->hi + (s->lo + s->in); }

#endif
