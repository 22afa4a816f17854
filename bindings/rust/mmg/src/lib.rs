//! Safe Rust API of libmmg: raw sense samples of a parametrically excited
//! MEMS gyroscope in, true-north azimuth out.
//!
//! ```no_run
//! use mmg::{Config, Gyrocompass};
//! # fn read_adc() -> Vec<f32> { vec![0.0; 1000] }
//! # fn main() -> Result<(), mmg::Error> {
//! let mut g = Gyrocompass::new(&Config { latitude_rad: 0.9737, ..Config::default() })?;
//! for _ in 0..6000 {
//!     g.feed(&read_adc())?;          // &[f32] or &[f64]
//! }
//! let az = g.azimuth()?;
//! println!("{}", az);                // CONVERGED 30.03° ± 0.07° ...
//! # Ok(()) }
//! ```
//!
//! * Units are SI (rad, rad/s, Hz, s; °C for temperatures).
//! * Every fallible call returns `Result<_, mmg::Error>`; the error carries
//!   the C code, the library's message and, for configuration errors, the
//!   `mmg_config_check` reason.
//! * [`Gyrocompass`] owns its handle (RAII: dropped = `mmg_destroy`); the
//!   calibration table it references is owned by it too.
//! * With the default `cal` feature, [`sim`] wraps the simulator and [`cal`]
//!   the exact steady state and calibration tables (libmmg-cal).
//!
//! # Threads
//!
//! [`Gyrocompass`] and [`sim::Simulator`] are `Send` but not `Sync`. The C
//! library keeps no global state and a handle is plain memory, so a handle
//! may move to, and be used from, another thread. One handle must not be
//! used by two threads at the same time, which `!Sync` (no shared `&`
//! across threads) together with `&mut self` on every mutating call
//! enforces at compile time; put it in a `Mutex` to share it. The library
//! does allow concurrent *read-only* `mmg_get_azimuth` calls, but keeping
//! the type `!Sync` leaves room for `&self` methods that are not safe
//! concurrently.
//!
//! ```compile_fail
//! fn shared<T: Sync>(_: &T) {}
//! let g = mmg::Gyrocompass::new(&mmg::Config::default()).unwrap();
//! shared(&g); // error: `Gyrocompass` is not `Sync`
//! ```
//!
//! Use after close is impossible: [`Gyrocompass::close`] consumes the value.
//!
//! ```compile_fail
//! let g = mmg::Gyrocompass::new(&mmg::Config::default()).unwrap();
//! g.close();
//! g.azimuth(); // error: use of moved value `g`
//! ```
#![warn(missing_docs)]

use std::fmt;
use std::marker::PhantomData;
use std::os::raw::{c_char, c_int};
use std::ptr::NonNull;

pub use mmg_sys as sys;

mod error;
pub use error::{code_name, strerror, Error, ErrorKind};

#[cfg(feature = "cal")]
pub mod cal;
#[cfg(feature = "cal")]
pub mod sim;

// ---------------------------------------------------------------------------
// version

/// The library version this binding is written for: (major, minor, patch).
pub const EXPECTED_VERSION: (u32, u32, u32) =
    (sys::MMG_VERSION_MAJOR, sys::MMG_VERSION_MINOR, sys::MMG_VERSION_PATCH);

/// Maximum number of distinct body angles β in one run.
pub const MAX_POSITIONS: u32 = sys::MMG_MAX_POSITIONS;

/// Version of the loaded libmmg: (major, minor, patch).
pub fn library_version() -> (u32, u32, u32) {
    let v = unsafe { sys::mmg_version() };
    (v / 10000, v / 100 % 100, v % 100)
}

/// Check the loaded library against [`EXPECTED_VERSION`] (done by every
/// constructor): same major, minor at least the binding's.
pub fn check_version() -> Result<(u32, u32, u32), Error> {
    check_version_against(EXPECTED_VERSION)
}

/// Check the loaded library against `expected` (same major, minor ≥ expected's).
///
/// ```
/// let e = mmg::check_version_against((9, 0, 0)).unwrap_err();
/// assert_eq!(e.kind(), mmg::ErrorKind::VersionMismatch);
/// ```
pub fn check_version_against(expected: (u32, u32, u32)) -> Result<(u32, u32, u32), Error> {
    let have = library_version();
    if have.0 != expected.0 || have.1 < expected.1 {
        return Err(Error::binding(
            ErrorKind::VersionMismatch,
            "mmg_version",
            format!(
                "libmmg version mismatch: the loaded library is {}.{}.{} but this binding expects \
                 {}.{}.x (same major, minor >= {})",
                have.0, have.1, have.2, expected.0, expected.1, expected.1
            ),
        ));
    }
    Ok(have)
}

/// A double formatted like C's `printf("%a")` (glibc), e.g. `0x1.8p+0`:
/// an exact, portable text form of the bits, for logs that are compared
/// across languages.
///
/// ```
/// assert_eq!(mmg::hex_float(1.5), "0x1.8p+0");
/// assert_eq!(mmg::hex_float(-0.1), "-0x1.999999999999ap-4");
/// ```
pub fn hex_float(x: f64) -> String {
    let bits = x.to_bits();
    let sign = if bits >> 63 != 0 { "-" } else { "" };
    if x.is_nan() {
        return format!("{}nan", sign);
    }
    if x.is_infinite() {
        return format!("{}inf", sign);
    }
    let e = ((bits >> 52) & 0x7ff) as i32;
    let m = bits & ((1u64 << 52) - 1);
    if e == 0 && m == 0 {
        return format!("{}0x0p+0", sign);
    }
    let (lead, exp) = if e == 0 { (0, -1022) } else { (1, e - 1023) };
    let digits = format!("{:013x}", m);
    let digits = digits.trim_end_matches('0');
    let frac = if digits.is_empty() { String::new() } else { format!(".{}", digits) };
    format!("{}0x{}{}p{}{}", sign, lead, frac, if exp < 0 { "-" } else { "+" }, exp.abs())
}

// ---------------------------------------------------------------------------
// configuration

/// Estimation method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Method {
    /// Bias-rejecting regression on the beat term (default).
    #[default]
    Model,
    /// The paper's centre-of-oscillations method (feedthrough biases it).
    Center,
}

impl Method {
    fn to_c(self) -> c_int {
        match self {
            Method::Model => sys::MMG_METHOD_MODEL,
            Method::Center => sys::MMG_METHOD_CENTER,
        }
    }
    fn from_c(v: c_int) -> Method {
        if v == sys::MMG_METHOD_CENTER { Method::Center } else { Method::Model }
    }
}

/// Runtime configuration (mirror of `mmg_config` without `struct_size`).
///
/// `Config::default()` is the library's default profile (`mmg_config_init`):
/// f_s 100 kHz, drive 2000 Hz, sense 2000 Hz with Q 1000, pump 4000.5 Hz with
/// depth 0.001, scale 100, latitude 55.79°, method MODEL, target σ 0.1°.
/// Change fields with struct-update syntax:
/// `Config { latitude_rad: 0.9, ..Config::default() }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Sense ADC sample rate f_s, Hz.
    pub sample_rate_hz: f64,
    /// Drive frequency Ω/2π, Hz.
    pub drive_freq_hz: f64,
    /// Drive phase φ_d, rad.
    pub drive_phase_rad: f64,
    /// Sense natural frequency ω0/2π, Hz.
    pub sense_freq_hz: f64,
    /// Sense quality factor Q.
    pub sense_q: f64,
    /// Pump frequency ω_m/2π, Hz.
    pub pump_freq_hz: f64,
    /// Pump depth m = Δk/k_α (below the parametric threshold).
    pub pump_depth: f64,
    /// Pump phase φ_p, rad.
    pub pump_phase_rad: f64,
    /// Unpumped steady-state amplitude of α per rad/s, output units/(rad/s).
    pub scale_factor: f64,
    /// Geodetic latitude, rad.
    pub latitude_rad: f64,
    /// Estimation method.
    pub method: Method,
    /// σ of ψ at which the state becomes CONVERGED, rad.
    pub target_sigma_rad: f64,
    /// Extra settling after `set_position` for the rotation itself, s.
    pub position_settle_s: f64,
    /// Butterworth cutoff, Hz (0 = automatic).
    pub filter_cutoff_hz: f64,
    /// Butterworth order (0 = automatic).
    pub filter_order: i32,
    /// Mixer/CIC decimation factor (0 = automatic).
    pub decimation: i32,
    /// Capacity of the output ring read by [`Gyrocompass::read_output`] (0 = none).
    pub output_ring: i32,
}

impl Default for Config {
    fn default() -> Config {
        let mut c = sys::mmg_config::default();
        let rc = unsafe { sys::mmg_config_init(&mut c) };
        debug_assert_eq!(rc, sys::MMG_OK);
        Config::from_sys(&c)
    }
}

impl Config {
    /// The C struct, `struct_size` set to this binding's size.
    pub fn to_sys(&self) -> sys::mmg_config {
        sys::mmg_config {
            struct_size: std::mem::size_of::<sys::mmg_config>(),
            sample_rate_hz: self.sample_rate_hz,
            drive_freq_hz: self.drive_freq_hz,
            drive_phase_rad: self.drive_phase_rad,
            sense_freq_hz: self.sense_freq_hz,
            sense_q: self.sense_q,
            pump_freq_hz: self.pump_freq_hz,
            pump_depth: self.pump_depth,
            pump_phase_rad: self.pump_phase_rad,
            scale_factor: self.scale_factor,
            latitude_rad: self.latitude_rad,
            method: self.method.to_c(),
            target_sigma_rad: self.target_sigma_rad,
            position_settle_s: self.position_settle_s,
            filter_cutoff_hz: self.filter_cutoff_hz,
            filter_order: self.filter_order,
            decimation: self.decimation,
            output_ring: self.output_ring,
        }
    }

    /// From the C struct.
    pub fn from_sys(c: &sys::mmg_config) -> Config {
        Config {
            sample_rate_hz: c.sample_rate_hz,
            drive_freq_hz: c.drive_freq_hz,
            drive_phase_rad: c.drive_phase_rad,
            sense_freq_hz: c.sense_freq_hz,
            sense_q: c.sense_q,
            pump_freq_hz: c.pump_freq_hz,
            pump_depth: c.pump_depth,
            pump_phase_rad: c.pump_phase_rad,
            scale_factor: c.scale_factor,
            latitude_rad: c.latitude_rad,
            method: Method::from_c(c.method),
            target_sigma_rad: c.target_sigma_rad,
            position_settle_s: c.position_settle_s,
            filter_cutoff_hz: c.filter_cutoff_hz,
            filter_order: c.filter_order,
            decimation: c.decimation,
            output_ring: c.output_ring,
        }
    }

    /// Validate (`mmg_config_check`); the error's [`Error::detail`] names the
    /// field, its value and the bound it breaks.
    pub fn check(&self) -> Result<(), Error> {
        let (rc, why) = config_check(&self.to_sys());
        Error::check(rc, "mmg_config_check").map_err(|e| e.with_detail(why))
    }

    /// First-order parametric threshold m_th of this configuration.
    pub fn threshold(&self) -> Result<f64, Error> {
        let mut m = 0.0;
        Error::check(unsafe { sys::mmg_threshold(&self.to_sys(), &mut m) }, "mmg_threshold")?;
        Ok(m)
    }

    /// Bytes of memory a handle for this configuration needs.
    pub fn footprint(&self) -> Result<usize, Error> {
        match unsafe { sys::mmg_footprint(&self.to_sys()) } {
            0 => self.check().map(|_| 0),
            n => Ok(n),
        }
    }
}

/// `mmg_config_check` code and reason.
pub(crate) fn config_check(c: &sys::mmg_config) -> (c_int, String) {
    let mut buf = [0 as c_char; 512];
    let rc = unsafe { sys::mmg_config_check(c, buf.as_mut_ptr(), buf.len()) };
    let s = unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) }.to_string_lossy().into_owned();
    (rc, s)
}

// ---------------------------------------------------------------------------
// results

/// Estimator state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    /// Transients are being waited out; no estimate yet.
    Settling,
    /// An azimuth is available; σ is still above the target.
    Estimating,
    /// σ is at or below `target_sigma_rad`.
    Converged,
    /// A state this binding does not know (from a newer library).
    Other(i32),
}

impl State {
    fn from_c(v: c_int) -> State {
        match v {
            sys::MMG_STATE_SETTLING => State::Settling,
            sys::MMG_STATE_ESTIMATING => State::Estimating,
            sys::MMG_STATE_CONVERGED => State::Converged,
            o => State::Other(o),
        }
    }

    /// The C value (`MMG_STATE_*`).
    pub fn raw(self) -> i32 {
        match self {
            State::Settling => sys::MMG_STATE_SETTLING,
            State::Estimating => sys::MMG_STATE_ESTIMATING,
            State::Converged => sys::MMG_STATE_CONVERGED,
            State::Other(o) => o,
        }
    }

    /// "SETTLING", "ESTIMATING", "CONVERGED" (or "STATE_n").
    pub fn name(self) -> String {
        match self {
            State::Settling => "SETTLING".into(),
            State::Estimating => "ESTIMATING".into(),
            State::Converged => "CONVERGED".into(),
            State::Other(o) => format!("STATE_{}", o),
        }
    }
}

/// Result flags (`MMG_FLAG_*`), a bit set.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Flags(pub u32);

impl Flags {
    /// Single direction: ψ and π − ψ − 2β fit equally.
    pub const AMBIGUOUS: Flags = Flags(sys::MMG_FLAG_AMBIGUOUS);
    /// Non-finite or out-of-range samples were rejected.
    pub const REJECTED: Flags = Flags(sys::MMG_FLAG_REJECTED);
    /// The e^{−iΔt} coefficient is significant.
    pub const MODEL_MISMATCH: Flags = Flags(sys::MMG_FLAG_MODEL_MISMATCH);
    /// |rate| exceeds the horizontal Earth rate; azimuth clamped.
    pub const OUT_OF_RANGE: Flags = Flags(sys::MMG_FLAG_OUT_OF_RANGE);
    /// Roll/pitch compensation applied.
    pub const TILT: Flags = Flags(sys::MMG_FLAG_TILT);
    /// Three or more directions: mechanical bias estimated.
    pub const BIAS_ESTIMATED: Flags = Flags(sys::MMG_FLAG_BIAS_ESTIMATED);
    /// The current position is still settling.
    pub const POSITION_SETTLING: Flags = Flags(sys::MMG_FLAG_POSITION_SETTLING);
    /// A calibration table is loaded.
    pub const CALIBRATED: Flags = Flags(sys::MMG_FLAG_CALIBRATED);

    const NAMES: [(Flags, &'static str); 8] = [
        (Flags::AMBIGUOUS, "AMBIGUOUS"),
        (Flags::REJECTED, "REJECTED"),
        (Flags::MODEL_MISMATCH, "MODEL_MISMATCH"),
        (Flags::OUT_OF_RANGE, "OUT_OF_RANGE"),
        (Flags::TILT, "TILT"),
        (Flags::BIAS_ESTIMATED, "BIAS_ESTIMATED"),
        (Flags::POSITION_SETTLING, "POSITION_SETTLING"),
        (Flags::CALIBRATED, "CALIBRATED"),
    ];

    /// True if every bit of `other` is set.
    pub fn contains(self, other: Flags) -> bool {
        self.0 & other.0 == other.0
    }

    /// True if no bit is set.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The raw bits.
    pub fn bits(self) -> u32 {
        self.0
    }
}

impl std::ops::BitOr for Flags {
    type Output = Flags;
    fn bitor(self, o: Flags) -> Flags {
        Flags(self.0 | o.0)
    }
}

impl fmt::Display for Flags {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut names: Vec<String> =
            Flags::NAMES.iter().filter(|(b, _)| self.contains(*b)).map(|(_, n)| n.to_string()).collect();
        let known = Flags::NAMES.iter().fold(0, |a, (b, _)| a | b.0);
        if self.0 & !known != 0 {
            names.push(format!("{:#x}", self.0 & !known));
        }
        if names.is_empty() {
            f.write_str("0")
        } else {
            f.write_str(&names.join("|"))
        }
    }
}

impl fmt::Debug for Flags {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Flags({})", self)
    }
}

/// The current estimate and diagnostics (mirror of `mmg_azimuth`), SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Azimuth {
    /// Estimator state.
    pub state: State,
    /// Result flags.
    pub flags: Flags,
    /// Heading ψ of the reference position (β = 0), rad, in [0, 2π); NaN while settling.
    pub azimuth_rad: f64,
    /// 1-σ of `azimuth_rad`, rad; +inf while settling.
    pub sigma_rad: f64,
    /// Sense-axis rate at the current position (bias included), rad/s.
    pub rate_rad_s: f64,
    /// 1-σ of `rate_rad_s`, rad/s.
    pub rate_sigma_rad_s: f64,
    /// Quadrature at the current position, rate-equivalent rad/s.
    pub quadrature_rad_s: f64,
    /// Centre of oscillations of U_x, output units.
    pub center: f64,
    /// Swing of U_x at the beat frequency, output units.
    pub swing: f64,
    /// Time since create/reset, s.
    pub elapsed_s: f64,
    /// Samples fed since create/reset (rejected ones included).
    pub samples: u64,
    /// Samples rejected as non-finite or out of range.
    pub rejected: u64,
    /// Distinct body angles β contributing data.
    pub positions: u32,
    /// The other solution when ambiguous, rad; else equal to `azimuth_rad`.
    pub azimuth_alt_rad: f64,
    /// 1-σ of `quadrature_rad_s`, rad/s.
    pub quadrature_sigma_rad_s: f64,
    /// Estimated drive feedthrough, real part, output units.
    pub feedthrough_re: f64,
    /// Estimated drive feedthrough, imaginary part, output units.
    pub feedthrough_im: f64,
    /// Mechanical rate bias, rad/s (with BIAS_ESTIMATED; else 0).
    pub bias_rad_s: f64,
    /// 1-σ of `bias_rad_s`, rad/s.
    pub bias_sigma_rad_s: f64,
    /// χ² (2 dof) of the e^{−iΔt} coefficient at the current position.
    pub mismatch_chi2: f64,
    /// Time still to settle at the current position, s.
    pub settle_remaining_s: f64,
    /// Samples of the current position used by the regression.
    pub used: u64,
}

impl Azimuth {
    fn from_sys(a: &sys::mmg_azimuth) -> Azimuth {
        Azimuth {
            state: State::from_c(a.state),
            flags: Flags(a.flags),
            azimuth_rad: a.azimuth_rad,
            sigma_rad: a.sigma_rad,
            rate_rad_s: a.rate_rad_s,
            rate_sigma_rad_s: a.rate_sigma_rad_s,
            quadrature_rad_s: a.quadrature_rad_s,
            center: a.center,
            swing: a.swing,
            elapsed_s: a.elapsed_s,
            samples: a.samples,
            rejected: a.rejected,
            positions: a.positions,
            azimuth_alt_rad: a.azimuth_alt_rad,
            quadrature_sigma_rad_s: a.quadrature_sigma_rad_s,
            feedthrough_re: a.feedthrough_re,
            feedthrough_im: a.feedthrough_im,
            bias_rad_s: a.bias_rad_s,
            bias_sigma_rad_s: a.bias_sigma_rad_s,
            mismatch_chi2: a.mismatch_chi2,
            settle_remaining_s: a.settle_remaining_s,
            used: a.used,
        }
    }

    /// `azimuth_rad` in degrees.
    pub fn azimuth_deg(&self) -> f64 {
        self.azimuth_rad.to_degrees()
    }

    /// `sigma_rad` in degrees.
    pub fn sigma_deg(&self) -> f64 {
        self.sigma_rad.to_degrees()
    }

    /// True when the single-direction ambiguity flag is set.
    pub fn is_ambiguous(&self) -> bool {
        self.flags.contains(Flags::AMBIGUOUS)
    }

    /// True when the state is CONVERGED.
    pub fn is_converged(&self) -> bool {
        self.state == State::Converged
    }
}

impl fmt::Display for Azimuth {
    /// `ESTIMATING 29.975° ± 0.148° (or 150.025°), rate -2.04834e-5 ± 9.2e-8 rad/s, ...`
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.state == State::Settling {
            write!(f, "SETTLING, {:.3} s more", self.settle_remaining_s)?;
        } else {
            write!(f, "{} {:.3}° ± {:.3}°", self.state.name(), self.azimuth_deg(), self.sigma_deg())?;
            if self.is_ambiguous() {
                write!(f, " (or {:.3}°)", self.azimuth_alt_rad.to_degrees())?;
            }
        }
        write!(
            f,
            ", rate {:.6e} ± {:.1e} rad/s, positions {}, {:.3} s, {} samples, {} rejected, flags {}",
            self.rate_rad_s, self.rate_sigma_rad_s, self.positions, self.elapsed_s, self.samples,
            self.rejected, self.flags
        )
    }
}

/// One decimated, filtered output z (the C struct `mmg_output`).
pub type Output = sys::mmg_output;

// ---------------------------------------------------------------------------
// the handle

mod private {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A sample type the library accepts: `f32` (`mmg_feed_samples`) or `f64`
/// (`mmg_feed_samples_f64`).
pub trait Sample: private::Sealed + Copy {
    #[doc(hidden)]
    unsafe fn feed_raw(h: *mut sys::mmg, s: &[Self]) -> (c_int, &'static str);
}

impl Sample for f32 {
    unsafe fn feed_raw(h: *mut sys::mmg, s: &[f32]) -> (c_int, &'static str) {
        (sys::mmg_feed_samples(h, s.as_ptr(), s.len()), "mmg_feed_samples")
    }
}

impl Sample for f64 {
    unsafe fn feed_raw(h: *mut sys::mmg, s: &[f64]) -> (c_int, &'static str) {
        (sys::mmg_feed_samples_f64(h, s.as_ptr(), s.len()), "mmg_feed_samples_f64")
    }
}

/// A libmmg handle: feed sense samples, read the true-north azimuth.
///
/// Dropping it destroys the handle. `Send`, not `Sync`: see the crate
/// documentation.
pub struct Gyrocompass {
    h: NonNull<sys::mmg>,
    config: Config,
    // the table mmg_load_calibration() references (it does not copy it)
    calibration: Option<Box<[u8]>>,
    _not_sync: PhantomData<*mut ()>,
}

// SAFETY: the library has no global state and a handle is plain memory
// owned by this value; moving it to another thread is fine. Concurrent use
// is prevented by `!Sync` and `&mut self` on every mutating method.
unsafe impl Send for Gyrocompass {}

impl Gyrocompass {
    /// Create a handle (`mmg_create`) after checking the library version.
    ///
    /// Errors: `Config`/`Threshold` with the `mmg_config_check` reason as
    /// [`Error::detail`], `NoMemory`, `VersionMismatch`.
    pub fn new(config: &Config) -> Result<Gyrocompass, Error> {
        check_version()?;
        let c = config.to_sys();
        let mut h: *mut sys::mmg = std::ptr::null_mut();
        let rc = unsafe { sys::mmg_create(&c, &mut h) };
        if rc != sys::MMG_OK {
            let e = Error::from_code(rc, "mmg_create");
            return Err(if e.kind().is_config() || e.kind() == ErrorKind::StructSize {
                e.with_detail(config_check(&c).1)
            } else {
                e
            });
        }
        let h = NonNull::new(h).ok_or_else(|| Error::from_code(sys::MMG_E_NULL, "mmg_create"))?;
        Ok(Gyrocompass { h, config: *config, calibration: None, _not_sync: PhantomData })
    }

    /// The configuration the handle was created with.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// Feed consecutive raw sense samples, `&[f32]` or `&[f64]`.
    ///
    /// Non-finite samples (and |s| > 1e30) are not an error: they are counted
    /// in [`Azimuth::rejected`], raise [`Flags::REJECTED`] and are treated as
    /// missing. Results are bit-identical whatever the chunking.
    pub fn feed<S: Sample>(&mut self, samples: &[S]) -> Result<(), Error> {
        if samples.is_empty() {
            return Ok(());
        }
        let (rc, f) = unsafe { S::feed_raw(self.h.as_ptr(), samples) };
        Error::check(rc, f)
    }

    /// Feed single-precision samples (`mmg_feed_samples`).
    pub fn feed_f32(&mut self, samples: &[f32]) -> Result<(), Error> {
        self.feed(samples)
    }

    /// Feed double-precision samples (`mmg_feed_samples_f64`).
    pub fn feed_f64(&mut self, samples: &[f64]) -> Result<(), Error> {
        self.feed(samples)
    }

    /// Announce the move to turntable angle β, rad (finite, |β| ≤ 1e3).
    /// Errors: `Range`, `Positions` (a ninth distinct position).
    pub fn set_position(&mut self, beta_rad: f64) -> Result<(), Error> {
        Error::check(unsafe { sys::mmg_set_position(self.h.as_ptr(), beta_rad) }, "mmg_set_position")
    }

    /// Roll and pitch at the current position, rad (|·| < π/2). Errors: `Range`, `Positions`.
    pub fn set_attitude(&mut self, roll_rad: f64, pitch_rad: f64) -> Result<(), Error> {
        Error::check(unsafe { sys::mmg_set_attitude(self.h.as_ptr(), roll_rad, pitch_rad) },
                     "mmg_set_attitude")
    }

    /// Load a calibration table (from [`cal::build_table`]).
    ///
    /// The library references the table instead of copying it, so the handle
    /// keeps its own copy of `blob` for as long as it is in use. On error the
    /// handle is unchanged (the previous table stays loaded). Errors: the
    /// `Cal*` kinds, `Threshold`.
    pub fn load_calibration(&mut self, blob: &[u8]) -> Result<(), Error> {
        let owned: Box<[u8]> = blob.into();
        let rc = unsafe {
            sys::mmg_load_calibration(self.h.as_ptr(), owned.as_ptr() as *const _, owned.len())
        };
        Error::check(rc, "mmg_load_calibration")?;
        self.calibration = Some(owned); // the old table is released only now
        Ok(())
    }

    /// The loaded calibration table, if any.
    pub fn calibration(&self) -> Option<&[u8]> {
        self.calibration.as_deref()
    }

    /// Set the device temperature, °C. Errors: `Range`, `NoCalibration`, `Temperature`.
    pub fn set_temperature(&mut self, t_celsius: f64) -> Result<(), Error> {
        Error::check(unsafe { sys::mmg_set_temperature(self.h.as_ptr(), t_celsius) },
                     "mmg_set_temperature")
    }

    /// Restart the stream; configuration, calibration and temperature are kept.
    pub fn reset(&mut self) -> Result<(), Error> {
        Error::check(unsafe { sys::mmg_reset(self.h.as_ptr()) }, "mmg_reset")
    }

    /// The current estimate (`mmg_get_azimuth`).
    pub fn azimuth(&self) -> Result<Azimuth, Error> {
        let mut a = sys::mmg_azimuth {
            struct_size: std::mem::size_of::<sys::mmg_azimuth>(),
            ..Default::default()
        };
        Error::check(unsafe { sys::mmg_get_azimuth(self.h.as_ptr(), &mut a) }, "mmg_get_azimuth")?;
        Ok(Azimuth::from_sys(&a))
    }

    /// Move the oldest decimated outputs from the ring into `buf`; returns
    /// how many were written (needs `output_ring > 0` in the config).
    pub fn read_output(&mut self, buf: &mut [Output]) -> Result<usize, Error> {
        let mut n = 0usize;
        Error::check(
            unsafe { sys::mmg_read_output(self.h.as_ptr(), buf.as_mut_ptr(), buf.len(), &mut n) },
            "mmg_read_output",
        )?;
        Ok(n)
    }

    /// Every queued output.
    pub fn drain_output(&mut self) -> Result<Vec<Output>, Error> {
        let mut all = Vec::new();
        let mut buf = vec![Output::default(); 1024];
        loop {
            let n = self.read_output(&mut buf)?;
            all.extend_from_slice(&buf[..n]);
            if n < buf.len() {
                return Ok(all);
            }
        }
    }

    /// Ring outputs overwritten before they were read.
    pub fn output_dropped(&self) -> u64 {
        unsafe { sys::mmg_output_dropped(self.h.as_ptr()) }
    }

    /// Destroy the handle now (the same as dropping it).
    pub fn close(self) {}

    /// The raw handle, for calls this crate does not wrap. It stays owned by `self`.
    pub fn as_raw(&self) -> *mut sys::mmg {
        self.h.as_ptr()
    }
}

impl Drop for Gyrocompass {
    fn drop(&mut self) {
        unsafe { sys::mmg_destroy(self.h.as_ptr()) };
        // self.calibration is released after the handle that referenced it
    }
}

impl fmt::Debug for Gyrocompass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Gyrocompass")
            .field("config", &self.config)
            .field("calibrated", &self.calibration.is_some())
            .finish()
    }
}

/// The README examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
