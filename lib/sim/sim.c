/* Public functions of the simulator (include/mmg/sim.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/sim_internal.h"

#define HALF_PI 1.5707963267948966192313216916398

static int valid(const mmg_sim *s) { return s && s->magic == MMG_SIM_MAGIC; }

MMG_API int mmg_sim_create(const mmg_sim_params *p, mmg_sim **out)
{
    mmg_sim_params full;
    mmg_config dev;
    mmg_sim *s;
    int rc;

    if (out)
        *out = NULL;
    if (!p || !out)
        return MMG_E_NULL;
    rc = mmg__sim_params_import(p, &full);
    if (rc == MMG_OK)
        rc = mmg__sim_params_check(&full, &dev);
    if (rc != MMG_OK)
        return rc;
    s = (mmg_sim *)calloc(1, sizeof(*s));
    if (!s)
        return MMG_E_NOMEM;
    /* the working copy of mmg_sim_set_orientation()/mmg_sim_update(), so
     * that they never allocate and can fail without changing anything */
    s->scratch = (mmg_sim *)calloc(1, sizeof(*s));
    if (!s->scratch) {
        free(s);
        return MMG_E_NOMEM;
    }
    s->p = full;
    s->fs = dev.sample_rate_hz;
    s->h = 1.0 / s->fs;
    rc = mmg__sim_model_build(&full, &dev, &s->md);
    if (rc == MMG_OK && (mmg_sim_phasor_init(&s->ph_d, dev.drive_freq_hz, s->fs, 0) != 0 ||
                         mmg_sim_phasor_init(&s->ph_p, dev.pump_freq_hz, s->fs, 0) != 0))
        rc = MMG_E_RANGE;
    if (rc == MMG_OK) {
        mmg_sim_phasor_anchor(&s->ph_d, 0);
        mmg_sim_phasor_anchor(&s->ph_p, 0);
        /* independent streams: pickoff noise, α-axis force, β-axis force */
        mmg_sim_rng_seed(&s->rng_pick, full.seed, 0);
        mmg_sim_rng_seed(&s->rng_force, full.seed, 1);
        mmg_sim_rng_seed(&s->rng_force_b, full.seed, 2);
        if (full.plant == MMG_SIM_PLANT_EQ3) {
            rc = mmg__sim_eq3_setup(s, full.start_at_rest);
        } else {
            rc = mmg__sim_lin_setup(s, full.start_at_rest);
            s->last_alpha = mmg__sim_lin_alpha_now(s);
            s->last_drive = mmg__sim_lin_drive_now(s);
        }
    }
    if (rc != MMG_OK) {
        free(s->scratch);
        free(s);
        return rc;
    }
    s->magic = MMG_SIM_MAGIC;
    *out = s;
    return MMG_OK;
}

MMG_API void mmg_sim_destroy(mmg_sim *s)
{
    if (!valid(s))
        return;
    s->magic = 0;
    free(s->scratch);
    free(s);
}

MMG_API int mmg_sim_generate(mmg_sim *s, double *out, size_t n)
{
    if (!valid(s) || (!out && n > 0))
        return MMG_E_NULL;
    if (s->p.plant == MMG_SIM_PLANT_EQ3)
        mmg__sim_eq3_run(s, out, n);
    else
        mmg__sim_lin_run(s, out, n);
    return MMG_OK;
}

MMG_API int mmg_sim_generate_f32(mmg_sim *s, float *out, size_t n)
{
    double buf[256];
    size_t i = 0, j;
    if (!valid(s) || (!out && n > 0))
        return MMG_E_NULL;
    while (i < n) {
        size_t m = n - i < 256 ? n - i : 256;
        mmg_sim_generate(s, buf, m);
        for (j = 0; j < m; j++)
            out[i + j] = (float)buf[j];
        i += m;
    }
    return MMG_OK;
}

/* Apply new parameters from the current sample on, atomically: the change
 * is made on the working copy, which replaces the simulator only if it
 * succeeded. */
static int apply(mmg_sim *s, const mmg_sim_params *np, const mmg_config *dev, int restart_ramp)
{
    mmg_sim_model nmd;
    mmg_sim *t = s->scratch;
    int rc = mmg__sim_model_build(np, dev, &nmd);
    if (rc != MMG_OK)
        return rc;
    memcpy(t, s, sizeof(*t));
    if (np->plant == MMG_SIM_PLANT_EQ3) {
        rc = mmg__sim_eq3_change(t, &nmd, np, restart_ramp);
    } else {
        rc = mmg__sim_lin_change(t, s, &nmd, np);
        if (rc == MMG_OK) {
            t->md = nmd;
            t->p = *np;
        }
    }
    if (rc == MMG_OK)
        memcpy(s, t, sizeof(*s));
    return rc;
}

MMG_API int mmg_sim_set_orientation(mmg_sim *s, double heading_rad, double beta_rad,
                                    double roll_rad, double pitch_rad)
{
    mmg_sim_params np;
    if (!valid(s))
        return MMG_E_NULL;
    if (!isfinite(heading_rad) || !isfinite(beta_rad) || !(fabs(roll_rad) < HALF_PI) ||
        !(fabs(pitch_rad) < HALF_PI))
        return MMG_E_RANGE;
    np = s->p;
    np.heading_rad = heading_rad;
    np.beta_rad = beta_rad;
    np.roll_rad = roll_rad;
    np.pitch_rad = pitch_rad;
    return apply(s, &np, &s->md.dev, 0);
}

MMG_API int mmg_sim_update(mmg_sim *s, const mmg_sim_params *p)
{
    mmg_sim_params full;
    mmg_config dev;
    int rc;
    if (!valid(s) || !p)
        return MMG_E_NULL;
    rc = mmg__sim_params_import(p, &full);
    if (rc == MMG_OK)
        rc = mmg__sim_params_check(&full, &dev);
    if (rc != MMG_OK)
        return rc;
    if (full.plant != s->p.plant || dev.sample_rate_hz != s->md.dev.sample_rate_hz ||
        dev.drive_freq_hz != s->md.dev.drive_freq_hz)
        return MMG_E_RANGE;
    /* the random streams and the start condition are the simulator's */
    full.seed = s->p.seed;
    full.start_at_rest = s->p.start_at_rest;
    return apply(s, &full, &dev, 1);
}

MMG_API int mmg_sim_get_truth(const mmg_sim *s, mmg_sim_truth *out)
{
    mmg_sim_truth t;
    size_t n;
    double w[3];
    int i;
    if (!valid(s) || !out)
        return MMG_E_NULL;
    n = out->struct_size;
    if (n != MMG_SIM_TRUTH_SIZE_V0 && n != sizeof(mmg_sim_truth))
        return MMG_E_STRUCT_SIZE;
    memset(&t, 0, sizeof(t));
    t.struct_size = n;
    t.t_s = (double)s->n / s->fs;
    t.samples = (unsigned long long)s->n;
    mmg__sim_body_rate(s, s->n, w);
    t.rate_rad_s = w[1] + s->p.bias_rad_s;
    t.heading_rad = s->p.heading_rad;
    t.beta_rad = s->p.beta_rad;
    t.alpha = s->last_alpha;
    t.drive = s->last_drive;
    t.beta_axis = s->last_beta;
    for (i = 0; i < 3; i++)
        t.body_rate[i] = w[i];
    memcpy(out, &t, n);
    return MMG_OK;
}
