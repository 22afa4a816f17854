#!/usr/bin/env bash
# Build and test libmmg's runtime on emulated Cortex-M targets (issue 10).
#
#   tools/target-test.sh [--install] [--require] [--no-m4f] [--no-sizes]
#
#   --install   install the toolchain with apt-get if missing (needs root;
#               also done when running as root with CI set)
#   --require   a missing toolchain is a failure (default: skip, exit 0)
#   --no-m4f    skip the Cortex-M4F build and run
#   --no-sizes  skip the -Os build and the size report
#
# Builds (in the source root): build-m7 (cross/cortex-m7.ini, -O2),
# build-m4f (cross/cortex-m4f.ini), build-m7-os (-Os, sizes only) and
# build-hosttarget (native, -Druntime_only=true: the host build of the same
# test program). Runs the images under qemu-system-arm (mps2-an500 for the
# M7, mps2-an386 for the M4F) with -icount shift=0 and a timeout, the
# nm/link check, and compares the host and target values (<= 1e-12
# relative, hashes exact). Last line: "target: N passed, N failed".
set -u
cd "$(dirname "$0")/.." || exit 2

install=0 require=0 m4f=1 sizes=1
for a in "$@"; do
    case $a in
    --install) install=1 ;;
    --require) require=1 ;;
    --no-m4f) m4f=0 ;;
    --no-sizes) sizes=0 ;;
    -h | --help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "target-test: unknown option $a" >&2; exit 2 ;;
    esac
done
[ "$(id -u)" = 0 ] && [ -n "${CI:-}" ] && install=1

PASS=0 FAIL=0
pass() { PASS=$((PASS + ${2:-1})); [ -n "$1" ] && echo "ok   $1"; }
fail() { FAIL=$((FAIL + 1)); echo "FAIL $1"; }
finish() {
    echo "target: $PASS passed, $FAIL failed"
    [ "$FAIL" -eq 0 ]
    exit $?
}

have_tools() {
    command -v arm-none-eabi-gcc >/dev/null 2>&1 && command -v qemu-system-arm >/dev/null 2>&1 &&
        [ -f "$(arm-none-eabi-gcc -print-file-name=rdimon.specs)" ]
}
if ! have_tools && [ $install = 1 ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "target-test: --install needs root" >&2
    else
        pkgs="gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm"
        echo "target-test: installing $pkgs"
        DEBIAN_FRONTEND=noninteractive apt-get install -y $pkgs >/dev/null ||
            { apt-get update >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y $pkgs >/dev/null; }
    fi
fi
if ! have_tools; then
    echo "target-test: arm-none-eabi-gcc, newlib (rdimon.specs) or qemu-system-arm not installed"
    echo "  (apt-get install -y gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm)"
    if [ $require = 1 ]; then fail "toolchain missing"; else echo "target: skipped"; exit 0; fi
    finish
fi

# ---- configure and build -------------------------------------------------
setup() { # dir, meson args...
    local d=$1
    shift
    if [ ! -f "$d/build.ninja" ]; then
        local log=${TMPDIR:-/tmp}/target-test.$$.$d.setup.log
        if meson setup "$d" "$@" >"$log" 2>&1; then
            mv "$log" "$d/target-setup.log"
        else
            fail "meson setup $d:"
            tail -20 "$log"
            rm -f "$log"
            return 1
        fi
    fi
    if ninja -C "$d" >"$d/target-build.log" 2>&1; then
        if grep -q 'warning:' "$d/target-build.log"; then
            fail "build $d has compiler warnings:"
            grep 'warning:' "$d/target-build.log" | sort -u | head -20
        else
            pass "build $d"
        fi
    else
        fail "build $d:"
        grep -E 'error|FAILED' "$d/target-build.log" | head -20
        return 1
    fi
}

targets=("m7:cortex-m7:mps2-an500")
[ $m4f = 1 ] && targets+=("m4f:cortex-m4f:mps2-an386")

setup build-hosttarget -Druntime_only=true
host_ok=$?
built=()
for t in "${targets[@]}"; do
    IFS=: read -r tag ini machine <<<"$t"
    setup "build-$tag" --cross-file "cross/$ini.ini" && built+=("$t")
done
[ $sizes = 1 ] && { setup build-m7-os --cross-file cross/cortex-m7.ini --buildtype=minsize || sizes=0; }

# ---- run -----------------------------------------------------------------
count_checks() { # log: add its ok/FAIL lines to the totals
    local p f
    p=$(grep -c '^ok ' "$1")
    f=$(grep -c '^FAIL ' "$1")
    PASS=$((PASS + p))
    FAIL=$((FAIL + f))
    [ "$f" -gt 0 ] && grep '^FAIL ' "$1" | sed "s|^|    $(basename "$1"): |"
}

HOSTLOG=build-hosttarget/target-host.log
if [ $host_ok = 0 ]; then
    if timeout 120 build-hosttarget/tests/target/mmg-target-test >"$HOSTLOG" 2>&1; then
        echo "ok   host run of the target test program ($(tail -1 "$HOSTLOG"))"
    else
        fail "host run of the target test program (see $HOSTLOG)"
    fi
    count_checks "$HOSTLOG"
fi

QEMU_ARGS=(-nographic -monitor none -serial none -semihosting-config enable=on,target=native -icount shift=0)
for t in "${built[@]}"; do
    IFS=: read -r tag ini machine <<<"$t"
    d=build-$tag
    log=$d/target-image.log
    timeout 300 qemu-system-arm -M "$machine" "${QEMU_ARGS[@]}" -kernel "$d/tests/target/mmg-target-test.elf" >"$log" 2>&1
    rc=$?
    if [ $rc = 0 ]; then
        echo "ok   $ini image under qemu -M $machine ($(grep '^tests:' "$log"))"
    elif [ $rc = 124 ]; then
        fail "$ini image under qemu -M $machine: timeout"
    else
        fail "$ini image under qemu -M $machine: exit status $rc (see $log)"
    fi
    count_checks "$log"
    grep -E '^I (footprint|bench: (mmg_feed|CPU|goal|stack depth))' "$log" | sed "s|^I |    $tag: |"

    timeout 60 qemu-system-arm -M "$machine" "${QEMU_ARGS[@]}" -kernel "$d/tests/target/mmg-minimal.elf" >/dev/null 2>&1 &&
        pass "$ini minimal image runs" || fail "$ini minimal image"

    nmlog=$d/nm-check.log
    if meson test -C "$d" --no-rebuild "nm-check-$(grep -oE "cpu = '[^']+'" "cross/$ini.ini" | cut -d"'" -f2)" \
        >/dev/null 2>&1; then
        echo "ok   $ini nm/link check"
    else
        fail "$ini nm/link check"
    fi
    sed -n '/^-* stdout -*$/,/^=*$/p' "$d/meson-logs/testlog.txt" | grep -E '^(ok|FAIL) ' >"$nmlog"
    count_checks "$nmlog"

    if [ $host_ok = 0 ]; then
        cmp=$d/compare.log
        if build-hosttarget/tests/target/mmg-target-test --compare "$HOSTLOG" "$log" >"$cmp" 2>&1; then
            echo "ok   host vs $ini: $(tail -1 "$cmp")"
        else
            fail "host vs $ini: $(tail -1 "$cmp")"
            grep '^FAIL' "$cmp" | head
        fi
        count_checks "$cmp"
    fi
done

# ---- sizes ---------------------------------------------------------------
if [ $sizes = 1 ]; then
    echo "# sizes (arm-none-eabi-size, bytes):"
    for d in build-m7 build-m7-os; do
        [ -f "$d/lib/libmmg.a" ] || continue
        arm-none-eabi-size -t "$d/lib/libmmg.a" | awk -v d="$d" 'END {printf "#   %-12s libmmg.a objects: text %d data %d bss %d\n", d, $1, $2, $3}'
        for img in mmg-minimal mmg-baseline; do
            arm-none-eabi-size "$d/tests/target/$img.elf" | awk -v d="$d" -v i="$img" 'NR==2 {printf "#   %-12s %-13s text %d data %d bss %d\n", d, i, $1, $2, $3}'
        done
    done
    os_text=$(arm-none-eabi-size -t build-m7-os/lib/libmmg.a | awk 'END {print $1}')
    if [ "${os_text:-999999}" -le 49152 ]; then
        echo "#   goal <= 48 KiB .text at -Os: met ($os_text bytes)"
    else
        echo "#   goal <= 48 KiB .text at -Os: MISSED ($os_text bytes)"
    fi
fi
finish
