/* mmg_cal_steady: the exact steady state of eq. (7) (Hill's method) and its
 * Floquet stability. z = D + B·e^{iΔt} per unit forcing; times
 * forcing_per_rate it is per rad/s of rate. */
#include <math.h>
#include <mmg/cal.h>
#include <mmg/mmg.h>
#include <stdio.h>

int main(void)
{
    mmg_config cfg;
    mmg_cal_response r;
    double k, rate;
    int rc;

    mmg_config_init(&cfg);
    r.struct_size = sizeof r;
    if (mmg_cal_steady(&cfg, &r) != MMG_OK)
        return 1;
    k = r.forcing_per_rate;
    printf("stable %d: |Floquet multiplier| %.6f, m_th %.6f, %d harmonics\n", r.stable,
           r.floquet_max, r.m_th, r.harmonics);
    printf("per rad/s of rate: g_dc %.4f%+.4fi, g_beat %.4f%+.4fi output units\n",
           k * r.dc_r[0], k * r.dc_r[1], k * r.beat_r[0], k * r.beat_r[1]);

    /* the Earth rate at heading 30°: Φ̇y = −ω_E cos L sin ψ */
    rate = -7.2921150e-5 * cos(cfg.latitude_rad) * sin(30.0 * 3.14159265358979 / 180.0);
    printf("heading 30 deg: D = %.4e%+.4ei, |B| = %.4e output units\n", k * r.dc_r[0] * rate,
           k * r.dc_r[1] * rate, k * hypot(r.beat_r[0], r.beat_r[1]) * fabs(rate));

    /* above the parametric threshold: reported, not refused */
    cfg.pump_depth = 1.1 * r.m_th;
    rc = mmg_cal_steady(&cfg, &r);
    printf("pump depth 1.1 m_th: %s, stable %d, |multiplier| %.6f\n", mmg_strerror(rc), r.stable,
           r.floquet_max);
    return rc == MMG_E_THRESHOLD && !r.stable && r.floquet_max > 1.0 ? 0 : 1;
}
