#!/bin/sh
# ABI check of a built shared library against the committed baseline.
#   abi-check.sh ABIDIFF READELF BASELINE.abi LIB.so HEADERS_DIR
# Fails on ANY non-zero abidiff status (bit 4 "ABI change" included: an
# inserted struct field is only 4, not 8) except additions, which
# --no-added-syms filters: new functions go into a new symbol-version node
# (lib/libmmg.map) and pass. abidiff silently passes when the library has
# no debug info, so a library without .debug_info is a failure here, not a
# pass.
set -u
abidiff=$1 readelf=$2 baseline=$3 lib=$4 headers=$5
[ -f "$baseline" ] || { echo "no baseline $baseline (run: ninja -C <build> abi-update)"; exit 1; }
if ! "$readelf" -S "$lib" | grep -q '\.debug_info'; then
  echo "$lib has no debug info: abidiff would compare nothing (build with -g)"
  exit 1
fi
"$abidiff" --no-added-syms --drop-private-types --headers-dir2 "$headers" "$baseline" "$lib"
rc=$?
if [ $rc -ne 0 ]; then
  echo "abidiff exit status $rc (1 error, 2 usage, 4 ABI change, 8 incompatible change)"
  echo "An intended change needs a SONAME bump and a new baseline: ninja -C <build> abi-update"
  exit 1
fi
echo "ok: $(basename "$lib") matches $(basename "$baseline")"
