#!/usr/bin/python3
"""Heading error against drive feedthrough: MODEL rejects it, CENTER does not.

The default profile, one position at ψ = 0.5°, pickoff noise σ = 0.005 per
sample, 30 s from rest; the simulator adds a drive feedthrough
b_f = A·u·e^{iφ} to the pickoff, with A in units of the Earth-rate signal
u = scale_factor·ω_E·cos L (the unpumped amplitude of α that the full
horizontal Earth rate would give). Two phases φ: the worst case, where b_f
has the phase of the DC response to rate (it looks exactly like a rate to
CENTER), and 60° away from it (half the effect: cos 60°). Every
run uses the same noise seed, so differences between amplitudes are due to
b_f alone: MODEL's line is flat because its estimate does not depend on
b_f at all (the DC term, where b_f lives, is fitted with a free offset).
CENTER's error follows the prediction of docs/theory.md section 5: the
rate is off by Re(b_f / g_dc), g_dc the exact DC gain per rad/s of rate
(mmg_cal_steady), so sin ψ̂ = sin ψ − Re(b_f/g_dc)/(ω_E cos L).

    /usr/bin/python3 docs/figures/feedthrough.py [--build DIR] [--out PNG] [--quick]

Exit status 0, 1 if MODEL moves or CENTER leaves its prediction, 77 without
numpy/matplotlib.
"""
import cmath
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _common as C  # noqa: E402

HEADING_DEG = 0.5
NOISE = 0.005
SEED = 11


def run(mmg, cfg, seconds, bf):
    """(MODEL, CENTER) azimuth results for one feedthrough value."""
    psi = math.radians(HEADING_DEG)
    n = int(seconds * cfg.sample_rate_hz)
    with mmg.sim.Simulator(device=cfg, heading_rad=psi, noise_sigma=NOISE, seed=SEED,
                           feedthrough_re=bf.real, feedthrough_im=bf.imag) as sim, \
            mmg.Gyrocompass(cfg, method="model") as gm, mmg.Gyrocompass(cfg, method="center") as gc:
        step = int(cfg.sample_rate_hz)
        for k in range(0, n, step):
            x = sim.generate(min(step, n - k))
            gm.feed(x)
            gc.feed(x)
        return gm.azimuth(), gc.azimuth()


def main():
    ap = C.parser(__doc__, "feedthrough.png")
    a = ap.parse_args()
    C.need_plotting()
    import numpy as np
    import matplotlib.pyplot as plt
    mmg = C.load(C.find_build(a.build))

    cfg = mmg.Config()
    g = C.gains(mmg, cfg)
    psi = math.radians(HEADING_DEG)
    weh = C.earth_horizontal(cfg)
    unit = cfg.scale_factor * weh
    seconds = 10.0 if a.quick else 30.0
    amps = np.linspace(0.0, 0.25, 6 if a.quick else 11)
    phases = [("worst case: arg b_f = arg g_dc (looks like a rate)", cmath.phase(g["dc_rate"])),
              ("arg b_f = arg g_dc + 60° (half the slope)", cmath.phase(g["dc_rate"]) + math.pi / 3)]
    print("u = scale * w_E * cos L = %.6g output units; |g_dc| = %.4f, arg g_dc = %.2f deg"
          % (unit, abs(g["dc_rate"]), math.degrees(cmath.phase(g["dc_rate"]))))

    def wrap(x):
        return math.remainder(x, 2.0 * math.pi)

    res = []
    ok = True
    for label, ph in phases:
        rows = []
        for A in amps:
            bf = A * unit * cmath.exp(1j * ph)
            m, c = run(mmg, cfg, seconds, bf)
            s_pred = math.sin(psi) - (bf / g["dc_rate"]).real / weh
            pred = wrap(math.asin(max(-1.0, min(1.0, s_pred))) - psi)
            rows.append((A, wrap(m.azimuth_rad - psi), m.sigma_rad, wrap(c.azimuth_rad - psi),
                         c.sigma_rad, pred, abs(m.feedthrough - bf)))
        res.append((label, ph, np.array(rows)))
        r = np.array(rows)
        c0 = r[0, 3]
        dev_model = np.max(np.abs(r[:, 1] - r[0, 1]))
        dev_center = np.max(np.abs(r[:, 3] - c0 - r[:, 5]))
        small = r[:, 0] <= 0.1 + 1e-12
        slope = np.polyfit(r[small, 0], r[small, 3], 1)[0]
        slope_pred = -cfg.scale_factor * math.cos(ph - cmath.phase(g["dc_rate"])) / abs(g["dc_rate"]) \
            / math.cos(psi)
        print("%s:\n  MODEL error %+.4f deg, moves by at most %.2e deg over A = 0 .. %.2f; "
              "b_f recovered within %.2e output units"
              % (label, r[0, 1] * C.DEG, dev_model * C.DEG, amps[-1], np.max(r[:, 6])))
        print("  CENTER slope %.2f deg per u (A <= 0.1; small-angle prediction %.2f), error at A = %.2f: "
              "%+.3f deg (prediction %+.3f + the noise error at A = 0, %+.4f)"
              % (slope * C.DEG, slope_pred * C.DEG, amps[-1], r[-1, 3] * C.DEG, r[-1, 5] * C.DEG,
                 c0 * C.DEG))
        for row in r:
            print("    A %.3f  MODEL %+8.4f +- %.4f   CENTER %+8.4f +- %.4f   predicted %+8.4f  deg"
                  % (row[0], row[1] * C.DEG, row[2] * C.DEG, row[3] * C.DEG, row[4] * C.DEG,
                     (row[5] + c0) * C.DEG))
        if dev_model > 1e-6:
            print("FAIL: MODEL's heading depends on the feedthrough")
            ok = False
        if dev_center > 3.0 * r[0, 4]:
            print("FAIL: CENTER leaves its prediction by %.3g deg" % (dev_center * C.DEG))
            ok = False

    # the end-to-end tests' feedthrough, 0.02 + 0.01i, is far off this axis
    bt = 0.02 + 0.01j
    mt, ct = run(mmg, cfg, seconds, bt)
    note = ("the tests' b_f = 0.02 + 0.01i is %.1f u: MODEL %+.3f° ± %.3f°,\n"
            "CENTER %+.1f°%s" % (abs(bt) / unit, wrap(mt.azimuth_rad - psi) * C.DEG, mt.sigma_rad * C.DEG,
                                wrap(ct.azimuth_rad - psi) * C.DEG,
                                " (OUT_OF_RANGE: |rate| > ω_E cos L, clamped)"
                                if ct.flags & mmg.Flag.OUT_OF_RANGE else ""))
    print(note.replace("\n", " "))
    if abs(wrap(mt.azimuth_rad - psi) - res[0][2][0, 1]) > 1e-8:
        print("FAIL: MODEL's heading depends on the feedthrough (tests' b_f)")
        ok = False

    fig, ax = plt.subplots(figsize=(8.2, 5.4), dpi=110)
    styles = [("-", "o"), ("--", "^")]
    for (label, ph, r), (ls, mk) in zip(res, styles):
        ax.errorbar(r[:, 0], r[:, 3] * C.DEG, yerr=r[:, 4] * C.DEG, fmt=mk, ls="none", color="#d62728",
                    ms=5, capsize=2, label="CENTER, %s" % label)
        ax.plot(r[:, 0], (r[:, 5] + r[0, 3]) * C.DEG, ls=ls, color="#d62728", lw=1.0, alpha=0.7)
        ax.errorbar(r[:, 0], r[:, 1] * C.DEG, yerr=r[:, 2] * C.DEG, fmt=mk, ls="none", color="#1f77b4",
                    ms=5, capsize=2, mfc="none" if mk == "^" else None,
                    label="MODEL, %s" % label)
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.text(0.98, 0.88, note, transform=ax.transAxes, ha="right", va="top", fontsize=7.5, color="0.25",
            bbox=dict(facecolor="white", edgecolor="0.8", alpha=0.9))
    ax.plot([], [], color="#d62728", lw=1.0, label="CENTER predicted: Re(b_f/g_dc) read as rate")
    ax.set_xlabel("feedthrough amplitude |b_f|, in units of the Earth-rate signal scale·ω_E·cos L"
                  " (= %.2e output units)" % unit, fontsize=9)
    ax.set_ylabel("heading error ψ̂ − ψ, degrees")
    ax.grid(True, alpha=0.3)
    ax.set_title("Feedthrough rejection: heading error against drive feedthrough, default profile\n"
                 "ψ = %.1f°, one position, %g s from rest, σ = %g per sample, same noise seed every run; "
                 "error bars: reported 1-σ" % (HEADING_DEG, seconds, NOISE), fontsize=9)
    ax.legend(fontsize=7.5, loc="lower left", framealpha=0.9)
    C.footer(fig, "libmmg-cal simulator → libmmg (Python binding); prediction from mmg_cal_steady "
                  "(docs/figures/feedthrough.py)")
    fig.tight_layout()
    fig.savefig(a.out)
    print("feedthrough.py: wrote %s" % a.out)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
