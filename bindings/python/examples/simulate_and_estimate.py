#!/usr/bin/env python3
"""Simulate a four-position gyrocompassing run, estimate true north with
libmmg, and plot how the estimate converges.

Notebook-style: every ``# %%`` cell can be run on its own (Jupyter, VS Code,
Spyder); as a script it writes a PNG.

    /usr/bin/python3 bindings/python/examples/simulate_and_estimate.py \
        [--seconds 40] [--heading 137] [--noise 0.005] [--out simulate_and_estimate.png]

numpy is optional; without matplotlib the run and the printed summary still
happen and only the plot is skipped.
"""
# %% set-up
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the mmg package of this tree
import mmg  # noqa: E402
import mmg.sim  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--seconds", type=float, default=40.0, help="run length, s (default 40)")
parser.add_argument("--heading", type=float, default=137.0, help="true heading, deg (default 137)")
parser.add_argument("--noise", type=float, default=0.005, help="pickoff noise per sample")
parser.add_argument("--seed", type=int, default=1, help="noise seed")
parser.add_argument("--out", default="simulate_and_estimate.png", help="PNG to write")
args = parser.parse_args()

# %% the run: four turntable positions, polled every 0.1 s of data
heading = math.radians(args.heading)
betas = [0.0, math.pi / 2, math.pi, 3 * math.pi / 2]
cfg = mmg.Config(output_ring=8192)
chunk = int(0.1 * cfg.sample_rate_hz)
per_position = max(1, int(args.seconds / len(betas) / 0.1))

t_hist, az_hist, sig_hist, states = [], [], [], []
z_t, z_ux, z_pos = [], [], []
with mmg.sim.Simulator(device=cfg, heading_rad=heading, noise_sigma=args.noise,
                       quadrature_rad_s=10 * 7.292115e-5, feedthrough_re=0.02,
                       feedthrough_im=0.01, seed=args.seed) as sim, mmg.Gyrocompass(cfg) as g:
    for k, beta in enumerate(betas):
        sim.set_orientation(heading, beta)
        g.set_position(beta)
        for _ in range(per_position):
            g.feed(sim.generate(chunk))
            a = g.azimuth()
            t_hist.append(a.elapsed_s)
            az_hist.append(a.azimuth_deg)
            sig_hist.append(a.sigma_deg)
            states.append(a.state)
            for o in g.read_output():
                z_t.append(o.t_s)
                z_ux.append(-o.z_im)          # the paper's U_x
                z_pos.append(k)
    final = g.azimuth()

err = (final.azimuth_deg - args.heading + 180.0) % 360.0 - 180.0
print(final)
print("final: heading %.3f° ± %.3f° (truth %.3f°, error %+.3f°), %s after %.1f s"
      % (final.azimuth_deg, final.sigma_deg, args.heading, err, final.state.name, final.elapsed_s))

# %% plot
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
    print("matplotlib is not installed: skipping the plot")

if plt is not None:
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    est = [(t, a, s) for t, a, s, st in zip(t_hist, az_hist, sig_hist, states)
           if st != mmg.State.SETTLING and math.isfinite(a)]
    if est:
        t, a, s = zip(*est)
        ax1.plot(t, a, color="C0", label="estimate")
        ax1.fill_between(t, [x - y for x, y in zip(a, s)], [x + y for x, y in zip(a, s)],
                         color="C0", alpha=0.25, label="± 1σ")
    ax1.axhline(args.heading, color="k", ls="--", lw=1, label="truth")
    ax1.set_ylabel("heading, deg")
    ax1.set_title("libmmg %s: four-position gyrocompassing" % mmg.version())
    ax1.legend(loc="best")
    for k in range(len(betas)):
        pts = [(t, u) for t, u, p in zip(z_t, z_ux, z_pos) if p == k]
        if pts:
            tt, uu = zip(*pts)
            ax2.plot(tt, uu, lw=0.6, label="β = %d°" % round(math.degrees(betas[k])))
    ax2.set_xlabel("time, s")
    ax2.set_ylabel("U_x = −Im z, output units")
    ax2.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("wrote", args.out)
