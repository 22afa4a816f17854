/* Stand-ins for the hardware that the documentation's listings call:
 * sense samples come from libmmg-cal's simulator (default profile, heading
 * 30°, noise σ = 0.005), so the listings run as printed. */
#include <stddef.h>

#include "mmg/sim.h"

size_t adc_read(float *buf, size_t n);
size_t read_sensor(float *buf, size_t n);

static mmg_sim *g_sim;

size_t adc_read(float *buf, size_t n)
{
    if (!g_sim) {
        mmg_sim_params p;
        mmg_sim_params_init(&p);
        p.heading_rad = 30.0 * 3.14159265358979323846 / 180.0;
        p.noise_sigma = 0.005;
        p.quadrature_rad_s = 10.0 * 7.2921150e-5;
        if (mmg_sim_create(&p, &g_sim) != MMG_OK)
            return 0;
    }
    return mmg_sim_generate_f32(g_sim, buf, n) == MMG_OK ? n : 0;
}

size_t read_sensor(float *buf, size_t n) { return adc_read(buf, n); }
