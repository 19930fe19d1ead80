//! Compile-fail tests of `human_model!`: every mistake is a compile error whose message
//! names the problem and whose span underlines the culprit. The expected diagnostics are the
//! `.stderr` files next to each case in `runtime/tests/ui/`: most cases are one of three base
//! models with one change, generated from `tests/ui/NAME/cases.txt` (see `one_change`). Every
//! output was read and checked by hand (message, numbers, and that the span underlines the
//! culprit) before it was kept. The cases live in `humanvib`, the crate users depend on, so
//! they compile as a user's code does.
//!
//! Re-bless with `TRYBUILD=overwrite cargo test -p humanvib --test ui`, and read the changed
//! `.stderr` files again: `number_without_unit.stderr` and `misspelt_unit.stderr` quote the
//! table of units, so they change whenever a unit is added.
//!
//! `docs/diagnostics.md` is generated from `runtime/tests/ui/diagnostics.md.in` and quotes every
//! `.stderr` verbatim: the same re-bless rewrites it (`regenerate_doc`). A new case needs its
//! `@@case@@` line in the template (`diagnostics_doc_quotes_every_case` names a case the doc
//! leaves out), and the doc is edited through the template only
//! (`diagnostics_doc_is_generated_from_its_template`).

mod one_change;

/// Every case: the bases compile, every other case fails as its `.stderr` says.
fn run_cases(root: &str) {
    one_change::write_all(root);
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/bases/*.rs");
    t.compile_fail("tests/ui/*.rs");
    for base in one_change::BASES {
        t.compile_fail(format!("tests/ui/{base}/*.rs"));
    }
}

#[test]
fn ui() {
    run_cases(env!("CARGO_MANIFEST_DIR"));
}

/// The workspace's `docs/diagnostics.md` as its template `tests/ui/diagnostics.md.in` (in
/// this crate, `runtime/`) makes it, where `@@case@@` stands for the blessed output of
/// `tests/ui/case.rs` (`@@bouncer/case@@` for a case made from a base) and `@@bases/NAME.rs@@`
/// for the text of a base model.
fn render_doc(root: &str) -> String {
    let template = std::fs::read_to_string(format!("{root}/tests/ui/diagnostics.md.in"))
        .expect("tests/ui/diagnostics.md.in");
    let mut out = String::new();
    let mut rest = template.as_str();
    while let Some(i) = rest.find("@@") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 2..];
        let j = after.find("@@").expect("a closed @@case@@");
        let case = &after[..j];
        let (file, fence) = match case.strip_suffix(".rs") {
            Some(_) => (case.to_owned(), "rust"),
            None => (format!("{case}.stderr"), "text"),
        };
        let text = std::fs::read_to_string(format!("{root}/tests/ui/{file}"))
            .unwrap_or_else(|_| panic!("no tests/ui/{file}"));
        out.push_str(&format!("```{fence}\n{}\n```", text.trim_end_matches('\n')));
        rest = &after[j + 2..];
    }
    out.push_str(rest);
    out
}

/// Writes `docs/diagnostics.md` from its template. Runs when blessing (`TRYBUILD=overwrite`),
/// after the `.stderr` files are written.
fn regenerate_doc(root: &str) {
    std::fs::write(format!("{root}/../docs/diagnostics.md"), render_doc(root))
        .expect("write the doc");
}

/// Every blessed output appears, as it is, in `docs/diagnostics.md`.
#[test]
fn diagnostics_doc_quotes_every_case() {
    let root = env!("CARGO_MANIFEST_DIR");
    if std::env::var("TRYBUILD").is_ok_and(|v| v == "overwrite") {
        // Bless first, so the doc quotes the new outputs.
        run_cases(root);
        regenerate_doc(root);
    }
    let doc = std::fs::read_to_string(format!("{root}/../docs/diagnostics.md"))
        .expect("docs/diagnostics.md");
    let folders = std::iter::once(String::new()).chain(one_change::BASES.map(|b| format!("/{b}")));
    let mut cases: Vec<std::path::PathBuf> = folders
        .flat_map(|f| std::fs::read_dir(format!("{root}/tests/ui{f}")).expect("tests/ui"))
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

/// `docs/diagnostics.md` is what its template makes, so an edit made to the doc by hand (lost at
/// the next re-bless) fails here: edit `tests/ui/diagnostics.md.in` instead.
#[test]
fn diagnostics_doc_is_generated_from_its_template() {
    let root = env!("CARGO_MANIFEST_DIR");
    if std::env::var("TRYBUILD").is_ok_and(|v| v == "overwrite") {
        return; // `diagnostics_doc_quotes_every_case` rewrites the doc in this run.
    }
    let doc = std::fs::read_to_string(format!("{root}/../docs/diagnostics.md"))
        .expect("docs/diagnostics.md");
    assert!(
        doc == render_doc(root),
        "docs/diagnostics.md differs from what runtime/tests/ui/diagnostics.md.in makes: \
         re-bless with `TRYBUILD=overwrite cargo test -p humanvib --test ui`"
    );
}
