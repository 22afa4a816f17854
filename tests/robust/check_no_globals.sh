#!/bin/sh
# No global mutable state in lib/ (mmg.h: "the library has no global mutable
# state"; DESIGN section 4). Every object file of the given archives must
# define no writable data: nm types b/B (.bss, .tbss), d/D (.data, .tdata),
# g/G and s/S (small data), c/C (common) and v/V (weak objects). Function-
# local `static` variables show up too (as b/d with a mangled suffix), and
# so do thread-locals. Read-only tables (r/R) are fine.
#   check_no_globals.sh NM ARCHIVE...
set -eu
nm=$1
shift
status=0
objects=0
for a in "$@"; do
  [ -f "$a" ] || { echo "missing archive: $a"; exit 1; }
  n=$("$nm" -A "$a" 2>/dev/null | sed 's/:[^:]*$//' | sort -u | wc -l)
  objects=$((objects + n))
  bad=$("$nm" -A --defined-only "$a" | awk '{t = $(NF-1)} t ~ /^[bBdDgGsScCvV]$/ {print}')
  if [ -n "$bad" ]; then
    echo "writable data defined in $a:"
    echo "$bad"
    status=1
  fi
done
# a vacuous pass (no objects found) is a failure
[ "$objects" -gt 0 ] || { echo "no object files found in $*"; exit 1; }
[ $status = 0 ] && echo "ok: no writable data symbols in $objects objects of $*"
exit $status
