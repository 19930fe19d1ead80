//! `docs/validation.md` holds exactly the tables that
//! `cargo run -p humanvib-models --example validation_tables` prints, so the document cannot
//! go stale when the chain or a model changes.

#[path = "../examples/validation_tables.rs"]
#[allow(dead_code)]
mod validation_tables;

#[test]
fn validation_md_ends_with_the_tables_the_example_prints() {
    let doc = include_str!("../../docs/validation.md");
    let tables = validation_tables::tables();
    assert!(
        doc.ends_with(&tables),
        "docs/validation.md is out of date: replace everything from its first `### Table 3.2` \
         with the output of `cargo run -p humanvib-models --example validation_tables`"
    );
    // And the tables are the document's, not empty.
    assert!(tables.starts_with("### Table 3.2"));
    assert!(tables.contains("### Table 6.1"));
}
