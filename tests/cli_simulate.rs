//! `humanvib simulate`: the JSON interface's keys, the CSV, the meaning of `--sine
//! AMP,FREQ` and `--initial`, and the errors. Expected values come from hand derivations
//! (a pendulum's energy, a sine's amplitude), not from the program's output.

mod common;
use common::{assert_keys, humanvib, json, numbers, ok, words, words_with};

const CART: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/simulation/cart-pendulum.hvm"
);

#[test]
fn simulate_json_has_the_interface_keys_and_the_model_s_names() {
    let v = json(&words_with(
        "simulate {} --duration 0.5 --initial th1=60deg,th2=-30deg --output-step 0.1 --json",
        &[CART],
    ));
    assert_keys(
        &v,
        "model time_s outputs coordinates energy_j coordinate_units",
    );
    assert_eq!(v["model"], "cart-pendulum");
    let t = numbers(&v["time_s"]);
    assert_eq!(t.len(), 6);
    assert!((t[5] - 0.5).abs() < 1e-12);
    let th1 = numbers(&v["coordinates"]["th1"]);
    assert!((th1[0] - 60f64.to_radians()).abs() < 1e-15);
    assert_eq!(v["coordinate_units"]["x"], "m");
    assert_eq!(v["coordinate_units"]["th2"], "rad");
    // Released at rest: V = -g (m1 + m2) l1 cos th1 - g m2 l2 cos th2, the spring slack.
    let e0 = -9.81 * (2.0 * 0.5 * 60f64.to_radians().cos() + 0.5 * (-30f64).to_radians().cos());
    for e in numbers(&v["energy_j"]) {
        assert!((e - e0).abs() < 1e-7 * e0.abs(), "{e} vs {e0}");
    }
    // tip_x = x + l1 sin th1 + l2 sin th2, as written.
    let tip = numbers(&v["outputs"]["tip_x"]);
    let x = numbers(&v["coordinates"]["x"]);
    let th2 = numbers(&v["coordinates"]["th2"]);
    for k in 0..t.len() {
        let want = x[k] + 0.5 * th1[k].sin() + 0.5 * th2[k].sin();
        assert!((tip[k] - want).abs() < 1e-14);
    }
}

#[test]
fn simulate_csv_has_one_labelled_column_per_series() {
    let text = ok(&words_with(
        "simulate {} --duration 1 --initial th1=0.5 --output-step 0.25 --csv",
        &[CART],
    ));
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "time_s,coordinate.x,coordinate.th1,coordinate.th2,rate.x,rate.th1,rate.th2,\
         output.tip_x,output.tip_z,energy_j,work_in_j,dissipated_j"
    );
    assert_eq!(lines.len(), 1 + 5);
    for line in &lines[1..] {
        let row: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(row.len(), 12);
        // The wall is still and nothing is damped: no work, nothing dissipated.
        assert_eq!((row[10], row[11]), (0.0, 0.0), "{line}");
        assert!(row.iter().all(|x| x.is_finite()));
    }
    assert!(lines[1].starts_with("0.0,0.0,0.5,"), "{}", lines[1]);
}

/// A damped model on a moving seat: `work_in_j` and `dissipated_j` beside `energy_j` in the
/// JSON, the CSV and the text, and `energy_j - work_in_j + dissipated_j` constant (to 3e-10
/// of the joules moved, measured 1.1e-10; Fairley and Griffin's one mode, 2 m/s^2 at 5 Hz for
/// 1 s).
#[test]
fn simulate_reports_the_supports_work_and_the_dissipated_energy_in_every_form() {
    let args = words(
        "simulate fairley-griffin-1989 --input seat --axis z --sine 2,5 --duration 1 --output-step 0.05",
    );
    let v = json(&[&args[..], &["--json"]].concat());
    let (e, w, d) = (
        numbers(&v["energy_j"]),
        numbers(&v["work_in_j"]),
        numbers(&v["dissipated_j"]),
    );
    assert_eq!((w.len(), d.len()), (e.len(), e.len()));
    assert_eq!((w[0], d[0]), (0.0, 0.0));
    let scale = w.iter().chain(&d).fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(scale > 0.1 && d[d.len() - 1] > 0.1, "{w:?} {d:?}");
    for k in 0..e.len() {
        let drift = (e[k] - w[k] + d[k]) - e[0];
        assert!(drift.abs() < 3e-10 * scale, "{k}: {drift} of {scale}");
    }
    let csv = ok(&[&args[..], &["--csv"]].concat());
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(
        header[header.len() - 3..],
        ["energy_j", "work_in_j", "dissipated_j"]
    );
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(last[last.len() - 2..], [w[w.len() - 1], d[d.len() - 1]]);
    let text = ok(&args);
    let table_header = text.lines().find(|l| l.contains("time_s")).unwrap();
    let columns: Vec<&str> = table_header.split_whitespace().collect();
    assert_eq!(
        columns[columns.len() - 3..],
        ["energy_j", "work_in_j", "dissipated_j"],
        "{text}"
    );
}

#[test]
fn simulate_sine_is_amplitude_then_frequency_as_a_support_acceleration() {
    let v = json(&words_with(
        "simulate {} --input wall --axis x --sine 2,0.5 --duration 1 --output-step 0.125 --json",
        &[CART],
    ));
    assert_eq!(v["signal"]["amplitude_m_s2"], 2.0);
    assert_eq!(v["signal"]["frequency_hz"], 0.5);
    // The wall moves as `time` moves a support: a = A sin(wt), d = -A/w^2 sin(wt).
    let w = std::f64::consts::TAU * 0.5;
    let t = numbers(&v["time_s"]);
    let a = numbers(&v["support_acceleration_m_s2"]);
    let d = numbers(&v["support_displacement_m"]);
    for k in 0..t.len() {
        assert!((a[k] - 2.0 * (w * t[k]).sin()).abs() < 1e-12);
        assert!((d[k] + 2.0 / (w * w) * (w * t[k]).sin()).abs() < 1e-12);
    }
}

#[test]
fn simulate_refuses_unknown_names_with_exit_status_2() {
    for (args, message) in [
        (
            vec!["--initial", "phi=1"],
            "no coordinate `phi`; its coordinates are: x, th1, th2",
        ),
        (
            vec!["--input", "seat", "--sine", "1,2"],
            "no support `seat`",
        ),
        (
            vec!["--input", "wall", "--sine", "1,0"],
            "the frequency must be > 0 Hz",
        ),
        (vec!["--initial", "th1"], "expected COORD=VALUE"),
    ] {
        let mut all = vec!["simulate", CART, "--duration", "0.1"];
        all.extend(args);
        let o = humanvib(&all);
        assert_eq!(o.status.code(), Some(2), "{all:?}");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(stderr.contains(message), "{all:?}: {stderr}");
    }
}

#[test]
fn simulate_record_is_read_as_time_reads_it_and_integrated_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ramp.csv");
    // `time`'s record format: a header, then time in s and acceleration in m/s^2.
    std::fs::write(&path, "time_s,accel_m_s2\n0,1\n1,1\n").unwrap();
    let v = json(&words_with(
        "simulate {} --input wall --axis x --record {} --duration 1.5 --output-step 0.5 --json",
        &[CART, path.to_str().unwrap()],
    ));
    assert_eq!(v["signal"]["samples"], 2);
    // A constant 1 m/s^2 for 1 s from rest: d = t^2 / 2, then 1 m/s onwards.
    let d = numbers(&v["support_displacement_m"]);
    for (got, want) in d.iter().zip([0.0, 0.125, 0.5, 1.0]) {
        assert!((got - want).abs() < 1e-15, "{d:?}");
    }
}
