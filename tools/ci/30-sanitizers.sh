#!/usr/bin/env bash
# The C test suites under ASan + UBSan (halt on the first error).
set -euo pipefail
cd "$(dirname "$0")/../.."
rm -f build-asan/meson-logs/testlog.json
if [ -f build-asan/build.ninja ]; then
  meson setup --reconfigure build-asan -Db_sanitize=address,undefined -Dtest_streams="$PWD/build/tests" >/dev/null
else
  meson setup build-asan -Db_sanitize=address,undefined -Db_lundef=false -Dtest_streams="$PWD/build/tests" >/dev/null
fi
ninja -C build-asan
meson test -C build-asan --print-errorlogs --num-processes 2 --suite unit --suite e2e --suite abi --suite sim
