//! `humanvib sensitivity` and `humanvib fit` from the command line: the tutorial's commands
//! run as written, its data file is its formula, the JSON keys are the interface, and user
//! mistakes exit 2 with the problem named and nothing written.

mod common;

use std::path::Path;

use common::{assert_keys, humanvib, humanvib_in, json, strings, tutorial_dir, words, words_with};

const DOC: &str = include_str!("../docs/calibration.md");

/// `humanvib fit` on the tutorial's model and apparent mass in `dir`, under seat motion,
/// with `rest` after.
fn fit_tutorial(dir: &Path, rest: &[&str]) -> std::process::Output {
    fit_am(dir, "seated-2dof.hvm", rest)
}

/// `humanvib fit` on `model` and the tutorial's apparent mass in `dir`, under seat
/// motion, with `rest` after.
fn fit_am(dir: &Path, model: &str, rest: &[&str]) -> std::process::Output {
    let mut args = vec![
        "fit",
        model,
        "--data",
        "seated-am.csv",
        "--quantity",
        "apparent-mass",
        "--input",
        "seat",
    ];
    args.extend_from_slice(rest);
    humanvib_in(dir, args)
}

/// The `humanvib ...` lines of the tutorial's `sh` blocks.
fn tutorial_commands() -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in DOC.lines() {
        if line.starts_with("```") {
            inside = line == "```sh";
            continue;
        }
        if inside && let Some(rest) = line.strip_prefix("humanvib ") {
            out.push(rest.split_whitespace().map(str::to_string).collect());
        }
    }
    out
}

#[test]
fn the_tutorials_commands_run_as_written() {
    let dir = tutorial_dir("tutorial");
    let commands = tutorial_commands();
    assert!(commands.len() >= 5, "{commands:?}");
    for args in &commands {
        let o = humanvib_in(&dir, args);
        assert!(
            o.status.success(),
            "humanvib {}: {}",
            args.join(" "),
            String::from_utf8_lossy(&o.stderr)
        );
    }
    assert!(dir.join("fitted.hvm").is_file());
    let page = std::fs::read_to_string(dir.join("fit-report/fit.html")).unwrap();
    assert!(page.contains("<svg") && page.contains("95 % interval"));
    // Each plot also as a figure file, named as docs/calibration.md says.
    for stem in [
        "seated2dof-seated-am-apparent-mass",
        "seated2dof-seated-am-apparent-mass-residual",
    ] {
        assert!(
            DOC.contains(stem.trim_end_matches("-residual")),
            "{stem} named"
        );
        for ext in ["svg", "pdf"] {
            let path = dir.join(format!("fit-report/figures/{stem}.{ext}"));
            let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(bytes.len() > 1000, "{}", path.display());
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The file is the tutorial's formula, to its six written digits.
#[test]
fn the_tutorials_data_are_its_formula() {
    let text = include_str!("../docs/calibration/seated-am.csv");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("frequency"))
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 79);
    for (i, row) in rows.iter().enumerate() {
        let f = 0.5 + 0.25 * i as f64;
        let w = std::f64::consts::TAU * f;
        let (mut re, mut im) = (9.0, 0.0);
        for (m, k, c) in [(36.0, 40e3, 1.1e3), (12.0, 150e3, 0.9e3)] {
            // m (k + iwc) / (k - w^2 m + iwc)
            let (a, b, d, e) = (k * m, w * c * m, k - w * w * m, w * c);
            let den = d * d + e * e;
            re += (a * d + b * e) / den;
            im += (b * d - a * e) / den;
        }
        let modulus = re.hypot(im) * (1.0 + 0.015 * (2.3 * f).sin());
        let phase = im.atan2(re).to_degrees() + 0.5 * (1.7 * f).cos();
        assert_eq!(row[0], f);
        assert!(
            (row[1] - modulus).abs() <= 5e-6 * modulus,
            "{f} Hz: {} vs {modulus}",
            row[1]
        );
        assert!(
            (row[2] - phase).abs() <= 5e-6 * phase.abs().max(1.0),
            "{f} Hz: {} vs {phase}",
            row[2]
        );
        assert!((row[3] - 0.02 * row[1]).abs() <= 1e-5 * row[1]);
    }
}

#[test]
fn sensitivity_json_has_the_interface_keys() {
    let v = json(&words(
        "sensitivity fairley-griffin-1989 --of apparent-mass --input seat --at 2,5 --json",
    ));
    assert_keys(&v, "model of params frequency_hz values normalized rows");
    assert_eq!(v["of"], "apparent-mass");
    assert_eq!(v["normalized"], false);
    let params = strings(&v["params"]);
    let values = v["values"].as_array().unwrap();
    assert_eq!(values.len(), 4, "modulus and phase at two frequencies");
    assert_eq!(values[0].as_array().unwrap().len(), params.len());
    assert_eq!(v["rows"][1]["quantity"], "phase_deg");
    let f = json(&words(
        "sensitivity thesis-9dof --of frequencies --params m1,k2v --json",
    ));
    assert!(f.get("frequency_hz").is_none());
    assert_eq!(f["values"].as_array().unwrap().len(), 9);
    assert_eq!(strings(&f["params"]), ["m1", "k2v"]);
}

/// A pure mass on a spring, its frequency exactly 1 Hz: k = (2 pi)^2 m, the value the
/// response's `(2 pi f)^2` computes, so that the undamped system is singular there.
const RESONANT: &str = "pub model R { parameters { m = 1 kg; k = 39.47841760435743 N/m; c = 1 N*s/m; } \
    coordinates { z } supports { seat } bodies { body: point(m) at (0 m, z); } \
    springs { k: body.z - seat.z; } outputs { body_z: body.z; } }";

#[test]
fn user_mistakes_exit_2_naming_the_problem_and_write_nothing() {
    let dir = tutorial_dir("mistakes");
    let run = |args: &[&str]| humanvib_in(&dir, args);
    std::fs::write(dir.join("bad.csv"), "frequency_hz,modulus_kg\n1,2\n2,x\n").unwrap();
    std::fs::write(dir.join("empty.csv"), "# nothing\n").unwrap();
    let mut one = std::fs::read_to_string(dir.join("seated-am.csv")).unwrap();
    one = one.lines().take(4).collect::<Vec<_>>().join("\n") + "\n1,1,0,0.1\n";
    std::fs::write(
        dir.join("at-1hz.csv"),
        one.replace("modulus_kg", "modulus_1")
            .replace("sd_kg", "sd_1"),
    )
    .unwrap();
    std::fs::write(dir.join("r.hvm"), RESONANT.replace("c = 1 N*s/m; ", "")).unwrap();
    let base = words(
        "fit seated-2dof.hvm --quantity apparent-mass --input seat --out out.hvm --report rep",
    );
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--data", "seated-am.csv", "--free", "k1,kx"],
            "no parameter `kx`",
        ),
        (vec!["--data", "bad.csv", "--free", "k1"], "bad.csv:3:3"),
        (
            vec!["--data", "seated-am.csv", "--free", "k1", "--input", "seat"],
            "--input names `seat` twice",
        ),
        (vec!["--data", "empty.csv", "--free", "k1"], "no header"),
        (vec!["--data", "missing.csv", "--free", "k1"], "missing.csv"),
        (
            vec![
                "--data",
                "seated-am.csv",
                "--free",
                "k1",
                "--bounds",
                "k1=1:2",
            ],
            "k1",
        ),
    ];
    for (extra, expected) in cases {
        let mut args: Vec<&str> = base.to_vec();
        args.extend(extra);
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(
            !dir.join("out.hvm").exists() && !dir.join("rep").exists(),
            "{args:?} wrote"
        );
    }
    let o = run(&words(
        "fit r.hvm --data at-1hz.csv --quantity transmissibility --output body_z --input seat --free k --out out.hvm",
    ));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("1 Hz"), "{err}");
    assert!(!dir.join("out.hvm").exists());
    let o = humanvib(&words(
        "sensitivity thesis-9dof --of frequencies --params k_nope",
    ));
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("k_nope"));
    // The seat's vertical motion does not move the torso fore and aft: a modulus of 0 has
    // no derivative, and that is said, not printed as NaN.
    let o = humanvib(&words(
        "sensitivity thesis-9dof --of transmissibility --input seat --output upper_torso_x --at 3 --params k2v --json",
    ));
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    assert!(String::from_utf8_lossy(&o.stderr).contains("the modulus is 0"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn parameters_acting_only_as_a_product_are_named_not_fitted() {
    let dir = tutorial_dir("product");
    let text = std::fs::read_to_string(dir.join("seated-2dof.hvm"))
        .unwrap()
        .replace(
            "k1: upper.z - seat.z;",
            "ka: upper.z - seat.z, stiffness k1 * kb;",
        )
        .replace("m0 = 8 kg;", "m0 = 8 kg; kb = 100 %;");
    std::fs::write(dir.join("p.hvm"), text).unwrap();
    let o = fit_am(&dir, "p.hvm", &["--free", "k1,kb,c1", "--out", "out.hvm"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("`k1`, `kb` act only together"), "{err}");
    assert!(!dir.join("out.hvm").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `fit --out` writes the model with the fitted values: its matrices, read back by
/// `matrices`, are the tutorial model's by hand at them. With the upper body (m1, k1, c1)
/// on its own spring and damper to the seat and the viscera (m2, k2, c2) likewise, the
/// pelvis (m0) moving with the seat, x = (z1, z2), u = (seat.x, seat.z): M = diag(m1, m2),
/// K = diag(k1, k2), C = diag(c1, c2), Ku = [0 -k1; 0 -k2], Kuu = [0 0; 0 k1 + k2] (and C's
/// alike), Muu = [0 0; 0 m0], Mu = 0; each body sinks by its weight over its spring.
#[test]
fn the_fitted_model_file_reads_back_with_the_fitted_values() {
    let dir = tutorial_dir("readback");
    let o = fit_tutorial(&dir, &["--free", "m1,k1,c1", "--json", "--out", "f.hvm"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let fitted = |name: &str| {
        let p = v["params"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name);
        p.unwrap_or_else(|| panic!("{name} in {v}"))["value"]
            .as_f64()
            .unwrap()
    };
    let (m1, k1, c1) = (fitted("m1"), fitted("k1"), fitted("c1"));
    // The fit moved them from the file's starting values.
    for (value, start) in [(m1, 30.0), (k1, 30e3), (c1, 800.0)] {
        assert!((value / start - 1.0).abs() > 1e-3, "{value} from {start}");
    }
    let (m0, m2, k2, c2, g) = (8.0, 15.0, 100e3, 600.0, 9.81);
    let back = json(&[
        "matrices",
        dir.join("f.hvm").to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(strings(&back["coordinates"]), ["z1", "z2"]);
    assert_eq!(strings(&back["support_variables"]), ["seat.x", "seat.z"]);
    let expected: [(&str, Vec<Vec<f64>>); 9] = [
        ("mass", vec![vec![m1, 0.0], vec![0.0, m2]]),
        ("stiffness", vec![vec![k1, 0.0], vec![0.0, k2]]),
        ("damping", vec![vec![c1, 0.0], vec![0.0, c2]]),
        ("support_mass", vec![vec![0.0; 2]; 2]),
        ("support_stiffness", vec![vec![0.0, -k1], vec![0.0, -k2]]),
        ("support_damping", vec![vec![0.0, -c1], vec![0.0, -c2]]),
        ("support_mass_uu", vec![vec![0.0; 2], vec![0.0, m0]]),
        (
            "support_stiffness_uu",
            vec![vec![0.0; 2], vec![0.0, k1 + k2]],
        ),
        ("support_damping_uu", vec![vec![0.0; 2], vec![0.0, c1 + c2]]),
    ];
    let close = |got: f64, want: f64, what: &str| {
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{what}: {got} vs {want}"
        );
    };
    for (key, want) in expected {
        let got = common::matrix(&back[key]);
        assert_eq!(got.len(), want.len(), "{key}");
        for (r, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g.len(), w.len(), "{key}[{r}]");
            for (c, (g, w)) in g.iter().zip(w).enumerate() {
                close(*g, *w, &format!("{key}[{r}][{c}]"));
            }
        }
    }
    let number = |key: &str, name: &str| back[key][name].as_f64().expect("a number");
    close(number("equilibrium", "z1"), -m1 * g / k1, "z1 at rest");
    close(number("equilibrium", "z2"), -m2 * g / k2, "z2 at rest");
    close(number("spring_forces_n", "k1"), -m1 * g, "k1's force");
    close(number("spring_forces_n", "k2"), -m2 * g, "k2's force");
    assert_keys(
        &v,
        "model params correlation data iterations evaluations stop",
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// What a user does with the thesis's undamped 9-DOF model: its own transmissibilities
/// written by `frf --csv`, read back by `fit` with five springs started 30 % off
/// (`--start`) and one `--output` per data set, return the springs of Table 3.6 to 1e-6.
#[test]
fn the_undamped_9dof_model_comes_back_from_its_own_frf_csv_files() {
    let dir = tutorial_dir("refit");
    let outputs = ["head_z", "pelvis_z", "upper_torso_z"];
    for o in outputs {
        let args = words_with(
            "frf thesis-9dof --input seat --output {} --from 1 --to 60 --points 120 --csv -q",
            &[o],
        );
        let out = humanvib(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::write(dir.join(format!("{o}.csv")), out.stdout).unwrap();
    }
    // Table 3.6, N/m.
    let printed = [
        ("k2v", 2140.37e3),
        ("k32", 578.66e3),
        ("k42", 714.77e3),
        ("k54", 261.90e3),
        ("k4v", 793.07e3),
    ];
    let start: Vec<String> = printed
        .iter()
        .enumerate()
        .map(|(i, (n, v))| format!("{n}={}", v * if i % 2 == 0 { 1.3 } else { 0.7 }))
        .collect();
    let paths: Vec<String> = outputs
        .iter()
        .map(|o| dir.join(format!("{o}.csv")).display().to_string())
        .collect();
    let start = start.join(",");
    let mut args = vec![
        "fit",
        "thesis-9dof",
        "--input",
        "seat",
        "--quantity",
        "transmissibility",
        "--free",
        "k2v,k32,k42,k54,k4v",
        "--start",
        &start,
        "--json",
    ];
    for (p, o) in paths.iter().zip(outputs) {
        args.extend(["--data", p.as_str(), "--output", o]);
    }
    let j = json(&args);
    for (p, (name, truth)) in j["params"].as_array().unwrap().iter().zip(printed) {
        assert_eq!(p["name"], name);
        assert!(
            (p["start"].as_f64().unwrap() / truth - 1.0).abs() > 0.29,
            "{p}"
        );
        let rel = (p["value"].as_f64().unwrap() / truth - 1.0).abs();
        assert!(rel < 1e-6, "{name}: {rel:e}");
    }
    assert!(j["bands"].as_u64().unwrap() > 1, "{j}");
    assert!(j["direct_rms"].as_f64().unwrap() > 1e-3, "{j}");
    // A --start that names no parameter, or is no number, is the user's to see.
    for bad in ["kx=1", "k2v=abc", "k2v"] {
        let mut a = args.clone();
        let i = a.iter().position(|s| *s == start.as_str()).unwrap();
        a[i] = bad;
        let o = humanvib(&a);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(String::from_utf8_lossy(&o.stderr).contains(bad), "{bad}");
    }
}

/// The tutorial's pictures are the fit report's: its modulus and phase plot, and its
/// residuals, of the fit with the masses free (`HUMANVIB_BLESS=1` rewrites them).
#[test]
fn the_tutorials_pictures_are_the_fit_reports() {
    let dir = tutorial_dir("pictures");
    let o = fit_tutorial(
        &dir,
        &["--free", "m0,m1,k1,c1,m2,k2,c2", "--report", "rep", "-q"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(dir.join("rep/fit.html")).unwrap();
    let svgs: Vec<&str> = html
        .match_indices("<svg")
        .map(|(i, _)| &html[i..i + html[i..].find("</svg>").unwrap() + "</svg>".len()])
        .collect();
    assert_eq!(svgs.len(), 2, "modulus and phase, residual");
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/calibration");
    for (svg, name) in svgs.iter().zip(["fit.svg", "fit-residual.svg"]) {
        assert!(
            DOC.contains(&format!("(calibration/{name})")),
            "{name} is shown"
        );
        let path = docs.join(name);
        if std::env::var_os("HUMANVIB_BLESS").is_some_and(|v| v == "1") {
            std::fs::write(&path, svg).unwrap();
        }
        let kept = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            kept == *svg,
            "docs/calibration/{name} is not the fit report's plot: rewrite it with \
             HUMANVIB_BLESS=1 cargo test --test cli_calibration"
        );
    }
}
