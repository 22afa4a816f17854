#!/usr/bin/python3
"""The demodulated circle z(t) in the complex plane: simulation against the model.

The library's decimated, filtered outputs z (mmg_read_output through the
output ring, Python: Gyrocompass.read_output) for a simulated run of the
default profile (eq. 7, from rest, pickoff noise σ = 0.002 per sample, no
quadrature or feedthrough), against the exact steady state
z = D + B·e^{iΔt} of mmg_cal_steady (mmg.cal.steady), D and B being the DC
and beat gains times the Earth rate Φ̇y = −ω_E cos L sin ψ.

The ring divides z by the chain's complex gain at DC, H(0) (lib/core/stream.c,
ring_push), not at the beat frequency: its beat term is H(Δ)/H(0)·B·e^{iΔt}.
The chain (CIC3 then a Butterworth IIR) is reproduced here from
lib/dsp/chain.c and the model is drawn with that factor (|H(Δ)/H(0)| = 1
to 1e-5 at the default profile; its phase, about −7.6°, is the filter's
delay of ≈ 42 ms). The circle itself is therefore the same; only where on
it z sits at a given time moves. A least-squares fit of the ring outputs
of a noise-free run on {1, e^{iΔt}}, after the start-up transient, checks
both terms to 1e-4 (and that without the chain factor the beat is 7.6° off).

    /usr/bin/python3 docs/figures/circle.py [--build DIR] [--out PNG] [--quick]

Exit status 0, 1 if the ring disagrees with the model, 77 without
numpy/matplotlib.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _common as C  # noqa: E402

HEADINGS = (30.0, -30.0, 90.0)
COLOURS = {30.0: "#d62728", -30.0: "#2ca02c", 90.0: "#1f77b4"}
NOISE = 0.002
T_SETTLE = 2.0  # s: plotted lighter, and left out of the fit


def ring_run(mmg, np, cfg, psi, seconds, noise=NOISE):
    """Ring outputs (t, z) of one simulated run."""
    t, z = [], []
    with mmg.sim.Simulator(device=cfg, heading_rad=psi, noise_sigma=noise, seed=5) as sim, \
            mmg.Gyrocompass(cfg) as g:
        step = int(cfg.sample_rate_hz) // 10
        for _ in range(int(round(seconds * 10))):
            g.feed(sim.generate(step))
            o = g.read_output(as_array=True)
            t.append(o["t_s"])
            z.append(o["z_re"] + 1j * o["z_im"])
        if g.output_dropped:
            sys.exit("circle.py: the output ring overflowed")
    return np.concatenate(t), np.concatenate(z)


def main():
    ap = C.parser(__doc__, "circle.png")
    a = ap.parse_args()
    C.need_plotting()
    import numpy as np
    import matplotlib.pyplot as plt
    mmg = C.load(C.find_build(a.build))

    seconds = 6.0 if a.quick else 10.0
    cfg = mmg.Config(output_ring=4096)
    g = C.gains(mmg, cfg)
    delta = g["delta_hz"]
    w = 2.0 * math.pi * delta
    hratio = C.chain_response(cfg, delta) / C.chain_response(cfg, 0.0)
    weh = C.earth_horizontal(cfg)
    print("chain: decimation %d, Butterworth order %d, cutoff %g Hz; H(delta)/H(0) = %.6f %+.6fi "
          "(|.| = %.7f, %.3f deg, %.1f ms)"
          % (C.chain_design(cfg) + (hratio.real, hratio.imag, abs(hratio), math.degrees(np.angle(hratio)),
                                    -1e3 * np.angle(hratio) / w)))

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5.6), dpi=110, gridspec_kw={"width_ratios": [1.05, 1]})
    k = 1e3  # plot in 10^-3 output units
    ok = True
    phi = np.linspace(0, 2 * math.pi, 400)
    t_mark = seconds - 0.25
    for h in HEADINGS:
        psi = math.radians(h)
        rate = -weh * math.sin(psi)
        D, B = g["dc_rate"] * rate, g["beat_rate"] * rate
        for noise in (0.0, NOISE):
            t, z = ring_run(mmg, np, cfg, psi, seconds, noise)
            m = t >= (4.0 if noise == 0.0 else T_SETTLE)
            A = np.stack([np.ones(m.sum()), np.exp(1j * w * t[m])], axis=1)
            (d_fit, b_fit), *_ = np.linalg.lstsq(A, z[m], rcond=None)
            rd, rb = d_fit / D, b_fit / (hratio * B)
            print("psi %+5.0f deg, noise %g: D fit/model %.6f%+.6fi (|.-1| %.1e); B fit/(H(delta)/H(0) "
                  "model) %.6f%+.6fi (|.-1| %.1e); B fit/model without the chain factor %.5f%+.5fi"
                  % (h, noise, rd.real, rd.imag, abs(rd - 1), rb.real, rb.imag, abs(rb - 1),
                     (b_fit / B).real, (b_fit / B).imag))
            if noise == 0.0 and (abs(rd - 1) > 1e-4 or abs(rb - 1) > 1e-4):
                print("FAIL: the noise-free ring's z differs from the model by more than 1e-4")
                ok = False
        m = t >= T_SETTLE
        col = COLOURS[h]
        early = ~m
        ax.plot(z[early].real * k, z[early].imag * k, ".", ms=1.0, color=col, alpha=0.25)
        ax.plot(z[m][::3].real * k, z[m][::3].imag * k, ".", ms=1.2, color=col, alpha=0.6)
        ax.plot([], [], "o", ms=4, color=col, label="ψ = %+.0f°: ring outputs z (t ≥ %g s)" % (h, T_SETTLE))
        circ = D + hratio * B * np.exp(1j * phi)
        ax.plot(circ.real * k, circ.imag * k, color="k", lw=0.9, ls="--")
        ax.plot(D.real * k, D.imag * k, "+", color="k", ms=8)
        i = int(np.argmin(np.abs(t - t_mark)))
        zm0 = D + B * np.exp(1j * w * t[i])
        zm1 = D + hratio * B * np.exp(1j * w * t[i])
        ax.plot(z[i].real * k, z[i].imag * k, "o", color=col, ms=7, mec="k")
        ax.plot(zm1.real * k, zm1.imag * k, "D", mfc="none", mec="k", ms=9)
        ax.plot(zm0.real * k, zm0.imag * k, "s", mfc="none", mec="0.5", ms=7)
        if h == HEADINGS[0]:
            right = (t, z, D, B)
    ax.plot([], [], color="k", lw=0.9, ls="--", label="model D + B·e^{iΔt} (mmg_cal_steady), + its centre D")
    ax.plot([], [], "o", color="w", mec="k", ms=7, label="ring z at t = %.2f s" % t_mark)
    ax.plot([], [], "D", mfc="none", mec="k", ms=8, label="model at that t, beat × H(Δ)/H(0)")
    ax.plot([], [], "s", mfc="none", mec="0.5", ms=7, label="model at that t, no chain factor (%.1f° ahead)"
            % -math.degrees(np.angle(hratio)))
    ax.plot(0, 0, "x", color="0.4", ms=6)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("Re z, 10⁻³ output units")
    ax.set_ylabel("Im z = −U_x, 10⁻³ output units")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", framealpha=0.9)
    ax.set_title("z in the complex plane: a circle traced at Δ = %g Hz about D\n"
                 "(faint: the start-up spiral from z = 0, t < %g s)" % (delta, T_SETTLE), fontsize=9)

    t, z, D, B = right
    zm = D + hratio * B * np.exp(1j * w * t)
    bx.plot(t, z.real * k, color="#d62728", lw=0.8, label="Re z (ring)")
    bx.plot(t, z.imag * k, color="#9467bd", lw=0.8, label="Im z (ring)")
    bx.plot(t, zm.real * k, color="k", lw=0.9, ls="--", label="model, beat × H(Δ)/H(0)")
    bx.plot(t, zm.imag * k, color="k", lw=0.9, ls="--")
    bx.set_xlim(0, seconds)
    bx.set_xlabel("t, s")
    bx.set_ylabel("10⁻³ output units")
    bx.grid(True, alpha=0.3)
    bx.legend(fontsize=7.5, loc="lower right", framealpha=0.9)
    bx.set_title("ψ = %+.0f°: the components against time (from rest: the plant's\n"
                 "Floquet transient, then the steady state)" % HEADINGS[0], fontsize=9)
    fig.suptitle("Demodulated output of the default profile: libmmg's output ring against the exact "
                 "steady state (σ = %g per sample, no quadrature or feedthrough)" % NOISE, fontsize=10)
    C.footer(fig, "libmmg-cal simulator → libmmg output ring (Python binding); model from mmg_cal_steady "
                  "(docs/figures/circle.py)")
    fig.tight_layout(rect=(0, 0.015, 1, 1))
    fig.savefig(a.out)
    print("circle.py: wrote %s" % a.out)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
