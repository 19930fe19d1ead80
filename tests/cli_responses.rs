//! `humanvib frf`, `time` and `weighting`. Expected values come from hand derivations and
//! from ISO 2631-1's Table 3, not from the program's own output.

mod common;
use common::{
    assert_keys, assert_mentions, assert_rel, fails, humanvib, json, numbers, ok, words, words_with,
};

use std::f64::consts::TAU;

/// Fairley and Griffin (1989): 45.6 kg on k, c to the seat (5 Hz, zeta = 0.475), plus
/// 6 kg riding rigidly on the seat.
const FG: &str = "fairley-griffin-1989";
const F_N: f64 = 5.0;
const ZETA: f64 = 0.475;
const TOTAL_MASS: f64 = 45.6 + 6.0;

/// Base excitation of a damped single mass: |T| = sqrt((1 + (2 zeta r)^2) /
/// ((1 - r^2)^2 + (2 zeta r)^2)).
fn single_mass_transmissibility(f: f64) -> f64 {
    let r = f / F_N;
    let d = (2.0 * ZETA * r).powi(2);
    ((1.0 + d) / ((1.0 - r * r).powi(2) + d)).sqrt()
}

#[test]
fn frf_json_has_exactly_the_interface_keys() {
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --output upper_body_z --points 7 --json",
    ));
    assert_keys(
        &v,
        "model input output quantity frequency_hz magnitude phase_deg axis damping unit",
    );
    assert_eq!(v["model"], FG);
    assert_eq!(v["input"], serde_json::json!(["seat"]));
    assert_eq!(v["output"], "upper_body_z");
    assert_eq!(v["quantity"], "transmissibility");
    assert_eq!(v["axis"], "z");
    assert_eq!(v["damping"], "none");
    assert_eq!(v["unit"], "1");
    let f = numbers(&v["frequency_hz"]);
    assert_eq!(f.len(), 7);
    // The defaults: 0.5 to 80 Hz, logarithmic.
    assert_eq!((f[0], f[6]), (0.5, 80.0));
    assert_rel(f[1] / f[0], f[2] / f[1], 1e-12, "log spacing");
    assert_eq!(numbers(&v["magnitude"]).len(), 7);
    assert_eq!(numbers(&v["phase_deg"]).len(), 7);
}

#[test]
fn frf_of_fairley_griffin_is_the_single_mass_transmissibility() {
    // `--damping none` keeps the model's own damper: zeta = 0.475.
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --output upper_body_z --from 1 --to 20 --points 20 --grid linear --json",
    ));
    let f = numbers(&v["frequency_hz"]);
    let m = numbers(&v["magnitude"]);
    for (i, (&f, &m)) in f.iter().zip(&m).enumerate() {
        assert_rel(f, 1.0 + i as f64, 1e-12, "linear grid");
        assert_rel(
            m,
            single_mass_transmissibility(f),
            1e-9,
            &format!("|T({f} Hz)|"),
        );
    }
    // Phase at resonance: arg(1 + i 2 zeta) - 90 degrees.
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --output upper_body_z --from 4 --to 5 --points 2 --json",
    ));
    let phase = numbers(&v["phase_deg"])[1];
    let expected = (2.0 * ZETA).atan().to_degrees() - 90.0;
    assert!((phase - expected).abs() < 1e-6, "{phase} vs {expected}");
}

#[test]
fn frf_csv_has_the_header_and_the_same_numbers() {
    let args = words("frf fairley-griffin-1989 --input seat --output upper_body_z --points 5");
    let text = ok(&[&args[..], &["--csv"]].concat());
    let mut lines = text.lines();
    // The header carries the units: a transmissibility is a ratio.
    assert_eq!(lines.next(), Some("frequency_hz,magnitude_ratio,phase_deg"));
    let v = json(&[&args[..], &["--json"]].concat());
    let m = numbers(&v["magnitude"]);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("a number")).collect())
        .collect();
    assert_eq!(rows.len(), 5);
    for (row, m) in rows.iter().zip(&m) {
        assert_eq!(row.len(), 3);
        // serde_json's default parser may be 1 ulp off; the CSV text is exact.
        assert_rel(row[1], *m, 4.0 * f64::EPSILON, "CSV magnitude");
    }
    // Text: a table with the frequencies.
    let table = ok(&args);
    assert!(
        table.contains("frequency_hz") && table.contains("80.0000"),
        "{table}"
    );
}

#[test]
fn apparent_mass_tends_to_the_total_mass_at_low_frequency() {
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --quantity apparent-mass --from 0.001 --to 0.01 --points 2 --json",
    ));
    assert_eq!(v["quantity"], "apparent-mass");
    assert_eq!(v["unit"], "kg");
    assert!(v["output"].is_null());
    let m = numbers(&v["magnitude"]);
    assert_rel(m[0], TOTAL_MASS, 1e-6, "apparent mass at 1 mHz");
    // Hand derivation: M(w) = m_rigid + m (k + i w c) / (k - w^2 m + i w c), here at 10 Hz.
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --quantity apparent-mass --from 1 --to 10 --points 2 --json",
    ));
    let w = TAU * 10.0;
    let wn = TAU * F_N;
    let (m, k, c) = (45.6, 45.6 * wn * wn, 2.0 * ZETA * 45.6 * wn);
    let num = (k, w * c);
    let den = (k - w * w * m, w * c);
    let d2 = den.0 * den.0 + den.1 * den.1;
    let ratio = (
        (num.0 * den.0 + num.1 * den.1) / d2,
        (num.1 * den.0 - num.0 * den.1) / d2,
    );
    let expected = ((6.0 + m * ratio.0).powi(2) + (m * ratio.1).powi(2)).sqrt();
    assert_rel(
        numbers(&v["magnitude"])[1],
        expected,
        1e-9,
        "apparent mass at 10 Hz",
    );
    // Impedance = i w times the apparent mass.
    let z = json(&words(
        "frf fairley-griffin-1989 --input seat --quantity impedance --from 1 --to 10 --points 2 --json",
    ));
    assert_eq!(z["unit"], "N*s/m");
    assert_rel(
        numbers(&z["magnitude"])[1],
        w * expected,
        1e-9,
        "impedance at 10 Hz",
    );
}

#[test]
fn modal_damping_replaces_the_model_damper() {
    // The same single mass with zeta = 0.1 instead: |T| at resonance sqrt(1 + 0.04) / 0.2.
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --output upper_body_z --damping modal:0.1 --from 1 --to 5 --points 2 --json",
    ));
    assert_eq!(v["damping"], "modal:0.1");
    assert_rel(
        numbers(&v["magnitude"])[1],
        1.04f64.sqrt() / 0.2,
        1e-9,
        "|T(5 Hz)|",
    );
}

#[test]
fn undamped_seated_peaks_sit_at_natural_frequencies() {
    let modes = json(&["modes", "thesis-9dof", "--json"]);
    let natural = numbers(&modes["frequencies_hz"]);
    let n = 6000;
    let v = json(&words_with(
        "frf thesis-9dof --input seat,floor,backrest --output head_z --from 5 --to 120 --points {} --json",
        &[&n.to_string()],
    ));
    let f = numbers(&v["frequency_hz"]);
    let m = numbers(&v["magnitude"]);
    let step = (120.0f64 / 5.0).ln() / (n - 1) as f64;
    let mut peaks = Vec::new();
    for i in 1..n - 1 {
        if m[i] > m[i - 1] && m[i] > m[i + 1] {
            peaks.push(f[i]);
        }
    }
    assert!(peaks.len() >= 3, "too few peaks: {peaks:?}");
    let coords: Vec<String> = modes["coordinates"]
        .as_array()
        .expect("names")
        .iter()
        .map(|c| c.as_str().expect("a name").to_string())
        .collect();
    let head = coords
        .iter()
        .position(|c| c == "z5")
        .expect("z5 is the head");
    for p in &peaks {
        let (k, nearest) = natural
            .iter()
            .map(|fn_| (p / fn_).ln().abs())
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |b, (k, d)| if d < b.1 { (k, d) } else { b },
            );
        assert!(
            nearest <= 1.01 * step,
            "peak at {p} Hz is not at a natural frequency {natural:?}"
        );
        // ... and that mode moves the head (its unit-max shape has a head entry).
        let shape = numbers(&modes["mode_shapes"][k]);
        assert!(
            shape[head].abs() > 1e-3,
            "the mode at {} Hz, peaking at {p} Hz, does not move the head: {shape:?}",
            natural[k]
        );
    }
}

#[test]
fn weighting_wk_matches_iso_2631_table_3() {
    let v = json(&["weighting", "Wk", "--at", "1,5", "--json"]);
    assert_eq!(v["weighting"], "Wk");
    assert_eq!(numbers(&v["frequency_hz"]), [1.0, 5.0]);
    let m = numbers(&v["magnitude"]);
    assert_rel(m[0], 0.482, 0.005, "Wk(1 Hz)");
    assert_rel(m[1], 1.039, 0.005, "Wk(5 Hz)");
    assert_eq!(numbers(&v["phase_deg"]).len(), 2);
    let text = ok(&["weighting", "wk", "--at", "1,5"]);
    assert!(text.contains("0.48") && text.contains("1.03"), "{text}");
}

#[test]
fn time_response_of_fairley_griffin_follows_the_transmissibility() {
    let v = json(&words(
        "time fairley-griffin-1989 --input seat --output upper_body_z --sine 5,1 --duration 6 --settle 3 --weighting Wk --json",
    ));
    assert_keys(
        &v,
        "time_s input_m_s2 displacement_m acceleration_m_s2 rms evaluation",
    );
    let t = numbers(&v["time_s"]);
    assert_eq!(t.len(), numbers(&v["acceleration_m_s2"]).len());
    assert_rel(*t.last().unwrap(), 6.0, 1e-12, "duration");
    // Steady state: r.m.s. = |T(5 Hz)| / sqrt 2 (the transient decays as e^{-zeta w t}).
    let expected = single_mass_transmissibility(5.0) / 2f64.sqrt();
    let rms = v["rms"]["acceleration_m_s2"].as_f64().unwrap();
    assert_rel(rms, expected, 0.01, "r.m.s. acceleration");
    // Weighted: times Wk(5 Hz) = 1.039.
    let e = &v["evaluation"];
    assert_eq!(e["weighting"], "Wk");
    assert_rel(
        e["a_w_m_s2"].as_f64().unwrap(),
        1.039 * expected,
        0.02,
        "a_w",
    );
    assert!(e["vdv_m_s175"].as_f64().unwrap() > 0.0);
    assert!(e["mtvv_m_s2"].as_f64().unwrap() >= 0.9 * 1.039 * expected);
    // 1.07 m/s^2 is "uncomfortable" (0.8 to 1.6) in Annex C.
    assert_eq!(e["comfort_reactions"], serde_json::json!(["uncomfortable"]));
}

#[test]
fn time_csv_and_record_input() {
    let dir = common::scratch("cli-responses-time");
    // A constant 1 m/s^2 for 0.5 s, from rest: the body's acceleration ends near it.
    let record = dir.join("step.csv");
    std::fs::write(&record, "time_s,accel\n0,0\n0.01,1\n2,1\n").expect("write");
    let text = ok(&words_with(
        "time fairley-griffin-1989 --input seat --output upper_body_z --record {} --duration 2 --dt 0.001 --csv",
        &[record.to_str().unwrap()],
    ));
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time_s,input_m_s2,displacement_m,acceleration_m_s2")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 2001);
    let last = rows.last().unwrap();
    assert_rel(last[1], 1.0, 1e-12, "input at the end");
    assert_rel(last[3], 1.0, 0.01, "output acceleration at the end");
    // A broken record names the file and the line.
    let broken = dir.join("broken.csv");
    std::fs::write(&broken, "0,0\n1,x\n").expect("write");
    let o = humanvib(&words_with(
        "time fairley-griffin-1989 --input seat --output upper_body_z --record {} --duration 1",
        &[broken.to_str().unwrap()],
    ));
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("broken.csv") && err.contains("line 2"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn response_errors_exit_2_naming_the_problem() {
    let base = ["frf", FG, "--input", "seat", "--output", "upper_body_z"];
    let with = |extra: &[&'static str]| -> Vec<&str> { [&base[..], extra].concat() };
    fails(&with(&["--damping", "foo"]), &["--damping", "foo"]);
    fails(&with(&["--damping", "modal:-1"]), &["zeta", "-1"]);
    fails(&with(&["--points", "1"]), &["--points", "1"]);
    fails(&with(&["--from", "10", "--to", "1"]), &["grid", "10"]);
    fails(&with(&["--quantity", "mass"]), &["--quantity", "mass"]);
    fails(&with(&["--axis", "y"]), &["--axis"]);
    fails(&with(&["--json", "--csv"]), &["--json", "--csv"]);
    fails(
        &["frf", FG, "--input", "seat", "--output", "nose"],
        &["nose", "upper_body_z"],
    );
    fails(
        &["frf", FG, "--input", "armrest", "--output", "upper_body_z"],
        &["armrest", "seat"],
    );
    fails(
        &["frf", FG, "--input", "seat"],
        &["--output", "upper_body_z"],
    );
    fails(
        &["frf", "no-such-model", "--input", "seat", "--output", "x"],
        &["no-such-model", "thesis-9dof"],
    );
    fails(&["weighting", "Wz", "--at", "1"], &["Wz", "Wk"]);
    fails(&["weighting", "Wk", "--at", "-1"], &["-1"]);
    fails(&["weighting", "Wk", "--at", "abc"], &["abc"]);
    fails(
        &words("time fairley-griffin-1989 --input seat --output upper_body_z --duration 1"),
        &["--sine"],
    );
    fails(
        &words(
            "time fairley-griffin-1989 --input seat --output upper_body_z --sine 0,1 --duration 1",
        ),
        &["frequency"],
    );
    fails(
        &words(
            "time fairley-griffin-1989 --input seat --output upper_body_z --sine 5,1 --duration 1 --settle 2",
        ),
        &["settle"],
    );
    fails(
        &words(
            "time fairley-griffin-1989 --input seat --output upper_body_z --record /nonexistent/dir/a.csv --duration 1",
        ),
        &["/nonexistent/dir/a.csv"],
    );
}

#[test]
fn help_lists_every_option_with_its_default() {
    let frf = ok(&["frf", "--help"]);
    assert_mentions(
        &frf,
        &[
            "--input",
            "--axis",
            "--output",
            "--from",
            "--to",
            "--points",
            "--damping",
            "--quantity",
            "--grid",
            "--json",
            "--csv",
            "--quiet",
            "[default: 0.5]",
            "[default: 80]",
            "[default: 200]",
            "[default: none]",
            "[default: transmissibility]",
            "[default: log]",
            "[default: z]",
            "apparent-mass",
            "phase_deg",
        ],
    );
    let time = ok(&["time", "--help"]);
    assert_mentions(
        &time,
        &[
            "--sine",
            "--record",
            "--duration",
            "--settle",
            "--dt",
            "--weighting",
            "--csv",
            "--json",
            "[default: 0]",
        ],
    );
    let w = ok(&["weighting", "--help"]);
    assert!(w.contains("--at") && w.contains("Wk"), "{w}");
}

/// `frf`'s heading says what damping the curve has: with `--damping none` (the default) a
/// model with dampers is damped by its own, named; one without has none.
#[test]
fn the_frf_heading_names_the_models_own_dampers() {
    let heading = |line: &str| ok(&words(line)).lines().next().unwrap().to_string();
    let own = heading("frf fairley-griffin-1989 --input seat --axis z --quantity apparent-mass");
    assert!(
        own.contains("(damping the model's own dampers: c,"),
        "{own}"
    );
    let none = heading("frf thesis-9dof --input seat --axis z --output head_z");
    assert!(
        none.contains("(damping none: the model has no dampers,"),
        "{none}"
    );
    let v = json(&words(
        "frf fairley-griffin-1989 --input seat --axis z --quantity apparent-mass --json",
    ));
    assert_eq!(v["damping"], "none");
    assert_eq!(v["damping_label"], "the model's own dampers: c");
}

/// `frf --csv` names the magnitude's unit in its header, for each quantity.
#[test]
fn frf_csv_headers_carry_the_units() {
    for (quantity, unit) in [("apparent-mass", "kg"), ("impedance", "N_s_per_m")] {
        let text = ok(&words_with(
            "frf fairley-griffin-1989 --input seat --quantity {} --points 3 --csv",
            &[quantity],
        ));
        let header = text.lines().next().unwrap();
        assert_eq!(header, format!("frequency_hz,magnitude_{unit},phase_deg"));
    }
}

/// Writes a record of `sqrt(2) sin(2 pi 100 t)` (r.m.s. 1 m/s^2) sampled at 1 kHz over
/// 2 s into `dir`, and returns its path.
fn unit_rms_record(dir: &std::path::Path) -> String {
    std::fs::create_dir_all(dir).expect("temp dir");
    let path = dir.join("sine-1khz.csv");
    let mut text = String::from("time_s,accel_m_s2\n");
    for i in 0..=2000 {
        let t = i as f64 / 1000.0;
        text.push_str(&format!("{t},{}\n", 2f64.sqrt() * (TAU * 100.0 * t).sin()));
    }
    std::fs::write(&path, text).expect("write");
    path.to_str().unwrap().to_string()
}

/// `time --record` steps at the record's own interval: the r.m.s. of the input is that of
/// its samples. By hand: the trapezoidal mean square over T = 2 s with dt = 1 ms is
/// (dt / T) sum 2 sin^2(2 pi k / 10) (both ends are at sin 0 = 0), and sin^2 over the 2000
/// equally spaced phases of 200 whole periods sums to 2000 / 2, so it is
/// (1e-3 / 2) 2 (1000) = 1. The old step, 1/20 of thesis-9dof's shortest period (0.47 ms),
/// resampled the record by linear interpolation and reported 0.968. With `--weighting` the
/// step stays the record's too.
#[test]
fn time_record_keeps_its_own_time_step() {
    let dir = std::env::temp_dir().join(format!("humanvib-cli-rec-{}", std::process::id()));
    let record = unit_rms_record(&dir);
    let base = words_with(
        "time thesis-9dof --input seat --output head_z --record {} --duration 2 --json",
        &[&record],
    );
    for extra in [&[][..], &["--weighting", "Wk"]] {
        let v = json(&[&base[..], extra].concat());
        let dt = v["time_step_s"].as_f64().unwrap();
        assert!((dt - 1e-3).abs() < 1e-15, "{extra:?}: {dt}");
        let rms = v["rms"]["input_m_s2"].as_f64().unwrap();
        assert!((rms - 1.0).abs() < 1e-9, "{extra:?}: {rms}");
        assert_eq!(numbers(&v["time_s"]).len(), 2001);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A `--dt` longer than the duration, than the record's interval, than 1/10 of the sine's
/// period, or leaving no step after `--settle` is exit 2 naming the value and the limit,
/// where it used to be clamped to the duration (one step, an r.m.s. of 0) or to skip the
/// record's samples.
#[test]
fn time_refuses_a_too_coarse_dt() {
    let dir = std::env::temp_dir().join(format!("humanvib-cli-dt-{}", std::process::id()));
    let record = unit_rms_record(&dir);
    let run = |signal: [&str; 2], extra: &[&str], needles: &[&str]| {
        let args = [
            &["time", FG, "--input", "seat", "--output", "upper_body_z"][..],
            &signal,
            &["--duration", "2"],
            extra,
        ]
        .concat();
        fails(&args, needles);
    };
    let rec = ["--record", record.as_str()];
    run(
        rec,
        &["--dt", "3"],
        &["time step 3 s", "at most 2 s", "duration"],
    );
    run(
        rec,
        &["--dt", "0.002"],
        &["0.002 s", "at most 0.001 s", "record"],
    );
    run(
        rec,
        &["--dt", "0.001", "--settle", "1.9995"],
        &["0.001 s", "at most 0.0005 s", "settle"],
    );
    run(
        ["--sine", "10,1"],
        &["--dt", "0.011"],
        &["0.011 s", "at most 0.01 s", "sine"],
    );
    // At the limits the steps are taken.
    for (signal, dt, samples) in [(rec, "0.001", 2001), (["--sine", "10,1"], "0.01", 201)] {
        let args = [
            &["time", FG, "--input", "seat", "--output", "upper_body_z"][..],
            &signal,
            &["--duration", "2", "--dt", dt, "--json"],
        ]
        .concat();
        let v = json(&args);
        assert_eq!(numbers(&v["time_s"]).len(), samples, "{dt}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
