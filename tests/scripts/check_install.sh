#!/bin/sh
# meson install --destdir gives an outside program a working
# `pkg-config --cflags --libs mmg` (and mmg-cal). Usage: check_install.sh BUILDDIR SRCDIR
set -eu
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
meson install -C "$build" --destdir "$tmp/root" --no-rebuild >/dev/null
prefix=$(meson introspect "$build" --buildoptions | /usr/bin/python3 -c 'import json,sys; print([o["value"] for o in json.load(sys.stdin) if o["name"]=="prefix"][0])')
pcdir=$(find "$tmp/root" -name mmg.pc -printf '%h\n' | head -n 1)
[ -n "$pcdir" ] || { echo "mmg.pc not installed"; exit 1; }
[ -f "$tmp/root$prefix/include/mmg/mmg.h" ] || { echo "mmg/mmg.h not installed"; exit 1; }
cat > "$tmp/app.c" <<'C'
#include <mmg/mmg.h>
#include <mmg/cal.h>
#include <stdio.h>
int main(void) {
    mmg_config c; mmg *h; mmg_cal_response r;
    mmg_config_init(&c);
    if (mmg_create(&c, &h) != MMG_OK) return 1;
    mmg_destroy(h);
    r.struct_size = sizeof r;
    if (mmg_cal_steady(&c, &r) != MMG_OK) return 1;
    printf("libmmg %u ok\n", mmg_version());
    return 0;
}
C
export PKG_CONFIG_SYSROOT_DIR="$tmp/root" PKG_CONFIG_PATH="$pcdir"
flags=$(pkg-config --cflags --libs mmg mmg-cal)
libdir=$(pkg-config --variable=libdir mmg)
cc "$tmp/app.c" -o "$tmp/app" $flags -Wl,-rpath,"$libdir"
"$tmp/app"
# the static library alone, too
cc "$tmp/app.c" -o "$tmp/app_static" $(pkg-config --cflags mmg) "$libdir/libmmg-cal.a" "$libdir/libmmg.a" -lm
"$tmp/app_static"
