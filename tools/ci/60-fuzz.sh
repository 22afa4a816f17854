#!/usr/bin/env bash
# libFuzzer: each target in fuzz/ for FUZZ_SECONDS (default 60) under
# ASan + UBSan (clang, build-fuzz), starting from the committed corpus.
# Writes "fuzz_<target> ok|fail" to build-fuzz/stage-results.txt and prints
# the time, executions and coverage of each run. A finding is saved as
# build-fuzz/fuzz/artifacts/<target>-crash-* (replay: build-fuzz/fuzz/fuzz_<target> FILE).
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${FUZZ_SECONDS:-60}
targets="config stream table"
command -v clang >/dev/null || { echo "clang not installed: fuzzing skipped"; exit 0; }
opts=(-Dfuzzing=true -Db_sanitize=address,undefined -Db_lundef=false -Dtests=false)
if [ -f build-fuzz/build.ninja ]; then meson setup --reconfigure build-fuzz "${opts[@]}" >/dev/null
else CC=clang CXX=clang++ meson setup build-fuzz "${opts[@]}" >/dev/null; fi
ninja -C build-fuzz $(for t in $targets; do printf 'fuzz/fuzz_%s ' "$t"; done)

results=build-fuzz/stage-results.txt
: > "$results"
art=build-fuzz/fuzz/artifacts
mkdir -p "$art"
# halt on the first finding of either sanitizer, leaks included
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_summary=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:print_summary=1
status=0
for t in $targets; do
  work=build-fuzz/fuzz/corpus-$t   # new inputs go here; the committed corpus is read only
  rm -rf "$work"
  mkdir -p "$work"
  log=build-fuzz/fuzz/fuzz_$t.log
  t0=$(date +%s.%N)
  rc=0
  # -max_total_time bounds the run; timeout(1) is the backstop should the
  # fuzzer itself hang (a slow input is reported by -timeout as a finding)
  timeout $((secs + 120)) build-fuzz/fuzz/fuzz_$t -max_total_time="$secs" -timeout=20 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$art/$t-" \
    "$work" fuzz/corpus/$t > "$log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -E '^#[0-9]+' "$log" | tail -1 | sed -n 's/.*\(cov: [0-9]*\).*\(ft: [0-9]*\).*\(corp: [^ ]*\).*/\1 \2 \3/p')
  printf 'fuzz_%s: %s s (limit %d s), %s executions, %s, exit %d\n' \
    "$t" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')" "$secs" "${execs:-?}" \
    "${cov:-?}" "$rc"
  if [ "$rc" -eq 0 ] && [ -n "$execs" ] && [ "$execs" -gt 0 ]; then
    echo "fuzz_$t ok" >> "$results"
  else
    echo "fuzz_$t fail" >> "$results"
    status=1
    grep -E 'invariant violated|runtime error|ERROR: |SUMMARY' "$log" | head -5 || true
    ls "$art"/"$t"-* 2>/dev/null | head -3 || true
    echo "(full log: $log)"
  fi
done
exit $status
