//! Replay a raw float32 recording through the Rust binding and print every
//! field of the final estimate, exactly as bindings/c/replay.c does:
//!
//!     cargo run --offline --example replay -- FILE [--chunk N] [--method model|center] [--at N:BETA]...
#[path = "../tests/common/replay.rs"]
mod replay;

use std::process::exit;

fn main() {
    let mut args = std::env::args().skip(1);
    let (mut path, mut chunk, mut method, mut at) = (None, 4096usize, mmg::Method::Model, Vec::new());
    while let Some(a) = args.next() {
        match a.as_str() {
            "--chunk" => chunk = args.next().and_then(|v| v.parse().ok()).unwrap_or(0),
            "--method" => {
                method = if args.next().as_deref() == Some("center") { mmg::Method::Center } else { mmg::Method::Model }
            }
            "--at" => {
                let v = args.next().unwrap_or_default();
                let mut it = v.splitn(2, ':');
                match (it.next().and_then(|n| n.parse().ok()), it.next().and_then(|b| b.parse().ok())) {
                    (Some(n), Some(b)) => at.push((n, b)),
                    _ => {
                        eprintln!("replay: --at wants N:BETA, got {:?}", v);
                        exit(2)
                    }
                }
            }
            _ if path.is_none() && !a.starts_with('-') => path = Some(a),
            _ => {
                eprintln!("usage: replay FILE [--chunk N] [--method model|center] [--at N:BETA]...");
                exit(2)
            }
        }
    }
    let path = path.unwrap_or_else(|| {
        eprintln!("replay: need FILE");
        exit(2)
    });
    if chunk == 0 {
        eprintln!("replay: --chunk must be > 0");
        exit(2)
    }
    let samples = replay::read_f32(std::path::Path::new(&path));
    match replay::replay(&samples, &at, chunk, method) {
        Ok(lines) => {
            for l in lines {
                println!("{}", l);
            }
        }
        Err(e) => {
            eprintln!("replay: {}", e);
            exit(1)
        }
    }
}
