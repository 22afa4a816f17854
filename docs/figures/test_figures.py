#!/usr/bin/python3
"""The meson test 'documentation figures': regenerate every picture into a
temporary directory (make_all.sh --quick) and check that each PNG is there.

    test_figures.py BUILDDIR

Exit status 0, 1 (a script failed, or a picture is missing or not a PNG),
77 (skipped: numpy or matplotlib is not installed).
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    build = sys.argv[1]
    try:
        import numpy  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError as e:
        print("SKIP: %s" % e)
        return 77
    expected = ["sigma_vs_time.png", "feedthrough.png", "circle.png"]
    if os.path.exists(os.path.join(HERE, "figure4.py")):
        expected.append("figure4.png")
    with tempfile.TemporaryDirectory(prefix="mmg-figures-") as out:
        env = dict(os.environ, PYTHON=sys.executable, MPLCONFIGDIR=os.path.join(out, "mplconfig"))
        r = subprocess.run(["sh", os.path.join(HERE, "make_all.sh"), build, out, "--quick"], env=env)
        if r.returncode == 77:
            print("SKIP: make_all.sh skipped (numpy or matplotlib missing)")
            return 77
        bad = []
        for name in expected:
            p = os.path.join(out, name)
            if not os.path.exists(p):
                bad.append("%s: not produced" % name)
                continue
            with open(p, "rb") as f:
                head = f.read(8)
            size = os.path.getsize(p)
            if head != b"\x89PNG\r\n\x1a\n" or size < 10000:
                bad.append("%s: not a PNG picture (%d bytes)" % (name, size))
            else:
                print("ok %s (%d bytes)" % (name, size))
        for b in bad:
            print("FAIL", b)
        if r.returncode != 0:
            print("FAIL: make_all.sh exited with %d" % r.returncode)
        return 1 if bad or r.returncode != 0 else 0


if __name__ == "__main__":
    sys.exit(main())
