//! Raw, hand-written declarations of libmmg's stable C ABI (`mmg/mmg.h`)
//! and, with the default `cal` feature, of libmmg-cal (`mmg/cal.h`,
//! `mmg/sim.h`).
//!
//! Everything here is `unsafe` and mirrors the headers one to one; use the
//! safe `mmg` crate instead. The struct layouts are the ABI contract: every
//! config/result struct starts with `struct_size`, which the caller sets to
//! `size_of::<T>()`. `tests/layout.rs` compiles a C program against the
//! headers and checks the size and offset of every field here, and the
//! value of every constant.
//!
//! Linking: the build script runs `pkg-config` (or uses `MMG_LIB_DIR`) and
//! adds an rpath for the found directories.
#![allow(non_camel_case_types)]

use std::marker::{PhantomData, PhantomPinned};

pub use std::os::raw::{c_char, c_int, c_uint, c_ulonglong, c_void};

// ---------------------------------------------------------------------------
// version

/// Major version of the header this crate mirrors.
pub const MMG_VERSION_MAJOR: c_uint = 0;
/// Minor version of the header this crate mirrors.
pub const MMG_VERSION_MINOR: c_uint = 1;
/// Patch version of the header this crate mirrors.
pub const MMG_VERSION_PATCH: c_uint = 0;
/// MAJOR·10000 + MINOR·100 + PATCH.
pub const MMG_VERSION_NUMBER: c_uint =
    MMG_VERSION_MAJOR * 10000 + MMG_VERSION_MINOR * 100 + MMG_VERSION_PATCH;

// ---------------------------------------------------------------------------
// error codes

pub const MMG_OK: c_int = 0;
pub const MMG_E_NULL: c_int = -1;
pub const MMG_E_STRUCT_SIZE: c_int = -2;
pub const MMG_E_RANGE: c_int = -3;
pub const MMG_E_CONFIG: c_int = -4;
pub const MMG_E_THRESHOLD: c_int = -5;
pub const MMG_E_NOMEM: c_int = -6;
pub const MMG_E_BUFFER: c_int = -7;
pub const MMG_E_ALIGN: c_int = -8;
pub const MMG_E_POSITIONS: c_int = -9;
pub const MMG_E_NUMERIC: c_int = -10;
pub const MMG_E_CAL_MAGIC: c_int = -20;
pub const MMG_E_CAL_VERSION: c_int = -21;
pub const MMG_E_CAL_TRUNCATED: c_int = -22;
pub const MMG_E_CAL_CRC: c_int = -23;
pub const MMG_E_CAL_FIELD: c_int = -24;
pub const MMG_E_CAL_MISMATCH: c_int = -25;
pub const MMG_E_NO_CALIBRATION: c_int = -26;
pub const MMG_E_TEMPERATURE: c_int = -27;
pub const MMG_E_UNIDENTIFIABLE: c_int = -30;
pub const MMG_E_NO_CONVERGENCE: c_int = -31;
pub const MMG_E_INCONSISTENT: c_int = -32;

// ---------------------------------------------------------------------------
// limits, methods, states, flags

pub const MMG_ALIGNMENT: usize = 16;
pub const MMG_MAX_POSITIONS: c_uint = 8;
pub const MMG_METHOD_MODEL: c_int = 0;
pub const MMG_METHOD_CENTER: c_int = 1;
pub const MMG_STATE_SETTLING: c_int = 0;
pub const MMG_STATE_ESTIMATING: c_int = 1;
pub const MMG_STATE_CONVERGED: c_int = 2;
pub const MMG_FLAG_AMBIGUOUS: c_uint = 0x0001;
pub const MMG_FLAG_REJECTED: c_uint = 0x0002;
pub const MMG_FLAG_MODEL_MISMATCH: c_uint = 0x0004;
pub const MMG_FLAG_OUT_OF_RANGE: c_uint = 0x0008;
pub const MMG_FLAG_TILT: c_uint = 0x0010;
pub const MMG_FLAG_BIAS_ESTIMATED: c_uint = 0x0020;
pub const MMG_FLAG_POSITION_SETTLING: c_uint = 0x0040;
pub const MMG_FLAG_CALIBRATED: c_uint = 0x0080;

// ---------------------------------------------------------------------------
// mmg.h types

/// Opaque runtime handle (`mmg`).
#[repr(C)]
pub struct mmg {
    _data: [u8; 0],
    _marker: PhantomData<(*mut u8, PhantomPinned)>,
}

/// Runtime configuration (`mmg_config`); fill with [`mmg_config_init`].
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_config {
    pub struct_size: usize,
    pub sample_rate_hz: f64,
    pub drive_freq_hz: f64,
    pub drive_phase_rad: f64,
    pub sense_freq_hz: f64,
    pub sense_q: f64,
    pub pump_freq_hz: f64,
    pub pump_depth: f64,
    pub pump_phase_rad: f64,
    pub scale_factor: f64,
    pub latitude_rad: f64,
    pub method: c_int,
    pub target_sigma_rad: f64,
    pub position_settle_s: f64,
    pub filter_cutoff_hz: f64,
    pub filter_order: c_int,
    pub decimation: c_int,
    pub output_ring: c_int,
}

/// Current estimate (`mmg_azimuth`); set `struct_size` before [`mmg_get_azimuth`].
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_azimuth {
    pub struct_size: usize,
    pub state: c_int,
    pub flags: c_uint,
    pub azimuth_rad: f64,
    pub sigma_rad: f64,
    pub rate_rad_s: f64,
    pub rate_sigma_rad_s: f64,
    pub quadrature_rad_s: f64,
    pub center: f64,
    pub swing: f64,
    pub elapsed_s: f64,
    pub samples: c_ulonglong,
    pub rejected: c_ulonglong,
    pub positions: c_uint,
    pub azimuth_alt_rad: f64,
    pub quadrature_sigma_rad_s: f64,
    pub feedthrough_re: f64,
    pub feedthrough_im: f64,
    pub bias_rad_s: f64,
    pub bias_sigma_rad_s: f64,
    pub mismatch_chi2: f64,
    pub settle_remaining_s: f64,
    pub used: c_ulonglong,
}

/// One decimated, filtered output z (`mmg_output`).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_output {
    /// Time on the sample clock, s.
    pub t_s: f64,
    /// Re z, output units.
    pub z_re: f64,
    /// Im z (the paper's U_x is −Im z).
    pub z_im: f64,
    /// Body angle β of the position, rad.
    pub beta_rad: f64,
}

extern "C" {
    pub fn mmg_version() -> c_uint;
    pub fn mmg_strerror(err: c_int) -> *const c_char;
    pub fn mmg_config_init(cfg: *mut mmg_config) -> c_int;
    pub fn mmg_config_check(cfg: *const mmg_config, msg: *mut c_char, cap: usize) -> c_int;
    pub fn mmg_footprint(cfg: *const mmg_config) -> usize;
    pub fn mmg_create(cfg: *const mmg_config, out: *mut *mut mmg) -> c_int;
    pub fn mmg_create_in(mem: *mut c_void, size: usize, cfg: *const mmg_config, out: *mut *mut mmg)
        -> c_int;
    pub fn mmg_destroy(h: *mut mmg);
    pub fn mmg_reset(h: *mut mmg) -> c_int;
    pub fn mmg_feed_samples(h: *mut mmg, s: *const f32, n: usize) -> c_int;
    pub fn mmg_feed_samples_f64(h: *mut mmg, s: *const f64, n: usize) -> c_int;
    pub fn mmg_set_position(h: *mut mmg, body_angle_rad: f64) -> c_int;
    pub fn mmg_set_attitude(h: *mut mmg, roll_rad: f64, pitch_rad: f64) -> c_int;
    pub fn mmg_load_calibration(h: *mut mmg, blob: *const c_void, len: usize) -> c_int;
    pub fn mmg_set_temperature(h: *mut mmg, t_celsius: f64) -> c_int;
    pub fn mmg_get_azimuth(h: *const mmg, out: *mut mmg_azimuth) -> c_int;
    pub fn mmg_read_output(h: *mut mmg, buf: *mut mmg_output, cap: usize, n: *mut usize) -> c_int;
    pub fn mmg_output_dropped(h: *const mmg) -> c_ulonglong;
    pub fn mmg_threshold(cfg: *const mmg_config, m_th: *mut f64) -> c_int;
}

// ---------------------------------------------------------------------------
// cal.h

/// Exact response of eq. (7) (`mmg_cal_response`).
#[cfg(feature = "cal")]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_cal_response {
    pub struct_size: usize,
    pub dc_r: [f64; 2],
    pub beat_r: [f64; 2],
    pub dc_q: [f64; 2],
    pub beat_q: [f64; 2],
    pub floquet_max: f64,
    pub m_th: f64,
    pub harmonics: c_int,
    pub stable: c_int,
    pub multipliers: [[f64; 2]; 2],
    pub forcing_per_rate: f64,
}

/// Temperature model of the sense axis (`mmg_cal_model`).
#[cfg(feature = "cal")]
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct mmg_cal_model {
    pub struct_size: usize,
    pub t_ref: f64,
    pub f0_hz: [f64; 4],
    pub q: [f64; 4],
    pub pump_depth: [f64; 4],
    pub pump_phase_rad: [f64; 4],
    pub scale: [f64; 4],
    pub t_min: f64,
    pub t_max: f64,
    pub grid: c_uint,
    pub npoints: c_uint,
    pub t_pts: *const f64,
    pub f0_pts: *const f64,
    pub q_pts: *const f64,
    pub m_pts: *const f64,
    pub phase_pts: *const f64,
    pub scale_pts: *const f64,
}

#[cfg(feature = "cal")]
impl Default for mmg_cal_model {
    /// All zero, pointers NULL (fill with [`mmg_cal_model_init`]).
    fn default() -> Self {
        mmg_cal_model {
            struct_size: 0,
            t_ref: 0.0,
            f0_hz: [0.0; 4],
            q: [0.0; 4],
            pump_depth: [0.0; 4],
            pump_phase_rad: [0.0; 4],
            scale: [0.0; 4],
            t_min: 0.0,
            t_max: 0.0,
            grid: 0,
            npoints: 0,
            t_pts: std::ptr::null(),
            f0_pts: std::ptr::null(),
            q_pts: std::ptr::null(),
            m_pts: std::ptr::null(),
            phase_pts: std::ptr::null(),
            scale_pts: std::ptr::null(),
        }
    }
}

/// One decoded grid point of a table (`mmg_cal_point`).
#[cfg(feature = "cal")]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_cal_point {
    pub struct_size: usize,
    pub t_celsius: f64,
    pub f0_hz: f64,
    pub q: f64,
    pub pump_depth: f64,
    pub pump_phase_rad: f64,
    pub scale: f64,
    pub dc_r: [f64; 2],
    pub beat_r: [f64; 2],
    pub dc_q: [f64; 2],
    pub beat_q: [f64; 2],
    pub floquet_max: f64,
    pub m_th: f64,
}

/// Summary of a table (`mmg_cal_table_info`).
#[cfg(feature = "cal")]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_cal_table_info {
    pub struct_size: usize,
    pub version: c_uint,
    pub points: c_uint,
    pub t_min: f64,
    pub t_max: f64,
    pub t_ref: f64,
    pub sample_rate_hz: f64,
    pub drive_freq_hz: f64,
    pub drive_phase_rad: f64,
    pub pump_freq_hz: f64,
}

#[cfg(feature = "cal")]
extern "C" {
    pub fn mmg_cal_steady(cfg: *const mmg_config, out: *mut mmg_cal_response) -> c_int;
    pub fn mmg_cal_model_init(cfg: *const mmg_config, model: *mut mmg_cal_model) -> c_int;
    pub fn mmg_cal_table_size(points: c_uint) -> usize;
    pub fn mmg_cal_table_build(cfg: *const mmg_config, model: *const mmg_cal_model,
                               buf: *mut c_void, cap: usize, len: *mut usize) -> c_int;
    pub fn mmg_cal_table_check(blob: *const c_void, len: usize, info: *mut mmg_cal_table_info)
        -> c_int;
    pub fn mmg_cal_table_point(blob: *const c_void, len: usize, i: c_uint, out: *mut mmg_cal_point)
        -> c_int;
}

// ---------------------------------------------------------------------------
// sim.h

pub const MMG_SIM_PLANT_EQ7: c_int = 0;
pub const MMG_SIM_PLANT_EQ4: c_int = 1;
pub const MMG_SIM_PLANT_EQ3: c_int = 2;

/// Opaque simulator (`mmg_sim`).
#[cfg(feature = "cal")]
#[repr(C)]
pub struct mmg_sim {
    _data: [u8; 0],
    _marker: PhantomData<(*mut u8, PhantomPinned)>,
}

/// Simulation inputs (`mmg_sim_params`); fill with [`mmg_sim_params_init`].
#[cfg(feature = "cal")]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_sim_params {
    pub struct_size: usize,
    pub device: mmg_config,
    pub plant: c_int,
    pub start_at_rest: c_int,
    pub heading_rad: f64,
    pub beta_rad: f64,
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub noise_sigma: f64,
    pub force_noise_density: f64,
    pub quadrature_rad_s: f64,
    pub feedthrough_re: f64,
    pub feedthrough_im: f64,
    pub dc_offset: f64,
    pub bias_rad_s: f64,
    pub seed: u64,
    pub drive_q: f64,
    pub inertia: [f64; 3],
    pub base_rate: [f64; 3],
    pub base_rate_dot: [f64; 3],
    pub beta_freq_hz: f64,
    pub beta_q: f64,
    pub beta_pump_ratio: f64,
    pub drive_amplitude_rad: f64,
}

/// Current truth of a simulator (`mmg_sim_truth`).
#[cfg(feature = "cal")]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct mmg_sim_truth {
    pub struct_size: usize,
    pub t_s: f64,
    pub samples: c_ulonglong,
    pub rate_rad_s: f64,
    pub heading_rad: f64,
    pub beta_rad: f64,
    pub alpha: f64,
    pub drive: f64,
    pub beta_axis: f64,
    pub body_rate: [f64; 3],
}

#[cfg(feature = "cal")]
extern "C" {
    pub fn mmg_sim_params_init(p: *mut mmg_sim_params) -> c_int;
    pub fn mmg_sim_create(p: *const mmg_sim_params, out: *mut *mut mmg_sim) -> c_int;
    pub fn mmg_sim_destroy(s: *mut mmg_sim);
    pub fn mmg_sim_generate(s: *mut mmg_sim, out: *mut f64, n: usize) -> c_int;
    pub fn mmg_sim_generate_f32(s: *mut mmg_sim, out: *mut f32, n: usize) -> c_int;
    pub fn mmg_sim_set_orientation(s: *mut mmg_sim, heading_rad: f64, beta_rad: f64,
                                   roll_rad: f64, pitch_rad: f64) -> c_int;
    pub fn mmg_sim_update(s: *mut mmg_sim, p: *const mmg_sim_params) -> c_int;
    pub fn mmg_sim_get_truth(s: *const mmg_sim, out: *mut mmg_sim_truth) -> c_int;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_of_the_linked_library_matches_the_header() {
        let v = unsafe { mmg_version() };
        assert_eq!(v / 10000, MMG_VERSION_MAJOR);
        assert!(v / 100 % 100 >= MMG_VERSION_MINOR);
    }

    #[test]
    fn config_init_fills_the_default_profile() {
        let mut c = mmg_config::default();
        assert_eq!(unsafe { mmg_config_init(&mut c) }, MMG_OK);
        assert_eq!(c.struct_size, std::mem::size_of::<mmg_config>());
        assert_eq!(c.sample_rate_hz, 100_000.0);
        assert_eq!(unsafe { mmg_config_init(std::ptr::null_mut()) }, MMG_E_NULL);
    }
}
