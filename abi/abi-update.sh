#!/bin/sh
# Rewrite the ABI baselines from a -g build (ninja -C build abi-update).
#   abi-update.sh ABIDW HEADERS_DIR OUT_DIR LIBMMG.so LIBMMG-CAL.so
# Flags: no absolute paths in the XML (corpus path, compilation dir), short
# source locations, hash type ids (small diffs on regeneration), and only
# the types reachable from the public headers.
set -eu
abidw=$1 headers=$2 out=$3
shift 3
for lib in "$@"; do
  case $(basename "$lib") in
    libmmg-cal.so*) name=libmmg-cal ;;
    libmmg.so*) name=libmmg ;;
    *) echo "unknown library $lib"; exit 1 ;;
  esac
  readelf -S "$lib" | grep -q '\.debug_info' || { echo "$lib has no debug info"; exit 1; }
  "$abidw" --no-corpus-path --no-comp-dir-path --short-locs --type-id-style hash \
    --drop-private-types --headers-dir "$headers" --out-file "$out/$name.abi" "$lib"
  echo "wrote $out/$name.abi from $lib"
done
