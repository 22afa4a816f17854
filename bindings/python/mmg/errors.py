"""Exceptions raised by the :mod:`mmg` binding.

Every error is an :class:`MmgError`. It carries the C error code
(:attr:`MmgError.code`, one of the negative ``MMG_E_*`` values, or ``None``
for errors the binding itself detects before calling C), the library's own
sentence for that code (:attr:`MmgError.message`, from ``mmg_strerror``), the
C function that failed (:attr:`MmgError.function`) and, where the library can
say more, a detail (:attr:`MmgError.detail`: the ``mmg_config_check`` reason
when a handle cannot be created, the fit message for ``mmg_cal_fit``).

The subclasses also derive from the closest built-in exception, so that
``except ValueError`` catches a bad argument and ``except ImportError`` a
library that cannot be loaded.

This module does not load the C library and can be imported on its own.
"""
from __future__ import annotations

from typing import Dict, Optional, Type

__all__ = [
    "MmgError", "NullError", "StructSizeError", "RangeError", "ConfigError",
    "ThresholdError", "NoMemoryError", "BufferSizeError", "AlignmentError",
    "PositionsError", "NumericError", "CalibrationError", "CalMagicError",
    "CalVersionError", "CalTruncatedError", "CalCrcError", "CalFieldError",
    "CalMismatchError", "NoCalibrationError", "TemperatureError",
    "UnidentifiableError", "NoConvergenceError", "InconsistentError",
    "ClosedError", "LibraryNotFoundError", "VersionMismatchError",
    "error_class", "ERROR_NAMES",
]

#: ``MMG_E_*`` names by value (the values are part of the ABI and never change).
ERROR_NAMES: Dict[int, str] = {
    0: "MMG_OK",
    -1: "MMG_E_NULL",
    -2: "MMG_E_STRUCT_SIZE",
    -3: "MMG_E_RANGE",
    -4: "MMG_E_CONFIG",
    -5: "MMG_E_THRESHOLD",
    -6: "MMG_E_NOMEM",
    -7: "MMG_E_BUFFER",
    -8: "MMG_E_ALIGN",
    -9: "MMG_E_POSITIONS",
    -10: "MMG_E_NUMERIC",
    -20: "MMG_E_CAL_MAGIC",
    -21: "MMG_E_CAL_VERSION",
    -22: "MMG_E_CAL_TRUNCATED",
    -23: "MMG_E_CAL_CRC",
    -24: "MMG_E_CAL_FIELD",
    -25: "MMG_E_CAL_MISMATCH",
    -26: "MMG_E_NO_CALIBRATION",
    -27: "MMG_E_TEMPERATURE",
    -30: "MMG_E_UNIDENTIFIABLE",
    -31: "MMG_E_NO_CONVERGENCE",
    -32: "MMG_E_INCONSISTENT",
}


class MmgError(Exception):
    """Base class of every error raised by the binding.

    Attributes:
        code: the C error code (negative ``MMG_E_*`` value), or ``None`` for an
            error found by the binding itself (library not found, version
            mismatch).
        message: ``mmg_strerror(code)``, or the binding's own sentence.
        function: the C function that returned the code (``""`` if none).
        detail: extra explanation (``mmg_config_check`` reason, fit message),
            or ``""``.
    """

    code: Optional[int]
    message: str
    function: str
    detail: str

    def __init__(self, code: Optional[int], message: str, function: str = "",
                 detail: str = "") -> None:
        self.code = code
        self.message = message
        self.function = function
        self.detail = detail
        super().__init__(self._text())

    @property
    def name(self) -> str:
        """The ``MMG_E_*`` name of :attr:`code` (``""`` when code is None)."""
        if self.code is None:
            return ""
        return ERROR_NAMES.get(self.code, "MMG_E_%d" % self.code)

    def _text(self) -> str:
        head = "%s: " % self.function if self.function else ""
        tail = " (%s)" % self.name if self.code is not None else ""
        text = head + self.message + tail
        if self.detail:
            text += ": " + self.detail
        return text

    def __reduce__(self):  # keep the attributes through pickling
        return (self.__class__, (self.code, self.message, self.function, self.detail))


class NullError(MmgError, ValueError):
    """MMG_E_NULL: a required pointer was NULL (a binding bug if it happens)."""


class StructSizeError(MmgError, TypeError):
    """MMG_E_STRUCT_SIZE: the library does not know a struct of the binding's size."""


class RangeError(MmgError, ValueError):
    """MMG_E_RANGE: an argument is non-finite or outside its documented range."""


class ConfigError(MmgError, ValueError):
    """MMG_E_CONFIG: the configuration is invalid; :attr:`detail` says why."""


class ThresholdError(ConfigError):
    """MMG_E_THRESHOLD: the pump depth is at or above the parametric threshold."""


class NoMemoryError(MmgError, MemoryError):
    """MMG_E_NOMEM: memory allocation failed."""


class BufferSizeError(MmgError, ValueError):
    """MMG_E_BUFFER: a caller buffer is too small."""


class AlignmentError(MmgError, ValueError):
    """MMG_E_ALIGN: a caller buffer is not aligned to MMG_ALIGNMENT."""


class PositionsError(MmgError, ValueError):
    """MMG_E_POSITIONS: more than MMG_MAX_POSITIONS distinct positions."""


class NumericError(MmgError, ArithmeticError):
    """MMG_E_NUMERIC: a numerical computation failed (singular system)."""


class CalibrationError(MmgError, ValueError):
    """Base of the calibration-blob errors (``MMG_E_CAL_*``)."""


class CalMagicError(CalibrationError):
    """MMG_E_CAL_MAGIC: not a libmmg table."""


class CalVersionError(CalibrationError):
    """MMG_E_CAL_VERSION: unsupported table format version."""


class CalTruncatedError(CalibrationError):
    """MMG_E_CAL_TRUNCATED: the blob is shorter than its header says."""


class CalCrcError(CalibrationError):
    """MMG_E_CAL_CRC: CRC-32 mismatch, the blob is corrupt."""


class CalFieldError(CalibrationError):
    """MMG_E_CAL_FIELD: a table field is out of range or inconsistent."""


class CalMismatchError(CalibrationError):
    """MMG_E_CAL_MISMATCH: the table was built for another configuration."""


class NoCalibrationError(MmgError, RuntimeError):
    """MMG_E_NO_CALIBRATION: no calibration table is loaded."""


class TemperatureError(MmgError, ValueError):
    """MMG_E_TEMPERATURE: temperature outside the loaded table's axis."""


class UnidentifiableError(MmgError, ValueError):
    """MMG_E_UNIDENTIFIABLE: the calibration runs cannot separate the parameters."""


class NoConvergenceError(MmgError, ArithmeticError):
    """MMG_E_NO_CONVERGENCE: the calibration fit diverged."""


class InconsistentError(MmgError, ValueError):
    """MMG_E_INCONSISTENT: the calibration runs contradict each other or the model."""


class ClosedError(MmgError, ValueError):
    """A handle was used after ``close()`` (or after its ``with`` block).

    :attr:`code` is MMG_E_NULL: the C library would see a NULL handle.
    """


class LibraryNotFoundError(MmgError, ImportError):
    """The shared library could not be loaded; the message lists every path tried."""


class VersionMismatchError(MmgError, ImportError):
    """``mmg_version()`` of the loaded library is not one this binding supports.

    Attributes ``library_version`` and ``expected_version`` are
    ``(major, minor, patch)`` tuples.
    """

    library_version: tuple
    expected_version: tuple

    def __init__(self, code: Optional[int], message: str, function: str = "",
                 detail: str = "", library_version: tuple = (),
                 expected_version: tuple = ()) -> None:
        self.library_version = tuple(library_version)
        self.expected_version = tuple(expected_version)
        super().__init__(code, message, function, detail)

    def __reduce__(self):
        return (self.__class__, (self.code, self.message, self.function, self.detail,
                                 self.library_version, self.expected_version))


_BY_CODE: Dict[int, Type[MmgError]] = {
    -1: NullError,
    -2: StructSizeError,
    -3: RangeError,
    -4: ConfigError,
    -5: ThresholdError,
    -6: NoMemoryError,
    -7: BufferSizeError,
    -8: AlignmentError,
    -9: PositionsError,
    -10: NumericError,
    -20: CalMagicError,
    -21: CalVersionError,
    -22: CalTruncatedError,
    -23: CalCrcError,
    -24: CalFieldError,
    -25: CalMismatchError,
    -26: NoCalibrationError,
    -27: TemperatureError,
    -30: UnidentifiableError,
    -31: NoConvergenceError,
    -32: InconsistentError,
}


def error_class(code: int) -> Type[MmgError]:
    """The exception class for a C error code (:class:`MmgError` for an unknown one)."""
    return _BY_CODE.get(code, MmgError)
