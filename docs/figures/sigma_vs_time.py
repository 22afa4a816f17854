#!/usr/bin/python3
"""σψ against averaging time: MODEL, CENTER and the Cramér–Rao bound.

Monte Carlo runs of the real library at the default profile: libmmg-cal's
simulator (eq. 7, from rest, white pickoff noise σ = 0.01, no quadrature,
no feedthrough, heading 0.5° — near the null of the sense-axis rate, where
a single position is most sensitive) feeds the same samples to two libmmg
handles, one per method, through the Python binding. At each averaging time
T the heading error over the seeds gives the RMS error; the mean of the
reported 1-σ (mmg_azimuth::sigma_rad) is shown next to it.

The bounds (docs/theory.md section 8) use the exact gains of mmg_cal_steady:

    var(Φ̇y) ≥ 4σ²/(2N·|g_beat|²)                 feedthrough unknown (MODEL's model)
    var(Φ̇y) ≥ 4σ²/(2N·(|g_beat|² + |g_dc|²))     feedthrough known
    σψ = √var(Φ̇y) / (ω_E·cos L·|cos ψ|),  g = response · forcing_per_rate,  N = T·f_s

and are checked against a sample-by-sample sum of the Fisher information
(and the tests' 0.168° at 60 s, ψ = 30°, σ = 0.01) before plotting.

    /usr/bin/python3 docs/figures/sigma_vs_time.py [--build DIR] [--out PNG] [--seeds N] [--quick]

Exit status 0, 1 on a failed cross-check, 77 without numpy/matplotlib.
"""
import math
import multiprocessing
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _common as C  # noqa: E402

HEADING_DEG = 0.5
NOISE = 0.01
MMG = None  # the binding, imported in main() (inherited by the forked workers)


def run_seed(args):
    """One seed: errors and reported σ (rad) of both methods at every T."""
    seed, times = args
    mmg = MMG
    cfg = mmg.Config()
    psi = math.radians(HEADING_DEG)
    fs = int(cfg.sample_rate_hz)
    out = {"model": [], "center": []}
    with mmg.sim.Simulator(device=cfg, heading_rad=psi, noise_sigma=NOISE, seed=seed) as sim, \
            mmg.Gyrocompass(cfg, method="model") as gm, mmg.Gyrocompass(cfg, method="center") as gc:
        fed = 0
        for T in times:
            while fed < int(T * fs):
                n = min(fs, int(T * fs) - fed)
                x = sim.generate(n)
                gm.feed(x)
                gc.feed(x)
                fed += n
            for name, g in (("model", gm), ("center", gc)):
                a = g.azimuth()
                err = math.remainder(a.azimuth_rad - psi, 2.0 * math.pi)
                out[name].append((err, a.sigma_rad))
    return out


def crosscheck(np, mmg):
    """The closed forms against brute-force Fisher sums and the tests' number."""
    cfg = mmg.Config()
    g = C.gains(mmg, cfg)
    ok = True
    psi = math.radians(30.0)
    n = 60.0 * cfg.sample_rate_hz
    closed = C.heading_sigma(C.rate_var_bias_rejecting(g, 0.01, n), cfg, psi)
    brute = C.fisher_brute_force(np, cfg, g, 0.01, psi, 60.0)
    known = C.heading_sigma(C.rate_var_feedthrough_known(g, 0.01, n), cfg, psi)
    brute_k = C.fisher_brute_force(np, cfg, g, 0.01, psi, 60.0, known_feedthrough=True)
    print("CRLB at 60 s, psi = 30 deg, sigma = 0.01: bias-rejecting %.4f deg (Fisher sum %.4f; "
          "tests 0.168), feedthrough known %.4f deg (Fisher sum %.4f)"
          % (closed * C.DEG, brute * C.DEG, known * C.DEG, brute_k * C.DEG))
    if abs(closed / brute - 1) > 1e-3 or abs(known / brute_k - 1) > 1e-3:
        print("FAIL: the closed-form bound differs from the Fisher sum")
        ok = False
    if abs(closed * C.DEG - 0.168) > 0.0015:
        print("FAIL: the bias-rejecting bound is not the tests' 0.168 deg")
        ok = False
    print("|g_beat| = %.4f, |g_dc| = %.4f output units per rad/s; ratio of the bounds %.3f"
          % (abs(g["beat_rate"]), abs(g["dc_rate"]), closed / known))
    return ok


def main():
    ap = C.parser(__doc__, "sigma_vs_time.png")
    ap.add_argument("--seeds", type=int, help="Monte Carlo seeds (default 400; 12 with --quick)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes")
    a = ap.parse_args()
    C.need_plotting()
    import numpy as np
    import matplotlib.pyplot as plt
    global MMG
    mmg = MMG = C.load(C.find_build(a.build))

    if not crosscheck(np, mmg):
        return 1
    times = [5.0, 10.0, 20.0] if a.quick else [5.0, 10.0, 20.0, 40.0, 80.0]
    seeds = a.seeds or (12 if a.quick else 400)
    work = [(1000 + k, times) for k in range(seeds)]
    if a.jobs > 1:
        with multiprocessing.get_context("fork").Pool(a.jobs) as pool:
            results = pool.map(run_seed, work, chunksize=1)
    else:
        results = [run_seed(w) for w in work]

    cfg = mmg.Config()
    g = C.gains(mmg, cfg)
    psi = math.radians(HEADING_DEG)
    stats = {}
    print("%6s  %-28s  %-28s  %9s %9s" % ("T, s", "MODEL rms / mean sigma / bias", "CENTER rms / mean sigma / bias",
                                          "CRLB", "CRLB b_f"))
    for name in ("model", "center"):
        e = np.array([[r[name][i][0] for i in range(len(times))] for r in results])
        s = np.array([[r[name][i][1] for i in range(len(times))] for r in results])
        stats[name] = (np.sqrt(np.mean(e ** 2, axis=0)), np.mean(s, axis=0), np.mean(e, axis=0))
    T = np.array(times)
    crlb = np.array([C.heading_sigma(C.rate_var_bias_rejecting(g, NOISE, t * cfg.sample_rate_hz), cfg, psi)
                     for t in times])
    crlb_k = np.array([C.heading_sigma(C.rate_var_feedthrough_known(g, NOISE, t * cfg.sample_rate_hz), cfg, psi)
                       for t in times])
    for i, t in enumerate(times):
        m, c = stats["model"], stats["center"]
        print("%6.0f  %.4f / %.4f / %+.4f   %.4f / %.4f / %+.4f   %9.4f %9.4f  deg"
              % (t, m[0][i] * C.DEG, m[1][i] * C.DEG, m[2][i] * C.DEG, c[0][i] * C.DEG, c[1][i] * C.DEG,
                 c[2][i] * C.DEG, crlb[i] * C.DEG, crlb_k[i] * C.DEG))
    for name in ("model", "center"):
        bound = crlb if name == "model" else crlb_k
        print("%s: rms/CRLB %s, mean sigma/CRLB %s" % (
            name.upper(), " ".join("%.3f" % v for v in stats[name][0] / bound),
            " ".join("%.3f" % v for v in stats[name][1] / bound)))

    fig, ax = plt.subplots(figsize=(8.2, 5.4), dpi=110)
    tt = np.geomspace(T[0] * 0.85, T[-1] * 1.15, 50)
    scale = C.DEG * math.sqrt(T[0])
    ax.plot(tt, crlb[0] * scale * np.sqrt(1.0 / tt), color="k", lw=1.6,
            label="CRLB, feedthrough unknown (beat term only)")
    ax.plot(tt, crlb_k[0] * scale * np.sqrt(1.0 / tt), color="k", lw=1.2, ls="--",
            label="CRLB, feedthrough known (beat + DC)")
    rel = 1.0 / math.sqrt(2.0 * seeds)  # 1-σ relative uncertainty of an RMS over `seeds` samples
    for name, col, lab in (("model", "#1f77b4", "MODEL"), ("center", "#d62728", "CENTER")):
        rms, sig, _ = stats[name]
        ax.errorbar(T, rms * C.DEG, yerr=rms * C.DEG * rel, fmt="o", color=col, ms=6, capsize=3,
                    label="%s: RMS error over %d seeds" % (lab, seeds))
        ax.plot(T, sig * C.DEG, ls=":", marker="s", mfc="none", color=col, ms=7,
                label="%s: mean reported σ" % lab)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(T)
    ax.set_xticklabels(["%g" % t for t in T])
    yt = [v for v in (0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0)
          if ax.get_ylim()[0] <= v <= ax.get_ylim()[1]]
    ax.set_yticks(yt)
    ax.set_yticklabels(["%g" % v for v in yt])
    ax.minorticks_off()
    ax.text(0.02, 0.03, "error bars: ±1/√(2·seeds) of the RMS\n"
            "bounds count all N = T·f_s samples; the estimator\n"
            "discards the first ≈ 1 s (filter and plant settling)",
            transform=ax.transAxes, fontsize=7.5, va="bottom", color="0.25")
    ax.set_xlabel("averaging time T, s")
    ax.set_ylabel("σψ, degrees")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("Heading uncertainty against averaging time, default profile\n"
                 "single position, ψ = %.1f°, pickoff noise σ = %g per sample, no feedthrough, from rest"
                 % (HEADING_DEG, NOISE), fontsize=9.5)
    ax.legend(fontsize=8, loc="upper right", framealpha=0.9)
    C.footer(fig, "libmmg-cal simulator → libmmg (Python binding); bounds from mmg_cal_steady "
                  "(docs/figures/sigma_vs_time.py)")
    fig.tight_layout()
    fig.savefig(a.out)
    print("sigma_vs_time.py: wrote %s" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
