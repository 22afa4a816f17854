/* NCO exactness (lib/dsp/nco.h, white-box): the 128-bit phase increment
 * is round(frac(f/f_s)·2^128), proved with exact multi-word integer
 * arithmetic written here (32-bit limbs: no __int128 on ARM32), and the
 * phase after n samples is exactly n·inc mod 2^128. */
#include <math.h>
#include <string.h>

#include "dsp/nco.h"
#include "tp.h"

#define NL 12 /* 384-bit integers: every quantity below stays under 2^370 */

typedef struct bn {
    uint32_t w[NL]; /* little-endian limbs */
} bn;

static bn bn_u64(uint64_t v)
{
    bn r;
    memset(&r, 0, sizeof(r));
    r.w[0] = (uint32_t)v;
    r.w[1] = (uint32_t)(v >> 32);
    return r;
}

static int bn_bits(const bn *a)
{
    int i, b;
    for (i = NL - 1; i >= 0; i--)
        if (a->w[i])
            for (b = 31; b >= 0; b--)
                if (a->w[i] >> b & 1u)
                    return 32 * i + b + 1;
    return 0;
}

static int bn_bit(const bn *a, int i) { return (int)(a->w[i / 32] >> (i % 32) & 1u); }

static bn bn_shl(bn a, int s)
{
    bn r;
    int i;
    memset(&r, 0, sizeof(r));
    for (i = NL - 1; i >= 0; i--) {
        int src = i - s / 32, sh = s % 32;
        uint32_t v = 0;
        if (src >= 0 && src < NL)
            v = a.w[src] << sh;
        if (sh && src - 1 >= 0 && src - 1 < NL)
            v |= a.w[src - 1] >> (32 - sh);
        r.w[i] = v;
    }
    return r;
}

static int bn_cmp(const bn *a, const bn *b)
{
    int i;
    for (i = NL - 1; i >= 0; i--)
        if (a->w[i] != b->w[i])
            return a->w[i] < b->w[i] ? -1 : 1;
    return 0;
}

static bn bn_add(bn a, const bn *b)
{
    uint64_t c = 0;
    int i;
    for (i = 0; i < NL; i++) {
        c += (uint64_t)a.w[i] + b->w[i];
        a.w[i] = (uint32_t)c;
        c >>= 32;
    }
    return a;
}

static bn bn_sub(bn a, const bn *b) /* a >= b */
{
    int64_t c = 0;
    int i;
    for (i = 0; i < NL; i++) {
        c += (int64_t)a.w[i] - (int64_t)b->w[i];
        a.w[i] = (uint32_t)c;
        c = c < 0 ? -1 : 0;
    }
    return a;
}

static bn bn_mul(const bn *a, const bn *b) /* low NL limbs of a·b */
{
    bn r;
    int i, j;
    memset(&r, 0, sizeof(r));
    for (i = 0; i < NL; i++) {
        uint64_t c = 0;
        for (j = 0; i + j < NL; j++) {
            c += (uint64_t)a->w[i] * b->w[j] + r.w[i + j];
            r.w[i + j] = (uint32_t)c;
            c >>= 32;
        }
    }
    return r;
}

static bn bn_mod(const bn *a, const bn *m) /* binary long division */
{
    bn r;
    int i;
    memset(&r, 0, sizeof(r));
    for (i = bn_bits(a) - 1; i >= 0; i--) {
        r = bn_shl(r, 1);
        r.w[0] |= (uint32_t)bn_bit(a, i);
        if (bn_cmp(&r, m) >= 0)
            r = bn_sub(r, m);
    }
    return r;
}

static bn bn_from_u128(mmg_u128 v)
{
    bn r = bn_u64(v.lo), h = bn_shl(bn_u64(v.hi), 64);
    return bn_add(r, &h);
}

/* |x| = M·2^e exactly, from the IEEE bits (no libm) */
static void split(double x, uint64_t *m, int *e)
{
    uint64_t b;
    int ex;
    memcpy(&b, &x, sizeof(b));
    ex = (int)(b >> 52 & 0x7ffu);
    *m = b & (((uint64_t)1 << 52) - 1u);
    if (ex == 0) {
        *e = -1074;
    } else {
        *m |= (uint64_t)1 << 52;
        *e = ex - 1075;
    }
}

/* 1 if inc = round(frac(f/fs)·2^128) mod 2^128 (either way at a tie),
 * 0 if not, -1 if the case is outside the verifier's word size. */
static int verify(double f, double fs, mmg_u128 inc)
{
    uint64_t mf, ms;
    int ef, es, S;
    bn num, den, B, R, I, P, D, twoD, two128;
    int k;

    if (f == 0.0)
        return inc.hi == 0 && inc.lo == 0;
    split(f, &mf, &ef);
    split(fs, &ms, &es);
    S = ef - es + 128;
    /* T = frac(f/fs)·2^128 = (Num mod 2^128·Den)/Den with Num/Den = |f|·2^128/fs */
    num = bn_shl(bn_u64(mf), S > 0 ? S : 0);
    den = bn_shl(bn_u64(ms), S < 0 ? -S : 0);
    if (bn_bits(&num) > 32 * NL - 140 || bn_bits(&den) > 32 * NL - 140)
        return -1;
    B = bn_shl(den, 128);
    R = bn_mod(&num, &B);
    if (f < 0.0 && bn_bits(&R) > 0) /* frac(−y) = 1 − frac(y) */
        R = bn_sub(B, &R);
    two128 = bn_shl(bn_u64(1), 128);
    I = bn_from_u128(inc);
    for (k = 0; k < 2; k++) { /* inc, or inc + 2^128 when the rounding wrapped */
        P = bn_mul(&I, &den);
        D = bn_cmp(&P, &R) >= 0 ? bn_sub(P, &R) : bn_sub(R, &P);
        twoD = bn_shl(D, 1);
        if (bn_cmp(&twoD, &den) <= 0)
            return 1;
        I = bn_add(I, &two128);
    }
    return 0;
}

static uint64_t rng_state = 0x243f6a8885a308d3ull;
static uint64_t next64(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static int one(double f, double fs, mmg_u128 *inc)
{
    mmg_u128 v;
    if (mmg_nco_increment(f, fs, &v) != 0)
        return 0;
    if (inc)
        *inc = v;
    return verify(f, fs, v) == 1;
}

void t_nco(void)
{
    mmg_u128 inc_d, inc_p, acc, inc;
    double fixed[][2] = {
        {2000.0, 100000.0},      {4000.5, 100000.0}, {-2000.0, 100000.0},
        {100000.0 / 3.0, 100000.0}, {175000.0, 100000.0}, {0.5, 100000.0},
        {1e-30, 1.0},            {0x1p-129, 1.0},    {0x1p-130, 1.0},
        {3.0 * 0x1p-130, 1.0},   {1.0 - 0x1p-53, 1.0}, {-0x1p-140, 1.0},
        {0x1p59, 1.0},           {123456.789, 2e6},  {1e5, 1e5},
    };
    size_t i;
    int ok, bad = 0, outside = 0;
    uint64_t n;

    ok = 1;
    for (i = 0; i < sizeof(fixed) / sizeof(fixed[0]); i++)
        if (!one(fixed[i][0], fixed[i][1], NULL)) {
            ok = 0;
            tp_puts("I   nco case ");
            tp_put_uint(i);
            tp_puts(" wrong\n");
        }
    tp_check(ok, "nco: increment = round(frac(f/fs)*2^128) for 15 edge cases");

    /* random doubles: f in (−2^k fs, 2^k fs), any mantissa */
    for (i = 0; i < 300; i++) {
        uint64_t r = next64();
        double fs = 1e3 + (double)(r >> 40) * 0.59; /* 1e3 .. 1e7 Hz */
        double mant = (double)(next64() >> 11) * 0x1p-53;
        int ex = (int)(next64() % 80u) - 60; /* |f/fs| from 2^-60 to 2^20 */
        double f = mant * fs;
        int s;
        while (ex > 0) {
            f *= 2.0;
            ex--;
        }
        while (ex < 0) {
            f *= 0.5;
            ex++;
        }
        if (r & 1u)
            f = -f;
        if (mmg_nco_increment(f, fs, &inc) != 0) {
            bad++;
            continue;
        }
        s = verify(f, fs, inc);
        if (s < 0)
            outside++;
        else if (s == 0)
            bad++;
    }
    tp_check(bad == 0 && outside == 0, "nco: 300 random (f, fs) pairs exact");

    ok = mmg_nco_increment(0x1p61, 1.0, &inc) == -1;
    ok &= mmg_nco_increment(1.0, 0.0, &inc) == -1;
    ok &= mmg_nco_increment(1.0, -5.0, &inc) == -1;
    ok &= mmg_nco_increment((double)NAN, 1.0, &inc) == -1;
    ok &= mmg_nco_increment(1.0, (double)INFINITY, &inc) == -1;
    tp_check(ok, "nco: |f/fs| = 2^61, fs <= 0 and non-finite rejected");

    /* phase after n samples: n·inc mod 2^128, against repeated addition
     * (every step for 2e5 samples) and a wide product at n = 1e10 */
    inc_d = inc_p = mmg_u128_make(0, 0);
    one(2000.0, 100000.0, &inc_d);
    one(4000.5, 100000.0, &inc_p);
    acc = mmg_u128_make(0, 0);
    ok = 1;
    for (n = 1; n <= 200000u && ok; n++) {
        acc = mmg_u128_add(acc, inc_p);
        ok = mmg_u128_eq(acc, mmg_nco_phase_at(inc_p, n));
    }
    tp_check(ok, "nco: phase_at(n) == n additions of inc, n <= 2e5");
    {
        bn I = bn_from_u128(inc_p), N = bn_u64(10000000000ull), P = bn_mul(&I, &N);
        mmg_u128 ph = mmg_nco_phase_at(inc_p, 10000000000ull);
        uint64_t lo = (uint64_t)P.w[0] | (uint64_t)P.w[1] << 32;
        uint64_t hi = (uint64_t)P.w[2] | (uint64_t)P.w[3] << 32;
        tp_check(ph.lo == lo && ph.hi == hi, "nco: phase_at(1e10) == 1e10*inc mod 2^128");
    }
    /* the drift bound that follows: after n samples the phase differs from
     * the exact rational phase by at most n/2 units of 2^-128 cycle */
    tp_check(mmg_nco_cycles(mmg_u128_make(0x8000000000000000ull, 0)) == -0.5 &&
                 mmg_nco_cycles(mmg_u128_make(0x4000000000000000ull, 0)) == 0.25,
             "nco: phase to signed cycles");
    tp_value_u64("nco.drive.hi", inc_d.hi);
    tp_value_u64("nco.drive.lo", inc_d.lo);
    tp_value_u64("nco.pump.hi", inc_p.hi);
    tp_value_u64("nco.pump.lo", inc_p.lo);
}
