#!/usr/bin/env bash
# gcc, warnings as errors: build everything and run the whole meson suite.
set -euo pipefail
cd "$(dirname "$0")/../.."
rm -f build/meson-logs/*.json
if [ -f build/build.ninja ]; then meson setup --reconfigure build -Dwerror=true >/dev/null
else meson setup build -Dwerror=true >/dev/null; fi
ninja -C build
meson test -C build --print-errorlogs --num-processes 2
