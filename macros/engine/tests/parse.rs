//! The parser's contract: statement-level recovery (each mistake reported, the other
//! statements still read), units converted to SI, and a section that fails skipped to the
//! next section.

use humanvib_engine::ast::ModelAst;
use humanvib_engine::diagnostics::{Diagnostics, Problem};
use humanvib_engine::parse;
use humanvib_engine::units::Dim;

fn parse_text(text: &str) -> Result<ModelAst, Vec<Problem>> {
    let mut cx = Diagnostics::new();
    let ast = parse::parse(text.parse().expect("tokens"), &mut cx);
    cx.check()?;
    Ok(ast.expect("no problem, so a tree"))
}

/// (line, message) of each problem, lines counted from the text's first.
fn problems(text: &str) -> Vec<(usize, String)> {
    match parse_text(text) {
        Ok(_) => panic!("expected problems"),
        Err(ps) => ps
            .into_iter()
            .map(|p| (p.loc.start.start().line, p.message))
            .collect(),
    }
}

#[test]
fn two_mistakes_in_two_statements_give_two_errors() {
    let found = problems(
        "model M {
            parameters {
                m = 70 kgs;
                k = 35 kN/m;
                c = 1 Ns/m;
            }
        }",
    );
    let lines: Vec<usize> = found.iter().map(|(l, _)| *l).collect();
    assert_eq!(lines, [3, 5], "{found:?}");
    assert!(found[0].1.starts_with("unknown unit `kgs`"), "{found:?}");
    assert!(found[1].1.starts_with("unknown unit `Ns`"), "{found:?}");
}

#[test]
fn grams_are_pointed_to_kilograms_not_to_gravity() {
    let found = problems(
        "model M {
            parameters { m = 5.5 g; n = 250 g; }
        }",
    );
    let messages: Vec<&str> = found.iter().map(|(_, m)| m.as_str()).collect();
    assert_eq!(
        messages,
        [
            "there is no gram unit: write 5.5e-3 kg",
            "there is no gram unit: write 0.25 kg"
        ],
        "{found:?}"
    );
    // In an expression too.
    let found = problems(
        "model M {
            bodies { b: point(300 g); }
        }",
    );
    assert_eq!(
        found[0].1, "there is no gram unit: write 0.3 kg",
        "{found:?}"
    );
}

#[test]
fn a_missing_semicolon_is_one_error_and_the_statements_around_it_are_read() {
    let found = problems(
        "model M {
            parameters { m = 70 kg; k = 35 kN/m }
        }",
    );
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0].1, "expected `;` at the end of this statement");
}

#[test]
fn quantities_are_converted_to_si() {
    let ast = parse_text(
        "model M {
            parameters {
                a = 5 cm; b = 35 kN/m; c = 1 kN*s/m; d = 90 deg; e = 2 km; f = 3 mm;
                h = 1.5 kg*m^2; t = 20 N*m/rad;
            }
        }",
    )
    .expect("parses");
    let values: Vec<(String, f64, Dim)> = ast
        .parameters
        .iter()
        .map(|g| (g.item.name.to_string(), g.item.value.si, g.item.value.dim))
        .collect();
    let want = [
        ("a", 0.05, Dim::LENGTH),
        ("b", 35_000.0, Dim::STIFFNESS),
        ("c", 1000.0, Dim::DAMPING),
        ("d", std::f64::consts::FRAC_PI_2, Dim::ANGLE),
        ("e", 2000.0, Dim::LENGTH),
        ("f", 0.003, Dim::LENGTH),
        ("h", 1.5, Dim::INERTIA),
        ("t", 20.0, Dim::TORSIONAL_STIFFNESS),
    ];
    assert_eq!(values.len(), want.len());
    for ((name, si, dim), (wn, wsi, wdim)) in values.iter().zip(want) {
        assert_eq!(name, wn);
        assert!((si - wsi).abs() <= 1e-15 * wsi, "{name}: {si} != {wsi}");
        assert_eq!(*dim, wdim, "{name}");
    }
}

#[test]
fn a_section_that_fails_is_skipped_to_the_next() {
    // The unknown section is skipped up to `coordinates`; the mistake in `bodies` after it
    // is still found, so both sections after the failure were read.
    let found = problems(
        "model M {
            parametres { m = 70 kg; }
            coordinates { z }
            bodies { b: point(m) at (0 m z); }
        }",
    );
    let lines: Vec<usize> = found.iter().map(|(l, _)| *l).collect();
    assert_eq!(lines, [2, 4], "{found:?}");
    assert!(
        found[0].1.starts_with("expected a section of the model"),
        "{found:?}"
    );
}

/// A name or a doc line with a control character (a newline smuggled into a MATLAB
/// script, an escape sequence into a terminal) is refused, spanning the literal; a tab is
/// allowed.
#[test]
fn control_characters_in_names_and_descriptions_are_refused() {
    let model = |attrs: &str| {
        format!(
            "{attrs}\npub model M {{ parameters {{ m = 1 kg; }} coordinates {{ z }} \
             bodies {{ b: point(m) at (0 m, z); }} }}"
        )
    };
    let ps = problems(&model("#[name = \"evil\\n disp(1)\"]"));
    assert_eq!(ps.len(), 1, "{ps:?}");
    assert_eq!(ps[0].0, 1);
    assert!(
        ps[0]
            .1
            .contains("a model's name may not contain control characters (found U+000A)"),
        "{ps:?}"
    );
    let ps = problems(&model("#[doc = \"ring \\u{7} bell\"]"));
    assert!(
        ps[0]
            .1
            .contains("a doc comment may not contain control characters (found U+0007)"),
        "{ps:?}"
    );
    assert!(parse_text(&model("/// a\ttab\n#[name = \"fine-name\"]")).is_ok());
}
