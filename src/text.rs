//! Plain-text helpers: number formatting, reflowing and wrapping.

/// The width the text output is laid out for, in columns.
pub const WIDTH: usize = 100;

/// `x` with 3 decimals; never `-0.000` (a tiny negative value prints as `0.000`).
pub fn fixed3(x: f64) -> String {
    let s = format!("{x:.3}");
    if s == "-0.000" {
        "0.000".to_string()
    } else {
        s
    }
}

/// The SI prefixes from pico to tera, by the power of ten they stand for.
const PREFIXES: [(i32, &str); 9] = [
    (-12, "p"),
    (-9, "n"),
    (-6, "\u{b5}"),
    (-3, "m"),
    (0, ""),
    (3, "k"),
    (6, "M"),
    (9, "G"),
    (12, "T"),
];

/// `value` (SI, in `unit`) in engineering units with 4 significant figures. A linear
/// stiffness and a linear damping coefficient are always in kN/m and kN*s/m, as the
/// literature's tables give them: `39700 N/m` is `39.70 kN/m`, `900 N*s/m` is
/// `0.9000 kN*s/m`, `999.96 N/m` is `1.000 kN/m`. Any other unit takes the SI prefix on its
/// first symbol that puts the rounded mantissa in [1, 1000): `0.35 m` is `350.0 mm`,
/// `0.5 kg` is `500.0 g` (the prefix on the gram), `1200 N*m/rad` is `1.200 kN*m/rad`.
/// Zero is `0.000` in the unit as given. Without a prefix (a unit whose first
/// symbol has a power, `m^2`; a pure number, unit `1 ...`; a value beyond the prefixes)
/// the value has 4 significant figures, in scientific notation outside [0.001, 10^6).
pub fn engineering(value: f64, unit: &str) -> String {
    let pure = unit.starts_with('1') || unit.is_empty();
    let with_unit = |number: String| {
        if pure {
            number
        } else {
            format!("{number} {unit}")
        }
    };
    if !value.is_finite() {
        return with_unit(value.to_string());
    }
    if let Some(kilo) = KILO_UNITS
        .iter()
        .find(|(si, _)| *si == unit)
        .map(|(_, k)| k)
    {
        return format!("{} {kilo}", significant4(value / 1e3));
    }
    if value == 0.0 {
        return with_unit("0.000".into());
    }
    // 4 significant figures, rounded once: `d.ddde±x`.
    let sci = format!("{:.3e}", value.abs());
    let (mantissa, exponent) = sci.split_once('e').expect("`{:e}` has an exponent");
    let exponent: i32 = exponent.parse().expect("an integer exponent");
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let sign = if value < 0.0 { "-" } else { "" };
    let first_end = unit.find(['*', '/', '^']).unwrap_or(unit.len());
    let (first, rest) = unit.split_at(first_end);
    // The prefix goes on the gram for a mass.
    let (base, offset) = if first == "kg" { ("g", 3) } else { (first, 0) };
    let prefixed = !pure && !rest.starts_with('^') && !base.is_empty();
    let power = 3 * (exponent + offset).div_euclid(3);
    let prefix = PREFIXES.iter().find(|(p, _)| *p == power).map(|(_, s)| *s);
    match prefix {
        Some(prefix) if prefixed => {
            // 1, 2 or 3 digits before the point.
            let whole = (exponent + offset - power) as usize + 1;
            format!(
                "{sign}{}.{} {prefix}{base}{rest}",
                &digits[..whole],
                &digits[whole..]
            )
        }
        _ => with_unit(significant4(value)),
    }
}

/// The units a parameter table always gives with the kilo prefix, and their kilo form.
const KILO_UNITS: [(&str, &str); 2] = [("N/m", "kN/m"), ("N*s/m", "kN*s/m")];

/// `value` with 4 significant figures, in scientific notation outside [0.001, 10^6)
/// (`0.4750`, `2.000e-5`); zero is `0.000`.
fn significant4(value: f64) -> String {
    if value == 0.0 {
        return "0.000".into();
    }
    let sci = format!("{:.3e}", value.abs());
    let (mantissa, exponent) = sci.split_once('e').expect("`{:e}` has an exponent");
    let exponent: i32 = exponent.parse().expect("an integer exponent");
    if (-3..6).contains(&exponent) {
        let decimals = (3 - exponent).max(0) as usize;
        format!("{value:.decimals$}")
    } else {
        let sign = if value < 0.0 { "-" } else { "" };
        format!("{sign}{mantissa}e{exponent}")
    }
}

/// `n` and the noun: `1 parameter`, `2 parameters` (`one` for exactly one, else `many`).
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// The paragraphs of a doc-comment text: lines joined by spaces, split at blank lines.
pub fn paragraphs(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut words: Vec<&str> = Vec::new();
    for line in text.lines() {
        if line.trim().is_empty() {
            if !words.is_empty() {
                out.push(words.join(" "));
                words.clear();
            }
        } else {
            words.extend(line.split_whitespace());
        }
    }
    if !words.is_empty() {
        out.push(words.join(" "));
    }
    out
}

/// A doc-comment text on one line: all whitespace collapsed to single spaces.
pub fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The doc-comment text reflowed: paragraphs separated by one blank line (`\n\n`).
pub fn reflowed(text: &str) -> String {
    paragraphs(text).join("\n\n")
}

/// `items` in lines of at most `width` columns (unless one item alone is longer), each line
/// starting with `indent` and the items separated by `separator`.
pub fn wrap_items<S: AsRef<str>>(
    items: &[S],
    indent: &str,
    separator: &str,
    width: usize,
) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    let mut columns = 0;
    for item in items {
        let item = item.as_ref();
        let len = item.chars().count();
        if line.is_empty() {
            line.push_str(indent);
            line.push_str(item);
            columns = indent.chars().count() + len;
        } else if columns + separator.chars().count() + len <= width {
            line.push_str(separator);
            line.push_str(item);
            columns += separator.chars().count() + len;
        } else {
            lines.push(std::mem::take(&mut line));
            line.push_str(indent);
            line.push_str(item);
            columns = indent.chars().count() + len;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// The words of `text` in lines of at most `width` columns, each starting with `indent`;
/// paragraphs (see [`paragraphs`]) separated by an empty line.
pub fn wrap_text(text: &str, indent: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    for (i, paragraph) in paragraphs(text).iter().enumerate() {
        if i > 0 {
            lines.push(String::new());
        }
        let words: Vec<&str> = paragraph.split_whitespace().collect();
        lines.extend(wrap_items(&words, indent, " ", width));
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed3_rounds_and_drops_negative_zero() {
        assert_eq!(fixed3(17.12345), "17.123");
        assert_eq!(fixed3(-0.0004), "0.000");
        assert_eq!(fixed3(-0.0), "0.000");
        assert_eq!(fixed3(-0.25), "-0.250");
        assert_eq!(fixed3(1.0), "1.000");
    }

    #[test]
    fn engineering_units_have_4_significant_figures_and_a_mantissa_from_1_to_1000() {
        // A linear stiffness and damping always in kN/m and kN*s/m.
        assert_eq!(engineering(39.7e3, "N/m"), "39.70 kN/m");
        assert_eq!(engineering(900.0, "N*s/m"), "0.9000 kN*s/m");
        assert_eq!(engineering(1234.5678, "N*s/m"), "1.235 kN*s/m");
        assert_eq!(engineering(1.5e6, "N/m"), "1500 kN/m");
        assert_eq!(engineering(999.96, "N/m"), "1.000 kN/m");
        assert_eq!(engineering(999.94, "N/m"), "0.9999 kN/m");
        assert_eq!(engineering(0.0, "N/m"), "0.000 kN/m");
        assert_eq!(engineering(3.0e15, "N/m"), "3.000e12 kN/m");
        // 0.99996 rounds to 1 at 4 figures: the prefix of 1, not of 0.1.
        assert_eq!(engineering(0.99996, "m"), "1.000 m");
        assert_eq!(engineering(999.96, "m"), "1.000 km");
        assert_eq!(engineering(0.0, "m"), "0.000 m");
        assert_eq!(engineering(-2.5e-3, "m"), "-2.500 mm");
        assert_eq!(engineering(4.2e-4, "s"), "420.0 \u{b5}s");
        assert_eq!(engineering(4.2e-7, "s"), "420.0 ns");
        // A mass: the prefix on the gram.
        assert_eq!(engineering(45.6, "kg"), "45.60 kg");
        assert_eq!(engineering(0.5, "kg"), "500.0 g");
        assert_eq!(engineering(0.065, "kg*m^2"), "65.00 g*m^2");
        assert_eq!(engineering(1200.0, "N*m/rad"), "1.200 kN*m/rad");
        // No prefix: a power on the first symbol, a pure number, beyond tera.
        assert_eq!(engineering(0.012346, "m^2"), "0.01235 m^2");
        assert_eq!(engineering(0.475, "1 (a pure number)"), "0.4750");
        assert_eq!(engineering(2.0e-5, "1 (a pure number)"), "2.000e-5");
        assert_eq!(engineering(3.0e15, "N*m/rad"), "3.000e15 N*m/rad");
    }

    #[test]
    fn paragraphs_join_lines_and_split_at_blank_lines() {
        let text = "The first\nparagraph.\n\n  Second   one.\n";
        assert_eq!(paragraphs(text), ["The first paragraph.", "Second one."]);
        assert_eq!(reflowed(text), "The first paragraph.\n\nSecond one.");
        assert_eq!(one_line(text), "The first paragraph. Second one.");
        assert!(paragraphs("").is_empty());
    }

    #[test]
    fn wrap_items_respects_the_width() {
        let items = ["aaa", "bbb", "ccc", "ddd"];
        let lines = wrap_items(&items, "  ", " ", 10);
        assert_eq!(lines, ["  aaa bbb", "  ccc ddd"]);
        assert!(wrap_items::<&str>(&[], "  ", " ", 10).is_empty());
        // An item longer than the width gets a line of its own.
        assert_eq!(
            wrap_items(&["x", "abcdefghijkl", "y"], "", " ", 5),
            ["x", "abcdefghijkl", "y"]
        );
    }

    #[test]
    fn wrap_text_keeps_paragraphs() {
        let lines = wrap_text("one two three\n\nfour", "> ", 9);
        assert_eq!(lines, ["> one two", "> three", "", "> four"]);
    }
}
