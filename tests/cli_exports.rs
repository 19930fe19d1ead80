//! `humanvib matrices` (every format read back), `anthropometry`, `population` and the
//! error paths of the exports.

mod common;
use common::{
    assert_keys, assert_rows, fails, humanvib, json, matrix, octave_or_skip, ok, read_npy, strings,
    words, words_with,
};

use std::path::{Path, PathBuf};
use std::process::Command;

/// Equal to the last bit, or within 1 ulp where one side went through serde_json's
/// default (not round-trip exact) float parser.
fn assert_same(a: &[Vec<f64>], b: &[Vec<f64>], what: &str) {
    assert_rows(a, b, what, |x, y| {
        (x - y).abs() <= 2.0 * f64::EPSILON * x.abs().max(y.abs())
    });
}

/// Runs `command`, which must succeed (`what` names it if it fails); its stdout.
fn stdout_of_success(command: &mut Command, what: &str) -> String {
    let out = command.output().expect("the command runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let status = out.status;
    assert!(
        status.success(),
        "{what} failed: {status}\n{stdout}\n{stderr}"
    );
    stdout.into_owned()
}

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("humanvib-cli-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// `humanvib matrices MODEL --format FORMAT --out OUT`, which prints nothing.
fn export(model: &str, format: &str, out: &Path) {
    let text = ok(&words_with(
        "matrices {} --format {} --out {}",
        &[model, format, out.to_str().unwrap()],
    ));
    assert!(text.is_empty(), "{text}");
}

/// The matrices every export writes, by their JSON keys.
#[rustfmt::skip]
const MATRIX_KEYS: [&str; 6] =
    ["mass", "stiffness", "damping", "support_mass", "support_stiffness", "support_damping"];

const MODELS: [&str; 3] = ["thesis-9dof", "thesis-11dof", "fairley-griffin-1989"];

#[test]
fn matrices_json_equals_modes_json() {
    for model in MODELS {
        let modes = json(&["modes", model, "--json"]);
        let m = json(&["matrices", model, "--format", "json"]);
        let header = [
            "model",
            "coordinates",
            "coordinate_units",
            "support_variables",
        ];
        for key in header.into_iter().chain(MATRIX_KEYS) {
            assert!(m.get(key).is_some(), "{model}: key `{key}` missing");
        }
        assert_eq!(m["model"], model);
        assert_eq!(m["coordinates"], modes["coordinates"]);
        assert_eq!(m["coordinate_units"], modes["coordinate_units"]);
        assert_eq!(m["mass"], modes["mass"]);
        assert_eq!(m["stiffness"], modes["stiffness"]);
        let n = strings(&m["coordinates"]).len();
        let vars = strings(&m["support_variables"]);
        assert_eq!(vars.len() % 2, 0);
        assert!(
            vars[0].ends_with(".x") && vars[1].ends_with(".z"),
            "{vars:?}"
        );
        for key in ["support_mass", "support_stiffness", "support_damping"] {
            let b = matrix(&m[key]);
            assert_eq!(b.len(), n, "{model} {key}");
            assert!(b.iter().all(|r| r.len() == vars.len()), "{model} {key}");
        }
    }
    // Fairley and Griffin: Ku = -k on seat.z, C = 2 zeta m omega.
    let m = json(&["matrices", "fairley-griffin-1989"]);
    assert_eq!(strings(&m["support_variables"]), ["seat.x", "seat.z"]);
    let w = std::f64::consts::TAU * 5.0;
    let ku = matrix(&m["support_stiffness"]);
    assert!(
        (ku[0][1] + 45.6 * w * w).abs() < 1e-9 * 45.6 * w * w,
        "{ku:?}"
    );
    let c = matrix(&m["damping"]);
    assert!((c[0][0] - 2.0 * 0.475 * 45.6 * w).abs() < 1e-9, "{c:?}");
}

/// One line of the tidy CSV export: matrix, row, column, value, unit.
type CsvEntry = (String, String, String, f64, String);

/// The lines of the tidy CSV export after its header, which is checked.
fn parse_tidy_csv(text: &str) -> Vec<CsvEntry> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("matrix,row,column,value,unit"));
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 5, "{l}");
            let value = f[3]
                .parse::<f64>()
                .unwrap_or_else(|_| panic!("a number: {l}"));
            (f[0].into(), f[1].into(), f[2].into(), value, f[4].into())
        })
        .collect()
}

/// `matrices --format csv` is one tidy table, `matrix,row,column,value,unit`, with every
/// entry of every matrix the JSON export has, by row and column name, in row-major order,
/// and each entry's unit: by hand, M's entries are kg between two lengths, kg*m between a
/// length and an angle and kg*m^2 between two angles; K's N/m, N/rad, N*m/rad; C's N*s/m,
/// N*s/rad, N*m*s/rad; the support variables are lengths.
#[test]
fn matrices_csv_is_one_tidy_table_with_units() {
    for model in MODELS {
        let m = json(&["matrices", model]);
        let entries = parse_tidy_csv(&ok(&["matrices", model, "--format", "csv"]));
        let coordinates = strings(&m["coordinates"]);
        let units = strings(&m["coordinate_units"]);
        let vars = strings(&m["support_variables"]);
        let angle = |names: &[String], i: usize| names == coordinates && units[i] == "rad";
        let mut at = 0;
        let uu = [
            "support_mass_uu",
            "support_stiffness_uu",
            "support_damping_uu",
        ];
        for key in MATRIX_KEYS.into_iter().chain(uu) {
            let rows = if key.ends_with("_uu") {
                &vars
            } else {
                &coordinates
            };
            let columns = if key.starts_with("support") {
                &vars
            } else {
                &coordinates
            };
            let values = matrix(&m[key]);
            let family = ["mass", "stiffness", "damping"]
                .into_iter()
                .find(|f| key.contains(f))
                .unwrap();
            for (r, row) in rows.iter().enumerate() {
                for (c, column) in columns.iter().enumerate() {
                    let (k, er, ec, v, unit) = &entries[at];
                    at += 1;
                    assert_eq!((k.as_str(), er, ec), (key, row, column), "{model}");
                    // To 1 ulp: the JSON side went through serde_json's float parser.
                    let ulp = f64::EPSILON * values[r][c].abs();
                    let what = format!("{model} {key} {row} {column}");
                    assert!((v - values[r][c]).abs() <= ulp, "{what}: {v}");
                    let angles = usize::from(angle(rows, r)) + usize::from(angle(columns, c));
                    let expected = match family {
                        "mass" => ["kg", "kg*m", "kg*m^2"],
                        "stiffness" => ["N/m", "N/rad", "N*m/rad"],
                        _ => ["N*s/m", "N*s/rad", "N*m*s/rad"],
                    }[angles];
                    assert_eq!(unit, expected, "{model} {key} {row} {column}");
                }
            }
        }
        assert_eq!(at, entries.len(), "{model}: nothing else in the table");
    }
    // The 11-DOF model's arm angles: th1 is an angle, z1 a length.
    let entries = parse_tidy_csv(&ok(&["matrices", "thesis-11dof", "--format", "csv"]));
    let unit = |key: &str, row: &str, column: &str| {
        let e = entries
            .iter()
            .find(|e| e.0 == key && e.1 == row && e.2 == column)
            .unwrap_or_else(|| panic!("{key} {row} {column}"));
        e.4.clone()
    };
    assert_eq!(unit("mass", "th1", "th1"), "kg*m^2");
    assert_eq!(unit("mass", "x4", "th1"), "kg*m");
    assert_eq!(unit("stiffness", "th1", "th1"), "N*m/rad");
}

/// pandas reads the CSV export in one call, `pd.read_csv`, into the five columns with the
/// values as floats. Skipped with a note where python3 with pandas is not installed.
#[test]
fn matrices_csv_reads_in_one_pandas_call() {
    let has_pandas = Command::new("python3")
        .args(["-c", "import pandas"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_pandas {
        eprintln!("note: python3 with pandas is not installed: the CSV is not read by pandas");
        return;
    }
    let dir = temp_dir("pandas");
    let path = dir.join("m.csv");
    export("thesis-9dof", "csv", &path);
    let script = "import sys, pandas as pd\n\
                  t = pd.read_csv(sys.argv[1])\n\
                  assert list(t.columns) == ['matrix', 'row', 'column', 'value', 'unit']\n\
                  assert t['value'].dtype == 'float64'\n\
                  m = t[(t.matrix == 'mass') & (t.row == 'z1') & (t.column == 'z1')]\n\
                  print(repr(float(m.value.iloc[0])), m.unit.iloc[0])\n";
    let stdout = stdout_of_success(
        Command::new("python3").args(["-c", script, path.to_str().unwrap()]),
        "python3",
    );
    // Thesis Table 3.7: the legs, 18.13 kg.
    assert_eq!(stdout.trim(), "18.13 kg");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn matrices_npy_reads_back_equal() {
    let dir = temp_dir("npy");
    for model in MODELS {
        let out = dir.join(model);
        export(model, "npy", &out);
        let m = json(&["matrices", model]);
        for key in MATRIX_KEYS {
            let (r, c, values) = read_npy(&out.join(format!("{key}.npy")));
            let expected = matrix(&m[key]);
            assert_eq!(r, expected.len(), "{model} {key}");
            let rows: Vec<Vec<f64>> = values.chunks(c.max(1)).map(<[f64]>::to_vec).collect();
            assert_same(
                &rows[..r.min(rows.len())],
                &expected,
                &format!("{model} {key}"),
            );
        }
        let names = std::fs::read_to_string(out.join("coordinates.txt")).expect("names");
        let names: Vec<String> = names.lines().map(String::from).collect();
        assert_eq!(names, strings(&m["coordinates"]));
        let vars = std::fs::read_to_string(out.join("support_variables.txt")).expect("vars");
        assert_eq!(
            vars.lines().map(String::from).collect::<Vec<_>>(),
            strings(&m["support_variables"])
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The matrix assigned to `name` in the script: the lines between `name = [` and `];`.
fn matlab_matrix(script: &str, name: &str) -> Vec<Vec<f64>> {
    let start = format!("{name} = [");
    let mut lines = script.lines().skip_while(|l| *l != start);
    assert!(lines.next().is_some(), "no `{start}` in the script");
    lines
        .take_while(|l| *l != "];")
        .map(|l| {
            l.split_whitespace()
                .map(|x| x.parse::<f64>().expect("a number"))
                .collect()
        })
        .collect()
}

#[test]
fn matrices_matlab_reads_back_equal_and_computes_the_frequencies() {
    let dir = temp_dir("matlab");
    for model in MODELS {
        let path = dir.join(format!("{model}.m"));
        export(model, "matlab", &path);
        let script = std::fs::read_to_string(&path).expect("the script");
        // Same as the standard output form.
        assert_eq!(script, ok(&["matrices", model, "--format", "matlab"]));
        let modes = json(&["modes", model, "--json"]);
        let m = json(&["matrices", model]);
        assert_same(&matlab_matrix(&script, "M"), &matrix(&modes["mass"]), "M");
        assert_same(
            &matlab_matrix(&script, "K"),
            &matrix(&modes["stiffness"]),
            "K",
        );
        for (name, key) in [
            ("C", "damping"),
            ("Mu", "support_mass"),
            ("Ku", "support_stiffness"),
            ("Cu", "support_damping"),
        ] {
            assert_same(&matlab_matrix(&script, name), &matrix(&m[key]), name);
        }
        assert!(script.contains("[V, D] = eig(K, M);"), "{script}");
        assert!(script.contains("f = sqrt(diag(D)) / (2*pi)"), "{script}");
        assert!(script.contains(&format!("model = '{model}';")), "{script}");
    }
    // %.17g: the legs' 18.13 kg prints with 17 significant digits.
    let script = ok(&["matrices", "thesis-9dof", "--format", "matlab"]);
    assert!(script.contains("\n  18.129999999999999 0 "), "{script}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The MATLAB script runs: Octave solves `eig(K, M)` with its own LAPACK and prints the
/// frequencies that `modes --json` gives, to the six decimals it prints. Skipped, with a
/// note, where Octave is not installed (Debian's `octave`), but failed under `CI=true`.
#[test]
fn matlab_export_runs_in_octave_and_prints_the_modes_frequencies() {
    let Some(octave) = octave_or_skip("the MATLAB export") else {
        return;
    };
    let dir = temp_dir("octave");
    for model in MODELS {
        let path = dir.join(format!("{}.m", model.replace('-', "_")));
        std::fs::write(&path, ok(&["matrices", model, "--format", "matlab"])).expect("write");
        let stdout = stdout_of_success(
            octave.command().args(["--norc", "--quiet"]).arg(&path),
            &format!("{model}: octave"),
        );
        let mut lines = stdout
            .lines()
            .skip_while(|l| *l != "Natural frequencies (Hz):");
        assert!(
            lines.next().is_some(),
            "{model}: no frequencies in\n{stdout}"
        );
        let mut octave_hz: Vec<f64> = lines
            .map(|l| l.trim().parse::<f64>().expect("a frequency"))
            .collect();
        octave_hz.sort_by(f64::total_cmp);
        let modes = json(&["modes", model, "--json"]);
        let hz: Vec<f64> = modes["frequencies_hz"]
            .as_array()
            .expect("frequencies")
            .iter()
            .map(|f| f.as_f64().expect("a number"))
            .collect();
        assert_eq!(octave_hz.len(), hz.len(), "{model}: {stdout}");
        for (i, (o, h)) in octave_hz.iter().zip(&hz).enumerate() {
            // %.6f rounds to 5e-7 Hz; two LAPACK paths agree far closer than that.
            assert!(
                (o - h).abs() <= 5e-7 + 1e-9 * h,
                "{model} mode {}: Octave {o} Hz, modes --json {h} Hz",
                i + 1
            );
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn export_errors_exit_2_and_write_nothing() {
    let dir = temp_dir("export-errors");
    fails(
        &words("matrices thesis-9dof --out /nonexistent/dir/x.json"),
        &["/nonexistent/dir/x.json"],
    );
    fails(
        &words("matrices thesis-9dof --format npy --out /nonexistent/dir/npy"),
        &["/nonexistent/dir/npy"],
    );
    fails(&["matrices", "thesis-9dof", "--format", "npy"], &["--out"]);
    fails(&["matrices", "thesis-9dof", "--format", "xml"], &["xml"]);
    let out = dir.join("x.json");
    fails(
        &["matrices", "no-such-model", "--out", out.to_str().unwrap()],
        &["no-such-model", "thesis-9dof"],
    );
    assert!(!out.exists(), "nothing is written on error");
    let broken = dir.join("broken.hvm");
    std::fs::write(
        &broken,
        "pub model M {\n    parameters { m = 70 kgs; }\n}\n",
    )
    .expect("write");
    fails(
        &words_with(
            "matrices {} --out {}",
            &[broken.to_str().unwrap(), out.to_str().unwrap()],
        ),
        &["unknown unit `kgs`"],
    );
    fails(
        &words_with(
            "frf {} --input seat --output x",
            &[broken.to_str().unwrap()],
        ),
        &["unknown unit `kgs`"],
    );
    assert!(!out.exists(), "nothing is written on error");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn anthropometry_json_and_text() {
    let v = json(&["anthropometry", "--json"]);
    assert_keys(
        &v,
        "segments joint_springs model_springs model_masses models",
    );
    assert_eq!(v["segments"].as_array().unwrap().len(), 15);
    assert_eq!(v["joint_springs"].as_array().unwrap().len(), 14);
    // Thesis Table 3.7: m1 = 18.13 kg (legs and feet), within 0.2 %.
    let m1 = v["model_masses"]["m1"].as_f64().unwrap();
    assert!((m1 - 18.13).abs() < 0.002 * 18.13, "{m1}");
    // The thesis-9dof's lowest mode, 17.12 Hz.
    let f = v["models"]["thesis-9dof"]["frequencies_hz"][0]
        .as_f64()
        .unwrap();
    assert!((f - 17.12).abs() < 0.05, "{f}");
    let text = ok(&["anthropometry"]);
    for table in ["3.1", "3.2", "3.3", "3.4", "3.6", "3.7"] {
        assert!(
            text.contains(&format!("Table {table}")),
            "Table {table}: {text}"
        );
    }
    // The standing body from the same chain: 13 vertical modes, the planar 26.
    for (name, dof) in [("standing-15seg", 13), ("standing-15seg-planar", 26)] {
        let f = v["models"][name]["frequencies_hz"].as_array().unwrap();
        assert_eq!(f.len(), dof, "{name}");
    }
    // Table 3.2, M2 = 0.549 kg: the neck from its radius rounded as printed (5.36 cm),
    // and 0.23 % heavier with the radius unrounded.
    let neck = |v: &serde_json::Value| {
        let s = v["segments"].as_array().unwrap();
        let n = s.iter().find(|s| s["name"] == "neck").unwrap();
        (n["a_m"].as_f64().unwrap(), n["mass_kg"].as_f64().unwrap())
    };
    let (a, m) = neck(&v);
    assert_eq!(a, 0.0536);
    assert!((m / 0.549 - 1.0).abs() < 2e-3, "{m}");
    assert_eq!(v["constants"]["girth_radii"], "printed");
    let exact = json(&["anthropometry", "--girth-radii", "exact", "--json"]);
    let (a, m) = neck(&exact);
    assert!((a - 0.337 / std::f64::consts::TAU).abs() < 1e-15);
    assert!((m / 0.549 - 1.0 - 0.0023).abs() < 1e-4, "{m}");
    assert_eq!(exact["constants"]["girth_radii"], "exact");
    // The preset's file gives the same report.
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/subjects/indian-male-50.toml"
    );
    let from_file = json(&["anthropometry", "--file", file, "--json"]);
    assert_eq!(from_file["models"], v["models"]);
}

#[test]
fn anthropometry_errors_exit_2() {
    let dir = temp_dir("anthropometry");
    fails(
        &["anthropometry", "--preset", "nobody"],
        &["nobody", "indian-male-50"],
    );
    fails(
        &["anthropometry", "--file", "/nonexistent/dims.toml"],
        &["/nonexistent/dims.toml"],
    );
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[dimensions]\nL34 = 1.0\n").expect("write");
    fails(
        &["anthropometry", "--file", bad.to_str().unwrap()],
        &["bad.toml", "line 2", "L34"],
    );
    fails(
        &words_with(
            "anthropometry --preset indian-male-50 --file {}",
            &[bad.to_str().unwrap()],
        ),
        &["--file"],
    );
    fails(
        &["population", "--model", "standing"],
        &["standing", "thesis-9dof"],
    );
    fails(&["population", "--subjects", "0"], &["--subjects"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn population_statistics_per_mode() {
    let args = words("population --subjects 200 --seed 7 --model thesis-9dof");
    let v = json(&[&args[..], &["--json"]].concat());
    assert_eq!(v["model"], "thesis-9dof");
    assert_eq!(v["subjects"], 200);
    let modes = v["modes"].as_array().expect("modes");
    assert_eq!(modes.len(), 9);
    for m in modes {
        let get = |k: &str| m[k].as_f64().unwrap();
        assert!(
            get("p5_hz") < get("mean_hz") && get("mean_hz") < get("p95_hz"),
            "{m}"
        );
        assert!(get("std_dev_hz") > 0.0, "{m}");
    }
    // The same seed, the same numbers; the text prints the table. --quiet changes nothing
    // on stdout (the bar is on stderr, and hidden without a terminal).
    assert_eq!(json(&[&args[..], &["--json"]].concat()), v);
    let text = ok(&[&args[..], &["--quiet"]].concat());
    assert!(
        text.contains("mean Hz") && text.contains("p95 Hz"),
        "{text}"
    );
    let o = humanvib(&args);
    assert!(o.stderr.is_empty(), "no progress bar without a terminal");
    // The standing body too: 13 vertical modes.
    let v = json(&words(
        "population --subjects 50 --model standing-15seg --json",
    ));
    assert_eq!(v["model"], "standing-15seg");
    assert_eq!(v["modes"].as_array().unwrap().len(), 13);
}

/// `modes --json` and `matrices --format json` report the static equilibrium by coordinate
/// and each spring's static force by spring, with units: for a mass slung on a string
/// between two anchors 30 cm away, springs 20 cm long unstressed (k = 2 kN/m), the string
/// rests straight with T = k 0.1 m = 200 N in each spring; a torsional spring's force is in
/// N*m.
#[test]
fn the_equilibrium_and_the_spring_forces_are_reported_by_name() {
    let dir = temp_dir("equilibrium");
    let file = dir.join("strung.hvm");
    std::fs::write(
        &file,
        "pub model Strung {
            parameters { m = 1 kg; k = 2 kN/m; kt = 3 N*m/rad; j = 0.01 kg*m^2; }
            coordinates { x, z, th: angle }
            supports { left, right }
            bodies { b: rigid(m, j) at (x, z), angle th; }
            springs {
                kl: sqrt((b.x - left.x + 30 cm)^2 + (b.z - left.z)^2) - 20 cm, stiffness k;
                kr: sqrt((b.x - right.x - 30 cm)^2 + (b.z - right.z)^2) - 20 cm, stiffness k;
                kt: b.angle - 10 deg;
            }
            operating_point settle { th = 5 deg; }
        }",
    )
    .unwrap();
    let path = file.to_str().unwrap();
    for args in [
        vec!["modes", path, "--json"],
        vec!["matrices", path, "--format", "json"],
    ] {
        let v = json(&args);
        let eq = v["equilibrium"].as_object().expect("an object");
        let mut keys: Vec<&String> = eq.keys().collect();
        keys.sort();
        assert_eq!(keys, ["th", "x", "z"]);
        assert!(eq["x"].as_f64().unwrap().abs() < 1e-12);
        assert!(eq["z"].as_f64().unwrap().abs() < 1e-12);
        // The torsional spring settles at its natural angle, 10 degrees.
        assert!((eq["th"].as_f64().unwrap() - 10f64.to_radians()).abs() < 1e-12);
        assert_eq!(strings(&v["coordinate_units"]), ["m", "m", "rad"]);
        let f = &v["spring_forces_n"];
        assert!((f["kl"].as_f64().unwrap() - 200.0).abs() < 1e-9, "{f}");
        assert!((f["kr"].as_f64().unwrap() - 200.0).abs() < 1e-9, "{f}");
        assert!(f["kt"].as_f64().unwrap().abs() < 1e-9, "{f}");
        let u = &v["spring_force_units"];
        assert_eq!(
            (u["kl"].as_str(), u["kt"].as_str()),
            (Some("N"), Some("N*m"))
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// `modes --json` gives each mode's decay rates beside its damping ratio, entry i that of
/// undamped mode i: Fairley and Griffin's one mode decays at 0.475 (2 pi 5 Hz); of
/// `seated-pendulum-backrest-damped`'s, the 68.3 Hz one (index 7) has ratio 0.80 and the top
/// two are overdamped, 1.228 and 1.248 as the modal projection of its damping has them
/// (`models/tests/damped_modes.rs`), with two real rates `r1`, `r2` each:
/// `zeta = (r1 + r2) / (2 sqrt(r1 r2))`, no damped frequency. An underdamped mode's rate is
/// `zeta w`, `w^2 = rate^2 + (2 pi f_d)^2`. Without dampers, every rate is 0.
#[test]
fn modes_json_gives_each_undamped_modes_decay_rates() {
    let tau = std::f64::consts::TAU;
    let v = json(&["modes", "fairley-griffin-1989", "--json"]);
    let rate = v["decay_rates_per_s"][0][0].as_f64().unwrap();
    assert!((rate - 0.475 * tau * 5.0).abs() < 1e-9, "{v}");
    let v = json(&["modes", "seated-pendulum-backrest-damped", "--json"]);
    let numbers = |key: &str| -> Vec<f64> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (f, zeta, fd) = (
        numbers("frequencies_hz"),
        numbers("damping_ratios"),
        numbers("damped_frequencies_hz"),
    );
    let rates = v["decay_rates_per_s"].as_array().unwrap();
    assert_eq!(rates.len(), f.len(), "{v}");
    for (i, rates) in rates.iter().enumerate() {
        let r: Vec<f64> = rates
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let what = format!("mode {i}: {r:?}, zeta {}, f_d {}", zeta[i], fd[i]);
        if zeta[i] > 1.0 {
            assert_eq!((r.len(), fd[i]), (2, 0.0), "{what}");
            let from_rates = (r[0] + r[1]) / (2.0 * (r[0] * r[1]).sqrt());
            assert!((from_rates - zeta[i]).abs() < 1e-12 * zeta[i], "{what}");
        } else {
            assert_eq!(r.len(), 1, "{what}");
            let from_rate = r[0] / (r[0] * r[0] + (tau * fd[i]).powi(2)).sqrt();
            assert!((from_rate - zeta[i]).abs() < 1e-12, "{what}");
        }
    }
    let n = f.len();
    assert!(
        (f[7] - 68.3).abs() < 0.05 && (zeta[7] - 0.798).abs() < 5e-4,
        "{f:?} {zeta:?}"
    );
    assert!((zeta[n - 2] - 1.228).abs() < 5e-4, "{zeta:?}");
    assert!((zeta[n - 1] - 1.248).abs() < 5e-4, "{zeta:?}");
    assert!(zeta[..n - 2].iter().all(|z| *z < 1.0), "{zeta:?}");
    let v = json(&["modes", "thesis-9dof", "--json"]);
    let rates = v["decay_rates_per_s"].as_array().unwrap();
    assert_eq!(rates.len(), 9);
    assert!(rates.iter().all(|r| r.as_array().unwrap() == &[0.0]), "{v}");
}

/// `modes --json` gives each mode's damping ratio and damped natural frequency, and names
/// the outputs and supports (as `list --json` does). Fairley and Griffin's model is
/// published as 5 Hz with a damping ratio of 0.475: damped, 5 sqrt(1 - 0.475^2) Hz. A model
/// without dampers has ratio 0 and its natural frequencies.
#[test]
fn modes_json_gives_damping_ratios_damped_frequencies_outputs_and_supports() {
    let v = json(&["modes", "fairley-griffin-1989", "--json"]);
    let zeta = v["damping_ratios"][0].as_f64().unwrap();
    assert!((zeta - 0.475).abs() < 1e-9, "{zeta}");
    let fd = v["damped_frequencies_hz"][0].as_f64().unwrap();
    assert!(
        (fd - 5.0 * (1.0 - 0.475f64 * 0.475).sqrt()).abs() < 1e-9,
        "{fd}"
    );
    assert_eq!(strings(&v["outputs"]), ["upper_body_z"]);
    assert_eq!(strings(&v["supports"]), ["seat"]);
    let v = json(&["modes", "thesis-9dof", "--json"]);
    let f = v["frequencies_hz"].as_array().unwrap();
    assert_eq!(v["damped_frequencies_hz"].as_array().unwrap(), f);
    assert!(
        v["damping_ratios"]
            .as_array()
            .unwrap()
            .iter()
            .all(|z| z == 0.0)
    );
    let list = json(&["list", "--json"]);
    let fg = list
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["name"] == "fairley-griffin-1989")
        .expect("listed");
    assert_eq!(strings(&fg["supports"]), ["seat"]);
    assert_eq!(strings(&fg["outputs"]), ["upper_body_z"]);
}

/// `population --model` accepts exactly the models its help lists: every built-in the
/// anthropometric chain builds, and not Fairley and Griffin's fitted model, which the help
/// names as excluded.
#[test]
fn population_accepts_exactly_the_models_its_help_lists() {
    let help = ok(&["population", "--help"]);
    let listed = help.replace('\n', " ");
    for m in humanvib_models::names() {
        let accepted = humanvib(&["population", "--model", m, "--subjects", "2"])
            .status
            .success();
        let seated_variant = m.starts_with("seated-");
        let named = listed.contains(m) || seated_variant;
        if m == "fairley-griffin-1989" {
            assert!(
                !accepted && listed.contains("not fairley-griffin-1989"),
                "{m}"
            );
        } else {
            assert!(
                accepted && named,
                "{m}: accepted {accepted}, in the help {named}"
            );
        }
    }
}
