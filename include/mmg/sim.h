/**
 * @file sim.h
 * @brief libmmg-cal time-domain simulator of the sense pickoff stream
 *        (`pkg-config mmg-cal`).
 *
 * Generates samples under exactly the measurement model of the runtime
 * (DESIGN section 2, docs/theory.md):
 *
 *     s[n] = α(t_n) + Re(b_f·e^{i(Ω t_n + φ_d)}) + d + w[n],   t_n = n / f_s
 *
 * for one of three plants: the normalized sense equation (7) (default), the
 * reduced model (4) with the drive equation integrated from rest (so the
 * start-up transient (5) appears), or the full linearized 3-DOF model (3)
 * with base rates Φ̇x, Φ̇y, Φ̇z, their derivatives and the inertias A, B, C.
 * The clock continues across calls; every input below can be changed
 * between calls. Angles in rad, rates in rad/s, times in s.
 *
 * Random numbers come from a documented, seedable generator (see
 * mmg_sim_params::seed): the same seed gives the same stream on every
 * platform.
 *
 * Thread safety: simulators are independent; one simulator must not be
 * used by two threads at once.
 */
#ifndef MMG_SIM_H
#define MMG_SIM_H

#include <stddef.h>
#include <stdint.h>

#include "mmg/mmg.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @name Plants (mmg_sim_params::plant)
 *  @{ */
#define MMG_SIM_PLANT_EQ7 0 /**< normalized sense equation (7) (default) */
#define MMG_SIM_PLANT_EQ4 1 /**< reduced model (4): sense axis driven by the integrated drive equation */
#define MMG_SIM_PLANT_EQ3 2 /**< full linearized 3-DOF model (3) with base rates */
/** @} */

/** Opaque simulator. */
typedef struct mmg_sim mmg_sim;

/**
 * @brief Simulation inputs. Fill with mmg_sim_params_init(), then change.
 *
 * The device part (sample rate, drive, sense, pump, scale factor,
 * latitude) is a runtime mmg_config, so a run can be replayed with the same
 * configuration; its method and filter fields are ignored here.
 */
typedef struct mmg_sim_params {
    /** sizeof(mmg_sim_params) as the caller knows it. */
    size_t struct_size;
    /** Device: rates, frequencies, phases, Q, pump, scale factor, latitude (validated like mmg_config_check()). */
    mmg_config device;
    /** #MMG_SIM_PLANT_EQ7 (default), #MMG_SIM_PLANT_EQ4 or #MMG_SIM_PLANT_EQ3. */
    int plant;
    /** 1 (default): α = α' = 0 at t = 0, so the mechanical transient appears; 0: start in the periodic steady state. */
    int start_at_rest;
    /** True heading ψ of the body reference axis, rad. */
    double heading_rad;
    /** Turntable angle β, rad. */
    double beta_rad;
    /** Roll φ, rad, |φ| < π/2. */
    double roll_rad;
    /** Pitch θ, rad, |θ| < π/2. */
    double pitch_rad;
    /** White pickoff noise σ, output units per sample, ≥ 0. */
    double noise_sigma;
    /** Thermomechanical force noise: one-sided amplitude density of a white force added to the
     *  right-hand side of eq. (7), (output units/s²)/√Hz, ≥ 0. */
    double force_noise_density;
    /** Quadrature q in rate-equivalent units, rad/s: F_q = scale·|ω0² − Ω² + 2iaΩ|·q. */
    double quadrature_rad_s;
    /** Drive feedthrough b_f, real part, output units. */
    double feedthrough_re;
    /** Drive feedthrough b_f, imaginary part, output units. */
    double feedthrough_im;
    /** DC offset d, output units. */
    double dc_offset;
    /** Mechanical rate bias b_m, rad/s: F_r = scale·|…|·(Φ̇y + b_m). */
    double bias_rad_s;
    /** PRNG seed (any value; 0 allowed): xoshiro256++ seeded by SplitMix64, one stream each for
     *  the pickoff noise and the force noise of each axis; the same seed gives the same random
     *  numbers on every platform (docs/simulator.md). */
    uint64_t seed;
    /** Eq. (4)/(3): quality factor of the drive mode, a_γ = Ω/(2 Q_γ); > 0. Default 1000.
     *  The drive is simulated underdamped and at resonance (k_γ = C·Ω²), so finite, in (0.5, 1e9]. */
    double drive_q;
    /** Eq. (3): principal moments of inertia A, B, C (kg·m², any consistent unit), > 0.
     *  A about the α axis (body X_b, input axis Y_b), B about the β axis (body Y_b, input axis X_b),
     *  C about the drive axis (body Z_b). A rigid body's moments obey the triangle inequalities
     *  (each ≤ the sum of the other two), and A + C > B (else the α axis has no Coriolis gain). */
    double inertia[3];
    /** Eq. (3): base angular rate (Φ̇x, Φ̇y, Φ̇z) in body axes, rad/s, added to the Earth rate;
     *  finite, |·| ≤ 1e4. Eq. (7)/(4) use its y component only (it adds to Φ̇y). */
    double base_rate[3];
    /** Eq. (3): its time derivative, rad/s², held constant between calls (the base rate ramps
     *  from base_rate at the mmg_sim_create() / mmg_sim_update() that set it); finite, |·| ≤ 1e6.
     *  Eq. (7)/(4) require the y component to be 0 and ignore the others. */
    double base_rate_dot[3];
    /** Eq. (3): natural frequency of the β axis, Hz; 0 (default) = device.sense_freq_hz,
     *  otherwise within 0.5 … 1.5 × device.drive_freq_hz. */
    double beta_freq_hz;
    /** Eq. (3): quality factor of the β axis; 0 (default) = device.sense_q, otherwise in [1, 1e9]. */
    double beta_q;
    /** Eq. (3): pump depth of the β axis as a multiple of device.pump_depth (same pump frequency and
     *  phase); finite, ≥ 0; default 1. The β axis must stay below its own parametric threshold. */
    double beta_pump_ratio;
    /** Eq. (3): physical drive amplitude γ0, rad; finite, in (0, 1]; default 0.01. It only sets the
     *  pickoff gain (output units per rad of α) through K = (A + C − B)·γ0·Ω/A, which the base
     *  angular-acceleration and centrifugal torques need (all other terms scale with scale_factor). */
    double drive_amplitude_rad;
} mmg_sim_params;

/**
 * @brief Current truth of a simulator (see mmg_sim_get_truth()).
 */
typedef struct mmg_sim_truth {
    /** sizeof(mmg_sim_truth) as the caller knows it. */
    size_t struct_size;
    /** Time of the next sample, s. */
    double t_s;
    /** Samples generated so far. */
    unsigned long long samples;
    /** Sense-axis rate Φ̇y driving the Coriolis term now (Earth rate + base rate + bias), rad/s. */
    double rate_rad_s;
    /** Heading, rad. */
    double heading_rad;
    /** Turntable angle β, rad. */
    double beta_rad;
    /** α at the last generated sample, output units (no noise, feedthrough or offset);
     *  before the first sample, α at t = 0. */
    double alpha;
    /** Drive angle γ/γ0 at the last generated sample (before the first: at t = 0); for eq. (7),
     *  where the drive is not simulated, its steady state cos(Ωt + φ_d). */
    double drive;
    /** Eq. (3): β-axis deflection at the last generated sample, output units (the α pickoff
     *  gain applied to β); 0 for eq. (7)/(4). */
    double beta_axis;
    /** Total angular rate of the body in body axes now (Earth rate + base rate, ramps
     *  included, bias not included), rad/s. */
    double body_rate[3];
} mmg_sim_truth;

/**
 * @brief Fill with defaults: the runtime default profile, plant eq. (7),
 *        start at rest, heading 0, no noise and no error terms, seed 1,
 *        drive Q 1000, inertias (1, 1, 1), no base motion, β axis equal to the
 *        α axis (beta_freq_hz = beta_q = 0, beta_pump_ratio = 1), γ0 = 0.01 rad.
 * @param[out] p  parameters; struct_size is set.
 * @return #MMG_OK or #MMG_E_NULL.
 * @par Thread safety
 * Thread-safe: writes p only.
 * @par Example
 * docs/examples/sim.c
 */
MMG_API int mmg_sim_params_init(mmg_sim_params *p);

/**
 * @brief Create a simulator (allocates).
 * @param[in]  p    parameters (copied).
 * @param[out] out  receives the simulator; NULL on failure.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_RANGE for an invalid
 *         simulation field; the mmg_config_check() codes for the device (its method,
 *         filter and ring fields are not checked); #MMG_E_THRESHOLD also for an unstable
 *         β axis (eq. (3)); #MMG_E_NOMEM; #MMG_E_NUMERIC if the exact propagator cannot
 *         be tabulated (extreme pump depth at a low sample rate).
 * @par Thread safety
 * Thread-safe: allocates the simulator and reads p; simulators share no state.
 * @par Example
 * docs/examples/sim.c
 */
MMG_API int mmg_sim_create(const mmg_sim_params *p, mmg_sim **out);

/**
 * @brief Release a simulator (NULL allowed).
 * @param[in] s  simulator or NULL.
 * @par Thread safety
 * Must not overlap with any other call on the same simulator.
 * @par Example
 * docs/examples/sim.c
 */
MMG_API void mmg_sim_destroy(mmg_sim *s);

/**
 * @brief Generate the next n samples (double precision).
 * @param[in,out] s    simulator.
 * @param[out]    out  n samples, output units; may be NULL only if n is 0.
 * @param[in]     n    count (0 allowed).
 * @return #MMG_OK or #MMG_E_NULL.
 * @par Thread safety
 * Modifies the simulator: calls on one simulator must not overlap; distinct simulators may
 * run in different threads at once.
 * @par Example
 * docs/examples/sim.c
 */
MMG_API int mmg_sim_generate(mmg_sim *s, double *out, size_t n);

/**
 * @brief Generate the next n samples, rounded to single precision.
 * @param[in,out] s    simulator.
 * @param[out]    out  n samples, output units; may be NULL only if n is 0.
 * @param[in]     n    count (0 allowed).
 * @return #MMG_OK or #MMG_E_NULL.
 * @par Thread safety
 * Modifies the simulator: calls on one simulator must not overlap; distinct simulators may
 * run in different threads at once.
 * @par Example
 * docs/examples/feed.c
 */
MMG_API int mmg_sim_generate_f32(mmg_sim *s, float *out, size_t n);

/**
 * @brief Change the heading, attitude and turntable angle from the next sample on
 *        (the mechanical state is continuous, so a transient follows).
 * @param[in,out] s            simulator.
 * @param[in]     heading_rad  ψ, rad, finite.
 * @param[in]     beta_rad     β, rad, finite.
 * @param[in]     roll_rad     φ, rad, |φ| < π/2.
 * @param[in]     pitch_rad    θ, rad, |θ| < π/2.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_RANGE.
 * @par Thread safety
 * Modifies the simulator: calls on one simulator must not overlap; distinct simulators may
 * run in different threads at once.
 * @par Example
 * docs/examples/sim.c and docs/examples/positions.c
 */
MMG_API int mmg_sim_set_orientation(mmg_sim *s, double heading_rad, double beta_rad,
                                    double roll_rad, double pitch_rad);

/**
 * @brief Replace the simulation parameters from the next sample on, keeping
 *        the clock and the mechanical state (for drifts: sense frequency, Q,
 *        pump, error terms, latitude, base rates). Device rates and drive
 *        frequency must not change.
 * @param[in,out] s  simulator.
 * @param[in]     p  new parameters.
 * The plant, sample rate and drive frequency must equal the simulator's
 * (else #MMG_E_RANGE); seed and start_at_rest are ignored (the random
 * streams continue). Every other field is replaced, heading, β and attitude
 * included (set them in p, or call mmg_sim_set_orientation() afterwards).
 * On any error the simulator is unchanged.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE; #MMG_E_RANGE;
 *         mmg_config_check() codes; #MMG_E_NUMERIC as for mmg_sim_create().
 * @par Thread safety
 * Modifies the simulator: calls on one simulator must not overlap; distinct simulators may
 * run in different threads at once.
 * @par Example
 * docs/examples/sim.c and docs/examples/cal_fit.c
 */
MMG_API int mmg_sim_update(mmg_sim *s, const mmg_sim_params *p);

/**
 * @brief Current truth.
 * @param[in]  s    simulator.
 * @param[out] out  filled; the caller sets out->struct_size.
 * @return #MMG_OK; #MMG_E_NULL; #MMG_E_STRUCT_SIZE.
 * @par Thread safety
 * Reads the simulator only: concurrent mmg_sim_get_truth() calls are safe, but not while
 * another thread modifies it.
 * @par Example
 * docs/examples/sim.c
 */
MMG_API int mmg_sim_get_truth(const mmg_sim *s, mmg_sim_truth *out);

#ifdef __cplusplus
}
#endif

#endif /* MMG_SIM_H */
