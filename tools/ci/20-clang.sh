#!/usr/bin/env bash
# clang 14, warnings as errors: the libraries, tools and tests must compile cleanly.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v clang >/dev/null || { echo "clang not installed: skipped"; exit 0; }
if [ -f build-clang/build.ninja ]; then meson setup --reconfigure build-clang -Dwerror=true -Dtest_streams="$PWD/build/tests" >/dev/null
else CC=clang CXX=clang++ meson setup build-clang -Dwerror=true -Dtest_streams="$PWD/build/tests" >/dev/null; fi
ninja -C build-clang
