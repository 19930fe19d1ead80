//! `humanvib fit`'s verdicts: a fit whose parameter runs off is not a quiet success. The
//! four-mass seated chain (`runtime/tests/data/seated-4dof.hvm`) gives its apparent mass and
//! head transmissibility through `frf --csv`, 3 % noise is added here by a seeded generator,
//! and a user's model with other springs fits its head damper alone.

mod common;
#[path = "../macros/engine/tests/support/random.rs"]
mod random;

use std::path::{Path, PathBuf};

use common::humanvib_in;
use random::Xorshift;

/// The chain's model file, its written values the truth.
fn chain() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("runtime/tests/data/seated-4dof.hvm")
}

/// A fresh directory with `am.csv` and `head.csv`: the chain's responses from 0.5 to 20 Hz,
/// each modulus times `1 + 0.03 n` and each phase plus `0.03 n` radians, `n` normal.
fn noisy_data(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("humanvib-verdict-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Xorshift(0x2545_f491_4f6c_dd1d);
    let model = chain().display().to_string();
    for (file, quantity) in [
        ("am.csv", "apparent-mass"),
        ("head.csv", "transmissibility"),
    ] {
        let mut args = vec!["frf", &model, "--input", "seat", "--quantity", quantity];
        if file == "head.csv" {
            args.extend(["--output", "head_z"]);
        }
        args.extend([
            "--from", "0.5", "--to", "20", "--points", "80", "--csv", "-q",
        ]);
        let o = humanvib_in(&dir, &args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = String::from_utf8(o.stdout).unwrap();
        let mut lines = text.lines();
        let mut out = format!("{}\n", lines.next().unwrap());
        for line in lines {
            let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            let modulus = v[1] * (1.0 + 0.03 * rng.normal());
            let phase = v[2] + (0.03 * rng.normal()).to_degrees();
            out += &format!("{},{modulus},{phase}\n", v[0]);
        }
        std::fs::write(dir.join(file), out).unwrap();
    }
    // A user's model: the chain with other springs and dampers.
    let start = std::fs::read_to_string(chain())
        .unwrap()
        .replace("k1 = 49 kN/m", "k1 = 35 kN/m")
        .replace("c1 = 2.5 kN*s/m", "c1 = 1.8 kN*s/m")
        .replace("k2 = 20 kN/m", "k2 = 28 kN/m")
        .replace("k3 = 10 kN/m", "k3 = 7 kN/m")
        .replace("k4 = 134 kN/m", "k4 = 90 kN/m")
        .replace("c4 = 250 N*s/m", "c4 = 400 N*s/m");
    std::fs::write(dir.join("start.hvm"), start).unwrap();
    dir
}

/// The fit of the head's damper alone to both data sets, with `rest` after.
fn fit_c4(dir: &Path, rest: &[&str]) -> std::process::Output {
    let mut args = vec![
        "fit",
        "start.hvm",
        "--data",
        "am.csv",
        "--quantity",
        "apparent-mass",
        "--data",
        "head.csv",
        "--quantity",
        "transmissibility",
        "--output",
        "head_z",
        "--input",
        "seat",
        "--free",
        "c4",
    ];
    args.extend_from_slice(rest);
    humanvib_in(dir, &args)
}

/// With the other springs wrong, the head's damper runs to zero (its start 400 N*s/m): the
/// result is printed with a warning naming `c4`, the exit status is 3, and `--out` is
/// written only with `--keep-unconverged`.
#[test]
fn a_parameter_that_runs_off_is_a_failed_verdict_not_a_quiet_success() {
    let dir = noisy_data("c4");
    let o = fit_c4(&dir, &["--json", "--out", "fitted.hvm"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(
        err.contains("did not converge") && err.contains("`c4`"),
        "{err}"
    );
    assert!(err.contains("nothing was written"), "{err}");
    assert!(!dir.join("fitted.hvm").exists());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let c4 = v["params"][0]["value"].as_f64().unwrap();
    assert!(c4 < 400.0 * 1e-6, "{c4}");
    assert_eq!(v["converged"], false);
    let warnings = v["warnings"].as_array().unwrap();
    let ran_off: Vec<_> = warnings.iter().filter(|w| w["kind"] == "ran-off").collect();
    assert_eq!(ran_off.len(), 1, "{warnings:?}");
    assert_eq!(ran_off[0]["parameters"], serde_json::json!(["c4"]));
    // Its interval, in ln c4, is no tidy one: from 0 to unbounded (null).
    let interval = &v["params"][0]["interval_95"];
    assert!(
        interval[0].as_f64().unwrap() >= 0.0 && interval[1].is_null(),
        "{v}"
    );
    // The text says so too.
    let o = fit_c4(&dir, &[]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(3));
    assert!(text.contains("warning: `c4` ran off to"), "{text}");
    assert!(text.contains("the fit did not converge"), "{text}");
    // Kept on request, still exit 3.
    let o = fit_c4(&dir, &["--out", "fitted.hvm", "--keep-unconverged", "-q"]);
    assert_eq!(o.status.code(), Some(3));
    assert!(dir.join("fitted.hvm").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}
