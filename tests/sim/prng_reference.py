#!/usr/bin/python3
"""Independent reference of the simulator's random numbers (lib/sim/rng.c),
written from the published algorithms with the Python standard library only:
SplitMix64 seeding, xoshiro256++, and the 256-layer ziggurat with its own
exp/log. Python floats are IEEE doubles with correctly rounded +, -, *, /, so
the same operations give the same bits as the C code.

The ziggurat tables are read from lib/sim/rng_tables.h (they are constants,
themselves reproducible with lib/sim/gen_ziggurat.py --check).

Prints the C initializers pasted into tests/sim/test_rng.c:
    /usr/bin/python3 tests/sim/prng_reference.py lib/sim/rng_tables.h
"""
import re
import sys

M64 = (1 << 64) - 1


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & M64
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return state, z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & M64


class Xoshiro256pp:
    def __init__(self, seed, stream):
        x = seed & M64
        for _ in range(4 * stream):
            x, _ = splitmix64(x)
        self.s = []
        for _ in range(4):
            x, z = splitmix64(x)
            self.s.append(z)

    def next(self):
        s = self.s
        result = (rotl((s[0] + s[3]) & M64, 23) + s[0]) & M64
        t = (s[1] << 17) & M64
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result


def read_tables(path):
    text = open(path, encoding="utf-8").read()

    def array(name):
        body = re.search(name + r"\[\d+\] = \{(.*?)\};", text, re.S).group(1)
        return body

    w = [float.fromhex(v) for v in re.findall(r"(-?0x[0-9a-fA-F.]+p[-+]\d+)", array("mmg_sim_zig_w"))]
    k = [int(v) for v in re.findall(r"UINT64_C\((\d+)\)", array("mmg_sim_zig_k"))]
    f = [float.fromhex(v) for v in re.findall(r"(-?0x[0-9a-fA-F.]+p[-+]\d+)", array("mmg_sim_zig_f"))]
    ec = [float.fromhex(v) for v in re.findall(r"(-?0x[0-9a-fA-F.]+p[-+]\d+)", array("mmg_sim_exp_c"))]
    lc = [float.fromhex(v) for v in re.findall(r"(-?0x[0-9a-fA-F.]+p[-+]\d+)", array("mmg_sim_log_c"))]
    r = float.fromhex(re.search(r"#define MMG_SIM_ZIG_R (\S+)", text).group(1))
    assert len(w) == 256 and len(k) == 256 and len(f) == 257 and len(ec) == 15 and len(lc) == 12
    return r, w, k, f, ec, lc


LN2_HI = float.fromhex("0x1.62e42feep-1")
LN2_LO = float.fromhex("0x1.a39ef35793c76p-33")
INV_LN2 = float.fromhex("0x1.71547652b82fep+0")
SQRT_HALF = float.fromhex("0x1.6a09e667f3bcdp-1")


class Normal:
    def __init__(self, tables, gen):
        self.r, self.w, self.k, self.f, self.ec, self.lc = tables
        self.g = gen

    def exp_neg(self, t):
        k = int(t * INV_LN2 - 0.5)  # truncation towards zero, like the C cast
        kd = float(k)
        u = (t - kd * LN2_HI) - kd * LN2_LO
        p = self.ec[14]
        for i in range(13, -1, -1):
            p = p * u + self.ec[i]
        for _ in range(k, 0):
            p *= 0.5
        return p

    def log_u53(self, m):
        bl = m.bit_length()
        f = float(m << (64 - bl)) * 2.0 ** -64
        e = bl - 53
        if f < SQRT_HALF:
            f *= 2.0
            e -= 1
        s = (f - 1.0) / (f + 1.0)
        s2 = s * s
        p = self.lc[11]
        for i in range(10, -1, -1):
            p = p * s2 + self.lc[i]
        ed = float(e)
        return ed * LN2_HI + (2.0 * s * p + ed * LN2_LO)

    def tail(self):
        while True:
            x = -self.log_u53((self.g.next() >> 11) + 1) / self.r
            y = -self.log_u53((self.g.next() >> 11) + 1)
            if y + y >= x * x:
                return self.r + x

    def __call__(self):
        while True:
            u = self.g.next()
            i = u & 0xFF
            neg = (u >> 8) & 1
            j = u >> 11
            x = float(j) * self.w[i]
            if j < self.k[i]:
                return -x if neg else x
            if i == 0:
                x = self.tail()
                return -x if neg else x
            v = float(self.g.next() >> 11) * 2.0 ** -53
            y = self.f[i] + v * (self.f[i + 1] - self.f[i])
            if y < self.exp_neg(-0.5 * x * x):
                return -x if neg else x


def main(argv):
    tables = read_tables(argv[1] if len(argv) > 1 else "lib/sim/rng_tables.h")
    out = []
    # integer outputs
    for seed, stream in ((1, 0), (0, 0), (0xDEADBEEFCAFEF00D, 2)):
        g = Xoshiro256pp(seed, stream)
        vals = [g.next() for _ in range(6)]
        out.append("/* xoshiro256++ seed 0x%x stream %d */" % (seed, stream))
        out.append("{" + ", ".join("UINT64_C(0x%016x)" % v for v in vals) + "},")
    # normals: the first ones, and ones that exercise the wedge and the tail
    n = Normal(tables, Xoshiro256pp(1, 0))
    first = [n() for _ in range(8)]
    out.append("/* normals, seed 1 stream 0, draws 0..7 */")
    out.append("{" + ", ".join(v.hex() for v in first) + "},")
    n = Normal(tables, Xoshiro256pp(42, 1))
    vals = [n() for _ in range(200000)]
    tails = [(i, v) for i, v in enumerate(vals) if abs(v) > tables[0]][:4]
    out.append("/* seed 42 stream 1: draws beyond r (tail) as (index, value) */")
    out.append("{" + ", ".join("{%d, %s}" % (i, v.hex()) for i, v in tails) + "},")
    s = sum(vals)
    out.append("/* seed 42 stream 1: sum of draws 0..199999 */")
    out.append(s.hex())
    out.append("/* seed 42 stream 1: draw 199999 */")
    out.append(vals[-1].hex())
    # the helpers
    ex = [-6.5, -3.25, -1.0, -0.34, -1e-3, 0.0]
    out.append("/* exp_neg at " + ", ".join(repr(t) for t in ex) + " */")
    out.append("{" + ", ".join(n.exp_neg(t).hex() for t in ex) + "},")
    lm = [1, 2, 3, 1 << 20, (1 << 52) + 12345, (1 << 53) - 1, 1 << 53]
    out.append("/* log_u53 at " + ", ".join(str(m) for m in lm) + " */")
    out.append("{" + ", ".join(n.log_u53(m).hex() for m in lm) + "},")
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv)
