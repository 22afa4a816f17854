"""The libmmg-cal time-domain simulator (``mmg/sim.h``).

Generates the sense pickoff stream under exactly the runtime's measurement
model, for the normalized eq. (7) (default), the reduced model (4) or the
full 3-DOF model (3)::

    from mmg.sim import Simulator
    with Simulator(heading_rad=0.5236, noise_sigma=0.005, seed=7) as sim:
        x = sim.generate(2_000_000)        # 20 s at 100 kHz, float32
        print(sim.truth())

The same seed gives the same stream on every platform. Keyword overrides
may name :class:`SimParams` fields or device (:class:`mmg.Config`) fields;
the device fields go to ``params.device``.
"""
from __future__ import annotations

import array
import ctypes
import dataclasses
import enum
import threading
from dataclasses import dataclass, field, fields
from typing import Any, Mapping, Optional, Tuple, Union

from . import Config, _lib, _real
from ._buffers import numpy as _np, writable_samples
from .errors import ClosedError

__all__ = ["Plant", "SimParams", "Truth", "Simulator"]


class Plant(enum.IntEnum):
    """Plant model (mmg_sim_params.plant)."""

    #: normalized sense equation (7) (default)
    EQ7 = 0
    #: reduced model (4): sense axis driven by the integrated drive equation
    EQ4 = 1
    #: full linearized 3-DOF model (3) with base rates
    EQ3 = 2


_DEFAULTS: Optional[_lib.mmg_sim_params] = None


def _defaults() -> _lib.mmg_sim_params:
    global _DEFAULTS
    if _DEFAULTS is None:
        cal = _lib.cal_library()
        p = _lib.mmg_sim_params()
        rc = cal.mmg_sim_params_init(ctypes.byref(p))
        _lib.runtime.check(rc, "mmg_sim_params_init")
        _DEFAULTS = p
    return _DEFAULTS


def _conv(name: str, v: Any) -> Any:
    if name == "device":
        return Config.from_c(v)
    if name == "plant":
        return Plant(v)
    if name == "start_at_rest":
        return bool(v)
    if isinstance(v, ctypes.Array):
        return tuple(v)
    return v


def _d(name: str) -> Any:
    return field(default_factory=lambda: _conv(name, getattr(_defaults(), name)))


@dataclass
class SimParams:
    """Simulation inputs (mirror of ``mmg_sim_params``); defaults from
    ``mmg_sim_params_init``: the runtime default profile, plant eq. (7),
    start at rest, heading 0, no noise or error terms, seed 1."""

    #: the device (sample rate, drive, sense, pump, scale, latitude)
    device: Config = _d("device")
    #: plant model
    plant: Plant = _d("plant")
    #: start with α = α' = 0 (the mechanical transient appears)
    start_at_rest: bool = _d("start_at_rest")
    #: true heading ψ, rad
    heading_rad: float = _d("heading_rad")
    #: turntable angle β, rad
    beta_rad: float = _d("beta_rad")
    #: roll φ, rad
    roll_rad: float = _d("roll_rad")
    #: pitch θ, rad
    pitch_rad: float = _d("pitch_rad")
    #: white pickoff noise σ per sample, output units
    noise_sigma: float = _d("noise_sigma")
    #: thermomechanical force noise density, (output units/s²)/√Hz
    force_noise_density: float = _d("force_noise_density")
    #: quadrature in rate-equivalent units, rad/s
    quadrature_rad_s: float = _d("quadrature_rad_s")
    #: drive feedthrough b_f, real part, output units
    feedthrough_re: float = _d("feedthrough_re")
    #: drive feedthrough b_f, imaginary part, output units
    feedthrough_im: float = _d("feedthrough_im")
    #: DC offset d, output units
    dc_offset: float = _d("dc_offset")
    #: mechanical rate bias b_m, rad/s
    bias_rad_s: float = _d("bias_rad_s")
    #: PRNG seed (uint64)
    seed: int = _d("seed")
    #: drive-mode quality factor (eq. 4/3)
    drive_q: float = _d("drive_q")
    #: principal moments of inertia A, B, C (eq. 3)
    inertia: Tuple[float, float, float] = _d("inertia")
    #: base angular rate in body axes, rad/s
    base_rate: Tuple[float, float, float] = _d("base_rate")
    #: its time derivative, rad/s²
    base_rate_dot: Tuple[float, float, float] = _d("base_rate_dot")
    #: β-axis natural frequency, Hz (0 = device sense frequency; eq. 3)
    beta_freq_hz: float = _d("beta_freq_hz")
    #: β-axis quality factor (0 = device sense Q; eq. 3)
    beta_q: float = _d("beta_q")
    #: β-axis pump depth as a multiple of the device's (eq. 3)
    beta_pump_ratio: float = _d("beta_pump_ratio")
    #: physical drive amplitude γ0, rad (eq. 3)
    drive_amplitude_rad: float = _d("drive_amplitude_rad")

    @classmethod
    def field_names(cls) -> Tuple[str, ...]:
        """Names of the simulation fields."""
        return tuple(f.name for f in fields(cls))

    @classmethod
    def build(cls, params: Union["SimParams", Mapping[str, Any], None] = None,
              **overrides: Any) -> "SimParams":
        """New parameters from SimParams/mapping/None plus overrides (SimParams
        or device field names).

        Raises:
            TypeError: an unknown field name.
        """
        if params is None:
            base = cls()
        elif isinstance(params, SimParams):
            base = dataclasses.replace(params)
        elif isinstance(params, Mapping):
            base = cls.build(None, **dict(params))
        else:
            raise TypeError("params must be mmg.sim.SimParams, a mapping or None, not %s"
                            % type(params).__name__)
        own = set(cls.field_names())
        dev_kw = {k: v for k, v in overrides.items() if k not in own}
        sim_kw = {k: v for k, v in overrides.items() if k in own}
        unknown = sorted(set(dev_kw) - set(Config.field_names()))
        if unknown:
            raise TypeError("unknown simulation field(s) %s; valid: %s and the device fields %s"
                            % (", ".join(unknown), ", ".join(cls.field_names()),
                               ", ".join(Config.field_names())))
        if "device" in sim_kw:
            sim_kw["device"] = Config.build(sim_kw["device"])
        if "plant" in sim_kw:
            sim_kw["plant"] = Plant(sim_kw["plant"])
        out = dataclasses.replace(base, **sim_kw)
        if dev_kw:
            out.device = out.device.replace(**dev_kw)
        return out

    def to_c(self) -> _lib.mmg_sim_params:
        """The ``mmg_sim_params`` struct."""
        p = _lib.mmg_sim_params()
        p.struct_size = ctypes.sizeof(_lib.mmg_sim_params)
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "device":
                p.device = v.to_c()
            elif isinstance(v, (tuple, list)):
                if len(v) != 3:
                    raise ValueError("%s needs 3 values, got %d" % (f.name, len(v)))
                setattr(p, f.name, (ctypes.c_double * 3)(*v))
            elif f.name == "seed":
                p.seed = int(v) & 0xFFFFFFFFFFFFFFFF
            else:
                setattr(p, f.name, v)
        return p


@dataclass(frozen=True)
class Truth:
    """Current truth of a simulator (mirror of ``mmg_sim_truth``)."""

    #: time of the next sample, s
    t_s: float
    #: samples generated so far
    samples: int
    #: sense-axis rate Φ̇y driving the Coriolis term now, rad/s
    rate_rad_s: float
    #: heading, rad
    heading_rad: float
    #: turntable angle β, rad
    beta_rad: float
    #: α at the last sample, output units
    alpha: float
    #: drive angle γ/γ0 at the last sample
    drive: float
    #: β-axis deflection at the last sample (eq. 3), output units
    beta_axis: float
    #: total body rate in body axes, rad/s
    body_rate: Tuple[float, float, float]


class Simulator:
    """A libmmg-cal simulator (context manager; calls after close raise ClosedError).

    Args:
        params: :class:`SimParams`, a mapping, or None for the defaults.
        **overrides: SimParams or device fields to change.

    Raises:
        RangeError: an invalid simulation field.
        ConfigError / ThresholdError: an invalid device (with the reason).
    """

    def __init__(self, params: Union[SimParams, Mapping[str, Any], None] = None,
                 **overrides: Any) -> None:
        self._h: Optional[int] = None
        self._lock = threading.Lock()
        self._cal = _lib.cal_library()
        self.params: SimParams = SimParams.build(params, **overrides)
        p = self.params.to_c()
        h = ctypes.c_void_p()
        rc = self._cal.mmg_sim_create(ctypes.byref(p), ctypes.byref(h))
        if rc != 0:
            raise _lib.runtime.error(rc, "mmg_sim_create", self._device_reason(p))
        self._h = h.value

    @staticmethod
    def _device_reason(p: _lib.mmg_sim_params) -> str:
        buf = ctypes.create_string_buffer(512)
        dev = _lib.mmg_config.from_buffer_copy(p.device)
        dev.method = 0
        dev.filter_cutoff_hz = 0.0
        dev.filter_order = 0
        dev.decimation = 0
        dev.output_ring = 0
        _lib.runtime.mmg_config_check(ctypes.byref(dev), buf, len(buf))
        return buf.value.decode("utf-8", "replace")

    def close(self) -> None:
        """Release the simulator (idempotent)."""
        with self._lock:
            h, self._h = self._h, None
            if h is not None:
                self._cal.mmg_sim_destroy(h)

    @property
    def closed(self) -> bool:
        """True after close()."""
        return self._h is None

    def __enter__(self) -> "Simulator":
        self._handle("__enter__")
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            if getattr(self, "_h", None) is not None:
                self.close()
        except Exception:  # pragma: no cover
            pass

    def __repr__(self) -> str:
        if self._h is None:
            return "<mmg.sim.Simulator closed>"
        return "<mmg.sim.Simulator %s heading=%.6g rad seed=%d>" % (
            self.params.plant.name, self.params.heading_rad, self.params.seed)

    def _handle(self, what: str) -> int:
        if self._h is None:
            raise ClosedError(-1, "the Simulator is closed", what)
        return self._h

    def generate(self, n: int, dtype: str = "float32") -> Any:
        """The next `n` samples.

        Args:
            n: number of samples (≥ 0).
            dtype: "float32" (``mmg_sim_generate_f32``: rounded to single
                precision, like an ADC stream) or "float64".

        Returns:
            a numpy array when numpy is installed, else an ``array.array``
            ('f' or 'd').
        """
        n = int(n)
        if n < 0:
            raise ValueError("n must be >= 0")
        if dtype not in ("float32", "float64"):
            raise ValueError("dtype must be 'float32' or 'float64'")
        if _np is not None:
            out: Any = _np.empty(n, dtype=dtype)
        else:
            out = array.array("f" if dtype == "float32" else "d", bytes(n * (4 if dtype == "float32" else 8)))
        return self.generate_into(out)

    def generate_into(self, out: Any) -> Any:
        """Fill a writable float32/float64 buffer with the next samples; returns `out`."""
        s = writable_samples(out)
        with self._lock:
            h = self._handle("generate")
            if s.count:
                if s.kind == "f":
                    rc, fn = self._cal.mmg_sim_generate_f32(h, s.address, s.count), "mmg_sim_generate_f32"
                else:
                    rc, fn = self._cal.mmg_sim_generate(h, s.address, s.count), "mmg_sim_generate"
                _lib.runtime.check(rc, fn)
        return out

    def set_orientation(self, heading_rad: float, beta_rad: float = 0.0, roll_rad: float = 0.0,
                        pitch_rad: float = 0.0) -> None:
        """Change heading, turntable angle and attitude from the next sample on.

        Raises:
            RangeError: a non-finite angle, or |roll|/|pitch| ≥ π/2.
        """
        with self._lock:
            v = dict(heading_rad=_real(heading_rad, "heading_rad"), beta_rad=_real(beta_rad, "beta_rad"),
                     roll_rad=_real(roll_rad, "roll_rad"), pitch_rad=_real(pitch_rad, "pitch_rad"))
            rc = self._cal.mmg_sim_set_orientation(self._handle("set_orientation"), v["heading_rad"],
                                                   v["beta_rad"], v["roll_rad"], v["pitch_rad"])
            _lib.runtime.check(rc, "mmg_sim_set_orientation")
            self.params = dataclasses.replace(self.params, **v)

    def update(self, params: Union[SimParams, Mapping[str, Any], None] = None,
               **overrides: Any) -> None:
        """Replace parameters from the next sample on, keeping the clock and
        the mechanical state (`params` defaults to the current ones). The
        plant, sample rate and drive frequency must not change.

        Raises:
            RangeError, ConfigError, ThresholdError: the simulator is then unchanged.
        """
        new = SimParams.build(params if params is not None else self.params, **overrides)
        p = new.to_c()
        with self._lock:
            rc = self._cal.mmg_sim_update(self._handle("update"), ctypes.byref(p))
            if rc != 0:
                raise _lib.runtime.error(rc, "mmg_sim_update", self._device_reason(p))
            self.params = new

    def truth(self) -> Truth:
        """The simulator's current truth."""
        t = _lib.mmg_sim_truth()
        t.struct_size = ctypes.sizeof(_lib.mmg_sim_truth)
        with self._lock:
            _lib.runtime.check(self._cal.mmg_sim_get_truth(self._handle("truth"), ctypes.byref(t)),
                               "mmg_sim_get_truth")
        return Truth(**{f.name: (tuple(getattr(t, f.name)) if f.name == "body_rate"
                                 else getattr(t, f.name)) for f in fields(Truth)})
