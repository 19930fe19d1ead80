//! Helpers shared by the command-line tests: run the binary, check it succeeded, read JSON.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// Runs `humanvib` with `args`.
#[allow(dead_code)] // each test binary compiles this module; not all of them use each helper
pub fn humanvib(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs `humanvib` with `args` in the directory `dir`.
#[allow(dead_code)] // each test binary compiles this module; not all of them run in a directory
pub fn humanvib_in<S: AsRef<OsStr>>(dir: &Path, args: impl IntoIterator<Item = S>) -> Output {
    Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// Runs `humanvib` and returns its stdout, asserting that it succeeded.
#[allow(dead_code)]
pub fn ok(args: &[&str]) -> String {
    let o = humanvib(args);
    assert!(
        o.status.success(),
        "{args:?}: {:?}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).expect("UTF-8")
}

/// Runs `humanvib` and parses its stdout as one JSON value.
#[allow(dead_code)]
pub fn json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).expect("stdout is exactly one JSON value")
}

/// The numbers of a JSON array.
#[allow(dead_code)] // each test binary compiles this module; not all of them read arrays
pub fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// The rows of a JSON array of arrays of numbers.
#[allow(dead_code)]
pub fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .expect("an array of rows")
        .iter()
        .map(numbers)
        .collect()
}

/// The strings of a JSON array.
#[allow(dead_code)]
pub fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_str().expect("a string").to_string())
        .collect()
}

/// Octave's command-line program, if installed (`octave-cli`, or `octave` without its GUI).
#[allow(dead_code)]
pub fn octave() -> Option<Command> {
    let path = std::env::var_os("PATH")?;
    let has = |name: &str| std::env::split_paths(&path).any(|d| d.join(name).is_file());
    if has("octave-cli") {
        Some(Command::new("octave-cli"))
    } else if has("octave") {
        let mut c = Command::new("octave");
        c.args(["--no-gui", "--no-window-system"]);
        Some(c)
    } else {
        None
    }
}

/// A fresh directory holding `docs/calibration.md`'s tutorial files.
#[allow(dead_code)]
pub fn tutorial_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("humanvib-cal-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/calibration");
    for f in ["seated-2dof.hvm", "seated-am.csv"] {
        std::fs::copy(src.join(f), dir.join(f)).unwrap();
    }
    dir
}
