//! Finds libmmg (and libmmg-cal with the `cal` feature) by running
//! `pkg-config` as a process; no build dependencies.
//!
//! * `MMG_LIB_DIR` (one or more directories, `:`-separated) skips pkg-config.
//! * `PKG_CONFIG` names the pkg-config program; `PKG_CONFIG_PATH` as usual,
//!   e.g. `<builddir>/meson-uninstalled` for a meson build tree.
//! * `MMG_NO_RPATH=1` suppresses the `-Wl,-rpath` entries.
//!
//! Emits the link search paths and libraries, an rpath for this package's
//! own tests (dependents get the directories as `DEP_MMG_LIBDIRS`, whether
//! to add an rpath as `DEP_MMG_RPATH` and the header directories as
//! `DEP_MMG_INCLUDE`), and `MMG_SYS_INCLUDE_DIRS` for the layout test.
use std::env;
use std::path::PathBuf;
use std::process::Command;

fn pkg_config(args: &[&str]) -> Vec<String> {
    let pc = env::var("PKG_CONFIG").unwrap_or_else(|_| "pkg-config".into());
    let out = Command::new(&pc)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("mmg-sys: cannot run `{}` ({}); install pkg-config or set MMG_LIB_DIR", pc, e));
    if !out.status.success() {
        panic!(
            "mmg-sys: `{} {}` failed; is libmmg installed? For a meson build tree set \
             PKG_CONFIG_PATH=<builddir>/meson-uninstalled (or MMG_LIB_DIR):\n{}",
            pc,
            args.join(" "),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    String::from_utf8(out.stdout)
        .expect("pkg-config output is not UTF-8")
        .split_whitespace()
        .map(str::to_owned)
        .collect()
}

fn main() {
    for v in [
        "MMG_LIB_DIR", "MMG_NO_RPATH", "PKG_CONFIG", "PKG_CONFIG_PATH", "PKG_CONFIG_LIBDIR",
        "PKG_CONFIG_SYSROOT_DIR",
    ] {
        println!("cargo:rerun-if-env-changed={}", v);
    }
    println!("cargo:rerun-if-changed=build.rs");
    let cal = env::var_os("CARGO_FEATURE_CAL").is_some();
    // NB: pkgconf's --atleast-version does not combine with --libs; use "mmg >= 0.1"
    let mut modules = vec!["mmg >= 0.1"];
    if cal {
        modules.insert(0, "mmg-cal >= 0.1");
    }

    let (dirs, libs, includes): (Vec<String>, Vec<String>, Vec<String>) =
        if let Some(d) = env::var_os("MMG_LIB_DIR") {
            let dirs = env::split_paths(&d).map(|p| p.display().to_string()).collect();
            let libs = if cal { vec!["mmg-cal".into(), "mmg".into()] } else { vec!["mmg".into()] };
            (dirs, libs, Vec::new())
        } else {
            let mut args = vec!["--libs-only-L", "--libs-only-l"];
            args.extend(&modules);
            let flags = pkg_config(&args);
            let mut iargs = vec!["--cflags-only-I"];
            iargs.extend(&modules);
            let inc = pkg_config(&iargs);
            (
                flags.iter().filter_map(|f| f.strip_prefix("-L").map(str::to_owned)).collect(),
                flags.iter().filter_map(|f| f.strip_prefix("-l").map(str::to_owned)).collect(),
                inc.iter().filter_map(|f| f.strip_prefix("-I").map(str::to_owned)).collect(),
            )
        };

    let rpath = env::var_os("MMG_NO_RPATH").map_or(true, |v| v.is_empty() || v == "0")
        && env::var("CARGO_CFG_TARGET_FAMILY").map_or(false, |f| f == "unix");
    for d in &dirs {
        println!("cargo:rustc-link-search=native={}", d);
        if rpath {
            // cargo does not put link-search directories outside target/ on the
            // loader path: without this the tests cannot find libmmg.so.0
            println!("cargo:rustc-link-arg=-Wl,-rpath,{}", d);
        }
    }
    for l in &libs {
        if l != "m" {
            println!("cargo:rustc-link-lib=dylib={}", l);
        }
    }
    let join = |v: &Vec<String>| {
        env::join_paths(v.iter().map(PathBuf::from)).map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
    };
    // for dependents' build scripts: DEP_MMG_LIBDIRS, DEP_MMG_RPATH, DEP_MMG_INCLUDE
    println!("cargo:libdirs={}", join(&dirs));
    println!("cargo:rpath={}", if rpath { 1 } else { 0 });
    println!("cargo:include={}", join(&includes));
    println!("cargo:rustc-env=MMG_SYS_INCLUDE_DIRS={}", join(&includes));
    println!("cargo:rustc-env=MMG_SYS_LIB_DIRS={}", join(&dirs));
}
