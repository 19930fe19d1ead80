//! Helpers shared by the command-line tests: run the binary, check it succeeded, read JSON.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

pub mod svg;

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

/// A command line's words, split at white space: `words("frf fairley-griffin-1989 --json")`
/// is `["frf", "fairley-griffin-1989", "--json"]`.
#[allow(dead_code)]
pub fn words(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

/// A command line's words, split at white space, each word `{}` replaced by the next of
/// `values` in turn (a path, a number written at run time), which is not split.
#[allow(dead_code)]
pub fn words_with<'a>(line: &'a str, values: &[&'a str]) -> Vec<&'a str> {
    let mut values = values.iter();
    let out = line
        .split_whitespace()
        .map(|w| match w {
            "{}" => values.next().expect("a value for each {}"),
            w => w,
        })
        .collect();
    assert!(values.next().is_none(), "more values than {{}} in {line:?}");
    out
}

/// A fresh, empty directory `name` under cargo's temporary directory for tests.
#[allow(dead_code)]
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    if dir.exists() {
        std::fs::remove_dir_all(&dir).unwrap();
    }
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Asserts that `found` and `expected` have the same rows of the same lengths and that
/// `close(x, y)` holds for each pair of entries, naming `what` and the entry that fails.
#[allow(dead_code)]
pub fn assert_rows(
    found: &[Vec<f64>],
    expected: &[Vec<f64>],
    what: &str,
    close: impl Fn(f64, f64) -> bool,
) {
    assert_eq!(found.len(), expected.len(), "{what}: rows");
    for (r, (f, e)) in found.iter().zip(expected).enumerate() {
        assert_eq!(f.len(), e.len(), "{what}: row {r}");
        for (c, (&x, &y)) in f.iter().zip(e).enumerate() {
            assert!(close(x, y), "{what}[{r}][{c}]: {x} vs {y}");
        }
    }
}

/// Asserts that the JSON object `v` has each of `keys` (split at white space).
#[allow(dead_code)]
pub fn assert_keys(v: &Value, keys: &str) {
    for key in keys.split_whitespace() {
        assert!(v.get(key).is_some(), "key `{key}` missing: {v}");
    }
}

/// Asserts that `text` contains each of `needles`.
#[allow(dead_code)]
pub fn assert_mentions(text: &str, needles: &[&str]) {
    for needle in needles {
        assert!(text.contains(needle), "`{needle}` not in {text}");
    }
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

/// Octave's command-line program: `octave-cli`, or `octave` without its GUI.
#[allow(dead_code)]
pub struct Octave(&'static str, &'static [&'static str]);

#[allow(dead_code)]
impl Octave {
    /// A command running it.
    pub fn command(&self) -> Command {
        let mut c = Command::new(self.0);
        c.args(self.1);
        c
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

/// The arguments of `humanvib fit` of the tutorial's model to its apparent mass under seat
/// motion (in a [`tutorial_dir`]), `free` free, then `rest`; the quantity is the file's.
#[allow(dead_code)]
pub fn tutorial_fit<'a>(free: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "fit",
        "seated-2dof.hvm",
        "--data",
        "seated-am.csv",
        "--input",
        "seat",
        "--free",
        free,
    ];
    args.extend_from_slice(rest);
    args
}

/// Octave, for a test that runs `what` in it. Where it is not installed: `None` and a
/// note, but a failed test in CI (`CI=true`, where `.ci/run` installs Debian's `octave`):
/// a test that needs it must not pass there unrun.
#[allow(dead_code)]
pub fn octave_or_skip(what: &str) -> Option<Octave> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    let has = |name: &str| std::env::split_paths(&path).any(|d| d.join(name).is_file());
    let found = if has("octave-cli") {
        Some(Octave("octave-cli", &[]))
    } else if has("octave") {
        Some(Octave("octave", &["--no-gui", "--no-window-system"]))
    } else {
        None
    };
    if found.is_none() {
        let ci = std::env::var("CI").is_ok_and(|v| v == "true" || v == "1");
        assert!(
            !ci,
            "CI=true but Octave is not installed (apt-get install octave): {what} must run"
        );
        eprintln!("note: Octave is not installed (apt-get install octave): {what} is not run");
    }
    found
}

/// A minimal .npy (format 1.0) reader: magic, version, header dict, little-endian f64s.
#[allow(dead_code)]
pub fn read_npy(path: &Path) -> (usize, usize, Vec<f64>) {
    let bytes = std::fs::read(path).expect("the .npy file");
    assert_eq!(&bytes[..6], b"\x93NUMPY", "{}", path.display());
    assert_eq!((bytes[6], bytes[7]), (1, 0), "version 1.0");
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    assert_eq!((10 + len) % 64, 0, "header padded to 64 bytes");
    let header = std::str::from_utf8(&bytes[10..10 + len]).expect("ASCII header");
    assert!(header.ends_with('\n'), "{header:?}");
    assert!(header.contains("'descr': '<f8'"), "{header}");
    assert!(header.contains("'fortran_order': False"), "{header}");
    let shape = header
        .split("'shape': (")
        .nth(1)
        .and_then(|s| s.split(')').next())
        .expect("a shape");
    let dims: Vec<usize> = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().expect("a dimension"))
        .collect();
    assert_eq!(dims.len(), 2, "{header}");
    let data = &bytes[10 + len..];
    assert_eq!(data.len(), 8 * dims[0] * dims[1]);
    let values = data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    (dims[0], dims[1], values)
}

/// Asserts that `actual` is within `rel` (relative) of `expected`.
#[allow(dead_code)]
pub fn assert_rel(actual: f64, expected: f64, rel: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= rel * expected.abs(),
        "{what}: {actual} is not within {rel} (relative) of {expected}"
    );
}

/// Runs `humanvib` and expects exit 2, nothing on stdout and every needle on stderr;
/// returns stderr.
#[allow(dead_code)]
pub fn fails(args: &[&str], needles: &[&str]) -> String {
    let o = humanvib(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}");
    assert!(
        o.stdout.is_empty(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in {err}");
    }
    err
}

/// Fairley and Griffin's apparent mass at `f` Hz by hand: a mass m_s = 45.6 kg on a spring
/// and a damper (5 Hz, zeta = 0.475) and a rigid mass m_r = 6 kg on the seat,
/// |M| = |m_r + m_s (1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r)|, r = f / 5 Hz.
#[allow(dead_code)]
pub fn fairley_griffin_apparent_mass(f: f64) -> f64 {
    let (m_s, m_r, zeta, r) = (45.6, 6.0, 0.475, f / 5.0);
    let (a, b) = (1.0, 2.0 * zeta * r);
    let (c, d) = (1.0 - r * r, 2.0 * zeta * r);
    let den = c * c + d * d;
    let (re, im) = ((a * c + b * d) / den, (b * c - a * d) / den);
    ((m_r + m_s * re).powi(2) + (m_s * im).powi(2)).sqrt()
}
