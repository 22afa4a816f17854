/* Geometry and forcing: what the parameters mean for the plant equations. */
#include <math.h>

#include "core/internal.h"
#include "model/floquet.h"
#include "model/geometry.h"
#include "sim/sim_internal.h"

#define TWO_PI 6.283185307179586476925286766559

/* Earth rate in body axes, C_n^b·(ω_N, 0, ω_D) for ZYX Euler angles
 * (yaw ψ + β, pitch θ, roll φ), ω_N = ω_E cos L, ω_D = −ω_E sin L. The y row
 * is DESIGN's Φ̇y (mmg_earth_rate_y); x and z complete the vector for
 * eq. (3). */
void mmg__sim_earth_body(double psi, double beta, double lat, double roll, double pitch,
                         double w[3])
{
    double y = psi + beta;
    double cy = cos(y), sy = sin(y), ct = cos(pitch), st = sin(pitch);
    double cf = cos(roll), sf = sin(roll);
    double wn = MMG_EARTH_RATE * cos(lat), wdn = -MMG_EARTH_RATE * sin(lat);
    w[0] = ct * cy * wn - st * wdn;
    w[1] = (sf * st * cy - cf * sy) * wn + sf * ct * wdn;
    w[2] = (cf * st * cy + sf * sy) * wn + cf * ct * wdn;
}

int mmg__sim_model_build(const mmg_sim_params *p, const mmg_config *dev, mmg_sim_model *md)
{
    mmg_sense *sb = &md->sb;
    double wd;

    md->dev = *dev;
    mmg__config_sense(dev, &md->sa);
    wd = md->sa.wd;
    md->wd = wd;
    md->kappa = dev->scale_factor *
                mmg_cabs(mmg_c(md->sa.w0 * md->sa.w0 - wd * wd, 2.0 * md->sa.a * wd));
    md->a_g = wd / (2.0 * p->drive_q);
    md->w_gd = sqrt((wd - md->a_g) * (wd + md->a_g));

    mmg__sim_earth_body(p->heading_rad, p->beta_rad, dev->latitude_rad, p->roll_rad, p->pitch_rad,
                        md->earth);
    md->rate_y = md->earth[1] + p->base_rate[1] + p->bias_rad_s;
    md->Fr = md->kappa * md->rate_y;
    md->Fq = md->kappa * p->quadrature_rad_s;
    /* one-sided amplitude density S: two-sided intensity S²/2 */
    md->force_gain = p->force_noise_density * sqrt(0.5);

    *sb = md->sa;
    if (p->beta_freq_hz != 0.0)
        sb->w0 = TWO_PI * p->beta_freq_hz;
    sb->a = sb->w0 / (2.0 * (p->beta_q != 0.0 ? p->beta_q : dev->sense_q));
    sb->m = md->sa.m * p->beta_pump_ratio;
    if (p->plant == MMG_SIM_PLANT_EQ3) {
        mmg_floquet fl;
        if (mmg_floquet_compute(sb, &fl) != 0)
            return MMG_E_RANGE;
        if (!(fl.mu_max < 1.0) || !(sb->m < mmg_threshold_first_order(sb)))
            return MMG_E_THRESHOLD;
    }
    return MMG_OK;
}

void mmg__sim_body_rate(const mmg_sim *s, uint64_t n, double w[3])
{
    int i;
    if (s->p.plant == MMG_SIM_PLANT_EQ3) {
        double tau = (double)(n - s->e3.n_set) / s->fs;
        for (i = 0; i < 3; i++)
            w[i] = s->md.earth[i] + s->e3.base0[i] + s->e3.rdot[i] * tau;
        return;
    }
    for (i = 0; i < 3; i++)
        w[i] = s->md.earth[i] + s->p.base_rate[i];
}
