/* mmg_read_output and mmg_output_dropped: the decimated, filtered
 * outputs z for logging or plotting (config field output_ring). */
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>

int main(void)
{
    mmg_sim_params p;
    mmg_sim *sim;
    mmg *h;
    mmg_output out[512];
    float block[10000];
    size_t n, total = 0;
    double ux_min = 1e300, ux_max = -1e300, t_last = 0.0;
    unsigned long long dropped;
    int i;

    mmg_sim_params_init(&p);
    p.heading_rad = 0.5;
    p.noise_sigma = 0.002;
    p.device.output_ring = 1024;        /* 0.5 s of outputs at ~2 kHz; 32 bytes each */
    if (mmg_sim_create(&p, &sim) != MMG_OK || mmg_create(&p.device, &h) != MMG_OK)
        return 1;

    for (i = 0; i < 60; i++) {          /* 6 s, read after every 0.1 s block */
        mmg_sim_generate_f32(sim, block, 10000);
        mmg_feed_samples(h, block, 10000);
        do {
            if (mmg_read_output(h, out, 512, &n) != MMG_OK)
                return 1;
            for (size_t k = 0; k < n; k++) {
                double ux = -out[k].z_im;       /* the paper's U_x */
                if (out[k].t_s > 2.0) {         /* after the start-up transient */
                    ux_min = ux < ux_min ? ux : ux_min;
                    ux_max = ux > ux_max ? ux : ux_max;
                }
                t_last = out[k].t_s;
            }
            total += n;
        } while (n == 512);
    }
    printf("%zu outputs up to t = %.4f s, U_x in [%.3e, %.3e], dropped %llu\n", total, t_last,
           ux_min, ux_max, mmg_output_dropped(h));
    if (mmg_output_dropped(h) != 0 || total == 0)
        return 1;

    /* a reader that falls behind loses the oldest outputs, and is told */
    for (i = 0; i < 10; i++) {
        mmg_sim_generate_f32(sim, block, 10000);
        mmg_feed_samples(h, block, 10000);
    }
    dropped = mmg_output_dropped(h);
    printf("after 1 s unread: dropped %llu\n", dropped);
    mmg_destroy(h);
    mmg_sim_destroy(sim);
    return dropped > 0 ? 0 : 1;
}
