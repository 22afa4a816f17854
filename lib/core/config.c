/* Default profile, struct_size handling and range checks of mmg_config. */
#include <math.h>
#include <string.h>

#include "common/msg.h"
#include "core/internal.h"
#include "model/floquet.h"

#define TWO_PI 6.283185307179586476925286766559

MMG_API int mmg_config_init(mmg_config *cfg)
{
    if (!cfg)
        return MMG_E_NULL;
    memset(cfg, 0, sizeof(*cfg));
    cfg->struct_size = sizeof(mmg_config);
    cfg->sample_rate_hz = 100000.0;
    cfg->drive_freq_hz = 2000.0;
    cfg->drive_phase_rad = 0.0;
    cfg->sense_freq_hz = 2000.0;
    cfg->sense_q = 1000.0;
    cfg->pump_freq_hz = 4000.5;
    cfg->pump_depth = 0.001;
    cfg->pump_phase_rad = 0.0;
    cfg->scale_factor = 100.0;
    cfg->latitude_rad = 55.79 * (TWO_PI / 360.0);
    cfg->method = MMG_METHOD_MODEL;
    cfg->target_sigma_rad = 0.1 * (TWO_PI / 360.0);
    cfg->position_settle_s = 0.5;
    cfg->filter_cutoff_hz = 0.0;
    cfg->filter_order = 0;
    cfg->decimation = 0;
    cfg->output_ring = 0;
    return MMG_OK;
}

int mmg__config_import(const mmg_config *user, mmg_config *full)
{
    size_t n;
    if (!user)
        return MMG_E_NULL;
    n = user->struct_size;
    /* Only layouts that some release defined: the pinned prefix and this one. */
    if (n != MMG_CONFIG_SIZE_V0 && n != sizeof(mmg_config))
        return MMG_E_STRUCT_SIZE;
    mmg_config_init(full);
    memcpy(full, user, n);
    full->struct_size = sizeof(mmg_config);
    return MMG_OK;
}

void mmg__config_sense(const mmg_config *c, mmg_sense *p)
{
    p->w0 = TWO_PI * c->sense_freq_hz;
    p->a = p->w0 / (2.0 * c->sense_q);
    p->m = c->pump_depth;
    p->phi_p = c->pump_phase_rad;
    p->wd = TWO_PI * c->drive_freq_hz;
    p->wm = TWO_PI * c->pump_freq_hz;
}

/* "field value breaks bound" */
static int bad(mmg_msg *m, const char *field, double v, const char *why)
{
    mmg_msg_str(m, field);
    mmg_msg_str(m, " = ");
    mmg_msg_dbl(m, v);
    mmg_msg_str(m, ": ");
    mmg_msg_str(m, why);
    return MMG_E_CONFIG;
}

static int bad_num(mmg_msg *m, const char *field, double v, const char *why, double bound,
                   const char *unit)
{
    bad(m, field, v, why);
    mmg_msg_dbl(m, bound);
    mmg_msg_str(m, unit);
    return MMG_E_CONFIG;
}

#define FINITE(field)                                                                   \
    do {                                                                                \
        if (!isfinite(c->field))                                                        \
            return bad(&m, #field, c->field, "must be finite");                         \
    } while (0)

int mmg__config_validate_fl(const mmg_config *c, mmg_chain *chain, mmg_plant *plant,
                            mmg_floquet *fl, char *msg, size_t cap)
{
    mmg_msg m;
    mmg_sense p;
    mmg_chain ch;
    mmg_plant pl;
    double delta, mth;
    int rc;

    mmg_msg_init(&m, msg, cap);
    FINITE(sample_rate_hz);
    FINITE(drive_freq_hz);
    FINITE(drive_phase_rad);
    FINITE(sense_freq_hz);
    FINITE(sense_q);
    FINITE(pump_freq_hz);
    FINITE(pump_depth);
    FINITE(pump_phase_rad);
    FINITE(scale_factor);
    FINITE(latitude_rad);
    FINITE(target_sigma_rad);
    FINITE(position_settle_s);
    FINITE(filter_cutoff_hz);

    if (!(c->drive_freq_hz > 0.0))
        return bad(&m, "drive_freq_hz", c->drive_freq_hz, "must be > 0 Hz");
    if (!(c->sample_rate_hz <= 1e9))
        return bad_num(&m, "sample_rate_hz", c->sample_rate_hz, "must be <= ", 1e9, " Hz");
    if (!(c->sample_rate_hz >= 4.0 * c->drive_freq_hz))
        return bad_num(&m, "sample_rate_hz", c->sample_rate_hz,
                       "must be >= 4 x drive_freq_hz = ", 4.0 * c->drive_freq_hz, " Hz");
    if (!(fabs(c->drive_phase_rad) <= 1e3))
        return bad_num(&m, "drive_phase_rad", c->drive_phase_rad, "must satisfy |phase| <= ", 1e3,
                       " rad");
    if (!(c->sense_freq_hz >= 0.5 * c->drive_freq_hz && c->sense_freq_hz <= 1.5 * c->drive_freq_hz))
        return bad(&m, "sense_freq_hz", c->sense_freq_hz,
                   "must be within 0.5 .. 1.5 x drive_freq_hz");
    if (!(c->sense_q >= 1.0 && c->sense_q <= 1e9))
        return bad(&m, "sense_q", c->sense_q, "must be in [1, 1e9]");
    delta = c->pump_freq_hz - 2.0 * c->drive_freq_hz;
    if (delta == 0.0)
        return bad(&m, "pump_freq_hz", c->pump_freq_hz,
                   "must differ from 2 x drive_freq_hz (beat frequency 0: the beat term would "
                   "coincide with the centre)");
    if (!(fabs(delta) <= 0.1 * c->drive_freq_hz))
        return bad_num(&m, "pump_freq_hz", c->pump_freq_hz,
                       "must be within drive_freq_hz/10 of 2 x drive_freq_hz = ",
                       2.0 * c->drive_freq_hz, " Hz");
    if (!(fabs(c->pump_phase_rad) <= 1e3))
        return bad_num(&m, "pump_phase_rad", c->pump_phase_rad, "must satisfy |phase| <= ", 1e3,
                       " rad");
    if (!(fabs(c->scale_factor) >= 1e-30 && fabs(c->scale_factor) <= 1e30))
        return bad(&m, "scale_factor", c->scale_factor, "must be non-zero, 1e-30 <= |scale| <= 1e30");
    if (!(fabs(c->latitude_rad) < 0.5 * 3.14159265358979323846 - 1e-6))
        return bad(&m, "latitude_rad", c->latitude_rad,
                   "must satisfy |latitude| < pi/2 (no horizontal Earth rate at the poles)");
    if (c->method != MMG_METHOD_MODEL && c->method != MMG_METHOD_CENTER)
        return bad(&m, "method", (double)c->method, "must be MMG_METHOD_MODEL (0) or MMG_METHOD_CENTER (1)");
    if (!(c->target_sigma_rad > 0.0))
        return bad(&m, "target_sigma_rad", c->target_sigma_rad, "must be > 0");
    if (!(c->position_settle_s >= 0.0 && c->position_settle_s <= 3600.0))
        return bad(&m, "position_settle_s", c->position_settle_s, "must be in [0, 3600] s");
    if (c->filter_cutoff_hz != 0.0 &&
        !(c->filter_cutoff_hz > 2.0 * fabs(delta) && c->filter_cutoff_hz <= 0.25 * c->drive_freq_hz))
        return bad(&m, "filter_cutoff_hz", c->filter_cutoff_hz,
                   "must be 0 (automatic) or in (2 x |beat frequency|, drive_freq_hz/4]");
    if (c->filter_order != 0 && (c->filter_order < 2 || c->filter_order > 8 || c->filter_order % 2))
        return bad(&m, "filter_order", (double)c->filter_order, "must be 0 (automatic) or even in 2..8");
    if (c->decimation < 0 || c->decimation > 4096)
        return bad(&m, "decimation", (double)c->decimation, "must be 0 (automatic) or in 1..4096");
    if (c->output_ring < 0 || c->output_ring > (1 << 20))
        return bad(&m, "output_ring", (double)c->output_ring, "must be in 0..1048576");

    mmg__config_sense(c, &p);
    mth = mmg_threshold_first_order(&p);
    if (!(c->pump_depth >= 0.0))
        return bad(&m, "pump_depth", c->pump_depth, "must be >= 0");
    if (c->method == MMG_METHOD_MODEL && !(c->pump_depth > 0.0))
        return bad(&m, "pump_depth", c->pump_depth,
                   "must be > 0 for MMG_METHOD_MODEL (the beat term carries the rate)");
    if (!(c->pump_depth < mth)) {
        bad_num(&m, "pump_depth", c->pump_depth, "is at or above the parametric threshold m_th = ",
                mth, " (pumped sense axis unstable)");
        return MMG_E_THRESHOLD;
    }
    if ((chain ? mmg_chain_design(c->sample_rate_hz, c->drive_freq_hz, delta, c->filter_cutoff_hz,
                                  c->filter_order, c->decimation, &ch, msg, cap)
               : mmg_chain_check(c->sample_rate_hz, c->drive_freq_hz, delta, c->filter_cutoff_hz,
                                 c->filter_order, c->decimation, msg, cap)) != 0)
        return MMG_E_CONFIG;
    rc = mmg_plant_build_fl(&p, c->drive_phase_rad, c->scale_factor, &pl, fl);
    if (rc == -2) {
        mmg_msg_init(&m, msg, cap);
        bad_num(&m, "pump_depth", c->pump_depth,
                "gives a Floquet multiplier |mu| >= 1 (unstable) although below the first-order "
                "m_th = ",
                mth, "");
        return MMG_E_THRESHOLD;
    }
    if (rc != 0) {
        mmg_msg_init(&m, msg, cap);
        return bad(&m, "sense_freq_hz", c->sense_freq_hz,
                   "gives a singular harmonic-balance system for these pump settings");
    }
    if (chain)
        *chain = ch;
    if (plant)
        *plant = pl;
    mmg_msg_init(&m, msg, cap);
    return MMG_OK;
}

MMG_API int mmg_config_check(const mmg_config *cfg, char *msg, size_t cap)
{
    mmg_config full;
    int rc;
    mmg_msg m;
    mmg_msg_init(&m, msg, cap);
    if (!cfg) {
        mmg_msg_str(&m, "config pointer is NULL");
        return MMG_E_NULL;
    }
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK) {
        mmg_msg_str(&m, "struct_size = ");
        mmg_msg_int(&m, (long)cfg->struct_size);
        mmg_msg_str(&m, ": not a known mmg_config layout (use mmg_config_init)");
        return rc;
    }
    return mmg__config_validate(&full, NULL, NULL, msg, cap);
}

MMG_API int mmg_threshold(const mmg_config *cfg, double *m_th)
{
    mmg_config full;
    mmg_sense p;
    double mth;
    int rc;
    if (!cfg || !m_th)
        return MMG_E_NULL;
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK)
        return rc;
    if (!(full.sense_freq_hz > 0.0) || !(full.sense_q > 0.0) || !isfinite(full.sense_freq_hz) ||
        !isfinite(full.sense_q) || !isfinite(full.pump_freq_hz) || !(full.pump_freq_hz > 0.0) ||
        full.sense_freq_hz > 1e12 || full.sense_q > 1e12)
        return MMG_E_RANGE;
    mmg__config_sense(&full, &p);
    mth = mmg_threshold_first_order(&p);
    /* subnormal frequencies pass the checks above but overflow 4/ω0 while
     * the root underflows: inf·0 = NaN (found by fuzz/fuzz_config.c) */
    if (!isfinite(mth))
        return MMG_E_RANGE;
    *m_th = mth;
    return MMG_OK;
}
