#!/usr/bin/env bash
# The C test programs under valgrind memcheck: any memory error, and any
# leak (definite, indirect or possible), fails the test (exit 99).
# Uses the plain build of tools/ci/10 read-only (--no-rebuild: nothing in
# ./build is rebuilt). Results go to build/meson-logs/memcheck-valgrind.json
# (meson appends the wrapper's name to --logbase), which tools/ci/count.py
# counts separately from testlog.json.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v valgrind >/dev/null || { echo "valgrind not installed: skipped"; exit 0; }
[ -f build/build.ninja ] || { echo "no ./build: run tools/ci/10-build-test.sh first"; exit 1; }
rm -f build/meson-logs/memcheck*.json
# Compiled test programs of these suites (scripts such as the nm check are
# not memory-checked: valgrind would check /bin/sh). Selected by name from
# the introspection data and counted afterwards, because `meson test`
# exits 0 when a selector matches nothing.
mapfile -t tests < <(meson introspect build --tests | /usr/bin/python3 -c '
import json, os, sys
want = {"unit", "e2e", "sim", "robust", "fuzz", "threads"}
build = os.path.realpath("build")
for t in json.load(sys.stdin):
    suites = set(s.split(":")[-1] for s in t["suite"])
    if want & suites and os.path.realpath(t["cmd"][0]).startswith(build + os.sep):
        print(t["name"])')
echo "memcheck: ${#tests[@]} test programs selected"
[ ${#tests[@]} -gt 0 ] || { echo "no tests selected"; exit 1; }
rc=0
meson test -C build --no-rebuild --print-errorlogs --num-processes 2 "${tests[@]}" \
  --logbase memcheck --timeout-multiplier 20 \
  --wrap="valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible --show-leak-kinds=definite,indirect,possible --track-origins=yes -q" || rc=$?
ran=$(cat build/meson-logs/memcheck*.json 2>/dev/null | grep -c "\"name\"" || true)
echo "memcheck: $ran of ${#tests[@]} test programs run, meson test exit status $rc"
[ "$ran" -eq ${#tests[@]} ] || { echo "not every selected test ran"; exit 1; }
exit $rc
