#!/usr/bin/python3
"""`mmg-cal fit` end to end (meson suite 'tools'), TAP output:

    calfit_test.py --tools DIR [--seconds S]

A device off nominal (f0 +0.2 Hz, Q -1 %, m +3 %, phi_p +0.02 rad, scale
+0.5 %; quadrature 10 omega_E, feedthrough, sigma 0.01) is recorded by
mmg-sim on a simulated rate table (the recommended procedure of
docs/calibration.md: pump on at -R, 0, +R and off at -R, +R, R = 100
omega_E). `mmg-cal fit` with the datasheet values as the nominal config must
recover every parameter within 3 reported sigma; the table it writes must
pass `mmg-cal check`, equal the one `mmg-cal build` makes from its
--model-out, and fix the heading of a single-position run that the nominal
model reads tens of degrees off (or not at all). Then bad plans and bad
recordings: each exits non-zero with one line and writes no table.

The truth comes from the simulator's sidecars (config = the true device,
positions[].truth_rate_rad_s = the sense-axis rate); the fit itself sees only
the samples, the rates a rate table would give and the datasheet config.
Standard library only; the tools run under valgrind like tools_test.py's.
"""
import json
import math
import os
import sys
import tempfile

import tools_test as tt

DEG = math.pi / 180
R_DEG_S = 100 * tt.WE / DEG  # rate-table rate, deg/s (mmg-sim --base-rate)
DEVICE = ["--sense-freq", "2000.2", "--sense-q", "990", "--pump-depth", "0.00103",
          "--pump-phase", "%.17g" % (0.02 / DEG), "--scale-factor", "100.5",
          "--quadrature", "10", "--noise", "0.01", "--feedthrough", "0.02,0.01"]
NOMINAL = {"sense_freq_hz": 2000, "sense_q": 1000, "pump_depth": 0.001, "pump_phase_rad": 0,
           "scale_factor": 100}
NOMINAL_FLAGS = ["--sense-freq", "2000", "--sense-q", "1000", "--pump-depth", "0.001", "--pump-phase", "0",
                 "--scale-factor", "100"]
TRUTH_KEYS = {"f0_hz": "sense_freq_hz", "q": "sense_q", "pump_depth": "pump_depth",
              "pump_phase_rad": "pump_phase_rad", "scale": "scale_factor"}


def simulate(d, name, seconds, rate_deg_s, pump_on, seed, extra=()):
    base = os.path.join(d, name)
    args = DEVICE + ["--heading", "5", "--duration", seconds, "--base-rate", "0,%.17g,0" % rate_deg_s,
                     "--seed", seed, "--quiet", "-o", base] + list(extra)
    if not pump_on:
        args += ["--pump-depth", "0", "--method", "center"]
    tt.ok_run("mmg-sim", *args)
    with open(base + ".json") as f:
        sc = json.load(f)
    return name + ".json", sc


def write_plan(path, runs, config=NOMINAL, **top):
    plan = {"format": "mmg-cal-fit", "version": 1, "config": config,
            "points": [{"t": 25, "runs": runs}]}
    plan.update(top)
    with open(path, "w") as f:
        json.dump(plan, f, indent=1)
    return path


def main():
    args = sys.argv[1:]
    if len(args) < 2 or args[0] != "--tools":
        sys.exit(__doc__)
    tt.TOOLS = args[1]
    seconds = args[args.index("--seconds") + 1] if "--seconds" in args else "20"
    tap = tt.Tap()
    with tempfile.TemporaryDirectory(prefix="mmg-fit-") as d:
        runs, truth = [], None
        for k, (r, on) in enumerate([(-1, True), (0, True), (1, True), (-1, False), (1, False)]):
            name, sc = simulate(d, "run%d" % k, seconds, r * R_DEG_S, on, 31 + k)
            runs.append({"recording": name, "rate_rad_s": sc["positions"][0]["truth_rate_rad_s"]})
            if on and truth is None:
                truth = sc
        plan = write_plan(os.path.join(d, "plan.json"), runs)
        table, model = os.path.join(d, "fit.tab"), os.path.join(d, "fit-model.json")
        rc, out, err = tt.run("mmg-cal", "fit", plan, "-o", table, "--model-out", model, "--json", "--quiet")
        why = tt.crash_reason(rc, err)
        try:
            fit = json.loads(out)["points"][0]
        except (ValueError, KeyError, IndexError):
            fit = None
        tap.case("fit the recommended procedure: exit 0, JSON report", not why and rc == 0 and fit, why or err)
        if fit:
            dev = truth["config"]
            for key, ck in TRUTH_KEYS.items():
                e, s = fit[key] - dev[ck], fit["sigma"][key]
                tap.case("%s: error %+.3g, sigma %.3g (%.2f sigma) <= 3 sigma" % (key, e, s, abs(e) / s),
                         s > 0 and abs(e) <= 3 * s)
            t = truth["truth"]
            for key, want, s in [("quadrature_rad_s", t["quadrature_rad_s"], fit["nuisance_sigma"][0]),
                                 ("bias_rad_s", t["bias_rad_s"], fit["nuisance_sigma"][1]),
                                 ("feedthrough re", t["feedthrough_re"], fit["nuisance_sigma"][2]),
                                 ("feedthrough im", t["feedthrough_im"], fit["nuisance_sigma"][3])]:
                got = fit["feedthrough"][0 if key.endswith("re") else 1] if key.startswith("feed") else fit[key]
                tap.case("%s: error %+.3g, sigma %.3g <= 3 sigma" % (key, got - want, s), abs(got - want) <= 3 * s)
            chi = fit["chi2"] / fit["dof"]
            tap.case("chi2/dof = %.2f within 0.1 ... 4 (%d dof)" % (chi, fit["dof"]), 0.1 <= chi <= 4)
        rc, out, err = tt.run("mmg-cal", "check", table)
        tap.case("mmg-cal check on the fitted table: exit 0", rc == 0, err)
        rebuilt = os.path.join(d, "rebuilt.tab")
        rc, out, err = tt.run("mmg-cal", "build", model, "-o", rebuilt, "--quiet")
        same = rc == 0 and open(rebuilt, "rb").read() == open(table, "rb").read()
        tap.case("mmg-cal build --model-out's model gives the same table, byte for byte", same, err)

        # what the table buys: one position at heading 5 deg, quadrature 10 omega_E
        use = os.path.join(d, "use")
        tt.ok_run("mmg-sim", *(DEVICE + ["--heading", "5", "--duration", "60", "--seed", "77", "--quiet",
                                         "-o", use]))
        rc, out, err = tt.run("mmg-azimuth", use + ".f32", "--json", "--quiet", *NOMINAL_FLAGS)
        try:
            r = json.loads(out)
            nominal_err = r["truth"]["error_deg"]
            ok = rc == 0 and (abs(nominal_err) > 10 or "OUT_OF_RANGE" in r["flags"])
        except (ValueError, KeyError):
            ok, nominal_err, r = False, float("nan"), {}
        tap.case("nominal model: heading error %+.2f deg (flags %s): > 10 deg or no solution"
                 % (nominal_err, r.get("flags")), ok, err)
        rc, out, err = tt.run("mmg-azimuth", use + ".f32", "--json", "--quiet", "--calibration", table,
                              "--check-truth", "3", *NOMINAL_FLAGS)
        try:
            r = json.loads(out)
            msg = "error %+.3f deg, sigma %.3f deg (%.2f sigma)" % (r["truth"]["error_deg"], r["sigma_deg"],
                                                                    r["truth"]["error_sigma"])
        except (ValueError, KeyError):
            msg = "no result"
        tap.case("fitted table: heading " + msg + " <= 3 sigma", rc == 0, err)

        two_points(tap, d, runs, seconds)
        bad_cases(tap, d, runs)
    return tap.finish()


def two_points(tap, d, runs25, seconds):
    """A second temperature (the device's f0 0.1 Hz lower, Q 2 % lower at
    35 deg C): one fit per point, a two-point table the runtime interpolates."""
    global DEVICE
    saved = DEVICE
    DEVICE = [v if v not in ("2000.2", "990") else {"2000.2": "2000.1", "990": "970"}[v] for v in saved]
    runs35 = []
    try:
        for k, (r, on) in enumerate([(-1, True), (0, True), (1, True), (-1, False), (1, False)]):
            name, sc = simulate(d, "hot%d" % k, seconds, r * R_DEG_S, on, 51 + k)
            runs35.append({"recording": name, "rate_rad_s": sc["positions"][0]["truth_rate_rad_s"]})
    finally:
        DEVICE = saved
    path = os.path.join(d, "plan2.json")
    with open(path, "w") as f:
        json.dump({"format": "mmg-cal-fit", "version": 1, "config": NOMINAL,
                   "points": [{"t": 25, "runs": runs25}, {"t": 35, "runs": runs35}]}, f, indent=1)
    table = os.path.join(d, "two.tab")
    rc, out, err = tt.run("mmg-cal", "fit", path, "-o", table, "--json", "--quiet")
    try:
        pts = json.loads(out)["points"]
        e = [pts[0]["f0_hz"] - 2000.2, pts[1]["f0_hz"] - 2000.1, pts[1]["q"] - 970]
        s = [pts[0]["sigma"]["f0_hz"], pts[1]["sigma"]["f0_hz"], pts[1]["sigma"]["q"]]
        ok = rc == 0 and all(abs(a) <= 3 * b for a, b in zip(e, s))
        msg = "f0(25) %+.2g (sigma %.2g), f0(35) %+.2g (sigma %.2g), Q(35) %+.2g (sigma %.2g)" % (
            e[0], s[0], e[1], s[1], e[2], s[2])
    except (ValueError, KeyError, IndexError):
        ok, msg, pts = False, "no report", None
    tap.case("two temperature points: " + msg + ", each <= 3 sigma", ok, err)
    rc, out, err = tt.run("mmg-cal", "show", table, "--json")
    try:
        g = json.loads(out)["grid"]
        ok = rc == 0 and pts and len(g) == 2 and [p["t_celsius"] for p in g] == [25, 35] and all(
            g[k]["f0_hz"] == pts[k]["f0_hz"] and g[k]["q"] == pts[k]["q"] for k in range(2))
    except (ValueError, KeyError, TypeError):
        ok = False
    tap.case("the two-point table holds each point's fitted values at 25 and 35 deg C", ok, err)


def bad_cases(tap, d, runs):
    """Each bad plan or recording: exit 3, one line, no table written."""
    table = os.path.join(d, "bad.tab")

    def expect(name, plan_obj=None, raw=None, want=None, code=3, extra=()):
        path = os.path.join(d, "bad-plan.json")
        with open(path, "w") as f:
            f.write(raw if raw is not None else json.dumps(plan_obj, indent=1))
        if os.path.exists(table):
            os.remove(table)
        tt.expect_error(tap, name, "mmg-cal", "fit", path, "-o", table, "--quiet", *extra, want=want, code=code)
        if os.path.exists(table):
            tap.case(name + ": no table written", False, "a table was written")

    def plan(rs, **kw):
        p = {"format": "mmg-cal-fit", "version": 1, "config": NOMINAL, "points": [{"t": 25, "runs": rs}]}
        p.update(kw)
        return p

    expect("not JSON", raw="{\"format\": ", want="not valid JSON")
    expect("wrong format", {"format": "mmg-cal-model", "version": 1, "points": []}, want="\"format\"")
    expect("wrong version", dict(plan(runs), version=2), want="\"version\"")
    expect("unknown top-level field", dict(plan(runs), colour="red"), want="unknown field \"colour\"")
    expect("unknown run field", plan([dict(runs[0], rate=1.0)] + runs[1:]), want="unknown field")
    expect("no points", {"format": "mmg-cal-fit", "version": 1}, want="needs \"points\"")
    expect("run without a rate", plan([{"recording": runs[0]["recording"]}] + runs[1:]), want="rate_rad_s")
    expect("missing recording", plan([dict(runs[0], recording="nope.json")] + runs[1:]), want="nope.json")
    expect("recording that is not a sidecar", plan([dict(runs[0], recording="run0.f32")] + runs[1:]),
           want="sidecar")
    expect("segment outside the recording",
           plan([{"recording": runs[0]["recording"],
                  "segments": [{"first": 0, "count": 10 ** 9, "rate_rad_s": runs[0]["rate_rad_s"]}]}] + runs[1:]),
           want="outside")
    expect("negative segment start",
           plan([{"recording": runs[0]["recording"],
                  "segments": [{"first": -5, "count": 10, "rate_rad_s": 0}]}] + runs[1:]), want="whole number")
    expect("pump_on contradicts the recording", plan([dict(runs[0], pump_on=False)] + runs[1:]),
           want="pump_on false")
    expect("pump-on runs only (unidentifiable)", plan(runs[:3]), want="MMG_E_UNIDENTIFIABLE")
    expect("one rate only (unidentifiable)", plan([runs[0], runs[3], runs[4]]), want="two or more")
    expect("contradicting runs (pump-off rates with the wrong sign)",
           plan(runs[:3] + [dict(runs[3], rate_rad_s=-runs[3]["rate_rad_s"]),
                            dict(runs[4], rate_rad_s=-runs[4]["rate_rad_s"])]), want="MMG_E_")
    expect("too short a segment",
           plan([{"recording": runs[0]["recording"],
                  "segments": [{"first": 0, "count": 50000, "rate_rad_s": runs[0]["rate_rad_s"]}]}] + runs[1:]),
           want="after settling")
    expect("temperatures not increasing",
           {"format": "mmg-cal-fit", "version": 1, "points": [{"t": 30, "runs": runs}, {"t": 20, "runs": runs}]},
           want="does not increase")
    expect("nominal pump depth above the threshold", plan(runs, config=dict(NOMINAL, pump_depth=0.01)),
           want="config")

    # a recording made at another sample rate than the others
    other = os.path.join(d, "other")
    tt.ok_run("mmg-sim", *(DEVICE + ["--sample-rate", "96000", "--duration", "2", "--quiet", "-o", other]))
    expect("recordings of different setups", plan(runs + [{"recording": "other.json", "rate_rad_s": 0}]),
           want="sample_rate_hz")
    # a NaN inside a recording
    nan_base = os.path.join(d, "nan")
    tt.ok_run("mmg-sim", *(DEVICE + ["--duration", "6", "--quiet", "-o", nan_base]))
    with open(nan_base + ".f32", "r+b") as f:
        f.seek(4 * 12345)
        f.write(b"\x00\x00\xc0\x7f")
    expect("a NaN sample in a recording", plan(runs + [{"recording": "nan.json", "rate_rad_s": 0}]),
           want="not finite")
    # a truncated recording
    with open(nan_base + ".f32", "r+b") as f:
        f.truncate(4 * 1000)
    expect("a truncated recording", plan(runs + [{"recording": "nan.json", "rate_rad_s": 0}]), want="truncated")
    tt.expect_error(tap, "no plan file", "mmg-cal", "fit", os.path.join(d, "absent.json"), code=3)
    tt.expect_error(tap, "no arguments", "mmg-cal", "fit", code=2)
    tt.expect_error(tap, "unknown option", "mmg-cal", "fit", "x.json", "--colour", "red", code=2)


if __name__ == "__main__":
    sys.exit(main())
