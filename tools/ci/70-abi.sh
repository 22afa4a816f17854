#!/usr/bin/env bash
# ABI against the committed baselines (abi/*.abi), for every -g build of
# this run: the gcc build (also a meson test, suite 'abi', in tools/ci/10)
# and the clang build of tools/ci/20, so the baseline is checked to be
# compiler-independent. abi/abi-check.sh fails on any abidiff status but
# additions (--no-added-syms), and on a library without debug info.
# Results: build-abi/stage-results.txt ("abi_<lib>_<build> ok|fail").
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v abidiff >/dev/null || { echo "abigail-tools not installed: skipped"; exit 0; }
mkdir -p build-abi
results=build-abi/stage-results.txt
: > "$results"
status=0 checked=0
for b in build build-clang; do
  [ -f "$b/build.ninja" ] || { echo "$b: not built, skipped"; continue; }
  for lib in libmmg libmmg-cal; do
    # the real file (libmmg.so.X.Y.Z; the shorter names are symlinks)
    dir=lib
    [ $lib = libmmg-cal ] && dir=lib/cal
    so=$(find "$b/$dir" -maxdepth 1 -type f -name "$lib.so.*" 2>/dev/null | head -n 1)
    if [ -z "$so" ]; then
      if [ "$b" = build ]; then
        echo "$b: $lib.so missing"
        echo "abi_${lib}_${b} fail" >> "$results"
        status=1
      else # its own stage (tools/ci/20) has already failed
        echo "$b: $lib.so not built, not checked"
      fi
      continue
    fi
    if sh abi/abi-check.sh abidiff readelf "abi/$lib.abi" "$so" include; then
      echo "abi_${lib}_${b} ok" >> "$results"
    else
      echo "abi_${lib}_${b} fail" >> "$results"
      status=1
    fi
    checked=$((checked + 1))
  done
done
[ $checked -gt 0 ] || { echo "no build to check"; exit 1; }
exit $status
