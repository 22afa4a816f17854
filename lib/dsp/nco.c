#include "dsp/nco.h"

#include <math.h>

/* Split a finite, non-zero |x| into an odd-free integer mantissa M < 2^53
 * and an exponent e with |x| = M·2^e exactly. */
static void split_double(double x, uint64_t *m, int *e)
{
    int ex;
    double fr = frexp(fabs(x), &ex); /* |x| = fr·2^ex, fr in [0.5, 1) */
    *m = (uint64_t)ldexp(fr, 53);    /* exact: fr has at most 53 bits */
    *e = ex - 53;
}

int mmg_nco_increment(double f, double fs, mmg_u128 *inc)
{
    uint64_t mf, ms, rem;
    int ef, es;
    long shift;
    mmg_u128 q;

    if (!isfinite(f) || !isfinite(fs) || !(fs > 0.0))
        return -1;
    if (f == 0.0) {
        *inc = mmg_u128_make(0, 0);
        return 0;
    }
    split_double(f, &mf, &ef);
    split_double(fs, &ms, &es);
    /* frac(|f|/fs)·2^128 = frac-part bits of mf·2^(ef-es+128)/ms.
     * Long division, one bit per step, keeping the quotient mod 2^128. */
    shift = (long)ef - (long)es + 128;
    if (shift > 128 + 60)
        return -1;
    if (shift < -1) {
        q = mmg_u128_make(0, 0); /* below 2^-129 cycle per sample */
    } else {
        q = mmg_u128_make(0, mf / ms);
        rem = mf % ms;
        if (shift < 0) {
            /* value = mf·2^shift/ms < 2^(1+shift) <= 1: only the rounding
             * is left, and only shift = -1 can round up. */
            q = mmg_u128_make(0, (shift == -1 && mf >= ms) ? 1u : 0u);
        } else {
            long i;
            for (i = 0; i < shift; i++) {
                q = mmg_u128_shl1(q);
                rem <<= 1; /* rem < ms < 2^53, so no overflow */
                if (rem >= ms) {
                    rem -= ms;
                    q = mmg_u128_add(q, mmg_u128_make(0, 1));
                }
            }
            if (2 * rem >= ms) /* round half up */
                q = mmg_u128_add(q, mmg_u128_make(0, 1));
        }
    }
    if (f < 0.0)
        q = mmg_u128_sub(mmg_u128_make(0, 0), q);
    *inc = q;
    return 0;
}

double mmg_nco_cycles(mmg_u128 phase)
{
    /* Top 53 bits as a signed integer count of 2^-53 cycle, rounded. */
    uint64_t top = phase.hi >> 11;
    uint64_t round_bit = (phase.hi >> 10) & 1u;
    int64_t s;
    top += round_bit;
    top &= ((uint64_t)1 << 53) - 1u; /* rounding may wrap past one cycle */
    s = (int64_t)top;
    if (s >= ((int64_t)1 << 52))
        s -= (int64_t)1 << 53;
    return ldexp((double)s, -53);
}

double mmg_nco_angle(mmg_u128 phase)
{
    return 6.283185307179586476925286766559 * mmg_nco_cycles(phase);
}
