//! No import circles: of the modules that share a parent, none uses another that uses it
//! back, directly or through others.
//!
//! Every Rust file of the workspace is read (the crates' roots, their tests, benches and
//! examples, and any other `.rs` file on its own) and its modules found from `mod`
//! declarations (`#[path]` included). Each use of a module of the same crate (`use
//! crate::...`, `use super::...`, `use child::...`, and `crate::`, `super::`, `self::`
//! paths in code) is followed through the `use` declarations that re-export it, down to
//! the module that defines the name. A use between a module and one of its ancestors is
//! the tree itself (a parent calls its children; a child reads its parent's types); any
//! other use is an edge between the two siblings under their nearest common ancestor,
//! so a file deep in `sensitivity/` that uses `model_file` makes `sensitivity` use
//! `model_file`. A circle of such edges among siblings fails the test, naming the files
//! and the paths that close it.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Str(String),
    /// `::`
    Sep,
    Punct(char),
}

/// The tokens of a Rust file without its comments; string literals keep their text (for
/// `#[path = "..."]`), character literals and lifetimes are dropped.
fn lex(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        let next = c.get(i + 1).copied();
        if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if let Some((text, end)) = raw_string(&c, i) {
            out.push(Tok::Str(text));
            i = end;
        } else if ch == '"' || (ch == 'b' && next == Some('"')) || (ch == 'c' && next == Some('"'))
        {
            i += if ch == '"' { 1 } else { 2 };
            let mut text = String::new();
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                text.push(c[i]);
                i += 1;
            }
            out.push(Tok::Str(text));
            i += 1;
        } else if ch == '\'' || (ch == 'b' && next == Some('\'')) {
            // A character literal ('a', '\n', '\u{..}', b'x') or a lifetime ('a).
            let start = if ch == 'b' { i + 1 } else { i };
            if c.get(start + 1) == Some(&'\\') {
                let mut j = start + 2;
                while j < c.len() && c[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
            } else if c.get(start + 2) == Some(&'\'') {
                i = start + 3;
            } else {
                i = start + 1;
                while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                    i += 1;
                }
            }
        } else if ch.is_alphabetic() || ch == '_' {
            let start = if ch == 'r' && next == Some('#') {
                i + 2
            } else {
                i
            };
            let mut j = start;
            while j < c.len() && (c[j].is_alphanumeric() || c[j] == '_') {
                j += 1;
            }
            out.push(Tok::Ident(c[start..j].iter().collect()));
            i = j;
        } else if ch.is_ascii_digit() {
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_' || c[i] == '.') {
                if c[i] == '.' && c.get(i + 1) == Some(&'.') {
                    break;
                }
                i += 1;
            }
        } else if ch == ':' && next == Some(':') {
            out.push(Tok::Sep);
            i += 2;
        } else {
            out.push(Tok::Punct(ch));
            i += 1;
        }
    }
    out
}

/// A raw string literal (`r"..."`, `r#"..."#`, `br#"..."#`) starting at `i`: its text and
/// the index after it.
fn raw_string(c: &[char], i: usize) -> Option<(String, usize)> {
    let mut j = i;
    if c[j] == 'b' || c[j] == 'c' {
        j += 1;
    }
    if c.get(j) != Some(&'r') {
        return None;
    }
    j += 1;
    let mut hashes = 0;
    while c.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    if c.get(j) != Some(&'"') {
        return None;
    }
    j += 1;
    let start = j;
    while j < c.len() {
        if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
            return Some((c[start..j].iter().collect(), j + 1 + hashes));
        }
        j += 1;
    }
    None
}

/// One use tree of a `use` declaration, flattened: the path, and the name it binds
/// (`None` for a glob).
struct UseItem {
    path: Vec<String>,
    name: Option<String>,
}

/// The use tree starting at `toks[*i]`, up to its `;`, appended to `out` under `prefix`.
fn use_tree(toks: &[Tok], i: &mut usize, prefix: &[String], out: &mut Vec<UseItem>) {
    let mut path = prefix.to_vec();
    while *i < toks.len() {
        match &toks[*i] {
            Tok::Sep => *i += 1,
            Tok::Ident(word) if word == "as" => {
                *i += 1;
                if let Some(Tok::Ident(alias)) = toks.get(*i) {
                    *i += 1;
                    let name = (alias != "_").then(|| alias.clone());
                    out.push(UseItem { path, name });
                }
                return;
            }
            Tok::Ident(word) => {
                path.push(word.clone());
                *i += 1;
            }
            Tok::Punct('*') => {
                *i += 1;
                out.push(UseItem { path, name: None });
                return;
            }
            Tok::Punct('{') => {
                *i += 1;
                loop {
                    match toks.get(*i) {
                        Some(Tok::Punct('}')) => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Punct(',')) => *i += 1,
                        Some(_) => use_tree(toks, i, &path, out),
                        None => return,
                    }
                }
            }
            _ => break,
        }
    }
    if let Some(last) = path.last() {
        let name = if last == "self" {
            path.pop();
            path.last().cloned()
        } else {
            Some(last.clone())
        };
        out.push(UseItem { path, name });
    }
}

struct Module {
    /// The file, relative to the workspace, and the inline module's name if it is one.
    file: PathBuf,
    inline: Option<String>,
    parent: Option<usize>,
    children: BTreeMap<String, usize>,
    /// The names its `use` declarations bind, and their paths as written.
    bindings: BTreeMap<String, Vec<String>>,
    /// Every path it uses that starts at a module of the crate, as written.
    paths: Vec<Vec<String>>,
}

struct Tree {
    root: PathBuf,
    modules: Vec<Module>,
    /// The files read, so that every other `.rs` file is read on its own.
    files: BTreeSet<PathBuf>,
}

impl Tree {
    fn name(&self, m: usize) -> String {
        let module = &self.modules[m];
        match &module.inline {
            Some(inline) => format!("{} (mod {inline})", module.file.display()),
            None => module.file.display().to_string(),
        }
    }

    /// Reads `file` as module `m` (already pushed) and the modules it declares.
    fn read(&mut self, m: usize) {
        let file = self.modules[m].file.clone();
        self.files.insert(file.clone());
        let src = fs::read_to_string(self.root.join(&file))
            .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let toks = lex(&src);
        // The module whose body each open brace is, if it opens one.
        let mut open: Vec<Option<usize>> = Vec::new();
        let mut current = m;
        let mut path_attr: Option<String> = None;
        let mut i = 0;
        while i < toks.len() {
            match &toks[i] {
                Tok::Punct('#') => {
                    if let [
                        Tok::Punct('['),
                        Tok::Ident(path),
                        Tok::Punct('='),
                        Tok::Str(value),
                        ..,
                    ] = &toks[i + 1..]
                        && path == "path"
                    {
                        path_attr = Some(value.clone());
                    }
                    i += 1;
                }
                Tok::Punct('{') => {
                    open.push(None);
                    i += 1;
                }
                Tok::Punct('}') => {
                    if let Some(Some(_)) = open.pop() {
                        current = self.modules[current].parent.expect("an inline module");
                    }
                    i += 1;
                }
                Tok::Ident(word) if word == "mod" => {
                    let Some(Tok::Ident(name)) = toks.get(i + 1) else {
                        i += 1;
                        continue;
                    };
                    let child = self.push(current, name, &file);
                    match toks.get(i + 2) {
                        Some(Tok::Punct('{')) => {
                            self.modules[child].inline = Some(self.inline_name(child));
                            open.push(Some(child));
                            current = child;
                            i += 3;
                        }
                        _ => {
                            let path = self.child_file(current, name, path_attr.take());
                            self.modules[child].file = path;
                            self.read(child);
                            i += 2;
                        }
                    }
                }
                Tok::Ident(word) if word == "use" && toks.get(i + 1) != Some(&Tok::Punct('<')) => {
                    i += 1;
                    let mut items = Vec::new();
                    use_tree(&toks, &mut i, &[], &mut items);
                    let module = &mut self.modules[current];
                    for item in items {
                        if let Some(name) = item.name {
                            module.bindings.insert(name, item.path.clone());
                        }
                        module.paths.push(item.path);
                    }
                }
                Tok::Ident(word) if ["crate", "super", "self"].contains(&word.as_str()) => {
                    let mut path = vec![word.clone()];
                    i += 1;
                    while let [Tok::Sep, Tok::Ident(next), ..] = &toks[i..] {
                        path.push(next.clone());
                        i += 2;
                    }
                    if path.len() > 1 {
                        self.modules[current].paths.push(path);
                    }
                }
                _ => i += 1,
            }
        }
    }

    fn push(&mut self, parent: usize, name: &str, file: &Path) -> usize {
        let child = self.modules.len();
        self.modules.push(Module {
            file: file.to_path_buf(),
            inline: None,
            parent: Some(parent),
            children: BTreeMap::new(),
            bindings: BTreeMap::new(),
            paths: Vec::new(),
        });
        self.modules[parent]
            .children
            .insert(name.to_string(), child);
        child
    }

    /// `a::b` for an inline module `b` inside an inline module `a` of a file.
    fn inline_name(&self, m: usize) -> String {
        let mut names = Vec::new();
        let mut at = m;
        while let Some(parent) = self.modules[at].parent {
            if self.modules[at].file != self.modules[parent].file {
                break;
            }
            let (name, _) = self.modules[parent]
                .children
                .iter()
                .find(|(_, c)| **c == at)
                .expect("a child");
            names.push(name.clone());
            if self.modules[parent].inline.is_none() {
                break;
            }
            at = parent;
        }
        names.reverse();
        names.join("::")
    }

    /// The file of `mod name;` declared in module `parent`.
    fn child_file(&self, parent: usize, name: &str, path_attr: Option<String>) -> PathBuf {
        let module = &self.modules[parent];
        let file = &module.file;
        let dir = file.parent().unwrap_or(Path::new(""));
        if let Some(path) = path_attr {
            return normalize(&dir.join(path));
        }
        let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        let owns_dir = module.parent.is_none() || stem == "mod";
        let mut base = if owns_dir {
            dir.to_path_buf()
        } else {
            dir.join(stem)
        };
        if let Some(inline) = &module.inline {
            base.extend(inline.split("::"));
        }
        let flat = base.join(format!("{name}.rs"));
        if self.root.join(&flat).exists() {
            flat
        } else {
            base.join(name).join("mod.rs")
        }
    }

    fn root_of(&self, mut m: usize) -> usize {
        while let Some(parent) = self.modules[m].parent {
            m = parent;
        }
        m
    }

    /// The module a path written in module `m` leads to: the last module it names, or the
    /// module a `use` there re-exports the next name from. `None` outside the crate.
    fn resolve(
        &self,
        m: usize,
        path: &[String],
        seen: &mut BTreeSet<(usize, String)>,
    ) -> Option<usize> {
        let (mut at, rest) = match path.first().map(String::as_str) {
            Some("crate") => (self.root_of(m), &path[1..]),
            Some("self") => (m, &path[1..]),
            Some("super") => {
                let mut at = m;
                let mut k = 0;
                while path.get(k).map(String::as_str) == Some("super") {
                    at = self.modules[at].parent?;
                    k += 1;
                }
                (at, &path[k..])
            }
            Some(first) if self.modules[m].children.contains_key(first) => (m, path),
            _ => return None,
        };
        for segment in rest {
            if let Some(&child) = self.modules[at].children.get(segment) {
                at = child;
            } else if let Some(target) = self.modules[at].bindings.get(segment) {
                if !seen.insert((at, segment.clone())) {
                    return Some(at);
                }
                return self.resolve(at, target, seen);
            } else {
                break;
            }
        }
        Some(at)
    }

    fn ancestors(&self, mut m: usize) -> Vec<usize> {
        let mut chain = vec![m];
        while let Some(parent) = self.modules[m].parent {
            chain.push(parent);
            m = parent;
        }
        chain.reverse();
        chain
    }
}

fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// Every `.rs` file under `dir`, relative to `root`, `target/` left out.
fn rust_files(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(root.join(dir))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    entries.sort();
    for name in entries {
        let path = dir.join(&name);
        let full = root.join(&path);
        if full.is_dir() {
            if name != "target" && !name.to_string_lossy().starts_with('.') {
                rust_files(root, &path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The crates' roots first (so that a file is read as the module its crate declares), then
/// every other file on its own.
fn read_workspace(root: &Path) -> Tree {
    let mut all = Vec::new();
    rust_files(root, Path::new(""), &mut all);
    let is_root = |p: &Path| {
        let parts: Vec<_> = p
            .components()
            .map(|c| c.as_os_str().to_string_lossy())
            .collect();
        let n = parts.len();
        (n >= 2 && parts[n - 2] == "src" && ["lib.rs", "main.rs"].contains(&&*parts[n - 1]))
            || (n >= 2 && ["tests", "benches", "examples"].contains(&&*parts[n - 2]))
    };
    let (roots, others): (Vec<_>, Vec<_>) = all.iter().cloned().partition(|p| is_root(p));
    let mut tree = Tree {
        root: root.to_path_buf(),
        modules: Vec::new(),
        files: BTreeSet::new(),
    };
    for file in roots.into_iter().chain(others) {
        if tree.files.contains(&file) {
            continue;
        }
        tree.modules.push(Module {
            file,
            inline: None,
            parent: None,
            children: BTreeMap::new(),
            bindings: BTreeMap::new(),
            paths: Vec::new(),
        });
        let m = tree.modules.len() - 1;
        tree.read(m);
    }
    tree
}

/// Why sibling `from` uses sibling `to`: a module inside `from`, and the path it wrote.
type Edges = BTreeMap<(usize, usize), (usize, String)>;

fn sibling_edges(tree: &Tree) -> Edges {
    let mut edges = Edges::new();
    for (m, module) in tree.modules.iter().enumerate() {
        let from = tree.ancestors(m);
        for path in &module.paths {
            let Some(target) = tree.resolve(m, path, &mut BTreeSet::new()) else {
                continue;
            };
            let to = tree.ancestors(target);
            let common = from.iter().zip(&to).take_while(|(a, b)| a == b).count();
            if common == 0 || common == from.len() || common == to.len() {
                continue;
            }
            edges
                .entry((from[common], to[common]))
                .or_insert((m, path.join("::")));
        }
    }
    edges
}

/// The circles among siblings: each strongly connected set of two or more, as one circle
/// through it.
fn circles(tree: &Tree) -> Vec<String> {
    let edges = sibling_edges(tree);
    let mut next: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for &(a, b) in edges.keys() {
        next.entry(a).or_default().push(b);
    }
    let reach = |start: usize| {
        let mut seen = BTreeSet::from([start]);
        let mut stack = vec![start];
        while let Some(n) = stack.pop() {
            for &m in next.get(&n).into_iter().flatten() {
                if seen.insert(m) {
                    stack.push(m);
                }
            }
        }
        seen
    };
    let mut reported: BTreeSet<usize> = BTreeSet::new();
    let mut out = Vec::new();
    for &start in next.keys() {
        if reported.contains(&start) {
            continue;
        }
        // The shortest way back to `start`, breadth first.
        let mut back: BTreeMap<usize, usize> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([start]);
        let mut closing = None;
        while let Some(n) = queue.pop_front() {
            for &m in next.get(&n).into_iter().flatten() {
                if m == start {
                    closing = Some(n);
                    queue.clear();
                    break;
                }
                if let std::collections::btree_map::Entry::Vacant(e) = back.entry(m) {
                    e.insert(n);
                    queue.push_back(m);
                }
            }
        }
        let Some(mut n) = closing else { continue };
        let mut circle = vec![start];
        while n != start {
            circle.push(n);
            n = back[&n];
        }
        circle[1..].reverse();
        let from_start = reach(start);
        reported.extend(
            next.keys()
                .filter(|&&k| from_start.contains(&k) && reach(k).contains(&start)),
        );
        let mut text = String::from("a circle:");
        for (k, &a) in circle.iter().enumerate() {
            let b = circle[(k + 1) % circle.len()];
            let (user, path) = &edges[&(a, b)];
            text.push_str(&format!(
                "\n  {} uses {} ({} writes `{path}`)",
                tree.name(a),
                tree.name(b),
                tree.name(*user)
            ));
        }
        out.push(text);
    }
    out
}

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn no_module_uses_a_sibling_that_uses_it_back() {
    let tree = read_workspace(&workspace());
    let found = circles(&tree);
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The scan reads what it must: every file, the modules `mod` declares, and the uses
/// written every way, on a small crate written here whose circles are known.
#[test]
fn the_scan_finds_circles_written_every_way() {
    let dir = tempfile::tempdir().unwrap();
    let write = |path: &str, text: &str| {
        let full = dir.path().join(path);
        fs::create_dir_all(full.parent().unwrap()).unwrap();
        fs::write(full, text).unwrap();
    };
    write(
        "a/src/lib.rs",
        "mod one; mod two; mod three; pub mod deep; pub use two::Two;\n\
         mod inline { use crate::one::One; }\n",
    );
    // one -> two through the root's re-export, two -> one by a path in code: a circle.
    write(
        "a/src/one.rs",
        "use crate::Two; pub struct One; // crate::three::X\n",
    );
    write(
        "a/src/two.rs",
        "pub struct Two; fn f() { let _ = \"crate::three\"; crate::one::One; }\n",
    );
    // three -> deep, deep/inner -> three: a circle between three and deep.
    // (What the comment in one.rs and the string in two.rs name is not read: with three ->
    // one they would join all three in one circle.)
    write(
        "a/src/three.rs",
        "use super::deep::{self, inner::{Inner as I}}; use crate::one::One;\n",
    );
    write("a/src/deep/mod.rs", "pub mod inner; mod parent_only;\n");
    write(
        "a/src/deep/inner.rs",
        "pub struct Inner; fn g() { super::super::three::h(); }\n",
    );
    // A child using its parent and the parent its child is the tree, not a circle.
    write(
        "a/src/deep/parent_only.rs",
        "use super::inner::Inner; use super::*;\n",
    );
    write("a/tests/t.rs", "mod common; use common::x;\n");
    write("a/tests/common/mod.rs", "pub fn x() {}\n");
    // A file no crate declares is read on its own.
    write(
        "a/loose/l.rs",
        "mod m { fn f() { super::n::g() } } mod n { fn g() { super::m::f(); } }\n",
    );
    let tree = read_workspace(dir.path());
    assert!(tree.files.contains(Path::new("a/tests/common/mod.rs")));
    assert!(tree.files.contains(Path::new("a/src/deep/parent_only.rs")));
    let found = circles(&tree);
    assert_eq!(found.len(), 3, "{}", found.join("\n"));
    assert!(
        found[0].contains("a/src/one.rs uses a/src/two.rs (a/src/one.rs writes `crate::Two`)"),
        "{}",
        found[0]
    );
    assert!(
        found[0].contains("a/src/two.rs uses a/src/one.rs (a/src/two.rs writes `crate::one::One`)"),
        "{}",
        found[0]
    );
    assert!(
        found[1].contains("a/src/three.rs uses a/src/deep/mod.rs"),
        "{}",
        found[1]
    );
    assert!(found[1].contains("a/src/deep/mod.rs uses a/src/three.rs (a/src/deep/inner.rs writes `super::super::three::h`)"), "{}", found[1]);
    assert!(
        found[2].contains("a/loose/l.rs (mod m) uses a/loose/l.rs (mod n)"),
        "{}",
        found[2]
    );
}
