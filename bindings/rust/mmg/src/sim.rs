//! The libmmg-cal time-domain simulator (`mmg/sim.h`).
//!
//! ```
//! use mmg::sim::{SimParams, Simulator};
//! # fn main() -> Result<(), mmg::Error> {
//! let p = SimParams { heading_rad: 0.5, noise_sigma: 0.005, seed: 7, ..SimParams::default() };
//! let mut sim = Simulator::new(&p)?;
//! let x: Vec<f32> = sim.generate(100_000)?;    // 1 s at 100 kHz
//! assert_eq!(sim.truth()?.samples, 100_000);
//! # let _ = x; Ok(()) }
//! ```
use std::marker::PhantomData;
use std::os::raw::c_int;
use std::ptr::NonNull;

use crate::{check_version, config_check, Config, Error, ErrorKind};
use mmg_sys as sys;

/// Plant model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Plant {
    /// Normalized sense equation (7) (default).
    #[default]
    Eq7,
    /// Reduced model (4): the drive equation integrated from rest.
    Eq4,
    /// Full linearized 3-DOF model (3) with base rates.
    Eq3,
}

impl Plant {
    fn to_c(self) -> c_int {
        match self {
            Plant::Eq7 => sys::MMG_SIM_PLANT_EQ7,
            Plant::Eq4 => sys::MMG_SIM_PLANT_EQ4,
            Plant::Eq3 => sys::MMG_SIM_PLANT_EQ3,
        }
    }
    fn from_c(v: c_int) -> Plant {
        match v {
            sys::MMG_SIM_PLANT_EQ4 => Plant::Eq4,
            sys::MMG_SIM_PLANT_EQ3 => Plant::Eq3,
            _ => Plant::Eq7,
        }
    }
}

/// Simulation inputs (mirror of `mmg_sim_params`). `default()` is
/// `mmg_sim_params_init`: the runtime default profile, plant eq. (7), start
/// at rest, heading 0, no noise or error terms, seed 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimParams {
    /// The device (rates, frequencies, phases, Q, pump, scale, latitude).
    pub device: Config,
    /// Plant model.
    pub plant: Plant,
    /// Start with α = α' = 0 (the mechanical transient appears).
    pub start_at_rest: bool,
    /// True heading ψ, rad.
    pub heading_rad: f64,
    /// Turntable angle β, rad.
    pub beta_rad: f64,
    /// Roll φ, rad.
    pub roll_rad: f64,
    /// Pitch θ, rad.
    pub pitch_rad: f64,
    /// White pickoff noise σ per sample, output units.
    pub noise_sigma: f64,
    /// Thermomechanical force noise density, (output units/s²)/√Hz.
    pub force_noise_density: f64,
    /// Quadrature, rate-equivalent rad/s.
    pub quadrature_rad_s: f64,
    /// Drive feedthrough, real part, output units.
    pub feedthrough_re: f64,
    /// Drive feedthrough, imaginary part, output units.
    pub feedthrough_im: f64,
    /// DC offset, output units.
    pub dc_offset: f64,
    /// Mechanical rate bias, rad/s.
    pub bias_rad_s: f64,
    /// PRNG seed.
    pub seed: u64,
    /// Drive-mode quality factor (eq. 4/3).
    pub drive_q: f64,
    /// Principal moments of inertia A, B, C (eq. 3).
    pub inertia: [f64; 3],
    /// Base angular rate in body axes, rad/s.
    pub base_rate: [f64; 3],
    /// Its time derivative, rad/s².
    pub base_rate_dot: [f64; 3],
    /// β-axis natural frequency, Hz (0 = device sense frequency; eq. 3).
    pub beta_freq_hz: f64,
    /// β-axis quality factor (0 = device sense Q; eq. 3).
    pub beta_q: f64,
    /// β-axis pump depth as a multiple of the device's (eq. 3).
    pub beta_pump_ratio: f64,
    /// Physical drive amplitude γ0, rad (eq. 3).
    pub drive_amplitude_rad: f64,
}

impl Default for SimParams {
    fn default() -> SimParams {
        let mut p = sys::mmg_sim_params::default();
        let rc = unsafe { sys::mmg_sim_params_init(&mut p) };
        debug_assert_eq!(rc, sys::MMG_OK);
        SimParams::from_sys(&p)
    }
}

impl SimParams {
    /// The C struct (`struct_size` set).
    pub fn to_sys(&self) -> sys::mmg_sim_params {
        sys::mmg_sim_params {
            struct_size: std::mem::size_of::<sys::mmg_sim_params>(),
            device: self.device.to_sys(),
            plant: self.plant.to_c(),
            start_at_rest: self.start_at_rest as c_int,
            heading_rad: self.heading_rad,
            beta_rad: self.beta_rad,
            roll_rad: self.roll_rad,
            pitch_rad: self.pitch_rad,
            noise_sigma: self.noise_sigma,
            force_noise_density: self.force_noise_density,
            quadrature_rad_s: self.quadrature_rad_s,
            feedthrough_re: self.feedthrough_re,
            feedthrough_im: self.feedthrough_im,
            dc_offset: self.dc_offset,
            bias_rad_s: self.bias_rad_s,
            seed: self.seed,
            drive_q: self.drive_q,
            inertia: self.inertia,
            base_rate: self.base_rate,
            base_rate_dot: self.base_rate_dot,
            beta_freq_hz: self.beta_freq_hz,
            beta_q: self.beta_q,
            beta_pump_ratio: self.beta_pump_ratio,
            drive_amplitude_rad: self.drive_amplitude_rad,
        }
    }

    /// From the C struct.
    pub fn from_sys(p: &sys::mmg_sim_params) -> SimParams {
        SimParams {
            device: Config::from_sys(&p.device),
            plant: Plant::from_c(p.plant),
            start_at_rest: p.start_at_rest != 0,
            heading_rad: p.heading_rad,
            beta_rad: p.beta_rad,
            roll_rad: p.roll_rad,
            pitch_rad: p.pitch_rad,
            noise_sigma: p.noise_sigma,
            force_noise_density: p.force_noise_density,
            quadrature_rad_s: p.quadrature_rad_s,
            feedthrough_re: p.feedthrough_re,
            feedthrough_im: p.feedthrough_im,
            dc_offset: p.dc_offset,
            bias_rad_s: p.bias_rad_s,
            seed: p.seed,
            drive_q: p.drive_q,
            inertia: p.inertia,
            base_rate: p.base_rate,
            base_rate_dot: p.base_rate_dot,
            beta_freq_hz: p.beta_freq_hz,
            beta_q: p.beta_q,
            beta_pump_ratio: p.beta_pump_ratio,
            drive_amplitude_rad: p.drive_amplitude_rad,
        }
    }
}

/// Current truth of a simulator (mirror of `mmg_sim_truth`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truth {
    /// Time of the next sample, s.
    pub t_s: f64,
    /// Samples generated so far.
    pub samples: u64,
    /// Sense-axis rate driving the Coriolis term now, rad/s.
    pub rate_rad_s: f64,
    /// Heading, rad.
    pub heading_rad: f64,
    /// Turntable angle β, rad.
    pub beta_rad: f64,
    /// α at the last sample, output units.
    pub alpha: f64,
    /// Drive angle γ/γ0 at the last sample.
    pub drive: f64,
    /// β-axis deflection at the last sample (eq. 3), output units.
    pub beta_axis: f64,
    /// Total body rate in body axes, rad/s.
    pub body_rate: [f64; 3],
}

mod private {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A type the simulator generates: `f32` (`mmg_sim_generate_f32`) or `f64`.
pub trait SimSample: private::Sealed + Copy + Default {
    #[doc(hidden)]
    unsafe fn generate_raw(s: *mut sys::mmg_sim, out: &mut [Self]) -> (c_int, &'static str);
}

impl SimSample for f32 {
    unsafe fn generate_raw(s: *mut sys::mmg_sim, out: &mut [f32]) -> (c_int, &'static str) {
        (sys::mmg_sim_generate_f32(s, out.as_mut_ptr(), out.len()), "mmg_sim_generate_f32")
    }
}

impl SimSample for f64 {
    unsafe fn generate_raw(s: *mut sys::mmg_sim, out: &mut [f64]) -> (c_int, &'static str) {
        (sys::mmg_sim_generate(s, out.as_mut_ptr(), out.len()), "mmg_sim_generate")
    }
}

/// A simulator (RAII; `Send`, not `Sync`, like [`crate::Gyrocompass`]).
pub struct Simulator {
    h: NonNull<sys::mmg_sim>,
    params: SimParams,
    _not_sync: PhantomData<*mut ()>,
}

// SAFETY: as for Gyrocompass: no global state, exclusive use via &mut self.
unsafe impl Send for Simulator {}

fn device_reason(p: &sys::mmg_sim_params) -> String {
    // the simulator does not check the method/filter/ring fields
    let d = sys::mmg_config {
        method: 0,
        filter_cutoff_hz: 0.0,
        filter_order: 0,
        decimation: 0,
        output_ring: 0,
        ..p.device
    };
    config_check(&d).1
}

impl Simulator {
    /// Create a simulator (`mmg_sim_create`). Errors: `Range` for a
    /// simulation field, `Config`/`Threshold` for the device (with the reason).
    pub fn new(params: &SimParams) -> Result<Simulator, Error> {
        check_version()?;
        let p = params.to_sys();
        let mut h: *mut sys::mmg_sim = std::ptr::null_mut();
        let rc = unsafe { sys::mmg_sim_create(&p, &mut h) };
        if rc != sys::MMG_OK {
            return Err(Error::from_code(rc, "mmg_sim_create").with_detail(device_reason(&p)));
        }
        let h = NonNull::new(h).ok_or_else(|| Error::from_code(sys::MMG_E_NULL, "mmg_sim_create"))?;
        Ok(Simulator { h, params: *params, _not_sync: PhantomData })
    }

    /// The current parameters.
    pub fn params(&self) -> &SimParams {
        &self.params
    }

    /// The next `n` samples, `Vec<f32>` or `Vec<f64>`.
    pub fn generate<S: SimSample>(&mut self, n: usize) -> Result<Vec<S>, Error> {
        let mut v = vec![S::default(); n];
        self.fill(&mut v)?;
        Ok(v)
    }

    /// Fill `out` with the next samples.
    pub fn fill<S: SimSample>(&mut self, out: &mut [S]) -> Result<(), Error> {
        if out.is_empty() {
            return Ok(());
        }
        let (rc, f) = unsafe { S::generate_raw(self.h.as_ptr(), out) };
        Error::check(rc, f)
    }

    /// Change heading, turntable angle and attitude from the next sample on.
    pub fn set_orientation(&mut self, heading_rad: f64, beta_rad: f64, roll_rad: f64,
                           pitch_rad: f64) -> Result<(), Error> {
        Error::check(
            unsafe { sys::mmg_sim_set_orientation(self.h.as_ptr(), heading_rad, beta_rad, roll_rad,
                                                  pitch_rad) },
            "mmg_sim_set_orientation",
        )?;
        self.params.heading_rad = heading_rad;
        self.params.beta_rad = beta_rad;
        self.params.roll_rad = roll_rad;
        self.params.pitch_rad = pitch_rad;
        Ok(())
    }

    /// Replace the parameters from the next sample on, keeping the clock and
    /// the mechanical state; on error the simulator is unchanged.
    pub fn update(&mut self, params: &SimParams) -> Result<(), Error> {
        let p = params.to_sys();
        let rc = unsafe { sys::mmg_sim_update(self.h.as_ptr(), &p) };
        if rc != sys::MMG_OK {
            let e = Error::from_code(rc, "mmg_sim_update");
            return Err(if e.kind() == ErrorKind::Range { e } else { e.with_detail(device_reason(&p)) });
        }
        self.params = *params;
        Ok(())
    }

    /// The simulator's current truth.
    pub fn truth(&self) -> Result<Truth, Error> {
        let mut t = sys::mmg_sim_truth {
            struct_size: std::mem::size_of::<sys::mmg_sim_truth>(),
            ..Default::default()
        };
        Error::check(unsafe { sys::mmg_sim_get_truth(self.h.as_ptr(), &mut t) }, "mmg_sim_get_truth")?;
        Ok(Truth {
            t_s: t.t_s,
            samples: t.samples,
            rate_rad_s: t.rate_rad_s,
            heading_rad: t.heading_rad,
            beta_rad: t.beta_rad,
            alpha: t.alpha,
            drive: t.drive,
            beta_axis: t.beta_axis,
            body_rate: t.body_rate,
        })
    }

    /// Release the simulator now (the same as dropping it).
    pub fn close(self) {}
}

impl Drop for Simulator {
    fn drop(&mut self) {
        unsafe { sys::mmg_sim_destroy(self.h.as_ptr()) }
    }
}

impl std::fmt::Debug for Simulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulator").field("params", &self.params).finish()
    }
}
