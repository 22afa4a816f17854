#!/usr/bin/env python3
"""The acceptance test "the same recording gives the same azimuth and σ from
C, Python and Rust, bit-identical".

One simulated recording (three turntable positions, pickoff noise,
quadrature, drive feedthrough and a few NaN samples) is written as raw
float32 and replayed by

  C       bindings/c/replay.c (mmg-bind-replay), chunks of 1000 samples
  Python  the mmg package, whole segments and chunks of 4093
  Rust    cargo run --example replay (the mmg crate), chunks of 4096

with both estimation methods. Every field of the final mmg_azimuth must
print identically: the %a hex float and the IEEE-754 bit pattern of each
double. Rust is skipped (reported) when no cargo is given, e.g. in
sanitizer builds.

usage: crosslang.py --c-replay EXE [--cargo CARGO --manifest bindings/rust/Cargo.toml]
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parent / "python"), str(HERE)]

import bindlib  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--c-replay", required=True)
    ap.add_argument("--cargo", default="")
    ap.add_argument("--manifest", default=str(HERE.parent / "rust" / "Cargo.toml"))
    a = ap.parse_args()
    import mmg
    print("libmmg %s from %s" % (mmg.version(), mmg._lib.runtime.lib._name))
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "recording.f32")
        bindlib.make_stream(path)
        print("recording: %d float32 samples, positions %s, NaN at %s"
              % (bindlib.LENGTH, [(n, round(b, 6)) for n, b in bindlib.SCHEDULE],
                 list(bindlib.NAN_AT)))
        sched = bindlib.schedule_args(bindlib.SCHEDULE)
        for method in ("model", "center"):
            results = {
                "C": bindlib.run([a.c_replay, path, "--chunk", "1000", "--method", method] + sched),
                "Python": bindlib.replay_python(path, method=method),
                "Python/4093": bindlib.replay_python(path, chunk=4093, method=method),
            }
            if a.cargo:
                results["Rust"] = bindlib.run(
                    [a.cargo, "run", "--offline", "--quiet", "--manifest-path", a.manifest,
                     "-p", "mmg", "--example", "replay", "--", path, "--chunk", "4096",
                     "--method", method] + sched)
            ref = results["C"]
            names = " = ".join(results)
            print("\nmethod %s: %s" % (method.upper(), names))
            for i, line in enumerate(ref):
                same = all(len(r) == len(ref) and r[i] == line for r in results.values())
                print("  %s %s" % ("ok  " if same else "DIFF", line))
                if not same:
                    failures += 1
                    for k, r in results.items():
                        print("       %-12s %s" % (k, r[i] if i < len(r) else "<missing>"))
            for k, r in results.items():
                if len(r) != len(ref):
                    failures += 1
                    print("  %s printed %d lines, C %d" % (k, len(r), len(ref)))
    if not a.cargo:
        print("\nRust: skipped (no cargo, or a sanitizer build)")
    print("\n%s" % ("bit-identical" if failures == 0 else "%d fields differ" % failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
