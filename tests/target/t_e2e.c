/* End-to-end azimuth on a synthetic stream generated on the target:
 * the default profile, true heading 30°, quadrature 5·ω_E, drive
 * feedthrough and DC offset (which MODEL must reject), white noise.
 * A noise-free run checks the exactness of the model chain; a noisy run
 * checks the estimate against its reported σ and is timed for t_bench. */
#include <math.h>
#include <string.h>

#include "gen.h"
#include "mmg/mmg.h"
#include "tp.h"
#include "tp_stats.h"

#ifndef TP_E2E_SECONDS
#define TP_E2E_SECONDS 4.0
#endif
#define BLOCK 1000
#define DEG (3.14159265358979323846 / 180.0)

tp_stats tp_e2e_stats;

static _Alignas(MMG_ALIGNMENT) unsigned char mem[24576];
static double buf[BLOCK];

static int near(double x, double want, double tol) { return fabs(x - want) <= tol; }

/* Run one stream through a caller-memory handle; returns 0 on success. */
static int run(const tg_params *gp, uint64_t nsamp, mmg_azimuth *a, tg_gen *g, tp_stats *st)
{
    mmg *h = NULL;
    uint64_t done = 0;
    uint32_t t0, t1, t2, tg = 0, tf = 0, ta;
    if (mmg_create_in(mem, sizeof(mem), &gp->dev, &h) != MMG_OK)
        return -1;
    if (tg_init(g, gp) != 0)
        return -1;
    ta = tp_ticks();
    while (done < nsamp) {
        size_t k = nsamp - done < BLOCK ? (size_t)(nsamp - done) : BLOCK;
        t0 = tp_ticks();
        tg_generate(g, buf, k);
        t1 = tp_ticks();
        mmg_feed_samples_f64(h, buf, k);
        t2 = tp_ticks();
        tg += t1 - t0;
        tf += t2 - t1;
        done += k;
    }
    if (st) {
        st->total_ticks = tp_ticks() - ta;
        st->gen_ticks = tg;
        st->feed_ticks = tf;
        st->samples = nsamp;
    }
    a->struct_size = sizeof(*a);
    return mmg_get_azimuth(h, a);
}

static void report(const char *tag, const mmg_azimuth *a, const tg_gen *g)
{
    char name[64];
    size_t n = strlen(tag);
    memcpy(name, tag, n);
#define VAL(field, tol)                                                                 \
    do {                                                                                \
        memcpy(name + n, "." #field, sizeof("." #field));                               \
        tp_value(name, a->field, tol);                                                  \
    } while (0)
    VAL(azimuth_rad, "1e-12");
    VAL(sigma_rad, "1e-12");
    VAL(rate_rad_s, "1e-12");
    VAL(quadrature_rad_s, "1e-12");
    VAL(feedthrough_re, "1e-12");
    VAL(feedthrough_im, "1e-12");
    VAL(center, "1e-12");
    VAL(swing, "1e-12");
#undef VAL
    memcpy(name + n, ".stream_hash", sizeof(".stream_hash"));
    tp_value_hash(name, g->hash);
    memcpy(name + n, ".state_flags", sizeof(".state_flags"));
    tp_value_u64(name, (uint64_t)a->state << 32 | a->flags);
    tp_puts("I ");
    tp_puts(tag);
    tp_puts(": azimuth ");
    tp_put_fix(a->azimuth_rad / DEG, 6);
    tp_puts(" deg, sigma ");
    tp_put_fix(a->sigma_rad / DEG, 6);
    tp_puts(" deg, rate ");
    tp_put_dbl(a->rate_rad_s);
    tp_puts(" rad/s, quadrature ");
    tp_put_dbl(a->quadrature_rad_s);
    tp_puts(" rad/s, state ");
    tp_put_int(a->state);
    tp_puts(", flags 0x");
    {
        char hx[4];
        int i;
        for (i = 0; i < 4; i++)
            hx[i] = "0123456789abcdef"[(a->flags >> (12 - 4 * i)) & 0xfu];
        tp_write(hx, 4);
    }
    tp_nl();
}

void tp_profile_b(mmg_config *c)
{
    mmg_config_init(c);
    c->sample_rate_hz = 96000.0;
    c->drive_freq_hz = 2345.75;
    c->drive_phase_rad = 0.3;
    c->sense_freq_hz = 2345.0;
    c->sense_q = 800.0;
    c->pump_freq_hz = 4691.75;
    c->pump_depth = 0.0015;
    c->pump_phase_rad = -0.2;
    c->latitude_rad = 40.0 * DEG;
}

/* The generator's own kernels against libm: they must be accurate (the
 * stream is the steady state of eq. 7), not just deterministic. */
static void kernels(void)
{
    double es = 0.0, ec = 0.0, el = 0.0, x, s, c;
    uint32_t k;
    int i;
    for (i = -4000; i <= 4000; i++) {
        x = (double)i * 1e-3 + 0.5e-4;
        tg_sincos(x, &s, &c);
        es = fmax(es, fabs(s - sin(x)));
        ec = fmax(ec, fabs(c - cos(x)));
        x = 1e-3 + (double)(i + 4000) * 0.37;
        el = fmax(el, fabs(tg_log(x) - log(x)) / fabs(log(x)));
    }
    for (k = 0; k < 200000u; k += 997u) {
        tg_sincos_frac(k, 200000u, &s, &c);
        x = 6.283185307179586476925286766559 * (double)k / 200000.0;
        es = fmax(es, fabs(s - sin(x)));
        ec = fmax(ec, fabs(c - cos(x)));
    }
    tp_check(es < 1e-15 && ec < 1e-15 && el < 1e-15,
             "gen: sin/cos/log kernels agree with libm to 1e-15");
}

void t_e2e(void)
{
    tg_params gp;
    tg_gen g;
    mmg_azimuth a;
    uint64_t n = (uint64_t)(TP_E2E_SECONDS * 100000.0);
    double psi = 30.0 * DEG, err;
    int ok;

    kernels();
    memset(&gp, 0, sizeof(gp));
    mmg_config_init(&gp.dev);
    gp.phase_den = 200000; /* drive 2000 Hz = 4000/Q·f_s, pump 4000.5 Hz = 8001/Q·f_s */
    gp.heading_rad = psi;
    gp.quad_rad_s = 5.0 * TG_EARTH_RATE;
    gp.fb_re = 0.02;
    gp.fb_im = -0.01;
    gp.dc = 0.05;

    /* noise-free: only the chain's approximations are left */
    gp.sigma = 0.0;
    gp.seed = 1;
    ok = run(&gp, n / 2, &a, &g, NULL) == MMG_OK;
    err = fabs(a.azimuth_rad - psi);
    tp_check(ok && a.state != MMG_STATE_SETTLING && (a.flags & MMG_FLAG_AMBIGUOUS) &&
                 a.samples == n / 2 && a.rejected == 0,
             "e2e clean: estimate available, single position flagged ambiguous");
    tp_check(ok && err < 1e-3 * DEG, "e2e clean: azimuth within 0.001 deg of 30 deg");
    tp_check(ok && near(a.rate_rad_s, g.rate, 1e-6 * TG_EARTH_RATE) &&
                 near(a.quadrature_rad_s, gp.quad_rad_s, 1e-6 * TG_EARTH_RATE),
             "e2e clean: rate and quadrature within 1e-6 earth rate");
    tp_check(ok && near(a.feedthrough_re, gp.fb_re, 1e-6) && near(a.feedthrough_im, gp.fb_im, 1e-6),
             "e2e clean: feedthrough identified");
    report("e2e.clean", &a, &g);
    tp_puts("I e2e.clean: |azimuth error| = ");
    tp_put_dbl(err / DEG);
    tp_puts(" deg\n");

    /* noisy: σ = 0.002 per sample */
    gp.sigma = 0.002;
    gp.seed = 20240611u;
    ok = run(&gp, n, &a, &g, &tp_e2e_stats) == MMG_OK;
    err = fabs(a.azimuth_rad - psi);
    tp_check(ok && a.state != MMG_STATE_SETTLING && a.samples == n, "e2e noisy: estimate available");
    tp_check(ok && a.sigma_rad > 0.0 && a.sigma_rad < 0.5 * DEG && err <= 5.0 * a.sigma_rad,
             "e2e noisy: |azimuth - 30 deg| <= 5 sigma, sigma < 0.5 deg");
    tp_check(ok && near(a.quadrature_rad_s, gp.quad_rad_s, 5.0 * a.rate_sigma_rad_s + 1e-9),
             "e2e noisy: quadrature within 5 sigma");
    report("e2e.noisy", &a, &g);

    /* a second profile, away from the default's round numbers: f_s 96 kHz,
     * drive 2345.75 Hz, sense detuned to 2345 Hz with Q 800, pump
     * 4691.75 Hz (Δ = 0.25 Hz) at depth 0.0015 (~half its threshold),
     * non-zero drive and pump phases, latitude 40°, heading 310°. Here the
     * host's and the target's libm differ in the last bit for some mixer
     * phasors, so this run is the real test of the 1e-12 agreement. */
    memset(&gp, 0, sizeof(gp));
    tp_profile_b(&gp.dev);
    gp.phase_den = 384000; /* drive 9383/Q·f_s, pump 18767/Q·f_s */
    psi = 310.0 * DEG;
    gp.heading_rad = psi;
    gp.quad_rad_s = -3.0 * TG_EARTH_RATE;
    gp.fb_re = -0.01;
    gp.fb_im = 0.03;
    gp.dc = -0.02;
    gp.seed = 2;
    n = (uint64_t)(0.75 * TP_E2E_SECONDS * 96000.0);
    ok = mmg_config_check(&gp.dev, NULL, 0) == MMG_OK && run(&gp, n, &a, &g, NULL) == MMG_OK;
    err = fabs(a.azimuth_rad - psi);
    tp_check(ok && a.state != MMG_STATE_SETTLING && a.samples == n,
             "e2e profile B (detuned, phases, 96 kHz): estimate available");
    tp_check(ok && err < 1e-3 * DEG && near(a.quadrature_rad_s, gp.quad_rad_s, 1e-6 * TG_EARTH_RATE),
             "e2e profile B: azimuth within 0.001 deg of 310 deg, quadrature exact");
    report("e2e.profileB", &a, &g);
    tp_puts("I e2e.profileB: |azimuth error| = ");
    tp_put_dbl(err / DEG);
    tp_puts(" deg\n");
}
