#!/usr/bin/env bash
# The runtime on an emulated Cortex-M7 (and M4F): cross build, nm checks,
# target test images under QEMU, host/target agreement (tools/target-test.sh;
# its meson test logs in build-m7*/ are counted with the others).
set -euo pipefail
cd "$(dirname "$0")/../.."
exec tools/target-test.sh --require
