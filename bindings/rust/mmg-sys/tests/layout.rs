//! Drift guard: compiles `bindings/c/layout.c` against the C headers with
//! the system C compiler (`$CC`, default `cc`), runs it, and compares the
//! size, alignment and every field offset/size of each `#[repr(C)]` struct
//! of this crate, and the value of every constant, with what C says.
//! A field added to (or removed from) a header, or a Rust field missing,
//! fails here; the exhaustive destructuring below makes a Rust field
//! missing from the lists a compile error.
use std::collections::{BTreeMap, BTreeSet};
use std::mem::{align_of, size_of, MaybeUninit};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

use mmg_sys::*;

struct CLayout {
    structs: BTreeMap<String, (usize, usize)>,
    fields: BTreeMap<String, (usize, usize)>,
    consts: BTreeMap<String, i64>,
}

fn include_dirs() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::env::split_paths(env!("MMG_SYS_INCLUDE_DIRS"))
        .filter(|p| !p.as_os_str().is_empty())
        .collect();
    // a meson build tree's uninstalled .pc does not name include/: use the
    // headers of this source tree after the pkg-config ones
    v.push(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../include"));
    v
}

fn c_layout() -> CLayout {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../c/layout.c");
    // one executable per call: the tests run in parallel
    static N: AtomicUsize = AtomicUsize::new(0);
    let exe = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("mmg-bind-layout-{}-{}", std::process::id(), N.fetch_add(1, Ordering::SeqCst)));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut cc = cc.split_whitespace();
    let mut cmd = Command::new(cc.next().expect("empty CC"));
    cmd.args(cc).arg("-std=c11");
    for d in include_dirs() {
        cmd.arg("-I").arg(d);
    }
    cmd.arg(&src).arg("-o").arg(&exe);
    let st = cmd.status().unwrap_or_else(|e| panic!("cannot run the C compiler ({:?}): {}", cmd, e));
    assert!(st.success(), "compiling {} failed", src.display());
    let out = Command::new(&exe).output().expect("run mmg-bind-layout");
    assert!(out.status.success());
    let _ = std::fs::remove_file(&exe);
    let mut l = CLayout { structs: BTreeMap::new(), fields: BTreeMap::new(), consts: BTreeMap::new() };
    for line in String::from_utf8(out.stdout).unwrap().lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w[0] {
            "struct" => {
                l.structs.insert(w[1].into(), (w[2].parse().unwrap(), w[3].parse().unwrap()));
            }
            "field" => {
                l.fields.insert(w[1].into(), (w[2].parse().unwrap(), w[3].parse().unwrap()));
            }
            "const" => {
                l.consts.insert(w[1].into(), w[2].parse().unwrap());
            }
            _ => panic!("unexpected line {}", line),
        }
    }
    l
}

fn pointee_size<T>(_: *const T) -> usize {
    size_of::<T>()
}

/// Check one struct: size, alignment, and (offset, size) of every field.
macro_rules! check_struct {
    ($l:expr, $seen:expr, $t:ident { $($f:ident),* $(,)? }) => {{
        #[allow(dead_code, clippy::unneeded_field_pattern)]
        fn exhaustive(v: $t) {
            let $t { $($f: _),* } = v; // compile error if a Rust field is not listed
        }
        let name = stringify!($t);
        $seen.insert(name.to_string());
        let (size, align) = *$l.structs.get(name).unwrap_or_else(|| panic!("{} not in C output", name));
        assert_eq!(size_of::<$t>(), size, "sizeof({})", name);
        assert_eq!(align_of::<$t>(), align, "_Alignof({})", name);
        let u = MaybeUninit::<$t>::uninit();
        let base = u.as_ptr();
        let mut listed = BTreeSet::new();
        $(
            let key = format!("{}.{}", name, stringify!($f));
            let p = unsafe { std::ptr::addr_of!((*base).$f) };
            let off = unsafe { (p as *const u8).offset_from(base as *const u8) } as usize;
            let want = *$l.fields.get(&key).unwrap_or_else(|| panic!("{} not in C output", key));
            assert_eq!((off, pointee_size(p)), want, "offsetof/sizeof {}", key);
            listed.insert(key);
        )*
        let in_c: BTreeSet<String> =
            $l.fields.keys().filter(|k| k.starts_with(&format!("{}.", name))).cloned().collect();
        assert_eq!(listed, in_c, "fields of {} differ between C and Rust", name);
    }};
}

#[test]
fn structs_match_the_headers() {
    let l = c_layout();
    let mut seen = BTreeSet::new();
    check_struct!(l, seen, mmg_config { struct_size, sample_rate_hz, drive_freq_hz, drive_phase_rad,
        sense_freq_hz, sense_q, pump_freq_hz, pump_depth, pump_phase_rad, scale_factor,
        latitude_rad, method, target_sigma_rad, position_settle_s, filter_cutoff_hz, filter_order,
        decimation, output_ring });
    check_struct!(l, seen, mmg_azimuth { struct_size, state, flags, azimuth_rad, sigma_rad,
        rate_rad_s, rate_sigma_rad_s, quadrature_rad_s, center, swing, elapsed_s, samples,
        rejected, positions, azimuth_alt_rad, quadrature_sigma_rad_s, feedthrough_re,
        feedthrough_im, bias_rad_s, bias_sigma_rad_s, mismatch_chi2, settle_remaining_s, used });
    check_struct!(l, seen, mmg_output { t_s, z_re, z_im, beta_rad });
    #[cfg(feature = "cal")]
    {
        check_struct!(l, seen, mmg_cal_response { struct_size, dc_r, beat_r, dc_q, beat_q,
            floquet_max, m_th, harmonics, stable, multipliers, forcing_per_rate });
        check_struct!(l, seen, mmg_cal_model { struct_size, t_ref, f0_hz, q, pump_depth,
            pump_phase_rad, scale, t_min, t_max, grid, npoints, t_pts, f0_pts, q_pts, m_pts,
            phase_pts, scale_pts });
        check_struct!(l, seen, mmg_cal_point { struct_size, t_celsius, f0_hz, q, pump_depth,
            pump_phase_rad, scale, dc_r, beat_r, dc_q, beat_q, floquet_max, m_th });
        check_struct!(l, seen, mmg_cal_table_info { struct_size, version, points, t_min, t_max,
            t_ref, sample_rate_hz, drive_freq_hz, drive_phase_rad, pump_freq_hz });
        check_struct!(l, seen, mmg_sim_params { struct_size, device, plant, start_at_rest,
            heading_rad, beta_rad, roll_rad, pitch_rad, noise_sigma, force_noise_density,
            quadrature_rad_s, feedthrough_re, feedthrough_im, dc_offset, bias_rad_s, seed,
            drive_q, inertia, base_rate, base_rate_dot, beta_freq_hz, beta_q, beta_pump_ratio,
            drive_amplitude_rad });
        check_struct!(l, seen, mmg_sim_truth { struct_size, t_s, samples, rate_rad_s,
            heading_rad, beta_rad, alpha, drive, beta_axis, body_rate });
        let all: BTreeSet<String> = l.structs.keys().cloned().collect();
        assert_eq!(seen, all, "structs differ between C and Rust");
    }
}

#[test]
fn constants_match_the_headers() {
    let l = c_layout();
    let mut rust: BTreeMap<String, i64> = BTreeMap::new();
    macro_rules! k {
        ($($c:ident),* $(,)?) => { $( rust.insert(stringify!($c).into(), $c as i64); )* };
    }
    k!(MMG_VERSION_MAJOR, MMG_VERSION_MINOR, MMG_VERSION_PATCH, MMG_VERSION_NUMBER, MMG_OK,
       MMG_E_NULL, MMG_E_STRUCT_SIZE, MMG_E_RANGE, MMG_E_CONFIG, MMG_E_THRESHOLD, MMG_E_NOMEM,
       MMG_E_BUFFER, MMG_E_ALIGN, MMG_E_POSITIONS, MMG_E_NUMERIC, MMG_E_CAL_MAGIC,
       MMG_E_CAL_VERSION, MMG_E_CAL_TRUNCATED, MMG_E_CAL_CRC, MMG_E_CAL_FIELD, MMG_E_CAL_MISMATCH,
       MMG_E_NO_CALIBRATION, MMG_E_TEMPERATURE, MMG_E_UNIDENTIFIABLE, MMG_E_NO_CONVERGENCE,
       MMG_E_INCONSISTENT, MMG_ALIGNMENT, MMG_MAX_POSITIONS, MMG_METHOD_MODEL, MMG_METHOD_CENTER,
       MMG_STATE_SETTLING, MMG_STATE_ESTIMATING, MMG_STATE_CONVERGED, MMG_FLAG_AMBIGUOUS,
       MMG_FLAG_REJECTED, MMG_FLAG_MODEL_MISMATCH, MMG_FLAG_OUT_OF_RANGE, MMG_FLAG_TILT,
       MMG_FLAG_BIAS_ESTIMATED, MMG_FLAG_POSITION_SETTLING, MMG_FLAG_CALIBRATED,
       MMG_SIM_PLANT_EQ7, MMG_SIM_PLANT_EQ4, MMG_SIM_PLANT_EQ3);
    assert_eq!(rust, l.consts);
}
