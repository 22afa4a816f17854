/**
 * @file mmg.h
 * @brief libmmg runtime: raw sense samples of a parametrically excited
 *        RR-type micromechanical gyroscope in, true-north azimuth out.
 *
 * The stable C ABI of the runtime library `libmmg` (`pkg-config mmg`).
 *
 * Conventions used by every function (see docs/conventions.md):
 * - Angles are in radians, rates in rad/s, frequencies in Hz, times in s.
 * - NED frame, right-handed. Heading ψ of the body reference axis X_b is
 *   measured clockwise from true north, reported in [0, 2π).
 * - The sense (α) input axis is body Y_b. On a level base the sense-axis
 *   Earth rate is Φ̇y = −ω_E·cos L·sin(ψ + β), β the turntable angle.
 * - Sample n of the stream is taken at t_n = n / sample_rate_hz, n counted
 *   from the first sample after mmg_create() or mmg_reset().
 * - Every function returns #MMG_OK (0) or a negative `MMG_E_*` code, and a
 *   failing call changes nothing.
 *
 * Threads: the library has no global mutable state. Distinct handles may be
 * used concurrently from different threads; one handle must not be used by
 * two threads at once (mmg_get_azimuth() only reads the handle, so several
 * threads may call it concurrently while nobody writes).
 *
 * Memory: mmg_create() allocates once with malloc(); mmg_create_in() never
 * allocates. No other function allocates, prints, exits or aborts.
 */
#ifndef MMG_MMG_H
#define MMG_MMG_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#  if defined(MMG_BUILDING) && !defined(MMG_STATIC)
#    define MMG_API __declspec(dllexport)
#  elif !defined(MMG_STATIC)
#    define MMG_API __declspec(dllimport)
#  else
#    define MMG_API
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define MMG_API __attribute__((visibility("default")))
#else
#  define MMG_API
#endif

/** @name Version
 *  The header's version; compare with mmg_version() to detect a mismatch
 *  between the header you compiled against and the library you run with.
 *  @{ */
/** Major version: incremented on an incompatible ABI change. */
#define MMG_VERSION_MAJOR 0
/** Minor version: incremented when functions or struct fields are added. */
#define MMG_VERSION_MINOR 1
/** Patch version: incremented for fixes that keep the ABI. */
#define MMG_VERSION_PATCH 0
/** The version as one number: MAJOR·10000 + MINOR·100 + PATCH. */
#define MMG_VERSION_NUMBER \
    (MMG_VERSION_MAJOR * 10000 + MMG_VERSION_MINOR * 100 + MMG_VERSION_PATCH)
/** @} */

/** @name Error codes
 *  Every function returns #MMG_OK or one of these (negative) codes. The
 *  values are part of the ABI and never change.
 *  @{ */
#define MMG_OK 0                 /**< success */
#define MMG_E_NULL (-1)          /**< a required pointer argument is NULL */
#define MMG_E_STRUCT_SIZE (-2)   /**< struct_size is too small or larger than this library knows */
#define MMG_E_RANGE (-3)         /**< an argument is non-finite or out of its documented range */
#define MMG_E_CONFIG (-4)        /**< the configuration is invalid (mmg_config_check() says why) */
#define MMG_E_THRESHOLD (-5)     /**< pump depth at or above the parametric threshold */
#define MMG_E_NOMEM (-6)         /**< memory allocation failed (mmg_create() only) */
#define MMG_E_BUFFER (-7)        /**< caller buffer smaller than mmg_footprint() */
#define MMG_E_ALIGN (-8)         /**< caller buffer not aligned to #MMG_ALIGNMENT */
#define MMG_E_POSITIONS (-9)     /**< more than #MMG_MAX_POSITIONS distinct positions */
#define MMG_E_NUMERIC (-10)      /**< a numerical computation failed (singular system) */
#define MMG_E_CAL_MAGIC (-20)    /**< calibration blob: not a libmmg table (bad magic) */
#define MMG_E_CAL_VERSION (-21)  /**< calibration blob: unsupported format version */
#define MMG_E_CAL_TRUNCATED (-22)/**< calibration blob: shorter than its header says, or too short */
#define MMG_E_CAL_CRC (-23)      /**< calibration blob: CRC-32 mismatch (corrupt) */
#define MMG_E_CAL_FIELD (-24)    /**< calibration blob: a field is out of range or inconsistent */
#define MMG_E_CAL_MISMATCH (-25) /**< calibration blob: built for another configuration */
#define MMG_E_NO_CALIBRATION (-26)/**< no calibration table loaded */
#define MMG_E_TEMPERATURE (-27)  /**< temperature outside the loaded table's range */
#define MMG_E_UNIDENTIFIABLE (-30)/**< calibration fit: the runs cannot separate the parameters (see the message) */
#define MMG_E_NO_CONVERGENCE (-31)/**< calibration fit: the iteration diverged or left the valid range */
#define MMG_E_INCONSISTENT (-32) /**< calibration fit: the runs contradict each other or the model */
/** @} */

/** @name Limits
 *  @{ */
/** Required alignment, in bytes, of the memory given to mmg_create_in(). */
#define MMG_ALIGNMENT 16
/** Maximum number of distinct body angles β in one run (see mmg_set_position()). */
#define MMG_MAX_POSITIONS 8
/** @} */

/** @name Estimation methods (mmg_config::method)
 *  @{ */
/** Bias-rejecting regression on the beat term (default): feedthrough and
 *  electronic offsets do not bias the rate. */
#define MMG_METHOD_MODEL 0
/** The paper's centre-of-oscillations method: the rate comes from the
 *  complex centre through the plant's DC gain; feedthrough biases it. */
#define MMG_METHOD_CENTER 1
/** @} */

/** @name Estimator states (mmg_azimuth::state)
 *  @{ */
/** Filter and mechanical transients are being waited out; no estimate yet. */
#define MMG_STATE_SETTLING 0
/** An azimuth is available; its σ is still above target_sigma_rad. */
#define MMG_STATE_ESTIMATING 1
/** σ of the azimuth is at or below target_sigma_rad. */
#define MMG_STATE_CONVERGED 2
/** @} */

/** @name Result flags (mmg_azimuth::flags, a bit set)
 *  @{ */
/** Single direction only: ψ and π − ψ − 2β fit equally; the |ψ + β| ≤ π/2 branch is reported. */
#define MMG_FLAG_AMBIGUOUS 0x0001u
/** Non-finite or out-of-range samples were rejected (treated as missing). */
#define MMG_FLAG_REJECTED 0x0002u
/** The e^{−iΔt} coefficient, zero for the plant model, is significant. */
#define MMG_FLAG_MODEL_MISMATCH 0x0004u
/** |rate| exceeds the horizontal Earth rate: no exact solution, azimuth clamped. */
#define MMG_FLAG_OUT_OF_RANGE 0x0008u
/** Roll/pitch compensation is applied to at least one position. */
#define MMG_FLAG_TILT 0x0010u
/** Three or more directions: mechanical bias estimated and removed. */
#define MMG_FLAG_BIAS_ESTIMATED 0x0020u
/** The current position is still settling (its samples are not used yet). */
#define MMG_FLAG_POSITION_SETTLING 0x0040u
/** A calibration table is loaded and the plant model comes from it. */
#define MMG_FLAG_CALIBRATED 0x0080u
/** @} */

/** Opaque runtime handle: one per sensor stream. */
typedef struct mmg mmg;

/**
 * @brief Runtime configuration.
 *
 * Fill it with mmg_config_init() (the default profile), then change what
 * differs. The first field is the struct's own size: a caller built against
 * an older, smaller struct stays valid, and the library reads only the
 * prefix that struct_size covers (fields beyond it take their defaults).
 */
typedef struct mmg_config {
    /** sizeof(mmg_config) as the caller knows it; set by mmg_config_init(). */
    size_t struct_size;
    /** Sense ADC sample rate f_s, Hz; finite, ≥ 4·drive_freq_hz, ≤ 1e9. */
    double sample_rate_hz;
    /** Drive frequency Ω/2π, Hz; finite, > 0. */
    double drive_freq_hz;
    /** Drive phase φ_d, rad: the drive reference is Ωt + φ_d; finite, |φ_d| ≤ 1e3. */
    double drive_phase_rad;
    /** Sense natural frequency ω0/2π, Hz; finite, > 0. */
    double sense_freq_hz;
    /** Sense quality factor Q = ω0/(2a); finite, in [1, 1e9]. */
    double sense_q;
    /** Pump frequency ω_m/2π, Hz; finite; |pump − 2·drive| in (0, drive/10]. */
    double pump_freq_hz;
    /** Pump depth m = Δk/k_α; finite, in [0, m_th) with m_th the parametric threshold. */
    double pump_depth;
    /** Pump phase φ_p, rad: stiffness modulation sin(ω_m t − φ_p); finite, |φ_p| ≤ 1e3. */
    double pump_phase_rad;
    /** Unpumped steady-state amplitude of α per rad/s of Φ̇y, output units/(rad/s); finite, ≠ 0. */
    double scale_factor;
    /** Geodetic latitude L, rad; finite, |L| < π/2 − 1e-6. */
    double latitude_rad;
    /** #MMG_METHOD_MODEL (default) or #MMG_METHOD_CENTER. */
    int method;
    /** σ of ψ at which the state becomes CONVERGED, rad; finite, > 0. */
    double target_sigma_rad;
    /** Extra settling after mmg_set_position() for the rotation itself, s; finite, in [0, 3600]. Default 0.5. */
    double position_settle_s;
    /** Low-pass cutoff of the Butterworth IIR, Hz; 0 = automatic (20·|Δ|, at most drive/8);
     *  otherwise in (2·|Δ|, drive/4] and below a tenth of the decimated rate. */
    double filter_cutoff_hz;
    /** Butterworth order; 0 = automatic (4); otherwise even, 2 … 8. */
    int filter_order;
    /** Decimation factor N of the mixer/CIC stage; 0 = automatic (decimated rate ≈ 2 kHz
     *  or 40× the cutoff); otherwise 1 … 4096 with f_s/N ≥ 10·cutoff. */
    int decimation;
    /** Capacity, in decimated outputs, of the output ring read by mmg_read_output();
     *  0 (default) = no ring; at most 1 << 20. Memory grows by 32 bytes per entry. */
    int output_ring;
} mmg_config;

/**
 * @brief Current estimate, filled by mmg_get_azimuth().
 *
 * The caller sets struct_size = sizeof(mmg_azimuth) before the call; a
 * smaller (older) struct is filled up to its size.
 */
typedef struct mmg_azimuth {
    /** sizeof(mmg_azimuth) as the caller knows it; set by the caller. */
    size_t struct_size;
    /** #MMG_STATE_SETTLING, #MMG_STATE_ESTIMATING or #MMG_STATE_CONVERGED. */
    int state;
    /** Bit set of `MMG_FLAG_*`. */
    unsigned flags;
    /** Heading ψ of the reference position (β = 0), rad, in [0, 2π); NaN while SETTLING. */
    double azimuth_rad;
    /** 1-σ uncertainty of azimuth_rad from the residual noise, rad; +inf while SETTLING. */
    double sigma_rad;
    /** Sense-axis rate Φ̇y at the current position (mechanical bias included), rad/s. */
    double rate_rad_s;
    /** 1-σ of rate_rad_s, rad/s. */
    double rate_sigma_rad_s;
    /** Quadrature at the current position in rate-equivalent units, rad/s. */
    double quadrature_rad_s;
    /** Centre of oscillations of U_x = −Im z at the current position, output units (filter gain removed). */
    double center;
    /** Swing (amplitude) of U_x at the beat frequency, output units. */
    double swing;
    /** Time since create/reset: samples / sample_rate_hz, s. */
    double elapsed_s;
    /** Samples fed since create/reset, rejected ones included. */
    unsigned long long samples;
    /** Samples rejected as non-finite or out of range (|s| > 1e30). */
    unsigned long long rejected;
    /** Distinct body angles β that contribute data. */
    unsigned positions;
    /** With #MMG_FLAG_AMBIGUOUS: the other solution, rad, in [0, 2π); else equal to azimuth_rad. */
    double azimuth_alt_rad;
    /** 1-σ of quadrature_rad_s, rad/s. */
    double quadrature_sigma_rad_s;
    /** Estimated drive feedthrough b_f, real part, output units (MODEL only; 0 for CENTER). */
    double feedthrough_re;
    /** Estimated drive feedthrough b_f, imaginary part, output units. */
    double feedthrough_im;
    /** Mechanical rate bias b_m, rad/s (with #MMG_FLAG_BIAS_ESTIMATED; else 0). */
    double bias_rad_s;
    /** 1-σ of bias_rad_s, rad/s (0 when not estimated). */
    double bias_sigma_rad_s;
    /** χ² (2 degrees of freedom) of the e^{−iΔt} coefficient at the current position. */
    double mismatch_chi2;
    /** Time still to settle at the current position, s (0 when settled). */
    double settle_remaining_s;
    /** Samples of the current position used by the regression. */
    unsigned long long used;
} mmg_azimuth;

/**
 * @brief One decimated, filtered output z (see mmg_read_output()).
 */
typedef struct mmg_output {
    /** Time of the output on the sample clock, s. */
    double t_s;
    /** Re z: in-phase demodulated component, output units (chain gain at DC removed). */
    double z_re;
    /** Im z; the paper's U_x is −Im z. */
    double z_im;
    /** Body angle β of the position the output belongs to, rad. */
    double beta_rad;
} mmg_output;

/**
 * @brief Library version.
 * @return MMG_VERSION_NUMBER of the built library (MAJOR·10000 + MINOR·100 + PATCH).
 * @par Thread safety
 * Thread-safe: call from any thread at any time.
 * @par Example
 * docs/examples/create.c
 */
MMG_API unsigned mmg_version(void);

/**
 * @brief Text for an error code.
 * @param err  a value returned by any libmmg function.
 * @return a static, NUL-terminated English sentence; "unknown error" for an
 *         unknown code (never NULL).
 * @par Thread safety
 * Thread-safe: the strings are constant.
 * @par Example
 * docs/examples/create.c
 */
MMG_API const char *mmg_strerror(int err);

/**
 * @brief Fill a config with the default profile (DESIGN section 6).
 *
 * f_s 100 kHz, drive 2000 Hz, sense 2000 Hz with Q 1000, pump 4000.5 Hz with
 * depth 0.001, scale 100, latitude 55.79°, method MODEL, target σ 0.1°.
 * @param[out] cfg  config to fill; its struct_size is set to sizeof(mmg_config).
 * @return #MMG_OK, or #MMG_E_NULL if cfg is NULL.
 * @par Thread safety
 * Thread-safe: writes cfg only.
 * @par Example
 * docs/examples/create.c
 */
MMG_API int mmg_config_init(mmg_config *cfg);

/**
 * @brief Validate a configuration and explain what is wrong.
 *
 * Every field is range-checked (see the field documentation); the pump depth
 * is checked against the first-order parametric threshold
 * m_th = (4/ω0)·√(a² + (ω_m/2 − ω0)²) and against the exact Floquet
 * multiplier of eq. (7).
 * @param[in]  cfg  configuration to check.
 * @param[out] msg  buffer for a one-line reason naming the field, its value
 *                  and the bound it breaks; may be NULL. Empty on success.
 * @param[in]  cap  size of msg in bytes (0 allowed).
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_THRESHOLD for a pump
 *         at or above threshold; #MMG_E_CONFIG for any other invalid field.
 * @par Thread safety
 * Thread-safe: reads cfg and writes msg only; concurrent calls are fine, on the same cfg
 * too.
 * @par Example
 * docs/examples/create.c
 */
MMG_API int mmg_config_check(const mmg_config *cfg, char *msg, size_t cap);

/**
 * @brief Bytes of memory a handle for this configuration needs.
 * @param[in] cfg  a valid configuration.
 * @return the size for mmg_create_in(), or 0 if cfg is NULL or invalid.
 * @par Thread safety
 * Thread-safe: reads cfg only.
 * @par Example
 * docs/examples/create_in.c
 */
MMG_API size_t mmg_footprint(const mmg_config *cfg);

/**
 * @brief Create a handle, allocating its memory with malloc() (once).
 * @param[in]  cfg  a valid configuration (copied; not referenced later).
 * @param[out] out  receives the handle; set to NULL on failure.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_CONFIG;
 *         #MMG_E_THRESHOLD; #MMG_E_NOMEM.
 * @par Thread safety
 * Thread-safe: calls malloc() once (as thread-safe as the C library's malloc) and reads cfg;
 * handles share no state.
 * @par Example
 * docs/examples/create.c
 */
MMG_API int mmg_create(const mmg_config *cfg, mmg **out);

/**
 * @brief Create a handle in caller-provided memory (no allocation at all).
 *
 * The memory must stay valid and must not be moved until the handle is no
 * longer used; mmg_destroy() on such a handle does nothing. Use
 * `_Alignas(MMG_ALIGNMENT)` or aligned_alloc() for the buffer.
 * @param[in]  mem   buffer of at least mmg_footprint(cfg) bytes, aligned to #MMG_ALIGNMENT.
 * @param[in]  size  size of mem in bytes.
 * @param[in]  cfg   a valid configuration.
 * @param[out] out   receives the handle (it points into mem); NULL on failure.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_ALIGN; #MMG_E_BUFFER; #MMG_E_STRUCT_SIZE;
 *         #MMG_E_CONFIG; #MMG_E_THRESHOLD.
 * @par Thread safety
 * Thread-safe for distinct buffers: writes mem only and reads cfg; two threads must not
 * create handles in the same memory.
 * @par Example
 * docs/examples/create_in.c
 */
MMG_API int mmg_create_in(void *mem, size_t size, const mmg_config *cfg, mmg **out);

/**
 * @brief Release a handle from mmg_create(). NULL and handles made by
 *        mmg_create_in() are accepted and do nothing.
 * @param[in] h  handle or NULL.
 * @par Thread safety
 * Must not overlap with any other call on the same handle; h is invalid afterwards.
 * @par Example
 * docs/examples/create.c
 */
MMG_API void mmg_destroy(mmg *h);

/**
 * @brief Restart the stream: sample clock back to n = 0, filters and
 *        estimates cleared, positions forgotten, attitude level, β = 0.
 *
 * Configuration, loaded calibration and temperature are kept. After a reset
 * the handle behaves exactly like a freshly created one.
 * @param[in,out] h  handle.
 * @return #MMG_OK or #MMG_E_NULL.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * @par Example
 * docs/examples/feed.c
 */
MMG_API int mmg_reset(mmg *h);

/**
 * @brief Feed raw sense samples (single precision).
 *
 * Samples are consecutive on the sample clock; results are bit-identical
 * whatever the chunking. A non-finite sample, or one with |s| > 1e30, is
 * counted in mmg_azimuth::rejected, raises #MMG_FLAG_REJECTED and is treated
 * as missing: the clock advances and no state is corrupted. Never allocates.
 * @param[in,out] h  handle.
 * @param[in]     s  n samples, output units; may be NULL only if n is 0.
 * @param[in]     n  number of samples (0 allowed).
 * @return #MMG_OK or #MMG_E_NULL.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * @par Example
 * docs/examples/feed.c
 */
MMG_API int mmg_feed_samples(mmg *h, const float *s, size_t n);

/**
 * @brief Feed raw sense samples (double precision); as mmg_feed_samples().
 *
 * Samples of the same values give the same bits as through
 * mmg_feed_samples(). A subnormal sample (nonzero, |s| < 2^-1022, which no
 * float is) is taken as 0: it is not rejected, and it keeps subnormal
 * arithmetic, ~100x slower on x86 cores, out of the stream path.
 * @param[in,out] h  handle.
 * @param[in]     s  n samples, output units; may be NULL only if n is 0.
 * @param[in]     n  number of samples (0 allowed).
 * @return #MMG_OK or #MMG_E_NULL.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * @par Example
 * docs/examples/feed.c
 */
MMG_API int mmg_feed_samples_f64(mmg *h, const double *s, size_t n);

/**
 * @brief Announce that the body starts moving to turntable angle β.
 *
 * The samples of the next settling interval (filter settling plus
 * mmg_config::position_settle_s for the rotation) are used for timing only;
 * later samples belong to position β. Revisiting an earlier β adds to it.
 * Calling it with the current β and no data yet only restarts the settling.
 * @param[in,out] h               handle.
 * @param[in]     body_angle_rad  β, clockwise from above, rad; finite, |β| ≤ 1e3.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_RANGE; #MMG_E_POSITIONS when a ninth
 *         distinct position (angle and attitude) is requested.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * @par Example
 * docs/examples/positions.c
 */
MMG_API int mmg_set_position(mmg *h, double body_angle_rad);

/**
 * @brief Set the roll and pitch of the body at the current position.
 *
 * The attitude belongs to the current position (the last value set during a
 * position applies to all of its data); mmg_set_position() keeps it for the
 * next position unless it is set again. ZYX Euler angles, yaw = ψ + β.
 * @param[in,out] h          handle.
 * @param[in]     roll_rad   roll φ, rad; finite, |φ| < π/2.
 * @param[in]     pitch_rad  pitch θ, rad; finite, |θ| < π/2.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_RANGE; #MMG_E_POSITIONS if the new
 *         attitude would make a ninth distinct position.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * @par Example
 * docs/examples/attitude.c
 */
MMG_API int mmg_set_attitude(mmg *h, double roll_rad, double pitch_rad);

/**
 * @brief Load a calibration table made by libmmg-cal (mmg_cal_table_build()).
 *
 * Every field is validated; on any error the handle is left exactly as it
 * was. The table's plant model replaces the configured sense parameters at
 * the temperature set by mmg_set_temperature() (initially the table's
 * reference temperature).
 *
 * The table is referenced, not copied: blob must stay valid and unchanged
 * for as long as the handle uses it (until another table is loaded or the
 * handle is destroyed; mmg_reset() keeps it). Flash is fine.
 * @param[in,out] h     handle.
 * @param[in]     blob  table bytes (docs/calibration-format.md).
 * @param[in]     len   length of blob in bytes.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_CAL_MAGIC; #MMG_E_CAL_VERSION;
 *         #MMG_E_CAL_TRUNCATED; #MMG_E_CAL_CRC; #MMG_E_CAL_FIELD;
 *         #MMG_E_CAL_MISMATCH; #MMG_E_THRESHOLD if a grid point is unstable.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * The table is only read: one table may be loaded into many handles, used from different
 * threads.
 * @par Example
 * docs/examples/calibration.c
 */
MMG_API int mmg_load_calibration(mmg *h, const void *blob, size_t len);

/**
 * @brief Set the device temperature; the plant model is interpolated from
 *        the loaded calibration table.
 *
 * The current position's data so far keep the model they were taken with.
 * @param[in,out] h          handle with a calibration loaded.
 * @param[in]     t_celsius  temperature, °C; finite and inside the table's axis.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_RANGE (non-finite); #MMG_E_NO_CALIBRATION;
 *         #MMG_E_TEMPERATURE (outside the table: never extrapolated).
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * @par Example
 * docs/examples/calibration.c
 */
MMG_API int mmg_set_temperature(mmg *h, double t_celsius);

/**
 * @brief Current azimuth estimate and diagnostics.
 *
 * Reads the handle only; cost is a small linear solve (microseconds).
 * @param[in]  h    handle.
 * @param[out] out  result; the caller sets out->struct_size first.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE (smaller than the pinned
 *         prefix ending at `positions`, or larger than this library knows).
 * @par Thread safety
 * Reads the handle only: concurrent calls of mmg_get_azimuth() and mmg_output_dropped() on
 * one handle are safe, but not while another thread modifies it (the feed, set, load, reset,
 * read_output and destroy calls).
 * @par Example
 * docs/examples/get_azimuth.c
 */
MMG_API int mmg_get_azimuth(const mmg *h, mmg_azimuth *out);

/**
 * @brief Read (and remove) the oldest decimated outputs z from the output ring.
 *
 * Needs mmg_config::output_ring > 0 (with 0 nothing is ever queued and n
 * always receives 0). When the ring is full the oldest output is overwritten;
 * mmg_output_dropped() tells how many were lost. Outputs come at the
 * decimated rate f_s/N, about 2 kHz on the default profile. z is divided by
 * the chain's complex gain at DC only: its beat term still carries the
 * chain's relative gain H(Δ)/H(0) (modulus ≈ 1, a lag of about 7.6°, i.e.
 * 42 ms, on the default profile; docs/figures/circle.py compensates it).
 * @param[in,out] h    handle.
 * @param[out]    buf  room for cap outputs; may be NULL only if cap is 0.
 * @param[in]     cap  capacity of buf, in outputs.
 * @param[out]    n    receives the number of outputs written to buf.
 * @return #MMG_OK; #MMG_E_NULL.
 * @par Thread safety
 * Modifies the handle: calls on one handle must not overlap with any other call on it
 * (mmg_get_azimuth() included); distinct handles may be used from different threads at once.
 * (It removes the outputs it returns.)
 * @par Example
 * docs/examples/read_output.c
 */
MMG_API int mmg_read_output(mmg *h, mmg_output *buf, size_t cap, size_t *n);

/**
 * @brief Number of ring outputs overwritten before they were read.
 * @param[in] h  handle (NULL gives 0).
 * @return count since create/reset.
 * @par Thread safety
 * Reads the handle only: concurrent calls of mmg_get_azimuth() and mmg_output_dropped() on
 * one handle are safe, but not while another thread modifies it (the feed, set, load, reset,
 * read_output and destroy calls).
 * @par Example
 * docs/examples/read_output.c
 */
MMG_API unsigned long long mmg_output_dropped(const mmg *h);

/**
 * @brief The parametric threshold m_th of a configuration, to first order.
 *
 * m_th = (4/ω0)·√(a² + (ω_m/2 − ω0)²), a = ω0/(2Q).
 * @param[in]  cfg   configuration (only sense and pump fields are read).
 * @param[out] m_th  receives the threshold (dimensionless).
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_RANGE for
 *         non-positive or non-finite frequencies or Q.
 * @par Thread safety
 * Thread-safe: reads cfg only.
 */
MMG_API int mmg_threshold(const mmg_config *cfg, double *m_th);

#ifdef __cplusplus
}
#endif

#endif /* MMG_MMG_H */
