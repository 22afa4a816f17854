/* mmg_load_calibration and mmg_set_temperature: a table over temperature,
 * built offline (libmmg-cal), loaded by the runtime, then followed with the
 * device temperature. The device's sense frequency drifts by +0.02 Hz/°C;
 * at 35 °C it is 0.2 Hz above nominal, which the nominal model reads as a
 * heading tens of degrees off. */
#include <math.h>
#include <mmg/cal.h>
#include <mmg/mmg.h>
#include <mmg/sim.h>
#include <stdio.h>
#include <stdlib.h>

#define DEG (3.14159265358979 / 180.0)
#define WE 7.2921150e-5

static int run(mmg *h, double f0_hz, double seconds, mmg_azimuth *az)
{
    mmg_sim_params p;
    mmg_sim *sim;
    float block[10000];
    int i, rc = MMG_OK;
    mmg_sim_params_init(&p);
    p.heading_rad = 5.0 * DEG;
    p.noise_sigma = 0.002;
    p.quadrature_rad_s = 10.0 * WE;
    p.device.sense_freq_hz = f0_hz;     /* the real device */
    if (mmg_sim_create(&p, &sim) != MMG_OK)
        return -1;
    for (i = 0; i < (int)(seconds * 10.0) && rc == MMG_OK; i++) {
        rc = mmg_sim_generate_f32(sim, block, 10000);
        if (rc == MMG_OK)
            rc = mmg_feed_samples(h, block, 10000);
    }
    mmg_sim_destroy(sim);
    az->struct_size = sizeof *az;
    return rc == MMG_OK ? mmg_get_azimuth(h, az) : rc;
}

int main(void)
{
    mmg_config cfg;
    mmg_cal_model model;
    mmg_azimuth az;
    mmg *h;
    void *table;
    size_t len;
    int rc;

    mmg_config_init(&cfg);
    /* offline: the temperature model (here a linear f0 drift), then the table */
    mmg_cal_model_init(&cfg, &model);   /* constant at cfg, t_ref 25 °C, axis -40 … 85 °C */
    model.f0_hz[1] = 0.02;              /* Hz per °C */
    model.grid = 26;                    /* every 5 °C */
    mmg_cal_table_build(&cfg, &model, NULL, 0, &len);   /* size query (MMG_E_BUFFER) */
    table = malloc(len);
    if (!table || mmg_cal_table_build(&cfg, &model, table, len, &len) != MMG_OK)
        return 1;
    printf("table: %zu bytes, %u points\n", len, model.grid);

    /* runtime: the nominal model first */
    if (mmg_create(&cfg, &h) != MMG_OK)
        return 1;
    if (run(h, cfg.sense_freq_hz + 0.2, 10.0, &az) != MMG_OK)
        return 1;
    printf("nominal model:    heading %7.3f deg +- %.3f (true 5)%s\n", az.azimuth_rad / DEG,
           az.sigma_rad / DEG, (az.flags & MMG_FLAG_OUT_OF_RANGE) ? " OUT_OF_RANGE" : "");

    /* with the table, at the device's temperature */
    mmg_reset(h);
    rc = mmg_load_calibration(h, table, len);   /* validated; referenced, not copied */
    if (rc != MMG_OK) {
        printf("mmg_load_calibration: %s\n", mmg_strerror(rc));
        return 1;
    }
    if (mmg_set_temperature(h, 35.0) != MMG_OK)
        return 1;
    if (run(h, cfg.sense_freq_hz + 0.2, 10.0, &az) != MMG_OK)
        return 1;
    printf("table at 35 degC: heading %7.3f deg +- %.3f (true 5)%s\n", az.azimuth_rad / DEG,
           az.sigma_rad / DEG, (az.flags & MMG_FLAG_CALIBRATED) ? " CALIBRATED" : "");
    if (!(az.flags & MMG_FLAG_CALIBRATED) || fabs(az.azimuth_rad - 5.0 * DEG) > 4.0 * az.sigma_rad)
        return 1;

    /* never extrapolated: outside the axis the previous model stays */
    rc = mmg_set_temperature(h, 100.0);
    printf("100 degC: %s\n", mmg_strerror(rc));
    if (rc != MMG_E_TEMPERATURE)
        return 1;

    mmg_destroy(h);                     /* the table may be freed after the handle */
    free(table);
    return 0;
}
