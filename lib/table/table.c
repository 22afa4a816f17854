#include "table/table.h"

#include <math.h>
#include <string.h>

double mmg_table_get_f64(const unsigned char *p)
{
    uint64_t u = 0;
    double d;
    int i;
    for (i = 7; i >= 0; i--)
        u = (u << 8) | p[i];
    memcpy(&d, &u, sizeof(d));
    return d;
}

uint32_t mmg_table_get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

uint32_t mmg_crc32(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

double mmg_table_point(const mmg_table_view *v, uint32_t i, int field)
{
    return mmg_table_get_f64(v->blob + MMG_TABLE_HEADER_BYTES + (size_t)i * MMG_TABLE_POINT_BYTES +
                             8u * (size_t)field);
}

int mmg_table_parse(const void *blob, size_t len, mmg_table_view *v)
{
    const unsigned char *b = (const unsigned char *)blob;
    uint32_t np, total, i;
    size_t k;

    if (!blob)
        return MMG_E_NULL;
    if (len < 12)
        return MMG_E_CAL_TRUNCATED;
    if (memcmp(b, MMG_TABLE_MAGIC, 8) != 0)
        return MMG_E_CAL_MAGIC;
    if (mmg_table_get_u32(b + 8) != MMG_TABLE_VERSION)
        return MMG_E_CAL_VERSION;
    if (len < MMG_TABLE_HEADER_BYTES + 4u)
        return MMG_E_CAL_TRUNCATED;
    total = mmg_table_get_u32(b + 16);
    np = mmg_table_get_u32(b + 20);
    if (len < total)
        return MMG_E_CAL_TRUNCATED;
    if (mmg_table_get_u32(b + 12) != MMG_TABLE_HEADER_BYTES ||
        mmg_table_get_u32(b + 24) != MMG_TABLE_POINT_BYTES || np < 2 ||
        np > MMG_TABLE_MAX_POINTS ||
        total != MMG_TABLE_HEADER_BYTES + np * MMG_TABLE_POINT_BYTES + 4u || len != total)
        return MMG_E_CAL_FIELD;
    if (mmg_crc32(b, total - 4u) != mmg_table_get_u32(b + total - 4u))
        return MMG_E_CAL_CRC;
    /* flags and reserved bytes must be zero: room for later versions */
    if (mmg_table_get_u32(b + 28) != 0)
        return MMG_E_CAL_FIELD;
    for (k = 72; k < MMG_TABLE_HEADER_BYTES; k++)
        if (b[k] != 0)
            return MMG_E_CAL_FIELD;

    memset(v, 0, sizeof(*v));
    v->blob = b;
    v->len = len;
    v->npoints = np;
    v->built_for.sample_rate_hz = mmg_table_get_f64(b + 32);
    v->built_for.drive_freq_hz = mmg_table_get_f64(b + 40);
    v->built_for.drive_phase_rad = mmg_table_get_f64(b + 48);
    v->built_for.pump_freq_hz = mmg_table_get_f64(b + 56);
    /* the ranges mmg_config_check applies to these fields */
    if (!(v->built_for.sample_rate_hz > 0.0 && v->built_for.sample_rate_hz <= 1e9) ||
        !(v->built_for.drive_freq_hz > 0.0 &&
          4.0 * v->built_for.drive_freq_hz <= v->built_for.sample_rate_hz) ||
        !(fabs(v->built_for.drive_phase_rad) <= 1e3) || !(v->built_for.pump_freq_hz > 0.0) ||
        !isfinite(mmg_table_get_f64(b + 64)))
        return MMG_E_CAL_FIELD;
    for (i = 0; i < np; i++) {
        int f;
        for (f = 0; f < (int)MMG_TABLE_POINT_DOUBLES; f++)
            if (!isfinite(mmg_table_point(v, i, f)))
                return MMG_E_CAL_FIELD;
        if (i > 0 && !(mmg_table_point(v, i, MMG_TP_T) > mmg_table_point(v, i - 1, MMG_TP_T)))
            return MMG_E_CAL_FIELD;
        if (!(mmg_table_point(v, i, MMG_TP_F0) > 0.0) ||
            !(mmg_table_point(v, i, MMG_TP_Q) >= 1.0 && mmg_table_point(v, i, MMG_TP_Q) <= 1e9) ||
            !(mmg_table_point(v, i, MMG_TP_M) >= 0.0) ||
            !(fabs(mmg_table_point(v, i, MMG_TP_PHIP)) <= 1e3) ||
            !(fabs(mmg_table_point(v, i, MMG_TP_SCALE)) >= 1e-30 &&
              fabs(mmg_table_point(v, i, MMG_TP_SCALE)) <= 1e30) ||
            !(mmg_table_point(v, i, MMG_TP_FLOQ) >= 0.0) ||
            !(mmg_table_point(v, i, MMG_TP_MTH) > 0.0))
            return MMG_E_CAL_FIELD;
    }
    return MMG_OK;
}

/* Slope at grid point i: derivative of the Lagrange polynomial through the
 * nearest 4 grid points (cubic; 3 or 2 points on tiny tables). With exact
 * slopes for cubics, the Hermite interpolant below reproduces any cubic
 * parameter curve exactly on any grid; the error is O(h^4) times the
 * fourth derivative. */
static double slope(const mmg_table_view *v, uint32_t i, int field)
{
    uint32_t n = v->npoints, w = n >= 4 ? 4 : n, a, j, k;
    double x = mmg_table_point(v, i, MMG_TP_T), d = 0.0;
    a = i >= 1 ? i - 1 : 0;
    if (a + w > n)
        a = n - w;
    for (j = a; j < a + w; j++) {
        /* derivative of the Lagrange basis l_j at x */
        double xj = mmg_table_point(v, j, MMG_TP_T), den = 1.0, num = 0.0;
        uint32_t m;
        for (k = a; k < a + w; k++)
            if (k != j)
                den *= xj - mmg_table_point(v, k, MMG_TP_T);
        for (m = a; m < a + w; m++) {
            double prod = 1.0;
            if (m == j)
                continue;
            for (k = a; k < a + w; k++)
                if (k != j && k != m)
                    prod *= x - mmg_table_point(v, k, MMG_TP_T);
            num += prod;
        }
        d += mmg_table_point(v, j, field) * num / den;
    }
    return d;
}

int mmg_table_interp(const mmg_table_view *v, double t, double out[5])
{
    static const int fields[5] = {MMG_TP_F0, MMG_TP_Q, MMG_TP_M, MMG_TP_PHIP, MMG_TP_SCALE};
    uint32_t lo = 0, hi = v->npoints - 1;
    double t0, t1, h, s, h00, h10, h01, h11;
    int k;
    if (!(t >= mmg_table_point(v, 0, MMG_TP_T)) || !(t <= mmg_table_point(v, hi, MMG_TP_T)))
        return MMG_E_TEMPERATURE;
    while (hi - lo > 1) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (mmg_table_point(v, mid, MMG_TP_T) <= t)
            lo = mid;
        else
            hi = mid;
    }
    t0 = mmg_table_point(v, lo, MMG_TP_T);
    t1 = mmg_table_point(v, hi, MMG_TP_T);
    h = t1 - t0;
    s = (t - t0) / h;
    h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
    h10 = s * (1.0 - s) * (1.0 - s);
    h01 = s * s * (3.0 - 2.0 * s);
    h11 = s * s * (s - 1.0);
    for (k = 0; k < 5; k++) {
        int f = fields[k];
        out[k] = h00 * mmg_table_point(v, lo, f) + h10 * h * slope(v, lo, f) +
                 h01 * mmg_table_point(v, hi, f) + h11 * h * slope(v, hi, f);
    }
    return MMG_OK;
}
