/* Defaults, struct_size handling and range checks of mmg_sim_params. */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "sim/sim_internal.h"

#define HALF_PI 1.5707963267948966192313216916398

MMG_API int mmg_sim_params_init(mmg_sim_params *p)
{
    if (!p)
        return MMG_E_NULL;
    memset(p, 0, sizeof(*p));
    p->struct_size = sizeof(mmg_sim_params);
    mmg_config_init(&p->device);
    p->plant = MMG_SIM_PLANT_EQ7;
    p->start_at_rest = 1;
    p->seed = 1;
    p->drive_q = 1000.0;
    p->inertia[0] = p->inertia[1] = p->inertia[2] = 1.0;
    p->beta_freq_hz = 0.0;
    p->beta_q = 0.0;
    p->beta_pump_ratio = 1.0;
    p->drive_amplitude_rad = 0.01;
    return MMG_OK;
}

int mmg__sim_params_import(const mmg_sim_params *user, mmg_sim_params *full)
{
    size_t n;
    if (!user)
        return MMG_E_NULL;
    n = user->struct_size;
    if (n != MMG_SIM_PARAMS_SIZE_V0 && n != sizeof(mmg_sim_params))
        return MMG_E_STRUCT_SIZE;
    mmg_sim_params_init(full);
    memcpy(full, user, n);
    full->struct_size = sizeof(mmg_sim_params);
    return MMG_OK;
}

static int finite_abs_le(double v, double bound) { return isfinite(v) && fabs(v) <= bound; }

/* The device, with the fields the simulator ignores (method, filter, ring,
 * estimator settings) reset to their defaults so that they cannot fail. The
 * method is CENTER so that an unpumped device (m = 0) is accepted. */
static int check_device(const mmg_config *user, mmg_config *dev)
{
    mmg_config full;
    int rc = mmg__config_import(user, &full);
    if (rc != MMG_OK)
        return rc;
    mmg_config_init(dev);
    dev->sample_rate_hz = full.sample_rate_hz;
    dev->drive_freq_hz = full.drive_freq_hz;
    dev->drive_phase_rad = full.drive_phase_rad;
    dev->sense_freq_hz = full.sense_freq_hz;
    dev->sense_q = full.sense_q;
    dev->pump_freq_hz = full.pump_freq_hz;
    dev->pump_depth = full.pump_depth;
    dev->pump_phase_rad = full.pump_phase_rad;
    dev->scale_factor = full.scale_factor;
    dev->latitude_rad = full.latitude_rad;
    dev->method = MMG_METHOD_CENTER;
    return mmg__config_validate(dev, NULL, NULL, NULL, 0);
}

int mmg__sim_params_check(const mmg_sim_params *p, mmg_config *dev)
{
    const double *I = p->inertia;
    int rc, i;

    rc = check_device(&p->device, dev);
    if (rc != MMG_OK)
        return rc;
    if (p->plant != MMG_SIM_PLANT_EQ7 && p->plant != MMG_SIM_PLANT_EQ4 &&
        p->plant != MMG_SIM_PLANT_EQ3)
        return MMG_E_RANGE;
    if (p->start_at_rest != 0 && p->start_at_rest != 1)
        return MMG_E_RANGE;
    if (!isfinite(p->heading_rad) || !isfinite(p->beta_rad))
        return MMG_E_RANGE;
    if (!(fabs(p->roll_rad) < HALF_PI) || !(fabs(p->pitch_rad) < HALF_PI))
        return MMG_E_RANGE;
    if (!(p->noise_sigma >= 0.0 && p->noise_sigma <= 1e30))
        return MMG_E_RANGE;
    if (!(p->force_noise_density >= 0.0 && p->force_noise_density <= 1e30))
        return MMG_E_RANGE;
    if (!finite_abs_le(p->quadrature_rad_s, 1e6) || !finite_abs_le(p->bias_rad_s, 1e6) ||
        !finite_abs_le(p->feedthrough_re, 1e30) || !finite_abs_le(p->feedthrough_im, 1e30) ||
        !finite_abs_le(p->dc_offset, 1e30))
        return MMG_E_RANGE;
    if (!(p->drive_q > 0.5 && p->drive_q <= 1e9))
        return MMG_E_RANGE;
    for (i = 0; i < 3; i++) {
        if (!(I[i] > 0.0 && I[i] <= 1e30))
            return MMG_E_RANGE;
        if (!finite_abs_le(p->base_rate[i], 1e4) || !finite_abs_le(p->base_rate_dot[i], 1e6))
            return MMG_E_RANGE;
    }
    /* rigid body: each principal moment at most the sum of the other two */
    if (I[0] > I[1] + I[2] || I[1] > I[0] + I[2] || I[2] > I[0] + I[1])
        return MMG_E_RANGE;
    if (!(I[0] + I[2] - I[1] > 1e-12 * (I[0] + I[1] + I[2])))
        return MMG_E_RANGE;
    if (p->plant != MMG_SIM_PLANT_EQ3 && p->base_rate_dot[1] != 0.0)
        return MMG_E_RANGE; /* a rate ramp needs the time-domain eq. (3) engine */
    if (p->beta_freq_hz != 0.0 &&
        !(p->beta_freq_hz >= 0.5 * dev->drive_freq_hz && p->beta_freq_hz <= 1.5 * dev->drive_freq_hz))
        return MMG_E_RANGE;
    if (p->beta_q != 0.0 && !(p->beta_q >= 1.0 && p->beta_q <= 1e9))
        return MMG_E_RANGE;
    if (!(p->beta_pump_ratio >= 0.0 && p->beta_pump_ratio <= 1e6))
        return MMG_E_RANGE;
    if (!(p->drive_amplitude_rad > 0.0 && p->drive_amplitude_rad <= 1.0))
        return MMG_E_RANGE;
    return MMG_OK;
}
