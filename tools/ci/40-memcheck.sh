#!/usr/bin/env bash
# The C test suites under valgrind memcheck: any error or leak fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v valgrind >/dev/null || { echo "valgrind not installed: skipped"; exit 0; }
# results go to build/meson-logs/memcheck.json (counted separately)
meson test -C build --print-errorlogs --num-processes 2 --suite unit --suite e2e --suite sim \
  --logbase memcheck --timeout-multiplier 20 \
  --wrap="valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect --track-origins=yes -q"
