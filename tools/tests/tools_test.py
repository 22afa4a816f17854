#!/usr/bin/python3
"""Tests of the command-line tools that need several tool runs (meson suite
'tools' and 'tools-long'; see tools/tests/meson.build).

    tools_test.py --tools DIR roundtrip NAME [mmg-sim options...]
    tools_test.py --tools DIR formats          # f32, CSV and stdin give the same result
    tools_test.py --tools DIR malformed        # TAP: bad recordings for mmg-azimuth
    tools_test.py --tools DIR cal              # TAP: mmg-cal build/show/check and bad tables
    tools_test.py --tools DIR allan            # ARW of the rate channel against the theory
    tools_test.py --tools DIR allan-series     # mmg-allan --series on white noise / random walk

Every tool run is checked for crashes: a signal (ASan/UBSan abort), a
sanitizer report or valgrind's error exit 99 fails the test. The tools run
under $MMG_TOOLS_WRAP if set (meson starts this script through pyrun, which
sets it to valgrind when the test runs under `meson test --wrap=valgrind`;
MMG_TOOLS_WRAP="" runs them bare); else, if this script itself runs under
valgrind (its preload in LD_PRELOAD), under valgrind too. Standard library
only.
"""
import json
import math
import os
import random
import shlex
import struct
import subprocess
import sys
import tempfile
import zlib

WE = 7.2921150e-5
TOOLS = None
VALGRIND = ["valgrind", "--error-exitcode=99", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect,possible",
            "--show-leak-kinds=definite,indirect,possible", "-q"]


def wrapper():
    w = os.environ.get("MMG_TOOLS_WRAP")
    if w is not None:
        return shlex.split(w)
    if "vgpreload" in os.environ.get("LD_PRELOAD", ""):
        return VALGRIND
    return []


def run(tool, *args, stdin=None, stdin_data=None):
    cmd = wrapper() + [os.path.join(TOOLS, tool)] + [str(a) for a in args]
    p = subprocess.run(cmd, stdin=stdin, input=stdin_data, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def crash_reason(rc, err):
    if rc < 0:
        return "killed by signal %d" % -rc
    if rc == 99:
        return "valgrind reported errors"
    for mark in ("AddressSanitizer", "LeakSanitizer", "runtime error:", "UndefinedBehaviorSanitizer"):
        if mark in err:
            return "sanitizer report"
    return None


def ok_run(tool, *args, **kw):
    rc, out, err = run(tool, *args, **kw)
    why = crash_reason(rc, err)
    if why or rc != 0:
        sys.exit("FAIL: %s %s: %s (exit %d): %s" % (tool, " ".join(map(str, args)), why or "failed", rc, err.strip()))
    return out, err


# ---------------------------------------------------------------- round trip

def roundtrip(argv):
    name, simargs = argv[0], argv[1:]
    with tempfile.TemporaryDirectory(prefix="mmg-rt-") as d:
        base = os.path.join(d, "run")
        ok_run("mmg-sim", *simargs, "--quiet", "-o", base)
        out, _ = ok_run("mmg-azimuth", base + ".f32", "--json", "--quiet")
        r = json.loads(out)
    t = r["truth"]
    print("%s: heading %.4f deg +- %.4f (truth %.1f): error %+.4f deg = %.2f sigma, %d positions, state %s, flags %s"
          % (name, r["azimuth_deg"], r["sigma_deg"], t["heading_deg"], t["error_deg"], t["error_sigma"],
             r["positions"], r["state"], r["flags"]))
    if r["state"] == "SETTLING" or not (t["error_sigma"] <= 3.0):
        sys.exit("FAIL: %s: the error is not within 3 sigma" % name)
    return 0


def formats():
    """The same recording as f32, CSV and through stdin gives the same heading."""
    with tempfile.TemporaryDirectory(prefix="mmg-fmt-") as d:
        sim = ["--heading", "20", "--positions", "0,90", "--dwell", "1.5", "--noise", "0.005", "--quiet"]
        ok_run("mmg-sim", *sim, "-o", os.path.join(d, "a"))
        ok_run("mmg-sim", *sim, "--csv", "-o", os.path.join(d, "b"))
        res = []
        res.append(json.loads(ok_run("mmg-azimuth", os.path.join(d, "a.f32"), "--json", "--quiet")[0]))
        res.append(json.loads(ok_run("mmg-azimuth", os.path.join(d, "b.csv"), "--json", "--quiet")[0]))
        res.append(json.loads(ok_run("mmg-azimuth", os.path.join(d, "b.json"), "--json", "--quiet")[0]))
        with open(os.path.join(d, "a.f32"), "rb") as f:
            res.append(json.loads(ok_run("mmg-azimuth", "-", "--sidecar", os.path.join(d, "a.json"), "--json",
                                         "--quiet", stdin=f)[0]))
        with open(os.path.join(d, "a.f32"), "rb") as f:
            res.append(json.loads(ok_run("mmg-azimuth", "-", "--no-sidecar", "--positions", "0,90", "--dwell", "1.5",
                                         "--json", "--quiet", stdin=f)[0]))
        # a pipe: mmg-sim -o - --sidecar S | mmg-azimuth - --sidecar S
        side = os.path.join(d, "p.json")
        sim_cmd = wrapper() + [os.path.join(TOOLS, "mmg-sim")] + sim + ["-o", "-", "--sidecar", side]
        az_cmd = wrapper() + [os.path.join(TOOLS, "mmg-azimuth"), "-", "--sidecar", side, "--json", "--quiet"]
        p1 = subprocess.Popen(sim_cmd, stdout=subprocess.PIPE)
        p2 = subprocess.run(az_cmd, stdin=p1.stdout, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        p1.stdout.close()
        if p1.wait() != 0 or p2.returncode != 0:
            sys.exit("FAIL: pipe: %d %d %s" % (p1.returncode, p2.returncode, p2.stderr.decode()))
        res.append(json.loads(p2.stdout.decode()))
        # the dump of U_x has one line per decimated output
        dump = os.path.join(d, "ux.csv")
        ok_run("mmg-azimuth", os.path.join(d, "a.f32"), "--quiet", "--dump-ux", dump)
        with open(dump) as f:
            lines = [l for l in f if l and l[0].isdigit()]
        rows = [list(map(float, l.split(","))) for l in lines]
        okdump = len(rows) == 6000 and all(abs(r[1] + r[3]) == 0.0 for r in rows)
    az = [r["azimuth_deg"] for r in res]
    print("f32 / csv / csv via sidecar / stdin+sidecar / stdin no sidecar / pipe:", ["%.9f" % a for a in az])
    print("U_x dump: %d outputs, ux = -z_im: %s" % (len(rows), okdump))
    # f32 files go through mmg_feed_samples, CSV through mmg_feed_samples_f64: the
    # same values, but the two front ends may round differently (seen: 1e-7 deg)
    if max(az) - min(az) > 1e-6 or not okdump:
        sys.exit("FAIL: the formats disagree")
    return 0


# ------------------------------------------------------------------ malformed

class Tap:
    def __init__(self):
        self.n = 0
        self.failed = 0
        self.lines = []

    def case(self, name, ok, why=""):
        self.n += 1
        if not ok:
            self.failed += 1
        why = " ".join(str(why).split())  # TAP: one line per case
        name = " ".join(name.split()).replace("#", "no.")
        self.lines.append("%s %d - %s%s" % ("ok" if ok else "not ok", self.n, name, "" if ok else " - " + why))

    def finish(self):
        print("1..%d" % self.n)
        for l in self.lines:
            print(l)
        return 1 if self.failed else 0


def expect_error(tap, name, tool, *args, stdin_data=None, want=None, code=None):
    """The tool must exit non-zero (not by a crash) with exactly one line on stderr."""
    rc, out, err = run(tool, *args, stdin_data=stdin_data)
    why = crash_reason(rc, err)
    lines = [l for l in err.splitlines() if l.strip()]
    if why:
        tap.case(name, False, why + ": " + err.strip()[:300])
    elif rc == 0:
        tap.case(name, False, "exit 0")
    elif code is not None and rc != code:
        tap.case(name, False, "exit %d, expected %d: %s" % (rc, code, err.strip()))
    elif len(lines) != 1 or not lines[0].startswith(tool + ": "):
        tap.case(name, False, "want one line '%s: ...' on stderr, got %r" % (tool, err))
    elif want and want not in lines[0]:
        tap.case(name, False, "message lacks %r: %s" % (want, lines[0]))
    else:
        tap.case(name + "  [" + lines[0] + "]", True)


def malformed():
    tap = Tap()
    with tempfile.TemporaryDirectory(prefix="mmg-bad-") as d:
        base = os.path.join(d, "good")
        ok_run("mmg-sim", "--heading", "30", "--duration", "0.5", "--noise", "0.005", "--quiet", "-o", base)
        with open(base + ".f32", "rb") as f:
            data = f.read()
        with open(base + ".json") as f:
            side = json.load(f)
        n = side["samples"]

        def rec(name, data_bytes, sidecar=None, ext=".f32", raw_sidecar=None):
            """A recording NAME.f32 (or ext) with its sidecar (dict, or raw text)."""
            p = os.path.join(d, name)
            if data_bytes is not None:
                with open(p + ext, "wb") as f:
                    f.write(data_bytes)
            if raw_sidecar is not None:
                with open(p + ".json", "wb") as f:
                    f.write(raw_sidecar if isinstance(raw_sidecar, bytes) else raw_sidecar.encode())
            elif sidecar is not None:
                s = dict(sidecar)
                s["data"] = name + ext
                with open(p + ".json", "w") as f:
                    json.dump(s, f, indent=1)
            return p + ext

        def with_(**kw):
            s = json.loads(json.dumps(side))
            for k, v in kw.items():
                if "." in k:
                    a, b = k.split(".")
                    s[a][b] = v
                else:
                    s[k] = v
            return s

        A = "mmg-azimuth"
        # data against the sidecar
        expect_error(tap, "truncated inside a sample", A, rec("t1", data[:-3], side), want="truncated", code=3)
        expect_error(tap, "truncated by 1000 samples", A, rec("t2", data[:-4000], side), want="truncated", code=3)
        expect_error(tap, "more samples than the sidecar says", A, rec("t3", data + data[:400], side),
                     want="disagrees", code=3)
        expect_error(tap, "empty data file", A, rec("t4", b"", side), code=3)
        nan = bytearray(data)
        for i in range(1000, 1100):
            nan[4 * i:4 * i + 4] = struct.pack("<f", float("nan"))
        for i in range(20000, 20003):
            nan[4 * i:4 * i + 4] = struct.pack("<f", float("inf"))
        expect_error(tap, "NaN runs (refused by default)", A, rec("t5", bytes(nan), side),
                     want="103 non-finite or out-of-range samples in 2 run(s)", code=3)
        big = bytearray(data)
        big[400:404] = struct.pack("<f", 3e38)
        expect_error(tap, "huge sample (|s| > 1e30 is rejected like NaN)", A, rec("t6", bytes(big), side),
                     want="1 non-finite", code=3)
        # --allow-nan: exit 0 and one warning line
        rc, out, err = run(A, os.path.join(d, "t5.f32"), "--allow-nan", "--progress-every", "0")
        tap.case("NaN runs with --allow-nan: exit 0, one warning, rejected counted",
                 rc == 0 and not crash_reason(rc, err) and len(err.splitlines()) == 1 and "warning" in err
                 and "103 rejected" in out, "exit %d: %s" % (rc, err))
        # sidecar problems
        expect_error(tap, "missing sidecar", A, rec("t7", data, None), want="no sidecar", code=3)
        os.remove(os.path.join(d, "t7.f32"))
        rec("t7b", None, side)
        expect_error(tap, "sidecar without its data file", A, os.path.join(d, "t7b.json"), want="cannot open",
                     code=3)
        expect_error(tap, "sample_rate_hz disagrees with config.sample_rate_hz", A,
                     rec("t8", data, with_(sample_rate_hz=50000.0)), want="disagrees", code=3)
        expect_error(tap, "unknown top-level field", A, rec("t9", data, with_(gain=1)), want="unknown field", code=3)
        expect_error(tap, "unknown config field", A, rec("t10", data, with_(**{"config.sense_freq": 1})),
                     want="unknown field \"config.sense_freq\"", code=3)
        s = with_()
        s["positions"][0]["yaw_rad"] = 0
        expect_error(tap, "unknown position field", A, rec("t11", data, s), want="unknown field", code=3)
        s = with_()
        s["truth"]["temperature"] = 25
        expect_error(tap, "unknown truth field", A, rec("t12", data, s), want="unknown field", code=3)
        expect_error(tap, "garbage JSON", A, rec("t13", data, raw_sidecar=b"\x89PNG\r\n\x1a\n garbage {"),
                     want="not valid JSON", code=3)
        expect_error(tap, "truncated JSON", A, rec("t14", data, raw_sidecar=json.dumps(side)[:200]),
                     want="not valid JSON", code=3)
        expect_error(tap, "empty sidecar", A, rec("t15", data, raw_sidecar=b""), want="empty", code=3)
        expect_error(tap, "sidecar is a JSON array", A, rec("t16", data, raw_sidecar="[1, 2, 3]"), code=3)
        expect_error(tap, "1000 levels of nesting", A, rec("t17", data, raw_sidecar="[" * 1000 + "]" * 1000),
                     want="nested", code=3)
        expect_error(tap, "NUL byte in the sidecar", A,
                     rec("t18", data, raw_sidecar=json.dumps(side).encode()[:50] + b"\0" + json.dumps(side).encode()[50:]),
                     code=3)
        expect_error(tap, "invalid UTF-8 in a string", A,
                     rec("t19", data, raw_sidecar=json.dumps(with_(comment="x")).replace('"x"', '"\xff"').encode("latin-1")),
                     want="UTF-8", code=3)
        expect_error(tap, "huge number 1e999", A,
                     rec("t20", data, raw_sidecar=json.dumps(side).replace('"sample_rate_hz": 100000', '"sample_rate_hz": 1e999', 1)),
                     want="out of the range", code=3)
        expect_error(tap, "samples beyond 64 bits", A,
                     rec("t21", data, raw_sidecar=json.dumps(side).replace('"samples": %d' % n, '"samples": 123456789012345678901234567890')),
                     want="64 bits", code=3)
        expect_error(tap, "samples 1e30 (not an exact integer)", A,
                     rec("t22", data, raw_sidecar=json.dumps(side).replace('"samples": %d' % n, '"samples": 1e30')),
                     code=3)
        expect_error(tap, "sample rate 1e300 (config range)", A,
                     rec("t23", data, with_(sample_rate_hz=1e300, **{"config.sample_rate_hz": 1e300})), want="config",
                     code=3)
        expect_error(tap, "pump above the parametric threshold", A, rec("t24", data, with_(**{"config.pump_depth": 0.01})),
                     code=3)
        expect_error(tap, "filter order 1e9", A, rec("t25", data, with_(**{"config.filter_order": 1000000000})),
                     code=3)
        expect_error(tap, "samples is a string", A, rec("t26", data, with_(samples="%d" % n)), want="number", code=3)
        expect_error(tap, "unsupported version", A, rec("t27", data, with_(version=2)), want="version", code=3)
        expect_error(tap, "wrong format name", A, rec("t28", data, with_(format="wav")), want="format", code=3)
        s = with_()
        s["positions"] = [{"index": 0, "beta_rad": 0}, {"index": 0, "beta_rad": 1}]
        expect_error(tap, "position indices not increasing", A, rec("t29", data, s), want="does not follow", code=3)
        s["positions"] = [{"index": n, "beta_rad": 0}]
        expect_error(tap, "position index beyond the data", A, rec("t30", data, s), want="beyond", code=3)
        s["positions"] = [{"index": 0, "beta_rad": 1e9}]
        expect_error(tap, "position angle 1e9 rad", A, rec("t31", data, s), code=3)
        nine = os.path.join(d, "nine")
        ok_run("mmg-sim", "--positions", "0,10,20,30,40,50,60,70,80", "--dwell", "1.3", "--position-settle", "0",
               "--quiet", "-o", nine)
        expect_error(tap, "nine distinct positions (the runtime holds 8)", A, nine + ".f32", "--quiet", code=3)
        expect_error(tap, "duplicate field", A,
                     rec("t33", data, raw_sidecar=json.dumps(side).replace('"samples"', '"samples": 1, "samples"')),
                     want="duplicate", code=3)
        expect_error(tap, "invalid config value (Q = 0)", A, rec("t34", data, with_(**{"config.sense_q": 0})),
                     want="config", code=3)
        # encodings
        csv = "\n".join("%.9g" % v for v in struct.unpack("<%df" % n, data)) + "\n"
        sc = with_(encoding="csv")
        expect_error(tap, "float32 data declared as CSV", A, rec("t35", data, sc, ext=".csv"), code=3)
        expect_error(tap, "CSV: a word in line 3", A, rec("t36", ("1\n2\nthree\n" + csv).encode(), sc, ext=".csv"),
                     want="line 3", code=3)
        expect_error(tap, "CSV: two columns", A, rec("t37", ("1,2\n" + csv).encode(), sc, ext=".csv"),
                     want="one sample per line", code=3)
        expect_error(tap, "CSV: a 1000-character line", A, rec("t38", ("1" * 1000 + "\n" + csv).encode(), sc, ext=".csv"),
                     want="longer than", code=3)
        expect_error(tap, "CSV: 1e999 (overflow: a non-finite sample)", A,
                     rec("t39", ("1e999\n" + "\n".join(csv.split("\n")[1:])).encode(), sc, ext=".csv"),
                     want="non-finite", code=3)
        expect_error(tap, "CSV: truncated", A, rec("t40", "\n".join(csv.split("\n")[:1000]).encode(), sc, ext=".csv"),
                     want="truncated", code=3)
        expect_error(tap, "CSV: more lines than samples", A, rec("t41", (csv + "0\n").encode(), sc, ext=".csv"),
                     want="disagrees", code=3)
        expect_error(tap, "CSV: NUL byte", A, rec("t42", ("0\n\0\n" + csv).encode(), sc, ext=".csv"), want="NUL",
                     code=3)
        # command line
        expect_error(tap, "stdin without a sidecar or --no-sidecar", A, "-", stdin_data=data, code=2)
        expect_error(tap, "no sidecar mode: empty stdin", A, "-", "--no-sidecar", stdin_data=b"", code=3)
        expect_error(tap, "no sidecar mode: odd byte count", A, "-", "--no-sidecar", stdin_data=data[:-1], code=3)
        expect_error(tap, "unknown option", A, base + ".f32", "--frobnicate", code=2)
        expect_error(tap, "bad number for a config flag", A, base + ".f32", "--sense-q", "1e", code=2)
        expect_error(tap, "--check-truth on a recording without truth", A,
                     rec("t43", data, {k: v for k, v in side.items() if k != "truth"}), "--check-truth", "3", code=3)
        rec("t44", None, raw_sidecar=json.dumps(dict(side, data=".")))
        expect_error(tap, "the sidecar's data is a directory", A, os.path.join(d, "t44.json"), want="not a regular",
                     code=3)
        # random garbage sidecars: never a crash, always one line
        rng = random.Random(4)
        for k in range(6):
            junk = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 400)))
            if k % 3 == 0:  # mostly-valid JSON with one byte changed
                t = bytearray(json.dumps(side).encode())
                t[rng.randrange(len(t))] = rng.randrange(256)
                junk = bytes(t)
            rc, out, err = run(A, rec("g%d" % k, data, raw_sidecar=junk), "--quiet")
            why = crash_reason(rc, err)
            tap.case("random sidecar %d: no crash, one line if refused" % k,
                     not why and (rc == 0 or len(err.strip().splitlines()) == 1), why or err)
    return tap.finish()


# ------------------------------------------------------------------ mmg-cal

def cal():
    tap = Tap()
    with tempfile.TemporaryDirectory(prefix="mmg-cal-") as d:
        model = os.path.join(d, "model.json")
        with open(model, "w") as f:
            json.dump({"format": "mmg-cal-model", "version": 1, "t_ref": 25, "t_min": -40, "t_max": 85, "grid": 6,
                       "f0_hz": [2000, -0.025], "q": [1000, -2]}, f)
        table = os.path.join(d, "t.tab")
        rc, out, err = run("mmg-cal", "build", model, "-o", table)
        tap.case("build a 6-point table", rc == 0 and os.path.getsize(table) == 128 + 6 * 128 + 4, err)
        rc, out, err = run("mmg-cal", "check", table)
        tap.case("check a good table: exit 0", rc == 0 and "valid" in out, err)
        rc, out, err = run("mmg-cal", "show", table, "--json")
        try:
            sh = json.loads(out)
            good = rc == 0 and sh["points"] == 6 and abs(sh["grid"][0]["f0_hz"] - 2001.625) < 1e-9
        except ValueError:
            good = False
        tap.case("show --json: 6 points, f0(-40 C) = 2001.625 Hz", good, err)
        rc, out, err = run("mmg-cal", "steady", "--json")
        try:
            st = json.loads(out)
            good = rc == 0 and st["stable"] and abs(st["epsilon_over_a"] - 0.5) < 1e-12
        except ValueError:
            good = False
        tap.case("steady --json: stable, epsilon/a = 0.5", good, err)
        rc, out, err = run("mmg-cal", "steady", "--pump-depth", "0.003")
        tap.case("steady above the threshold: exit 3, says UNSTABLE", rc == 3 and "UNSTABLE" in out
                 and not crash_reason(rc, err), err)
        pts = os.path.join(d, "pts.json")
        with open(pts, "w") as f:
            json.dump({"format": "mmg-cal-model", "version": 1, "points": [
                {"t": 0, "f0_hz": 2000.4}, {"t": 20, "f0_hz": 2000.0}, {"t": 40, "f0_hz": 1999.6}]}, f)
        rc, out, err = run("mmg-cal", "build", pts, "-o", os.path.join(d, "p.tab"))
        tap.case("build from tabulated points", rc == 0, err)
        # a table replays: mmg-azimuth --calibration
        rec = os.path.join(d, "r")
        ok_run("mmg-sim", "--heading", "10", "--duration", "3", "--sense-freq", "2000.2", "--quiet", "-o", rec)
        rc, out, err = run("mmg-azimuth", rec + ".f32", "--calibration", os.path.join(d, "p.tab"), "--temperature",
                           "10", "--json", "--quiet")
        try:
            r = json.loads(out)
            good = rc == 0 and "CALIBRATED" in r["flags"] and abs(r["truth"]["error_deg"]) < 1e-3
        except ValueError:
            good = False
        tap.case("mmg-azimuth --calibration at 10 C (f0 2000.2 Hz): exact heading", good, err + out[:200])

        with open(table, "rb") as f:
            blob = f.read()

        def bad_table(name, content, want="MMG_E_CAL_"):
            p = os.path.join(d, name)
            with open(p, "wb") as f:
                f.write(content)
            expect_error(tap, "check: " + name, "mmg-cal", "check", p, want=want, code=3)

        def fix_crc(b):
            b = bytearray(b)
            b[-4:] = struct.pack("<I", zlib.crc32(bytes(b[:-4])) & 0xFFFFFFFF)
            return bytes(b)

        bad_table("empty file", b"", "MMG_E_CAL_TRUNCATED")
        bad_table("garbage text", b"hello, this is not a table at all\n" * 8, "MMG_E_CAL_MAGIC")
        for cut in (5, 12, 100, 131, 500, len(blob) - 1):
            bad_table("truncated to %d bytes" % cut, blob[:cut], "MMG_E_CAL_TRUNCATED")
        bad_table("one extra byte", blob + b"\0", "MMG_E_CAL_")
        for off, what in ((0, "magic"), (8, "version"), (12, "header size"), (16, "total size"), (20, "points"),
                          (24, "point size"), (28, "flags"), (32, "sample rate"), (64, "t_ref"), (100, "reserved"),
                          (128, "first point T"), (136 + 8, "a Q"), (128 + 6 * 8, "a D value"), (len(blob) - 1, "CRC")):
            b = bytearray(blob)
            b[off] ^= 0x5A
            bad_table("byte %d (%s) corrupted" % (off, what), bytes(b))
        # corrupt but with a valid CRC: the field checks must catch it
        for off, val, what, want in ((32, float("nan"), "sample rate NaN", "MMG_E_CAL_FIELD"),
                                     (64, float("inf"), "t_ref inf", "MMG_E_CAL_FIELD"),
                                     (128 + 8, float("nan"), "f0 NaN", "MMG_E_CAL_FIELD"),
                                     (128 + 16, -1.0, "Q = -1", "MMG_E_CAL_FIELD"),
                                     (128 + 128, -100.0, "T not increasing", "MMG_E_CAL_FIELD"),
                                     (128 + 24, 0.5, "pump depth 0.5", "MMG_E_THRESHOLD"),
                                     (128 + 6 * 8, 1e300, "a D of 1e300", "MMG_E_CAL_FIELD")):
            b = bytearray(blob)
            b[off:off + 8] = struct.pack("<d", val)
            bad_table("%s (CRC fixed)" % what, fix_crc(b), want)
        b = bytearray(blob)
        b[8:12] = struct.pack("<I", 2)
        bad_table("version 2 (CRC fixed)", fix_crc(b), "MMG_E_CAL_VERSION")
        expect_error(tap, "check: no such file", "mmg-cal", "check", os.path.join(d, "nope.tab"), code=3)
        expect_error(tap, "check: a directory", "mmg-cal", "check", d, code=3)
        expect_error(tap, "show: corrupt table", "mmg-cal", "show", os.path.join(d, "garbage text"), code=3)
        # bad model files
        for name, text, want in (
                ("model garbage", "{{{", "not valid JSON"),
                ("model unknown field", '{"format":"mmg-cal-model","version":1,"f0":[1]}', "unknown field"),
                ("model points not increasing",
                 '{"format":"mmg-cal-model","version":1,"points":[{"t":1},{"t":0}]}', "does not increase"),
                ("model unstable point", '{"format":"mmg-cal-model","version":1,"pump_depth":[0.01]}', "MMG_E_"),
                ("model grid 1e9", '{"format":"mmg-cal-model","version":1,"grid":1e9}', "grid"),
                ("model empty", "", "empty")):
            p = os.path.join(d, name.replace(" ", "_") + ".json")
            with open(p, "w") as f:
                f.write(text)
            expect_error(tap, "build: " + name, "mmg-cal", "build", p, "-o", os.path.join(d, "x.tab"), want=want,
                         code=3)
        expect_error(tap, "unknown command", "mmg-cal", "frobnicate", code=2)
        expect_error(tap, "build without -o", "mmg-cal", "build", model, code=2)
    return tap.finish()


# ------------------------------------------------------------------- Allan

def allan():
    """ARW of the rate channel with white pickoff noise against the theory:
    N = sigma * sqrt(2 / f_s) / |g_dc| (Im z has two-sided PSD 2 sigma^2 / f_s)."""
    sigma, secs = 0.01, 300
    with tempfile.TemporaryDirectory(prefix="mmg-al-") as d:
        base = os.path.join(d, "w")
        ok_run("mmg-sim", "--heading", "30", "--duration", secs, "--noise", sigma, "--start-steady", "--seed", "1",
               "--quiet", "-o", base)
        r = json.loads(ok_run("mmg-allan", base + ".f32", "--json", "--quiet")[0])
    st = json.loads(ok_run("mmg-cal", "steady", "--json")[0])
    g = math.hypot(*st["dc_per_quadrature"])
    n_th = sigma * math.sqrt(2.0 / 1e5) / g
    curve = [p for p in r["curve"] if p["tau_s"] >= 1.0 and p["m"] * 16 <= r["samples"]]
    tau = [math.log(p["tau_s"]) for p in curve]
    adev = [math.log(p["adev"]) for p in curve]
    mt, ma = sum(tau) / len(tau), sum(adev) / len(adev)
    slope = sum((a - mt) * (b - ma) for a, b in zip(tau, adev)) / sum((a - mt) ** 2 for a in tau)
    print("rate channel, %d s, white pickoff noise %g: ARW %.4e rad/sqrt(s) (%.4e deg/sqrt(h)), theory %.4e: "
          "ratio %.3f; slope over 1 s <= tau <= T/16: %.3f" % (secs, sigma, r["arw"], r["arw_deg_sqrt_h"], n_th,
                                                       r["arw"] / n_th, slope))
    # the slope of one 300 s record scatters by ~0.05 (seeds 1-6: -0.47 ... -0.62): a sanity bound only;
    # the +-0.05 acceptance is on synthetic series (test_allan, allan-series)
    if abs(r["arw"] / n_th - 1.0) > 0.10 or abs(slope + 0.5) > 0.15:
        sys.exit("FAIL: ARW or slope off")
    return 0


def allan_series():
    """mmg-allan --series on white noise and on a rate random walk."""
    rng = random.Random(11)
    n, rate, sig = 50000, 100.0, 1e-3
    with tempfile.TemporaryDirectory(prefix="mmg-als-") as d:
        w = os.path.join(d, "white.csv")
        with open(w, "w") as f:
            f.write("".join("%.9g\n" % rng.gauss(0.0, sig) for _ in range(n)))
        rw = os.path.join(d, "rrw.csv")
        acc = 0.0
        with open(rw, "w") as f:
            for _ in range(n):
                acc += rng.gauss(0.0, sig)
                f.write("%.12g\n" % acc)
        res = {}
        for name, path, lo, hi in (("white", w, 0.01, n / rate / 16), ("rrw", rw, 0.1, n / rate / 64)):
            r = json.loads(ok_run("mmg-allan", "--series", path, "--series-rate", rate, "--json")[0])
            c = [p for p in r["curve"] if lo <= p["tau_s"] <= hi]
            x = [math.log(p["tau_s"]) for p in c]
            y = [math.log(p["adev"]) for p in c]
            mx, my = sum(x) / len(x), sum(y) / len(y)
            res[name] = (sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x), r)
    sw, rw_ = res["white"][0], res["rrw"][0]
    arw, rrw = res["white"][1]["arw"], res["rrw"][1]["rrw"]
    print("mmg-allan --series: white slope %.4f (ARW %.4e, want %.4e), random-walk slope %.4f (K %.4e, want %.4e)"
          % (sw, arw, sig / math.sqrt(rate), rw_, rrw, sig * math.sqrt(rate)))
    if abs(sw + 0.5) > 0.05 or abs(rw_ - 0.5) > 0.05 or abs(arw / (sig / math.sqrt(rate)) - 1) > 0.05 \
            or abs(rrw / (sig * math.sqrt(rate)) - 1) > 0.2:
        sys.exit("FAIL")
    return 0


def main():
    global TOOLS
    args = sys.argv[1:]
    if len(args) < 3 or args[0] != "--tools":
        sys.exit(__doc__)
    TOOLS, cmd, rest = args[1], args[2], args[3:]
    if cmd == "roundtrip":
        return roundtrip(rest)
    if cmd == "formats":
        return formats()
    if cmd == "malformed":
        return malformed()
    if cmd == "cal":
        return cal()
    if cmd == "allan":
        return allan()
    if cmd == "allan-series":
        return allan_series()
    sys.exit("unknown test " + cmd)


if __name__ == "__main__":
    sys.exit(main())
