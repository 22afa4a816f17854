/* Portable Gaussian generator (see rng.h). Everything here uses integer
 * operations and correctly rounded IEEE double +, −, ×, ÷ only: no libm. */
#include "sim/rng.h"

#include "sim/rng_tables.h"

/* fdlibm's Cody–Waite split of ln 2: LN2_HI has 32 significant bits, so
 * k·LN2_HI is exact for |k| < 2^20. */
#define LN2_HI 0x1.62e42feep-1
#define LN2_LO 0x1.a39ef35793c76p-33
#define INV_LN2 0x1.71547652b82fep+0
#define SQRT_HALF 0x1.6a09e667f3bcdp-1

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

void mmg_sim_rng_seed(mmg_sim_rng *g, uint64_t seed, unsigned stream)
{
    uint64_t x = seed;
    unsigned i;
    /* SplitMix64 is a bijection of its counter, so four consecutive outputs
     * are distinct and the all-zero xoshiro state cannot occur. */
    for (i = 0; i < 4u * stream; i++)
        (void)splitmix64(&x);
    for (i = 0; i < 4; i++)
        g->s[i] = splitmix64(&x);
}

/* e^t, t in [−8, 0]: t = k·ln2 + u with |u| <= ln2/2 + 2^-40, e^u by its
 * Taylor polynomial of degree 14 (truncation < 2e-18), then 2^k by exact
 * halvings. Only the wedge test of the ziggurat calls it, where its error
 * (a few ulp) moves the acceptance boundary by that much relative. */
double mmg_sim_exp_neg(double t)
{
    int k = (int)(t * INV_LN2 - 0.5); /* truncation towards 0: round(t/ln2) */
    double kd = (double)k;
    double u = (t - kd * LN2_HI) - kd * LN2_LO;
    double p = mmg_sim_exp_c[14];
    int i;
    for (i = 13; i >= 0; i--)
        p = p * u + mmg_sim_exp_c[i];
    for (i = k; i < 0; i++)
        p *= 0.5;
    return p;
}

/* ln(m·2^-53), m in [1, 2^53]: m·2^-53 = f·2^e with f in [√½, √2), found
 * with integer shifts; ln f = 2 atanh(s), s = (f − 1)/(f + 1), |s| <= 0.172,
 * by 12 terms of its series (truncation < 1e-19). */
double mmg_sim_log_u53(uint64_t m)
{
    int bl = 0, e, i;
    double f, s, s2, p, ed;
    while (bl < 64 && (m >> bl) != 0)
        bl++;
    /* top bit to bit 63: at most 53 significant bits, so the conversion is exact */
    f = (double)(m << (64 - bl)) * 0x1p-64; /* in [0.5, 1) */
    e = bl - 53;
    if (f < SQRT_HALF) {
        f *= 2.0;
        e -= 1;
    }
    s = (f - 1.0) / (f + 1.0);
    s2 = s * s;
    p = mmg_sim_log_c[11];
    for (i = 10; i >= 0; i--)
        p = p * s2 + mmg_sim_log_c[i];
    ed = (double)e;
    return ed * LN2_HI + (2.0 * s * p + ed * LN2_LO);
}

/* Marsaglia's tail method: x = −ln(U1)/r, y = −ln(U2), accept if 2y > x²;
 * U1, U2 in (0, 1] so the logarithm is finite. */
static double tail(mmg_sim_rng *g)
{
    for (;;) {
        double x = -mmg_sim_log_u53((mmg_sim_rng_u64(g) >> 11) + 1u) / MMG_SIM_ZIG_R;
        double y = -mmg_sim_log_u53((mmg_sim_rng_u64(g) >> 11) + 1u);
        if (y + y >= x * x)
            return MMG_SIM_ZIG_R + x;
    }
}

double mmg_sim_rng_normal_slow(mmg_sim_rng *g, uint64_t u)
{
    for (;;) {
        unsigned i = (unsigned)(u & 0xffu);  /* layer: bits 0..7 */
        int neg = (int)((u >> 8) & 1u);       /* sign: bit 8 */
        uint64_t j = u >> 11;                 /* abscissa: bits 11..63 */
        double x = (double)j * mmg_sim_zig_w[i];
        double v, y;
        if (j < mmg_sim_zig_k[i])             /* inside the layer's core */
            return neg ? -x : x;
        if (i == 0) {
            x = tail(g);
            return neg ? -x : x;
        }
        /* wedge between x[i+1] and x[i]: uniform height in the layer */
        v = (double)(mmg_sim_rng_u64(g) >> 11) * 0x1p-53;
        y = mmg_sim_zig_f[i] + v * (mmg_sim_zig_f[i + 1] - mmg_sim_zig_f[i]);
        if (y < mmg_sim_exp_neg(-0.5 * x * x))
            return neg ? -x : x;
        u = mmg_sim_rng_u64(g); /* rejected: start over with a new word */
    }
}
