"""Library loading, the version check and symbol visibility."""
from __future__ import annotations

import subprocess
import sys

import pytest

import mmg
from conftest import child_env


def run_child(code: str, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, env=child_env(**env), timeout=120)


def test_version_matches_binding():
    assert mmg.library_version() == mmg.version_info
    assert mmg.version_info[0] == mmg.EXPECTED_VERSION[0]
    assert mmg.version_info[1] >= mmg.EXPECTED_VERSION[1]
    assert mmg.version() == "%d.%d.%d" % mmg.version_info
    assert mmg.__version__ == "%d.%d.%d" % mmg.EXPECTED_VERSION


@pytest.mark.parametrize("expected", [(1, 0, 0), (0, 99, 0), (2, 1, 0)])
def test_check_version_mismatch(expected):
    number = mmg._lib.runtime.mmg_version()
    with pytest.raises(mmg.VersionMismatchError) as ei:
        mmg.check_version(number, expected)
    e = ei.value
    assert isinstance(e, ImportError) and isinstance(e, mmg.MmgError)
    assert e.code is None and e.function == "mmg_version"
    assert e.library_version == mmg.version_info and e.expected_version == expected
    assert "version mismatch" in str(e) and mmg.version() in str(e)


def test_check_version_accepts_older_minor_and_patch():
    assert mmg.check_version(100, (0, 0, 9)) == (0, 1, 0)
    assert mmg.check_version(105, (0, 1, 0)) == (0, 1, 5)
    assert mmg.check_version(10203, (1, 2, 7)) == (1, 2, 3)


@pytest.mark.parametrize("expect", ["1.0.0", "0.2.0", "10000"])
def test_import_fails_on_version_mismatch(expect):
    code = ("import sys\ntry:\n    import mmg\nexcept ImportError as e:\n"
            "    print(type(e).__name__, e.code, e.library_version, e.expected_version)\n"
            "    print(e)\n    sys.exit(3)\n")
    p = run_child(code, MMG_EXPECT_VERSION=expect)
    out = p.stdout.decode()
    assert p.returncode == 3, out + p.stderr.decode()
    assert out.startswith("VersionMismatchError None (0, 1, 0)")
    assert "libmmg version mismatch: the loaded library is 0.1.0 but this binding expects" in out


def test_import_ok_with_compatible_expectation():
    p = run_child("import mmg; print(mmg.version())", MMG_EXPECT_VERSION="0.1.0")
    assert p.returncode == 0 and p.stdout.decode().strip() == mmg.version()


def test_missing_library_is_a_clear_import_error(tmp_path):
    missing = str(tmp_path / "libmmg.so.0")
    p = run_child("import mmg", MMG_LIBRARY=missing)
    err = p.stderr.decode()
    assert p.returncode != 0
    assert "LibraryNotFoundError" in err and missing in err and "MMG_LIBRARY" in err


def test_missing_cal_library_only_fails_on_use(tmp_path):
    missing = str(tmp_path / "libmmg-cal.so.0")
    code = ("import mmg\nwith mmg.Gyrocompass() as g: g.feed([0.0])\n"
            "import mmg.sim\ntry:\n    mmg.sim.Simulator()\n"
            "except mmg.LibraryNotFoundError as e:\n    print('ok', e)\n")
    p = run_child(code, MMG_CAL_LIBRARY=missing)
    assert p.returncode == 0, p.stderr.decode()
    assert p.stdout.decode().startswith("ok") and missing in p.stdout.decode()


def test_only_public_symbols_are_exported():
    lib = mmg._lib.runtime.lib
    assert lib.mmg_version is not None
    for internal in ("mmg__config_validate", "mmg_table_parse", "mmg__internal"):
        with pytest.raises(AttributeError):
            getattr(lib, internal)


def test_works_without_numpy():
    code = r'''
import sys
sys.modules["numpy"] = None          # make "import numpy" fail
import array, mmg, mmg.sim
assert mmg._buffers.numpy is None
with mmg.sim.Simulator(heading_rad=1.0, noise_sigma=0.002, seed=3) as s:
    x = s.generate(300000)
assert isinstance(x, array.array) and x.typecode == "f"
with mmg.Gyrocompass() as g:
    g.feed(x); a = g.azimuth()
with mmg.Gyrocompass() as g:
    g.feed(memoryview(x)); b = g.azimuth()
with mmg.Gyrocompass() as g:
    assert g.feed(list(x)) == len(x)
print(a.state.name, repr(a) == repr(b) and a.azimuth_rad == b.azimuth_rad)
'''
    p = run_child(code)
    assert p.returncode == 0, p.stderr.decode()
    assert p.stdout.decode().split()[1] == "True"


def _loaded_build_dir():
    from pathlib import Path
    lib = Path(mmg._lib.runtime.lib._name).resolve()
    if lib.parent.name != "lib" or not (lib.parent / "cal").is_dir():
        pytest.skip("the loaded libmmg is not in a meson build tree")
    return lib.parent.parent


def test_lookup_falls_back_to_the_build_tree():
    build = _loaded_build_dir()
    code = ("import mmg, mmg.sim\nmmg.sim.Simulator().close()\n"
            "print(mmg._lib.runtime.lib._name)\nprint(mmg._lib.cal_library().lib._name)\n")
    env = child_env(MMG_BUILD_DIR=str(build))
    env.pop("MMG_LIBRARY", None)
    env.pop("MMG_CAL_LIBRARY", None)
    p = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, env=env, timeout=120)
    assert p.returncode == 0, p.stderr.decode()
    rt, cal = p.stdout.decode().split()
    assert rt == str(build / "lib" / "libmmg.so.0")
    assert cal == str(build / "lib" / "cal" / "libmmg-cal.so.0")


def test_lookup_falls_back_to_the_system_loader(tmp_path):
    build = _loaded_build_dir()
    env = child_env(MMG_BUILD_DIR=str(tmp_path / "nothing-here"),
                    LD_LIBRARY_PATH="%s:%s" % (build / "lib", build / "lib" / "cal"))
    env.pop("MMG_LIBRARY", None)
    env.pop("MMG_CAL_LIBRARY", None)
    code = "import mmg, mmg.cal\nprint(mmg.version(), mmg.cal.steady().stable)\n"
    p = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, env=env, timeout=120)
    assert p.returncode == 0, p.stderr.decode()
    assert p.stdout.decode().split() == [mmg.version(), "True"]
