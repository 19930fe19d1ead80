//! The model files in `examples/models/` and the built-in models compiled from them by the
//! macro are one source of truth: the run-time loader gives the same matrices, bit for bit,
//! and the same description.

use humanvib::Model;
use humanvib::model_file;

fn files() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/models");
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("examples/models exists")
        .map(|e| e.expect("entry").path().display().to_string())
        .filter(|p| p.ends_with(".hvm"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_builtin_model_equals_its_model_file() {
    let mut loaded = Vec::new();
    for f in files() {
        loaded.extend(model_file::from_path(&f).unwrap_or_else(|e| panic!("{e}")));
    }
    for b in humanvib_models::builtin() {
        let name = &b.info().name;
        let f = loaded
            .iter()
            .find(|m| m.info().name == *name)
            .unwrap_or_else(|| panic!("built-in `{name}` is in no model file"));
        assert_eq!(b.linear_system(), f.linear_system(), "{name}");
        // The generated description travels as text; the file's is the engine's own.
        // Compared through Debug so that a NaN placement compares equal to itself.
        let (generated, read) = (b.describe(), f.describe());
        assert!(!generated.bodies.is_empty(), "{name}");
        assert_eq!(format!("{generated:?}"), format!("{read:?}"), "{name}");
    }
}

#[test]
fn at_least_two_example_files_one_of_them_not_from_the_thesis() {
    let fs = files();
    assert!(fs.len() >= 2);
    let names: Vec<String> = fs
        .iter()
        .flat_map(|f| model_file::from_path(f).expect("loads"))
        .map(|m| m.info().name.to_string())
        .collect();
    assert!(names.iter().any(|n| n == "thesis-9dof"));
    assert!(names.iter().any(|n| n == "fairley-griffin-1989"));
}

#[test]
fn a_broken_file_names_line_and_column() {
    let text = "pub model M {\n    parameters { m = 70 kg; }\n    coordinates { z }\n    bodies { b: point(m) at (0 m, zz); }\n}\n";
    let e = humanvib::model_file::from_str(text, "m.hvm").unwrap_err();
    let shown = e.to_string();
    // `zz` is on line 4, column 35 (1-based: four spaces, then `bodies { b: point(m) at (0 m, `).
    assert!(
        shown.starts_with("m.hvm:4:35: unknown name `zz`"),
        "{shown}"
    );
    assert!(
        shown.contains("bodies { b: point(m) at (0 m, zz); }"),
        "{shown}"
    );
}

/// The line, column and message of the one error that refuses `text` as `t.hvm`.
fn only_error(text: &str) -> (usize, usize, String) {
    let e = humanvib::model_file::from_str(text, "t.hvm").unwrap_err();
    assert_eq!(e.errors().len(), 1, "{e}");
    let only = &e.errors()[0];
    (only.line, only.column, only.message.clone())
}

#[test]
fn a_wrong_guard_is_reported_once_although_every_variant_reads_it() {
    let text = "pub model T {\n    options { a: x | y; }\n    parameters { m = 5 kg; if a == w { k = 10 kN/m; } else { k = 20 kN/m; } }\n    coordinates { z }\n    supports { seat }\n    bodies { b: point(m) at (0 m, z); }\n    springs { k: b.z - seat.z; }\n}\n";
    let (line, column, message) = only_error(text);
    // `w` is on line 3, column 36.
    assert_eq!((line, column), (3, 36));
    assert!(
        message.contains("option `a` has no value `w`; its values are x, y"),
        "{message}"
    );
}

#[test]
fn a_misspelt_unit_in_a_compound_unit_is_named() {
    let text = "pub model T {\n    parameters { m = 5 kg; k = 10 kN/meter; }\n    coordinates { z }\n    supports { seat }\n    bodies { b: point(m) at (0 m, z); }\n    springs { k: b.z - seat.z; }\n}\n";
    let (line, column, message) = only_error(text);
    assert_eq!((line, column), (2, 38));
    assert!(message.starts_with("unknown unit `meter`"), "{message}");
}
