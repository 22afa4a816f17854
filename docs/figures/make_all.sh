#!/bin/sh
# Regenerate every picture of the documentation from a meson build tree.
#
#   docs/figures/make_all.sh BUILDDIR [OUTDIR] [--quick]
#
# BUILDDIR  a configured and built meson build directory (its lib/libmmg.so.0,
#           lib/cal/libmmg-cal.so.0 and, for figure 4, tools/mmg-sim and
#           tools/mmg-azimuth are used)
# OUTDIR    where the PNGs go (default: docs/figures, i.e. the committed ones)
# --quick   fewer Monte Carlo seeds and shorter runs (what the meson test
#           'documentation figures' uses); the pictures are rougher
#
# Pictures: sigma_vs_time.png (σψ against averaging time, MODEL, CENTER and
# the CRLB), feedthrough.png (heading error against feedthrough),
# circle.png (the demodulated circle z(t), ring against model), and
# figure4.png from figure4.py (the command-line tools' Figure 4) when that
# script is present. Each script also cross-checks its numbers and fails
# (exit 1) when they disagree with the model. Python: $PYTHON, default
# /usr/bin/python3 (Debian's numpy and matplotlib). Exit status: 0, 1 if a
# script failed, 77 if numpy or matplotlib is missing (nothing failed).
set -u

here=$(cd "$(dirname "$0")" && pwd)
py=${PYTHON:-/usr/bin/python3}
build=
out=
quick=
for a in "$@"; do
    case $a in
        --quick) quick=--quick ;;
        -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        -*) echo "make_all.sh: unknown option $a" >&2; exit 2 ;;
        *) if [ -z "$build" ]; then build=$a; elif [ -z "$out" ]; then out=$a;
           else echo "make_all.sh: too many arguments" >&2; exit 2; fi ;;
    esac
done
if [ -z "$build" ]; then
    echo "usage: make_all.sh BUILDDIR [OUTDIR] [--quick]" >&2
    exit 2
fi
build=$(cd "$build" && pwd) || exit 2
out=${out:-$here}
mkdir -p "$out" && out=$(cd "$out" && pwd) || exit 2

# matplotlib without a display and without writing to $HOME
export MPLBACKEND=Agg
tmpcfg=
if [ -z "${MPLCONFIGDIR:-}" ]; then
    tmpcfg=$(mktemp -d) && export MPLCONFIGDIR="$tmpcfg"
fi
export PYTHONDONTWRITEBYTECODE=1

failed=0
skipped=0
run() { # name, command...
    name=$1
    shift
    echo "== $name"
    "$@"
    rc=$?
    case $rc in
        0) ;;
        77) skipped=$((skipped + 1)) ;;
        *) echo "make_all.sh: $name failed (exit $rc)" >&2; failed=$((failed + 1)) ;;
    esac
}

for fig in sigma_vs_time feedthrough circle; do
    run "$fig.png" "$py" "$here/$fig.py" --build "$build" --out "$out/$fig.png" $quick
done
if [ -f "$here/figure4.py" ]; then
    if [ -x "$build/tools/mmg-sim" ] && [ -x "$build/tools/mmg-azimuth" ]; then
        run figure4.png "$py" "$here/figure4.py" --tools "$build/tools" --out "$out/figure4.png"
    else
        echo "make_all.sh: figure4.py needs $build/tools/mmg-sim and mmg-azimuth (ninja -C $build)" >&2
        failed=$((failed + 1))
    fi
fi

[ -n "$tmpcfg" ] && rm -rf "$tmpcfg"
if [ "$failed" -gt 0 ]; then
    exit 1
elif [ "$skipped" -gt 0 ]; then
    exit 77
fi
echo "make_all.sh: pictures written to $out"
exit 0
