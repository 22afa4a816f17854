"""pytest set-up: the package from this source tree, the shared helpers in
bindings/tests, and the C helper programs (built by meson, or compiled here
with the system C compiler when the tests are run by hand)."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
PYROOT = HERE.parent                  # bindings/python
BINDINGS = PYROOT.parent              # bindings
REPO = BINDINGS.parent
for p in (str(PYROOT), str(BINDINGS / "tests")):
    if p not in sys.path:
        sys.path.insert(0, p)


def _compile(tmp: Path, name: str, link: bool) -> str:
    cc = os.environ.get("CC", "cc").split()
    if not shutil.which(cc[0]):
        pytest.skip("no C compiler to build %s" % name)
    exe = tmp / name
    cmd = cc + ["-std=c11", "-I", str(REPO / "include"), str(BINDINGS / "c" / (name + ".c")),
                "-o", str(exe)]
    if link:
        import mmg  # noqa: F401  (the library that is loaded is the one to link)
        lib = Path(mmg._lib.runtime.lib._name).resolve()
        cmd += [str(lib), "-Wl,-rpath," + str(lib.parent), "-lm"]
    env = os.environ.copy()
    env.pop("LD_PRELOAD", None)
    subprocess.run(cmd, check=True, env=env)
    return str(exe)


@pytest.fixture(scope="session")
def layout_exe(tmp_path_factory) -> str:
    """mmg-bind-layout (MMG_BIND_LAYOUT, or compiled from bindings/c/layout.c)."""
    return os.environ.get("MMG_BIND_LAYOUT") or _compile(tmp_path_factory.mktemp("c"), "layout", False)


@pytest.fixture(scope="session")
def replay_exe(tmp_path_factory) -> str:
    """mmg-bind-replay (MMG_BIND_REPLAY, or compiled and linked to the loaded libmmg)."""
    return os.environ.get("MMG_BIND_REPLAY") or _compile(tmp_path_factory.mktemp("c"), "replay", True)


@pytest.fixture(scope="session")
def stream():
    """A 20 s noisy default-profile stream, heading 30° (numpy float32 or array('f'))."""
    import mmg.sim
    with mmg.sim.Simulator(heading_rad=0.5236, noise_sigma=0.005, seed=7) as sim:
        return sim.generate(2_000_000)


def child_env(**extra: str) -> dict:
    """Environment for a child interpreter that imports the same mmg."""
    env = os.environ.copy()
    env["PYTHONPATH"] = os.pathsep.join([str(PYROOT), str(BINDINGS / "tests")] +
                                        ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    env.update(extra)
    return env
