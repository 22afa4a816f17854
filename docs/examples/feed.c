/* mmg_feed_samples and mmg_feed_samples_f64: consecutive raw samples, any
 * chunking (the results are bit-identical), lost samples fed as NaN.
 *
 * The samples come from libmmg-cal's simulator (mmg/sim.h) instead of an
 * ADC: default profile, heading 30°, pickoff noise σ = 0.005. */
#include <math.h>
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N 1000000 /* 10 s at 100 kHz */

int main(void)
{
    mmg_sim_params p;
    mmg_sim *sim;
    mmg *a, *b;
    mmg_azimuth ra, rb;
    float *x = malloc(N * sizeof *x);
    size_t i, chunk;

    mmg_sim_params_init(&p);
    p.heading_rad = 30.0 * 3.14159265358979 / 180.0;
    p.noise_sigma = 0.005;
    if (!x || mmg_sim_create(&p, &sim) != MMG_OK || mmg_sim_generate_f32(sim, x, N) != MMG_OK)
        return 1;
    x[123456] = NAN;                    /* a lost sample: fed as NaN, never skipped */

    if (mmg_create(&p.device, &a) != MMG_OK || mmg_create(&p.device, &b) != MMG_OK)
        return 1;
    /* handle a: everything at once; handle b: chunks of 1, 2, 3, ... samples */
    if (mmg_feed_samples(a, x, N) != MMG_OK)
        return 1;
    for (i = 0, chunk = 1; i < N; i += chunk, chunk++) {
        size_t n = chunk < N - i ? chunk : N - i;
        if (mmg_feed_samples(b, x + i, n) != MMG_OK)
            return 1;
    }

    ra.struct_size = sizeof ra;
    rb.struct_size = sizeof rb;
    mmg_get_azimuth(a, &ra);
    mmg_get_azimuth(b, &rb);
    printf("heading %.3f deg +- %.3f, %llu samples, %llu rejected%s\n",
           ra.azimuth_rad * 57.2957795, ra.sigma_rad * 57.2957795, ra.samples, ra.rejected,
           (ra.flags & MMG_FLAG_REJECTED) ? " (MMG_FLAG_REJECTED)" : "");
    /* chunking changes nothing, bit for bit */
    if (memcmp(&ra.azimuth_rad, &rb.azimuth_rad, sizeof ra.azimuth_rad) != 0 ||
        memcmp(&ra.sigma_rad, &rb.sigma_rad, sizeof ra.sigma_rad) != 0 || ra.rejected != 1)
        return 1;
    printf("chunked feeding: bit-identical\n");

    /* double-precision samples go through mmg_feed_samples_f64 */
    {
        double y[1000];
        mmg_reset(a);                   /* clock back to n = 0 */
        mmg_sim_destroy(sim);
        if (mmg_sim_create(&p, &sim) != MMG_OK)
            return 1;
        for (i = 0; i < N / 1000; i++)
            if (mmg_sim_generate(sim, y, 1000) != MMG_OK || mmg_feed_samples_f64(a, y, 1000) != MMG_OK)
                return 1;
        mmg_get_azimuth(a, &ra);
        printf("f64: heading %.3f deg +- %.3f\n", ra.azimuth_rad * 57.2957795, ra.sigma_rad * 57.2957795);
        if (fabs(ra.azimuth_rad - p.heading_rad) > 4.0 * ra.sigma_rad)
            return 1;
    }
    mmg_destroy(a);
    mmg_destroy(b);
    mmg_sim_destroy(sim);
    free(x);
    return 0;
}
