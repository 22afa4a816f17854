/* mmg_cal_table_build with a tabulated model (e.g. one mmg_cal_fit() per
 * temperature), then mmg_cal_table_check and mmg_cal_table_point to
 * inspect the result. */
#include <mmg/cal.h>
#include <mmg/mmg.h>
#include <stdio.h>

int main(void)
{
    /* fitted at three temperatures (values of a made-up device) */
    static const double t[3] = {-20.0, 25.0, 70.0};
    static const double f0[3] = {1999.10, 2000.00, 2000.90};
    static const double q[3] = {1100.0, 1000.0, 900.0};
    static const double m[3] = {0.00100, 0.00100, 0.00099};
    static const double phase[3] = {0.010, 0.000, -0.010};
    static const double scale[3] = {101.0, 100.0, 99.0};
    static unsigned char table[4096];
    mmg_config cfg;
    mmg_cal_model model;
    mmg_cal_table_info info;
    mmg_cal_point pt;
    size_t len;
    unsigned i;
    int rc;

    mmg_config_init(&cfg);
    mmg_cal_model_init(&cfg, &model);
    model.t_ref = 25.0;                 /* where the runtime starts */
    model.npoints = 3;
    model.t_pts = t;
    model.f0_pts = f0;
    model.q_pts = q;
    model.m_pts = m;
    model.phase_pts = phase;
    model.scale_pts = scale;
    printf("a table of 3 points takes %zu bytes\n", mmg_cal_table_size(3));
    rc = mmg_cal_table_build(&cfg, &model, table, sizeof table, &len);
    if (rc != MMG_OK) {
        printf("mmg_cal_table_build: %s\n", mmg_strerror(rc));
        return 1;
    }

    info.struct_size = sizeof info;
    if (mmg_cal_table_check(table, len, &info) != MMG_OK)
        return 1;
    printf("version %u, %u points over [%g, %g] degC, reference %g degC, for f_s %g Hz\n",
           info.version, info.points, info.t_min, info.t_max, info.t_ref, info.sample_rate_hz);
    pt.struct_size = sizeof pt;
    for (i = 0; i < info.points; i++) {
        if (mmg_cal_table_point(table, len, i, &pt) != MMG_OK)
            return 1;
        printf("  %6.1f degC: f0 %.2f Hz, Q %.0f, |Floquet| %.6f, m_th %.6f\n", pt.t_celsius,
               pt.f0_hz, pt.q, pt.floquet_max, pt.m_th);
    }

    /* one flipped bit: the CRC catches it */
    table[len / 2] ^= 0x10;
    rc = mmg_cal_table_check(table, len, &info);
    printf("corrupted: %s\n", mmg_strerror(rc));
    return rc == MMG_E_CAL_CRC ? 0 : 1;
}
