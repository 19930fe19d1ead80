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
