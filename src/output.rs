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

/// Writes `content` to the file `path` (created or truncated; its directory must exist),
/// or to `out` when there is no path. A file that cannot be written is an error naming it.
pub fn emit(out: &mut dyn Write, path: Option<&Path>, content: &[u8]) -> Result<(), CliError> {
    match path {
        None => Ok(out.write_all(content)?),
        Some(path) => std::fs::write(path, content).map_err(|source| CliError::Write {
            path: path.to_path_buf(),
            source,
        }),
    }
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
