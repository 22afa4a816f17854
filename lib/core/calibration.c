/* mmg_load_calibration / mmg_set_temperature: the plant model from a
 * calibration table instead of the configured sense parameters. */
#include <math.h>
#include <string.h>

#include "core/internal.h"

#define PI 3.14159265358979323846
/* The temperature rate for the drift correction is the slope over at least
 * this long a span of sample-clock time (updates closer together would
 * turn reading noise into a noisy rate). */
#define TDOT_SPAN_S 1.0

static int same(double a, double b) { return fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b)); }

static void sense_from(const mmg_config *c, const double par[5], mmg_sense *p)
{
    p->w0 = 2.0 * PI * par[0];
    p->a = p->w0 / (2.0 * par[1]);
    p->m = par[2];
    p->phi_p = par[3];
    p->wd = 2.0 * PI * c->drive_freq_hz;
    p->wm = 2.0 * PI * c->pump_freq_hz;
}

static int close_c(mmg_cplx a, double re, double im)
{
    double d = hypot(a.re - re, a.im - im), s = hypot(re, im);
    return d <= 1e-9 * s;
}

/* Plant at temperature t from a parsed table; checks stability and the
 * configured limits (sense frequency range). */
static int plant_at(const mmg_config *c, const mmg_table_view *v, double t, mmg_plant *pl)
{
    double par[5];
    mmg_sense p;
    int rc = mmg_table_interp(v, t, par);
    if (rc != MMG_OK)
        return rc;
    /* the same limits mmg_config_check applies to the sense fields */
    if (!(par[0] >= 0.5 * c->drive_freq_hz && par[0] <= 1.5 * c->drive_freq_hz) ||
        !(par[1] >= 1.0 && par[1] <= 1e9) || !(par[2] >= 0.0) ||
        (c->method == MMG_METHOD_MODEL && !(par[2] > 0.0)) || !(fabs(par[3]) <= 1e3) ||
        !(fabs(par[4]) >= 1e-30 && fabs(par[4]) <= 1e30))
        return MMG_E_CAL_FIELD;
    sense_from(c, par, &p);
    if (!(par[2] < mmg_threshold_first_order(&p)))
        return MMG_E_THRESHOLD;
    rc = mmg_plant_build(&p, c->drive_phase_rad, par[4], pl);
    if (rc == -2)
        return MMG_E_THRESHOLD;
    return rc == 0 ? MMG_OK : MMG_E_CAL_FIELD;
}

int mmg__table_validate_points(const mmg_config *c, const mmg_table_view *v)
{
    uint32_t i;
    for (i = 0; i < v->npoints; i++) {
        mmg_plant pi;
        mmg_cplx u[4];
        int q, rc = plant_at(c, v, mmg_table_point(v, i, MMG_TP_T), &pi);
        if (rc != MMG_OK)
            return rc;
        mmg_plant_unit_response(&pi, u);
        for (q = 0; q < 4; q++)
            if (!close_c(u[q], mmg_table_point(v, i, MMG_TP_DCR + 2 * q),
                         mmg_table_point(v, i, MMG_TP_DCR + 2 * q + 1)))
                return MMG_E_CAL_FIELD;
        if (!(fabs(pi.floquet_max - mmg_table_point(v, i, MMG_TP_FLOQ)) <= 1e-6) ||
            !(fabs(pi.m_th - mmg_table_point(v, i, MMG_TP_MTH)) <= 1e-12 * pi.m_th))
            return MMG_E_CAL_FIELD;
    }
    return MMG_OK;
}

MMG_API int mmg_load_calibration(mmg *h, const void *blob, size_t len)
{
    mmg_table_view v;
    mmg_plant pl;
    double t_ref;
    int rc;

    if (!h || !blob)
        return MMG_E_NULL;
    rc = mmg_table_parse(blob, len, &v);
    if (rc != MMG_OK)
        return rc;
    if (!same(v.built_for.sample_rate_hz, h->cfg.sample_rate_hz) ||
        !same(v.built_for.drive_freq_hz, h->cfg.drive_freq_hz) ||
        !(fabs(v.built_for.drive_phase_rad - h->cfg.drive_phase_rad) <= 1e-12) ||
        !same(v.built_for.pump_freq_hz, h->cfg.pump_freq_hz))
        return MMG_E_CAL_MISMATCH;
    /* a table for another model (or a corrupt one with a valid CRC) is
     * refused. Its stored responses were computed for its own header
     * frequencies, which may differ from ours within the tolerance above:
     * check them against those, exactly as mmg_cal_table_check does
     * (checked against ours, a table built for a pump frequency 1e-14
     * away was reported as corrupt, MMG_E_CAL_FIELD, not as
     * MMG_E_CAL_MISMATCH, and check and load disagreed; fuzz/fuzz_table.c) */
    {
        mmg_config tc = h->cfg;
        tc.sample_rate_hz = v.built_for.sample_rate_hz;
        tc.drive_freq_hz = v.built_for.drive_freq_hz;
        tc.drive_phase_rad = v.built_for.drive_phase_rad;
        tc.pump_freq_hz = v.built_for.pump_freq_hz;
        rc = mmg__table_validate_points(&tc, &v);
        if (rc != MMG_OK)
            return rc;
    }
    t_ref = mmg_table_get_f64(v.blob + 64);
    rc = plant_at(&h->cfg, &v, t_ref, &pl);
    if (rc == MMG_E_TEMPERATURE)
        return MMG_E_CAL_FIELD; /* reference temperature outside its own axis */
    if (rc != MMG_OK)
        return rc;
    v.loaded = 1;
    h->table = v;
    h->temperature = t_ref;
    mmg__handle_set_plant(h, &pl);
    return MMG_OK;
}

/* A drifting plant's response lags its quasi-static value (first order in
 * dT/dt, model/hill.h): correct the gains with the table's slope. */
static int drift_correct(const mmg_config *c, const mmg_table_view *v, double t, double tdot,
                         mmg_plant *pl)
{
    double lo = t - 0.005, hi = t + 0.005, par[5];
    double t0 = mmg_table_point(v, 0, MMG_TP_T), t1 = mmg_table_point(v, v->npoints - 1, MMG_TP_T);
    mmg_sense plo, phi;
    double klo, khi;
    if (tdot == 0.0)
        return MMG_OK;
    if (lo < t0)
        lo = t0;
    if (hi > t1)
        hi = t1;
    if (mmg_table_interp(v, lo, par) != MMG_OK)
        return MMG_E_TEMPERATURE;
    sense_from(c, par, &plo);
    klo = mmg_plant_forcing(&plo, par[4]);
    if (mmg_table_interp(v, hi, par) != MMG_OK)
        return MMG_E_TEMPERATURE;
    sense_from(c, par, &phi);
    khi = mmg_plant_forcing(&phi, par[4]);
    return mmg_plant_drift(pl, &plo, klo, &phi, khi, hi - lo, tdot) == 0 ? MMG_OK : MMG_E_NUMERIC;
}

MMG_API int mmg_set_temperature(mmg *h, double t_celsius)
{
    mmg_plant pl;
    double now, tdot;
    int rc;
    if (!h)
        return MMG_E_NULL;
    if (!isfinite(t_celsius))
        return MMG_E_RANGE;
    if (!h->table.loaded)
        return MMG_E_NO_CALIBRATION;
    rc = plant_at(&h->cfg, &h->table, t_celsius, &pl);
    if (rc != MMG_OK)
        return rc;
    now = (double)h->samples / h->cfg.sample_rate_hz;
    tdot = h->tdot;
    if (h->t_anchored && now - h->t_anchor_s >= TDOT_SPAN_S)
        tdot = (t_celsius - h->t_anchor_c) / (now - h->t_anchor_s);
    rc = drift_correct(&h->cfg, &h->table, t_celsius, tdot, &pl);
    if (rc != MMG_OK)
        return rc;
    if (!h->t_anchored || now - h->t_anchor_s >= TDOT_SPAN_S) {
        h->t_anchor_c = t_celsius;
        h->t_anchor_s = now;
        h->t_anchored = 1;
    }
    h->tdot = tdot;
    h->temperature = t_celsius;
    mmg__handle_set_plant(h, &pl);
    return MMG_OK;
}
