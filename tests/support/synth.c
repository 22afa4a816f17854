#include "synth.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define EARTH 7.2921150e-5
#define SUBSTEPS_MAX 256
#define IU ((double complex)I) /* I is float complex: avoid promotion warnings */

void synth_default(synth_params *p)
{
    memset(p, 0, sizeof(*p));
    mmg_config_init(&p->dev);
    p->rate_override = (double)NAN;
    p->seed = 1;
}

double synth_earth_rate_y(double psi, double beta, double lat, double roll, double pitch)
{
    double y = psi + beta, wn = EARTH * cos(lat), wd = -EARTH * sin(lat);
    return wn * (cos(y) * sin(pitch) * sin(roll) - sin(y) * cos(roll)) + wd * cos(pitch) * sin(roll);
}

/* Dense complex Gaussian elimination with partial pivoting. */
int synth_hill(double w0, double a, double m, double phi_p, double wd, double wm, double complex *ak)
{
    enum { N = 2 * SYNTH_K + 1 };
    double complex M[N][N + 1];
    int i, j, k;
    memset(M, 0, sizeof(M));
    for (i = 0; i < N; i++) {
        int kk = i - SYNTH_K;
        double w = wd + kk * wm;
        M[i][i] = w0 * w0 - w * w + 2.0 * IU * a * w;
        /* ω0² m sin(ω_m t − φp)·α: sin = (e^{i·} − e^{−i·})/(2i) */
        if (i > 0)
            M[i][i - 1] = w0 * w0 * m / (2.0 * IU) * cexp(-IU * phi_p);
        if (i < N - 1)
            M[i][i + 1] = -w0 * w0 * m / (2.0 * IU) * cexp(IU * phi_p);
        M[i][N] = (kk == 0) ? 1.0 : 0.0;
    }
    for (k = 0; k < N; k++) {
        int piv = k;
        for (i = k + 1; i < N; i++)
            if (cabs(M[i][k]) > cabs(M[piv][k]))
                piv = i;
        if (cabs(M[piv][k]) == 0.0)
            return -1;
        if (piv != k)
            for (j = 0; j <= N; j++) {
                double complex t = M[k][j];
                M[k][j] = M[piv][j];
                M[piv][j] = t;
            }
        for (i = k + 1; i < N; i++) {
            double complex f = M[i][k] / M[k][k];
            for (j = k; j <= N; j++)
                M[i][j] -= f * M[k][j];
        }
    }
    for (i = N - 1; i >= 0; i--) {
        double complex v = M[i][N];
        for (j = i + 1; j < N; j++)
            v -= M[i][j] * ak[j];
        ak[i] = v / M[i][i];
    }
    return 0;
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

static uint64_t next64(synth *s)
{
    /* xoroshiro128+ */
    uint64_t s0 = s->rng[0], s1 = s->rng[1], r = s0 + s1;
    s1 ^= s0;
    s->rng[0] = rotl(s0, 24) ^ s1 ^ (s1 << 16);
    s->rng[1] = rotl(s1, 37);
    return r;
}

static double uniform(synth *s) { return ((double)(next64(s) >> 11) + 0.5) * 0x1p-53; }

static double gauss(synth *s)
{
    double u, v;
    if (s->have_spare) {
        s->have_spare = 0;
        return s->spare;
    }
    u = uniform(s);
    v = uniform(s);
    s->spare = sqrt(-2.0 * log(u)) * sin(2.0 * PI * v);
    s->have_spare = 1;
    return sqrt(-2.0 * log(u)) * cos(2.0 * PI * v);
}

double synth_rate(const synth *s)
{
    if (isfinite(s->p.rate_override)) /* a rate table: its rate, and the device's bias */
        return s->p.rate_override + s->p.bias;
    return synth_earth_rate_y(s->p.heading, s->beta, s->p.dev.latitude_rad, s->p.roll, s->p.pitch) +
           s->p.bias;
}

static void update_forcing(synth *s)
{
    double Fr = s->forcing_per_rate * synth_rate(s), Fq = s->forcing_per_rate * s->p.quad;
    s->Fhat = (Fq - IU * Fr) * cexp(IU * s->p.dev.drive_phase_rad);
}

/* exp(i·2π·frac(n·f/fs)) with the fraction taken in long double */
static double complex phasor(uint64_t n, double f, double fs)
{
    long double c = fmodl((long double)n * ((long double)f / (long double)fs), 1.0L);
    double cd = (double)c;
    return cexp(2.0 * PI * IU * cd);
}

/* Drive and pump phasors at sample n: exact (long double phase) every
 * REANCHOR samples, complex recurrence in between (error < 1e-13). */
#define REANCHOR 512
static void phasors(synth *s, uint64_t n, double complex *E, double complex *P)
{
    if (n != s->ph_n || !s->ph_valid) {
        if (n == s->ph_n + 1 && s->ph_valid && n % REANCHOR != 0) {
            s->ph_E *= s->ph_dE;
            s->ph_P *= s->ph_dP;
        } else {
            s->ph_E = phasor(n, s->p.dev.drive_freq_hz, s->p.dev.sample_rate_hz);
            s->ph_P = phasor(n, s->p.dev.pump_freq_hz, s->p.dev.sample_rate_hz);
            s->ph_dE = phasor(1, s->p.dev.drive_freq_hz, s->p.dev.sample_rate_hz);
            s->ph_dP = phasor(1, s->p.dev.pump_freq_hz, s->p.dev.sample_rate_hz);
            s->ph_valid = 1;
        }
        s->ph_n = n;
    }
    *E = s->ph_E;
    *P = s->ph_P;
}

/* steady state α and α' at sample n */
static void steady(synth *s, uint64_t n, double *x, double *v)
{
    double complex E, P, Pk = 1.0, Pinv, sum = 0.0, dsum = 0.0;
    int k;
    phasors(s, n, &E, &P);
    Pinv = conj(P);
    /* k = 0 .. K, then negative */
    for (k = 0; k <= SYNTH_K; k++) {
        double complex A = s->Fhat * s->a_k[k + SYNTH_K];
        sum += A * Pk;
        dsum += IU * (s->wd + k * s->wm) * A * Pk;
        Pk *= P;
    }
    Pk = Pinv;
    for (k = -1; k >= -SYNTH_K; k--) {
        double complex A = s->Fhat * s->a_k[k + SYNTH_K];
        sum += A * Pk;
        dsum += IU * (s->wd + k * s->wm) * A * Pk;
        Pk *= Pinv;
    }
    *x = creal(E * sum);
    *v = creal(E * dsum);
}

static void set_plant(synth *s)
{
    int i;
    s->w0 = 2.0 * PI * s->p.dev.sense_freq_hz;
    s->a = s->w0 / (2.0 * s->p.dev.sense_q);
    s->wd = 2.0 * PI * s->p.dev.drive_freq_hz;
    s->wm = 2.0 * PI * s->p.dev.pump_freq_hz;
    synth_hill(s->w0, s->a, s->p.dev.pump_depth, s->p.dev.pump_phase_rad, s->wd, s->wm, s->a_k);
    s->forcing_per_rate =
        s->p.dev.scale_factor * cabs(s->w0 * s->w0 - s->wd * s->wd + 2.0 * IU * s->a * s->wd);
    /* RK4 sub-steps with ω0·h <= 0.005: relative phase error of the
     * transient ~(ω0 h)^4/120 per radian, 5e-12 */
    s->substeps = (int)ceil(s->w0 / (s->p.dev.sample_rate_hz * 0.005));
    if (s->substeps < 8)
        s->substeps = 8;
    if (s->substeps > SUBSTEPS_MAX)
        s->substeps = SUBSTEPS_MAX;
    for (i = 0; i <= 2 * s->substeps; i++)
        s->rot[i] = cexp(IU * s->wm * (0.5 * i) / (s->p.dev.sample_rate_hz * s->substeps));
}

int synth_init(synth *s, const synth_params *p)
{
    memset(s, 0, sizeof(*s));
    s->p = *p;
    set_plant(s);
    s->rng[0] = 0x9e3779b97f4a7c15ull ^ p->seed;
    s->rng[1] = 0xbf58476d1ce4e5b9ull + 0x94d049bb133111ebull * p->seed;
    next64(s);
    next64(s);
    s->fb_rot = cexp(IU * p->dev.drive_phase_rad);
    update_forcing(s);
    /* amplitude scale for deciding when the transient is negligible */
    s->scale_amp = s->forcing_per_rate * cabs(s->a_k[SYNTH_K]) * (EARTH + fabs(p->quad) + fabs(p->bias));
    if (p->from_rest) {
        double x, v;
        steady(s, 0, &x, &v);
        s->xh = -x;
        s->vh = -v;
        s->h_active = 1;
    }
    return 0;
}

/* keep α continuous across a change of the steady state */
static void switch_steady(synth *s, void (*change)(synth *, double, double), double a1, double a2)
{
    double x0, v0, x1, v1;
    steady(s, s->n, &x0, &v0);
    change(s, a1, a2);
    steady(s, s->n, &x1, &v1);
    s->xh += x0 - x1;
    s->vh += v0 - v1;
    s->h_active = 1;
}

static void ch_beta(synth *s, double b, double unused)
{
    (void)unused;
    s->beta = b;
    update_forcing(s);
}
static void ch_att(synth *s, double r, double p)
{
    s->p.roll = r;
    s->p.pitch = p;
    update_forcing(s);
}
static void ch_sense(synth *s, double f0, double q)
{
    s->p.dev.sense_freq_hz = f0;
    s->p.dev.sense_q = q;
    set_plant(s);
    update_forcing(s);
}

static void ch_rate(synth *s, double r, double unused)
{
    (void)unused;
    s->p.rate_override = r;
    update_forcing(s);
}
static void ch_pump(synth *s, double m, double unused)
{
    (void)unused;
    s->p.dev.pump_depth = m;
    set_plant(s);
    update_forcing(s);
}

void synth_set_rate(synth *s, double rate) { switch_steady(s, ch_rate, rate, 0.0); }
void synth_set_pump(synth *s, double depth) { switch_steady(s, ch_pump, depth, 0.0); }
void synth_set_beta(synth *s, double beta) { switch_steady(s, ch_beta, beta, 0.0); }
void synth_set_attitude(synth *s, double roll, double pitch) { switch_steady(s, ch_att, roll, pitch); }
void synth_set_sense(synth *s, double f0, double q)
{
    /* α and α' stay continuous: the small step of the steady state becomes
     * a transient of the new plant */
    switch_steady(s, ch_sense, f0, q);
}

static void hom_rhs(const synth *s, double sn, double x, double v, double *dx, double *dv)
{
    double k = s->w0 * s->w0 * (1.0 + s->p.dev.pump_depth * sn);
    *dx = v;
    *dv = -2.0 * s->a * v - k * x;
}

static void hom_advance(synth *s)
{
    int ns = s->substeps;
    double h = 1.0 / (s->p.dev.sample_rate_hz * ns);
    double complex E, P, base;
    double sn[2 * SUBSTEPS_MAX + 1];
    int i;
    /* sin(ω_m t − φp) at the 2·ns+1 half-step times of this sample */
    phasors(s, s->n, &E, &P);
    base = P * cexp(-IU * s->p.dev.pump_phase_rad);
    for (i = 0; i <= 2 * ns; i++)
        sn[i] = cimag(base * s->rot[i]);
    for (i = 0; i < ns; i++) {
        double x = s->xh, v = s->vh;
        double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
        hom_rhs(s, sn[2 * i], x, v, &k1x, &k1v);
        hom_rhs(s, sn[2 * i + 1], x + 0.5 * h * k1x, v + 0.5 * h * k1v, &k2x, &k2v);
        hom_rhs(s, sn[2 * i + 1], x + 0.5 * h * k2x, v + 0.5 * h * k2v, &k3x, &k3v);
        hom_rhs(s, sn[2 * i + 2], x + h * k3x, v + h * k3v, &k4x, &k4v);
        s->xh = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        s->vh = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    if (fabs(s->xh) + fabs(s->vh) / s->w0 < 1e-17 * s->scale_amp)
        s->h_active = 0;
}

static double one(synth *s)
{
    double x, v, th, y;
    steady(s, s->n, &x, &v);
    y = x;
    if (s->h_active)
        y += s->xh;
    {
        double complex E, P;
        phasors(s, s->n, &E, &P);
        y += creal((s->p.fb_re + IU * s->p.fb_im) * s->fb_rot * E);
    }
    y += s->p.dc;
    if (s->p.sigma > 0.0)
        y += s->p.sigma * gauss(s);
    (void)th;
    if (s->h_active)
        hom_advance(s);
    s->n++;
    return y;
}

void synth_generate(synth *s, double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        out[i] = one(s);
}

void synth_generate_f32(synth *s, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        out[i] = (float)one(s);
}

double synth_crlb_heading(const synth_params *p, uint64_t n, int nfree)
{
    synth s;
    double J[4][4] = {{0}}, dpsi, inv[4][4];
    uint64_t i;
    int r, c, k;
    synth_params q = *p;
    q.from_rest = 0;
    q.sigma = 0;
    synth_init(&s, &q);
    /* dΦ̇y/dψ by central difference of the geometry (smooth, exact to 1e-10) */
    dpsi = (synth_earth_rate_y(p->heading + 1e-6, 0, p->dev.latitude_rad, p->roll, p->pitch) -
            synth_earth_rate_y(p->heading - 1e-6, 0, p->dev.latitude_rad, p->roll, p->pitch)) /
           2e-6;
    for (i = 0; i < n; i++) {
        double complex E0, P, E, Pk = 1.0, Pinv, sum = 0.0;
        double g[4];
        phasors(&s, i, &E0, &P);
        E = E0 * cexp(IU * p->dev.drive_phase_rad);
        Pinv = conj(P);
        for (k = 0; k <= SYNTH_K; k++) {
            sum += s.a_k[k + SYNTH_K] * Pk;
            Pk *= P;
        }
        Pk = Pinv;
        for (k = -1; k >= -SYNTH_K; k--) {
            sum += s.a_k[k + SYNTH_K] * Pk;
            Pk *= Pinv;
        }
        /* α per unit F̂·e^{−iφd}... : F̂_rate = −i·fpr·e^{iφd}, F̂_q = fpr·e^{iφd} */
        {
            double complex base = E0 * sum * s.forcing_per_rate * cexp(IU * p->dev.drive_phase_rad);
            g[0] = creal(-IU * base) * dpsi;
            g[1] = creal(base);
        }
        g[2] = creal(E);
        g[3] = creal(IU * E);
        for (r = 0; r < nfree; r++)
            for (c = 0; c < nfree; c++)
                J[r][c] += g[r] * g[c];
    }
    for (r = 0; r < nfree; r++)
        for (c = 0; c < nfree; c++)
            J[r][c] /= p->sigma * p->sigma;
    /* invert by Gauss-Jordan */
    for (r = 0; r < nfree; r++)
        for (c = 0; c < nfree; c++)
            inv[r][c] = r == c;
    for (c = 0; c < nfree; c++) {
        int piv = c;
        for (r = c + 1; r < nfree; r++)
            if (fabs(J[r][c]) > fabs(J[piv][c]))
                piv = r;
        for (k = 0; k < nfree; k++) {
            double t = J[c][k];
            J[c][k] = J[piv][k];
            J[piv][k] = t;
            t = inv[c][k];
            inv[c][k] = inv[piv][k];
            inv[piv][k] = t;
        }
        for (r = 0; r < nfree; r++) {
            double f;
            if (r == c)
                continue;
            f = J[r][c] / J[c][c];
            for (k = 0; k < nfree; k++) {
                J[r][k] -= f * J[c][k];
                inv[r][k] -= f * inv[c][k];
            }
        }
    }
    return sqrt(inv[0][0] / J[0][0]);
}
