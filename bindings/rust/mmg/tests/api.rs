//! The safe API: estimates, f32/f64 feeding, chunking, positions, the output
//! ring, reset, calibration, Display, Send.
use std::f64::consts::PI;

use mmg::sim::{SimParams, Simulator};
use mmg::{cal, Config, Flags, Gyrocompass, Method, State};

fn stream(heading: f64, seed: u64, n: usize) -> Vec<f32> {
    let p = SimParams { heading_rad: heading, noise_sigma: 0.005, seed, ..SimParams::default() };
    Simulator::new(&p).unwrap().generate(n).unwrap()
}

fn estimate<S: mmg::Sample>(x: &[S]) -> mmg::Azimuth {
    let mut g = Gyrocompass::new(&Config::default()).unwrap();
    g.feed(x).unwrap();
    g.azimuth().unwrap()
}

#[test]
fn default_estimate_is_close_to_truth() {
    let x = stream(0.5236, 7, 2_000_000);
    let az = estimate(&x);
    assert!(matches!(az.state, State::Estimating | State::Converged));
    assert!(az.is_ambiguous() && az.flags.contains(Flags::AMBIGUOUS));
    assert!((az.azimuth_rad - 0.5236).abs() < 5.0 * az.sigma_rad, "{}", az);
    assert_eq!((az.samples, az.rejected, az.positions), (2_000_000, 0, 1));
    let s = az.to_string();
    assert!(s.starts_with(&format!("{} {:.3}° ± {:.3}° (or ", az.state.name(), az.azimuth_deg(), az.sigma_deg())), "{}", s);
    assert!(s.ends_with("flags AMBIGUOUS"), "{}", s);
}

#[test]
fn f32_and_f64_feeding_and_chunking() {
    let x = stream(1.0, 3, 600_000);
    let whole = estimate(&x);
    let mut g = Gyrocompass::new(&Config::default()).unwrap();
    for c in x.chunks(12_345) {
        g.feed_f32(c).unwrap();
    }
    assert_eq!(g.azimuth().unwrap().azimuth_rad.to_bits(), whole.azimuth_rad.to_bits());
    let x64: Vec<f64> = x.iter().map(|&v| v as f64).collect();
    let a64 = estimate(&x64);
    let mut g = Gyrocompass::new(&Config::default()).unwrap();
    for c in x64.chunks(999) {
        g.feed_f64(c).unwrap();
    }
    assert_eq!(g.azimuth().unwrap().sigma_rad.to_bits(), a64.sigma_rad.to_bits());
    g.feed::<f32>(&[]).unwrap();
}

#[test]
fn four_positions_remove_the_ambiguity() {
    let heading = 137f64.to_radians();
    let p = SimParams { heading_rad: heading, noise_sigma: 0.003, seed: 5, ..SimParams::default() };
    let mut sim = Simulator::new(&p).unwrap();
    let mut g = Gyrocompass::new(&p.device).unwrap();
    for k in 0..4 {
        let beta = k as f64 * PI / 2.0;
        sim.set_orientation(heading, beta, 0.0, 0.0).unwrap();
        g.set_position(beta).unwrap();
        g.feed(&sim.generate::<f32>(600_000).unwrap()).unwrap();
    }
    let az = g.azimuth().unwrap();
    assert_eq!(az.positions, 4);
    assert!(!az.is_ambiguous() && az.flags.contains(Flags::BIAS_ESTIMATED));
    assert!((az.azimuth_rad - heading).abs() < 5.0 * az.sigma_rad + 1e-3, "{}", az);
    assert_eq!(sim.truth().unwrap().samples, 2_400_000);
}

#[test]
fn output_ring_reset_and_attitude() {
    let mut g = Gyrocompass::new(&Config { output_ring: 64, ..Config::default() }).unwrap();
    g.feed(&vec![0.0f32; 100_000]).unwrap();
    assert!(g.output_dropped() > 0);
    let mut buf = [mmg::Output::default(); 10];
    assert_eq!(g.read_output(&mut buf).unwrap(), 10);
    assert!(buf[1].t_s > buf[0].t_s);
    assert_eq!(g.drain_output().unwrap().len(), 54);
    g.set_attitude(0.01, -0.02).unwrap();
    g.reset().unwrap();
    let az = g.azimuth().unwrap();
    assert_eq!((az.samples, az.state), (0, State::Settling));
    assert!(az.to_string().starts_with("SETTLING, "));
}

#[test]
fn config_defaults_and_helpers() {
    let c = Config::default();
    assert_eq!((c.sample_rate_hz, c.drive_freq_hz, c.method), (100_000.0, 2000.0, Method::Model));
    assert_eq!(Config::from_sys(&c.to_sys()), c);
    assert!(c.check().is_ok());
    assert!((c.threshold().unwrap() - 0.0020615528128089134).abs() < 1e-15);
    assert!(c.footprint().unwrap() > 1000);
    assert_eq!(mmg::library_version(), mmg::check_version().unwrap());
    let g = Gyrocompass::new(&Config { method: Method::Center, ..c }).unwrap();
    assert_eq!(g.config().method, Method::Center);
    assert!(format!("{:?}", g).contains("calibrated: false"));
    g.close();
}

#[test]
fn calibration_tables() {
    let cfg = Config::default();
    let r = cal::steady(&cfg).unwrap();
    assert!(r.stable && r.harmonics > 0 && r.forcing_per_rate > 0.0);
    let mut model = cal::model_init(&cfg).unwrap();
    model.f0_hz[1] = 0.01;
    model.grid = 11;
    let blob = cal::build_table(&cfg, &model).unwrap();
    assert_eq!(Some(blob.len()), cal::table_size(11));
    let info = cal::check_table(&blob).unwrap();
    assert_eq!((info.points, info.t_min, info.t_max), (11, -40.0, 85.0));
    assert!((cal::table_point(&blob, 10).unwrap().f0_hz - 2000.6).abs() < 1e-9);
    model.points = Some(cal::Points {
        t: vec![0.0, 20.0, 40.0],
        f0_hz: vec![1999.9, 2000.0, 2000.1],
        q: vec![1000.0; 3],
        pump_depth: vec![0.001; 3],
        pump_phase_rad: vec![0.0; 3],
        scale: vec![100.0; 3],
    });
    let tab = cal::build_table(&cfg, &model).unwrap();
    assert_eq!(cal::check_table(&tab).unwrap().points, 3);
    let x = stream(0.8, 21, 1_500_000);
    let mut g = Gyrocompass::new(&cfg).unwrap();
    g.load_calibration(&tab).unwrap();
    drop(tab); // the handle keeps its own copy
    g.set_temperature(20.0).unwrap();
    g.feed(&x).unwrap();
    let az = g.azimuth().unwrap();
    assert!(az.flags.contains(Flags::CALIBRATED));
    assert!((az.azimuth_rad - 0.8).abs() < 5.0 * az.sigma_rad, "{}", az);
    assert_eq!(g.calibration().map(|b| b.len()), cal::table_size(3));
}

#[test]
fn handles_are_send_and_move_between_threads() {
    fn assert_send<T: Send>() {}
    assert_send::<Gyrocompass>();
    assert_send::<Simulator>();
    let x = stream(2.5, 8, 400_000);
    let reference = estimate(&x);
    let mut g = Gyrocompass::new(&Config::default()).unwrap();
    g.feed(&x[..200_000]).unwrap();
    let tail = x[200_000..].to_vec();
    let az = std::thread::spawn(move || {
        g.feed(&tail).unwrap();
        g.azimuth().unwrap()
    })
    .join()
    .unwrap();
    assert_eq!(az.azimuth_rad.to_bits(), reference.azimuth_rad.to_bits());
    // a Mutex makes it shareable
    let shared = std::sync::Arc::new(std::sync::Mutex::new(Gyrocompass::new(&Config::default()).unwrap()));
    let hs: Vec<_> = (0..4)
        .map(|_| {
            let s = shared.clone();
            std::thread::spawn(move || s.lock().unwrap().feed(&[0.0f32; 1000]).unwrap())
        })
        .collect();
    for h in hs {
        h.join().unwrap();
    }
    assert_eq!(shared.lock().unwrap().azimuth().unwrap().samples, 4000);
}

#[test]
fn simulator_params_truth_update() {
    let mut s = Simulator::new(&SimParams { heading_rad: 1.0, ..SimParams::default() }).unwrap();
    let a: Vec<f64> = s.generate(1000).unwrap();
    assert!(a.iter().any(|&v| v != 0.0));
    let t = s.truth().unwrap();
    assert_eq!((t.samples, t.heading_rad), (1000, 1.0));
    let mut p = *s.params();
    p.noise_sigma = 0.01;
    p.device.sense_q = 900.0;
    s.update(&p).unwrap();
    assert_eq!(s.params().device.sense_q, 900.0);
    let mut a = Simulator::new(&SimParams { seed: 3, noise_sigma: 0.01, ..SimParams::default() }).unwrap();
    let mut b = Simulator::new(&SimParams { seed: 3, noise_sigma: 0.01, ..SimParams::default() }).unwrap();
    let x32: Vec<f32> = a.generate(5000).unwrap();
    let x64: Vec<f64> = b.generate(5000).unwrap();
    assert!(x32.iter().zip(&x64).all(|(&u, &v)| u == v as f32));
}
