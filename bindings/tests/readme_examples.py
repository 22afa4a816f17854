#!/usr/bin/env python3
"""Run the Python and the Rust example of bindings/README.md exactly as
written there: extract the ```python and ```rust blocks, check they are at
most 10 lines, run the Python block with this interpreter and the Rust block
as the main.rs of a scratch cargo project depending on bindings/rust/mmg,
and require both to print the same final "heading ..." line (same simulator
seed, same library: the same bits).

usage: readme_examples.py --readme bindings/README.md [--cargo CARGO --crate bindings/rust/mmg
                          --workdir DIR]
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def blocks(text: str, lang: str) -> list:
    return re.findall(r"^```%s\n(.*?)^```" % lang, text, flags=re.S | re.M)


def run(cmd, env, cwd=None) -> str:
    print("$ " + " ".join(str(c) for c in cmd), flush=True)
    p = subprocess.run([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       env=env, cwd=cwd, timeout=900)
    out = p.stdout.decode()
    sys.stdout.write(out)
    if p.returncode != 0:
        sys.stdout.write(p.stderr.decode())
        raise SystemExit("failed with exit status %d" % p.returncode)
    return out


def loader_path(env) -> str:
    """The library directories pkg-config reports (what `meson devenv` puts
    on LD_LIBRARY_PATH): a program outside the mmg crate has no rpath."""
    try:
        out = subprocess.run(["pkg-config", "--libs-only-L", "mmg-cal", "mmg"], env=env,
                             stdout=subprocess.PIPE, check=True).stdout.decode()
    except (OSError, subprocess.CalledProcessError):
        return ""
    return os.pathsep.join(f[2:] for f in out.split() if f.startswith("-L"))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--readme", default=str(HERE.parent / "README.md"))
    ap.add_argument("--cargo", default="")
    ap.add_argument("--crate", default=str(HERE.parent / "rust" / "mmg"))
    ap.add_argument("--workdir", default="")
    a = ap.parse_args()
    text = Path(a.readme).read_text(encoding="utf-8")
    py, rs = blocks(text, "python"), blocks(text, "rust")
    if len(py) != 1 or len(rs) != 1:
        raise SystemExit("expected one ```python and one ```rust block, found %d and %d"
                         % (len(py), len(rs)))
    for lang, code in (("python", py[0]), ("rust", rs[0])):
        n = len(code.rstrip("\n").splitlines())
        print("README %s example: %d lines" % (lang, n))
        if n > 10:
            raise SystemExit("the %s example has %d lines (at most 10)" % (lang, n))

    env = os.environ.copy()
    env["PYTHONPATH"] = os.pathsep.join([str(HERE.parent / "python")] +
                                        ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    work = Path(a.workdir) if a.workdir else Path(tempfile.mkdtemp(prefix="mmg-readme-"))
    work.mkdir(parents=True, exist_ok=True)
    (work / "readme_example.py").write_text(py[0], encoding="utf-8")
    py_out = run([sys.executable, work / "readme_example.py"], env)
    lines = {"python": py_out.strip().splitlines()[-1]}

    if a.cargo:
        proj = work / "rust"
        (proj / "src").mkdir(parents=True, exist_ok=True)
        (proj / "Cargo.toml").write_text(
            '[package]\nname = "readme-example"\nversion = "0.0.0"\nedition = "2021"\n'
            'publish = false\n\n[dependencies]\nmmg = { path = "%s" }\n\n[workspace]\n'
            % Path(a.crate).resolve().as_posix(), encoding="utf-8")
        (proj / "src" / "main.rs").write_text(rs[0], encoding="utf-8")
        renv = env.copy()
        renv.pop("LD_PRELOAD", None)
        lp = loader_path(renv)
        if lp:
            renv["LD_LIBRARY_PATH"] = os.pathsep.join(
                [lp] + ([renv["LD_LIBRARY_PATH"]] if renv.get("LD_LIBRARY_PATH") else []))
        rs_out = run([a.cargo, "run", "--offline", "--quiet", "--manifest-path",
                      proj / "Cargo.toml"], renv)
        lines["rust"] = rs_out.strip().splitlines()[-1]
    else:
        print("Rust example: skipped (no cargo, or a sanitizer build)")

    print("\nlast lines: %s" % lines)
    if len(set(lines.values())) != 1:
        raise SystemExit("the examples disagree")
    if not lines["python"].startswith("heading "):
        raise SystemExit("unexpected output")
    print("README examples OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
