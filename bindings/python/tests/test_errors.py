"""Every error path of the binding: bad configuration, NaN input, corrupt
calibration blobs, use after close (the wrong-version path is in
test_load.py). None may crash; every error is an MmgError subclass with
the C code and message."""
from __future__ import annotations

import math
import pickle

import pytest

import mmg
import mmg.cal
import mmg.sim

NAN = float("nan")


def assert_error(e: mmg.MmgError, cls, code: int, function: str) -> None:
    assert type(e) is cls and isinstance(e, mmg.MmgError)
    assert e.code == code and e.function == function
    assert e.message == mmg.strerror(code) and e.message in str(e)
    assert e.name in str(e)


# -- bad configuration -----------------------------------------------------------------------

@pytest.mark.parametrize("field,value,cls,code,words", [
    ("sample_rate_hz", NAN, mmg.ConfigError, -4, "sample_rate_hz = nan"),
    ("sample_rate_hz", 1000.0, mmg.ConfigError, -4, "sample_rate_hz"),
    ("sense_q", 0.5, mmg.ConfigError, -4, "sense_q"),
    ("latitude_rad", 2.0, mmg.ConfigError, -4, "latitude_rad"),
    ("method", 7, mmg.ConfigError, -4, "method"),
    ("pump_depth", 0.01, mmg.ThresholdError, -5, "parametric threshold"),
    ("filter_order", 3, mmg.ConfigError, -4, "filter_order"),
])
def test_bad_config_raises_with_reason(field, value, cls, code, words):
    with pytest.raises(cls) as ei:
        mmg.Gyrocompass(**{field: value})
    e = ei.value
    assert_error(e, cls, code, "mmg_create")
    assert words in e.detail and e.detail in str(e)
    assert isinstance(e, mmg.ConfigError) and isinstance(e, ValueError)
    with pytest.raises(cls):
        mmg.check_config(**{field: value})
    assert words in mmg.config_reason(**{field: value})


def test_unknown_override_and_bad_method_name():
    with pytest.raises(TypeError, match="unknown configuration field.*latitude"):
        mmg.Gyrocompass(latitude=0.9)
    with pytest.raises(ValueError, match="method must be"):
        mmg.Gyrocompass(method="kalman")
    with pytest.raises(TypeError):
        mmg.Gyrocompass(config=42)
    with pytest.raises(TypeError, match="unknown simulation field"):
        mmg.sim.Simulator(headng_rad=1.0)


def test_config_failure_leaves_no_object_behind():
    import gc
    for _ in range(100):
        with pytest.raises(mmg.ConfigError):
            mmg.Gyrocompass(sense_freq_hz=-1.0)
    gc.collect()


# -- NaN and out-of-range input ---------------------------------------------------------------

@pytest.mark.parametrize("kind", ["f", "d"])
@pytest.mark.parametrize("n", [7, 50, 1000])
def test_nan_runs_are_all_counted(kind, n):
    import array
    with mmg.Gyrocompass() as g:            # float32 -> mmg_feed_samples, double -> _f64
        g.feed(array.array(kind, [0.0] * 13))
        g.feed(array.array(kind, [NAN] * n))
        az = g.azimuth()
    assert (az.samples, az.rejected) == (13 + n, n)
    assert mmg.Flag.REJECTED in az.flags


def test_nan_samples_are_rejected_not_fatal():
    with mmg.Gyrocompass() as g:
        assert g.feed([NAN, math.inf, -math.inf, 1e31, 0.0]) == 5
        try:
            import numpy as np
            g.feed(np.full(1000, np.nan, dtype=np.float32))
            extra = 1000
        except ImportError:
            extra = 0
        az = g.azimuth()
    assert az.rejected == 4 + extra and az.samples == 5 + extra
    assert mmg.Flag.REJECTED in az.flags


@pytest.mark.parametrize("call,args", [
    ("set_position", (NAN,)), ("set_position", (math.inf,)), ("set_position", (1e4,)),
    ("set_attitude", (NAN, 0.0)), ("set_attitude", (0.0, NAN)), ("set_attitude", (1.6, 0.0)),
])
def test_nan_arguments_raise_range_error(call, args):
    with mmg.Gyrocompass() as g:
        with pytest.raises(mmg.RangeError) as ei:
            getattr(g, call)(*args)
        assert_error(ei.value, mmg.RangeError, -3, "mmg_" + call)
        g.feed([0.0] * 10)                      # the handle is unchanged and usable
        assert g.azimuth().samples == 10


def test_nan_temperature():
    blob = mmg.cal.build_table()
    with mmg.Gyrocompass() as g:
        with pytest.raises(mmg.MmgError) as ei:
            g.set_temperature(20.0)
        assert_error(ei.value, mmg.NoCalibrationError, -26, "mmg_set_temperature")
        g.load_calibration(blob)
        with pytest.raises(mmg.RangeError):
            g.set_temperature(NAN)
        with pytest.raises(mmg.TemperatureError) as ei:
            g.set_temperature(200.0)
        assert_error(ei.value, mmg.TemperatureError, -27, "mmg_set_temperature")
        g.set_temperature(30.0)


def test_too_many_positions():
    with mmg.Gyrocompass() as g:
        for k in range(mmg.MAX_POSITIONS):
            g.set_position(0.1 * k)
            g.feed([0.0] * 200_000)
        with pytest.raises(mmg.PositionsError) as ei:
            g.set_position(5.0)
        assert_error(ei.value, mmg.PositionsError, -9, "mmg_set_position")


def test_non_numeric_arguments():
    with mmg.Gyrocompass() as g:
        with pytest.raises(TypeError):
            g.set_position("north")
        with pytest.raises(TypeError):
            g.set_attitude(0.0, None)
        with pytest.raises(TypeError):
            g.set_temperature(1j)
        g.set_position(1)                        # ints and numpy scalars are fine


# -- corrupt calibration blobs ----------------------------------------------------------------

@pytest.fixture(scope="module")
def blob() -> bytes:
    return mmg.cal.build_table()


def corrupt(blob: bytes, kind: str) -> bytes:
    b = bytearray(blob)
    if kind == "crc":
        b[len(b) // 2] ^= 0x40
    elif kind == "magic":
        b[0] ^= 0xFF
    elif kind == "truncated":
        return bytes(b[:len(b) - 9])
    elif kind == "empty":
        return b""
    elif kind == "garbage":
        return bytes(range(256)) * 3
    return bytes(b)


@pytest.mark.parametrize("kind,cls", [
    ("crc", mmg.CalCrcError), ("magic", mmg.CalMagicError), ("truncated", mmg.CalTruncatedError),
    ("empty", mmg.CalibrationError), ("garbage", mmg.CalibrationError),
])
def test_corrupt_blob(blob, kind, cls):
    bad = corrupt(blob, kind)
    with mmg.Gyrocompass() as g:
        g.load_calibration(blob)
        with pytest.raises(cls) as ei:
            g.load_calibration(bad)
        e = ei.value
        assert isinstance(e, mmg.CalibrationError) and isinstance(e, ValueError)
        assert e.function == "mmg_load_calibration" and -25 <= e.code <= -20
        assert e.message == mmg.strerror(e.code)
        assert g.calibration == blob               # the good table is still referenced
        g.set_temperature(10.0)
        assert mmg.Flag.CALIBRATED in g.azimuth().flags
    with pytest.raises(cls):
        mmg.cal.check_table(bad)
    with pytest.raises(cls):
        mmg.cal.table_point(bad, 0)


def test_blob_for_another_configuration(blob):
    with mmg.Gyrocompass(sample_rate_hz=80_000.0) as g:
        with pytest.raises(mmg.CalMismatchError) as ei:
            g.load_calibration(blob)
        assert_error(ei.value, mmg.CalMismatchError, -25, "mmg_load_calibration")
        assert g.calibration is None


def test_load_calibration_keeps_its_own_copy(blob, stream):
    import gc
    ref = None
    with mmg.Gyrocompass() as g:
        g.load_calibration(blob)
        g.feed(stream)
        ref = g.azimuth()
    with mmg.Gyrocompass() as g:
        scratch = bytearray(blob)
        g.load_calibration(scratch)
        for i in range(len(scratch)):          # scribble over the caller's buffer
            scratch[i] = 0xA5
        del scratch
        gc.collect()
        g.feed(stream)
        az = g.azimuth()
    assert az.azimuth_rad.hex() == ref.azimuth_rad.hex()
    assert az.sigma_rad.hex() == ref.sigma_rad.hex()


def test_cal_function_errors(blob):
    with pytest.raises(mmg.RangeError):
        mmg.cal.table_size(1)
    with pytest.raises(mmg.RangeError):
        mmg.cal.table_point(blob, 2)
    with pytest.raises(mmg.RangeError):
        mmg.cal.table_point(blob, -1)
    with pytest.raises(mmg.ConfigError) as ei:
        mmg.cal.steady(sense_q=NAN)
    assert "sense_q" in ei.value.detail
    unstable = mmg.cal.steady(pump_depth=0.01)
    assert not unstable.stable and math.isnan(unstable.dc_r.real)
    with pytest.raises(mmg.ThresholdError) as ei:
        mmg.cal.steady(pump_depth=0.01, raise_unstable=True)
    assert ei.value.response.floquet_max > 1
    model = mmg.cal.model_init()
    with pytest.raises(mmg.ConfigError):
        mmg.cal.build_table(model=model.replace(t_min=90.0))
    with pytest.raises(ValueError):
        mmg.cal.build_table(model=model.replace(t_pts=[0.0, 10.0], f0_pts=[2000.0]))
    with pytest.raises(mmg.ConfigError):
        mmg.cal.build_table(model=model.replace(
            t_pts=[10.0, 0.0], f0_pts=[2000.0] * 2, q_pts=[1000.0] * 2, m_pts=[0.001] * 2,
            phase_pts=[0.0] * 2, scale_pts=[100.0] * 2))


def test_sim_errors():
    with pytest.raises(mmg.RangeError) as ei:
        mmg.sim.Simulator(noise_sigma=-1.0)
    assert_error(ei.value, mmg.RangeError, -3, "mmg_sim_create")
    with pytest.raises(mmg.ThresholdError) as ei:
        mmg.sim.Simulator(pump_depth=0.01)
    assert "threshold" in ei.value.detail
    with mmg.sim.Simulator() as s:
        with pytest.raises(mmg.RangeError):
            s.set_orientation(NAN)
        with pytest.raises(mmg.RangeError):
            s.update(sample_rate_hz=50_000.0)
        assert s.params.device.sample_rate_hz == 100_000.0   # unchanged
        with pytest.raises(ValueError):
            s.generate(-1)
        with pytest.raises(TypeError):
            s.generate_into(bytearray(16))


# -- use after close --------------------------------------------------------------------------

GYRO_CALLS = [("feed", ([0.0],)), ("set_position", (0.0,)), ("set_attitude", (0.0, 0.0)),
              ("load_calibration", (b"x",)), ("set_temperature", (20.0,)), ("reset", ()),
              ("azimuth", ()), ("read_output", ()), ("__enter__", ())]


@pytest.mark.parametrize("name,args", GYRO_CALLS)
def test_gyrocompass_use_after_close(name, args):
    with mmg.Gyrocompass() as g:
        pass
    assert g.closed
    with pytest.raises(mmg.ClosedError) as ei:
        getattr(g, name)(*args)
    e = ei.value
    assert e.code == -1 and isinstance(e, ValueError) and "closed" in str(e)
    g.close()                                   # idempotent


def test_gyrocompass_closed_properties():
    g = mmg.Gyrocompass()
    g.close()
    with pytest.raises(mmg.ClosedError):
        g.output_dropped
    assert g.calibration is None


@pytest.mark.parametrize("name,args", [("generate", (10,)), ("set_orientation", (0.0,)),
                                       ("update", ()), ("truth", ()), ("__enter__", ())])
def test_simulator_use_after_close(name, args):
    s = mmg.sim.Simulator()
    s.close()
    with pytest.raises(mmg.ClosedError):
        getattr(s, name)(*args)
    s.close()


def test_errors_pickle_and_hierarchy():
    e = mmg.CalCrcError(-23, mmg.strerror(-23), "mmg_load_calibration", "x")
    e2 = pickle.loads(pickle.dumps(e))
    assert type(e2) is mmg.CalCrcError and (e2.code, e2.function, e2.detail) == (-23, e.function, "x")
    v = mmg.VersionMismatchError(None, "m", "mmg_version", library_version=(0, 1, 0),
                                 expected_version=(1, 0, 0))
    v2 = pickle.loads(pickle.dumps(v))
    assert v2.expected_version == (1, 0, 0) and isinstance(v2, ImportError)
    assert issubclass(mmg.ThresholdError, mmg.ConfigError)
    assert issubclass(mmg.NoMemoryError, MemoryError)
    assert mmg.errors.error_class(-12345) is mmg.MmgError
