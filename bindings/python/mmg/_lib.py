"""Loading of libmmg / libmmg-cal, the ctypes mirrors of the public structs
and the prototypes of every public function.

Internal module: use the public API in :mod:`mmg`, :mod:`mmg.sim` and
:mod:`mmg.cal`. The struct layouts here are the ABI contract of
``include/mmg/mmg.h``, ``cal.h`` and ``sim.h``; ``tests/test_layout.py``
compares every size and offset with a C program compiled against the
headers.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import threading
from ctypes import (POINTER, Structure, c_char_p, c_double, c_int, c_size_t, c_uint,
                    c_uint64, c_ulonglong, c_void_p)
from pathlib import Path
from typing import List, Optional, Sequence, Tuple

from .errors import LibraryNotFoundError, MmgError, VersionMismatchError, error_class

#: The library version this binding is written for: (major, minor, patch).
#: A library with the same major and a minor at least this one is accepted
#: (minor versions only add functions and struct fields, see mmg.h).
EXPECTED_VERSION: Tuple[int, int, int] = (0, 1, 0)

#: The SONAME major of libmmg.so / libmmg-cal.so this binding loads.
SOVERSION = "0"

# ---------------------------------------------------------------------------
# library lookup


def _repo_root() -> Path:
    # bindings/python/mmg/_lib.py -> parents: mmg, python, bindings, <repo>
    return Path(__file__).resolve().parents[3]


def _build_dir() -> Path:
    env = os.environ.get("MMG_BUILD_DIR")
    return Path(env) if env else _repo_root() / "build"


def _file_names(base: str) -> List[str]:
    if sys.platform == "darwin":
        return ["lib%s.%s.dylib" % (base, SOVERSION), "lib%s.dylib" % base]
    if sys.platform == "win32":
        return ["%s-%s.dll" % (base, SOVERSION), "lib%s-%s.dll" % (base, SOVERSION), "%s.dll" % base]
    return ["lib%s.so.%s" % (base, SOVERSION)]


def _load(base: str, env_var: str, tree_subdir: str, siblings: Sequence[Path]) -> ctypes.CDLL:
    """Load library `base` ('mmg' or 'mmg-cal').

    Order: the file named by ``env_var`` (no fallback when it is set), the
    directories in `siblings`, the build tree (``$MMG_BUILD_DIR`` or
    ``<repo>/build``, subdirectory `tree_subdir`), then the system loader.
    """
    tried: List[str] = []
    explicit = os.environ.get(env_var)
    if explicit:
        try:
            return ctypes.CDLL(explicit)
        except OSError as e:
            raise LibraryNotFoundError(
                None, "cannot load lib%s from %s=%s: %s" % (base, env_var, explicit, e)) from None
    candidates: List[str] = []
    for d in list(siblings) + [_build_dir() / tree_subdir]:
        candidates += [str(d / n) for n in _file_names(base)]
    for c in candidates:
        if os.path.exists(c):
            try:
                return ctypes.CDLL(c)
            except OSError as e:
                tried.append("%s (%s)" % (c, e))
        else:
            tried.append("%s (not found)" % c)
    found = ctypes.util.find_library(base)
    for name in ([found] if found else []) + _file_names(base):
        try:
            return ctypes.CDLL(name)
        except OSError as e:
            tried.append("%s (%s)" % (name, e))
    raise LibraryNotFoundError(
        None, "cannot find lib%s; set %s to the library file. Tried:\n  %s"
        % (base, env_var, "\n  ".join(tried)))


def version_tuple(number: int) -> Tuple[int, int, int]:
    """Split MAJOR·10000 + MINOR·100 + PATCH into (major, minor, patch)."""
    return (number // 10000, number // 100 % 100, number % 100)


def parse_version(text: str) -> Tuple[int, int, int]:
    """Parse "MAJOR.MINOR.PATCH" (or a MMG_VERSION_NUMBER integer)."""
    text = text.strip()
    if "." in text:
        parts = [int(p) for p in text.split(".")]
        parts += [0] * (3 - len(parts))
        if len(parts) != 3:
            raise ValueError("version must be MAJOR.MINOR.PATCH, got %r" % text)
        return (parts[0], parts[1], parts[2])
    return version_tuple(int(text))


def check_version(library_number: int,
                  expected: Optional[Tuple[int, int, int]] = None) -> Tuple[int, int, int]:
    """Check a library version number against the version the binding expects.

    Args:
        library_number: ``mmg_version()`` of the loaded library.
        expected: (major, minor, patch) the binding is written for; default
            :data:`EXPECTED_VERSION`, or ``$MMG_EXPECT_VERSION`` when set (a
            testing aid that simulates a binding written for another version).

    Returns:
        The library version as a tuple.

    Raises:
        VersionMismatchError: the major differs, or the library's minor is
            older than the binding's (its structs would be smaller).
    """
    if expected is None:
        env = os.environ.get("MMG_EXPECT_VERSION")
        expected = parse_version(env) if env else EXPECTED_VERSION
    have = version_tuple(library_number)
    if have[0] != expected[0] or have[1] < expected[1]:
        raise VersionMismatchError(
            None,
            "libmmg version mismatch: the loaded library is %d.%d.%d but this binding "
            "expects %d.%d.x (same major, minor >= %d); rebuild or point MMG_LIBRARY at a "
            "matching libmmg" % (have + expected[:2] + expected[1:2]),
            "mmg_version", library_version=have, expected_version=tuple(expected))
    return have


# ---------------------------------------------------------------------------
# structs (mmg.h)


class mmg_config(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("sample_rate_hz", c_double),
        ("drive_freq_hz", c_double),
        ("drive_phase_rad", c_double),
        ("sense_freq_hz", c_double),
        ("sense_q", c_double),
        ("pump_freq_hz", c_double),
        ("pump_depth", c_double),
        ("pump_phase_rad", c_double),
        ("scale_factor", c_double),
        ("latitude_rad", c_double),
        ("method", c_int),
        ("target_sigma_rad", c_double),
        ("position_settle_s", c_double),
        ("filter_cutoff_hz", c_double),
        ("filter_order", c_int),
        ("decimation", c_int),
        ("output_ring", c_int),
    ]


class mmg_azimuth(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("state", c_int),
        ("flags", c_uint),
        ("azimuth_rad", c_double),
        ("sigma_rad", c_double),
        ("rate_rad_s", c_double),
        ("rate_sigma_rad_s", c_double),
        ("quadrature_rad_s", c_double),
        ("center", c_double),
        ("swing", c_double),
        ("elapsed_s", c_double),
        ("samples", c_ulonglong),
        ("rejected", c_ulonglong),
        ("positions", c_uint),
        ("azimuth_alt_rad", c_double),
        ("quadrature_sigma_rad_s", c_double),
        ("feedthrough_re", c_double),
        ("feedthrough_im", c_double),
        ("bias_rad_s", c_double),
        ("bias_sigma_rad_s", c_double),
        ("mismatch_chi2", c_double),
        ("settle_remaining_s", c_double),
        ("used", c_ulonglong),
    ]


class mmg_output(Structure):
    _fields_ = [
        ("t_s", c_double),
        ("z_re", c_double),
        ("z_im", c_double),
        ("beta_rad", c_double),
    ]


# ---------------------------------------------------------------------------
# structs (cal.h)


class mmg_cal_response(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("dc_r", c_double * 2),
        ("beat_r", c_double * 2),
        ("dc_q", c_double * 2),
        ("beat_q", c_double * 2),
        ("floquet_max", c_double),
        ("m_th", c_double),
        ("harmonics", c_int),
        ("stable", c_int),
        ("multipliers", (c_double * 2) * 2),
        ("forcing_per_rate", c_double),
    ]


class mmg_cal_model(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("t_ref", c_double),
        ("f0_hz", c_double * 4),
        ("q", c_double * 4),
        ("pump_depth", c_double * 4),
        ("pump_phase_rad", c_double * 4),
        ("scale", c_double * 4),
        ("t_min", c_double),
        ("t_max", c_double),
        ("grid", c_uint),
        ("npoints", c_uint),
        ("t_pts", POINTER(c_double)),
        ("f0_pts", POINTER(c_double)),
        ("q_pts", POINTER(c_double)),
        ("m_pts", POINTER(c_double)),
        ("phase_pts", POINTER(c_double)),
        ("scale_pts", POINTER(c_double)),
    ]


class mmg_cal_point(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("t_celsius", c_double),
        ("f0_hz", c_double),
        ("q", c_double),
        ("pump_depth", c_double),
        ("pump_phase_rad", c_double),
        ("scale", c_double),
        ("dc_r", c_double * 2),
        ("beat_r", c_double * 2),
        ("dc_q", c_double * 2),
        ("beat_q", c_double * 2),
        ("floquet_max", c_double),
        ("m_th", c_double),
    ]


class mmg_cal_table_info(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("version", c_uint),
        ("points", c_uint),
        ("t_min", c_double),
        ("t_max", c_double),
        ("t_ref", c_double),
        ("sample_rate_hz", c_double),
        ("drive_freq_hz", c_double),
        ("drive_phase_rad", c_double),
        ("pump_freq_hz", c_double),
    ]


# ---------------------------------------------------------------------------
# structs (sim.h)


class mmg_sim_params(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("device", mmg_config),
        ("plant", c_int),
        ("start_at_rest", c_int),
        ("heading_rad", c_double),
        ("beta_rad", c_double),
        ("roll_rad", c_double),
        ("pitch_rad", c_double),
        ("noise_sigma", c_double),
        ("force_noise_density", c_double),
        ("quadrature_rad_s", c_double),
        ("feedthrough_re", c_double),
        ("feedthrough_im", c_double),
        ("dc_offset", c_double),
        ("bias_rad_s", c_double),
        ("seed", c_uint64),
        ("drive_q", c_double),
        ("inertia", c_double * 3),
        ("base_rate", c_double * 3),
        ("base_rate_dot", c_double * 3),
        ("beta_freq_hz", c_double),
        ("beta_q", c_double),
        ("beta_pump_ratio", c_double),
        ("drive_amplitude_rad", c_double),
    ]


class mmg_sim_truth(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("t_s", c_double),
        ("samples", c_ulonglong),
        ("rate_rad_s", c_double),
        ("heading_rad", c_double),
        ("beta_rad", c_double),
        ("alpha", c_double),
        ("drive", c_double),
        ("beta_axis", c_double),
        ("body_rate", c_double * 3),
    ]


#: every public struct mirrored here, by C name (used by the layout test)
STRUCTS = {c.__name__: c for c in (
    mmg_config, mmg_azimuth, mmg_output, mmg_cal_response, mmg_cal_model, mmg_cal_point,
    mmg_cal_table_info, mmg_sim_params, mmg_sim_truth)}

# ---------------------------------------------------------------------------
# prototypes

_P = c_void_p  # opaque handle pointers are passed as plain addresses


def _proto(lib: ctypes.CDLL, name: str, restype, argtypes, optional: bool = False):
    try:
        f = getattr(lib, name)
    except AttributeError:
        if optional:
            return None
        raise
    f.restype = restype
    f.argtypes = argtypes
    return f


class Runtime:
    """The loaded libmmg with typed prototypes (one instance per process)."""

    def __init__(self, lib: ctypes.CDLL) -> None:
        self.lib = lib
        self.mmg_version = _proto(lib, "mmg_version", c_uint, [])
        self.mmg_strerror = _proto(lib, "mmg_strerror", c_char_p, [c_int])
        self.mmg_config_init = _proto(lib, "mmg_config_init", c_int, [POINTER(mmg_config)])
        self.mmg_config_check = _proto(lib, "mmg_config_check", c_int,
                                       [POINTER(mmg_config), c_char_p, c_size_t])
        self.mmg_footprint = _proto(lib, "mmg_footprint", c_size_t, [POINTER(mmg_config)])
        self.mmg_create = _proto(lib, "mmg_create", c_int, [POINTER(mmg_config), POINTER(_P)])
        self.mmg_create_in = _proto(lib, "mmg_create_in", c_int,
                                    [c_void_p, c_size_t, POINTER(mmg_config), POINTER(_P)])
        self.mmg_destroy = _proto(lib, "mmg_destroy", None, [_P])
        self.mmg_reset = _proto(lib, "mmg_reset", c_int, [_P])
        self.mmg_feed_samples = _proto(lib, "mmg_feed_samples", c_int, [_P, c_void_p, c_size_t])
        self.mmg_feed_samples_f64 = _proto(lib, "mmg_feed_samples_f64", c_int,
                                           [_P, c_void_p, c_size_t])
        self.mmg_set_position = _proto(lib, "mmg_set_position", c_int, [_P, c_double])
        self.mmg_set_attitude = _proto(lib, "mmg_set_attitude", c_int, [_P, c_double, c_double])
        self.mmg_load_calibration = _proto(lib, "mmg_load_calibration", c_int,
                                           [_P, c_char_p, c_size_t])
        self.mmg_set_temperature = _proto(lib, "mmg_set_temperature", c_int, [_P, c_double])
        self.mmg_get_azimuth = _proto(lib, "mmg_get_azimuth", c_int, [_P, POINTER(mmg_azimuth)])
        self.mmg_read_output = _proto(lib, "mmg_read_output", c_int,
                                      [_P, c_void_p, c_size_t, POINTER(c_size_t)])
        self.mmg_output_dropped = _proto(lib, "mmg_output_dropped", c_ulonglong, [_P])
        self.mmg_threshold = _proto(lib, "mmg_threshold", c_int,
                                    [POINTER(mmg_config), POINTER(c_double)])

    def strerror(self, code: int) -> str:
        """mmg_strerror(code) as a str."""
        return (self.mmg_strerror(code) or b"unknown error").decode("utf-8", "replace")

    def error(self, code: int, function: str, detail: str = "") -> MmgError:
        """The exception for a failing call (not raised)."""
        return error_class(code)(code, self.strerror(code), function, detail)

    def check(self, code: int, function: str, detail: str = "") -> None:
        """Raise the matching MmgError subclass if code is not MMG_OK."""
        if code != 0:
            raise self.error(code, function, detail)


class CalLibrary:
    """The loaded libmmg-cal with typed prototypes."""

    def __init__(self, lib: ctypes.CDLL) -> None:
        self.lib = lib
        C = POINTER(mmg_config)
        self.mmg_cal_steady = _proto(lib, "mmg_cal_steady", c_int, [C, POINTER(mmg_cal_response)])
        self.mmg_cal_model_init = _proto(lib, "mmg_cal_model_init", c_int,
                                         [C, POINTER(mmg_cal_model)])
        self.mmg_cal_table_size = _proto(lib, "mmg_cal_table_size", c_size_t, [c_uint])
        self.mmg_cal_table_build = _proto(lib, "mmg_cal_table_build", c_int,
                                          [C, POINTER(mmg_cal_model), c_void_p, c_size_t,
                                           POINTER(c_size_t)])
        self.mmg_cal_table_check = _proto(lib, "mmg_cal_table_check", c_int,
                                          [c_char_p, c_size_t, POINTER(mmg_cal_table_info)])
        self.mmg_cal_table_point = _proto(lib, "mmg_cal_table_point", c_int,
                                          [c_char_p, c_size_t, c_uint, POINTER(mmg_cal_point)])
        S = POINTER(mmg_sim_params)
        self.mmg_sim_params_init = _proto(lib, "mmg_sim_params_init", c_int, [S])
        self.mmg_sim_create = _proto(lib, "mmg_sim_create", c_int, [S, POINTER(_P)])
        self.mmg_sim_destroy = _proto(lib, "mmg_sim_destroy", None, [_P])
        self.mmg_sim_generate = _proto(lib, "mmg_sim_generate", c_int, [_P, c_void_p, c_size_t])
        self.mmg_sim_generate_f32 = _proto(lib, "mmg_sim_generate_f32", c_int,
                                           [_P, c_void_p, c_size_t])
        self.mmg_sim_set_orientation = _proto(lib, "mmg_sim_set_orientation", c_int,
                                              [_P, c_double, c_double, c_double, c_double])
        self.mmg_sim_update = _proto(lib, "mmg_sim_update", c_int, [_P, S])
        self.mmg_sim_get_truth = _proto(lib, "mmg_sim_get_truth", c_int,
                                        [_P, POINTER(mmg_sim_truth)])


def _load_runtime() -> Runtime:
    rt = Runtime(_load("mmg", "MMG_LIBRARY", "lib", []))
    check_version(rt.mmg_version())
    return rt


#: libmmg, loaded and version-checked at import of :mod:`mmg`.
runtime: Runtime = _load_runtime()

_cal: Optional[CalLibrary] = None
_cal_lock = threading.Lock()


def cal_library() -> CalLibrary:
    """libmmg-cal, loaded on first use (``$MMG_CAL_LIBRARY``, beside libmmg,
    the build tree's lib/cal, then the system loader)."""
    global _cal
    with _cal_lock:
        if _cal is None:
            siblings: List[Path] = []
            if os.environ.get("MMG_LIBRARY"):
                d = Path(os.environ["MMG_LIBRARY"]).resolve().parent
                siblings = [d / "cal", d]
            _cal = CalLibrary(_load("mmg-cal", "MMG_CAL_LIBRARY", "lib/cal", siblings))
        return _cal
