/* mmg-bind-layout: sizeof/_Alignof/offsetof of every public struct and field
 * of mmg.h, cal.h and sim.h, and the value of every public constant, as
 * compiled from the headers. The Python and Rust bindings compare their
 * own struct mirrors and constants with this output (drift guard).
 *
 * Output lines:
 *   struct NAME SIZE ALIGN
 *   field NAME.FIELD OFFSET SIZE
 *   const NAME VALUE
 */
#include <stddef.h>
#include <stdio.h>

#include "mmg/cal.h"
#include "mmg/mmg.h"
#include "mmg/sim.h"

#define S(T) printf("struct %s %zu %zu\n", #T, sizeof(T), (size_t)_Alignof(T))
#define F(T, f) printf("field %s.%s %zu %zu\n", #T, #f, offsetof(T, f), sizeof(((T *)0)->f))
#define K(c) printf("const %s %lld\n", #c, (long long)(c))

int main(void)
{
    S(mmg_config);
    F(mmg_config, struct_size);
    F(mmg_config, sample_rate_hz);
    F(mmg_config, drive_freq_hz);
    F(mmg_config, drive_phase_rad);
    F(mmg_config, sense_freq_hz);
    F(mmg_config, sense_q);
    F(mmg_config, pump_freq_hz);
    F(mmg_config, pump_depth);
    F(mmg_config, pump_phase_rad);
    F(mmg_config, scale_factor);
    F(mmg_config, latitude_rad);
    F(mmg_config, method);
    F(mmg_config, target_sigma_rad);
    F(mmg_config, position_settle_s);
    F(mmg_config, filter_cutoff_hz);
    F(mmg_config, filter_order);
    F(mmg_config, decimation);
    F(mmg_config, output_ring);

    S(mmg_azimuth);
    F(mmg_azimuth, struct_size);
    F(mmg_azimuth, state);
    F(mmg_azimuth, flags);
    F(mmg_azimuth, azimuth_rad);
    F(mmg_azimuth, sigma_rad);
    F(mmg_azimuth, rate_rad_s);
    F(mmg_azimuth, rate_sigma_rad_s);
    F(mmg_azimuth, quadrature_rad_s);
    F(mmg_azimuth, center);
    F(mmg_azimuth, swing);
    F(mmg_azimuth, elapsed_s);
    F(mmg_azimuth, samples);
    F(mmg_azimuth, rejected);
    F(mmg_azimuth, positions);
    F(mmg_azimuth, azimuth_alt_rad);
    F(mmg_azimuth, quadrature_sigma_rad_s);
    F(mmg_azimuth, feedthrough_re);
    F(mmg_azimuth, feedthrough_im);
    F(mmg_azimuth, bias_rad_s);
    F(mmg_azimuth, bias_sigma_rad_s);
    F(mmg_azimuth, mismatch_chi2);
    F(mmg_azimuth, settle_remaining_s);
    F(mmg_azimuth, used);

    S(mmg_output);
    F(mmg_output, t_s);
    F(mmg_output, z_re);
    F(mmg_output, z_im);
    F(mmg_output, beta_rad);

    S(mmg_cal_response);
    F(mmg_cal_response, struct_size);
    F(mmg_cal_response, dc_r);
    F(mmg_cal_response, beat_r);
    F(mmg_cal_response, dc_q);
    F(mmg_cal_response, beat_q);
    F(mmg_cal_response, floquet_max);
    F(mmg_cal_response, m_th);
    F(mmg_cal_response, harmonics);
    F(mmg_cal_response, stable);
    F(mmg_cal_response, multipliers);
    F(mmg_cal_response, forcing_per_rate);

    S(mmg_cal_model);
    F(mmg_cal_model, struct_size);
    F(mmg_cal_model, t_ref);
    F(mmg_cal_model, f0_hz);
    F(mmg_cal_model, q);
    F(mmg_cal_model, pump_depth);
    F(mmg_cal_model, pump_phase_rad);
    F(mmg_cal_model, scale);
    F(mmg_cal_model, t_min);
    F(mmg_cal_model, t_max);
    F(mmg_cal_model, grid);
    F(mmg_cal_model, npoints);
    F(mmg_cal_model, t_pts);
    F(mmg_cal_model, f0_pts);
    F(mmg_cal_model, q_pts);
    F(mmg_cal_model, m_pts);
    F(mmg_cal_model, phase_pts);
    F(mmg_cal_model, scale_pts);

    S(mmg_cal_point);
    F(mmg_cal_point, struct_size);
    F(mmg_cal_point, t_celsius);
    F(mmg_cal_point, f0_hz);
    F(mmg_cal_point, q);
    F(mmg_cal_point, pump_depth);
    F(mmg_cal_point, pump_phase_rad);
    F(mmg_cal_point, scale);
    F(mmg_cal_point, dc_r);
    F(mmg_cal_point, beat_r);
    F(mmg_cal_point, dc_q);
    F(mmg_cal_point, beat_q);
    F(mmg_cal_point, floquet_max);
    F(mmg_cal_point, m_th);

    S(mmg_cal_table_info);
    F(mmg_cal_table_info, struct_size);
    F(mmg_cal_table_info, version);
    F(mmg_cal_table_info, points);
    F(mmg_cal_table_info, t_min);
    F(mmg_cal_table_info, t_max);
    F(mmg_cal_table_info, t_ref);
    F(mmg_cal_table_info, sample_rate_hz);
    F(mmg_cal_table_info, drive_freq_hz);
    F(mmg_cal_table_info, drive_phase_rad);
    F(mmg_cal_table_info, pump_freq_hz);

    S(mmg_sim_params);
    F(mmg_sim_params, struct_size);
    F(mmg_sim_params, device);
    F(mmg_sim_params, plant);
    F(mmg_sim_params, start_at_rest);
    F(mmg_sim_params, heading_rad);
    F(mmg_sim_params, beta_rad);
    F(mmg_sim_params, roll_rad);
    F(mmg_sim_params, pitch_rad);
    F(mmg_sim_params, noise_sigma);
    F(mmg_sim_params, force_noise_density);
    F(mmg_sim_params, quadrature_rad_s);
    F(mmg_sim_params, feedthrough_re);
    F(mmg_sim_params, feedthrough_im);
    F(mmg_sim_params, dc_offset);
    F(mmg_sim_params, bias_rad_s);
    F(mmg_sim_params, seed);
    F(mmg_sim_params, drive_q);
    F(mmg_sim_params, inertia);
    F(mmg_sim_params, base_rate);
    F(mmg_sim_params, base_rate_dot);
    F(mmg_sim_params, beta_freq_hz);
    F(mmg_sim_params, beta_q);
    F(mmg_sim_params, beta_pump_ratio);
    F(mmg_sim_params, drive_amplitude_rad);

    S(mmg_sim_truth);
    F(mmg_sim_truth, struct_size);
    F(mmg_sim_truth, t_s);
    F(mmg_sim_truth, samples);
    F(mmg_sim_truth, rate_rad_s);
    F(mmg_sim_truth, heading_rad);
    F(mmg_sim_truth, beta_rad);
    F(mmg_sim_truth, alpha);
    F(mmg_sim_truth, drive);
    F(mmg_sim_truth, beta_axis);
    F(mmg_sim_truth, body_rate);

    K(MMG_VERSION_MAJOR);
    K(MMG_VERSION_MINOR);
    K(MMG_VERSION_PATCH);
    K(MMG_VERSION_NUMBER);
    K(MMG_OK);
    K(MMG_E_NULL);
    K(MMG_E_STRUCT_SIZE);
    K(MMG_E_RANGE);
    K(MMG_E_CONFIG);
    K(MMG_E_THRESHOLD);
    K(MMG_E_NOMEM);
    K(MMG_E_BUFFER);
    K(MMG_E_ALIGN);
    K(MMG_E_POSITIONS);
    K(MMG_E_NUMERIC);
    K(MMG_E_CAL_MAGIC);
    K(MMG_E_CAL_VERSION);
    K(MMG_E_CAL_TRUNCATED);
    K(MMG_E_CAL_CRC);
    K(MMG_E_CAL_FIELD);
    K(MMG_E_CAL_MISMATCH);
    K(MMG_E_NO_CALIBRATION);
    K(MMG_E_TEMPERATURE);
    K(MMG_E_UNIDENTIFIABLE);
    K(MMG_E_NO_CONVERGENCE);
    K(MMG_E_INCONSISTENT);
    K(MMG_ALIGNMENT);
    K(MMG_MAX_POSITIONS);
    K(MMG_METHOD_MODEL);
    K(MMG_METHOD_CENTER);
    K(MMG_STATE_SETTLING);
    K(MMG_STATE_ESTIMATING);
    K(MMG_STATE_CONVERGED);
    K(MMG_FLAG_AMBIGUOUS);
    K(MMG_FLAG_REJECTED);
    K(MMG_FLAG_MODEL_MISMATCH);
    K(MMG_FLAG_OUT_OF_RANGE);
    K(MMG_FLAG_TILT);
    K(MMG_FLAG_BIAS_ESTIMATED);
    K(MMG_FLAG_POSITION_SETTLING);
    K(MMG_FLAG_CALIBRATED);
    K(MMG_SIM_PLANT_EQ7);
    K(MMG_SIM_PLANT_EQ4);
    K(MMG_SIM_PLANT_EQ3);
    return 0;
}
