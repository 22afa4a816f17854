/**
 * @file cal.h
 * @brief libmmg-cal: exact steady state and stability of eq. (7), and
 *        calibration tables for the runtime (`pkg-config mmg-cal`).
 *
 * Offline module: functions here may allocate and may take milliseconds.
 * They never print, exit or abort. Thread-safe (no shared state).
 */
#ifndef MMG_CAL_H
#define MMG_CAL_H

#include <stddef.h>

#include "mmg/mmg.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @brief Exact response of eq. (7), filled by mmg_cal_steady().
 *
 * For unit in-phase forcing (F_r = 1, i.e. sin(Ωt + φ_d)) and unit
 * quadrature forcing (F_q = 1, cos(Ωt + φ_d)), in output units/s², the
 * demodulated output z = 2·α·e^{−i(Ωt + φ_d)} (low-frequency part, sample
 * clock t = n/f_s, before any runtime filter) is z = D + B·e^{iΔt},
 * Δ = ω_m − 2Ω. Pairs are (re, im).
 */
typedef struct mmg_cal_response {
    /** sizeof(mmg_cal_response) as the caller knows it. */
    size_t struct_size;
    double dc_r[2];   /**< D for F_r = 1, output units per (output units/s²), i.e. s² */
    double beat_r[2]; /**< B for F_r = 1, s² */
    double dc_q[2];   /**< D for F_q = 1, s² */
    double beat_q[2]; /**< B for F_q = 1, s² */
    /** Largest Floquet multiplier modulus of the homogeneous eq. (7) over one pump period (< 1: stable). */
    double floquet_max;
    /** First-order parametric threshold m_th = (4/ω0)·√(a² + (ω_m/2 − ω0)²). */
    double m_th;
    /** Harmonics ±K kept by Hill's method (grown until the next term is below 1e-16 relative). */
    int harmonics;
    /** 1 if the configuration is stable (floquet_max < 1 and pump_depth < m_th). */
    int stable;
    /** The two Floquet multipliers (re, im), eigenvalues of the monodromy matrix. */
    double multipliers[2][2];
    /** Forcing per rad/s of rate: scale_factor·|ω0² − Ω² + 2iaΩ|, output units/s² per rad/s. */
    double forcing_per_rate;
} mmg_cal_response;

/**
 * @brief Exact steady state (Hill's method) and Floquet stability of eq. (7).
 *
 * Unlike the runtime, a configuration above the parametric threshold is not
 * an error here: it is reported (stable = 0, #MMG_E_THRESHOLD returned) with
 * floquet_max and m_th filled, and the response fields set to NaN.
 * @param[in]  cfg  configuration (sense, pump, drive and scale fields are used).
 * @param[out] out  result; the caller sets out->struct_size.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_CONFIG for invalid
 *         fields; #MMG_E_THRESHOLD when unstable (out filled as described);
 *         #MMG_E_NUMERIC if Hill's system cannot be solved.
 * @par Thread safety
 * Thread-safe: no shared state (reads cfg, writes out); concurrent calls are fine.
 * @par Example
 * docs/examples/cal_steady.c
 */
MMG_API int mmg_cal_steady(const mmg_config *cfg, mmg_cal_response *out);

/**
 * @brief Temperature model of the sense axis for mmg_cal_table_build().
 *
 * Either polynomials in (T − t_ref) (npoints = 0), evaluated on a uniform
 * grid of `grid` points over [t_min, t_max], or tabulated points (npoints ≥ 2,
 * strictly increasing t), each of which becomes a grid point.
 */
typedef struct mmg_cal_model {
    /** sizeof(mmg_cal_model) as the caller knows it. */
    size_t struct_size;
    /** Reference temperature, °C: polynomial origin, and the temperature the runtime starts at. */
    double t_ref;
    /** Polynomial coefficients c0 + c1·dT + c2·dT² + c3·dT³ of the sense frequency, Hz. */
    double f0_hz[4];
    /** ... of the quality factor. */
    double q[4];
    /** ... of the pump depth m. */
    double pump_depth[4];
    /** ... of the pump phase φ_p, rad. */
    double pump_phase_rad[4];
    /** ... of the scale factor, output units per rad/s. */
    double scale[4];
    /** Polynomial grid: lowest temperature, °C. */
    double t_min;
    /** Polynomial grid: highest temperature, °C (> t_min). */
    double t_max;
    /** Polynomial grid: number of points, 2 … 4096. */
    unsigned grid;
    /** Tabulated model: number of points (0 = use the polynomials). */
    unsigned npoints;
    /** Tabulated model: temperatures, °C, strictly increasing (npoints values). */
    const double *t_pts;
    /** Tabulated model: sense frequency, Hz, per point. */
    const double *f0_pts;
    /** Tabulated model: quality factor per point. */
    const double *q_pts;
    /** Tabulated model: pump depth per point. */
    const double *m_pts;
    /** Tabulated model: pump phase, rad, per point. */
    const double *phase_pts;
    /** Tabulated model: scale factor per point. */
    const double *scale_pts;
} mmg_cal_model;

/**
 * @brief Initialise a model as constant at the config's values: t_ref 25 °C,
 *        grid of 2 points over [−40, 85] °C.
 * @param[in]  cfg    configuration whose sense/pump/scale values are used.
 * @param[out] model  model to fill.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE.
 * @par Thread safety
 * Thread-safe: reads cfg, writes model only.
 * @par Example
 * docs/examples/calibration.c
 */
MMG_API int mmg_cal_model_init(const mmg_config *cfg, mmg_cal_model *model);

/**
 * @brief Bytes of a table with this many grid points.
 * @param[in] points  grid points, 2 … 4096.
 * @return the size, or 0 for an invalid count.
 * @par Thread safety
 * Thread-safe: no shared state; concurrent calls are fine.
 * @par Example
 * docs/examples/cal_table.c
 */
MMG_API size_t mmg_cal_table_size(unsigned points);

/**
 * @brief Build a calibration table (docs/calibration-format.md).
 *
 * At every grid point the model is evaluated, eq. (7) is solved exactly
 * (Hill) and its Floquet multiplier computed; an unstable point is refused.
 * @param[in]  cfg    the runtime configuration the table is for.
 * @param[in]  model  temperature model.
 * @param[out] buf    output buffer (may be NULL to query the size).
 * @param[in]  cap    size of buf in bytes.
 * @param[out] len    receives the table size in bytes.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_CONFIG (invalid
 *         config or model, e.g. non-increasing t); #MMG_E_THRESHOLD (a grid
 *         point is unstable); #MMG_E_BUFFER (cap too small; *len still set).
 * @par Thread safety
 * Thread-safe: reads cfg and model (and its point arrays), writes buf and len only;
 * concurrent builds are fine.
 * @par Example
 * docs/examples/cal_table.c and docs/examples/calibration.c
 */
MMG_API int mmg_cal_table_build(const mmg_config *cfg, const mmg_cal_model *model, void *buf,
                                size_t cap, size_t *len);

/**
 * @brief One grid point of a table, decoded.
 */
typedef struct mmg_cal_point {
    /** sizeof(mmg_cal_point) as the caller knows it. */
    size_t struct_size;
    double t_celsius;     /**< temperature, °C */
    double f0_hz;         /**< sense frequency, Hz */
    double q;             /**< quality factor */
    double pump_depth;    /**< pump depth */
    double pump_phase_rad;/**< pump phase, rad */
    double scale;         /**< scale factor */
    double dc_r[2];       /**< as mmg_cal_response */
    double beat_r[2];     /**< as mmg_cal_response */
    double dc_q[2];       /**< as mmg_cal_response */
    double beat_q[2];     /**< as mmg_cal_response */
    double floquet_max;   /**< largest Floquet multiplier modulus */
    double m_th;          /**< first-order threshold */
} mmg_cal_point;

/**
 * @brief Summary of a table.
 */
typedef struct mmg_cal_table_info {
    /** sizeof(mmg_cal_table_info) as the caller knows it. */
    size_t struct_size;
    unsigned version;        /**< format version */
    unsigned points;         /**< grid points */
    double t_min;            /**< lowest temperature of the axis, °C */
    double t_max;            /**< highest temperature of the axis, °C */
    double t_ref;            /**< reference (start) temperature, °C */
    double sample_rate_hz;   /**< configuration the table was built for */
    double drive_freq_hz;    /**< ... */
    double drive_phase_rad;  /**< ... */
    double pump_freq_hz;     /**< ... */
} mmg_cal_table_info;

/**
 * @brief Validate a table (format, CRC, every field) and summarise it.
 * @param[in]  blob  table bytes.
 * @param[in]  len   length in bytes.
 * @param[out] info  summary; the caller sets info->struct_size (may be NULL).
 * @return #MMG_OK or the distinct `MMG_E_CAL_*` code mmg_load_calibration() would give.
 * @par Thread safety
 * Thread-safe: reads blob only; several threads may check the same table at once.
 * @par Example
 * docs/examples/cal_table.c
 */
MMG_API int mmg_cal_table_check(const void *blob, size_t len, mmg_cal_table_info *info);

/**
 * @brief Decode grid point i of a valid table.
 * @param[in]  blob  table bytes.
 * @param[in]  len   length in bytes.
 * @param[in]  i     point index, < points.
 * @param[out] out   point; the caller sets out->struct_size.
 * @return #MMG_OK; `MMG_E_CAL_*`; #MMG_E_RANGE for i out of range; #MMG_E_NULL; #MMG_E_STRUCT_SIZE.
 * @par Thread safety
 * Thread-safe: reads blob only; several threads may decode the same table at once.
 * @par Example
 * docs/examples/cal_table.c
 */
MMG_API int mmg_cal_table_point(const void *blob, size_t len, unsigned i, mmg_cal_point *out);

/** @name Parameter identification from recordings
 *  @{ */
/** Number of plant parameters mmg_cal_fit() identifies (f0, Q, m, φ_p, scale). */
#define MMG_CAL_NPARAMS 5
/** Bit of mmg_cal_fit_result::unidentified for the sense frequency. */
#define MMG_CAL_P_F0 0x01u
/** ... for the quality factor. */
#define MMG_CAL_P_Q 0x02u
/** ... for the pump depth. */
#define MMG_CAL_P_M 0x04u
/** ... for the pump phase. */
#define MMG_CAL_P_PHASE 0x08u
/** ... for the scale factor. */
#define MMG_CAL_P_SCALE 0x10u
/** @} */

/**
 * @brief A stretch of a recording under known, constant conditions.
 */
typedef struct mmg_cal_segment {
    /** First sample of the segment (index into the run). */
    size_t first;
    /** Number of samples; the start is discarded as settling (filter and plant transients). */
    size_t count;
    /** Known sense-axis rate Φ̇y during the segment (rate table plus Earth component), rad/s. */
    double rate_rad_s;
    /** 1: pump at the configuration's depth and phase; 0: pump off (m = 0). */
    int pump_on;
} mmg_cal_segment;

/**
 * @brief One recording for mmg_cal_fit(): samples on the configuration's
 *        sample clock (sample 0 at t = 0) and its segments.
 */
typedef struct mmg_cal_run {
    /** sizeof(mmg_cal_run) as the caller knows it. */
    size_t struct_size;
    /** Samples (single precision), or NULL when samples_f64 is given. */
    const float *samples_f32;
    /** Samples (double precision), or NULL when samples_f32 is given. */
    const double *samples_f64;
    /** Number of samples. */
    size_t n;
    /** Segments (within [0, n), in any order, non-overlapping). */
    const mmg_cal_segment *segments;
    /** Number of segments, >= 1. */
    size_t nsegments;
} mmg_cal_run;

/**
 * @brief Result of mmg_cal_fit().
 */
typedef struct mmg_cal_fit_result {
    /** sizeof(mmg_cal_fit_result) as the caller knows it. */
    size_t struct_size;
    /** Estimated sense frequency, Hz. */
    double f0_hz;
    /** Estimated quality factor. */
    double q;
    /** Estimated pump depth. */
    double pump_depth;
    /** Estimated pump phase, rad. */
    double pump_phase_rad;
    /** Estimated scale factor, output units per rad/s. */
    double scale;
    /** 1-σ of (f0, Q, m, φ_p, scale), same units, inflated by √(χ²/dof) when that exceeds 1. */
    double sigma[MMG_CAL_NPARAMS];
    /** Covariance of (f0, Q, m, φ_p, scale). */
    double cov[MMG_CAL_NPARAMS][MMG_CAL_NPARAMS];
    /** Estimated quadrature, rate-equivalent rad/s. */
    double quadrature_rad_s;
    /** Estimated constant rate offset (mechanical bias plus any unknown constant rate), rad/s. */
    double bias_rad_s;
    /** Estimated drive feedthrough (re, im), output units. */
    double feedthrough[2];
    /** 1-σ of (quadrature, bias, feedthrough re, feedthrough im). */
    double nuisance_sigma[4];
    /** Weighted residual sum of squares at the solution. */
    double chi2;
    /** Degrees of freedom (real observations minus parameters). */
    unsigned dof;
    /** Reciprocal condition number of the normalized Fisher matrix (0 … 1). */
    double rcond;
    /** Levenberg–Marquardt iterations used. */
    int iterations;
    /** Bit set of `MMG_CAL_P_*`: parameters the runs cannot determine. */
    unsigned unidentified;
    /** Human-readable reason for a failure, or which experiment is missing; empty on success. */
    char message[256];
} mmg_cal_fit_result;

/**
 * @brief Identify f0, Q, m, φ_p and the scale factor from recordings.
 *
 * Stage 1 demodulates every run with the runtime's own chain and fits each
 * segment's DC and beat coefficients (with their noise). Stage 2 is a
 * Levenberg–Marquardt fit of the plant parameters with Hill's exact
 * solution as the model; quadrature, a constant rate offset and the
 * feedthrough are fitted too (linear, by variable projection). The
 * recommended runs are in docs/calibration.md: with the pump on at >= 2
 * known rates and off at >= 1 known rate, all five parameters are
 * identifiable; otherwise the call fails with MMG_E_UNIDENTIFIABLE and the
 * message names the missing experiment.
 * @param[in]  nominal  configuration of the recordings (rates, drive, pump
 *                      frequency and phases) and the starting guess for the
 *                      five parameters.
 * @param[in]  runs     recordings.
 * @param[in]  nruns    number of recordings, >= 1.
 * @param[out] out      result; the caller sets out->struct_size. Filled
 *                      (message set) also on failure.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_CONFIG (invalid
 *         nominal configuration); #MMG_E_RANGE (a non-finite sample, a segment outside its
 *         run, too short, or overlapping); #MMG_E_UNIDENTIFIABLE; #MMG_E_NO_CONVERGENCE;
 *         #MMG_E_INCONSISTENT (χ²/dof above 25: the runs disagree).
 * @par Thread safety
 * Thread-safe: reads nominal and runs (the samples are not modified and may be shared with
 * other threads), writes out; its working memory is allocated and freed inside the call.
 * @par Example
 * docs/examples/cal_fit.c
 */
MMG_API int mmg_cal_fit(const mmg_config *nominal, const mmg_cal_run *runs, size_t nruns,
                        mmg_cal_fit_result *out);

#ifdef __cplusplus
}
#endif

#endif /* MMG_CAL_H */
