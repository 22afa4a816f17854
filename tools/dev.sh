#!/usr/bin/env bash
# libmmg developer entry point.
#   tools/dev.sh demo   build the library and tools, run the demo (default profile)
#   tools/dev.sh test   build and run every test stage (what CI runs)
# Run as root on a fresh Debian bookworm machine, both install the missing
# build dependencies with apt-get first.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
export LC_ALL=C.UTF-8 DEBIAN_FRONTEND=noninteractive

# packages: the core build, then what the test stages use
CORE_PKGS="meson ninja-build pkg-config gcc g++ libcmocka-dev"
TEST_PKGS="clang libclang-rt-14-dev valgrind abigail-tools doxygen python3 python3-numpy
  python3-pytest python3-matplotlib libgsl-dev libliquid-dev gcc-arm-none-eabi
  libnewlib-arm-none-eabi qemu-system-arm cargo"

install_missing() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" != 0 ]; then
    echo "dev.sh: missing packages (run as root to install): ${missing[*]}" >&2
    return 0
  fi
  echo "dev.sh: installing ${missing[*]}"
  apt-get update -qq
  # one by one would be slow; fall back to it only if the batch fails
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    for p in "${missing[@]}"; do apt-get install -y -qq --no-install-recommends "$p" >/dev/null ||
      echo "dev.sh: could not install $p" >&2; done
}

setup() { # setup BUILDDIR [meson options...]
  local dir=$1; shift
  if [ -f "$dir/build.ninja" ]; then
    meson setup --reconfigure "$dir" "$@" >/dev/null
  else
    meson setup "$dir" "$@" >/dev/null
  fi
}

case "${1:-}" in
  demo)
    install_missing $CORE_PKGS
    setup build -Dwerror=true
    ninja -C build >/dev/null
    exec build/tools/mmg-demo "${@:2}"
    ;;
  test)
    install_missing $CORE_PKGS $TEST_PKGS
    # rust: cargo from Debian if rustup's is absent (PATH may hold ~/.cargo/bin)
    export PATH="$PATH:$HOME/.cargo/bin"
    start=$(date +%s)
    passed=0 failed=0 failures=()
    for stage in tools/ci/[0-9]*.sh; do
      name=$(basename "$stage" .sh)
      echo "=== stage $name"
      t0=$(date +%s)
      if bash "$stage"; then
        echo "=== stage $name: ok ($(( $(date +%s) - t0 )) s)"
      else
        echo "=== stage $name: FAILED ($(( $(date +%s) - t0 )) s)"
        failures+=("$name")
      fi
    done
    # test counts from every build directory's meson log, plus the stages' own
    read -r passed failed < <(/usr/bin/python3 tools/ci/count.py "$ROOT")
    echo "=== stages failed: ${failures[*]:-none}; total time $(( $(date +%s) - start )) s"
    echo "$passed passed, $failed failed"
    [ ${#failures[@]} -eq 0 ] && [ "$failed" -eq 0 ]
    ;;
  *)
    echo "usage: tools/dev.sh demo|test" >&2
    exit 2
    ;;
esac
