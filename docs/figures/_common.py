"""Shared helpers of the documentation figures (docs/figures/*.py).

- find_build() / load(): point the Python binding (bindings/python, ctypes)
  at a build tree's libmmg and libmmg-cal and import it;
- gains(): the exact steady-state gains of the measurement model from
  mmg_cal_steady (mmg.cal.steady) in output units per rad/s of rate;
- crlb_*(): the Cramér–Rao bounds of docs/theory.md section 8;
- chain_response(): the runtime's decimating low-pass chain (CIC3 then
  Butterworth), reproduced from lib/dsp/chain.c and lib/dsp/biquad.c, to
  compare the output ring's z (divided by the chain gain at DC) with the
  model at the beat frequency.

Figures are plotted with Debian's matplotlib and numpy (/usr/bin/python3).
Scripts exit with status 77 (meson: skipped) when either is missing.
"""
import cmath
import glob
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

#: Earth rate, rad/s (lib/model/geometry.h)
W_E = 7.2921150e-5
DEG = 180.0 / math.pi
SKIP = 77


def need_plotting():
    """numpy and matplotlib (Agg), or exit 77 (skipped)."""
    try:
        import numpy  # noqa: F401
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401
    except ImportError as e:
        print("%s: %s (apt-get install python3-numpy python3-matplotlib): skipped"
              % (os.path.basename(sys.argv[0]), e))
        sys.exit(SKIP)


def find_build(arg):
    """The build directory: the argument, $MMG_BUILD_DIR, or the newest build*/ with libmmg-cal."""
    if arg:
        return os.path.abspath(arg)
    if os.environ.get("MMG_BUILD_DIR"):
        return os.path.abspath(os.environ["MMG_BUILD_DIR"])
    cands = [d for d in glob.glob(os.path.join(ROOT, "build*"))
             if os.path.exists(os.path.join(d, "lib", "cal", "libmmg-cal.so.0"))]
    if not cands:
        sys.exit("no build with libmmg-cal found: meson setup build && ninja -C build, or --build DIR")
    return max(cands, key=lambda d: os.path.getmtime(os.path.join(d, "lib", "cal", "libmmg-cal.so.0")))


def load(build):
    """Import the binding against this build's libraries; returns the mmg module."""
    lib = os.path.join(build, "lib", "libmmg.so.0")
    cal = os.path.join(build, "lib", "cal", "libmmg-cal.so.0")
    for p in (lib, cal):
        if not os.path.exists(p):
            sys.exit("%s not found: build the libraries first (ninja -C %s)" % (p, build))
    os.environ["MMG_LIBRARY"] = lib  # the build asked for, whatever the environment says
    os.environ["MMG_CAL_LIBRARY"] = cal
    sys.path.insert(0, os.path.join(ROOT, "bindings", "python"))
    import mmg
    import mmg.cal  # noqa: F401
    import mmg.sim  # noqa: F401
    return mmg


def earth_horizontal(cfg):
    """ω_E·cos L, rad/s: the amplitude of the sense-axis Earth rate."""
    return W_E * math.cos(cfg.latitude_rad)


def gains(mmg, cfg):
    """Exact gains of the demodulated output z = D + B·e^{iΔt}, output units per rad/s.

    Returns a dict: dc_rate, beat_rate (∂D/∂Φ̇y, ∂B/∂Φ̇y), dc_quad, beat_quad
    (per rad/s of rate-equivalent quadrature), delta_hz (pump − 2·drive),
    and the raw mmg.cal.Response.
    """
    r = mmg.cal.steady(cfg)
    k = r.forcing_per_rate
    return {"dc_rate": k * r.dc_r, "beat_rate": k * r.beat_r,
            "dc_quad": k * r.dc_q, "beat_quad": k * r.beat_q,
            "delta_hz": cfg.pump_freq_hz - 2.0 * cfg.drive_freq_hz, "response": r}


def rate_var_bias_rejecting(g, sigma, n):
    """var(Φ̇y) ≥ 4σ²/(2N|g_beat|²) = 2σ²/(N|g_beat|²): feedthrough unknown (MODEL)."""
    return 2.0 * sigma ** 2 / (n * abs(g["beat_rate"]) ** 2)


def rate_var_feedthrough_known(g, sigma, n):
    """var(Φ̇y) ≥ 2σ²/(N(|g_beat|² + |g_dc|²)): feedthrough known (or zero and assumed so)."""
    return 2.0 * sigma ** 2 / (n * (abs(g["beat_rate"]) ** 2 + abs(g["dc_rate"]) ** 2))


def rate_var_dc_only(g, sigma, n):
    """var(Φ̇y) of a rate taken from the DC term alone (CENTER with a free beat): 2σ²/(N|g_dc|²)."""
    return 2.0 * sigma ** 2 / (n * abs(g["dc_rate"]) ** 2)


def heading_sigma(rate_var, cfg, heading_rad):
    """σ of ψ from var(Φ̇y) on a level base: Φ̇y = −ω_E cos L sin ψ."""
    return math.sqrt(rate_var) / (earth_horizontal(cfg) * abs(math.cos(heading_rad)))


def fisher_brute_force(np, cfg, g, sigma, heading_rad, seconds, known_feedthrough=False,
                       chunk=1 << 20):
    """σψ of the CRLB by summing the Fisher information sample by sample.

    Model: s_n = Re(z(t_n)·e^{i(Ω t_n + φ_d)}) + w_n with z = D + B·e^{iΔt},
    D = g_dc,rate·Φ̇y + g_dc,quad·q + b_f, B = g_beat,rate·Φ̇y + g_beat,quad·q,
    Φ̇y = −ω_E cos L sin ψ; parameters (ψ, q, Re b_f, Im b_f), or (ψ, q) when
    the feedthrough is known. Returns σψ in rad.
    """
    fs = cfg.sample_rate_hz
    n_total = int(round(seconds * fs))
    w_drive = 2.0 * math.pi * cfg.drive_freq_hz
    w_beat = 2.0 * math.pi * g["delta_hz"]
    drate = -earth_horizontal(cfg) * math.cos(heading_rad)  # ∂Φ̇y/∂ψ
    cols = [(g["dc_rate"] * drate, g["beat_rate"] * drate), (g["dc_quad"], g["beat_quad"])]
    if not known_feedthrough:
        cols += [(1.0 + 0j, 0j), (1j, 0j)]
    p = len(cols)
    J = np.zeros((p, p))
    for start in range(0, n_total, chunk):
        t = np.arange(start, min(n_total, start + chunk), dtype=np.float64) / fs
        carrier = np.exp(1j * (w_drive * t + cfg.drive_phase_rad))
        beat = np.exp(1j * w_beat * t)
        d = np.stack([np.real((c0 + c1 * beat) * carrier) for c0, c1 in cols])
        J += d @ d.T
    J /= sigma ** 2
    return math.sqrt(np.linalg.inv(J)[0, 0])


# -- the runtime's low-pass chain (lib/dsp/chain.c, biquad.c, frontend.c) ----------

def chain_design(cfg):
    """(decimation N, Butterworth order, cutoff Hz) as mmg_chain_design picks them."""
    fs, fd = cfg.sample_rate_hz, cfg.drive_freq_hz
    delta = cfg.pump_freq_hz - 2.0 * fd
    fc = cfg.filter_cutoff_hz if cfg.filter_cutoff_hz > 0 else min(20.0 * abs(delta), fd / 8.0)
    order = cfg.filter_order if cfg.filter_order > 0 else 4
    if cfg.decimation > 0:
        n = cfg.decimation
    else:
        n = int(min(4096.0, max(1.0, math.floor(fs / max(2000.0, 40.0 * fc) + 0.5))))
        while n > 1 and fs / n < 40.0 * fc:
            n -= 1
    return n, order, fc


def chain_response(cfg, f):
    """Complex gain of the runtime chain (CIC3 ∘ Butterworth) at baseband frequency f, Hz."""
    n, order, fc = chain_design(cfg)
    fs = cfg.sample_rate_hz
    fdec = fs / n
    w = 2.0 * math.pi * f / fs
    if abs(math.sin(0.5 * w)) < 1e-300:
        cic = 1.0 + 0j
    else:
        r = cmath.exp(-0.5j * w * (n - 1)) * (math.sin(0.5 * w * n) / (n * math.sin(0.5 * w)))
        cic = r ** 3
    K = math.tan(math.pi * fc / fdec)
    wd = 2.0 * math.pi * f / fdec
    z1, z2 = cmath.exp(-1j * wd), cmath.exp(-2j * wd)
    h = 1.0 + 0j
    for k in range(order // 2):
        theta = math.pi * (2 * k + 1) / (2.0 * order)
        inv_q = 2.0 * math.sin(theta)
        norm = 1.0 / (1.0 + K * inv_q + K * K)
        b0 = K * K * norm
        a1 = 2.0 * (K * K - 1.0) * norm
        a2 = (1.0 - K * inv_q + K * K) * norm
        h *= (b0 + 2.0 * b0 * z1 + b0 * z2) / (1.0 + a1 * z1 + a2 * z2)
    return cic * h


def footer(fig, text):
    """Small provenance line at the bottom right of a figure."""
    fig.text(0.99, 0.005, text, ha="right", va="bottom", fontsize=7, color="0.4")


def parser(doc, default_png):
    """The command line every figure script shares."""
    import argparse
    ap = argparse.ArgumentParser(description=doc.strip().split("\n")[0])
    ap.add_argument("--build", help="meson build directory (default: $MMG_BUILD_DIR, "
                    "else the newest build*/ of this checkout with libmmg-cal)")
    ap.add_argument("--out", default=os.path.join(HERE, default_png), help="PNG to write")
    ap.add_argument("--quick", action="store_true",
                    help="fewer seeds and shorter runs (the meson test); the picture is rougher")
    return ap
