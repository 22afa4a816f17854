//! libmmg-cal: exact steady state of eq. (7) and calibration tables (`mmg/cal.h`).
//!
//! ```
//! use mmg::{cal, Config, Gyrocompass};
//! # fn main() -> Result<(), mmg::Error> {
//! let cfg = Config::default();
//! let r = cal::steady(&cfg)?;
//! assert!(r.stable && r.floquet_max < 1.0);
//! let blob = cal::build_table(&cfg, &cal::model_init(&cfg)?)?;
//! assert_eq!(cal::check_table(&blob)?.points, 2);
//! let mut g = Gyrocompass::new(&cfg)?;
//! g.load_calibration(&blob)?;
//! g.set_temperature(30.0)?;
//! # Ok(()) }
//! ```
use std::os::raw::c_void;

use crate::{config_check, Config, Error};
use mmg_sys as sys;

/// A complex number (re, im).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl From<[f64; 2]> for Complex {
    fn from(a: [f64; 2]) -> Complex {
        Complex { re: a[0], im: a[1] }
    }
}

/// Exact response of eq. (7) (mirror of `mmg_cal_response`); complex values in s².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// D for F_r = 1.
    pub dc_r: Complex,
    /// B for F_r = 1.
    pub beat_r: Complex,
    /// D for F_q = 1.
    pub dc_q: Complex,
    /// B for F_q = 1.
    pub beat_q: Complex,
    /// Largest Floquet multiplier modulus (< 1: stable).
    pub floquet_max: f64,
    /// First-order parametric threshold.
    pub m_th: f64,
    /// Harmonics ±K kept by Hill's method.
    pub harmonics: i32,
    /// floquet_max < 1 and pump_depth < m_th.
    pub stable: bool,
    /// The two Floquet multipliers.
    pub multipliers: [Complex; 2],
    /// Forcing per rad/s of rate, output units/s² per rad/s.
    pub forcing_per_rate: f64,
}

/// Exact steady state (Hill) and Floquet stability. An unstable
/// configuration is not an error here: `Ok` with `stable == false`, the
/// response fields NaN (the C call returns `MMG_E_THRESHOLD`).
pub fn steady(config: &Config) -> Result<Response, Error> {
    let c = config.to_sys();
    let mut r = sys::mmg_cal_response {
        struct_size: std::mem::size_of::<sys::mmg_cal_response>(),
        ..Default::default()
    };
    let rc = unsafe { sys::mmg_cal_steady(&c, &mut r) };
    if rc != sys::MMG_OK && rc != sys::MMG_E_THRESHOLD {
        let e = Error::from_code(rc, "mmg_cal_steady");
        return Err(if rc == sys::MMG_E_CONFIG { e.with_detail(config_check(&c).1) } else { e });
    }
    Ok(Response {
        dc_r: r.dc_r.into(),
        beat_r: r.beat_r.into(),
        dc_q: r.dc_q.into(),
        beat_q: r.beat_q.into(),
        floquet_max: r.floquet_max,
        m_th: r.m_th,
        harmonics: r.harmonics,
        stable: r.stable != 0,
        multipliers: [r.multipliers[0].into(), r.multipliers[1].into()],
        forcing_per_rate: r.forcing_per_rate,
    })
}

/// Tabulated model points (each becomes a grid point); equal lengths ≥ 2,
/// `t` strictly increasing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Points {
    /// Temperatures, °C.
    pub t: Vec<f64>,
    /// Sense frequency, Hz.
    pub f0_hz: Vec<f64>,
    /// Quality factor.
    pub q: Vec<f64>,
    /// Pump depth.
    pub pump_depth: Vec<f64>,
    /// Pump phase, rad.
    pub pump_phase_rad: Vec<f64>,
    /// Scale factor.
    pub scale: Vec<f64>,
}

/// Temperature model of the sense axis (mirror of `mmg_cal_model`):
/// cubic polynomials in (T − t_ref) on a uniform grid, or [`Points`].
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Reference temperature, °C.
    pub t_ref: f64,
    /// Sense frequency polynomial, Hz.
    pub f0_hz: [f64; 4],
    /// Quality factor polynomial.
    pub q: [f64; 4],
    /// Pump depth polynomial.
    pub pump_depth: [f64; 4],
    /// Pump phase polynomial, rad.
    pub pump_phase_rad: [f64; 4],
    /// Scale factor polynomial.
    pub scale: [f64; 4],
    /// Polynomial grid: lowest temperature, °C.
    pub t_min: f64,
    /// Polynomial grid: highest temperature, °C.
    pub t_max: f64,
    /// Polynomial grid: number of points, 2 … 4096.
    pub grid: u32,
    /// Tabulated points instead of the polynomials.
    pub points: Option<Points>,
}

/// A model constant at the config's values: t_ref 25 °C, 2 points over [−40, 85] °C.
pub fn model_init(config: &Config) -> Result<Model, Error> {
    let c = config.to_sys();
    let mut m = sys::mmg_cal_model {
        struct_size: std::mem::size_of::<sys::mmg_cal_model>(),
        ..Default::default()
    };
    Error::check(unsafe { sys::mmg_cal_model_init(&c, &mut m) }, "mmg_cal_model_init")?;
    Ok(Model {
        t_ref: m.t_ref,
        f0_hz: m.f0_hz,
        q: m.q,
        pump_depth: m.pump_depth,
        pump_phase_rad: m.pump_phase_rad,
        scale: m.scale,
        t_min: m.t_min,
        t_max: m.t_max,
        grid: m.grid,
        points: None,
    })
}

/// Bytes of a table with this many grid points (None for an invalid count).
pub fn table_size(points: u32) -> Option<usize> {
    match unsafe { sys::mmg_cal_table_size(points) } {
        0 => None,
        n => Some(n),
    }
}

fn model_to_sys(model: &Model) -> Result<sys::mmg_cal_model, Error> {
    let mut m = sys::mmg_cal_model {
        struct_size: std::mem::size_of::<sys::mmg_cal_model>(),
        t_ref: model.t_ref,
        f0_hz: model.f0_hz,
        q: model.q,
        pump_depth: model.pump_depth,
        pump_phase_rad: model.pump_phase_rad,
        scale: model.scale,
        t_min: model.t_min,
        t_max: model.t_max,
        grid: model.grid,
        ..Default::default()
    };
    if let Some(p) = &model.points {
        let n = p.t.len();
        if [p.f0_hz.len(), p.q.len(), p.pump_depth.len(), p.pump_phase_rad.len(), p.scale.len()]
            .iter()
            .any(|&l| l != n)
            || n > u32::MAX as usize
        {
            return Err(Error::from_code(sys::MMG_E_RANGE, "mmg_cal_table_build")
                .with_detail("tabulated model: every point vector needs the length of t"));
        }
        m.npoints = n as u32;
        m.t_pts = p.t.as_ptr();
        m.f0_pts = p.f0_hz.as_ptr();
        m.q_pts = p.q.as_ptr();
        m.m_pts = p.pump_depth.as_ptr();
        m.phase_pts = p.pump_phase_rad.as_ptr();
        m.scale_pts = p.scale.as_ptr();
    }
    Ok(m)
}

/// Build a calibration table for `config` (`mmg_cal_table_build`).
pub fn build_table(config: &Config, model: &Model) -> Result<Vec<u8>, Error> {
    let c = config.to_sys();
    let m = model_to_sys(model)?; // borrows model's vectors for the calls below
    let mut len = 0usize;
    let rc = unsafe { sys::mmg_cal_table_build(&c, &m, std::ptr::null_mut(), 0, &mut len) };
    let detail = |rc| if rc == sys::MMG_E_CONFIG { config_check(&c).1 } else { String::new() };
    if rc != sys::MMG_OK && rc != sys::MMG_E_BUFFER {
        return Err(Error::from_code(rc, "mmg_cal_table_build").with_detail(detail(rc)));
    }
    let mut buf = vec![0u8; len];
    let rc = unsafe {
        sys::mmg_cal_table_build(&c, &m, buf.as_mut_ptr() as *mut c_void, buf.len(), &mut len)
    };
    if rc != sys::MMG_OK {
        return Err(Error::from_code(rc, "mmg_cal_table_build").with_detail(detail(rc)));
    }
    buf.truncate(len);
    Ok(buf)
}

/// Summary of a table (mirror of `mmg_cal_table_info`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableInfo {
    /// Format version.
    pub version: u32,
    /// Grid points.
    pub points: u32,
    /// Lowest temperature, °C.
    pub t_min: f64,
    /// Highest temperature, °C.
    pub t_max: f64,
    /// Reference (start) temperature, °C.
    pub t_ref: f64,
    /// Configuration the table was built for: sample rate, Hz.
    pub sample_rate_hz: f64,
    /// ... drive frequency, Hz.
    pub drive_freq_hz: f64,
    /// ... drive phase, rad.
    pub drive_phase_rad: f64,
    /// ... pump frequency, Hz.
    pub pump_freq_hz: f64,
}

/// Validate a table and summarise it; errors are the `Cal*` kinds
/// `load_calibration` would give.
pub fn check_table(blob: &[u8]) -> Result<TableInfo, Error> {
    let mut i = sys::mmg_cal_table_info {
        struct_size: std::mem::size_of::<sys::mmg_cal_table_info>(),
        ..Default::default()
    };
    Error::check(
        unsafe { sys::mmg_cal_table_check(blob.as_ptr() as *const c_void, blob.len(), &mut i) },
        "mmg_cal_table_check",
    )?;
    Ok(TableInfo {
        version: i.version,
        points: i.points,
        t_min: i.t_min,
        t_max: i.t_max,
        t_ref: i.t_ref,
        sample_rate_hz: i.sample_rate_hz,
        drive_freq_hz: i.drive_freq_hz,
        drive_phase_rad: i.drive_phase_rad,
        pump_freq_hz: i.pump_freq_hz,
    })
}

/// One decoded grid point (mirror of `mmg_cal_point`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TablePoint {
    /// Temperature, °C.
    pub t_celsius: f64,
    /// Sense frequency, Hz.
    pub f0_hz: f64,
    /// Quality factor.
    pub q: f64,
    /// Pump depth.
    pub pump_depth: f64,
    /// Pump phase, rad.
    pub pump_phase_rad: f64,
    /// Scale factor.
    pub scale: f64,
    /// As [`Response::dc_r`].
    pub dc_r: Complex,
    /// As [`Response::beat_r`].
    pub beat_r: Complex,
    /// As [`Response::dc_q`].
    pub dc_q: Complex,
    /// As [`Response::beat_q`].
    pub beat_q: Complex,
    /// Largest Floquet multiplier modulus.
    pub floquet_max: f64,
    /// First-order threshold.
    pub m_th: f64,
}

/// Decode grid point `i` of a valid table (`Range` if out of range).
pub fn table_point(blob: &[u8], i: u32) -> Result<TablePoint, Error> {
    let mut p = sys::mmg_cal_point {
        struct_size: std::mem::size_of::<sys::mmg_cal_point>(),
        ..Default::default()
    };
    Error::check(
        unsafe { sys::mmg_cal_table_point(blob.as_ptr() as *const c_void, blob.len(), i, &mut p) },
        "mmg_cal_table_point",
    )?;
    Ok(TablePoint {
        t_celsius: p.t_celsius,
        f0_hz: p.f0_hz,
        q: p.q,
        pump_depth: p.pump_depth,
        pump_phase_rad: p.pump_phase_rad,
        scale: p.scale,
        dc_r: p.dc_r.into(),
        beat_r: p.beat_r.into(),
        dc_q: p.dc_q.into(),
        beat_q: p.beat_q.into(),
        floquet_max: p.floquet_max,
        m_th: p.m_th,
    })
}
