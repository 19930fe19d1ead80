//! Dimension files: what they accept, and that every refusal names the dimension and the
//! line (and column) it is at.

use humanvib_models::anthropometry::{
    Anthropometry, Chain, Dimension, DimensionsErrorKind, Truncation,
};
use std::path::Path;

/// Table 3.1 as a file, with a comment line above the table.
fn table_3_1() -> String {
    Anthropometry::indian_male_50().to_toml()
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn reads_table_3_1_back() {
    let s = Anthropometry::from_toml_str(&table_3_1()).unwrap();
    let p = Anthropometry::indian_male_50();
    assert_eq!(s.name(), "indian-male-50");
    assert_eq!(s.body_mass_kg(), 54.0);
    for d in Dimension::ALL {
        assert!((s.get(d) - p.get(d)).abs() < 1e-15, "{d}");
    }
    assert!((s.get_cm(Dimension::L1) - 164.8).abs() < 1e-12);
}

#[test]
fn the_example_subject_files_are_valid() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/subjects");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            let s = Anthropometry::from_toml_str(&text)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(s.body_mass_kg() > 0.0);
            n += 1;
        }
    }
    assert!(n >= 2, "expected the example subjects in {}", dir.display());
    let text = std::fs::read_to_string(dir.join("indian-male-50.toml")).unwrap();
    let s = Anthropometry::from_toml_str(&text).unwrap();
    assert_eq!(
        s.dimensions_cm(),
        Anthropometry::indian_male_50().dimensions_cm()
    );
}

#[test]
fn integers_and_optional_keys() {
    let mut text = String::from("[dimensions]\n");
    for d in Dimension::ALL {
        text.push_str(&format!("{} = {}\n", d.key(), 10 + d.number()));
    }
    let s = Anthropometry::from_toml_str(&text).unwrap();
    assert_eq!(s.name(), "subject");
    assert!((s.get(Dimension::L33) - 0.43).abs() < 1e-15);
    // Without body_mass_kg, the subject weighs what its ellipsoids weigh.
    let m = Chain::new(&s, Truncation::Printed).segment_mass_kg();
    assert!((s.body_mass_kg() - m).abs() < 1e-12);
}

#[test]
fn missing_dimension_names_it_and_the_table_line() {
    let text = table_3_1();
    let line = text.lines().find(|l| l.starts_with("L27 ")).unwrap();
    let without = text.replace(&format!("{line}\n"), "");
    let err = Anthropometry::from_toml_str(&without).unwrap_err();
    assert_eq!(
        err.kind,
        DimensionsErrorKind::MissingDimension(Dimension::L27)
    );
    assert_eq!(
        (err.line, err.column),
        (line_of(&without, "[dimensions]"), 1)
    );
    let msg = err.to_string();
    assert!(msg.contains("L27 (Calf Circumference)"), "{msg}");
    assert!(
        msg.starts_with(&format!("line {}, column 1:", err.line)),
        "{msg}"
    );
}

#[test]
fn no_dimensions_table_is_refused() {
    let err = Anthropometry::from_toml_str("name = \"x\"\n").unwrap_err();
    assert!(matches!(err.kind, DimensionsErrorKind::Syntax(ref m) if m.contains("dimensions")));
    assert_eq!(err.line, 1);
}

#[test]
fn unknown_dimension_names_it_and_its_line() {
    let text = table_3_1().replace("L12 = ", "L12x = ");
    let err = Anthropometry::from_toml_str(&text).unwrap_err();
    assert_eq!(
        err.kind,
        DimensionsErrorKind::UnknownDimension("L12x".into())
    );
    assert_eq!((err.line, err.column), (line_of(&text, "L12x ="), 1));
    assert!(err.to_string().contains("`L12x`"));
    // Names are not keys: the file format uses L1 ... L33 only.
    let text = table_3_1().replace("L1 = ", "standing_height = ");
    let err = Anthropometry::from_toml_str(&text).unwrap_err();
    assert_eq!(
        err.kind,
        DimensionsErrorKind::UnknownDimension("standing_height".into())
    );
    assert_eq!(err.line, line_of(&text, "standing_height ="));
}

#[test]
fn non_positive_dimension_names_it_and_its_line_and_column() {
    for (bad, value) in [
        ("0.0", 0.0),
        ("-4.3", -4.3),
        ("0", 0.0),
        ("-inf", f64::NEG_INFINITY),
    ] {
        let text = table_3_1().replace("L32 = 4.3", &format!("L32 = {bad}"));
        let err = Anthropometry::from_toml_str(&text).unwrap_err();
        assert_eq!(
            err.kind,
            DimensionsErrorKind::NotPositive {
                dimension: Dimension::L32,
                value_cm: value
            },
            "{bad}"
        );
        assert_eq!(
            (err.line, err.column),
            (line_of(&text, "L32 ="), 7),
            "{bad}"
        );
        let msg = err.to_string();
        assert!(
            msg.contains("L32 (Neck Height)") && msg.contains("positive"),
            "{msg}"
        );
    }
    let text = table_3_1().replace("L32 = 4.3", "L32 = nan");
    let err = Anthropometry::from_toml_str(&text).unwrap_err();
    assert!(matches!(
        err.kind,
        DimensionsErrorKind::NotPositive {
            dimension: Dimension::L32,
            ..
        }
    ));
}

#[test]
fn the_first_problem_in_the_file_is_reported() {
    let text = table_3_1()
        .replace("L30 = 9.4", "L30 = -9.4")
        .replace("L5 = ", "L55 = ");
    let err = Anthropometry::from_toml_str(&text).unwrap_err();
    assert_eq!(
        err.kind,
        DimensionsErrorKind::UnknownDimension("L55".into())
    );
}

/// `text` is refused as bad TOML on the line that starts with `line_start`.
fn assert_syntax_error_on(text: &str, line_start: &str) {
    let err = Anthropometry::from_toml_str(text).unwrap_err();
    assert!(
        matches!(err.kind, DimensionsErrorKind::Syntax(_)),
        "{err:?}"
    );
    assert_eq!(err.line, line_of(text, line_start));
}

#[test]
fn bad_body_mass_and_bad_toml_have_their_lines() {
    let text = table_3_1().replace("body_mass_kg = 54.0", "body_mass_kg = -54.0");
    let err = Anthropometry::from_toml_str(&text).unwrap_err();
    assert_eq!(err.kind, DimensionsErrorKind::InvalidBodyMass(-54.0));
    assert_eq!(err.line, line_of(&text, "body_mass_kg"));

    let text = table_3_1().replace("L7 = 14.7", "L7 = \"wide\"");
    assert_syntax_error_on(&text, "L7 =");

    let text = table_3_1().replace("L8 = 24.3", "L8 = 24.3 cm");
    assert_syntax_error_on(&text, "L8 =");

    let text = table_3_1().replace("L8 = 24.3", "L8 = 24.3\nL8 = 25");
    assert_syntax_error_on(&text, "L8 = 25");

    let text = table_3_1().replace("body_mass_kg", "mass");
    let err = Anthropometry::from_toml_str(&text).unwrap_err();
    assert!(matches!(err.kind, DimensionsErrorKind::Syntax(ref m) if m.contains("mass")));
    assert_eq!(err.line, line_of(&text, "mass ="));
}

#[test]
fn arbitrary_text_never_panics() {
    let base = table_3_1();
    for cut in (0..base.len()).step_by(7) {
        let _ = Anthropometry::from_toml_str(&base[..cut]);
        let mut t = base.clone();
        t.insert(cut, '=');
        let _ = Anthropometry::from_toml_str(&t);
    }
    for t in [
        "",
        "[",
        "é = 1",
        "[dimensions]\nL1 = 1e400\n",
        "\u{feff}[dimensions]",
    ] {
        let _ = Anthropometry::from_toml_str(t);
    }
}
