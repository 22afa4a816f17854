"""libmmg-cal: the exact steady state of eq. (7) and calibration tables
(``mmg/cal.h``).

::

    import mmg, mmg.cal
    r = mmg.cal.steady()                      # default profile
    print(r.stable, r.floquet_max, r.beat_r)
    blob = mmg.cal.build_table(mmg.Config(), mmg.cal.model_init(mmg.Config()))
    info = mmg.cal.check_table(blob)
    with mmg.Gyrocompass() as g:
        g.load_calibration(blob)
        g.set_temperature(30.0)
"""
from __future__ import annotations

import ctypes
import dataclasses
from dataclasses import dataclass, fields
from typing import Any, List, Mapping, Optional, Sequence, Tuple, Union

from . import Config, _lib
from .errors import RangeError

__all__ = ["Response", "Model", "TablePoint", "TableInfo", "steady", "model_init",
           "table_size", "build_table", "check_table", "table_point", "table_points"]

_rt = _lib.runtime
ConfigLike = Union[Config, Mapping[str, Any], None]


def _cx(a: Any) -> complex:
    return complex(a[0], a[1])


@dataclass(frozen=True)
class Response:
    """Exact response of eq. (7) (mirror of ``mmg_cal_response``).

    For unit in-phase (F_r) and quadrature (F_q) forcing, the demodulated
    output is z = D + B·e^{iΔt}; the complex values are in s².
    """

    #: D for F_r = 1
    dc_r: complex
    #: B for F_r = 1
    beat_r: complex
    #: D for F_q = 1
    dc_q: complex
    #: B for F_q = 1
    beat_q: complex
    #: largest Floquet multiplier modulus over one pump period (< 1: stable)
    floquet_max: float
    #: first-order parametric threshold
    m_th: float
    #: harmonics ±K kept by Hill's method
    harmonics: int
    #: floquet_max < 1 and pump_depth < m_th
    stable: bool
    #: the two Floquet multipliers
    multipliers: Tuple[complex, complex]
    #: forcing per rad/s of rate, output units/s² per rad/s
    forcing_per_rate: float


def steady(config: ConfigLike = None, *, raise_unstable: bool = False,
           **overrides: Any) -> Response:
    """Exact steady state (Hill's method) and Floquet stability of eq. (7).

    A configuration above the parametric threshold is reported, not raised:
    ``stable`` is False, floquet_max and m_th are filled and the response
    fields are NaN. With ``raise_unstable=True`` a :class:`ThresholdError`
    is raised instead; its ``response`` attribute holds the result.

    Raises:
        ConfigError: invalid fields (``detail`` gives the reason).
        NumericError: Hill's system cannot be solved.
    """
    cal = _lib.cal_library()
    c = Config.build(config, **overrides).to_c()
    r = _lib.mmg_cal_response()
    r.struct_size = ctypes.sizeof(_lib.mmg_cal_response)
    rc = cal.mmg_cal_steady(ctypes.byref(c), ctypes.byref(r))
    if rc not in (0, -5):
        buf = ctypes.create_string_buffer(512)
        _rt.mmg_config_check(ctypes.byref(c), buf, len(buf))
        _rt.check(rc, "mmg_cal_steady", buf.value.decode("utf-8", "replace") if rc == -4 else "")
    res = Response(dc_r=_cx(r.dc_r), beat_r=_cx(r.beat_r), dc_q=_cx(r.dc_q),
                   beat_q=_cx(r.beat_q), floquet_max=r.floquet_max, m_th=r.m_th,
                   harmonics=r.harmonics, stable=bool(r.stable),
                   multipliers=(_cx(r.multipliers[0]), _cx(r.multipliers[1])),
                   forcing_per_rate=r.forcing_per_rate)
    if rc == -5 and raise_unstable:
        err = _rt.error(rc, "mmg_cal_steady",
                        "floquet_max %.17g, m_th %.17g" % (res.floquet_max, res.m_th))
        err.response = res  # type: ignore[attr-defined]
        raise err
    return res


Poly = Tuple[float, float, float, float]


@dataclass
class Model:
    """Temperature model of the sense axis (mirror of ``mmg_cal_model``).

    Either cubic polynomials in (T − t_ref) evaluated on a uniform grid of
    `grid` points over [t_min, t_max] (``t_pts`` is None), or tabulated
    points: ``t_pts`` strictly increasing, with one value per point in each
    of ``f0_pts``, ``q_pts``, ``m_pts``, ``phase_pts`` and ``scale_pts``.
    Start from :func:`model_init` (constant at a configuration's values).
    """

    #: reference temperature, °C (polynomial origin; the runtime's start temperature)
    t_ref: float
    #: sense frequency polynomial c0..c3, Hz
    f0_hz: Poly
    #: quality factor polynomial
    q: Poly
    #: pump depth polynomial
    pump_depth: Poly
    #: pump phase polynomial, rad
    pump_phase_rad: Poly
    #: scale factor polynomial, output units per rad/s
    scale: Poly
    #: polynomial grid: lowest temperature, °C
    t_min: float
    #: polynomial grid: highest temperature, °C
    t_max: float
    #: polynomial grid: number of points, 2 … 4096
    grid: int
    #: tabulated model: temperatures, °C (None: use the polynomials)
    t_pts: Optional[Sequence[float]] = None
    f0_pts: Optional[Sequence[float]] = None
    q_pts: Optional[Sequence[float]] = None
    m_pts: Optional[Sequence[float]] = None
    phase_pts: Optional[Sequence[float]] = None
    scale_pts: Optional[Sequence[float]] = None

    def replace(self, **kw: Any) -> "Model":
        """A copy with some fields changed."""
        return dataclasses.replace(self, **kw)

    def _to_c(self) -> Tuple[_lib.mmg_cal_model, List[Any]]:
        m = _lib.mmg_cal_model()
        m.struct_size = ctypes.sizeof(_lib.mmg_cal_model)
        m.t_ref, m.t_min, m.t_max, m.grid = self.t_ref, self.t_min, self.t_max, int(self.grid)
        for name in ("f0_hz", "q", "pump_depth", "pump_phase_rad", "scale"):
            v = tuple(getattr(self, name))
            if len(v) != 4:
                raise ValueError("%s needs 4 polynomial coefficients, got %d" % (name, len(v)))
            setattr(m, name, (ctypes.c_double * 4)(*v))
        keep: List[Any] = []
        if self.t_pts is not None:
            n = len(self.t_pts)
            m.npoints = n
            for name in ("t_pts", "f0_pts", "q_pts", "m_pts", "phase_pts", "scale_pts"):
                v = getattr(self, name)
                if v is None or len(v) != n:
                    raise ValueError("tabulated model: %s needs %d values" % (name, n))
                arr = (ctypes.c_double * n)(*v)
                keep.append(arr)
                setattr(m, name, ctypes.cast(arr, ctypes.POINTER(ctypes.c_double)))
        return m, keep


def model_init(config: ConfigLike = None, **overrides: Any) -> Model:
    """A model constant at the configuration's values: t_ref 25 °C, grid of 2
    points over [−40, 85] °C (``mmg_cal_model_init``)."""
    cal = _lib.cal_library()
    c = Config.build(config, **overrides).to_c()
    m = _lib.mmg_cal_model()
    m.struct_size = ctypes.sizeof(_lib.mmg_cal_model)
    _rt.check(cal.mmg_cal_model_init(ctypes.byref(c), ctypes.byref(m)), "mmg_cal_model_init")
    return Model(t_ref=m.t_ref, f0_hz=tuple(m.f0_hz), q=tuple(m.q),  # type: ignore[arg-type]
                 pump_depth=tuple(m.pump_depth), pump_phase_rad=tuple(m.pump_phase_rad),  # type: ignore[arg-type]
                 scale=tuple(m.scale), t_min=m.t_min, t_max=m.t_max,  # type: ignore[arg-type]
                 grid=m.grid)


def table_size(points: int) -> int:
    """Bytes of a table with this many grid points (2 … 4096).

    Raises:
        RangeError: an invalid count.
    """
    n = _lib.cal_library().mmg_cal_table_size(int(points))
    if n == 0:
        raise RangeError(-3, _rt.strerror(-3), "mmg_cal_table_size",
                         "points must be 2 … 4096, got %d" % points)
    return int(n)


def build_table(config: ConfigLike = None, model: Optional[Model] = None,
                **overrides: Any) -> bytes:
    """Build a calibration table for `config` (``mmg_cal_table_build``).

    Args:
        config: the runtime configuration the table is for (overrides apply).
        model: temperature model; default :func:`model_init` of the config.

    Raises:
        ConfigError: invalid configuration or model.
        ThresholdError: a grid point is unstable.
    """
    cal = _lib.cal_library()
    cfg = Config.build(config, **overrides)
    c = cfg.to_c()
    mdl = model if model is not None else model_init(cfg)
    m, keep = mdl._to_c()
    n = ctypes.c_size_t()
    rc = cal.mmg_cal_table_build(ctypes.byref(c), ctypes.byref(m), None, 0, ctypes.byref(n))
    if rc not in (0, -7):
        _rt.check(rc, "mmg_cal_table_build", _detail(c) if rc == -4 else "")
    buf = ctypes.create_string_buffer(n.value)
    rc = cal.mmg_cal_table_build(ctypes.byref(c), ctypes.byref(m), buf, len(buf), ctypes.byref(n))
    _rt.check(rc, "mmg_cal_table_build", _detail(c) if rc == -4 else "")
    del keep
    return buf.raw[:n.value]


def _detail(c: _lib.mmg_config) -> str:
    buf = ctypes.create_string_buffer(512)
    _rt.mmg_config_check(ctypes.byref(c), buf, len(buf))
    return buf.value.decode("utf-8", "replace") or "the temperature model is invalid"


@dataclass(frozen=True)
class TableInfo:
    """Summary of a table (mirror of ``mmg_cal_table_info``)."""

    version: int
    points: int
    t_min: float
    t_max: float
    t_ref: float
    sample_rate_hz: float
    drive_freq_hz: float
    drive_phase_rad: float
    pump_freq_hz: float


@dataclass(frozen=True)
class TablePoint:
    """One decoded grid point (mirror of ``mmg_cal_point``); complex values in s²."""

    t_celsius: float
    f0_hz: float
    q: float
    pump_depth: float
    pump_phase_rad: float
    scale: float
    dc_r: complex
    beat_r: complex
    dc_q: complex
    beat_q: complex
    floquet_max: float
    m_th: float


def check_table(blob: Union[bytes, bytearray, memoryview]) -> TableInfo:
    """Validate a table (format, CRC, every field) and summarise it.

    Raises:
        CalibrationError: the subclass mmg_load_calibration() would give.
    """
    data = bytes(blob)
    info = _lib.mmg_cal_table_info()
    info.struct_size = ctypes.sizeof(_lib.mmg_cal_table_info)
    rc = _lib.cal_library().mmg_cal_table_check(data, len(data), ctypes.byref(info))
    _rt.check(rc, "mmg_cal_table_check")
    return TableInfo(**{f.name: getattr(info, f.name) for f in fields(TableInfo)})


def table_point(blob: Union[bytes, bytearray, memoryview], i: int) -> TablePoint:
    """Decode grid point `i` of a valid table.

    Raises:
        CalibrationError: an invalid table. RangeError: `i` out of range.
    """
    data = bytes(blob)
    p = _lib.mmg_cal_point()
    p.struct_size = ctypes.sizeof(_lib.mmg_cal_point)
    if i < 0:
        raise RangeError(-3, _rt.strerror(-3), "mmg_cal_table_point", "negative index %d" % i)
    rc = _lib.cal_library().mmg_cal_table_point(data, len(data), int(i), ctypes.byref(p))
    _rt.check(rc, "mmg_cal_table_point")
    kw = {}
    for f in fields(TablePoint):
        v = getattr(p, f.name)
        kw[f.name] = _cx(v) if isinstance(v, ctypes.Array) else v
    return TablePoint(**kw)


def table_points(blob: Union[bytes, bytearray, memoryview]) -> List[TablePoint]:
    """Every grid point of a valid table, in temperature order."""
    info = check_table(blob)
    return [table_point(blob, i) for i in range(info.points)]
