"""The Gyrocompass API: estimates, feeding every kind of input, positions,
the output ring, reset and the readable result types."""
from __future__ import annotations

import array
import dataclasses
import math

import pytest

import mmg
import mmg.sim

DEG = math.pi / 180


def estimate(samples, **cfg) -> mmg.Azimuth:
    with mmg.Gyrocompass(**cfg) as g:
        g.feed(samples)
        return g.azimuth()


def test_default_estimate_is_close_to_truth(stream):
    az = estimate(stream)
    assert az.state in (mmg.State.ESTIMATING, mmg.State.CONVERGED)
    assert isinstance(az.state, mmg.State) and isinstance(az.flags, mmg.Flag)
    assert mmg.Flag.AMBIGUOUS in az.flags and az.ambiguous
    assert abs(az.azimuth_rad - 0.5236) < 5 * az.sigma_rad
    assert az.samples == len(stream) and az.rejected == 0 and az.positions == 1
    assert az.elapsed_s == pytest.approx(20.0)
    assert az.azimuth_deg == pytest.approx(az.azimuth_rad / DEG)
    assert az.sigma_deg == pytest.approx(az.sigma_rad / DEG)


def test_repr_is_readable(stream):
    az = estimate(stream)
    r = repr(az)
    assert r.startswith("Azimuth(%s, " % az.state.name)
    assert "%.3f°" % az.azimuth_deg in r and "± %.3f°" % az.sigma_deg in r
    assert "flags=AMBIGUOUS" in r and "samples=2000000" in r
    with mmg.Gyrocompass() as g:
        g.feed([0.0] * 10)
        r = repr(g.azimuth())
        assert r.startswith("Azimuth(SETTLING, settling ")
        assert "mmg.Gyrocompass f_s=100000 Hz" in repr(g)
    assert repr(g) == "<mmg.Gyrocompass closed>"
    assert dataclasses.asdict(az)["samples"] == 2000000


def test_chunking_does_not_change_a_bit(stream):
    whole = estimate(stream)
    with mmg.Gyrocompass() as g:
        for i in range(0, len(stream), 77_777):
            g.feed(stream[i:i + 77_777])
        chunked = g.azimuth()
    assert chunked == whole or repr(chunked) == repr(whole)
    assert chunked.azimuth_rad.hex() == whole.azimuth_rad.hex()
    assert chunked.sigma_rad.hex() == whole.sigma_rad.hex()


def test_every_input_kind_gives_the_same_result():
    np = pytest.importorskip("numpy")
    with mmg.sim.Simulator(heading_rad=2.0, noise_sigma=0.003, seed=11) as sim:
        x32 = sim.generate(400_000, "float32")
    x64 = x32.astype(np.float64)
    ref32 = estimate(x32)
    ref64 = estimate(x64)
    same32 = [x32.copy(), array.array("f", x32.tobytes()), memoryview(x32.copy()),
              np.frombuffer(x32.tobytes(), dtype=np.float32),          # read-only
              np.repeat(x32, 2)[::2],                                 # non-contiguous
              x32.astype(">f4"),                                      # byte-swapped
              np.frombuffer(b"\0" + x32.tobytes(), dtype=np.float32, offset=1),  # misaligned
              memoryview(bytearray(b"\0" + x32.tobytes()))[1:].cast("f"),       # misaligned
              x32.reshape(400, 1000)]                                 # 2-D, C order
    same64 = [x64, list(x64), tuple(x64.tolist()), array.array("d", x64.tobytes()),
              (float(v) for v in x32), memoryview(x64.copy())]
    for s in same32:
        assert estimate(s).azimuth_rad.hex() == ref32.azimuth_rad.hex(), type(s)
    for s in same64:
        assert estimate(s).azimuth_rad.hex() == ref64.azimuth_rad.hex(), type(s)


def test_numpy_contiguous_arrays_are_zero_copy():
    np = pytest.importorskip("numpy")
    from mmg._buffers import as_samples
    for dt, kind in ((np.float32, "f"), (np.float64, "d")):
        a = np.arange(1000, dtype=dt)
        s = as_samples(a)
        assert (s.kind, s.address, s.count, s.copied) == (kind, a.ctypes.data, 1000, False)
        ro = np.frombuffer(a.tobytes(), dtype=dt)
        assert not ro.flags.writeable and as_samples(ro).address == ro.ctypes.data
        assert as_samples(a[::2]).copied
        odd = np.frombuffer(b"\0" + a.tobytes(), dtype=dt, offset=1)
        assert not odd.flags.aligned
        c = as_samples(odd)
        assert c.copied and c.address % np.dtype(dt).itemsize == 0
    ints = as_samples(np.arange(5, dtype=np.int16))
    assert ints.kind == "d" and ints.copied
    buf = array.array("f", [1.0, 2.0])
    s = as_samples(buf)
    assert (s.kind, s.address, s.copied) == ("f", buf.buffer_info()[0], False)


def test_bad_sample_types_raise_type_error():
    with mmg.Gyrocompass() as g:
        for bad in (b"\x00\x00\x80\x3f", bytearray(8), "1.0", 1.0, None, [1.0, "x"], [1j]):
            with pytest.raises(TypeError):
                g.feed(bad)
        np = pytest.importorskip("numpy")
        with pytest.raises(TypeError):
            g.feed(np.zeros(4, dtype=np.complex64))
        with pytest.raises(TypeError):
            g.feed(np.array(["a"]))
        assert g.azimuth().samples == 0


def test_multi_position_removes_ambiguity():
    heading = 137 * DEG
    with mmg.sim.Simulator(heading_rad=heading, noise_sigma=0.003, seed=5) as sim, \
            mmg.Gyrocompass() as g:
        for beta in (0.0, math.pi / 2, math.pi, 3 * math.pi / 2):
            sim.set_orientation(heading, beta)
            g.set_position(beta)
            g.feed(sim.generate(600_000))
        az = g.azimuth()
    assert az.positions == 4
    assert not az.ambiguous and mmg.Flag.BIAS_ESTIMATED in az.flags
    assert abs(az.azimuth_rad - heading) < 5 * az.sigma_rad + 1e-3


def test_attitude_sets_tilt_flag():
    with mmg.sim.Simulator(heading_rad=0.3, roll_rad=0.02, pitch_rad=-0.01, noise_sigma=0.003,
                           seed=9) as sim, mmg.Gyrocompass() as g:
        g.set_attitude(0.02, -0.01)
        g.feed(sim.generate(800_000))
        az = g.azimuth()
    assert mmg.Flag.TILT in az.flags


def test_output_ring():
    with mmg.Gyrocompass(output_ring=64) as g:
        g.feed([0.0] * 100_000)       # 1 s: ~2000 decimated outputs, ring keeps 64
        assert g.output_dropped > 0
        outs = g.read_output(max_items=10)
        assert len(outs) == 10 and isinstance(outs[0], mmg.Output)
        assert outs[1].t_s > outs[0].t_s and isinstance(outs[0].z, complex)
        rest = g.read_output()
        assert len(rest) == 54 and g.read_output() == []
        g.feed([0.0] * 1000)
        if mmg._buffers.numpy is None:
            return
        arr = g.read_output(as_array=True)
        assert arr.dtype.names == ("t_s", "z_re", "z_im", "beta_rad") and len(arr) > 0


def test_reset_behaves_like_fresh(stream):
    with mmg.Gyrocompass() as g:
        g.feed(stream[:500_000])
        g.set_position(1.0)
        g.reset()
        g.feed(stream)
        after = g.azimuth()
    assert after.azimuth_rad.hex() == estimate(stream).azimuth_rad.hex()


def test_config_object_mapping_and_overrides():
    c = mmg.Config(latitude_rad=0.5)
    assert mmg.Config().sample_rate_hz == 100000.0 and c.latitude_rad == 0.5
    assert c.method is mmg.Method.MODEL
    with mmg.Gyrocompass(c, method="center", target_sigma_rad=0.01) as g:
        assert g.config.method is mmg.Method.CENTER and g.config.latitude_rad == 0.5
    with mmg.Gyrocompass({"latitude_rad": 0.4}) as g:
        assert g.config.latitude_rad == 0.4
    assert c.latitude_rad == 0.5                       # not modified
    assert c.threshold() == pytest.approx(0.0020615528128089134)
    assert 1000 < c.footprint() < 1 << 20
    assert c.reason() == "" and c.check() is None
    back = mmg.Config.from_c(c.to_c())
    assert back == c


def test_gyrocompass_is_thread_safe_per_object(stream):
    import threading
    ref = estimate(stream).azimuth_rad.hex()
    res = []
    with mmg.Gyrocompass() as g:
        def work(part):
            g.feed(part)
        # feeding from threads in a fixed order through one object (the lock serialises)
        for i in range(0, len(stream), 500_000):
            t = threading.Thread(target=work, args=(stream[i:i + 500_000],))
            t.start()
            t.join()
        res.append(g.azimuth().azimuth_rad.hex())
    assert res == [ref]
