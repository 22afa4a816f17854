/* The simulator: mmg_sim_params_init, mmg_sim_create, mmg_sim_generate,
 * mmg_sim_set_orientation, mmg_sim_update and mmg_sim_get_truth. */
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>

#define DEG (3.14159265358979 / 180.0)

int main(void)
{
    mmg_sim_params p;
    mmg_sim *sim;
    mmg_sim_truth tr;
    static double x[100000];            /* 1 s at 100 kHz */
    int rc;

    mmg_sim_params_init(&p);            /* default profile, eq. (7), from rest, seed 1 */
    p.heading_rad = 30.0 * DEG;
    p.noise_sigma = 0.005;              /* white pickoff noise, output units per sample */
    p.quadrature_rad_s = 10.0 * 7.2921150e-5;
    p.feedthrough_re = 0.02;            /* drive feedthrough b_f, output units */
    p.feedthrough_im = 0.01;
    p.seed = 42;                        /* same seed, same stream, on every platform */
    rc = mmg_sim_create(&p, &sim);
    if (rc != MMG_OK) {
        printf("mmg_sim_create: %s\n", mmg_strerror(rc));
        return 1;
    }
    if (mmg_sim_generate(sim, x, 100000) != MMG_OK)
        return 1;

    tr.struct_size = sizeof tr;
    mmg_sim_get_truth(sim, &tr);
    printf("t %.3f s, %llu samples, rate %.4e rad/s, alpha %.4e, last sample %.4e\n", tr.t_s,
           tr.samples, tr.rate_rad_s, tr.alpha, x[99999]);

    /* turn the table by 90°: a transient follows, the clock goes on */
    if (mmg_sim_set_orientation(sim, 30.0 * DEG, 90.0 * DEG, 0.0, 0.0) != MMG_OK)
        return 1;
    /* a drift: the sense frequency 0.1 Hz up from the next sample on. The
     * parameters replace all of the old ones, orientation included. */
    p.beta_rad = 90.0 * DEG;
    p.device.sense_freq_hz += 0.1;
    if (mmg_sim_update(sim, &p) != MMG_OK || mmg_sim_generate(sim, x, 100000) != MMG_OK)
        return 1;
    mmg_sim_get_truth(sim, &tr);
    printf("t %.3f s, beta %.1f deg, rate %.4e rad/s\n", tr.t_s, tr.beta_rad / DEG, tr.rate_rad_s);

    /* invalid input: a roll beyond ±90° */
    rc = mmg_sim_set_orientation(sim, 0.0, 0.0, 100.0 * DEG, 0.0);
    printf("roll 100 deg: %s\n", mmg_strerror(rc));
    mmg_sim_destroy(sim);
    return rc == MMG_E_RANGE && tr.samples == 200000 ? 0 : 1;
}
