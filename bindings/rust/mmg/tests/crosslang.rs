//! C and Rust on the same recording: compiles bindings/c/replay.c against
//! the library mmg-sys links, replays one simulated float32 recording with
//! it and with the Rust binding, and requires every field of the result to
//! have the same bits (the meson test 'bindings C = Python = Rust' adds Python).
mod common;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::Command;

use common::replay;
use mmg::sim::{SimParams, Simulator};

const WE: f64 = 7.292115e-5;

fn split(v: &str) -> Vec<PathBuf> {
    std::env::split_paths(v).filter(|p| !p.as_os_str().is_empty()).collect()
}

fn c_replay() -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../c/replay.c");
    let exe = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mmg-bind-replay");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut cc = cc.split_whitespace();
    let mut cmd = Command::new(cc.next().expect("empty CC"));
    cmd.args(cc).arg("-std=c11");
    for d in split(env!("MMG_INCLUDE_DIRS")) {
        cmd.arg("-I").arg(d);
    }
    cmd.arg("-I").arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../include"));
    cmd.arg(&src).arg("-o").arg(&exe);
    for d in split(env!("MMG_LIB_DIRS")) {
        cmd.arg(format!("-L{}", d.display())).arg(format!("-Wl,-rpath,{}", d.display()));
    }
    cmd.arg("-lmmg").arg("-lm");
    let st = cmd.status().unwrap_or_else(|e| panic!("cannot run the C compiler ({:?}): {}", cmd, e));
    assert!(st.success(), "compiling {} failed: {:?}", src.display(), cmd);
    exe
}

/// Three positions, noise, quadrature, feedthrough and a few NaN samples.
fn make_stream(path: &Path, heading: f64, schedule: &[(usize, f64)], len: usize) -> Vec<f32> {
    let p = SimParams {
        heading_rad: heading,
        noise_sigma: 0.004,
        quadrature_rad_s: 5.0 * WE,
        feedthrough_re: 0.01,
        feedthrough_im: -0.004,
        seed: 99,
        ..SimParams::default()
    };
    let mut sim = Simulator::new(&p).unwrap();
    let mut x: Vec<f32> = Vec::with_capacity(len);
    let mut pos = 0;
    for &(n, beta) in schedule.iter().chain([(len, f64::NAN)].iter()) {
        x.extend(sim.generate::<f32>(n - pos).unwrap());
        pos = n;
        if !beta.is_nan() {
            sim.set_orientation(heading, beta, 0.0, 0.0).unwrap();
        }
    }
    for i in [4321, 4322, len / 2 + 1] {
        x[i] = f32::NAN;
    }
    let bytes: Vec<u8> = x.iter().flat_map(|v| v.to_ne_bytes()).collect();
    std::fs::write(path, bytes).unwrap();
    x
}

#[test]
fn c_and_rust_are_bit_identical() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join("crosslang.f32");
    let schedule = [(500_000usize, PI / 2.0), (1_000_000, PI)];
    let x = make_stream(&path, 2.0, &schedule, 1_500_000);
    let exe = c_replay();
    for (method, name) in [(mmg::Method::Model, "model"), (mmg::Method::Center, "center")] {
        let mut cmd = Command::new(&exe);
        cmd.arg(&path).args(["--chunk", "1000", "--method", name]);
        for (n, b) in &schedule {
            cmd.arg("--at").arg(format!("{}:{:?}", n, b));
        }
        let out = cmd.output().expect("run mmg-bind-replay");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let c: Vec<String> = String::from_utf8(out.stdout).unwrap().lines().map(str::to_owned).collect();
        let rust = replay::replay(&x, &schedule, 4096, method).unwrap();
        let rust_odd = replay::replay(&replay::read_f32(&path), &schedule, 77_777, method).unwrap();
        assert_eq!(c, rust, "C and Rust differ ({})", name);
        assert_eq!(rust, rust_odd, "chunking changed the result ({})", name);
        assert!(c.contains(&"positions 3".to_string()) && c.contains(&"rejected 3".to_string()), "{:?}", c);
        for line in &c {
            println!("{} {}", name, line);
        }
    }
}

#[test]
fn hex_float_matches_c_printf() {
    let cases = [(0.0, "0x0p+0"), (-0.0, "-0x0p+0"), (1.0, "0x1p+0"), (0.1, "0x1.999999999999ap-4"),
                 (f64::MIN_POSITIVE / 3.0, "0x0.5555555555555p-1022"), (f64::MAX, "0x1.fffffffffffffp+1023"),
                 (f64::INFINITY, "inf"), (f64::NEG_INFINITY, "-inf"), (123456.789, "0x1.e240c9fbe76c9p+16")];
    for (x, s) in cases {
        assert_eq!(mmg::hex_float(x), s);
    }
    assert_eq!(mmg::hex_float(f64::NAN).trim_start_matches('-'), "nan");
}
