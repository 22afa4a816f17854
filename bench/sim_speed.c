/* Speed of the simulator: 60 s of the default profile (6e6 samples) with
 * increasing amounts of the measurement model switched on; CPU time, median
 * of `runs` runs (default 7; at most 3 for eq. (3), which is 10x slower).
 * Usage: sim_speed [runs] */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "mmg/sim.h"

#define N 6000000u

static double run(const mmg_sim_params *p, double *y, double *create_s)
{
    mmg_sim *s;
    double t0, t1, t2;
    t0 = bench_now();
    if (mmg_sim_create(p, &s) != MMG_OK)
        return -1.0;
    t1 = bench_now();
    mmg_sim_generate(s, y, N);
    t2 = bench_now();
    mmg_sim_destroy(s);
    *create_s = t1 - t0;
    return t2 - t1;
}

int main(int argc, char **argv)
{
    static const char *names[] = {
        "eq7, default profile, heading 30 deg (no noise)",
        "eq7, + pickoff noise sigma 0.01",
        "eq7, + force noise, quadrature, feedthrough, offset",
        "eq4, everything on",
        "eq3, everything on, base rates",
    };
    int runs = argc > 1 ? atoi(argv[1]) : 7, c, r;
    double *y = malloc(N * sizeof(double)), t[16], cr[16], checksum = 0.0;
    if (!y || runs < 1 || runs > 16)
        return 1;
    printf("%-55s %10s %10s %10s\n", "configuration (6e6 samples = 60 s)", "median s", "min s",
           "create ms");
    for (c = 0; c < 5; c++) {
        mmg_sim_params p;
        int nr = c == 4 ? (runs < 3 ? runs : 3) : runs;
        mmg_sim_params_init(&p);
        p.heading_rad = 30.0 * 3.14159265358979323846 / 180.0;
        if (c >= 1)
            p.noise_sigma = 0.01;
        if (c >= 2) {
            p.force_noise_density = 5.0;
            p.quadrature_rad_s = 7.3e-4;
            p.feedthrough_re = 0.02;
            p.feedthrough_im = 0.01;
            p.dc_offset = 0.1;
        }
        if (c == 3)
            p.plant = MMG_SIM_PLANT_EQ4;
        if (c == 4) {
            p.plant = MMG_SIM_PLANT_EQ3;
            p.base_rate[0] = 0.01;
            p.base_rate[2] = 0.02;
        }
        for (r = 0; r < nr; r++) {
            t[r] = run(&p, y, &cr[r]);
            if (t[r] < 0.0)
                return 1;
            checksum += y[N - 1];
        }
        {
            double med = bench_median(t, nr), mn = t[0], cm = bench_median(cr, nr);
            printf("%-55s %10.3f %10.3f %10.2f\n", names[c], med, mn, 1e3 * cm);
        }
    }
    printf("(checksum %.6g)\n", checksum);
    free(y);
    return 0;
}
