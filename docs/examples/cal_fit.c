/* mmg_cal_fit: identify f0, Q, m, φ_p and the scale factor of a device
 * from recordings on a rate table (docs/calibration.md): pump on at -R, 0,
 * +R and pump off at -R, +R, one segment each. The "device" here is the
 * simulator with parameters off nominal; the fit starts from nominal. */
#include <math.h>
#include <mmg/cal.h>
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>
#include <stdlib.h>

#define WE 7.2921150e-5
#define SEG 1000000 /* 10 s per segment at 100 kHz */

/* One recording: the device at heading 0 (no Earth-rate component on the
 * sense axis), the table rate stepping through rates[] */
static float *record(const mmg_config *device, const double *rates, size_t nseg,
                     mmg_cal_segment *seg, int pump_on)
{
    mmg_sim_params p;
    mmg_sim *sim;
    float *x = malloc(nseg * SEG * sizeof *x);
    size_t k;
    mmg_sim_params_init(&p);
    p.device = *device;
    if (!pump_on)
        p.device.pump_depth = 0.0;
    p.noise_sigma = 0.01;
    p.quadrature_rad_s = 5.0 * WE;
    p.base_rate[1] = rates[0];
    if (!x || mmg_sim_create(&p, &sim) != MMG_OK)
        return NULL;
    for (k = 0; k < nseg; k++) {
        p.base_rate[1] = rates[k];      /* the table steps to the next rate */
        if (mmg_sim_update(sim, &p) != MMG_OK || mmg_sim_generate_f32(sim, x + k * SEG, SEG) != MMG_OK)
            return NULL;
        seg[k].first = k * SEG;
        seg[k].count = SEG;             /* its start is dropped as settling by the fit */
        seg[k].rate_rad_s = rates[k];   /* known: table rate + Earth component (0 here) */
        seg[k].pump_on = pump_on;
    }
    mmg_sim_destroy(sim);
    return x;
}

int main(void)
{
    static const double on_rates[3] = {-100.0 * WE, 0.0, 100.0 * WE};
    static const double off_rates[2] = {-100.0 * WE, 100.0 * WE};
    mmg_config nominal, device;
    mmg_cal_segment seg_on[3], seg_off[2];
    mmg_cal_run runs[2];
    mmg_cal_fit_result fit;
    float *on, *off;
    int rc;

    mmg_config_init(&nominal);
    device = nominal;                   /* the real device differs from its datasheet */
    device.sense_freq_hz += 0.2;
    device.sense_q *= 0.99;
    device.pump_depth *= 1.03;
    device.pump_phase_rad += 0.02;
    device.scale_factor *= 1.005;

    runs[0].struct_size = runs[1].struct_size = sizeof runs[0];
    on = record(&device, on_rates, 3, seg_on, 1);
    off = record(&device, off_rates, 2, seg_off, 0);
    if (!on || !off)
        return 1;
    runs[0].samples_f32 = on;
    runs[1].samples_f32 = off;
    runs[0].samples_f64 = runs[1].samples_f64 = NULL;
    runs[0].n = 3 * SEG;
    runs[0].segments = seg_on;
    runs[0].nsegments = 3;
    runs[1].n = 2 * SEG;
    runs[1].segments = seg_off;
    runs[1].nsegments = 2;

    fit.struct_size = sizeof fit;
    rc = mmg_cal_fit(&nominal, runs, 2, &fit);
    if (rc != MMG_OK) {
        printf("mmg_cal_fit: %s: %s\n", mmg_strerror(rc), fit.message);
        return 1;
    }
    printf("f0    %.5f Hz  +- %.1e (true %.5f)\n", fit.f0_hz, fit.sigma[0], device.sense_freq_hz);
    printf("Q     %.3f    +- %.3f  (true %.3f)\n", fit.q, fit.sigma[1], device.sense_q);
    printf("m     %.4e  +- %.1e (true %.4e)\n", fit.pump_depth, fit.sigma[2], device.pump_depth);
    printf("phase %.5f rad +- %.1e (true %.5f)\n", fit.pump_phase_rad, fit.sigma[3], device.pump_phase_rad);
    printf("scale %.4f   +- %.4f (true %.4f)\n", fit.scale, fit.sigma[4], device.scale_factor);
    printf("chi2/dof %.2f (%u dof), rcond %.1e, %d iterations\n", fit.chi2 / fit.dof, fit.dof,
           fit.rcond, fit.iterations);

    /* the fitted parameters then go into a table (mmg_cal_table_build, see cal_table.c) */
    rc = fabs(fit.f0_hz - device.sense_freq_hz) < 5.0 * fit.sigma[0] &&
         fabs(fit.pump_phase_rad - device.pump_phase_rad) < 5.0 * fit.sigma[3];
    free(on);
    free(off);
    return rc ? 0 : 1;
}
