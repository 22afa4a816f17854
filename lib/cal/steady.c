/* mmg_cal_steady: the exact response and Floquet stability of eq. (7). */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "mmg/cal.h"
#include "model/floquet.h"
#include "model/plant.h"

#define SIZE_V0 (offsetof(mmg_cal_response, floquet_max) + sizeof(double))

static void put(double *d, mmg_cplx z)
{
    d[0] = z.re;
    d[1] = z.im;
}

MMG_API int mmg_cal_steady(const mmg_config *cfg, mmg_cal_response *out)
{
    mmg_cal_response r;
    mmg_config full;
    mmg_plant pl;
    mmg_sense p;
    mmg_floquet fl;
    size_t n;
    fl.steps = 0;
    int rc, j;

    if (!cfg || !out)
        return MMG_E_NULL;
    n = out->struct_size;
    if (n != SIZE_V0 && n != sizeof(mmg_cal_response))
        return MMG_E_STRUCT_SIZE;
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK)
        return rc;
    memset(&r, 0, sizeof(r));
    r.struct_size = n;
    rc = mmg__config_validate_fl(&full, NULL, &pl, &fl, NULL, 0);
    mmg__config_sense(&full, &p);
    r.m_th = mmg_threshold_first_order(&p);
    if (rc == MMG_E_THRESHOLD) {
        /* reported, not accepted: the multiplier says how unstable */
        double nan = (double)NAN;
        if (fl.steps == 0 && mmg_floquet_compute(&p, &fl) != 0)
            return MMG_E_NUMERIC;
        r.floquet_max = fl.mu_max;
        for (j = 0; j < 2; j++) {
            r.multipliers[j][0] = fl.mu[j].re;
            r.multipliers[j][1] = fl.mu[j].im;
        }
        r.dc_r[0] = r.dc_r[1] = r.beat_r[0] = r.beat_r[1] = nan;
        r.dc_q[0] = r.dc_q[1] = r.beat_q[0] = r.beat_q[1] = nan;
        r.stable = 0;
        memcpy(out, &r, n);
        return MMG_E_THRESHOLD;
    }
    if (rc != MMG_OK)
        return rc;
    {
        mmg_cplx u[4];
        mmg_plant_unit_response(&pl, u);
        put(r.dc_r, u[0]);
        put(r.beat_r, u[1]);
        put(r.dc_q, u[2]);
        put(r.beat_q, u[3]);
    }
    r.floquet_max = pl.floquet_max;
    r.harmonics = pl.harmonics;
    r.stable = 1;
    r.forcing_per_rate = pl.forcing_per_rate;
    for (j = 0; j < 2; j++) {
        r.multipliers[j][0] = fl.mu[j].re;
        r.multipliers[j][1] = fl.mu[j].im;
    }
    memcpy(out, &r, n);
    return MMG_OK;
}
