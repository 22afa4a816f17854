/* Portable unsigned 128-bit arithmetic modulo 2^128 (no __int128: the
 * 32-bit Cortex-M targets do not have it). Used for exact NCO phases. */
#ifndef MMG_DSP_U128_H
#define MMG_DSP_U128_H

#include <stdint.h>

typedef struct mmg_u128 {
    uint64_t hi, lo;
} mmg_u128;

static inline mmg_u128 mmg_u128_make(uint64_t hi, uint64_t lo)
{
    mmg_u128 r;
    r.hi = hi;
    r.lo = lo;
    return r;
}

static inline mmg_u128 mmg_u128_add(mmg_u128 a, mmg_u128 b)
{
    mmg_u128 r;
    r.lo = a.lo + b.lo;
    r.hi = a.hi + b.hi + (r.lo < a.lo ? 1u : 0u);
    return r;
}

static inline mmg_u128 mmg_u128_sub(mmg_u128 a, mmg_u128 b)
{
    mmg_u128 r;
    r.lo = a.lo - b.lo;
    r.hi = a.hi - b.hi - (a.lo < b.lo ? 1u : 0u);
    return r;
}

static inline mmg_u128 mmg_u128_shl1(mmg_u128 a)
{
    return mmg_u128_make((a.hi << 1) | (a.lo >> 63), a.lo << 1);
}

static inline int mmg_u128_eq(mmg_u128 a, mmg_u128 b) { return a.hi == b.hi && a.lo == b.lo; }

/* Full 64x64 -> 128 product from 32-bit halves. */
static inline mmg_u128 mmg_u128_mul64(uint64_t a, uint64_t b)
{
    uint64_t a0 = a & 0xffffffffu, a1 = a >> 32;
    uint64_t b0 = b & 0xffffffffu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    mmg_u128 r;
    r.lo = (p00 & 0xffffffffu) | (mid << 32);
    r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
    return r;
}

/* a * n mod 2^128 */
static inline mmg_u128 mmg_u128_mul(mmg_u128 a, uint64_t n)
{
    mmg_u128 r = mmg_u128_mul64(a.lo, n);
    r.hi += a.hi * n;
    return r;
}

#endif
