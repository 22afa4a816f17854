//! [`Error`]: a failing C call (code, `mmg_strerror` text, function and
//! detail) or a binding-level failure (version mismatch).
use std::ffi::CStr;
use std::fmt;

use mmg_sys as sys;

/// What went wrong, one variant per `MMG_E_*` code plus the binding's own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// `MMG_E_NULL`: a required pointer was NULL (a binding bug).
    Null,
    /// `MMG_E_STRUCT_SIZE`: the library does not know a struct of this size.
    StructSize,
    /// `MMG_E_RANGE`: an argument is non-finite or out of range.
    Range,
    /// `MMG_E_CONFIG`: invalid configuration ([`Error::detail`] says why).
    Config,
    /// `MMG_E_THRESHOLD`: pump depth at or above the parametric threshold.
    Threshold,
    /// `MMG_E_NOMEM`: allocation failed.
    NoMemory,
    /// `MMG_E_BUFFER`: caller buffer too small.
    Buffer,
    /// `MMG_E_ALIGN`: caller buffer misaligned.
    Align,
    /// `MMG_E_POSITIONS`: more than `MMG_MAX_POSITIONS` positions.
    Positions,
    /// `MMG_E_NUMERIC`: a numerical computation failed.
    Numeric,
    /// `MMG_E_CAL_MAGIC`: not a libmmg table.
    CalMagic,
    /// `MMG_E_CAL_VERSION`: unsupported table format version.
    CalVersion,
    /// `MMG_E_CAL_TRUNCATED`: table shorter than its header says.
    CalTruncated,
    /// `MMG_E_CAL_CRC`: CRC-32 mismatch (corrupt table).
    CalCrc,
    /// `MMG_E_CAL_FIELD`: a table field is out of range.
    CalField,
    /// `MMG_E_CAL_MISMATCH`: table built for another configuration.
    CalMismatch,
    /// `MMG_E_NO_CALIBRATION`: no table loaded.
    NoCalibration,
    /// `MMG_E_TEMPERATURE`: temperature outside the table.
    Temperature,
    /// `MMG_E_UNIDENTIFIABLE`: calibration fit cannot separate the parameters.
    Unidentifiable,
    /// `MMG_E_NO_CONVERGENCE`: calibration fit diverged.
    NoConvergence,
    /// `MMG_E_INCONSISTENT`: calibration runs contradict each other.
    Inconsistent,
    /// The loaded library's `mmg_version()` is not one this binding supports.
    VersionMismatch,
    /// A code this binding does not know (from a newer library).
    Unknown,
}

impl ErrorKind {
    /// The kind of a C error code.
    pub fn from_code(code: i32) -> ErrorKind {
        use ErrorKind::*;
        match code {
            sys::MMG_E_NULL => Null,
            sys::MMG_E_STRUCT_SIZE => StructSize,
            sys::MMG_E_RANGE => Range,
            sys::MMG_E_CONFIG => Config,
            sys::MMG_E_THRESHOLD => Threshold,
            sys::MMG_E_NOMEM => NoMemory,
            sys::MMG_E_BUFFER => Buffer,
            sys::MMG_E_ALIGN => Align,
            sys::MMG_E_POSITIONS => Positions,
            sys::MMG_E_NUMERIC => Numeric,
            sys::MMG_E_CAL_MAGIC => CalMagic,
            sys::MMG_E_CAL_VERSION => CalVersion,
            sys::MMG_E_CAL_TRUNCATED => CalTruncated,
            sys::MMG_E_CAL_CRC => CalCrc,
            sys::MMG_E_CAL_FIELD => CalField,
            sys::MMG_E_CAL_MISMATCH => CalMismatch,
            sys::MMG_E_NO_CALIBRATION => NoCalibration,
            sys::MMG_E_TEMPERATURE => Temperature,
            sys::MMG_E_UNIDENTIFIABLE => Unidentifiable,
            sys::MMG_E_NO_CONVERGENCE => NoConvergence,
            sys::MMG_E_INCONSISTENT => Inconsistent,
            _ => Unknown,
        }
    }

    /// True for the calibration-blob errors (`MMG_E_CAL_*`).
    pub fn is_calibration(self) -> bool {
        use ErrorKind::*;
        matches!(self, CalMagic | CalVersion | CalTruncated | CalCrc | CalField | CalMismatch)
    }

    /// True for an invalid configuration (Config or Threshold).
    pub fn is_config(self) -> bool {
        matches!(self, ErrorKind::Config | ErrorKind::Threshold)
    }
}

/// The `MMG_E_*` name of a code ("" for MMG_OK's absence of a name).
pub fn code_name(code: i32) -> &'static str {
    match code {
        sys::MMG_OK => "MMG_OK",
        sys::MMG_E_NULL => "MMG_E_NULL",
        sys::MMG_E_STRUCT_SIZE => "MMG_E_STRUCT_SIZE",
        sys::MMG_E_RANGE => "MMG_E_RANGE",
        sys::MMG_E_CONFIG => "MMG_E_CONFIG",
        sys::MMG_E_THRESHOLD => "MMG_E_THRESHOLD",
        sys::MMG_E_NOMEM => "MMG_E_NOMEM",
        sys::MMG_E_BUFFER => "MMG_E_BUFFER",
        sys::MMG_E_ALIGN => "MMG_E_ALIGN",
        sys::MMG_E_POSITIONS => "MMG_E_POSITIONS",
        sys::MMG_E_NUMERIC => "MMG_E_NUMERIC",
        sys::MMG_E_CAL_MAGIC => "MMG_E_CAL_MAGIC",
        sys::MMG_E_CAL_VERSION => "MMG_E_CAL_VERSION",
        sys::MMG_E_CAL_TRUNCATED => "MMG_E_CAL_TRUNCATED",
        sys::MMG_E_CAL_CRC => "MMG_E_CAL_CRC",
        sys::MMG_E_CAL_FIELD => "MMG_E_CAL_FIELD",
        sys::MMG_E_CAL_MISMATCH => "MMG_E_CAL_MISMATCH",
        sys::MMG_E_NO_CALIBRATION => "MMG_E_NO_CALIBRATION",
        sys::MMG_E_TEMPERATURE => "MMG_E_TEMPERATURE",
        sys::MMG_E_UNIDENTIFIABLE => "MMG_E_UNIDENTIFIABLE",
        sys::MMG_E_NO_CONVERGENCE => "MMG_E_NO_CONVERGENCE",
        sys::MMG_E_INCONSISTENT => "MMG_E_INCONSISTENT",
        _ => "MMG_E_?",
    }
}

/// `mmg_strerror(code)` as a String.
pub fn strerror(code: i32) -> String {
    let p = unsafe { sys::mmg_strerror(code) };
    if p.is_null() {
        return "unknown error".into();
    }
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// An error from libmmg (or from the binding's version check).
///
/// Display: `function: message (MMG_E_NAME): detail`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    kind: ErrorKind,
    code: Option<i32>,
    function: &'static str,
    message: String,
    detail: String,
}

impl Error {
    /// The error for C code `code` returned by `function`.
    pub fn from_code(code: i32, function: &'static str) -> Error {
        Error { kind: ErrorKind::from_code(code), code: Some(code), function,
                message: strerror(code), detail: String::new() }
    }

    pub(crate) fn binding(kind: ErrorKind, function: &'static str, message: String) -> Error {
        Error { kind, code: None, function, message, detail: String::new() }
    }

    pub(crate) fn with_detail(mut self, detail: impl Into<String>) -> Error {
        self.detail = detail.into();
        self
    }

    /// `Ok(())` for MMG_OK, else the error.
    pub(crate) fn check(code: i32, function: &'static str) -> Result<(), Error> {
        if code == sys::MMG_OK { Ok(()) } else { Err(Error::from_code(code, function)) }
    }

    /// What went wrong.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The C error code (`MMG_E_*`), or None for a binding-level error.
    pub fn code(&self) -> Option<i32> {
        self.code
    }

    /// The C function that failed.
    pub fn function(&self) -> &'static str {
        self.function
    }

    /// `mmg_strerror(code)`, or the binding's sentence.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// More detail: the `mmg_config_check` reason for configuration errors; "" if none.
    pub fn detail(&self) -> &str {
        &self.detail
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.function.is_empty() {
            write!(f, "{}: ", self.function)?;
        }
        f.write_str(&self.message)?;
        if let Some(c) = self.code {
            write!(f, " ({})", code_name(c))?;
        }
        if !self.detail.is_empty() {
            write!(f, ": {}", self.detail)?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}
