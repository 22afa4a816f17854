"""Python binding of libmmg: true-north azimuth from the raw sense samples
of a parametrically excited MEMS gyroscope.

A thin, typed layer over the stable C ABI (ctypes; numpy optional)::

    import mmg
    with mmg.Gyrocompass(latitude_rad=0.9737) as g:   # default profile, Kazan
        g.feed(samples)                                # numpy float32/float64, buffer or list
        print(g.azimuth())                             # Azimuth(CONVERGED, 30.03° ± 0.07°, ...)

Units are SI throughout (rad, rad/s, Hz, s; temperatures in °C). The
simulator is in :mod:`mmg.sim`, the exact steady state and calibration
tables in :mod:`mmg.cal` (both need libmmg-cal, loaded on first use).

The library is found through ``$MMG_LIBRARY`` (a file; nothing else is
tried when it is set), then the build tree (``$MMG_BUILD_DIR`` or
``<repo>/build``), then the system loader. At import the binding checks
``mmg_version()``: the library must have the same major version and at
least the minor version the binding was written for
(:data:`EXPECTED_VERSION`); otherwise :class:`VersionMismatchError`
(an ImportError) is raised.

Threads: a :class:`Gyrocompass` serialises its own calls with a lock (the
C library forbids concurrent use of one handle, and ctypes releases the
GIL during calls); distinct objects run in parallel.
"""
from __future__ import annotations

import ctypes
import dataclasses
import enum
import math
import threading
from dataclasses import dataclass, field, fields
from typing import Any, List, Mapping, NamedTuple, Optional, Tuple, Union

from . import _lib, errors
from ._buffers import as_samples, numpy as _np
from ._lib import EXPECTED_VERSION, check_version, runtime as _rt
from .errors import *  # noqa: F401,F403 - re-exported
from .errors import ClosedError, MmgError

__all__ = [
    "Gyrocompass", "Config", "Azimuth", "Output", "State", "Flag", "Method",
    "version", "version_info", "library_version", "strerror", "threshold", "footprint",
    "check_config", "config_reason", "check_version", "EXPECTED_VERSION", "MAX_POSITIONS", "ALIGNMENT",
    "MmgError",
]
__all__ += [n for n in errors.__all__ if n not in __all__]

#: version of this binding (the C library version it was written for)
__version__ = "%d.%d.%d" % EXPECTED_VERSION

#: Maximum number of distinct body angles β in one run (MMG_MAX_POSITIONS).
MAX_POSITIONS = 8
#: Alignment, in bytes, of memory for mmg_create_in() (MMG_ALIGNMENT).
ALIGNMENT = 16


def library_version() -> Tuple[int, int, int]:
    """Version of the loaded libmmg as (major, minor, patch)."""
    return _lib.version_tuple(_rt.mmg_version())


def version() -> str:
    """Version of the loaded libmmg as "MAJOR.MINOR.PATCH"."""
    return "%d.%d.%d" % library_version()


#: (major, minor, patch) of the loaded libmmg, checked at import
version_info: Tuple[int, int, int] = library_version()


def strerror(code: int) -> str:
    """The library's sentence for an error code (``mmg_strerror``)."""
    return _rt.strerror(code)


class Method(enum.IntEnum):
    """Estimation method (mmg_config.method)."""

    #: bias-rejecting regression on the beat term (default)
    MODEL = 0
    #: the paper's centre-of-oscillations method (feedthrough biases it)
    CENTER = 1


class State(enum.IntEnum):
    """Estimator state (mmg_azimuth.state)."""

    #: transients are being waited out; no estimate yet
    SETTLING = 0
    #: an azimuth is available; σ is still above the target
    ESTIMATING = 1
    #: σ is at or below target_sigma_rad
    CONVERGED = 2


class Flag(enum.IntFlag):
    """Result flags (mmg_azimuth.flags)."""

    NONE = 0
    #: single direction: ψ and π − ψ − 2β fit equally (|ψ + β| ≤ π/2 branch reported)
    AMBIGUOUS = 0x0001
    #: non-finite or out-of-range samples were rejected (treated as missing)
    REJECTED = 0x0002
    #: the e^{−iΔt} coefficient, zero for the plant model, is significant
    MODEL_MISMATCH = 0x0004
    #: |rate| exceeds the horizontal Earth rate; azimuth clamped
    OUT_OF_RANGE = 0x0008
    #: roll/pitch compensation applied to at least one position
    TILT = 0x0010
    #: three or more directions: mechanical bias estimated and removed
    BIAS_ESTIMATED = 0x0020
    #: the current position is still settling
    POSITION_SETTLING = 0x0040
    #: a calibration table is loaded and the plant model comes from it
    CALIBRATED = 0x0080


_DEFAULTS: Optional[_lib.mmg_config] = None


def _default(name: str) -> Any:
    global _DEFAULTS
    if _DEFAULTS is None:
        c = _lib.mmg_config()
        _rt.check(_rt.mmg_config_init(ctypes.byref(c)), "mmg_config_init")
        _DEFAULTS = c
    v = getattr(_DEFAULTS, name)
    return Method(v) if name == "method" else v


def _d(name: str) -> Any:
    return field(default_factory=lambda: _default(name))


@dataclass
class Config:
    """Runtime configuration (mirror of ``mmg_config``).

    Every field defaults to the library's default profile
    (``mmg_config_init``): f_s 100 kHz, drive 2000 Hz, sense 2000 Hz with
    Q 1000, pump 4000.5 Hz with depth 0.001, scale 100, latitude 55.79°,
    method MODEL, target σ 0.1°. See mmg.h for each field's valid range;
    :meth:`check` validates the whole configuration and explains a failure.
    """

    #: sense ADC sample rate f_s, Hz
    sample_rate_hz: float = _d("sample_rate_hz")
    #: drive frequency Ω/2π, Hz
    drive_freq_hz: float = _d("drive_freq_hz")
    #: drive phase φ_d, rad
    drive_phase_rad: float = _d("drive_phase_rad")
    #: sense natural frequency ω0/2π, Hz
    sense_freq_hz: float = _d("sense_freq_hz")
    #: sense quality factor Q
    sense_q: float = _d("sense_q")
    #: pump frequency ω_m/2π, Hz
    pump_freq_hz: float = _d("pump_freq_hz")
    #: pump depth m = Δk/k_α (below the parametric threshold)
    pump_depth: float = _d("pump_depth")
    #: pump phase φ_p, rad
    pump_phase_rad: float = _d("pump_phase_rad")
    #: unpumped steady-state amplitude of α per rad/s, output units/(rad/s)
    scale_factor: float = _d("scale_factor")
    #: geodetic latitude, rad
    latitude_rad: float = _d("latitude_rad")
    #: estimation method
    method: Method = _d("method")
    #: σ of ψ at which the state becomes CONVERGED, rad
    target_sigma_rad: float = _d("target_sigma_rad")
    #: extra settling after set_position() for the rotation itself, s
    position_settle_s: float = _d("position_settle_s")
    #: Butterworth cutoff, Hz (0 = automatic)
    filter_cutoff_hz: float = _d("filter_cutoff_hz")
    #: Butterworth order (0 = automatic)
    filter_order: int = _d("filter_order")
    #: mixer/CIC decimation factor (0 = automatic)
    decimation: int = _d("decimation")
    #: capacity of the output ring read by Gyrocompass.read_output() (0 = none)
    output_ring: int = _d("output_ring")

    @classmethod
    def field_names(cls) -> Tuple[str, ...]:
        """Names of the configuration fields (valid keyword overrides)."""
        return tuple(f.name for f in fields(cls))

    @classmethod
    def build(cls, config: Union["Config", Mapping[str, Any], None] = None,
              **overrides: Any) -> "Config":
        """A new Config from a Config or mapping (or the defaults), with overrides.

        Raises:
            TypeError: for an unknown field name.
        """
        if config is None:
            base = cls()
        elif isinstance(config, Config):
            base = dataclasses.replace(config)
        elif isinstance(config, Mapping):
            base = cls.build(None, **dict(config))
        else:
            raise TypeError("config must be an mmg.Config, a mapping or None, not %s"
                            % type(config).__name__)
        unknown = sorted(set(overrides) - set(cls.field_names()))
        if unknown:
            raise TypeError("unknown configuration field(s) %s; valid: %s"
                            % (", ".join(unknown), ", ".join(cls.field_names())))
        if "method" in overrides:
            overrides["method"] = _method(overrides["method"])
        return dataclasses.replace(base, **overrides)

    def replace(self, **overrides: Any) -> "Config":
        """A copy with some fields changed (unknown names raise TypeError)."""
        return Config.build(self, **overrides)

    def to_c(self) -> _lib.mmg_config:
        """The ``mmg_config`` struct (struct_size set to the binding's size)."""
        c = _lib.mmg_config()
        c.struct_size = ctypes.sizeof(_lib.mmg_config)
        for f in fields(self):
            setattr(c, f.name, getattr(self, f.name))
        return c

    @classmethod
    def from_c(cls, c: _lib.mmg_config) -> "Config":
        """A Config from an ``mmg_config`` struct."""
        kw = {f.name: getattr(c, f.name) for f in fields(cls)}
        kw["method"] = _method(kw["method"])
        return cls(**kw)

    def reason(self) -> str:
        """Why the configuration is invalid ("" when it is valid)."""
        return config_reason(self)

    def check(self) -> None:
        """Validate (``mmg_config_check``).

        Raises:
            ConfigError: an invalid field; ``detail`` names it, its value and bound.
            ThresholdError: the pump depth is at or above the parametric threshold.
        """
        check_config(self)

    def threshold(self) -> float:
        """First-order parametric threshold m_th of this configuration."""
        return threshold(self)

    def footprint(self) -> int:
        """Bytes of memory a handle for this configuration needs."""
        return footprint(self)


def _method(v: Any) -> Method:
    if isinstance(v, str):
        try:
            return Method[v.upper()]
        except KeyError:
            raise ValueError("method must be 'model' or 'center', not %r" % v) from None
    try:
        return Method(int(v))
    except ValueError:
        # an unknown number: keep it, mmg_config_check will say why
        return v  # type: ignore[return-value]


def _config_detail(c: _lib.mmg_config) -> str:
    buf = ctypes.create_string_buffer(512)
    _rt.mmg_config_check(ctypes.byref(c), buf, len(buf))
    return buf.value.decode("utf-8", "replace")


def config_reason(config: Union[Config, Mapping[str, Any], None] = None, **overrides: Any) -> str:
    """``mmg_config_check``'s one-line reason ("" when the configuration is valid)."""
    c = Config.build(config, **overrides).to_c()
    return _config_detail(c)


def check_config(config: Union[Config, Mapping[str, Any], None] = None, **overrides: Any) -> None:
    """Validate a configuration; raise ConfigError/ThresholdError with the reason."""
    c = Config.build(config, **overrides).to_c()
    buf = ctypes.create_string_buffer(512)
    rc = _rt.mmg_config_check(ctypes.byref(c), buf, len(buf))
    _rt.check(rc, "mmg_config_check", buf.value.decode("utf-8", "replace"))


def threshold(config: Union[Config, Mapping[str, Any], None] = None, **overrides: Any) -> float:
    """First-order parametric threshold m_th = (4/ω0)·√(a² + (ω_m/2 − ω0)²)."""
    c = Config.build(config, **overrides).to_c()
    m = ctypes.c_double()
    _rt.check(_rt.mmg_threshold(ctypes.byref(c), ctypes.byref(m)), "mmg_threshold")
    return m.value


def footprint(config: Union[Config, Mapping[str, Any], None] = None, **overrides: Any) -> int:
    """Bytes a handle needs (mmg_footprint); raises ConfigError for an invalid config."""
    c = Config.build(config, **overrides).to_c()
    n = _rt.mmg_footprint(ctypes.byref(c))
    if n == 0:
        check_config(Config.from_c(c))
    return int(n)


_DEG = 180.0 / math.pi


def _real(x: Any, name: str) -> float:
    """x as a float; strings and other non-numbers raise TypeError."""
    if isinstance(x, (str, bytes, bytearray, complex)):
        raise TypeError("%s must be a real number, not %s" % (name, type(x).__name__))
    try:
        return float(x)
    except (TypeError, ValueError):
        raise TypeError("%s must be a real number, not %s" % (name, type(x).__name__)) from None


@dataclass(frozen=True, repr=False)
class Azimuth:
    """The current estimate (mirror of ``mmg_azimuth``), SI units.

    ``azimuth_rad`` is the heading ψ of the reference position (β = 0),
    clockwise from true north in [0, 2π) (NaN while SETTLING), and
    ``sigma_rad`` its 1-σ uncertainty (+inf while SETTLING).
    """

    state: State
    flags: Flag
    azimuth_rad: float
    sigma_rad: float
    rate_rad_s: float
    rate_sigma_rad_s: float
    quadrature_rad_s: float
    center: float
    swing: float
    elapsed_s: float
    samples: int
    rejected: int
    positions: int
    azimuth_alt_rad: float
    quadrature_sigma_rad_s: float
    feedthrough_re: float
    feedthrough_im: float
    bias_rad_s: float
    bias_sigma_rad_s: float
    mismatch_chi2: float
    settle_remaining_s: float
    used: int

    @classmethod
    def from_c(cls, a: _lib.mmg_azimuth) -> "Azimuth":
        """An Azimuth from an ``mmg_azimuth`` struct."""
        kw = {f.name: getattr(a, f.name) for f in fields(cls)}
        try:
            kw["state"] = State(kw["state"])
        except ValueError:  # a newer library's state: keep the number
            pass
        kw["flags"] = Flag(kw["flags"])
        return cls(**kw)

    @property
    def azimuth_deg(self) -> float:
        """azimuth_rad in degrees."""
        return self.azimuth_rad * _DEG

    @property
    def sigma_deg(self) -> float:
        """sigma_rad in degrees."""
        return self.sigma_rad * _DEG

    @property
    def azimuth_alt_deg(self) -> float:
        """azimuth_alt_rad in degrees."""
        return self.azimuth_alt_rad * _DEG

    @property
    def feedthrough(self) -> complex:
        """Estimated drive feedthrough b_f, output units."""
        return complex(self.feedthrough_re, self.feedthrough_im)

    @property
    def converged(self) -> bool:
        """True when state is CONVERGED."""
        return self.state == State.CONVERGED

    @property
    def ambiguous(self) -> bool:
        """True when the single-direction ambiguity flag is set."""
        return bool(self.flags & Flag.AMBIGUOUS)

    def __repr__(self) -> str:
        st = self.state.name if isinstance(self.state, State) else str(self.state)
        fl = "|".join(f.name for f in Flag if f and f in self.flags) or "0"
        if self.state == State.SETTLING:
            head = "%s, settling %.3f s more" % (st, self.settle_remaining_s)
        else:
            head = "%s, %.3f° ± %.3f°" % (st, self.azimuth_deg, self.sigma_deg)
            if self.ambiguous:
                head += " (or %.3f°)" % self.azimuth_alt_deg
        return ("Azimuth(%s, rate=%.6g ± %.2g rad/s, positions=%d, elapsed=%.3f s, "
                "samples=%d, rejected=%d, flags=%s)"
                % (head, self.rate_rad_s, self.rate_sigma_rad_s, self.positions,
                   self.elapsed_s, self.samples, self.rejected, fl))


class Output(NamedTuple):
    """One decimated, filtered output z (mirror of ``mmg_output``)."""

    #: time on the sample clock, s
    t_s: float
    #: Re z, output units
    z_re: float
    #: Im z (the paper's U_x is −Im z)
    z_im: float
    #: body angle β of the position, rad
    beta_rad: float

    @property
    def z(self) -> complex:
        """z as a complex number."""
        return complex(self.z_re, self.z_im)


#: numpy dtype of read_output(as_array=True), when numpy is present
OUTPUT_DTYPE = (_np.dtype([("t_s", "f8"), ("z_re", "f8"), ("z_im", "f8"), ("beta_rad", "f8")])
                if _np is not None else None)


class Gyrocompass:
    """A libmmg handle: feed sense samples, read the true-north azimuth.

    Args:
        config: an :class:`Config`, a mapping of field values, or None for the
            default profile.
        **overrides: configuration fields to change (e.g. ``latitude_rad=0.97``,
            ``method="center"``).

    Raises:
        TypeError: an unknown configuration field.
        ConfigError: invalid configuration (``detail`` is mmg_config_check's reason).
        ThresholdError: pump depth at or above the parametric threshold.

    Use it as a context manager (or call :meth:`close`); any call after
    closing raises :class:`ClosedError`.
    """

    def __init__(self, config: Union[Config, Mapping[str, Any], None] = None,
                 **overrides: Any) -> None:
        self._h: Optional[int] = None
        self._lock = threading.Lock()
        self._blob: Optional[bytes] = None
        self.config: Config = Config.build(config, **overrides)
        c = self.config.to_c()
        h = ctypes.c_void_p()
        rc = _rt.mmg_create(ctypes.byref(c), ctypes.byref(h))
        if rc != 0:
            detail = _config_detail(c) if rc in (-2, -4, -5) else ""
            raise _rt.error(rc, "mmg_create", detail)
        self._h = h.value

    # -- lifetime -------------------------------------------------------------
    def close(self) -> None:
        """Destroy the handle (idempotent). The calibration table is released too."""
        with self._lock:
            h, self._h = self._h, None
            if h is not None:
                _rt.mmg_destroy(h)
            self._blob = None

    @property
    def closed(self) -> bool:
        """True after close()."""
        return self._h is None

    def __enter__(self) -> "Gyrocompass":
        self._handle("__enter__")
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            if getattr(self, "_h", None) is not None:
                self.close()
        except Exception:  # pragma: no cover - interpreter shutdown
            pass

    def __repr__(self) -> str:
        if self._h is None:
            return "<mmg.Gyrocompass closed>"
        return ("<mmg.Gyrocompass f_s=%g Hz drive=%g Hz method=%s latitude=%.4f rad%s>"
                % (self.config.sample_rate_hz, self.config.drive_freq_hz,
                   getattr(self.config.method, "name", self.config.method),
                   self.config.latitude_rad, " calibrated" if self._blob is not None else ""))

    def _handle(self, what: str) -> int:
        h = self._h
        if h is None:
            raise ClosedError(-1, "the Gyrocompass is closed", what)
        return h

    # -- feeding --------------------------------------------------------------
    def feed(self, samples: Any) -> int:
        """Feed consecutive raw sense samples (output units).

        Args:
            samples: a numpy float32/float64 array (C-contiguous arrays are
                passed zero-copy; float32 goes to ``mmg_feed_samples``,
                float64 to ``mmg_feed_samples_f64``), any buffer of C
                float/double (zero-copy when writable), or a sequence/iterable
                of numbers (converted to float64). Multi-dimensional arrays
                are fed in C order.

        Returns:
            the number of samples fed.

        Non-finite samples (NaN, ±inf) and |s| > 1e30 are not an error: the
        library counts them in ``rejected``, raises ``Flag.REJECTED`` and
        treats them as missing. Results are bit-identical whatever the
        chunking.
        """
        s = as_samples(samples)
        with self._lock:
            h = self._handle("feed")
            if s.count:
                if s.kind == "f":
                    rc = _rt.mmg_feed_samples(h, s.address, s.count)
                    fn = "mmg_feed_samples"
                else:
                    rc = _rt.mmg_feed_samples_f64(h, s.address, s.count)
                    fn = "mmg_feed_samples_f64"
                _rt.check(rc, fn)
        return s.count

    # -- set-up ---------------------------------------------------------------
    def set_position(self, beta_rad: float) -> None:
        """Announce the move to turntable angle β (rad, finite, |β| ≤ 1e3).

        Raises:
            RangeError: β non-finite or too large.
            PositionsError: a ninth distinct position.
        """
        with self._lock:
            _rt.check(_rt.mmg_set_position(self._handle("set_position"), _real(beta_rad, "beta_rad")),
                      "mmg_set_position")

    def set_attitude(self, roll_rad: float, pitch_rad: float) -> None:
        """Roll and pitch of the body at the current position (rad, |·| < π/2).

        Raises:
            RangeError: a non-finite or out-of-range angle.
            PositionsError: the attitude would make a ninth distinct position.
        """
        with self._lock:
            _rt.check(_rt.mmg_set_attitude(self._handle("set_attitude"), _real(roll_rad, "roll_rad"),
                                           _real(pitch_rad, "pitch_rad")), "mmg_set_attitude")

    def load_calibration(self, blob: Union[bytes, bytearray, memoryview]) -> None:
        """Load a calibration table (made by :func:`mmg.cal.build_table`).

        The library keeps a pointer to the table rather than a copy, so the
        binding keeps its own immutable copy of `blob` alive for as long as
        the handle uses it (until another table is loaded or the handle is
        closed). On any error the handle is left exactly as it was.

        Raises:
            CalibrationError: a subclass naming the problem (CalMagicError,
                CalVersionError, CalTruncatedError, CalCrcError, CalFieldError,
                CalMismatchError).
            ThresholdError: a grid point is unstable.
        """
        data = bytes(blob)
        with self._lock:
            h = self._handle("load_calibration")
            rc = _rt.mmg_load_calibration(h, data, len(data))
            _rt.check(rc, "mmg_load_calibration")
            self._blob = data  # the library now references it

    def set_temperature(self, t_celsius: float) -> None:
        """Set the device temperature, °C (inside the loaded table's axis).

        Raises:
            RangeError: non-finite.
            NoCalibrationError: no table is loaded.
            TemperatureError: outside the table (never extrapolated).
        """
        with self._lock:
            _rt.check(_rt.mmg_set_temperature(self._handle("set_temperature"),
                                              _real(t_celsius, "t_celsius")), "mmg_set_temperature")

    def reset(self) -> None:
        """Restart the stream (clock, filters, estimates, positions); the
        configuration, calibration and temperature are kept."""
        with self._lock:
            _rt.check(_rt.mmg_reset(self._handle("reset")), "mmg_reset")

    # -- results --------------------------------------------------------------
    def azimuth(self) -> Azimuth:
        """The current estimate and diagnostics (``mmg_get_azimuth``)."""
        a = _lib.mmg_azimuth()
        a.struct_size = ctypes.sizeof(_lib.mmg_azimuth)
        with self._lock:
            _rt.check(_rt.mmg_get_azimuth(self._handle("azimuth"), ctypes.byref(a)),
                      "mmg_get_azimuth")
        return Azimuth.from_c(a)

    def read_output(self, max_items: Optional[int] = None,
                    as_array: bool = False) -> Union[List[Output], Any]:
        """Read (and remove) the oldest decimated outputs z from the ring.

        Needs ``output_ring > 0`` in the configuration (otherwise nothing is
        ever returned).

        Args:
            max_items: read at most this many (default: all that are queued).
            as_array: return a numpy structured array (fields t_s, z_re,
                z_im, beta_rad) instead of a list of :class:`Output`.
        """
        if as_array and _np is None:
            raise RuntimeError("as_array=True needs numpy")
        cap = max(1, min(self.config.output_ring or 1, 65536))
        want = max_items if max_items is not None else -1
        chunks: List[Any] = []
        got_total = 0
        with self._lock:
            h = self._handle("read_output")
            while want < 0 or got_total < want:
                k = cap if want < 0 else min(cap, want - got_total)
                buf = (_lib.mmg_output * k)()
                n = ctypes.c_size_t()
                _rt.check(_rt.mmg_read_output(h, buf, k, ctypes.byref(n)), "mmg_read_output")
                if n.value:
                    chunks.append((buf, n.value))
                    got_total += n.value
                if n.value < k:
                    break
        if as_array:
            parts = [_np.frombuffer(b, dtype=OUTPUT_DTYPE, count=n).copy() for b, n in chunks]
            return _np.concatenate(parts) if parts else _np.zeros(0, dtype=OUTPUT_DTYPE)
        return [Output(o.t_s, o.z_re, o.z_im, o.beta_rad) for b, n in chunks for o in b[:n]]

    @property
    def output_dropped(self) -> int:
        """Ring outputs overwritten before they were read, since create/reset."""
        with self._lock:
            return int(_rt.mmg_output_dropped(self._handle("output_dropped")))

    @property
    def calibration(self) -> Optional[bytes]:
        """The loaded calibration table (the bytes the library references), or None."""
        return self._blob
