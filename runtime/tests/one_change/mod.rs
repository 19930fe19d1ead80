//! Compile-fail cases made from a sound base model by one change. Each base is written once
//! (`tests/ui/bases/NAME.rs`, itself a case that must compile), and `tests/ui/NAME/cases.txt`
//! lists the changes: `## case` names a case, `//` lines are its comment (put after the
//! base's `use` line), `- line` takes a line of the base out and the `+` lines after it go in
//! its place (indented as the line they replace), `= line` keeps a line of the base and the
//! `+` lines after it follow it. A line is named by its text without indentation and must
//! occur in the base exactly once. The case files are written next to `cases.txt` (and
//! ignored by git); their blessed `.stderr` files are kept there.

use std::path::Path;

/// The bases whose cases are generated, each with a folder of that name in `tests/ui/`.
pub const BASES: [&str; 3] = ["bouncer", "arm", "cushion"];

/// One change to a base: the lines it names and the lines it puts in.
#[derive(Debug)]
enum Edit {
    Replace(String, Vec<String>),
    After(String, Vec<String>),
}

/// A case: its name, its comment lines and its edits.
#[derive(Debug)]
struct Case {
    name: String,
    comment: Vec<String>,
    edits: Vec<Edit>,
}

fn parse_cases(text: &str, origin: &str) -> Vec<Case> {
    let mut cases: Vec<Case> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let at = || format!("{origin}:{}", n + 1);
        if line.is_empty() || line.starts_with("# ") {
            continue;
        }
        if let Some(name) = line.strip_prefix("## ") {
            cases.push(Case {
                name: name.trim().to_owned(),
                comment: vec![],
                edits: vec![],
            });
            continue;
        }
        let case = cases
            .last_mut()
            .unwrap_or_else(|| panic!("{}: a line before `## case`", at()));
        let added = |l: &str| l.strip_prefix("+ ").unwrap_or("").to_owned();
        match line.split_at(1) {
            ("/", _) => case.comment.push(line.to_owned()),
            ("-", rest) => case
                .edits
                .push(Edit::Replace(rest.trim().to_owned(), vec![])),
            ("=", rest) => case.edits.push(Edit::After(rest.trim().to_owned(), vec![])),
            ("+", _) => match case.edits.last_mut() {
                Some(Edit::Replace(_, put) | Edit::After(_, put)) => put.push(added(line)),
                None => panic!("{}: `+` without a `-` or `=` line before it", at()),
            },
            _ => panic!("{}: not a case line: {line:?}", at()),
        }
    }
    cases
}

/// The case's text: the base with the comment and the edits applied.
fn apply(base: &str, case: &Case) -> String {
    let mut lines: Vec<String> = base.lines().map(str::to_owned).collect();
    for edit in &case.edits {
        let (named, put, keep) = match edit {
            Edit::Replace(named, put) => (named, put, false),
            Edit::After(named, put) => (named, put, true),
        };
        let found: Vec<usize> = (0..lines.len())
            .filter(|&i| lines[i].trim() == named)
            .collect();
        let [i] = found[..] else {
            panic!("case {}: `{named}` is not one line of the base", case.name)
        };
        let indent = &lines[i][..lines[i].len() - lines[i].trim_start().len()];
        let put: Vec<String> = put
            .iter()
            .map(|l| {
                if l.is_empty() {
                    String::new()
                } else {
                    format!("{indent}{l}")
                }
            })
            .collect();
        let (from, to) = if keep { (i + 1, i + 1) } else { (i, i + 1) };
        lines.splice(from..to, put);
    }
    lines.splice(2..2, case.comment.iter().cloned());
    lines.join("\n") + "\n"
}

/// Writes every generated case of every base into its folder, rewriting a file only when its
/// text changed (so that two tests generating at once never see a half-written case).
pub fn write_all(root: &str) {
    for base_name in BASES {
        let base = std::fs::read_to_string(format!("{root}/tests/ui/bases/{base_name}.rs"))
            .expect("a base model");
        let origin = format!("tests/ui/{base_name}/cases.txt");
        let text = std::fs::read_to_string(format!("{root}/{origin}")).expect("cases.txt");
        for case in parse_cases(&text, &origin) {
            let path = format!("{root}/tests/ui/{base_name}/{}.rs", case.name);
            write_if_changed(Path::new(&path), &apply(&base, &case));
        }
    }
}

fn write_if_changed(path: &Path, text: &str) {
    if std::fs::read_to_string(path).is_ok_and(|old| old == text) {
        return;
    }
    let tmp = path.with_extension(format!("rs.{}.tmp", std::process::id()));
    std::fs::write(&tmp, text).expect("write a case");
    std::fs::rename(&tmp, path).expect("move a case into place");
}
