//! Every error path, none of which may crash: bad configuration, wrong
//! library version, NaN input, corrupt calibration blobs (use after close
//! cannot compile: see the compile_fail doctests in lib.rs).
use mmg::sim::{SimParams, Simulator};
use mmg::{cal, check_version_against, Config, ErrorKind, Flags, Gyrocompass};

fn assert_err(e: &mmg::Error, kind: ErrorKind, code: i32, function: &str) {
    assert_eq!(e.kind(), kind, "{}", e);
    assert_eq!(e.code(), Some(code), "{}", e);
    assert_eq!(e.function(), function);
    assert_eq!(e.message(), mmg::strerror(code));
    let s = e.to_string();
    assert!(s.starts_with(&format!("{}: {} ({})", function, e.message(), mmg::code_name(code))), "{}", s);
}

#[test]
fn bad_config_carries_the_check_reason() {
    let cases: [(Config, ErrorKind, i32, &str); 5] = [
        (Config { sample_rate_hz: f64::NAN, ..Config::default() }, ErrorKind::Config, -4, "sample_rate_hz = nan"),
        (Config { sense_q: 0.5, ..Config::default() }, ErrorKind::Config, -4, "sense_q"),
        (Config { latitude_rad: 2.0, ..Config::default() }, ErrorKind::Config, -4, "latitude_rad"),
        (Config { filter_order: 3, ..Config::default() }, ErrorKind::Config, -4, "filter_order"),
        (Config { pump_depth: 0.01, ..Config::default() }, ErrorKind::Threshold, -5, "parametric threshold"),
    ];
    for (cfg, kind, code, words) in cases.iter() {
        let e = Gyrocompass::new(cfg).unwrap_err();
        assert_err(&e, *kind, *code, "mmg_create");
        assert!(e.detail().contains(words), "{}", e);
        assert!(e.to_string().ends_with(e.detail()));
        assert!(e.kind().is_config());
        let c = cfg.check().unwrap_err();
        assert_eq!((c.kind(), c.detail()), (*kind, e.detail()));
    }
    let e = cal::steady(&Config { sense_q: f64::NAN, ..Config::default() }).unwrap_err();
    assert_err(&e, ErrorKind::Config, -4, "mmg_cal_steady");
    assert!(e.detail().contains("sense_q"));
    let unstable = cal::steady(&Config { pump_depth: 0.01, ..Config::default() }).unwrap();
    assert!(!unstable.stable && unstable.dc_r.re.is_nan() && unstable.floquet_max > 1.0);
}

#[test]
fn wrong_library_version() {
    let have = mmg::library_version();
    for expected in [(have.0 + 1, 0, 0), (have.0, have.1 + 1, 0), (9, 9, 9)] {
        let e = check_version_against(expected).unwrap_err();
        assert_eq!((e.kind(), e.code(), e.function()), (ErrorKind::VersionMismatch, None, "mmg_version"));
        assert!(e.to_string().contains("libmmg version mismatch"), "{}", e);
        assert!(e.to_string().contains(&format!("{}.{}.{}", have.0, have.1, have.2)));
    }
    assert_eq!(check_version_against((have.0, 0, 0)).unwrap(), have);
    assert_eq!(check_version_against(mmg::EXPECTED_VERSION).unwrap(), have);
}

#[test]
fn nan_input() {
    let mut g = Gyrocompass::new(&Config::default()).unwrap();
    g.feed(&[f32::NAN, f32::INFINITY, -f32::INFINITY, 1e31, 0.0]).unwrap();
    g.feed(&[f64::NAN; 1000]).unwrap();
    let az = g.azimuth().unwrap();
    assert_eq!((az.samples, az.rejected), (1005, 1004));
    assert!(az.flags.contains(Flags::REJECTED));
    for r in [g.set_position(f64::NAN), g.set_position(f64::INFINITY), g.set_position(1e4)] {
        assert_err(&r.unwrap_err(), ErrorKind::Range, -3, "mmg_set_position");
    }
    for (roll, pitch) in [(f64::NAN, 0.0), (0.0, f64::NAN), (1.6, 0.0)] {
        assert_err(&g.set_attitude(roll, pitch).unwrap_err(), ErrorKind::Range, -3, "mmg_set_attitude");
    }
    assert_err(&g.set_temperature(20.0).unwrap_err(), ErrorKind::NoCalibration, -26, "mmg_set_temperature");
    g.load_calibration(&cal::build_table(&Config::default(), &cal::model_init(&Config::default()).unwrap()).unwrap())
        .unwrap();
    assert_err(&g.set_temperature(f64::NAN).unwrap_err(), ErrorKind::Range, -3, "mmg_set_temperature");
    assert_err(&g.set_temperature(200.0).unwrap_err(), ErrorKind::Temperature, -27, "mmg_set_temperature");
    g.feed(&[0.0f32; 10]).unwrap(); // still usable
    assert_eq!(g.azimuth().unwrap().samples, 1015);
    let mut s = Simulator::new(&SimParams::default()).unwrap();
    assert_err(&s.set_orientation(f64::NAN, 0.0, 0.0, 0.0).unwrap_err(), ErrorKind::Range, -3,
               "mmg_sim_set_orientation");
    let e = Simulator::new(&SimParams { noise_sigma: -1.0, ..SimParams::default() }).unwrap_err();
    assert_err(&e, ErrorKind::Range, -3, "mmg_sim_create");
    let mut p = SimParams::default();
    p.device.pump_depth = 0.01;
    let e = Simulator::new(&p).unwrap_err();
    assert!(e.kind() == ErrorKind::Threshold && e.detail().contains("threshold"), "{}", e);
}

#[test]
fn too_many_positions() {
    let mut g = Gyrocompass::new(&Config::default()).unwrap();
    for k in 0..mmg::MAX_POSITIONS {
        g.set_position(0.1 * k as f64).unwrap();
        g.feed(&vec![0.0f32; 200_000]).unwrap();
    }
    assert_err(&g.set_position(5.0).unwrap_err(), ErrorKind::Positions, -9, "mmg_set_position");
}

#[test]
fn corrupt_calibration_blobs() {
    let cfg = Config::default();
    let blob = cal::build_table(&cfg, &cal::model_init(&cfg).unwrap()).unwrap();
    let mut crc = blob.clone();
    crc[blob.len() / 2] ^= 0x40;
    let mut magic = blob.clone();
    magic[0] ^= 0xff;
    let truncated = blob[..blob.len() - 9].to_vec();
    let garbage: Vec<u8> = (0..768).map(|i| i as u8).collect();
    let cases: [(&[u8], Option<ErrorKind>); 5] = [
        (&crc, Some(ErrorKind::CalCrc)),
        (&magic, Some(ErrorKind::CalMagic)),
        (&truncated, Some(ErrorKind::CalTruncated)),
        (&[], None),
        (&garbage, None),
    ];
    let mut g = Gyrocompass::new(&cfg).unwrap();
    g.load_calibration(&blob).unwrap();
    for (bad, kind) in cases.iter() {
        let e = g.load_calibration(bad).unwrap_err();
        assert!(e.kind().is_calibration(), "{}", e);
        if let Some(k) = kind {
            assert_eq!(e.kind(), *k);
        }
        assert_eq!(e.function(), "mmg_load_calibration");
        assert_eq!(g.calibration(), Some(&blob[..])); // the good table stays loaded
        g.set_temperature(10.0).unwrap();
        assert!(g.azimuth().unwrap().flags.contains(Flags::CALIBRATED));
        assert!(cal::check_table(bad).unwrap_err().kind().is_calibration());
        assert!(cal::table_point(bad, 0).unwrap_err().kind().is_calibration());
    }
    let mut other = Gyrocompass::new(&Config { sample_rate_hz: 80_000.0, ..cfg }).unwrap();
    assert_err(&other.load_calibration(&blob).unwrap_err(), ErrorKind::CalMismatch, -25, "mmg_load_calibration");
    assert!(other.calibration().is_none());
    assert_err(&cal::table_point(&blob, 2).unwrap_err(), ErrorKind::Range, -3, "mmg_cal_table_point");
    assert_eq!(cal::table_size(1), None);
    let mut m = cal::model_init(&cfg).unwrap();
    m.t_min = 90.0;
    assert!(cal::build_table(&cfg, &m).unwrap_err().kind().is_config());
    m = cal::model_init(&cfg).unwrap();
    m.points = Some(cal::Points { t: vec![0.0, 10.0], f0_hz: vec![2000.0], ..Default::default() });
    assert_eq!(cal::build_table(&cfg, &m).unwrap_err().kind(), ErrorKind::Range);
}

#[test]
fn error_codes_and_names() {
    for code in [-1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -20, -21, -22, -23, -24, -25, -26, -27, -30, -31, -32] {
        assert_ne!(ErrorKind::from_code(code), ErrorKind::Unknown, "{}", code);
        assert_ne!(mmg::strerror(code), "unknown error", "{}", code);
        assert!(mmg::code_name(code).starts_with("MMG_E_"));
    }
    assert_eq!(ErrorKind::from_code(-999), ErrorKind::Unknown);
    assert_eq!(mmg::strerror(-999), "unknown error");
    let e: Box<dyn std::error::Error> = Box::new(mmg::Error::from_code(-23, "x"));
    assert!(e.to_string().contains("MMG_E_CAL_CRC"));
}
