//! A fit from the library ([`humanvib::fit::Fit`]) and `humanvib fit` on the same model file
//! and the same CSV give the same answer: a seated person of two masses (a pelvis moving
//! with the seat, a torso on a spring and a damper), its apparent mass computed here in
//! closed form, every parameter started 30 % off.

mod common;

use std::path::PathBuf;

use common::humanvib_in;
use humanvib::fit::{DataSet, Fit};
use humanvib::measured;
use humanvib::response::{Axis, Excitation};
use nalgebra::Complex;

const MODEL: &str = "pub model Sitter {
    parameters { m0 = 8 kg; m1 = 40 kg; k1 = 50 kN/m; c1 = 1.2 kN*s/m; } gravity 9.81 m/s^2 along -z;
    coordinates { z1 } supports { seat }
    bodies { pelvis: point(m0) at (0 m, seat.z); torso: point(m1) at (0 m, z1); }
    springs { k1: torso.z - seat.z; } dampers { c1: torso.z - seat.z; } }
";

/// The written values, the truth.
const TRUE: [(&str, f64); 4] = [("m0", 8.0), ("m1", 40.0), ("k1", 50e3), ("c1", 1.2e3)];

/// The apparent mass, by hand: `m0 + m1 (k1 + iωc1) / (k1 - ω² m1 + iωc1)`.
fn apparent_mass(f: f64) -> Complex<f64> {
    let [m0, m1, k1, c1] = TRUE.map(|p| p.1);
    let w = std::f64::consts::TAU * f;
    m0 + Complex::new(k1, w * c1) * m1 / Complex::new(k1 - w * w * m1, w * c1)
}

/// A directory with `sitter.hvm` and `am.csv` (80 points, 0.5 to 20 Hz).
fn files() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("humanvib-fit-library-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("sitter.hvm"), MODEL).unwrap();
    let mut csv = String::from("frequency_hz,modulus_kg,phase_deg\n");
    for i in 0..80 {
        let f = 0.5 * 40f64.powf(i as f64 / 79.0);
        let h = apparent_mass(f);
        csv += &format!("{f:e},{:e},{:e}\n", h.norm(), h.arg().to_degrees());
    }
    std::fs::write(dir.join("am.csv"), csv).unwrap();
    dir
}

#[test]
fn the_library_and_the_command_line_fit_the_same() {
    let dir = files();
    let start: Vec<(&str, f64)> = TRUE
        .iter()
        .enumerate()
        .map(|(i, &(n, v))| (n, v * if i % 2 == 0 { 0.7 } else { 1.3 }))
        .collect();
    let starts = start
        .iter()
        .map(|(n, v)| format!("{n}={v:e}"))
        .collect::<Vec<_>>()
        .join(",");
    let o = humanvib_in(
        &dir,
        [
            "fit",
            "sitter.hvm",
            "--data",
            "am.csv",
            "--input",
            "seat",
            "--free",
            "m0,m1,k1,c1",
            "--start",
            &starts,
            "--json",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let cli: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();

    let model = humanvib::model_file::from_path(dir.join("sitter.hvm")).unwrap();
    let set = measured::from_path(dir.join("am.csv")).unwrap();
    let mut fit = Fit::new(&model[0])
        .free(TRUE.map(|p| p.0))
        .data(DataSet::new(set, Excitation::new(["seat"], Axis::Z)).unwrap());
    for (n, v) in &start {
        fit = fit.start(n, *v);
    }
    let lib = fit.run().unwrap();
    assert!(
        lib.converged && lib.warnings.is_empty(),
        "{:?}",
        lib.warnings
    );
    let params = cli["params"].as_array().unwrap();
    for (i, (name, truth)) in TRUE.iter().enumerate() {
        let from_cli = params[i]["value"].as_f64().unwrap();
        assert_eq!(params[i]["name"], *name);
        assert!(
            (from_cli - lib.fitted[i]).abs() <= 1e-10 * truth,
            "{name}: {from_cli} against {}",
            lib.fitted[i]
        );
        assert!(
            (lib.fitted[i] / truth - 1.0).abs() < 1e-8,
            "{name}: {}",
            lib.fitted[i]
        );
        assert!((lib.start[i] / truth - 1.0).abs() > 0.29);
    }
    assert_eq!(cli["iterations"].as_u64().unwrap() as usize, lib.iterations);
    assert_eq!(cli["bands"].as_u64().unwrap() as usize, lib.bands);
    let _ = std::fs::remove_dir_all(&dir);
}
