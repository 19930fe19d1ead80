//! End-to-end tests of the `humanvib` binary: output, JSON interface, exit statuses.
//!
//! Expected values come from the thesis's printed parameters (Tables 3.6 and 3.7) and from
//! hand derivations noted at each check, never from the program's own output.

use std::f64::consts::TAU;
use std::process::{Command, Output};

use serde_json::Value;

mod common;
use common::{assert_mentions, humanvib, json, matrix, numbers, ok, strings, words};

/// Thesis Table 3.7: legs, pelvis, central torso, upper torso with the arms, head (kg).
const M1: f64 = 18.13;
const M2: f64 = 8.06;
const M3: f64 = 9.70;
/// The lumped upper torso M3 + M4 + M5 + M6 + M7 of the 9-DOF model.
const M4_LUMPED: f64 = 14.76;
const M5: f64 = 2.80;
/// The 11-DOF model: upper torso alone, upper arms, lower arms (kg); arm lengths (m).
const M4_ALONE: f64 = 10.395;
const M6: f64 = 2.092;
const M7: f64 = 2.276;
const L1: f64 = 0.312;
const L2: f64 = 0.389;
const G: f64 = 9.81;
/// Thesis Table 3.6: the legs' vertical spring to the floor, K[z1,z1] (N/m).
const K1V: f64 = 209_860.0;
/// The thesis's lowest natural frequency of the 9-DOF model (Hz).
const THESIS_F1: f64 = 17.123;

const KEYS: [&str; 6] = [
    "model",
    "coordinates",
    "frequencies_hz",
    "mass",
    "stiffness",
    "mode_shapes",
];

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("stderr is UTF-8")
}

fn assert_close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what}: {actual} is not within {tolerance} of {expected}"
    );
}

/// Square `n`×`n` and symmetric to round-off.
fn assert_symmetric(m: &[Vec<f64>], n: usize, what: &str) {
    assert_eq!(m.len(), n, "{what}: rows");
    let scale = m.iter().flatten().fold(0.0_f64, |a, x| a.max(x.abs()));
    for (i, row) in m.iter().enumerate() {
        assert_eq!(row.len(), n, "{what}: row {i}");
        for j in 0..n {
            assert_close(
                m[i][j],
                m[j][i],
                1e-12 * scale,
                &format!("{what}[{i}][{j}]"),
            );
        }
    }
}

/// Checks the parts of `modes NAME --json` common to every model, and returns it.
fn checked_modes_json(name: &str, coordinates: &[&str]) -> Value {
    let v = json(&["modes", name, "--json"]);
    let object = v.as_object().expect("one JSON object");
    for key in KEYS {
        assert!(object.contains_key(key), "key `{key}` missing");
    }
    assert_eq!(v["model"], name);
    assert_eq!(strings(&v["coordinates"]), coordinates);
    let n = coordinates.len();

    let f = numbers(&v["frequencies_hz"]);
    assert_eq!(f.len(), n);
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "not ascending: {f:?}");
    assert!(f[0] > 0.0, "{f:?}");

    let mass = matrix(&v["mass"]);
    let stiffness = matrix(&v["stiffness"]);
    assert_symmetric(&mass, n, "mass");
    assert_symmetric(&stiffness, n, "stiffness");
    // Only the legs' vertical spring acts on z1.
    assert_close(stiffness[0][0], K1V, 1.0, "K[z1,z1]");
    // Point-mass legs: M[z1,z1] = m1.
    assert_close(mass[0][0], M1, 1e-9, "M[z1,z1]");

    let shapes: Vec<Vec<f64>> = matrix(&v["mode_shapes"]);
    assert_eq!(shapes.len(), n);
    for (k, shape) in shapes.iter().enumerate() {
        assert_eq!(shape.len(), n, "mode {k}");
        let peak = shape.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        assert_close(peak, 1.0, 1e-12, &format!("max |entry| of mode {k}"));
        assert!(
            shape.contains(&1.0),
            "mode {k}: largest entry is not +1: {shape:?}"
        );
        // Each shape solves K φ = ω² M φ with its own frequency: shapes and frequencies
        // are in the same order.
        let lambda = (TAU * f[k]).powi(2);
        let kphi: Vec<f64> = stiffness.iter().map(|r| dot(r, shape)).collect();
        let mphi: Vec<f64> = mass.iter().map(|r| dot(r, shape)).collect();
        let residual = kphi
            .iter()
            .zip(&mphi)
            .map(|(a, b)| (a - lambda * b).powi(2))
            .sum::<f64>()
            .sqrt();
        let size = dot(&kphi, &kphi).sqrt();
        assert!(
            residual <= 1e-6 * size,
            "mode {k}: residual {residual} of {size}"
        );
    }
    v
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The legs' vertical mode: z1 is held only by k1v and carries only m1, so
/// ω² = k1v / m1 with the shape e_z1; f = √(209860 / 18.13) / 2π = 17.123 Hz (the thesis).
fn assert_legs_mode(v: &Value, mode: usize) {
    let f = numbers(&v["frequencies_hz"])[mode];
    let hand = (K1V / M1).sqrt() / TAU;
    assert_close(f, hand, 1e-9 * hand, "legs mode, hand derivation");
    assert_close(
        f,
        THESIS_F1,
        1e-4 * THESIS_F1,
        "legs mode, the thesis's value",
    );
    let shape = numbers(&v["mode_shapes"][mode]);
    assert_eq!(shape[0], 1.0);
    assert!(shape[1..].iter().all(|x| x.abs() < 1e-9), "{shape:?}");
}

#[test]
fn modes_json_of_the_9dof_model() {
    let v = checked_modes_json(
        "thesis-9dof",
        &["z1", "x1", "z2", "x2", "z3", "x3", "z4", "x4", "z5"],
    );
    // Point masses in x-z: M = diag(m1, m1, m2, m2, m3, m3, m4, m4, m5).
    let diagonal = [M1, M1, M2, M2, M3, M3, M4_LUMPED, M4_LUMPED, M5];
    let mass = matrix(&v["mass"]);
    for (i, row) in mass.iter().enumerate() {
        for (j, &x) in row.iter().enumerate() {
            let expected = if i == j { diagonal[i] } else { 0.0 };
            assert_close(x, expected, 1e-9, &format!("M[{i}][{j}]"));
        }
    }
    assert_legs_mode(&v, 0);
}

#[test]
fn modes_json_of_the_11dof_model() {
    let v = checked_modes_json(
        "thesis-11dof",
        &[
            "z1", "x1", "z2", "x2", "z3", "x3", "z4", "x4", "z5", "th1", "th2",
        ],
    );
    let mass = matrix(&v["mass"]);
    // At the hanging operating point the arms move up and down with the upper torso.
    assert_close(mass[6][6], M4_ALONE + M6 + M7, 1e-9, "M[z4,z4]");
    // The two pendulum modes come first, then the legs' vertical mode.
    assert_legs_mode(&v, 2);

    // Hand derivation: the torso springs are ~10^6 N/m, so the shoulder barely moves at
    // pendulum frequencies; as a double pendulum on a fixed pivot (point masses m6 at l1/2
    // and m7 at l2/2 beyond the elbow, absolute angles), with a = l1/2 and b = l2/2:
    // M = [[m6 a² + m7 l1², m7 l1 b], [m7 l1 b, m7 b²]], K = g diag(m6 a + m7 l1, m7 b),
    // and det(K - λM) = 0 is a quadratic in λ. The moving pivot shifts both frequencies by
    // about (arm mass / torso mass) (f_pendulum / f_torso)², well below 1e-3.
    let (a, b) = (L1 / 2.0, L2 / 2.0);
    let (m11, m12, m22) = (M6 * a * a + M7 * L1 * L1, M7 * L1 * b, M7 * b * b);
    let (k11, k22) = (G * (M6 * a + M7 * L1), G * M7 * b);
    let qa = m11 * m22 - m12 * m12;
    let qb = -(k11 * m22 + k22 * m11);
    let qc = k11 * k22;
    let root = (qb * qb - 4.0 * qa * qc).sqrt();
    let lambdas = [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)];
    let f = numbers(&v["frequencies_hz"]);
    for (k, lambda) in lambdas.into_iter().enumerate() {
        let hand = lambda.sqrt() / TAU;
        assert_close(f[k], hand, 1e-3 * hand, &format!("pendulum mode {k}"));
    }
    // The pendulum modes move the arms, not the legs.
    for k in 0..2 {
        let shape = numbers(&v["mode_shapes"][k]);
        assert!(shape[9].abs().max(shape[10].abs()) == 1.0, "{shape:?}");
    }
}

/// The lines under `Natural frequencies (Hz):` in `name`'s section of the summary.
fn summary_frequencies(text: &str, name: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let heading = lines
        .iter()
        .position(|l| l.split_whitespace().next() == Some(name))
        .unwrap_or_else(|| panic!("no heading for {name}"));
    let start = heading
        + lines[heading..]
            .iter()
            .position(|l| l.trim() == "Natural frequencies (Hz):")
            .unwrap_or_else(|| panic!("no frequencies for {name}"));
    lines[start + 1..]
        .iter()
        .take_while(|l| !l.trim().is_empty())
        .flat_map(|l| l.split_whitespace())
        .map(String::from)
        .collect()
}

#[test]
fn summary_summarizes_every_model() {
    let text = ok(&["summary"]);
    let f9 = summary_frequencies(&text, "thesis-9dof");
    let f11 = summary_frequencies(&text, "thesis-11dof");
    assert_eq!(f9.len(), 9, "{f9:?}");
    assert_eq!(f11.len(), 11, "{f11:?}");
    for f in f9.iter().chain(&f11) {
        let (_, decimals) = f.split_once('.').expect("a decimal point");
        assert_eq!(decimals.len(), 3, "{f}");
        f.parse::<f64>().expect("a number");
    }
    assert_eq!(f9[0], format!("{THESIS_F1:.3}"));
    // The table names every coordinate, with its unit.
    assert!(text.contains("th2 [rad]"), "{text}");
    // Readable in a 100-column terminal.
    for line in text.lines() {
        assert!(line.chars().count() <= 100, "too wide: {line:?}");
    }
}

#[test]
fn no_arguments_write_the_report_and_print_its_path_last() {
    let dir = common::scratch("cli-report");
    let o = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .current_dir(&dir)
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let last = text.lines().last().expect("a path");
    assert!(last.starts_with("humanvib-report"), "{text}");
    let html = std::fs::read_to_string(dir.join(last)).expect("the report exists");
    assert!(html.to_ascii_lowercase().contains("<html"), "{html}");
    // --quiet keeps only the path.
    let o = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .current_dir(&dir)
        .args(["--quiet", "report", "--out", "q"])
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(text.lines().count(), 1, "{text}");
    assert!(
        text.starts_with('q') && dir.join(text.trim_end()).is_file(),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn modes_without_json_prints_the_table() {
    let text = ok(&["modes", "thesis-11dof"]);
    assert!(text.starts_with("thesis-11dof "), "{text}");
    assert_eq!(summary_frequencies(&text, "thesis-11dof").len(), 11);
    assert!(
        text.contains("f (Hz)") && text.contains("th1 [rad]"),
        "{text}"
    );
    assert!(!text.contains("thesis-9dof"), "{text}");
    assert!(text.lines().all(|l| l.chars().count() <= 100), "{text}");
}

#[test]
fn list_json_has_both_models() {
    let v = json(&["list", "--json"]);
    let models = v.as_array().expect("an array");
    for (name, dof) in [("thesis-9dof", 9), ("thesis-11dof", 11)] {
        let m = models
            .iter()
            .find(|m| m["name"] == name)
            .unwrap_or_else(|| panic!("{name} not listed"));
        assert_eq!(m["dof"], dof);
        assert_eq!(strings(&m["coordinates"]).len(), dof);
        assert!(!m["description"].as_str().expect("a string").is_empty());
    }
}

#[test]
fn list_prints_one_line_per_model() {
    let text = ok(&["list"]);
    let line = |name: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} not listed: {text}"))
            .to_string()
    };
    assert!(line("thesis-9dof").contains(" 9 dof "));
    assert!(line("thesis-11dof").contains(" 11 dof "));
}

/// The lines of the section under `title` in `text`, up to the next empty line.
fn section<'a>(text: &'a str, title: &str) -> Vec<&'a str> {
    text.lines()
        .skip_while(|l| *l != title)
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .collect()
}

/// `modes` text names the model's supports and outputs, and for a damped model gives each
/// mode's damping ratio and damped natural frequency. Fairley and Griffin's model is
/// published as 5 Hz and a damping ratio of 0.475 on a seat, output `upper_body_z`: damped,
/// 5 sqrt(1 - 0.475^2) = 4.39990 Hz. `list` text names each model's supports and outputs
/// under its line.
#[test]
fn modes_and_list_text_show_supports_outputs_and_damped_modes() {
    let text = ok(&["modes", "fairley-griffin-1989"]);
    assert_eq!(section(&text, "Supports:"), ["  seat"], "{text}");
    assert_eq!(section(&text, "Outputs:"), ["  upper_body_z"], "{text}");
    let damped = section(&text, "Damped modes, with the model's own dampers:");
    assert_eq!(damped[0].trim(), "dampers: c", "{text}");
    let row: Vec<&str> = damped[2].split_whitespace().collect();
    assert_eq!(row, ["1", "5.000", "0.475", "4.400"], "{text}");
    let text = ok(&["modes", "thesis-9dof"]);
    assert_eq!(
        section(&text, "Supports:"),
        ["  seat, backrest, floor"],
        "{text}"
    );
    assert!(!text.contains("Damped modes"), "no dampers: {text}");
    let text = ok(&["list"]);
    let lines: Vec<&str> = text.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.starts_with("fairley-griffin-1989 "))
        .expect("listed");
    assert_eq!(
        lines[at + 1].trim(),
        "supports: seat; outputs: upper_body_z",
        "{text}"
    );
}

#[test]
fn an_unknown_model_exits_2_naming_it_and_the_known_ones() {
    for args in [
        &["modes", "no-such-model"][..],
        &["modes", "no-such-model", "--json"],
    ] {
        let o = humanvib(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(o.stdout.is_empty(), "{args:?}: {}", stdout(&o));
        let err = stderr(&o);
        for needle in ["no-such-model", "thesis-9dof", "thesis-11dof"] {
            assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
        }
    }
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        &["--bogus"][..],
        &["modes", "thesis-9dof", "--bogus"],
        &["modes"],
        &["list", "extra"],
        &["no-such-command"],
    ] {
        let o = humanvib(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).is_empty(), "{args:?}");
    }
}

#[test]
fn help_describes_every_option() {
    let top = ok(&["--help"]);
    assert_mentions(
        &top,
        &words(
            "summary modes list report frf time weighting matrices anthropometry population --quiet --help --version",
        ),
    );
    let modes = ok(&["modes", "--help"]);
    for needle in ["<NAME>", "--json", "mode_shapes", "unit-max", "thesis-9dof"] {
        assert!(modes.contains(needle), "`{needle}` not in {modes}");
    }
    for key in KEYS {
        assert!(modes.contains(key), "`{key}` not in {modes}");
    }
    let list = ok(&["list", "--help"]);
    assert!(list.contains("--json"), "{list}");
    assert!(ok(&["summary", "--help"]).contains("--help"));
}

#[test]
fn a_model_file_runs_like_a_builtin_model() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/models/fairley-griffin-1989.hvm"
    );
    let v = json(&["modes", path, "--json"]);
    assert_eq!(v["model"], "fairley-griffin-1989");
    // One mass on k = m (2 pi 5 Hz)^2: 5 Hz by construction.
    assert_close(numbers(&v["frequencies_hz"])[0], 5.0, 1e-9, "f1");
}

#[test]
fn a_family_file_needs_a_variant_and_takes_one() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/models/thesis-seated.hvm"
    );
    let o = humanvib(&["modes", path]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("thesis-9dof"), "{}", stderr(&o));
    let v = json(&["modes", &format!("{path}:thesis-9dof"), "--json"]);
    // 0.01 % of the eigenvalue of the thesis's printed matrices.
    assert_close(numbers(&v["frequencies_hz"])[0], 17.123, 17.123e-4, "f1");
}

#[test]
fn a_broken_model_file_exits_2_with_position_line_and_caret() {
    let dir = common::scratch("cli-broken-model");
    let path = dir.join("broken.hvm");
    std::fs::write(&path, "pub model M {\n    parameters { m = 70 kgs; }\n}\n").expect("write");
    let p = path.display().to_string();
    let o = humanvib(&["modes", &p, "--json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).is_empty(), "nothing is written on error");
    let e = stderr(&o);
    assert!(e.contains(&format!("{p}:2:25: unknown unit `kgs`")), "{e}");
    assert!(
        e.contains("parameters { m = 70 kgs; }") && e.contains('^'),
        "{e}"
    );
    let missing = dir.join("missing.hvm").display().to_string();
    let o = humanvib(&["modes", &missing]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot read the file"),
        "{}",
        stderr(&o)
    );
    std::fs::remove_dir_all(&dir).ok();
}
