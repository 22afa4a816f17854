"""Turning caller data into (pointer, count) pairs for the C feeding
functions, without copying where possible.

Zero-copy: aligned C-contiguous numpy float32/float64 arrays (read-only
ones too) and writable aligned C-contiguous buffers of C float/double (``array.array('f')``,
``memoryview(...).cast('d')``, ctypes arrays). Everything else is converted
once: read-only or non-contiguous buffers are copied, other numeric data
(integer arrays, lists, generators) becomes float64.
"""
from __future__ import annotations

import array
import ctypes
import sys
from typing import Any, NamedTuple

try:  # numpy is optional
    import numpy as _np
except ImportError:  # pragma: no cover - exercised where numpy is absent
    _np = None

__all__ = ["Samples", "as_samples", "writable_samples", "numpy"]

#: the numpy module, or None when it is not installed
numpy = _np

_LITTLE = sys.byteorder == "little"
_F32 = {"f", "@f", "=f", "<f" if _LITTLE else ">f"}
_F64 = {"d", "@d", "=d", "<d" if _LITTLE else ">d"}


class Samples(NamedTuple):
    """A C view of sample data: ``kind`` is 'f' (float) or 'd' (double)."""

    kind: str
    address: int
    count: int
    keepalive: Any  # the object owning the memory; keep it referenced during the call
    copied: bool


def _from_numpy(a: Any) -> Samples:
    kind = a.dtype.kind
    if kind == "c":
        raise TypeError("complex samples are not accepted: the sense pickoff is real")
    if kind not in "fiub":
        raise TypeError("samples must be numeric, got a numpy array of dtype %s" % a.dtype)
    native = a.dtype.isnative and a.flags.aligned
    if a.dtype == _np.float32 and native and a.flags.c_contiguous:
        return Samples("f", a.ctypes.data if a.size else 0, a.size, a, False)
    if a.dtype == _np.float64 and native and a.flags.c_contiguous:
        return Samples("d", a.ctypes.data if a.size else 0, a.size, a, False)
    target = _np.float32 if a.dtype == _np.float32 else _np.float64
    b = _np.array(a, dtype=target, order="C", copy=True).reshape(-1)  # a fresh, aligned copy
    return Samples("f" if target is _np.float32 else "d", b.ctypes.data if b.size else 0,
                   b.size, b, True)


def _address(m: memoryview, kind: str) -> Samples:
    n = m.nbytes // m.itemsize
    if n == 0:
        return Samples(kind, 0, 0, None, False)
    if not m.readonly and m.c_contiguous:
        arr = (ctypes.c_char * m.nbytes).from_buffer(m)
        if ctypes.addressof(arr) % m.itemsize == 0:  # C needs aligned floats
            return Samples(kind, ctypes.addressof(arr), n, (m, arr), False)
        del arr
    raw = m.tobytes()  # C order; a copy
    arr = (ctypes.c_char * len(raw)).from_buffer_copy(raw)
    return Samples(kind, ctypes.addressof(arr), n, arr, True)


def as_samples(obj: Any) -> Samples:
    """A read-only C view of `obj` as float or double samples.

    Args:
        obj: numpy array, buffer of 'f'/'d' items, or any iterable of numbers.

    Raises:
        TypeError: for complex, byte or non-numeric data.
    """
    if _np is not None and isinstance(obj, _np.ndarray):
        return _from_numpy(obj)
    if isinstance(obj, (str, bytes, bytearray)):
        raise TypeError("samples must be numbers, not %s; for raw float32 bytes use "
                        "memoryview(data).cast('f') or numpy.frombuffer(data, numpy.float32)"
                        % type(obj).__name__)
    try:
        m = memoryview(obj)
    except TypeError:
        m = None
    if m is not None:
        fmt = m.format
        if fmt in _F32:
            return _address(m, "f")
        if fmt in _F64:
            return _address(m, "d")
        if fmt in ("B", "b", "c") and not isinstance(obj, array.array):
            raise TypeError("a byte buffer is not a sample buffer; cast it first, e.g. "
                            "memoryview(data).cast('f') for raw float32")
        obj = m.tolist() if m.ndim <= 1 else list(m.cast("B").cast(fmt))
    try:
        a = array.array("d", obj)
    except TypeError as e:
        raise TypeError("samples must be a numpy array, a buffer of float/double or a "
                        "sequence of real numbers (%s: %s)" % (type(obj).__name__, e)) from None
    m = memoryview(a)
    s = _address(m, "d")
    return Samples("d", s.address, s.count, (a, s.keepalive), True)


def writable_samples(obj: Any) -> Samples:
    """A writable, zero-copy C view of a float32/float64 buffer (for generate-into).

    Raises:
        TypeError: if `obj` is not a writable C-contiguous float/double buffer.
    """
    if _np is not None and isinstance(obj, _np.ndarray):
        if not obj.flags.writeable or not obj.flags.c_contiguous or not obj.dtype.isnative \
                or not obj.flags.aligned or obj.dtype not in (_np.float32, _np.float64):
            raise TypeError("out must be a writable C-contiguous float32 or float64 array")
        return Samples("f" if obj.dtype == _np.float32 else "d",
                       obj.ctypes.data if obj.size else 0, obj.size, obj, False)
    m = memoryview(obj)
    if m.readonly or not m.c_contiguous or (m.format not in _F32 and m.format not in _F64):
        raise TypeError("out must be a writable C-contiguous buffer of float or double")
    s = _address(m, "f" if m.format in _F32 else "d")
    if s.copied:
        raise TypeError("out must be aligned to its item size")
    return s
