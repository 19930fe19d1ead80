//! Deep input ends in a clear error with its place, never in a stack overflow: parentheses,
//! function calls, minus signs and `if` blocks nested thousands deep, an `else if` chain of
//! ten thousand branches. Long but flat text (a sum or a product of ten thousand terms) is
//! no nesting at all and compiles, to the value a hand sum gives.

use humanvib_engine::compile_text;
use humanvib_engine::parse::{MAX_BRACKETS, MAX_GUARDS, MAX_NESTING};

/// A one-mass model whose spring's stretch ends in `- (EXPR)`, no gravity: it settles where
/// the stretch is zero, z = EXPR.
fn with_length(expr: &str) -> String {
    format!(
        "pub model Deep {{
            parameters {{ m = 1 kg; k = 1 kN/m; }}
            coordinates {{ z }}
            supports {{ floor }}
            bodies {{ b: point(m) at (0 m, z); }}
            springs {{ k: b.z - floor.z - ({expr}); }}
        }}"
    )
}

/// The (line, column, message) of the only error.
fn only_error(text: &str) -> (usize, usize, String) {
    let e = compile_text(text).expect_err("refused");
    assert_eq!(e.len(), 1, "{e:?}");
    (e[0].line, e[0].column, e[0].message.clone())
}

/// The column of the only error, which must say `needle`, on line `line`.
fn refused_on_line(text: &str, line: usize, needle: &str) -> usize {
    let (at, column, message) = only_error(text);
    assert!(message.contains(needle), "{message}");
    assert_eq!(at, line, "{message}");
    column
}

fn settles_at(text: &str) -> f64 {
    let family = compile_text(text).unwrap_or_else(|e| panic!("{:?}", &e[..e.len().min(2)]));
    family.members[0].model.q0[0]
}

#[test]
fn parentheses_thousands_deep_are_refused_at_the_limit() {
    let depth = 5000;
    let text = with_length(&format!("{}1 cm{}", "(".repeat(depth), ")".repeat(depth)));
    // On the line of the spring, past the brackets the limit allows.
    let column = refused_on_line(&text, 6, &format!("brackets nest more than {MAX_BRACKETS}"));
    assert!(column > MAX_BRACKETS, "column {column}");
    // Fewer brackets than that, but more levels than an expression may have.
    let depth = MAX_NESTING + 10;
    let text = with_length(&format!("{}1 cm{}", "(".repeat(depth), ")".repeat(depth)));
    refused_on_line(&text, 6, &format!("more than {MAX_NESTING} levels"));
}

#[test]
fn calls_and_minus_signs_thousands_deep_are_refused() {
    let calls = with_length(&format!("{}1 cm{}", "sqrt(".repeat(4000), ")".repeat(4000)));
    assert!(only_error(&calls).2.contains("brackets nest"));
    let minus = with_length(&format!("{}1 cm", "-".repeat(4000)));
    assert!(only_error(&minus).2.contains("levels deep"));
}

#[test]
fn nesting_up_to_the_limit_compiles() {
    // The spring's own parentheses and the expression are two levels; the rest are ours.
    let depth = MAX_NESTING - 2;
    let text = with_length(&format!("{}3 cm{}", "(".repeat(depth), ")".repeat(depth)));
    assert!((settles_at(&text) - 0.03).abs() < 1e-15);
    let minus = with_length(&format!("{}3 cm", "- ".repeat(MAX_NESTING - 2)));
    assert!(
        (settles_at(&minus) - 0.03).abs() < 1e-15,
        "an even count of minus signs"
    );
}

#[test]
fn a_flat_sum_and_a_flat_product_of_ten_thousand_terms_compile() {
    // 10 000 terms of 1 mm: 10 m, exact in any order of summation.
    let sum = vec!["1 mm"; 10_000].join(" + ");
    assert!((settles_at(&with_length(&sum)) - 10.0).abs() < 1e-12);
    // 1 cm * 2 / 2 * 2 / 2 ...: 1 cm, exact (powers of two), with subtractions mixed in.
    let product = format!("1 cm{}", " * 2 / 2".repeat(5000));
    assert!((settles_at(&with_length(&product)) - 0.01).abs() < 1e-15);
    let mixed = format!("5 cm{}", " + 1 mm - 1 mm".repeat(5000));
    assert!((settles_at(&with_length(&mixed)) - 0.05).abs() < 1e-12);
}

#[test]
fn if_blocks_nested_thousands_deep_are_refused() {
    let deep = |depth: usize| {
        format!(
            "pub model Deep {{
            options {{ a: one | two; }}
            parameters {{ m = 1 kg; k = 1 kN/m; }}
            coordinates {{ z }}
            supports {{ floor }}
            bodies {{ b: point(m) at (0 m, z); }}
            springs {{ {} k: b.z - floor.z; {} }}
        }}",
            "if a == one { ".repeat(depth),
            "}".repeat(depth)
        )
    };
    refused_on_line(
        &deep(MAX_GUARDS + 10),
        7,
        &format!("more than {MAX_GUARDS} conditions"),
    );
    refused_on_line(
        &deep(3000),
        7,
        &format!("brackets nest more than {MAX_BRACKETS}"),
    );
}

#[test]
fn an_else_if_chain_of_ten_thousand_branches_is_refused() {
    let branches: Vec<String> = (0..10_000)
        .map(|i| format!("if a == one {{ k{i}: b.z - floor.z, stiffness 1 kN/m; }}"))
        .collect();
    let text = format!(
        "pub model Chain {{
            options {{ a: one | two; }}
            parameters {{ m = 1 kg; }}
            coordinates {{ z }}
            supports {{ floor }}
            bodies {{ b: point(m) at (0 m, z); }}
            springs {{ {} }}
        }}",
        branches.join(" else ")
    );
    let e = compile_text(&text).expect_err("refused");
    assert!(
        e.iter().any(|e| e.message.contains("conditions deep")),
        "{:?}",
        &e[..e.len().min(3)]
    );
}

/// A model whose springs section holds `depth` braces around its spring.
fn braces(depth: usize) -> String {
    format!(
        "pub model Deep {{
            parameters {{ m = 1 kg; k = 1 kN/m; }}
            coordinates {{ z }}
            supports {{ floor }}
            bodies {{ b: point(m) at (0 m, z); }}
            springs {{ {} k: b.z - floor.z; {} }}
        }}",
        "{ ".repeat(depth),
        "} ".repeat(depth)
    )
}

#[test]
fn braces_thousands_deep_in_a_section_are_an_error_at_the_first_past_the_limit() {
    // The model's braces and the section's are two levels, so the section's brace number
    // MAX_BRACKETS - 1 is the first past the limit: the line's MAX_BRACKETS-th `{`.
    let text = braces(5000);
    let (line, column, message) = only_error(&text);
    assert_eq!(
        message,
        format!(
            "brackets nest more than {MAX_BRACKETS} deep here (parentheses, braces and square \
             brackets together)"
        )
    );
    assert_eq!(line, 6);
    let spring_line = text.lines().nth(5).expect("six lines");
    let (past, _) = (spring_line.char_indices())
        .filter(|(_, c)| *c == '{')
        .nth(MAX_BRACKETS - 1)
        .expect("deep enough");
    assert_eq!(column, past + 1, "{}", &spring_line[..past + 1]);
    // At the limit itself the braces are only a syntax error, not too deep.
    let e = compile_text(&braces(MAX_BRACKETS - 2)).expect_err("braces are no spring");
    assert!(
        e.iter().all(|e| !e.message.contains("brackets nest")),
        "{e:?}"
    );
}
