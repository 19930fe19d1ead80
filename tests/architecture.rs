//! `docs/architecture.md` names only files and directories that exist.
//!
//! Every name in backticks that looks like a path (it holds a `/` or ends in a file
//! extension; `name.rs::item` counts as `name.rs`) must exist. A path from the top of the
//! repository (`runtime/src/system.rs`) is taken as it is; a short one (`mod.rs`,
//! `plot/`) is looked up beside the paths named before it in the same table row or
//! paragraph (in each directory named, in the directory of each file named, and one level
//! up), then in the crates' own directories and their `src/`, where the prose about one
//! crate's pipeline names its files. Placeholders (`figures/NAME.svg`) and commands (with a
//! space) are not paths.

use std::fs;
use std::path::{Path, PathBuf};

const EXTENSIONS: [&str; 9] = [
    "rs", "md", "hvm", "csv", "svg", "png", "toml", "txt", "json",
];

/// The directories a short name may always be in: each crate's, and its `src/`.
const CRATES: [&str; 6] = [
    "",
    "core",
    "macros/engine",
    "macros/proc",
    "runtime",
    "models",
];

/// The path a backticked name stands for, if it is one.
fn as_path(code: &str) -> Option<&str> {
    let path = code.split("::").next()?;
    let charset = |c: char| c.is_ascii_alphanumeric() || "_-./*".contains(c);
    if path.is_empty() || !path.chars().all(charset) || path.starts_with('.') {
        return None;
    }
    let extension = Path::new(path).extension().and_then(|e| e.to_str());
    let file = extension.is_some_and(|e| EXTENSIONS.contains(&e));
    // A directory ends in `/`, or starts at the top of the repository (`macros/engine`);
    // `dL/dq` is a formula.
    let top = [
        "core", "macros", "runtime", "models", "src", "tests", "docs", "examples",
    ];
    let dir = path.ends_with('/')
        || path.contains('/') && top.iter().any(|t| path.split('/').next() == Some(t));
    if !file && !dir {
        return None;
    }
    // A placeholder: a name in capitals (NAME, FILE).
    let placeholder = path
        .split(['/', '.', '-'])
        .any(|part| part.len() > 1 && part.chars().all(|c| c.is_ascii_uppercase() || c == '_'));
    (!placeholder).then_some(path)
}

/// Whether `path` (a `*` in its last part standing for any name) exists under `root`.
fn exists(root: &Path, path: &str) -> bool {
    let trimmed = path.trim_end_matches('/');
    match trimmed.rsplit_once('*') {
        None => root.join(trimmed).exists(),
        Some((before, after)) => {
            let (dir, prefix) = before.rsplit_once('/').unwrap_or(("", before));
            fs::read_dir(root.join(dir)).is_ok_and(|entries| {
                entries.filter_map(Result::ok).any(|e| {
                    let name = e.file_name().to_string_lossy().into_owned();
                    name.starts_with(prefix) && name.ends_with(after)
                })
            })
        }
    }
}

/// The names in backticks of one block of text.
fn backticked(block: &str) -> Vec<&str> {
    block.split('`').skip(1).step_by(2).collect()
}

/// The paths of `doc` that exist nowhere they may be.
fn missing(root: &Path, doc: &str) -> Vec<String> {
    let mut blocks: Vec<String> = Vec::new();
    let mut paragraph = String::new();
    for line in doc.lines() {
        if line.trim().is_empty() || line.starts_with('|') || line.starts_with("```") {
            blocks.push(std::mem::take(&mut paragraph));
            if line.starts_with('|') {
                blocks.push(line.to_string());
            }
        } else {
            paragraph.push_str(line);
            paragraph.push('\n');
        }
    }
    blocks.push(paragraph);
    let mut out = Vec::new();
    for block in &blocks {
        let mut bases: Vec<PathBuf> = Vec::new();
        for path in backticked(block).into_iter().filter_map(as_path) {
            let found = if exists(root, path) {
                Some(PathBuf::from(path))
            } else {
                let crates = CRATES
                    .iter()
                    .flat_map(|c| [PathBuf::from(c), Path::new(c).join("src")]);
                bases
                    .iter()
                    .cloned()
                    .chain(crates)
                    .map(|base| base.join(path))
                    .find(|candidate| exists(root, &candidate.to_string_lossy()))
            };
            let Some(found) = found else {
                out.push(path.to_string());
                continue;
            };
            // What it names is where the names after it may be.
            let dir = if root.join(&found).is_dir() {
                found
            } else {
                found.parent().map(Path::to_path_buf).unwrap_or_default()
            };
            if let Some(parent) = dir.parent() {
                bases.push(parent.to_path_buf());
            }
            bases.push(dir);
        }
    }
    out
}

#[test]
fn every_path_the_architecture_names_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = fs::read_to_string(root.join("docs/architecture.md")).unwrap();
    let missing = missing(root, &doc);
    assert!(
        missing.is_empty(),
        "docs/architecture.md names paths that do not exist: {missing:?}"
    );
}

/// The rules on a small tree: full paths, short names beside the ones before them, globs;
/// what is gone is named, what is not a path is left alone.
#[test]
fn the_check_finds_what_is_gone() {
    let dir = tempfile::tempdir().unwrap();
    for file in [
        "runtime/src/sim/mod.rs",
        "runtime/src/sim/dopri.rs",
        "docs/a.svg",
        "examples/m/x.hvm",
    ] {
        let path = dir.path().join(file);
        fs::create_dir_all(path.parent().unwrap()).unwrap();
        fs::write(path, "").unwrap();
    }
    let doc = "| `runtime/src/sim/` | `mod.rs` (`simulate`), `dopri.rs`, `start.rs` |\n\
               | `runtime/src/lib.rs` | `dopri.rs` |\n\
               \n\
               Figures in `figures/NAME.svg`, `docs/a.svg`, models `examples/m/*.hvm`, \
               `examples/m/*.csv`, `Tape::rate`, `humanvib modes FILE.hvm`, `1/2 k s^2`, `dL/dq`,\n\
               `runtime/src/sim/mod.rs` and its `dopri.rs::step`.\n";
    // start.rs is gone; the second row names dopri.rs where it is not; no .csv matches.
    assert_eq!(
        missing(dir.path(), doc),
        [
            "start.rs",
            "runtime/src/lib.rs",
            "dopri.rs",
            "examples/m/*.csv"
        ]
    );
}
