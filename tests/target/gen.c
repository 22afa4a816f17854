#include "gen.h"

#include <math.h> /* sqrt only: correctly rounded on every IEEE target */
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559
#define PIO2 1.5707963267948966192313216916398
/* Cody–Waite split of π/2 (fdlibm's pio2_1, pio2_1t): k·PIO2_HI is exact
 * for |k| < 2^20, so the reduction loses nothing for our arguments. */
#define PIO2_HI 1.57079632673412561417e+00
#define PIO2_LO 6.07710050650619224932e-11
#define LN2 0.69314718055994530942
#define SQRT_HALF 0.70710678118654752440

/* Taylor kernels on |x| <= π/4 (+ a hair). The first omitted terms are
 * x^19/19! < 1e-19 and x^20/20! < 3e-21: below half an ulp. The 1/n! are
 * constant expressions, folded with correct rounding by the compiler, so
 * they are the same doubles on every target. */
static double sin_kernel(double x)
{
    double z = x * x;
    double p = 1.0 / 355687428096000.0;      /* 1/17! */
    p = -1.0 / 1307674368000.0 + z * p;      /* 1/15! */
    p = 1.0 / 6227020800.0 + z * p;          /* 1/13! */
    p = -1.0 / 39916800.0 + z * p;           /* 1/11! */
    p = 1.0 / 362880.0 + z * p;              /* 1/9!  */
    p = -1.0 / 5040.0 + z * p;               /* 1/7!  */
    p = 1.0 / 120.0 + z * p;                 /* 1/5!  */
    p = -1.0 / 6.0 + z * p;                  /* 1/3!  */
    return x + x * (z * p);
}

static double cos_kernel(double x)
{
    double z = x * x;
    double p = 1.0 / 6402373705728000.0;     /* 1/18! */
    p = -1.0 / 20922789888000.0 + z * p;     /* 1/16! */
    p = 1.0 / 87178291200.0 + z * p;         /* 1/14! */
    p = -1.0 / 479001600.0 + z * p;          /* 1/12! */
    p = 1.0 / 3628800.0 + z * p;             /* 1/10! */
    p = -1.0 / 40320.0 + z * p;              /* 1/8!  */
    p = 1.0 / 720.0 + z * p;                 /* 1/6!  */
    p = -1.0 / 24.0 + z * p;                 /* 1/4!  */
    p = 0.5 + z * p;
    return 1.0 - z * p;
}

/* Rotate (sin r, cos r) by quadrant k: angle r + k·π/2. */
static void quadrant(unsigned k, double sr, double cr, double *s, double *c)
{
    switch (k & 3u) {
    case 0: *s = sr;  *c = cr;  break;
    case 1: *s = cr;  *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
    }
}

void tg_sincos(double x, double *s, double *c)
{
    double y = x * (1.0 / PIO2);
    long k = (long)(y >= 0.0 ? y + 0.5 : y - 0.5); /* nearest quadrant */
    double dk = (double)k;
    double r = (x - dk * PIO2_HI) - dk * PIO2_LO;
    quadrant((unsigned)k, sin_kernel(r), cos_kernel(r), s, c);
}

void tg_sincos_frac(uint32_t num, uint32_t den, double *s, double *c)
{
    /* Reduce in integers: 4·num = k·den + rem with |rem| <= den/2, so the
     * angle is k·π/2 + (π/2)·rem/den exactly, and only the small remainder
     * goes to floating point. */
    uint64_t four = 4u * (uint64_t)num;
    uint64_t k = (four + den / 2u) / den;
    int64_t rem = (int64_t)four - (int64_t)(k * den);
    double r = ((double)rem / (double)den) * PIO2;
    quadrant((unsigned)(k & 3u), sin_kernel(r), cos_kernel(r), s, c);
}

double tg_log(double x)
{
    /* x = m·2^e with m in [√½, √2) by exact halvings/doublings, then
     * ln m = 2 atanh(t), t = (m−1)/(m+1), |t| <= 0.172: the series to t^25
     * leaves < 1e-21. */
    int e = 0;
    double t, t2, p;
    while (x >= 2.0 * SQRT_HALF * 2.0) {
        x *= 0.5;
        e++;
    }
    while (x < SQRT_HALF) {
        x *= 2.0;
        e--;
    }
    if (x >= 2.0 * SQRT_HALF) {
        x *= 0.5;
        e++;
    }
    t = (x - 1.0) / (x + 1.0);
    t2 = t * t;
    p = 1.0 / 25.0;
    p = 1.0 / 23.0 + t2 * p;
    p = 1.0 / 21.0 + t2 * p;
    p = 1.0 / 19.0 + t2 * p;
    p = 1.0 / 17.0 + t2 * p;
    p = 1.0 / 15.0 + t2 * p;
    p = 1.0 / 13.0 + t2 * p;
    p = 1.0 / 11.0 + t2 * p;
    p = 1.0 / 9.0 + t2 * p;
    p = 1.0 / 7.0 + t2 * p;
    p = 1.0 / 5.0 + t2 * p;
    p = 1.0 / 3.0 + t2 * p;
    return (double)e * LN2 + (2.0 * t + 2.0 * t * (t2 * p));
}

/* ---- small complex helpers (no C99 _Complex: no __muldc3 on target) ---- */
static tg_cplx cx(double re, double im)
{
    tg_cplx z;
    z.re = re;
    z.im = im;
    return z;
}
static tg_cplx cmul(tg_cplx a, tg_cplx b)
{
    return cx(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}
static tg_cplx csub(tg_cplx a, tg_cplx b) { return cx(a.re - b.re, a.im - b.im); }
static tg_cplx cdiv(tg_cplx a, tg_cplx b)
{
    double d = b.re * b.re + b.im * b.im;
    return cx((a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d);
}
static double cnorm1(tg_cplx a) { return fabs(a.re) + fabs(a.im); }

int tg_harmonic_balance(double w0, double a, double m, double phi_p, double wd, double wm,
                        tg_cplx *A)
{
    enum { N = 2 * TG_K + 1 };
    tg_cplx M[N][N + 1];
    tg_cplx lo, up;
    double g = 0.5 * w0 * w0 * m, sp, cp;
    int i, j, k;

    /* ω0² m sin(ω_m t − φ_p)·α couples k to k∓1 with ω0² m/(2i)·e^{∓iφ_p}
     * (and the opposite sign for k+1): (1/2i)(e^{−iφ} A_{k−1} − e^{iφ} A_{k+1}) */
    tg_sincos(phi_p, &sp, &cp);
    lo = cmul(cx(0.0, -g), cx(cp, -sp));
    up = cmul(cx(0.0, g), cx(cp, sp));
    memset(M, 0, sizeof(M));
    for (i = 0; i < N; i++) {
        double w = wd + (double)(i - TG_K) * wm;
        M[i][i] = cx(w0 * w0 - w * w, 2.0 * a * w);
        if (i > 0)
            M[i][i - 1] = lo;
        if (i < N - 1)
            M[i][i + 1] = up;
        M[i][N] = cx(i == TG_K ? 1.0 : 0.0, 0.0);
    }
    for (k = 0; k < N; k++) {
        int piv = k;
        for (i = k + 1; i < N; i++)
            if (cnorm1(M[i][k]) > cnorm1(M[piv][k]))
                piv = i;
        if (cnorm1(M[piv][k]) == 0.0)
            return -1;
        if (piv != k)
            for (j = 0; j <= N; j++) {
                tg_cplx t = M[k][j];
                M[k][j] = M[piv][j];
                M[piv][j] = t;
            }
        for (i = k + 1; i < N; i++) {
            tg_cplx f = cdiv(M[i][k], M[k][k]);
            for (j = k; j <= N; j++)
                M[i][j] = csub(M[i][j], cmul(f, M[k][j]));
        }
    }
    for (i = N - 1; i >= 0; i--) {
        tg_cplx v = M[i][N];
        for (j = i + 1; j < N; j++)
            v = csub(v, cmul(M[i][j], A[j]));
        A[i] = cdiv(v, M[i][i]);
    }
    return 0;
}

/* p = f·Q/f_s must be an integer in [0, Q): the phase is then exact. */
static int phase_step(double f, double fs, uint32_t q, uint32_t *p)
{
    double t = f * (double)q / fs;
    if (!(t >= 0.0 && t < (double)q))
        return -1;
    *p = (uint32_t)t;
    return (double)*p * fs == f * (double)q ? 0 : -1;
}

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/* uniform in [−1, 1), exact: a 53-bit integer times 2^-52, minus 1 */
static double uniform_pm1(tg_gen *g)
{
    return (double)(splitmix64(&g->rng) >> 11) * 0x1p-52 - 1.0;
}

static double gauss(tg_gen *g)
{
    double u, v, s, f;
    if (g->have_spare) {
        g->have_spare = 0;
        return g->spare;
    }
    do {
        u = uniform_pm1(g);
        v = uniform_pm1(g);
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    f = sqrt(-2.0 * tg_log(s) / s);
    g->spare = v * f;
    g->have_spare = 1;
    return u * f;
}

int tg_init(tg_gen *g, const tg_params *p)
{
    const mmg_config *d = &p->dev;
    double w0 = TWO_PI * d->sense_freq_hz, a = w0 / (2.0 * d->sense_q);
    double wd = TWO_PI * d->drive_freq_hz, wm = TWO_PI * d->pump_freq_hz;
    double sl, cl, sh, ch, sd, cd, re, im, Fr, Fq;
    tg_cplx A[2 * TG_K + 1], Fhat, rot;
    int k;

    memset(g, 0, sizeof(*g));
    g->p = *p;
    g->q = p->phase_den;
    if (phase_step(d->drive_freq_hz, d->sample_rate_hz, g->q, &g->pd) != 0 ||
        phase_step(d->pump_freq_hz, d->sample_rate_hz, g->q, &g->pm) != 0)
        return -1;
    if (tg_harmonic_balance(w0, a, d->pump_depth, d->pump_phase_rad, wd, wm, A) != 0)
        return -1;

    /* level base, β = 0: Φ̇y = −ω_E cos L sin ψ (DESIGN section 2) */
    tg_sincos(d->latitude_rad, &sl, &cl);
    tg_sincos(p->heading_rad, &sh, &ch);
    g->rate = -TG_EARTH_RATE * cl * sh;
    /* scale_factor is the unpumped amplitude per rad/s:
     * F_r = S·|ω0² − Ω² + 2iaΩ|·Φ̇y */
    re = w0 * w0 - wd * wd;
    im = 2.0 * a * wd;
    g->forcing_per_rate = fabs(d->scale_factor) * sqrt(re * re + im * im);
    if (d->scale_factor < 0.0)
        g->forcing_per_rate = -g->forcing_per_rate;
    Fr = g->forcing_per_rate * g->rate;
    Fq = g->forcing_per_rate * p->quad_rad_s;
    tg_sincos(d->drive_phase_rad, &sd, &cd);
    rot = cx(cd, sd);
    Fhat = cmul(cx(Fq, -Fr), rot);
    for (k = 0; k < 2 * TG_K + 1; k++)
        g->c[k] = cmul(Fhat, A[k]);
    /* the feedthrough rides on the drive phasor, like the k = 0 term */
    {
        tg_cplx fb = cmul(cx(p->fb_re, p->fb_im), rot);
        g->c[TG_K].re += fb.re;
        g->c[TG_K].im += fb.im;
    }
    g->rng = p->seed;
    g->hash = 0xcbf29ce484222325ull;
    return 0;
}

static uint64_t fnv1a_u64(uint64_t h, uint64_t v)
{
    int i;
    for (i = 0; i < 8; i++) {
        h ^= (v >> (8 * i)) & 0xffu;
        h *= 0x100000001b3ull;
    }
    return h;
}

void tg_generate(tg_gen *g, double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double es, ec, ps, pc, x;
        tg_cplx P, Pc, S, T, E;
        uint64_t bits;
        int k;
        tg_sincos_frac(g->phd, g->q, &es, &ec);
        tg_sincos_frac(g->phm, g->q, &ps, &pc);
        E = cx(ec, es);
        P = cx(pc, ps);
        Pc = cx(pc, -ps); /* e^{−iω_m t} */
        /* Horner in P for k >= 0 and in conj(P) for k < 0 */
        S = g->c[2 * TG_K];
        for (k = TG_K - 1; k >= 0; k--) {
            S = cmul(S, P);
            S.re += g->c[TG_K + k].re;
            S.im += g->c[TG_K + k].im;
        }
        T = g->c[0];
        for (k = 1; k < TG_K; k++) {
            T = cmul(T, Pc);
            T.re += g->c[k].re;
            T.im += g->c[k].im;
        }
        T = cmul(T, Pc);
        S.re += T.re;
        S.im += T.im;
        x = (E.re * S.re - E.im * S.im) + g->p.dc;
        if (g->p.sigma > 0.0)
            x += g->p.sigma * gauss(g);
        out[i] = x;
        memcpy(&bits, &x, sizeof(bits));
        g->hash = fnv1a_u64(g->hash, bits);
        g->phd += g->pd;
        if (g->phd >= g->q)
            g->phd -= g->q;
        g->phm += g->pm;
        if (g->phm >= g->q)
            g->phm -= g->q;
        g->n++;
    }
}
