#!/bin/sh
# Exported dynamic symbols of a library are exactly the global names of its
# version script (and nothing but the given prefix). Usage:
#   check_symbols.sh LIB.so MAPFILE PREFIX...
set -eu
lib=$1 map=$2
shift 2
# every defined dynamic symbol kind: code, data, weak (W, V), IFUNC (i), unique (u)
exported=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRWVGSiu]$/ {print $3}' | sed 's/@.*//' | sort -u)
status=0
for s in $exported; do
  ok=0
  for p in "$@"; do
    case $s in "$p"*) ok=1 ;; esac
  done
  [ $ok = 1 ] || { echo "exported symbol without an allowed prefix: $s"; status=1; }
done
# names listed in the map (globs like mmg_cal_* are prefixes)
listed=$(sed -n '/global:/,/local:/p' "$map" | tr -d ' \t;' | grep -v -e 'global:' -e 'local:' -e '^$' -e '^/\*' | sort -u)
for l in $listed; do
  case $l in
    *\*) pre=${l%\*}; echo "$exported" | grep -q "^$pre" || { echo "no symbol matches $l"; status=1; } ;;
    *) echo "$exported" | grep -qx "$l" || { echo "listed in the map but not exported: $l"; status=1; } ;;
  esac
done
for s in $exported; do
  found=0
  for l in $listed; do
    case $l in
      *\*) case $s in "${l%\*}"*) found=1 ;; esac ;;
      *) [ "$s" = "$l" ] && found=1 ;;
    esac
  done
  [ $found = 1 ] || { echo "exported but not in the map: $s"; status=1; }
done
n=$(echo "$exported" | wc -w)
[ $status = 0 ] && echo "ok: $n symbols of $lib match $map"
exit $status
