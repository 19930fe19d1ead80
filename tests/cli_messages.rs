//! What the command line tells a user: the name meant when one given is close to it, a
//! measured file in another format named as such, the quantity of `fit` told by its file,
//! and `fit`'s account of what it fitted and which files it wrote.

mod common;

use std::path::Path;

use common::{humanvib, humanvib_in, tutorial_dir, tutorial_fit, words};

/// Runs in `dir` (the repository's root without one), expects exit 2 and returns stderr.
fn refused(dir: Option<&Path>, args: &[&str]) -> String {
    let o = match dir {
        Some(d) => humanvib_in(d, args),
        None => humanvib(args),
    };
    assert_eq!(o.status.code(), Some(2), "{args:?}");
    assert!(o.stdout.is_empty(), "{args:?}");
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_misspelt_name_on_the_command_line_gets_the_name_meant() {
    let cases: [(&[&str], &str); 7] = [
        (
            &["modes", "thesis-9dfo"],
            "unknown model `thesis-9dfo` (did you mean `thesis-9dof`?)",
        ),
        (
            &words("sensitivity thesis-9dof --of frequencies --params k1v,m11"),
            "has no parameter `m11` (did you mean `m1`?); its parameters are: m1, m2",
        ),
        (
            &["frf", "thesis-9dof", "--input", "seat", "--output", "hed_z"],
            "has no output `hed_z` (did you mean `head_z`?); its outputs are: head_z",
        ),
        (
            &["frf", "thesis-9dof", "--input", "seat", "--output", "head"],
            "has no output `head` (did you mean `head_z`?)",
        ),
        (
            &words("frf thesis-9dof --input seta --output head_z"),
            "has no support `seta` (did you mean `seat`?)",
        ),
        (
            &words("simulate examples/simulation/cart-pendulum.hvm --duration 1 --initial th=1"),
            "has no coordinate `th` (did you mean `th1`?)",
        ),
        // Nothing near: the list alone.
        (
            &["frf", "thesis-9dof", "--input", "seat", "--output", "torso"],
            "has no output `torso`; its outputs are",
        ),
    ];
    for (args, needle) in cases {
        let err = refused(None, args);
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
    }
    let dir = tutorial_dir("names");
    let err = refused(Some(&dir), &tutorial_fit("k11", &[]));
    assert!(
        err.contains("no parameter `k11` (did you mean `k1`?)"),
        "{err}"
    );
    let err = refused(Some(&dir), &tutorial_fit("k1", &["--bounds", "kl=1:2"]));
    assert!(
        err.contains("no parameter `kl` (did you mean `k1`?)"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_measured_file_with_semicolons_or_an_unknown_column_is_named_as_such() {
    let dir = tutorial_dir("csv");
    let text = std::fs::read_to_string(dir.join("seated-am.csv")).unwrap();
    // A spreadsheet's export: `;` between fields, `,` as the decimal point.
    let semicolons: String = text
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                l.to_string()
            } else {
                l.replace(',', ";").replace('.', ",")
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(dir.join("semi.csv"), semicolons).unwrap();
    let header = text.lines().position(|l| !l.starts_with('#')).unwrap() + 1;
    let fit = |file: &str| {
        refused(
            Some(&dir),
            &[
                "fit",
                "seated-2dof.hvm",
                "--data",
                file,
                "--input",
                "seat",
                "--free",
                "k1",
            ],
        )
    };
    let err = fit("semi.csv");
    assert!(
        err.contains(&format!(
            "semi.csv:{header}:13: this file seems to use ';' between fields; humanvib reads \
             comma-separated values"
        )),
        "{err}"
    );
    std::fs::write(
        dir.join("column.csv"),
        text.replacen("phase_deg", "phase", 1),
    )
    .unwrap();
    let err = fit("column.csv");
    assert!(
        err.contains(
            "unknown column `phase` (did you mean `phase_deg`?); the columns after \
             `frequency_hz` and the modulus are: phase_deg, sd_kg, weight"
        ),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn fit_takes_the_quantity_from_the_files_unit_and_says_what_it_wrote() {
    let dir = tutorial_dir("fit");
    let with = |extra: &[&'static str]| tutorial_fit("k1", extra);
    // The file's modulus is in kg: an apparent mass, the same fit as with --quantity.
    let told = {
        let o = humanvib_in(&dir, with(&["--quantity", "apparent-mass", "--json"]));
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let o = humanvib_in(&dir, with(&["--json"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let inferred: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(inferred["data"][0]["quantity"], "apparent mass");
    assert_eq!(inferred["params"], told["params"]);
    assert_eq!(inferred["files_written"], serde_json::json!([]));
    // A --quantity the file contradicts is refused, naming both.
    let err = refused(
        Some(&dir),
        &with(&["--quantity", "transmissibility", "--output", "x"]),
    );
    assert!(err.contains("seated-am.csv"), "{err}");
    assert!(err.contains("apparent mass"), "{err}");
    // One parameter, and each file written named.
    let o = humanvib_in(&dir, with(&["--out", "fitted.hvm", "--report", "page"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with("seated2dof: fitted 1 parameter to "),
        "{text}"
    );
    assert!(!text.contains("1 parameters"), "{text}");
    let page = Path::new("page").join("fit.html").display().to_string();
    for path in ["fitted.hvm", page.as_str()] {
        assert!(
            text.contains(&format!("\nwrote {path}\n")),
            "{path}: {text}"
        );
        assert!(dir.join(path).is_file(), "{path}");
    }
    let o = humanvib_in(&dir, with(&["--out", "again.hvm", "--json"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["files_written"], serde_json::json!(["again.hvm"]));
    std::fs::remove_dir_all(&dir).ok();
}
