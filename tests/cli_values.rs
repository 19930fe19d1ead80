//! Values given on the command line: `--sine` with units in either order (and each
//! command's order for plain numbers), negative numbers reaching our own checks, and
//! `frf --at`. Expected values are closed forms (a sine's r.m.s., the single-mass
//! transmissibility of Fairley and Griffin's model), not the program's output.

mod common;
use common::{assert_rel, json, numbers, ok, words, words_with};

use std::f64::consts::{SQRT_2, TAU};

const FG: &str = "fairley-griffin-1989";

/// |T| of Fairley and Griffin's damped single mass (5 Hz, zeta = 0.475) under base motion.
fn single_mass_transmissibility(f: f64) -> f64 {
    let (r, zeta) = (f / 5.0, 0.475);
    let d = (2.0 * zeta * r).powi(2);
    ((1.0 + d) / ((1.0 - r * r).powi(2) + d)).sqrt()
}

/// `time --sine SINE` of Fairley and Griffin's model, 3 s settled for 2 s, as JSON.
fn time_sine(sine: &str) -> serde_json::Value {
    json(&words_with(
        "time fairley-griffin-1989 --input seat --output upper_body_z --sine {} --duration 4 --settle 2 --json",
        &[sine],
    ))
}

/// Runs and expects exit 2, nothing on stdout, every needle on stderr, and not clap's
/// advice to write `-- -1`.
fn fails(args: &[&str], needles: &[&str]) {
    let err = common::fails(args, needles);
    assert!(!err.contains("to pass"), "{args:?}: clap's advice in {err}");
}

#[test]
fn time_sine_takes_units_in_either_order_and_plain_numbers_frequency_first() {
    // 5 Hz at 2 m/s^2: the input's r.m.s. is 2 / sqrt 2 over whole periods, the output's
    // |T(5 Hz)| times that once the transient (e^-(zeta w t), 1e-13 after 2 s) is gone.
    for sine in [
        "5,2",
        "5Hz,2m/s^2",
        "2m/s^2,5Hz",
        "2 m/s2, 5 Hz",
        "2,5Hz",
        "5Hz,2",
    ] {
        let v = time_sine(sine);
        let signal = &v["signal"];
        assert_eq!(signal["kind"], "sine", "{sine}");
        assert_eq!(signal["frequency_hz"], 5.0, "{sine}");
        assert_eq!(signal["amplitude_m_s2"], 2.0, "{sine}");
        let rms = &v["rms"];
        assert_rel(
            rms["input_m_s2"].as_f64().unwrap(),
            2.0 / SQRT_2,
            1e-3,
            sine,
        );
        let expected = 2.0 * single_mass_transmissibility(5.0) / SQRT_2;
        assert_rel(
            rms["acceleration_m_s2"].as_f64().unwrap(),
            expected,
            0.01,
            sine,
        );
    }
    // Plain numbers: frequency first, so `1,5` is 1 Hz at 5 m/s^2.
    let v = time_sine("1,5");
    assert_eq!(v["signal"]["frequency_hz"], 1.0);
    assert_rel(
        v["rms"]["input_m_s2"].as_f64().unwrap(),
        5.0 / SQRT_2,
        1e-3,
        "1,5",
    );
    // The heading names what it runs.
    let text = ok(&words(
        "time fairley-griffin-1989 --input seat --output upper_body_z --sine 2m/s^2,5Hz,30deg --duration 1",
    ));
    assert!(
        text.contains("input: sine 5 Hz, amplitude 2 m/s^2, phase 30 deg"),
        "{text}"
    );
}

#[test]
fn simulate_sine_takes_units_in_either_order_and_plain_numbers_amplitude_first() {
    for sine in ["2,5", "2m/s^2,5Hz", "5Hz,2m/s^2", "2,5Hz"] {
        let v = json(&words_with(
            "simulate fairley-griffin-1989 --input seat --sine {} --duration 0.5 --output-step 0.01 --json",
            &[sine],
        ));
        assert_eq!(v["signal"]["frequency_hz"], 5.0, "{sine}");
        assert_eq!(v["signal"]["amplitude_m_s2"], 2.0, "{sine}");
        // The support's acceleration is 2 sin(2 pi 5 t) at every reported time.
        let t = numbers(&v["time_s"]);
        let a = numbers(&v["support_acceleration_m_s2"]);
        assert_eq!(t.len(), a.len());
        for (t, a) in t.iter().zip(&a) {
            let expected = 2.0 * (TAU * 5.0 * t).sin();
            assert!(
                (a - expected).abs() < 1e-9,
                "{sine}: a({t}) = {a}, not {expected}"
            );
        }
    }
    let text = ok(&words(
        "simulate fairley-griffin-1989 --input seat --sine 5Hz,2m/s^2 --duration 0.1",
    ));
    assert!(
        text.contains("seat along z: sine 5 Hz, amplitude 2 m/s^2, phase 0 deg"),
        "{text}"
    );
}

#[test]
fn a_sine_amplitude_that_is_not_an_acceleration_is_refused() {
    let time = |sine: &str| {
        [
            "time",
            FG,
            "--input",
            "seat",
            "--output",
            "upper_body_z",
            "--sine",
            sine,
            "--duration",
            "1",
        ]
        .map(String::from)
    };
    let run = |args: [String; 10], needles: &[&str]| {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        fails(&args, needles);
    };
    run(time("5Hz,2mm"), &["`2mm` is a displacement", "m/s^2"]);
    run(time("0.1m/s,5Hz"), &["`0.1m/s` is a velocity"]);
    run(time("5Hz,6Hz"), &["both a frequency"]);
    run(time("5furlong,1"), &["unknown unit `furlong`"]);
    run(time("-5,1"), &["the frequency must be > 0 Hz"]);
    fails(
        &words("simulate fairley-griffin-1989 --input seat --sine 2mm,5Hz --duration 1"),
        &["`2mm` is a displacement"],
    );
}

#[test]
fn negative_numbers_reach_our_own_checks() {
    let frf = ["frf", FG, "--input", "seat", "--quantity", "apparent-mass"];
    let with = |base: &[&'static str], extra: &[&'static str]| -> Vec<&'static str> {
        base.iter().chain(extra).copied().collect()
    };
    fails(
        &with(&frf, &["--from", "-1"]),
        &["frequencies must be positive"],
    );
    fails(
        &with(&frf, &["--to", "-80"]),
        &["frequencies must be positive"],
    );
    fails(
        &with(&frf, &["--at", "-1,5"]),
        &["frequencies must be positive"],
    );
    fails(&with(&frf, &["--points", "-5"]), &["-5"]);
    let time = words("time fairley-griffin-1989 --input seat --output upper_body_z --sine 5,1");
    fails(&with(&time, &["--duration", "-4"]), &["`duration` is -4"]);
    fails(
        &with(&time, &["--duration", "4", "--settle", "-1"]),
        &["`settle` is -1"],
    );
    fails(
        &with(&time, &["--duration", "4", "--dt", "-0.1"]),
        &["`time_step` is -0.1"],
    );
    let simulate = ["simulate", FG];
    fails(
        &with(&simulate, &["--duration", "-1"]),
        &["`duration` is -1"],
    );
    fails(
        &with(&simulate, &["--duration", "1", "--rtol", "-1"]),
        &["`rtol` is -1"],
    );
    fails(
        &with(&simulate, &["--duration", "1", "--atol", "-1"]),
        &["`atol` is -1"],
    );
    fails(
        &with(&simulate, &["--duration", "1", "--output-step", "-1"]),
        &["-1"],
    );
    fails(
        &["weighting", "Wk", "--at", "-1"],
        &["frequencies must be positive"],
    );
    fails(
        &words("sensitivity fairley-griffin-1989 --of apparent-mass --input seat --at -2"),
        &["frequencies must be positive"],
    );
    fails(&["population", "--cv", "-0.1"], &["[0, 1)"]);
    fails(&["population", "--subjects", "-3"], &["-3"]);
    // A negative amplitude is a sine of opposite sign, accepted.
    let v = time_sine("5,-2");
    assert_eq!(v["signal"]["amplitude_m_s2"], -2.0);
    let v = json(&words(
        "simulate fairley-griffin-1989 --input seat --pulse -1,0.1 --duration 0.2 --json",
    ));
    assert_eq!(v["signal"]["amplitude_m_s2"], -1.0);
}

#[test]
fn frf_at_evaluates_at_exactly_the_frequencies_given() {
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --output upper_body_z --at 2,5,11.5 --json",
    ));
    assert_eq!(numbers(&v["frequency_hz"]), [2.0, 5.0, 11.5]);
    for (f, m) in [2.0, 5.0, 11.5].iter().zip(numbers(&v["magnitude"])) {
        assert_rel(
            m,
            single_mass_transmissibility(*f),
            1e-9,
            &format!("|T({f} Hz)|"),
        );
    }
    let frf = ["frf", FG, "--input", "seat", "--quantity", "apparent-mass"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        frf.iter().chain(extra).copied().collect()
    };
    fails(
        &with(&["--at", "2,5", "--from", "1"]),
        &["cannot be used with"],
    );
    fails(
        &with(&["--at", "2,5", "--points", "3"]),
        &["cannot be used with"],
    );
    fails(&with(&["--at", "0"]), &["frequencies must be positive"]);
    fails(&with(&["--at", "2,nan"]), &["not finite"]);
    fails(&with(&["--at", "5,2"]), &["ascending"]);
}
