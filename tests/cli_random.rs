//! `humanvib random`: the JSON interface's keys, the r.m.s. values against a hand integral of
//! a transmissibility written out here, and the errors of a bad PSD file (file, line and
//! column named, nothing written).

mod common;
use common::{fails, json, numbers, scratch};

/// Writes `text` to a scratch file and returns its path.
fn file(name: &str, text: &str) -> String {
    let path = scratch(&format!("cli-random-{name}")).join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

const HEADER: &str = "frequency_hz,psd_m2_s4_per_hz\n";

/// `random fairley-griffin-1989 --input seat --psd PSD --output upper_body_z`, then `rest`.
fn random<'a>(psd: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "random",
        "fairley-griffin-1989",
        "--input",
        "seat",
        "--psd",
        psd,
    ];
    args.extend(["--output", "upper_body_z"]);
    args.extend(rest);
    args
}

/// `∫ y dx` by the trapezoidal rule, written out here.
fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    let mut sum = 0.0;
    for i in 1..x.len() {
        sum += 0.5 * (x[i] - x[i - 1]) * (y[i] + y[i - 1]);
    }
    sum
}

#[test]
fn random_json_has_the_interface_keys_and_the_hand_integral() {
    let g0 = 0.02;
    let psd = file("white.csv", &format!("{HEADER}0.5,{g0}\n40,{g0}\n"));
    let v = json(&random(&psd, &["--points", "2000", "--json"]));
    let keys = "model frequency_hz input_psd output_psd rms weighted_rms weighting psd_units";
    for key in keys.split(' ') {
        assert!(v.get(key).is_some(), "missing key `{key}`");
    }
    assert_eq!(v["model"], "fairley-griffin-1989");
    assert_eq!(v["psd_units"], "(m/s^2)^2/Hz");
    assert!(v["weighting"].is_null() && v["weighted_rms"].is_null());
    let f = numbers(&v["frequency_hz"]);
    assert!(f.len() >= 2000 && f[0] == 0.5 && f[f.len() - 1] == 40.0);
    // Fairley and Griffin's upper body: T = (1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r),
    // r = f / 5 Hz, zeta = 0.475.
    let t2: Vec<f64> = f
        .iter()
        .map(|f| {
            let (r, z) = (f / 5.0, 0.475);
            (1.0 + (2.0 * z * r).powi(2)) / ((1.0 - r * r).powi(2) + (2.0 * z * r).powi(2))
        })
        .collect();
    let out = numbers(&v["output_psd"]["upper_body_z"]);
    for i in [0, 700, f.len() - 1] {
        assert!((out[i] - t2[i] * g0).abs() < 1e-12 * out[i], "{i}");
    }
    let by_hand: Vec<f64> = t2.iter().map(|t| t * g0).collect();
    let rms = v["rms"]["outputs"]["upper_body_z"].as_f64().unwrap();
    let expected = trapezoid(&f, &by_hand).sqrt();
    assert!(
        (rms - expected).abs() < 1e-12 * expected,
        "{rms} vs {expected}"
    );
    let input = v["rms"]["input"].as_f64().unwrap();
    assert!((input - (g0 * 39.5f64).sqrt()).abs() < 1e-12);
}

#[test]
fn random_weighted_rms_uses_the_weighting_squared() {
    let psd = file("white-w.csv", &format!("{HEADER}1,0.01\n20,0.01\n"));
    let v = json(&random(&psd, &["--weighting", "Wk", "--json"]));
    assert_eq!(v["weighting"], "Wk");
    let f = numbers(&v["frequency_hz"]);
    let g = numbers(&v["input_psd"]);
    // The input's weighted mean square: int |W|^2 G df.
    let wk = |f: f64| humanvib::iso2631::Weighting::Wk.magnitude(f).unwrap();
    let weighted: Vec<f64> = f.iter().zip(&g).map(|(f, g)| wk(*f).powi(2) * g).collect();
    let expected = trapezoid(&f, &weighted).sqrt();
    let input = v["weighted_rms"]["input"].as_f64().unwrap();
    assert!(
        (input - expected).abs() < 1e-12 * expected,
        "{input} vs {expected}"
    );
}

#[test]
fn a_bad_psd_file_names_the_file_line_and_column_and_writes_nothing() {
    let negative = file("negative.csv", &format!("{HEADER}1,0.1\n2,-0.1\n"));
    let decreasing = file("decreasing.csv", &format!("{HEADER}2,0.1\n1,0.1\n"));
    for (path, place, what) in [
        (&negative, ":3:3:", "is negative"),
        (&decreasing, ":3:1:", "strictly increasing"),
    ] {
        fails(&random(path, &[]), &[&format!("{path}{place}"), what]);
    }
}

#[test]
fn a_band_beyond_the_psd_is_refused() {
    let psd = file("short.csv", &format!("{HEADER}1,0.1\n10,0.1\n"));
    fails(&random(&psd, &["--to", "20"]), &["not extrapolated"]);
}
