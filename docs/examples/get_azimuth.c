/* mmg_get_azimuth: poll the estimate at the reporting rate; follow the
 * state (SETTLING -> ESTIMATING -> CONVERGED) and the flags. */
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>

int main(void)
{
    mmg_sim_params p;
    mmg_sim *sim;
    mmg *h;
    mmg_azimuth az;
    float block[10000];                 /* 0.1 s at 100 kHz */
    int tick, last_state = -1;
    static const char *state[] = {"SETTLING", "ESTIMATING", "CONVERGED"};

    mmg_sim_params_init(&p);
    p.heading_rad = 0.3;                /* rad; true north is 0 */
    p.noise_sigma = 0.002;
    if (mmg_sim_create(&p, &sim) != MMG_OK)
        return 1;
    p.device.target_sigma_rad = 0.2 * 3.14159265358979 / 180.0;  /* CONVERGED at 0.2° */
    if (mmg_create(&p.device, &h) != MMG_OK)
        return 1;

    az.struct_size = sizeof az;         /* always, before the call */
    for (tick = 0; tick < 300; tick++) {        /* up to 30 s */
        if (mmg_sim_generate_f32(sim, block, 10000) != MMG_OK ||
            mmg_feed_samples(h, block, 10000) != MMG_OK)
            return 1;
        if (mmg_get_azimuth(h, &az) != MMG_OK)
            return 1;
        if (az.state != last_state) {
            if (az.state == MMG_STATE_SETTLING)
                printf("t %5.1f s  %-10s  %.2f s to settle\n", az.elapsed_s, state[az.state],
                       az.settle_remaining_s);
            else
                printf("t %5.1f s  %-10s  heading %.3f deg +- %.3f (or %.3f)%s\n", az.elapsed_s,
                       state[az.state], az.azimuth_rad * 57.2957795, az.sigma_rad * 57.2957795,
                       az.azimuth_alt_rad * 57.2957795,
                       (az.flags & MMG_FLAG_AMBIGUOUS) ? ", ambiguous: one position" : "");
            last_state = az.state;
        }
        if (az.state == MMG_STATE_CONVERGED)
            break;
    }
    printf("rate %.4g +- %.2g rad/s, quadrature %.3g rad/s, feedthrough %.3g%+.3gi, chi2 %.2f\n",
           az.rate_rad_s, az.rate_sigma_rad_s, az.quadrature_rad_s, az.feedthrough_re,
           az.feedthrough_im, az.mismatch_chi2);
    mmg_destroy(h);
    mmg_sim_destroy(sim);
    return az.state == MMG_STATE_CONVERGED ? 0 : 1;
}
