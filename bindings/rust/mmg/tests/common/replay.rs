//! The Rust replay of the bit-identity test: the same lines as
//! bindings/c/replay.c (shared by tests/crosslang.rs and examples/replay.rs).
#![allow(dead_code)]

use std::path::Path;

/// Raw native-endian float32 samples from a file.
pub fn read_f32(path: &Path) -> Vec<f32> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {}", path.display(), e));
    bytes.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
}

fn dbl(name: &str, x: f64) -> String {
    format!("{} {} {:016x}", name, mmg::hex_float(x), x.to_bits())
}

/// Every field of an azimuth, in struct order, as replay.c prints them.
pub fn azimuth_lines(a: &mmg::Azimuth) -> Vec<String> {
    vec![
        format!("state {}", a.state.raw()),
        format!("flags {:#x}", a.flags.bits()),
        dbl("azimuth_rad", a.azimuth_rad),
        dbl("sigma_rad", a.sigma_rad),
        dbl("rate_rad_s", a.rate_rad_s),
        dbl("rate_sigma_rad_s", a.rate_sigma_rad_s),
        dbl("quadrature_rad_s", a.quadrature_rad_s),
        dbl("center", a.center),
        dbl("swing", a.swing),
        dbl("elapsed_s", a.elapsed_s),
        format!("samples {}", a.samples),
        format!("rejected {}", a.rejected),
        format!("positions {}", a.positions),
        dbl("azimuth_alt_rad", a.azimuth_alt_rad),
        dbl("quadrature_sigma_rad_s", a.quadrature_sigma_rad_s),
        dbl("feedthrough_re", a.feedthrough_re),
        dbl("feedthrough_im", a.feedthrough_im),
        dbl("bias_rad_s", a.bias_rad_s),
        dbl("bias_sigma_rad_s", a.bias_sigma_rad_s),
        dbl("mismatch_chi2", a.mismatch_chi2),
        dbl("settle_remaining_s", a.settle_remaining_s),
        format!("used {}", a.used),
    ]
}

/// Feed `samples` in chunks of `chunk`, calling set_position(β) before
/// sample n of each (n, β) of `schedule`; the final azimuth's lines.
pub fn replay(samples: &[f32], schedule: &[(usize, f64)], chunk: usize, method: mmg::Method)
    -> Result<Vec<String>, mmg::Error> {
    let mut g = mmg::Gyrocompass::new(&mmg::Config { method, ..mmg::Config::default() })?;
    let mut pos = 0;
    let mut stops: Vec<(usize, Option<f64>)> = schedule.iter().map(|&(n, b)| (n, Some(b))).collect();
    stops.push((samples.len(), None));
    for (n, beta) in stops {
        let n = n.min(samples.len());
        while pos < n {
            let m = chunk.min(n - pos);
            g.feed(&samples[pos..pos + m])?;
            pos += m;
        }
        if let Some(b) = beta {
            g.set_position(b)?;
        }
    }
    Ok(azimuth_lines(&g.azimuth()?))
}
