"""Shared helpers of the bindings' cross-language tests: the C-style hex
float format, the stream used by the bit-identity test, and the Python
replay that prints exactly the lines of bindings/c/replay.c.

Needs ``bindings/python`` on sys.path (the callers put it there).
"""
from __future__ import annotations

import math
import os
import struct
import subprocess
from typing import List, Optional, Sequence, Tuple

#: (sample index, β in rad) of each set_position() in the bit-identity stream
SCHEDULE: Tuple[Tuple[int, float], ...] = ((600_000, math.pi / 2), (1_200_000, math.pi))
#: samples of the bit-identity stream (18 s at 100 kHz), with NaN at these indices
LENGTH = 1_800_000
NAN_AT = (12_345, 12_346, 900_001)


def c_hex(x: float) -> str:
    """A double formatted like glibc's printf("%a")."""
    bits = struct.unpack("<Q", struct.pack("<d", x))[0]
    sign = "-" if bits >> 63 else ""
    if math.isnan(x):
        return sign + "nan"
    if math.isinf(x):
        return sign + "inf"
    e, m = (bits >> 52) & 0x7FF, bits & ((1 << 52) - 1)
    if e == 0 and m == 0:
        return sign + "0x0p+0"
    lead, exp = ("0", -1022) if e == 0 else ("1", e - 1023)
    digits = ("%013x" % m).rstrip("0")
    return "%s0x%s%sp%+d" % (sign, lead, "." + digits if digits else "", exp)


def dbl_line(name: str, x: float) -> str:
    """One line of a replay's output for a double field."""
    bits = struct.unpack("<Q", struct.pack("<d", x))[0]
    return "%s %s %016x" % (name, c_hex(x), bits)


def azimuth_lines(az) -> List[str]:
    """Every field of an mmg.Azimuth, as bindings/c/replay.c prints them."""
    out = ["state %d" % int(az.state), "flags 0x%x" % int(az.flags)]
    for name in ("azimuth_rad", "sigma_rad", "rate_rad_s", "rate_sigma_rad_s",
                 "quadrature_rad_s", "center", "swing", "elapsed_s"):
        out.append(dbl_line(name, getattr(az, name)))
    out += ["samples %d" % az.samples, "rejected %d" % az.rejected,
            "positions %d" % az.positions]
    for name in ("azimuth_alt_rad", "quadrature_sigma_rad_s", "feedthrough_re", "feedthrough_im",
                 "bias_rad_s", "bias_sigma_rad_s", "mismatch_chi2", "settle_remaining_s"):
        out.append(dbl_line(name, getattr(az, name)))
    out.append("used %d" % az.used)
    return out


def schedule_args(schedule: Sequence[Tuple[int, float]]) -> List[str]:
    """--at N:BETA options (β printed with repr, exact)."""
    args: List[str] = []
    for n, beta in schedule:
        args += ["--at", "%d:%r" % (n, beta)]
    return args


def make_stream(path: str, length: int = LENGTH,
                schedule: Sequence[Tuple[int, float]] = SCHEDULE,
                nan_at: Sequence[int] = NAN_AT, heading_rad: float = 2.391,
                seed: int = 20240501) -> None:
    """Simulate a three-position run with noise, quadrature, feedthrough and a
    few NaN samples, and write it as raw native float32 to `path`."""
    import array

    import mmg.sim
    params = dict(heading_rad=heading_rad, noise_sigma=0.004, quadrature_rad_s=5 * 7.292115e-5,
                  feedthrough_re=0.01, feedthrough_im=-0.004, seed=seed)
    chunks = []
    with mmg.sim.Simulator(**params) as sim:
        pos = 0
        for n, beta in list(schedule) + [(length, None)]:
            part = sim.generate(n - pos, "float32")
            chunks.append(bytes(memoryview(part).cast("B")))
            pos = n
            if beta is not None:
                sim.set_orientation(heading_rad, beta)
    data = array.array("f")
    data.frombytes(b"".join(chunks))
    for i in nan_at:
        data[i] = float("nan")
    with open(path, "wb") as f:
        data.tofile(f)


def replay_python(path: str, schedule: Sequence[Tuple[int, float]] = SCHEDULE,
                  chunk: Optional[int] = None, method: str = "model") -> List[str]:
    """Replay a raw float32 file through the Python binding."""
    import mmg
    from mmg._buffers import numpy as np
    with open(path, "rb") as f:
        raw = f.read()
    if np is not None:
        samples = np.frombuffer(raw, dtype=np.float32)  # read-only, still zero-copy
    else:
        samples = memoryview(bytearray(raw)).cast("f")
    with mmg.Gyrocompass(method=method) as g:
        pos = 0
        for n, beta in list(schedule) + [(len(samples), None)]:
            while pos < n:
                m = n - pos if chunk is None else min(chunk, n - pos)
                g.feed(samples[pos:pos + m])
                pos += m
            if beta is not None:
                g.set_position(beta)
        return azimuth_lines(g.azimuth())


def native_env() -> dict:
    """The environment for native programs (C helpers, cargo): without the
    LD_PRELOAD of the ASan runtime that the uninstrumented Python needs in
    sanitizer builds (clang links it statically into executables, and two
    runtimes abort)."""
    env = os.environ.copy()
    env.pop("LD_PRELOAD", None)
    return env


def run(cmd: Sequence[str], env: Optional[dict] = None, timeout: float = 900) -> List[str]:
    """Run a replay program; its stdout lines (raises on failure, showing stderr)."""
    p = subprocess.run(list(cmd), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       env=env if env is not None else native_env(), timeout=timeout)
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d):\n%s%s" % (" ".join(cmd), p.returncode,
                                                      p.stdout.decode(), p.stderr.decode()))
    return p.stdout.decode().splitlines()
