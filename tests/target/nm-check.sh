#!/bin/sh
# Prove what the cross-built runtime needs from the C library, with nm and
# objdump on libmmg.a and the firmware image (DESIGN section 4: libm only,
# no stdio, no abort/exit, malloc only in mmg_create).
#
#   nm-check.sh NM OBJDUMP ARCHIVE IMAGE CC [CC-FLAGS...]
#
# 1. Every symbol libmmg.a references but does not define is on the allow
#    list below; the reason for each class is given next to it.
# 2. malloc/free are referenced by core/heap.c only, and there only from
#    the functions mmg_create and mmg_destroy (found with objdump -dr).
# 3. The firmware image (which creates its handle with mmg_create_in) has
#    no allocator at all: it was linked with --wrap for every allocation
#    entry point and no __wrap_ definitions, so any surviving reference
#    would have failed the link; here we check no allocator, stdio or abort
#    symbol is present.
# 4. Link closure: the archive linked with nothing but mmg_create_in (and
#    the rest of the API except mmg_create/mmg_destroy) as roots, under the
#    same --wrap trap, must link; with mmg_create as root it must NOT
#    (negative control: the trap bites). mmg_destroy is left out: it calls
#    free() for heap handles, so heap-free firmware must not call it (for a
#    mmg_create_in handle it does nothing anyway).
set -u
NM=$1 OBJDUMP=$2 AR=$3 IMG=$4
shift 4
fail=0 pass=0
ok() { pass=$((pass + 1)); echo "ok   $*"; }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }

# Allowed external references of the runtime, and why:
#  - libm: the runtime's contract is "libm only" (create-time design,
#    per-output phasor re-anchoring, the azimuth's trigonometry);
#  - memcpy, memset, memmove, memcmp: GCC itself may emit calls to these
#    four in any code, even freestanding (GCC manual, "C Language
#    Standards"), so every bare-metal environment must provide them;
#  - __aeabi_*: the ARM run-time ABI helpers from libgcc (64-bit integer
#    division and conversions, and on the single-precision Cortex-M4F all
#    double arithmetic), part of the compiler, not of the C library.
LIBM='sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|log1p|pow|sqrt|cbrt|hypot|fmod|remainder|frexp|ldexp|scalbn|floor|ceil|round|trunc|lround|llround|rint|nearbyint|fabs|fmin|fmax|copysign|modf|nan'
ALLOW="^(($LIBM)f?|memcpy|memset|memmove|memcmp|__aeabi_[a-z0-9_]+)\$"
HEAP='^(malloc|free|calloc|realloc|aligned_alloc|posix_memalign|memalign|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|sbrk)$'
BANNED='^(printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsprintf|vsnprintf|puts|fputs|putchar|fputc|putc|fwrite|fopen|fclose|fflush|perror|_impure_ptr|stdout|stderr|__srget_r|_vfprintf_r|_printf_i|_svfprintf_r|abort|exit|_exit|_Exit|quick_exit|__assert_func|__assert|raise|signal|_kill|longjmp|setjmp)$'

[ -f "$AR" ] || { bad "archive $AR missing"; echo "nm-check: $pass passed, $fail failed"; exit 1; }

defined=$("$NM" -g --defined-only "$AR" 2>/dev/null | awk 'NF==3 {print $3}' | sort -u)
# "object symbol" for every undefined reference
undef=$("$NM" -A -u "$AR" 2>/dev/null | awk '{n=split($1,p,":"); print p[n-1], $NF}' | sort -u)
external=$(echo "$undef" | while read -r obj sym; do
    echo "$defined" | grep -qx "$sym" || echo "$obj $sym"
done)
echo "# external references of $(basename "$AR"):"
echo "$external" | awk '{print $2}' | sort | uniq -c | awk '{printf "#   %-16s (%d objects)\n", $2, $1}'

n_bad=0
for s in $(echo "$external" | awk '{print $2}' | sort -u); do
    objs=$(echo "$external" | awk -v s="$s" '$2==s {print $1}' | tr '\n' ' ')
    if echo "$s" | grep -Eq "$ALLOW"; then
        :
    elif [ "$s" = malloc ] || [ "$s" = free ]; then
        if [ "$objs" = "core_heap.c.o " ]; then
            :
        else
            bad "$s referenced outside core/heap.c: $objs"
            n_bad=$((n_bad + 1))
        fi
    elif echo "$s" | grep -Eq "$BANNED"; then
        bad "banned reference $s in $objs"
        n_bad=$((n_bad + 1))
    else
        bad "reference $s in $objs is not on the allow list (libm, mem*, __aeabi_*)"
        n_bad=$((n_bad + 1))
    fi
done
[ $n_bad -eq 0 ] && ok "archive: only libm, mem*, __aeabi_* (and malloc/free in core_heap.c.o) are external"
echo "$external" | awk '{print $2}' | grep -Eq "$BANNED" && bad "archive references stdio/abort/exit" \
    || ok "archive: no stdio, no abort/exit/assert"

# which functions call malloc/free: objdump -dr names the enclosing symbol
tmp=${TMPDIR:-/tmp}/nm-check.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
callers=$("$OBJDUMP" -dr "$AR" 2>/dev/null | awk '
    /^[0-9a-f]+ <[^>]+>:$/ { fn = $2; gsub(/[<>:]/, "", fn) }
    /R_ARM_[A-Z0-9_]+[ \t]+(malloc|free|calloc|realloc)$/ { print fn, $NF }' | sort -u)
echo "# allocator call sites: $(echo "$callers" | tr '\n' ';')"
if [ "$callers" = "$(printf 'mmg_create malloc\nmmg_destroy free')" ]; then
    ok "archive: malloc only in mmg_create, free only in mmg_destroy"
else
    bad "archive: allocator call sites are not exactly mmg_create/malloc, mmg_destroy/free"
fi

# the firmware image
if [ -f "$IMG" ]; then
    isyms=$("$NM" "$IMG" | awk '{print $NF}')
    h=$(echo "$isyms" | grep -E "$HEAP" | tr '\n' ' ')
    # _sbrk may be present (rdimon's syscalls object defines it next to
    # write()); what matters is that nothing references it: --wrap=_sbrk
    # in the image link would have failed otherwise.
    h=$(echo "$h" | sed 's/_sbrk //')
    [ -z "$h" ] && ok "image: no allocator linked (malloc/free/calloc/realloc and _r variants absent)" \
        || bad "image contains allocator symbols: $h"
    b=$(echo "$isyms" | grep -E '^(printf|fprintf|vfprintf|_vfprintf_r|puts|fwrite|abort|__assert_func)$' | tr '\n' ' ')
    [ -z "$b" ] && ok "image: no stdio or abort linked" || bad "image contains: $b"
    echo "$isyms" | grep -qx mmg_create_in && ! echo "$isyms" | grep -qx mmg_create \
        && ok "image: uses mmg_create_in, mmg_create was discarded" \
        || bad "image: expected mmg_create_in and no mmg_create"
else
    bad "image $IMG missing"
fi

# link closure (needs the cross compiler command)
if [ $# -gt 0 ]; then
    WRAP="-Wl,--wrap=malloc -Wl,--wrap=free -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=_malloc_r -Wl,--wrap=_free_r -Wl,--wrap=_calloc_r -Wl,--wrap=_realloc_r -Wl,--wrap=_sbrk -Wl,--wrap=_sbrk_r"
    ROOTS="mmg_create_in mmg_feed_samples mmg_feed_samples_f64 mmg_get_azimuth mmg_reset mmg_set_position mmg_set_attitude mmg_config_check mmg_config_init mmg_footprint mmg_load_calibration mmg_set_temperature mmg_read_output mmg_strerror"
    U=""
    for r in $ROOTS; do U="$U -Wl,--require-defined=$r"; done
    # shellcheck disable=SC2086
    if "$@" -nostartfiles -nostdlib -Wl,--gc-sections -Wl,-e,mmg_create_in $U $WRAP \
        -o "$tmp/closure.elf" "$AR" -lm -lc -lgcc >"$tmp/closure.log" 2>&1; then
        ok "closure: mmg_create_in + streaming API link with the heap trapped"
    else
        bad "closure: the create_in path needs the heap:"
        sed 's/^/#   /' "$tmp/closure.log"
    fi
    # shellcheck disable=SC2086
    if "$@" -nostartfiles -nostdlib -Wl,--gc-sections -Wl,-e,mmg_create \
        -Wl,--require-defined=mmg_create $WRAP \
        -o "$tmp/neg.elf" "$AR" -lm -lc -lgcc >"$tmp/neg.log" 2>&1; then
        bad "negative control: mmg_create linked with the heap trapped (the trap does not work)"
    elif grep -q '__wrap_malloc' "$tmp/neg.log"; then
        ok "negative control: mmg_create fails to link with the heap trapped (undefined __wrap_malloc)"
    else
        bad "negative control failed for another reason:"
        sed 's/^/#   /' "$tmp/neg.log"
    fi
fi

echo "nm-check: $pass passed, $fail failed"
[ $fail -eq 0 ]
