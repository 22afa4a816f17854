//! Link arguments of a build script apply to its own package only, so the
//! rpath that mmg-sys emits does not reach this crate's tests, examples and
//! doctests: emit it again from the directories mmg-sys found
//! (`DEP_MMG_LIBDIRS`, unless mmg-sys was told `MMG_NO_RPATH`). Also
//! passes the library and header directories to the tests, which compile
//! small C programs against the same library.
use std::env;

fn main() {
    for v in ["DEP_MMG_LIBDIRS", "DEP_MMG_RPATH", "DEP_MMG_INCLUDE"] {
        println!("cargo:rerun-if-env-changed={}", v);
    }
    let dirs = env::var("DEP_MMG_LIBDIRS").unwrap_or_default();
    if env::var("DEP_MMG_RPATH").map_or(false, |v| v == "1") {
        for d in env::split_paths(&dirs) {
            if !d.as_os_str().is_empty() {
                println!("cargo:rustc-link-arg=-Wl,-rpath,{}", d.display());
            }
        }
    }
    println!("cargo:rustc-env=MMG_LIB_DIRS={}", dirs);
    println!("cargo:rustc-env=MMG_INCLUDE_DIRS={}", env::var("DEP_MMG_INCLUDE").unwrap_or_default());
}
