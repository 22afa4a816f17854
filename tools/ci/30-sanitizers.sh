#!/usr/bin/env bash
# The C test suites under ASan + UBSan (gcc, build-asan): halt on the first
# error of either sanitizer, leaks included (LeakSanitizer). UBSan is made
# fatal twice over: -fno-sanitize-recover=all at compile time, and the
# halt_on_error options of the default test setup (meson.build).
set -euo pipefail
cd "$(dirname "$0")/../.."
# the end-to-end streams of the plain build (tools/ci/10), if it made them;
# otherwise this build generates its own
streams=""
[ -f build/tests/short.stream ] && streams="$PWD/build/tests"
opts=(-Db_sanitize=address,undefined -Db_lundef=false -Dc_args=-fno-sanitize-recover=all
      -Dtest_streams="$streams")
rm -f build-asan/meson-logs/testlog.json
if [ -f build-asan/build.ninja ]; then meson setup --reconfigure build-asan "${opts[@]}" >/dev/null
else meson setup build-asan "${opts[@]}" >/dev/null; fi
ninja -C build-asan
# Every test of these suites except the install check: it links an
# uninstrumented program against the instrumented library, which ASan
# refuses to start ("ASan runtime does not come first"); it runs in the
# plain build (tools/ci/10). Selected by name from the introspection data,
# then the count is checked: `meson test` exits 0 when a selector matches
# nothing.
mapfile -t tests < <(meson introspect build-asan --tests | /usr/bin/python3 -c '
import json, sys
want = {"unit", "e2e", "abi", "sim", "robust", "fuzz", "threads", "tools", "python", "bindings"}
for t in json.load(sys.stdin):
    if want & set(s.split(":")[-1] for s in t["suite"]) and "install" not in t["name"]:
        print(t["name"])')
echo "sanitizer suite: ${#tests[@]} tests selected"
[ ${#tests[@]} -gt 0 ] || { echo "no tests selected"; exit 1; }
rc=0
meson test -C build-asan --print-errorlogs --num-processes 2 "${tests[@]}" || rc=$?
ran=$(grep -c '"name"' build-asan/meson-logs/testlog.json 2>/dev/null || echo 0)
echo "sanitizer suite: $ran of ${#tests[@]} tests run, meson test exit status $rc"
[ "$ran" -eq ${#tests[@]} ] || { echo "not every selected test ran"; exit 1; }
exit $rc
