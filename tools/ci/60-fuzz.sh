#!/usr/bin/env bash
# libFuzzer: each target in fuzz/ for FUZZ_SECONDS (default 60) under
# ASan + UBSan (clang, build-fuzz), starting from the committed corpus.
# Writes "fuzz_<target> ok|fail" to build-fuzz/stage-results.txt and prints
# the time, executions and coverage of each run. A finding is saved as
# build-fuzz/fuzz/artifacts/<target>-crash-* (replay: build-fuzz/fuzz/fuzz_<target> FILE).
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${FUZZ_SECONDS:-60}
command -v clang >/dev/null || { echo "clang not installed: fuzzing skipped"; exit 0; }
opts=(-Dfuzzing=true -Db_sanitize=address,undefined -Db_lundef=false -Dtests=false)
if [ -f build-fuzz/build.ninja ]; then meson setup --reconfigure build-fuzz "${opts[@]}" >/dev/null
else CC=clang CXX=clang++ meson setup build-fuzz "${opts[@]}" >/dev/null; fi
# every target fuzz/meson.build defines (sidecar: when the tools are built)
targets=""
for t in config stream table sidecar; do
  ninja -C build-fuzz -t query fuzz/fuzz_$t >/dev/null 2>&1 && targets="$targets $t"
done
echo "fuzz targets:$targets"
ninja -C build-fuzz $(for t in $targets; do printf 'fuzz/fuzz_%s ' "$t"; done) > build-fuzz/ninja.log 2>&1 ||
  { tail -30 build-fuzz/ninja.log; exit 1; }

results=build-fuzz/stage-results.txt
: > "$results"
art=build-fuzz/fuzz/artifacts
mkdir -p "$art"
# halt on the first finding of either sanitizer, leaks included
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_summary=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:print_summary=1
# one fuzzer per core, FUZZ_JOBS at a time (default 2: this machine's
# cores); each still gets its full FUZZ_SECONDS
jobs=${FUZZ_JOBS:-2}
fuzz_one() { # fuzz_one TARGET: runs it, writes build-fuzz/fuzz/fuzz_TARGET.{log,rc,time}
  local t=$1 work=build-fuzz/fuzz/corpus-$1 log=build-fuzz/fuzz/fuzz_$1.log t0 rc=0
  rm -rf "$work"   # new inputs go here; the committed corpus is only read
  mkdir -p "$work"
  t0=$(date +%s.%N)
  # -max_total_time bounds the run; timeout(1) is the backstop should the
  # fuzzer itself hang. -timeout=60: one input running longer is a finding
  # (the slowest legitimate ones, configurations whose filter needs 2e7
  # impulse-response steps to design, take ~15 s under ASan)
  timeout $((secs + 180)) build-fuzz/fuzz/fuzz_$t -max_total_time="$secs" -timeout=60 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$art/$t-" \
    "$work" fuzz/corpus/$t > "$log" 2>&1 || rc=$?
  awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }' > "${log%.log}.time"
  echo $rc > "${log%.log}.rc"
}
set -- $targets
while [ $# -gt 0 ]; do
  pids=()
  for _ in $(seq 1 "$jobs"); do
    [ $# -gt 0 ] || break
    fuzz_one "$1" &
    pids+=($!)
    shift
  done
  wait "${pids[@]}" || true
done
status=0
for t in $targets; do
  log=build-fuzz/fuzz/fuzz_$t.log
  rc=$(cat "${log%.log}.rc" 2>/dev/null || echo 99)
  # (|| true: a run that died early has no such lines, and pipefail + -e
  # must not end the stage before its results are written)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" 2>/dev/null | tail -1 || true)
  cov=$(grep -E '^#[0-9]+' "$log" 2>/dev/null | tail -1 |
        sed -n 's/.*\(cov: [0-9]*\).*\(ft: [0-9]*\).*\(corp: [^ ]*\).*/\1 \2 \3/p' || true)
  printf 'fuzz_%s: %s s (limit %d s), %s executions, %s, exit %d\n' \
    "$t" "$(cat "${log%.log}.time" 2>/dev/null)" "$secs" "${execs:-?}" "${cov:-?}" "$rc"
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
