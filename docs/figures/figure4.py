#!/usr/bin/python3
"""Figure 4 of the paper, reproduced with the command-line tools.

The filtered output U_x(t) = -Im z(t) of the default profile (Kazan,
noise-free, from rest) for headings 0, +30 and -30 degrees, each with its
centre of oscillations (the regression's mmg_azimuth.center) dashed.

    /usr/bin/python3 docs/figures/figure4.py            # writes docs/figures/figure4.png
    ninja -C build figure4                               # the same, from a meson build

The data come from the tools only: mmg-sim simulates each heading,
mmg-azimuth --dump-ux writes the decimated U_x(t) from libmmg's output ring
and --json gives the centre. --check asserts the paper's properties instead
(the centres for +-psi are displaced symmetrically from the 0 deg centre, by
amounts proportional to sin psi, within 1 %) using only the standard
library; it is the meson test 'figure 4 properties'.

Options: --tools DIR (where mmg-sim and mmg-azimuth are; default: the
newest build*/tools of this checkout, or $MMG_TOOLS_DIR), --out PNG,
--seconds S (default 20), --check, --keep DIR (keep the recordings).
Exit status: 0 ok, 1 a property fails or a tool fails, 77 matplotlib
missing (plotting only: meson counts it as skipped).
"""
import argparse
import csv
import glob
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
WE = 7.2921150e-5


def find_tools(arg):
    if arg:
        return arg
    if os.environ.get("MMG_TOOLS_DIR"):
        return os.environ["MMG_TOOLS_DIR"]
    cands = [d for d in glob.glob(os.path.join(ROOT, "build*", "tools"))
             if os.access(os.path.join(d, "mmg-sim"), os.X_OK)
             and os.access(os.path.join(d, "mmg-azimuth"), os.X_OK)]
    if not cands:
        sys.exit("figure4.py: no built tools found: build first (meson setup build && ninja -C build) "
                 "or give --tools DIR")
    return max(cands, key=lambda d: os.path.getmtime(os.path.join(d, "mmg-azimuth")))


def run(cmd):
    # MMG_TOOLS_WRAP: a wrapper for the tools (tools/tests/pyrun sets it to
    # valgrind when the test runs under valgrind)
    cmd = shlex.split(os.environ.get("MMG_TOOLS_WRAP", "")) + cmd
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        sys.exit("figure4.py: %s failed (exit %d): %s" % (os.path.basename(cmd[0]), p.returncode,
                                                        p.stderr.strip()))
    return p.stdout


def simulate(tools, work, heading, seconds):
    """One heading: recording, then the replay's JSON result and U_x(t)."""
    name = os.path.join(work, "h%+04d" % heading)
    run([os.path.join(tools, "mmg-sim"), "--heading", str(heading), "--duration", str(seconds),
         "--quiet", "-o", name])
    res = json.loads(run([os.path.join(tools, "mmg-azimuth"), name + ".f32", "--json", "--quiet",
                          "--dump-ux", name + "-ux.csv"]))
    t, ux = [], []
    with open(name + "-ux.csv") as f:
        rows = (r for r in f if not r.startswith("#"))
        for row in csv.DictReader(rows):
            t.append(float(row["t_s"]))
            ux.append(float(row["ux"]))
    return res, t, ux


def steady_center_per_rate(tools):
    """U_x centre per rad/s of rate from the exact steady state (mmg-cal steady)."""
    out = json.loads(run([os.path.join(tools, "mmg-cal"), "steady", "--json"]))
    return out["ux_center_per_rate"]


def check(tools, work, seconds):
    headings = [0, 30, -30, 60, -60, 90, -90]
    c = {h: simulate(tools, work, h, seconds)[0]["center"] for h in headings}
    lat = 55.79 * math.pi / 180.0
    k_model = steady_center_per_rate(tools) * (-WE * math.cos(lat))  # centre per unit sin(psi)
    ok = True
    print("centre of oscillations of U_x, output units (0 deg: %.6e)" % c[0])
    print("%6s %14s %14s %12s %10s" % ("psi", "d(+psi)", "d(-psi)", "asym", "k/k_model"))
    ks = []
    for h in (30, 60, 90):
        dp, dm = c[h] - c[0], c[-h] - c[0]
        asym = abs(dp + dm) / abs(dp)
        k = (dp - dm) / (2.0 * math.sin(math.radians(h)))
        ks.append(k)
        print("%6d %14.6e %14.6e %12.2e %10.6f" % (h, dp, dm, asym, k / k_model))
        if asym > 0.01:
            print("FAIL: the centres for +-%d deg are not symmetric about the 0 deg centre (%.3g %%)"
                  % (h, 100 * asym))
            ok = False
        if abs(k / k_model - 1.0) > 0.01:
            print("FAIL: the displacement for %d deg is not k sin(psi) within 1 %% (%.3g %%)"
                  % (h, 100 * (k / k_model - 1.0)))
            ok = False
    spread = (max(ks) - min(ks)) / abs(ks[0])
    print("displacement / sin(psi): %.6e (spread over 30, 60, 90 deg: %.2e); model (mmg-cal steady): %.6e"
          % (ks[0], spread, k_model))
    if spread > 0.01:
        print("FAIL: displacement / sin(psi) varies by %.3g %%" % (100 * spread))
        ok = False
    print("figure 4 properties: %s" % ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


def plot(tools, work, seconds, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("figure4.py: matplotlib is not installed (apt-get install python3-matplotlib): skipped")
        return 77
    fig, ax = plt.subplots(figsize=(9, 5.2), dpi=110)
    colours = {0: "#1f77b4", 30: "#d62728", -30: "#2ca02c"}
    scale = 1e3
    lo, hi = 0.0, 0.0
    for h in (0, 30, -30):
        res, t, ux = simulate(tools, work, h, seconds)
        col = colours[h]
        y = [u * scale for u in ux]
        lo, hi = min(lo, min(y)), max(hi, max(y))
        centre = res["center"] * scale + 0.0  # + 0.0: no "-0.000" label for the null
        ax.plot(t, y, color=col, lw=1.2,
                label="ψ = %+d°: centre %+.3f·10⁻³, swing %.3f·10⁻³" % (h, centre, res["swing"] * scale))
        ax.axhline(centre, color=col, ls="--", lw=1.0)
    ax.set_xlim(0, seconds)
    ax.set_ylim(lo - 0.45 * (hi - lo), hi + 0.05 * (hi - lo))  # room for the legend below the curves
    ax.set_xlabel("t, s")
    ax.set_ylabel("U_x = −Im z, 10⁻³ output units")
    ax.set_title("Figure 4 reproduced: filtered output U_x(t) for headings 0°, ±30°\n"
                 "default profile (Kazan 55.79° N, Δ = 0.5 Hz, ε/a = 0.5), noise-free, from rest; "
                 "dashed: centre of oscillations", fontsize=9.5)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8.5, framealpha=0.9)
    fig.text(0.99, 0.005, "mmg-sim → mmg-azimuth --dump-ux / --json (docs/figures/figure4.py)",
             ha="right", va="bottom", fontsize=7, color="0.4")
    fig.tight_layout()
    fig.savefig(out)
    print("figure4.py: wrote %s" % out)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tools")
    ap.add_argument("--out", default=os.path.join(HERE, "figure4.png"))
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--keep")
    a = ap.parse_args()
    tools = find_tools(a.tools)
    if a.keep:
        os.makedirs(a.keep, exist_ok=True)
        work = a.keep
        return check(tools, work, a.seconds) if a.check else plot(tools, work, a.seconds, a.out)
    with tempfile.TemporaryDirectory(prefix="mmg-fig4-") as work:
        return check(tools, work, a.seconds) if a.check else plot(tools, work, a.seconds, a.out)


if __name__ == "__main__":
    sys.exit(main())
