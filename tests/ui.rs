//! Compile-fail tests of `human_model!`: every mistake is a compile error whose message
//! names the problem and whose span underlines the culprit. The expected diagnostics are the
//! `.stderr` files next to each case in `tests/ui/`; every one was read and checked by hand
//! (message, numbers, and that the span underlines the culprit) before it was kept.
//!
//! Re-bless with `TRYBUILD=overwrite cargo test -p humanvib-cli --test ui`, and read the
//! changed `.stderr` files again: `number_without_unit.stderr` quotes the table of units, so
//! it changes whenever a unit is added.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
