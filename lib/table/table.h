/* Calibration-table format (docs/calibration-format.md): parsing and
 * validation in the runtime, interpolation over temperature. The writer is
 * in libmmg-cal (lib/cal/table_build.c). All multi-byte fields are
 * little-endian; doubles are IEEE-754 binary64. */
#ifndef MMG_TABLE_TABLE_H
#define MMG_TABLE_TABLE_H

#include <stddef.h>
#include <stdint.h>

#include "mmg/mmg.h"

#define MMG_TABLE_MAGIC "MMGCAL\r\n"
#define MMG_TABLE_VERSION 1u
#define MMG_TABLE_HEADER_BYTES 128u
#define MMG_TABLE_POINT_DOUBLES 16u
#define MMG_TABLE_POINT_BYTES (8u * MMG_TABLE_POINT_DOUBLES)
#define MMG_TABLE_MAX_POINTS 4096u

/* Per grid point, in this order (doubles): */
enum {
    MMG_TP_T = 0,      /* temperature, °C (strictly increasing) */
    MMG_TP_F0 = 1,     /* sense frequency, Hz */
    MMG_TP_Q = 2,      /* quality factor */
    MMG_TP_M = 3,      /* pump depth */
    MMG_TP_PHIP = 4,   /* pump phase, rad */
    MMG_TP_SCALE = 5,  /* scale factor, output units per rad/s */
    MMG_TP_DCR = 6,    /* dc_r re, im (z per unit F_r) */
    MMG_TP_BEATR = 8,  /* beat_r re, im */
    MMG_TP_DCQ = 10,   /* dc_q re, im */
    MMG_TP_BEATQ = 12, /* beat_q re, im */
    MMG_TP_FLOQ = 14,  /* largest Floquet multiplier modulus */
    MMG_TP_MTH = 15    /* first-order threshold m_th */
};

/* The configuration a table was built for (header fields). */
typedef struct mmg_table_config {
    double sample_rate_hz, drive_freq_hz, drive_phase_rad, pump_freq_hz;
} mmg_table_config;

/* A validated table, referencing the caller's bytes (not copied). */
typedef struct mmg_table_view {
    const unsigned char *blob;
    size_t len;
    uint32_t npoints;
    int loaded;
    mmg_table_config built_for;
} mmg_table_view;

/* Read a little-endian double / u32 from bytes. */
double mmg_table_get_f64(const unsigned char *p);
uint32_t mmg_table_get_u32(const unsigned char *p);

/* Standard CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320). */
uint32_t mmg_crc32(const unsigned char *p, size_t n);

/* Validate a blob. Returns MMG_OK or MMG_E_CAL_*; on success fills v. */
int mmg_table_parse(const void *blob, size_t len, mmg_table_view *v);

/* Value of field `field` of point i. */
double mmg_table_point(const mmg_table_view *v, uint32_t i, int field);

/* Interpolate the physical parameters (f0, Q, m, φp, scale) at t: cubic
 * Hermite with slopes of the local 4-point cubic (exact for cubic curves;
 * quadratic/linear on 3/2-point tables). Returns MMG_OK or
 * MMG_E_TEMPERATURE outside [T_first, T_last]. */
int mmg_table_interp(const mmg_table_view *v, double t, double out[5]);

#endif
