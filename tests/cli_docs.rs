//! The documentation is true: every `humanvib ...` and `cargo run --release [-- ...]`
//! command in a code block of the README, the tutorial and the random-vibration page runs,
//! exactly as written, and succeeds; every link in the README and `docs/` points at a file of the repository.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::assert_mentions;

/// The repository's root (this crate's manifest directory).
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The commands in the fenced code blocks of `markdown`: each line that starts with
/// `humanvib ` or is `cargo run --release [-- ARGS]`, a trailing `# comment` removed, as the
/// program's arguments (words split at spaces; the documented commands quote nothing).
fn commands(markdown: &str) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    // Inside a block of shell commands (```sh, ```text, ```console or a bare ```), not one
    // of Rust or TOML.
    let mut block: Option<bool> = None;
    for line in markdown.lines() {
        let trimmed = line.trim();
        if let Some(info) = trimmed.strip_prefix("```") {
            block = match block {
                Some(_) => None,
                None => Some(matches!(
                    info.trim(),
                    "" | "sh" | "text" | "console" | "bash"
                )),
            };
            continue;
        }
        if block != Some(true) {
            continue;
        }
        let command = trimmed.split(" # ").next().unwrap_or("").trim();
        let args = if let Some(rest) = command.strip_prefix("humanvib ") {
            rest
        } else if command == "cargo run --release" {
            ""
        } else if let Some(rest) = command.strip_prefix("cargo run --release -- ") {
            rest
        } else {
            continue;
        };
        found.push(args.split_whitespace().map(String::from).collect());
    }
    found
}

#[test]
fn the_command_extraction_reads_blocks_only() {
    let text = "`humanvib list` inline\n```sh\nhumanvib modes x --json   # a comment\n\
                cargo run --release\ncargo run --release -- list\ncargo test\n```\n\
                humanvib outside\n```toml\nhumanvib = { path = \"x\" }\n```\n";
    assert_eq!(
        commands(text),
        [vec!["modes", "x", "--json"], vec![], vec!["list"]]
    );
}

/// Runs every documented command in a fresh directory that links the repository's
/// `examples` and `docs`, so that relative paths work as from the root and what a command
/// writes (the report of a bare `cargo run --release`) stays out of the repository.
#[cfg(unix)]
#[test]
fn every_command_in_the_readme_and_the_tutorial_runs_as_written() {
    let dir = std::env::temp_dir().join(format!("humanvib-docs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    for linked in ["examples", "docs"] {
        std::os::unix::fs::symlink(root().join(linked), dir.join(linked)).expect("symlink");
    }
    let mut ran = 0;
    for doc in ["README.md", "docs/tutorial.md", "docs/random.md"] {
        let text = std::fs::read_to_string(root().join(doc)).expect("the document");
        let list = commands(&text);
        assert!(!list.is_empty(), "{doc} shows no command");
        for args in list {
            let out = Command::new(env!("CARGO_BIN_EXE_humanvib"))
                .args(&args)
                .current_dir(&dir)
                .output()
                .expect("the binary runs");
            assert!(
                out.status.success(),
                "{doc}: `humanvib {}` failed ({:?}):\n{}",
                args.join(" "),
                out.status,
                String::from_utf8_lossy(&out.stderr)
            );
            assert!(
                !out.stdout.is_empty(),
                "{doc}: `{}` printed nothing",
                args.join(" ")
            );
            ran += 1;
        }
    }
    // A bare `cargo run --release` (in the tutorial) wrote the report here.
    assert!(dir.join("humanvib-report/index.html").is_file());
    assert!(ran >= 15, "{ran} commands");
    std::fs::remove_dir_all(&dir).ok();
}

/// The targets of the markdown links `[text](target)` in `text`.
fn links(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("](") {
        let tail = &rest[at + 2..];
        let Some(end) = tail.find(')') else { break };
        found.push(tail[..end].to_string());
        rest = &tail[end..];
    }
    found
}

/// No link leaves the repository: every link in the README and in `docs/*.md` is an anchor
/// or a relative path to a file or directory that exists inside the repository (no web
/// address, no absolute path, no `..` above the root).
#[test]
fn every_link_points_inside_the_repository() {
    let root = root().canonicalize().expect("the root");
    let mut documents = vec![root.join("README.md")];
    for entry in std::fs::read_dir(root.join("docs")).expect("docs/") {
        let path = entry.expect("an entry").path();
        if path.extension().is_some_and(|e| e == "md") {
            documents.push(path);
        }
    }
    let mut checked = 0;
    for doc in &documents {
        let text = std::fs::read_to_string(doc).expect("the document");
        let base = doc.parent().unwrap_or(Path::new("."));
        for link in links(&text) {
            // Grammar in code (`[+|-](x|z)`) is not a link: a target with a space or a `|`.
            if link.contains([' ', '|']) || link.starts_with('#') {
                continue;
            }
            assert!(
                !link.contains("://") && !link.starts_with('/'),
                "{}: `{link}` leaves the repository",
                doc.display()
            );
            let file = link.split('#').next().unwrap_or("");
            let target = base
                .join(file)
                .canonicalize()
                .unwrap_or_else(|_| panic!("{}: `{link}` points at nothing", doc.display()));
            assert!(
                target.starts_with(&root),
                "{}: `{link}` leaves the repository",
                doc.display()
            );
            checked += 1;
        }
    }
    assert!(checked > 0);
}

/// What replaced damping couples to the supports is in `frf --help` and in the language
/// reference, not only in `docs/architecture.md`: the quasi-static motion it is relative
/// to, and the beta K part as a damper beside every spring, to the supports too.
#[test]
fn the_rayleigh_damping_of_support_motion_is_documented_where_it_is_used() {
    let help = common_help(&["frf", "--help"]);
    assert_mentions(
        &help,
        &[
            "quasi-static",
            "Cu = -C S",
            "Cu = BETA Ku",
            "rigid motion of the supports",
        ],
    );
    let language = std::fs::read_to_string(root().join("docs/language.md")).expect("read");
    assert_mentions(
        &language,
        &[
            "quasi-static",
            "`Cu = -C S`",
            "`Cu = beta Ku`",
            "Damping chosen at run time",
        ],
    );
}

/// The help text of `args`, its lines joined.
fn common_help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(out.status.success());
    String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}
