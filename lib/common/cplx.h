/* Small complex arithmetic on a plain struct.
 *
 * Why not C99 _Complex: its multiplication calls __muldc3 (Annex G NaN/Inf
 * recovery) unless -fcx-limited-range is given, which is slow in the
 * per-sample path and drags a runtime helper into the embedded build. Our
 * operands are always finite, so the textbook formulas are exact enough. */
#ifndef MMG_COMMON_CPLX_H
#define MMG_COMMON_CPLX_H

#include <math.h>

typedef struct mmg_cplx {
    double re, im;
} mmg_cplx;

static inline mmg_cplx mmg_c(double re, double im)
{
    mmg_cplx z;
    z.re = re;
    z.im = im;
    return z;
}

static inline mmg_cplx mmg_cadd(mmg_cplx a, mmg_cplx b) { return mmg_c(a.re + b.re, a.im + b.im); }
static inline mmg_cplx mmg_csub(mmg_cplx a, mmg_cplx b) { return mmg_c(a.re - b.re, a.im - b.im); }
static inline mmg_cplx mmg_cscale(mmg_cplx a, double s) { return mmg_c(a.re * s, a.im * s); }
static inline mmg_cplx mmg_cconj(mmg_cplx a) { return mmg_c(a.re, -a.im); }
static inline double mmg_cabs2(mmg_cplx a) { return a.re * a.re + a.im * a.im; }
static inline double mmg_cabs(mmg_cplx a) { return hypot(a.re, a.im); }

static inline mmg_cplx mmg_cmul(mmg_cplx a, mmg_cplx b)
{
    return mmg_c(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}

/* a · conj(b) */
static inline mmg_cplx mmg_cmulc(mmg_cplx a, mmg_cplx b)
{
    return mmg_c(a.re * b.re + a.im * b.im, a.im * b.re - a.re * b.im);
}

/* Smith's algorithm: no overflow for |b| far from 1. */
static inline mmg_cplx mmg_cdiv(mmg_cplx a, mmg_cplx b)
{
    if (fabs(b.re) >= fabs(b.im)) {
        double r = b.im / b.re, d = b.re + b.im * r;
        return mmg_c((a.re + a.im * r) / d, (a.im - a.re * r) / d);
    } else {
        double r = b.re / b.im, d = b.re * r + b.im;
        return mmg_c((a.re * r + a.im) / d, (a.im * r - a.re) / d);
    }
}

static inline mmg_cplx mmg_cexpi(double theta) { return mmg_c(cos(theta), sin(theta)); }

/* e^{z} for complex z */
static inline mmg_cplx mmg_cexp(mmg_cplx z)
{
    double m = exp(z.re);
    return mmg_c(m * cos(z.im), m * sin(z.im));
}

/* principal log */
static inline mmg_cplx mmg_clog(mmg_cplx z) { return mmg_c(log(mmg_cabs(z)), atan2(z.im, z.re)); }

/* principal square root */
static inline mmg_cplx mmg_csqrt(mmg_cplx z)
{
    double r = mmg_cabs(z);
    double re, im;
    if (r == 0.0)
        return mmg_c(0.0, 0.0);
    if (z.re >= 0.0) {
        re = sqrt(0.5 * (r + z.re));
        im = z.im / (2.0 * re);
    } else {
        im = sqrt(0.5 * (r - z.re));
        if (z.im < 0.0)
            im = -im;
        re = z.im / (2.0 * im);
    }
    return mmg_c(re, im);
}

#endif
