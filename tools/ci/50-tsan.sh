#!/usr/bin/env bash
# ThreadSanitizer (clang, build-tsan): four threads, one handle each, feed
# concurrently and must match the serial run bit for bit; four readers
# share one handle; four threads run the libmmg-cal solvers
# (tests/robust/test_threads.c, suite 'threads'). Any reported race fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v clang >/dev/null || { echo "clang not installed: skipped"; exit 0; }
[ -f build/tests/short.stream ] || { echo "needs the streams of ./build (tools/ci/10)"; exit 1; }
opts=(-Db_sanitize=thread -Db_lundef=false -Dtest_streams="$PWD/build/tests")
rm -f build-tsan/meson-logs/testlog.json
if [ -f build-tsan/build.ninja ]; then meson setup --reconfigure build-tsan "${opts[@]}" >/dev/null
else CC=clang CXX=clang++ meson setup build-tsan "${opts[@]}" >/dev/null; fi
# only what the thread test needs (the libraries and the test program)
ninja -C build-tsan fuzz/test_threads
# halt at the first report; TSan's exit code 66 fails the test
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4"
rc=0
meson test -C build-tsan --no-rebuild --print-errorlogs --suite threads || rc=$?
ran=$(grep -c '"name"' build-tsan/meson-logs/testlog.json 2>/dev/null || true)
echo "tsan: $ran test(s) run, meson test exit status $rc"
[ "${ran:-0}" -gt 0 ] || { echo "no TSan test ran"; exit 1; }
# TSan reports without halting would still print a warning: treat as failure
if grep -q "WARNING: ThreadSanitizer" build-tsan/meson-logs/testlog.txt; then
  echo "ThreadSanitizer reported a race"
  exit 1
fi
exit $rc
