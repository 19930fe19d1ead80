//! Families: every combination of the options is listed, guards must name declared options
//! and values, and variants are named as `variants` says (the others after their values).

use humanvib_engine::ast::ModelAst;
use humanvib_engine::diagnostics::Diagnostics;
use humanvib_engine::family::{self, Combination};
use humanvib_engine::parse;

fn ast(text: &str) -> ModelAst {
    let mut cx = Diagnostics::new();
    let ast = parse::parse(text.parse().expect("tokens"), &mut cx);
    cx.check().expect("parses");
    ast.expect("a tree")
}

fn combinations(text: &str) -> Result<Vec<Combination>, Vec<String>> {
    let mut cx = Diagnostics::new();
    let combos = family::combinations(&ast(text), &mut cx);
    match cx.check() {
        Ok(()) => Ok(combos.expect("no problem, so combinations")),
        Err(ps) => Err(ps.into_iter().map(|p| p.message).collect()),
    }
}

/// A family of 3 x 2 combinations, one of them named, with guarded items.
const ARMS: &str = r#"
    pub model Arm {
        options { arms: lumped | pendulum | two_link; seat: rigid | soft; }
        variants { #[name = "arm-default"] ArmDefault(arms = pendulum, seat = soft); }
        parameters { m = 1 kg; if seat == soft { k = 1 kN/m; } }
        coordinates { z }
        bodies { b: point(m) at (0 m, z); if arms != lumped { c: point(m) at (0 m, z); } }
    }"#;

#[test]
fn every_combination_is_listed_first_option_slowest() {
    let combos = combinations(ARMS).expect("valid");
    assert_eq!(combos.len(), 3 * 2);
    let choices: Vec<Vec<&str>> = combos
        .iter()
        .map(|c| c.choices.iter().map(|(_, v)| v.as_str()).collect())
        .collect();
    assert_eq!(
        choices,
        [
            ["lumped", "rigid"],
            ["lumped", "soft"],
            ["pendulum", "rigid"],
            ["pendulum", "soft"],
            ["two_link", "rigid"],
            ["two_link", "soft"],
        ]
    );
}

#[test]
fn variants_are_named_as_declared_and_the_others_after_their_values() {
    let combos = combinations(ARMS).expect("valid");
    let names: Vec<(String, String, usize)> = combos
        .iter()
        .map(|c| {
            let (ty, public, _, rank) = &c.names[0];
            (ty.to_string(), public.clone(), *rank)
        })
        .collect();
    // The named variant ranks first (0); unnamed ones after the one variant, in order.
    assert_eq!(
        names,
        [
            ("ArmLumpedRigid".into(), "arm-lumped-rigid".into(), 1),
            ("ArmLumpedSoft".into(), "arm-lumped-soft".into(), 2),
            ("ArmPendulumRigid".into(), "arm-pendulum-rigid".into(), 3),
            ("ArmDefault".into(), "arm-default".into(), 0),
            ("ArmTwoLinkRigid".into(), "arm-two-link-rigid".into(), 5),
            ("ArmTwoLinkSoft".into(), "arm-two-link-soft".into(), 6),
        ]
    );
    assert_eq!(
        combos[3].label(),
        "`ArmDefault` (arms = pendulum, seat = soft)"
    );
}

#[test]
fn a_selection_keeps_the_items_whose_guards_hold() {
    let ast = ast(ARMS);
    let combos = combinations(ARMS).expect("valid");
    let count = |c: &Combination| {
        let s = family::select(&ast, &c.choices);
        (s.parameters.len(), s.bodies.len())
    };
    assert_eq!(count(&combos[0]), (1, 1)); // lumped, rigid
    assert_eq!(count(&combos[1]), (2, 1)); // lumped, soft
    assert_eq!(count(&combos[2]), (1, 2)); // pendulum, rigid
    assert_eq!(count(&combos[5]), (2, 2)); // two_link, soft
}

#[test]
fn guards_name_declared_options_and_values() {
    let text = ARMS.replace("if seat == soft", "if sit == soft");
    assert_eq!(
        combinations(&text).unwrap_err(),
        [
            "unknown option `sit`\n\n= help: conditions test the options declared in `options { ... }`"
        ]
    );
    let text = ARMS.replace("if seat == soft", "if seat == hard");
    assert_eq!(
        combinations(&text).unwrap_err(),
        ["option `seat` has no value `hard`; its values are rigid, soft"]
    );
}

#[test]
fn too_many_combinations_are_refused() {
    // 4^4 = 256 combinations are compiled; 4^4 * 2 are not.
    let options = "options { a: a1 | a2 | a3 | a4; b: b1 | b2 | b3 | b4; c: c1 | c2 | c3 | c4; d: d1 | d2 | d3 | d4; }";
    let base = "pub model F { OPTIONS coordinates { z } }";
    let ok = base.replace("OPTIONS", options);
    assert_eq!(combinations(&ok).expect("256 is the limit").len(), 256);
    let over = base.replace("OPTIONS", &options.replace("d4;", "d4; e: e1 | e2;"));
    let err = combinations(&over).unwrap_err();
    assert_eq!(err.len(), 1);
    assert!(
        err[0].starts_with("the options make 512 combinations; at most 256"),
        "{err:?}"
    );
}
