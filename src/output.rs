//! Writing a command's output: JSON, files or standard output, exact numbers.

use std::io::Write;
use std::path::Path;

use crate::error::CliError;

/// `value` as pretty-printed JSON and a newline.
pub fn write_json<T: serde::Serialize>(out: &mut dyn Write, value: &T) -> Result<(), CliError> {
    // Serializing these plain structs to a string cannot fail (non-finite numbers become
    // `null`); output errors come from the write alone.
    let text = serde_json::to_string_pretty(value).map_err(std::io::Error::from)?;
    writeln!(out, "{text}")?;
    Ok(())
}

/// `value` as pretty-printed JSON and a newline, in memory.
pub fn json_text<T: serde::Serialize>(value: &T) -> String {
    // As in `write_json`: these plain structs always serialize.
    let mut text = serde_json::to_string_pretty(value).unwrap_or_default();
    text.push('\n');
    text
}

/// Writes `content` to the file `path` ([`write_file`]; its directory must exist), or to
/// `out` when there is no path. A file that cannot be written is an error naming it.
pub fn emit(out: &mut dyn Write, path: Option<&Path>, content: &[u8]) -> Result<(), CliError> {
    match path {
        None => Ok(out.write_all(content)?),
        Some(path) => Ok(write_file(path, content)?),
    }
}

/// A file that could not be written, and why.
#[derive(Debug)]
pub struct WriteError {
    /// The file.
    pub path: std::path::PathBuf,
    /// Why.
    pub source: std::io::Error,
}

impl From<WriteError> for CliError {
    fn from(WriteError { path, source }: WriteError) -> CliError {
        CliError::Write { path, source }
    }
}

/// Writes `content` to `path` whole or not at all: into a temporary file beside it, flushed
/// to disk, then renamed over `path`. On a full disk or any other failure the old file (if
/// any) is untouched and no partial file remains.
pub fn write_file(path: &Path, content: &[u8]) -> Result<(), WriteError> {
    write_files(&[(path, content)])
}

/// Writes every `(path, content)` whole, or none of them: all are written to temporary files
/// beside their paths and flushed first, and only then renamed over their paths (a rename
/// needs no new space), so a failure while writing leaves every old file untouched and no
/// partial file behind. The error names the file that failed.
pub fn write_files(files: &[(&Path, &[u8])]) -> Result<(), WriteError> {
    write_files_with(files, |file, content| file.write_all(content))
}

/// [`write_files`] with the writing of each temporary file given (a test makes it fail).
fn write_files_with(
    files: &[(&Path, &[u8])],
    write: impl Fn(&mut std::fs::File, &[u8]) -> std::io::Result<()>,
) -> Result<(), WriteError> {
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |source| WriteError { path, source }
    };
    let mut written = Vec::with_capacity(files.len());
    for &(path, content) in files {
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let mut temp = temp_beside(path, dir).map_err(fail(path))?;
        write(temp.as_file_mut(), content)
            .and_then(|()| temp.as_file().sync_all())
            .map_err(fail(path))?;
        written.push((temp, path));
        stop_here_if_asked("temp", written.len());
    }
    for (i, (temp, path)) in written.into_iter().enumerate() {
        temp.persist(path).map_err(|e| fail(path)(e.error))?;
        stop_here_if_asked("rename", i + 1);
    }
    Ok(())
}

/// The moment a test kills a writer at: `HUMANVIB_STOP_AFTER=temp:N` ends the program
/// abruptly (as a kill does: nothing cleaned up) once N temporary files are written,
/// `rename:N` once N of them are renamed into place (`tests/cli_paths.rs`).
fn stop_here_if_asked(stage: &str, count: usize) {
    if std::env::var("HUMANVIB_STOP_AFTER").is_ok_and(|v| v == format!("{stage}:{count}")) {
        std::process::abort();
    }
}

/// A temporary file in `dir` that will have the permissions `path` has, or a new file's
/// (read-write for all, less the umask), not the owner-only ones temporary files are made
/// with: an export is not private just because it was written atomically.
fn temp_beside(path: &Path, dir: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".humanvib-");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let temp = builder.tempfile_in(dir)?;
    if let Ok(old) = std::fs::metadata(path) {
        temp.as_file().set_permissions(old.permissions())?;
    }
    Ok(temp)
}

/// `header`, then one line per row of `columns` (all of one length), every number exact
/// and separated by commas.
pub fn write_csv(out: &mut dyn Write, header: &str, columns: &[&[f64]]) -> Result<(), CliError> {
    writeln!(out, "{header}")?;
    for i in 0..columns.first().map_or(0, |c| c.len()) {
        let row: Vec<String> = columns.iter().map(|c| exact(c[i])).collect();
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

/// `x` as the shortest text that reads back as the same `f64` (exponent form for very
/// large and very small magnitudes).
pub fn exact(x: f64) -> String {
    format!("{x:?}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("humanvib-out-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[cfg(unix)]
    #[test]
    fn a_new_file_has_the_usual_permissions_and_an_old_one_keeps_its_own() {
        use std::os::unix::fs::PermissionsExt;
        let dir = scratch("modes");
        let mode = |p: &Path| std::fs::metadata(p).expect("a file").permissions().mode() & 0o777;
        // What the umask makes of a new file, as `std::fs::write` creates one.
        let usual = dir.join("usual");
        std::fs::write(&usual, b"x").expect("write");
        let new = dir.join("new.json");
        write_file(&new, b"{}").expect("write");
        assert_eq!(mode(&new), mode(&usual));
        let old = dir.join("old.json");
        std::fs::write(&old, b"{}").expect("write");
        std::fs::set_permissions(&old, std::fs::Permissions::from_mode(0o640)).expect("chmod");
        write_file(&old, b"[]").expect("write");
        assert_eq!(mode(&old), 0o640);
        std::fs::remove_dir_all(&dir).expect("clean up");
    }

    #[test]
    fn a_file_is_replaced_whole() {
        let dir = scratch("whole");
        let path = dir.join("m.txt");
        std::fs::write(&path, "old").unwrap();
        write_file(&path, b"new content").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new content");
        assert_eq!(entries(&dir), ["m.txt"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A writer that fails half-way through the second of three files (as a full disk
    /// does): every old file keeps its content, no new file appears, no temporary remains.
    #[test]
    fn a_failed_write_leaves_the_old_files_and_no_partial_one() {
        let dir = scratch("fail");
        let (a, b, c) = (dir.join("a.npy"), dir.join("b.npy"), dir.join("c.npy"));
        std::fs::write(&a, "old a").unwrap();
        std::fs::write(&b, "old b").unwrap();
        let files: [(&Path, &[u8]); 3] = [(&a, b"new a"), (&b, b"new b"), (&c, b"new c")];
        let e = write_files_with(&files, |file, content| {
            if content == b"new b" {
                file.write_all(&content[..2])?;
                return Err(std::io::Error::other("no space left on device"));
            }
            file.write_all(content)
        })
        .unwrap_err();
        assert!(e.path.ends_with("b.npy"), "{e:?}");
        assert_eq!(std::fs::read_to_string(&a).unwrap(), "old a");
        assert_eq!(std::fs::read_to_string(&b).unwrap(), "old b");
        assert_eq!(entries(&dir), ["a.npy", "b.npy"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
