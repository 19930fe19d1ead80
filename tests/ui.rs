//! Compile-fail tests of `human_model!`: every mistake is a compile error whose message
//! names the problem and whose span underlines the culprit. The expected diagnostics are the
//! `.stderr` files next to each case in `tests/ui/`; every one was read and checked by hand
//! (message, numbers, and that the span underlines the culprit) before it was kept.
//!
//! Re-bless with `TRYBUILD=overwrite cargo test -p humanvib-cli --test ui`, and read the
//! changed `.stderr` files again: `number_without_unit.stderr` and `misspelt_unit.stderr`
//! quote the table of units, so they change whenever a unit is added.
//!
//! `docs/diagnostics.md` quotes every `.stderr` verbatim, as the output of its check: after a
//! re-bless, copy the new outputs there too (`diagnostics_doc_quotes_every_case` says which).

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}

/// Writes `docs/diagnostics.md` from its template `tests/ui/diagnostics.md.in`, in which
/// `@@case@@` stands for the blessed output of `tests/ui/case.rs`. Runs when blessing
/// (`TRYBUILD=overwrite`), after the `.stderr` files are written.
fn regenerate_doc(root: &str) {
    let template = std::fs::read_to_string(format!("{root}/tests/ui/diagnostics.md.in"))
        .expect("tests/ui/diagnostics.md.in");
    let mut out = String::new();
    let mut rest = template.as_str();
    while let Some(i) = rest.find("@@") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 2..];
        let j = after.find("@@").expect("a closed @@case@@");
        let case = &after[..j];
        let stderr = std::fs::read_to_string(format!("{root}/tests/ui/{case}.stderr"))
            .unwrap_or_else(|_| panic!("no tests/ui/{case}.stderr"));
        out.push_str(&format!("```text\n{}\n```", stderr.trim_end_matches('\n')));
        rest = &after[j + 2..];
    }
    out.push_str(rest);
    std::fs::write(format!("{root}/docs/diagnostics.md"), out).expect("write the doc");
}

/// Every blessed output appears, as it is, in `docs/diagnostics.md`.
#[test]
fn diagnostics_doc_quotes_every_case() {
    let root = env!("CARGO_MANIFEST_DIR");
    if std::env::var("TRYBUILD").is_ok_and(|v| v == "overwrite") {
        // Bless first, so the doc quotes the new outputs.
        trybuild::TestCases::new().compile_fail("tests/ui/*.rs");
        regenerate_doc(root);
    }
    let doc = std::fs::read_to_string(format!("{root}/docs/diagnostics.md"))
        .expect("docs/diagnostics.md");
    let mut cases: Vec<std::path::PathBuf> = std::fs::read_dir(format!("{root}/tests/ui"))
        .expect("tests/ui")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "stderr"))
        .collect();
    cases.sort();
    assert!(!cases.is_empty());
    let missing: Vec<String> = cases
        .iter()
        .filter(|p| {
            let stderr = std::fs::read_to_string(p).expect("a .stderr file");
            let quoted = format!("```text\n{}\n```", stderr.trim_end_matches('\n'));
            !doc.contains(&quoted)
        })
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert!(
        missing.is_empty(),
        "docs/diagnostics.md does not quote these outputs as they are: {missing:?}"
    );
}
