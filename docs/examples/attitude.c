/* mmg_set_attitude: a tilted base. Roll and pitch belong to the current
 * position; set them after mmg_set_position(). */
#include <math.h>
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>

#define DEG (3.14159265358979 / 180.0)

static int run(mmg_sim *sim, mmg *h, int seconds)
{
    float block[10000];
    int i;
    for (i = 0; i < 10 * seconds; i++)
        if (mmg_sim_generate_f32(sim, block, 10000) != MMG_OK ||
            mmg_feed_samples(h, block, 10000) != MMG_OK)
            return -1;
    return 0;
}

int main(void)
{
    mmg_sim_params p;
    mmg_sim *sim;
    mmg *h;
    mmg_azimuth az;

    mmg_sim_params_init(&p);
    p.heading_rad = 40.0 * DEG;
    p.roll_rad = 2.0 * DEG;             /* the base is not level */
    p.pitch_rad = -3.0 * DEG;
    p.noise_sigma = 0.005;
    if (mmg_sim_create(&p, &sim) != MMG_OK || mmg_create(&p.device, &h) != MMG_OK)
        return 1;

    /* position 1: beta = 0, attitude from the INS or an inclinometer */
    if (mmg_set_attitude(h, 2.0 * DEG, -3.0 * DEG) != MMG_OK || run(sim, h, 15) != 0)
        return 1;
    /* position 2: 90° on; the tilt seen by the body changes with it */
    mmg_set_position(h, 90.0 * DEG);
    mmg_sim_set_orientation(sim, p.heading_rad, 90.0 * DEG, -1.0 * DEG, 1.5 * DEG);
    if (mmg_set_attitude(h, -1.0 * DEG, 1.5 * DEG) != MMG_OK || run(sim, h, 15) != 0)
        return 1;

    /* out of range: |roll| must be below 90° */
    if (mmg_set_attitude(h, 95.0 * DEG, 0.0) != MMG_E_RANGE)
        return 1;

    az.struct_size = sizeof az;
    mmg_get_azimuth(h, &az);
    printf("heading %.3f deg +- %.3f (true 40), flags 0x%04x%s\n", az.azimuth_rad / DEG,
           az.sigma_rad / DEG, az.flags, (az.flags & MMG_FLAG_TILT) ? " (MMG_FLAG_TILT)" : "");
    mmg_destroy(h);
    mmg_sim_destroy(sim);
    if (!(az.flags & MMG_FLAG_TILT) || (az.flags & MMG_FLAG_AMBIGUOUS))
        return 1;
    return fabs(az.azimuth_rad - p.heading_rad) < 4.0 * az.sigma_rad ? 0 : 1;
}
