"""Drift guard: the ctypes mirrors and the constants of the binding against
sizeof/offsetof/values printed by a C program compiled from the headers."""
from __future__ import annotations

import ctypes
import subprocess
from typing import Dict, Tuple

import pytest

import bindlib
import mmg
import mmg.sim
from mmg import _lib, errors


@pytest.fixture(scope="module")
def layout(layout_exe) -> Tuple[Dict[str, Tuple[int, int]], Dict[str, Tuple[int, int]], Dict[str, int]]:
    out = subprocess.run([layout_exe], check=True, stdout=subprocess.PIPE,
                         env=bindlib.native_env()).stdout.decode()
    structs, fields_, consts = {}, {}, {}
    for line in out.splitlines():
        kind, name, *vals = line.split()
        if kind == "struct":
            structs[name] = (int(vals[0]), int(vals[1]))
        elif kind == "field":
            fields_[name] = (int(vals[0]), int(vals[1]))
        elif kind == "const":
            consts[name] = int(vals[0])
    return structs, fields_, consts


def test_every_struct_matches_the_header(layout):
    structs, fields_, _ = layout
    assert set(structs) == set(_lib.STRUCTS), "structs differ between header and binding"
    for name, cls in _lib.STRUCTS.items():
        size, align = structs[name]
        assert ctypes.sizeof(cls) == size, name
        assert ctypes.alignment(cls) == align, name
        c_fields = {k.split(".", 1)[1]: v for k, v in fields_.items() if k.startswith(name + ".")}
        py_fields = [f[0] for f in cls._fields_]
        assert py_fields == sorted(c_fields, key=lambda k: c_fields[k][0]), name
        for fname in py_fields:
            desc = getattr(cls, fname)
            assert (desc.offset, desc.size) == c_fields[fname], "%s.%s" % (name, fname)


def test_constants_match_the_header(layout):
    consts = layout[2]
    v = (consts["MMG_VERSION_MAJOR"], consts["MMG_VERSION_MINOR"], consts["MMG_VERSION_PATCH"])
    assert v == mmg.EXPECTED_VERSION
    assert consts["MMG_VERSION_NUMBER"] == v[0] * 10000 + v[1] * 100 + v[2]
    header_errors = {val: name for name, val in consts.items()
                     if name == "MMG_OK" or name.startswith("MMG_E_")}
    assert header_errors == errors.ERROR_NAMES
    for code, name in errors.ERROR_NAMES.items():
        if code:
            cls = errors.error_class(code)
            assert cls is not errors.MmgError, name
            assert mmg.strerror(code) != "unknown error", name
    assert mmg.strerror(-999) == "unknown error"
    assert consts["MMG_ALIGNMENT"] == mmg.ALIGNMENT
    assert consts["MMG_MAX_POSITIONS"] == mmg.MAX_POSITIONS
    for m in mmg.Method:
        assert consts["MMG_METHOD_" + m.name] == m.value
    for s in mmg.State:
        assert consts["MMG_STATE_" + s.name] == s.value
    flags = {n[len("MMG_FLAG_"):]: val for n, val in consts.items() if n.startswith("MMG_FLAG_")}
    assert flags == {f.name: f.value for f in mmg.Flag if f.value}
    plants = {n[len("MMG_SIM_PLANT_"):]: val for n, val in consts.items()
              if n.startswith("MMG_SIM_PLANT_")}
    assert plants == {p.name: p.value for p in mmg.sim.Plant}


def test_dataclasses_cover_every_field():
    import dataclasses
    import mmg.cal
    skip = {"struct_size"}
    pairs = [(mmg.Config, _lib.mmg_config), (mmg.Azimuth, _lib.mmg_azimuth),
             (mmg.sim.SimParams, _lib.mmg_sim_params), (mmg.sim.Truth, _lib.mmg_sim_truth),
             (mmg.cal.Response, _lib.mmg_cal_response), (mmg.cal.TablePoint, _lib.mmg_cal_point),
             (mmg.cal.TableInfo, _lib.mmg_cal_table_info)]
    for dc, st in pairs:
        assert [f.name for f in dataclasses.fields(dc)] == \
            [f[0] for f in st._fields_ if f[0] not in skip], dc.__name__
    assert list(mmg.Output._fields) == [f[0] for f in _lib.mmg_output._fields_]
    model = [f.name for f in dataclasses.fields(mmg.cal.Model)]
    assert model == [f[0] for f in _lib.mmg_cal_model._fields_ if f[0] not in skip | {"npoints"}]
