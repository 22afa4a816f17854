/* Calibration-table writer and decoder (docs/calibration-format.md). */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "mmg/cal.h"
#include "table/table.h"

#define TWO_PI 6.283185307179586476925286766559

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xffu);
    p[1] = (unsigned char)((v >> 8) & 0xffu);
    p[2] = (unsigned char)((v >> 16) & 0xffu);
    p[3] = (unsigned char)((v >> 24) & 0xffu);
}

static void put_f64(unsigned char *p, double d)
{
    uint64_t u;
    int i;
    memcpy(&u, &d, sizeof(u));
    for (i = 0; i < 8; i++) {
        p[i] = (unsigned char)(u & 0xffu);
        u >>= 8;
    }
}

static double poly(const double c[4], double x) { return c[0] + x * (c[1] + x * (c[2] + x * c[3])); }

#define MODEL_SIZE_V0 sizeof(mmg_cal_model)

MMG_API int mmg_cal_model_init(const mmg_config *cfg, mmg_cal_model *model)
{
    mmg_config full;
    int rc;
    if (!cfg || !model)
        return MMG_E_NULL;
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK)
        return rc;
    memset(model, 0, sizeof(*model));
    model->struct_size = sizeof(*model);
    model->t_ref = 25.0;
    model->f0_hz[0] = full.sense_freq_hz;
    model->q[0] = full.sense_q;
    model->pump_depth[0] = full.pump_depth;
    model->pump_phase_rad[0] = full.pump_phase_rad;
    model->scale[0] = full.scale_factor;
    model->t_min = -40.0;
    model->t_max = 85.0;
    model->grid = 2;
    return MMG_OK;
}

MMG_API size_t mmg_cal_table_size(unsigned points)
{
    if (points < 2 || points > MMG_TABLE_MAX_POINTS)
        return 0;
    return MMG_TABLE_HEADER_BYTES + (size_t)points * MMG_TABLE_POINT_BYTES + 4u;
}

/* model values at grid point i: t, f0, Q, m, φp, scale */
static int model_point(const mmg_cal_model *m, unsigned i, double v[6])
{
    if (m->npoints) {
        v[0] = m->t_pts[i];
        v[1] = m->f0_pts[i];
        v[2] = m->q_pts[i];
        v[3] = m->m_pts[i];
        v[4] = m->phase_pts[i];
        v[5] = m->scale_pts[i];
    } else {
        double t = m->t_min + (m->t_max - m->t_min) * (double)i / (double)(m->grid - 1);
        double dt;
        if (i == m->grid - 1)
            t = m->t_max;
        dt = t - m->t_ref;
        v[0] = t;
        v[1] = poly(m->f0_hz, dt);
        v[2] = poly(m->q, dt);
        v[3] = poly(m->pump_depth, dt);
        v[4] = poly(m->pump_phase_rad, dt);
        v[5] = poly(m->scale, dt);
    }
    return 0;
}

MMG_API int mmg_cal_table_build(const mmg_config *cfg, const mmg_cal_model *model, void *buf,
                                size_t cap, size_t *len)
{
    mmg_config full;
    unsigned np, i;
    size_t need;
    unsigned char *b = (unsigned char *)buf;
    int rc;

    if (!cfg || !model || !len)
        return MMG_E_NULL;
    if (model->struct_size != MODEL_SIZE_V0)
        return MMG_E_STRUCT_SIZE;
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK)
        return rc;
    rc = mmg__config_validate(&full, NULL, NULL, NULL, 0);
    if (rc != MMG_OK)
        return rc;
    if (model->npoints) {
        if (model->npoints < 2 || model->npoints > MMG_TABLE_MAX_POINTS || !model->t_pts ||
            !model->f0_pts || !model->q_pts || !model->m_pts || !model->phase_pts ||
            !model->scale_pts)
            return model->npoints < 2 || model->npoints > MMG_TABLE_MAX_POINTS ? MMG_E_CONFIG
                                                                              : MMG_E_NULL;
        np = model->npoints;
    } else {
        if (!(model->grid >= 2 && model->grid <= MMG_TABLE_MAX_POINTS) || !isfinite(model->t_min) ||
            !isfinite(model->t_max) || !(model->t_max > model->t_min))
            return MMG_E_CONFIG;
        np = model->grid;
    }
    if (!isfinite(model->t_ref))
        return MMG_E_CONFIG;
    need = mmg_cal_table_size(np);
    *len = need;
    if (!buf)
        return MMG_OK;
    if (cap < need)
        return MMG_E_BUFFER;
    memset(b, 0, need);
    memcpy(b, MMG_TABLE_MAGIC, 8);
    put_u32(b + 8, MMG_TABLE_VERSION);
    put_u32(b + 12, MMG_TABLE_HEADER_BYTES);
    put_u32(b + 16, (uint32_t)need);
    put_u32(b + 20, np);
    put_u32(b + 24, MMG_TABLE_POINT_BYTES);
    put_u32(b + 28, 0);
    put_f64(b + 32, full.sample_rate_hz);
    put_f64(b + 40, full.drive_freq_hz);
    put_f64(b + 48, full.drive_phase_rad);
    put_f64(b + 56, full.pump_freq_hz);
    put_f64(b + 64, model->t_ref);
    for (i = 0; i < np; i++) {
        double v[6];
        mmg_config c = full;
        mmg_plant pl;
        unsigned char *pt = b + MMG_TABLE_HEADER_BYTES + (size_t)i * MMG_TABLE_POINT_BYTES;
        int k;
        model_point(model, i, v);
        for (k = 0; k < 6; k++)
            if (!isfinite(v[k]))
                return MMG_E_CONFIG;
        if (i > 0 && !(v[0] > (model->npoints ? model->t_pts[i - 1] : -HUGE_VAL)))
            return MMG_E_CONFIG;
        c.sense_freq_hz = v[1];
        c.sense_q = v[2];
        c.pump_depth = v[3];
        c.pump_phase_rad = v[4];
        c.scale_factor = v[5];
        rc = mmg__config_validate(&c, NULL, &pl, NULL, 0);
        if (rc != MMG_OK)
            return rc;
        put_f64(pt + 8 * MMG_TP_T, v[0]);
        put_f64(pt + 8 * MMG_TP_F0, v[1]);
        put_f64(pt + 8 * MMG_TP_Q, v[2]);
        put_f64(pt + 8 * MMG_TP_M, v[3]);
        put_f64(pt + 8 * MMG_TP_PHIP, v[4]);
        put_f64(pt + 8 * MMG_TP_SCALE, v[5]);
        {
            mmg_cplx u[4];
            int q;
            mmg_plant_unit_response(&pl, u);
            for (q = 0; q < 4; q++) {
                put_f64(pt + 8 * (MMG_TP_DCR + 2 * q), u[q].re);
                put_f64(pt + 8 * (MMG_TP_DCR + 2 * q) + 8, u[q].im);
            }
        }
        put_f64(pt + 8 * MMG_TP_FLOQ, pl.floquet_max);
        put_f64(pt + 8 * MMG_TP_MTH, pl.m_th);
    }
    put_u32(b + need - 4, mmg_crc32(b, need - 4));
    return MMG_OK;
}

MMG_API int mmg_cal_table_check(const void *blob, size_t len, mmg_cal_table_info *info)
{
    mmg_table_view v;
    int rc;
    if (!blob)
        return MMG_E_NULL;
    if (info && info->struct_size != sizeof(*info))
        return MMG_E_STRUCT_SIZE;
    rc = mmg_table_parse(blob, len, &v);
    if (rc != MMG_OK)
        return rc;
    {
        /* the same per-point checks as mmg_load_calibration, for the
         * configuration the table says it was built for */
        mmg_config c;
        mmg_config_init(&c);
        c.sample_rate_hz = v.built_for.sample_rate_hz;
        c.drive_freq_hz = v.built_for.drive_freq_hz;
        c.drive_phase_rad = v.built_for.drive_phase_rad;
        c.pump_freq_hz = v.built_for.pump_freq_hz;
        c.method = MMG_METHOD_CENTER; /* allows pump depth 0 at a point */
        rc = mmg__table_validate_points(&c, &v);
        if (rc != MMG_OK)
            return rc;
    }
    if (info) {
        info->version = MMG_TABLE_VERSION;
        info->points = v.npoints;
        info->t_min = mmg_table_point(&v, 0, MMG_TP_T);
        info->t_max = mmg_table_point(&v, v.npoints - 1, MMG_TP_T);
        info->t_ref = mmg_table_get_f64(v.blob + 64);
        info->sample_rate_hz = v.built_for.sample_rate_hz;
        info->drive_freq_hz = v.built_for.drive_freq_hz;
        info->drive_phase_rad = v.built_for.drive_phase_rad;
        info->pump_freq_hz = v.built_for.pump_freq_hz;
    }
    return MMG_OK;
}

MMG_API int mmg_cal_table_point(const void *blob, size_t len, unsigned i, mmg_cal_point *out)
{
    mmg_table_view v;
    int rc;
    if (!blob || !out)
        return MMG_E_NULL;
    if (out->struct_size != sizeof(*out))
        return MMG_E_STRUCT_SIZE;
    rc = mmg_table_parse(blob, len, &v);
    if (rc != MMG_OK)
        return rc;
    if (i >= v.npoints)
        return MMG_E_RANGE;
    out->t_celsius = mmg_table_point(&v, i, MMG_TP_T);
    out->f0_hz = mmg_table_point(&v, i, MMG_TP_F0);
    out->q = mmg_table_point(&v, i, MMG_TP_Q);
    out->pump_depth = mmg_table_point(&v, i, MMG_TP_M);
    out->pump_phase_rad = mmg_table_point(&v, i, MMG_TP_PHIP);
    out->scale = mmg_table_point(&v, i, MMG_TP_SCALE);
    out->dc_r[0] = mmg_table_point(&v, i, MMG_TP_DCR);
    out->dc_r[1] = mmg_table_point(&v, i, MMG_TP_DCR + 1);
    out->beat_r[0] = mmg_table_point(&v, i, MMG_TP_BEATR);
    out->beat_r[1] = mmg_table_point(&v, i, MMG_TP_BEATR + 1);
    out->dc_q[0] = mmg_table_point(&v, i, MMG_TP_DCQ);
    out->dc_q[1] = mmg_table_point(&v, i, MMG_TP_DCQ + 1);
    out->beat_q[0] = mmg_table_point(&v, i, MMG_TP_BEATQ);
    out->beat_q[1] = mmg_table_point(&v, i, MMG_TP_BEATQ + 1);
    out->floquet_max = mmg_table_point(&v, i, MMG_TP_FLOQ);
    out->m_th = mmg_table_point(&v, i, MMG_TP_MTH);
    return MMG_OK;
}
