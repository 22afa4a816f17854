/* mmg_set_position: the multi-position procedure. Four turntable angles
 * remove a mechanical rate bias and the single-position ambiguity. */
#include <math.h>
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>

#define DEG (3.14159265358979 / 180.0)
#define WE 7.2921150e-5

int main(void)
{
    static const double beta[4] = {0.0, 90.0 * DEG, 180.0 * DEG, 270.0 * DEG};
    mmg_sim_params p;
    mmg_sim *sim;
    mmg *h;
    mmg_azimuth az;
    float block[10000];
    int k, i;

    mmg_sim_params_init(&p);
    p.heading_rad = 137.0 * DEG;
    p.noise_sigma = 0.005;
    p.quadrature_rad_s = 10.0 * WE;
    p.bias_rad_s = 0.5 * WE;            /* a mechanical bias: one position cannot remove it */
    if (mmg_sim_create(&p, &sim) != MMG_OK || mmg_create(&p.device, &h) != MMG_OK)
        return 1;
    az.struct_size = sizeof az;

    for (k = 0; k < 4; k++) {
        if (k > 0) {
            /* the table starts to move: tell the library, keep feeding */
            if (mmg_set_position(h, beta[k]) != MMG_OK)
                return 1;
            mmg_sim_set_orientation(sim, p.heading_rad, beta[k], 0.0, 0.0);
        }
        for (i = 0; i < 100; i++) {     /* 10 s per position, settling included */
            mmg_sim_generate_f32(sim, block, 10000);
            mmg_feed_samples(h, block, 10000);
        }
        mmg_get_azimuth(h, &az);
        printf("beta %5.1f deg: %u position(s), heading %7.3f deg +- %.3f, flags 0x%04x\n",
               beta[k] / DEG, az.positions, az.azimuth_rad / DEG, az.sigma_rad / DEG, az.flags);
    }
    printf("bias %.3f +- %.3f earth rates (true 0.5)\n", az.bias_rad_s / WE, az.bias_sigma_rad_s / WE);
    mmg_destroy(h);
    mmg_sim_destroy(sim);
    /* >= 3 directions: bias estimated, no ambiguity */
    if (!(az.flags & MMG_FLAG_BIAS_ESTIMATED) || (az.flags & MMG_FLAG_AMBIGUOUS))
        return 1;
    return fabs(remainder(az.azimuth_rad - p.heading_rad, 2.0 * 3.14159265358979)) < 4.0 * az.sigma_rad
               ? 0 : 1;
}
