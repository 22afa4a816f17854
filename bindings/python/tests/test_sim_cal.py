"""mmg.sim and mmg.cal."""
from __future__ import annotations

import array
import math

import pytest

import mmg
import mmg.cal
import mmg.sim


def test_sim_defaults_and_repeatability():
    p = mmg.sim.SimParams()
    assert p.plant is mmg.sim.Plant.EQ7 and p.start_at_rest is True and p.seed == 1
    assert p.device == mmg.Config()
    with mmg.sim.Simulator(seed=42, noise_sigma=0.01) as a, \
            mmg.sim.Simulator(seed=42, noise_sigma=0.01) as b:
        x, y = a.generate(10_000), b.generate(10_000)
    assert bytes(memoryview(x).cast("B")) == bytes(memoryview(y).cast("B"))


def test_sim_f32_is_the_f64_stream_rounded():
    np = pytest.importorskip("numpy")
    with mmg.sim.Simulator(seed=3, noise_sigma=0.01) as a, mmg.sim.Simulator(seed=3, noise_sigma=0.01) as b:
        x32, x64 = a.generate(50_000, "float32"), b.generate(50_000, "float64")
    assert x32.dtype == np.float32 and x64.dtype == np.float64
    assert np.array_equal(x32, x64.astype(np.float32))


def test_sim_generate_into_truth_update():
    with mmg.sim.Simulator(heading_rad=1.0) as s:
        buf = array.array("d", bytes(8 * 1000))
        assert s.generate_into(buf) is buf and any(v != 0.0 for v in buf)
        t = s.truth()
        assert t.samples == 1000 and t.t_s == pytest.approx(0.01) and t.heading_rad == 1.0
        assert len(t.body_rate) == 3
        s.set_orientation(2.0, beta_rad=0.5)
        assert s.params.heading_rad == 2.0 and s.truth().beta_rad == 0.5
        s.update(noise_sigma=0.01, sense_q=900.0)
        assert s.params.noise_sigma == 0.01 and s.params.device.sense_q == 900.0
        s.generate(10)
        assert s.truth().samples == 1010
        assert "EQ7" in repr(s)


def test_sim_builds_from_params_and_mapping():
    p = mmg.sim.SimParams.build(heading_rad=0.2, latitude_rad=0.3)
    assert p.device.latitude_rad == 0.3
    with mmg.sim.Simulator(p, seed=5) as s:
        assert s.params.heading_rad == 0.2 and s.params.seed == 5
    with mmg.sim.Simulator({"plant": 1, "drive_q": 500.0}) as s:
        assert s.params.plant is mmg.sim.Plant.EQ4


def test_steady_default():
    r = mmg.cal.steady()
    assert r.stable and r.floquet_max < 1 and r.harmonics > 0
    assert r.m_th == pytest.approx(mmg.threshold())
    assert isinstance(r.dc_r, complex) and len(r.multipliers) == 2
    assert r.forcing_per_rate > 0


def test_tables_polynomial_and_tabulated():
    cfg = mmg.Config()
    model = mmg.cal.model_init(cfg)
    assert model.t_ref == 25.0 and model.grid == 2 and model.f0_hz[0] == cfg.sense_freq_hz
    drift = model.replace(f0_hz=(2000.0, 0.01, 0.0, 0.0), grid=11)
    blob = mmg.cal.build_table(cfg, drift)
    assert len(blob) == mmg.cal.table_size(11)
    info = mmg.cal.check_table(blob)
    assert (info.points, info.t_min, info.t_max, info.sample_rate_hz) == (11, -40.0, 85.0, 1e5)
    pts = mmg.cal.table_points(blob)
    assert [p.t_celsius for p in pts] == pytest.approx([-40.0 + 12.5 * i for i in range(11)])
    assert pts[-1].f0_hz == pytest.approx(2000.0 + 0.01 * 60)
    tab = model.replace(t_pts=[0.0, 20.0, 40.0], f0_pts=[1999.9, 2000.0, 2000.1],
                        q_pts=[1000.0] * 3, m_pts=[0.001] * 3, phase_pts=[0.0] * 3,
                        scale_pts=[100.0] * 3)
    blob2 = mmg.cal.build_table(cfg, tab)
    assert mmg.cal.check_table(blob2).points == 3
    assert mmg.cal.table_point(blob2, 2).f0_hz == 2000.1
    with mmg.Gyrocompass(cfg) as g:
        g.load_calibration(blob2)
        g.set_temperature(35.0)
        g.feed([0.0] * 1000)
        assert mmg.Flag.CALIBRATED in g.azimuth().flags
        assert "calibrated" in repr(g)


def test_calibrated_estimate_matches_truth():
    heading = 0.8
    cfg = mmg.Config()
    blob = mmg.cal.build_table(cfg)
    with mmg.sim.Simulator(heading_rad=heading, noise_sigma=0.003, seed=21) as s, \
            mmg.Gyrocompass(cfg) as g:
        g.load_calibration(blob)
        g.feed(s.generate(1_500_000))
        az = g.azimuth()
    assert abs(az.azimuth_rad - heading) < 5 * az.sigma_rad and not math.isnan(az.sigma_rad)
