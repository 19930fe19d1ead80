//! The Python package's tests (`python/tests/`, pytest), run on the extension module Cargo
//! builds with these tests (the dev-dependency `humanvib-python`): the module is put
//! beside the package's Python files in a directory on `PYTHONPATH`, and pytest runs in a
//! virtual environment under `target/` with NumPy, SciPy and pytest (made once, kept
//! between runs while the requirements stay the same). Where Python, `venv` or PyPI is
//! missing the test is skipped with a note, but under `CI=true` it fails: the Python tests
//! must not pass there unrun.

use std::path::{Path, PathBuf};
use std::process::Command;

/// What the tests need from PyPI.
const REQUIREMENTS: &[&str] = &["numpy", "scipy", "pytest", "matplotlib", "pandas"];

/// The repository's root.
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Whether this is CI, where a test must not be skipped.
fn ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
}

/// `None` after a note (a failure under CI) that the Python tests are not run, and why.
fn skip(why: &str) -> Option<PathBuf> {
    assert!(
        !ci(),
        "CI=true but {why}: the Python package's tests must run"
    );
    eprintln!("note: {why}: the Python package's tests are not run");
    None
}

/// The Python of the tests' virtual environment, made (or refreshed) first when needed;
/// `HUMANVIB_PYTHON` names the interpreter to make it with (default `python3`).
fn venv_python() -> Option<PathBuf> {
    let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-venv");
    let python = venv.join("bin").join("python");
    let stamp = venv.join("humanvib-requirements.txt");
    let wanted = REQUIREMENTS.join("\n");
    if python.is_file() && std::fs::read_to_string(&stamp).is_ok_and(|s| s == wanted) {
        return Some(python);
    }
    let base = std::env::var("HUMANVIB_PYTHON").unwrap_or_else(|_| "python3".into());
    let made = Command::new(&base)
        .args(["-m", "venv", "--clear"])
        .arg(&venv)
        .output();
    match made {
        Err(e) => return skip(&format!("`{base}` cannot be run ({e})")),
        Ok(out) if !out.status.success() => {
            return skip(&format!(
                "`{base} -m venv` failed: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            ));
        }
        Ok(_) => {}
    }
    let installed = Command::new(&python)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .args(REQUIREMENTS)
        .output()
        .expect("the virtual environment's python runs");
    if !installed.status.success() {
        return skip(&format!(
            "`pip install {}` failed: {}",
            REQUIREMENTS.join(" "),
            String::from_utf8_lossy(&installed.stderr).trim()
        ));
    }
    std::fs::write(&stamp, wanted).expect("the requirements' stamp is written");
    Some(python)
}

/// The extension module Cargo built beside this test (`deps/lib_humanvib.so`).
fn extension_module() -> PathBuf {
    let exe = std::env::current_exe().expect("the test's path");
    let deps = exe.parent().expect("the test's directory");
    let name = format!(
        "{}_humanvib{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let module = deps.join(&name);
    assert!(module.is_file(), "{} was not built", module.display());
    module
}

/// A directory holding the package `humanvib`: its Python files and the module.
fn package() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-package");
    let pkg = dir.join("humanvib");
    std::fs::create_dir_all(&pkg).expect("the package's directory");
    let source = root().join("python").join("humanvib");
    for entry in std::fs::read_dir(&source).expect("python/humanvib") {
        let path = entry.expect("an entry").path();
        if path.is_file() {
            std::fs::copy(&path, pkg.join(path.file_name().expect("a name")))
                .expect("a package file is copied");
        }
    }
    std::fs::copy(extension_module(), pkg.join("_humanvib.abi3.so")).expect("the module is copied");
    dir
}

#[test]
fn python_package_tests_pass() {
    let Some(python) = venv_python() else {
        return;
    };
    let out = Command::new(&python)
        .args([
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            "python/tests",
        ])
        .current_dir(root())
        .env("PYTHONPATH", package())
        .env("PYTHONDONTWRITEBYTECODE", "1")
        .env("HUMANVIB_CLI", env!("CARGO_BIN_EXE_humanvib"))
        .output()
        .expect("pytest runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stdout}");
    assert!(out.status.success(), "pytest failed:\n{stdout}\n{stderr}");
    assert!(stdout.contains(" passed"), "pytest ran no test:\n{stdout}");
}
