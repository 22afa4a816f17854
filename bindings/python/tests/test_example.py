"""The example script runs, with and without matplotlib."""
from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import PYROOT, child_env

EXAMPLE = PYROOT / "examples" / "simulate_and_estimate.py"


def test_example_writes_png(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "run.png"
    p = subprocess.run([sys.executable, str(EXAMPLE), "--seconds", "6", "--out", str(out)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=child_env(MPLBACKEND="Agg"),
                       timeout=300)
    assert p.returncode == 0, p.stderr.decode()
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "final:" in p.stdout.decode()


def test_example_without_matplotlib(tmp_path):
    out = tmp_path / "run.png"
    code = ("import sys, runpy; sys.modules['matplotlib'] = None; "
            "sys.argv = [%r, '--seconds', '3', '--out', %r]; "
            "runpy.run_path(%r, run_name='__main__')" % (str(EXAMPLE), str(out), str(EXAMPLE)))
    p = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       env=child_env(), timeout=300)
    assert p.returncode == 0, p.stderr.decode()
    assert "matplotlib is not installed" in p.stdout.decode() and not out.exists()
