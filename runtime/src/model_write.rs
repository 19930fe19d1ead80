//! A model file with other parameter values (a fitted model's, written by `humanvib fit
//! --out`): the text of the model, each named parameter's value replaced by its new value
//! in SI, then read back and checked to give the same matrices before anything is written.
//!
//! ```
//! use humanvib::model_file;
//! use humanvib::model_write::with_values;
//!
//! let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } coordinates { z } \
//!     supports { floor } bodies { body: point(m) at (0 m, z); } springs { k: body.z - floor.z; } }";
//! let model = model_file::from_str(text, "b.hvm")?.remove(0);
//! let fitted = with_values("b.hvm", text, &model, &[70.0, 41_000.5])?;
//! assert!(fitted.contains("k = 41000.5 N/m;"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::Model;
use crate::model_file::{self, FileModel};

/// Why the text with the new values could not be written: a value not written once as
/// `name = VALUE;` in a parameters block, or a text that does not read back to the same
/// values and matrices.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("cannot write the fitted model: {0}")]
pub struct WriteError(String);

/// The byte ranges of `text` that are code (not inside `//` or `/* */` comments).
fn code_mask(text: &str) -> Vec<bool> {
    let b = text.as_bytes();
    let mut mask = vec![true; b.len()];
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                mask[i] = false;
                i += 1;
            }
        } else if b[i..].starts_with(b"/*") {
            let end = text[i + 2..].find("*/").map_or(b.len(), |e| i + 2 + e + 2);
            mask[i..end].iter_mut().for_each(|m| *m = false);
            i = end;
        } else {
            i += 1;
        }
    }
    mask
}

/// Where the value of parameter `name` is written in `text` (`name = VALUE;` inside a
/// `parameters { }` block, outside comments): the byte range of VALUE, if exactly once.
fn value_range(text: &str, name: &str) -> Option<(usize, usize)> {
    let mask = code_mask(text);
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut found = Vec::new();
    for (at, _) in text.match_indices(name) {
        if !mask[at]
            || text[..at].chars().next_back().is_some_and(ident)
            || text[at + name.len()..].chars().next().is_some_and(ident)
        {
            continue;
        }
        let rest = &text[at + name.len()..];
        let trimmed = rest.trim_start();
        if !trimmed.starts_with('=') || trimmed.starts_with("==") {
            continue;
        }
        let start = at + name.len() + (rest.len() - trimmed.len()) + 1;
        let Some(end) = text[start..].find(';').map(|e| start + e) else {
            continue;
        };
        // Inside a parameters block: the last block keyword before it is `parameters`.
        let before = &text[..at];
        let block = before.rfind("parameters");
        let other = [
            "springs",
            "dampers",
            "bodies",
            "outputs",
            "coordinates",
            "supports",
        ]
        .iter()
        .filter_map(|k| before.rfind(k))
        .max();
        if block.is_some_and(|p| other.is_none_or(|o| p > o)) {
            found.push((start, end));
        }
    }
    (found.len() == 1).then(|| found[0])
}

/// `value` in SI written with `unit` as the model language reads it.
fn literal(value: f64, unit: &str) -> String {
    if unit == "1" || unit.starts_with("1 ") {
        format!(" {:?} %", value * 100.0)
    } else {
        format!(" {value:?} {unit}")
    }
}

/// The text of `source` with the parameters of `model` set to `values` (SI, in declaration
/// order), checked by reading it back: the variant of the same name must have these values
/// and the same matrices as `model` at them.
pub fn with_values(
    path: &str,
    source: &str,
    model: &FileModel,
    values: &[f64],
) -> Result<String, WriteError> {
    let changed = model
        .parameters()
        .iter()
        .zip(values)
        .filter(|(p, v)| p.value != **v);
    let mut edits = Vec::new();
    for (p, &v) in changed {
        let range = value_range(source, &p.name).ok_or_else(|| {
            WriteError(format!(
                "the value of `{}` is not written once as `{} = VALUE;` in a parameters \
                 block of {path}",
                p.name, p.name
            ))
        })?;
        edits.push((range, literal(v, &p.unit)));
    }
    edits.sort_by_key(|e| std::cmp::Reverse(e.0.0));
    let mut text = source.to_string();
    for ((a, b), new) in edits {
        text.replace_range(a..b, &new);
    }
    check(path, &text, model, values)?;
    Ok(text)
}

/// The written text reads back to the same parameter values and matrices.
fn check(path: &str, text: &str, model: &FileModel, values: &[f64]) -> Result<(), WriteError> {
    let fail = WriteError;
    let back = model_file::from_str(text, path).map_err(|e| fail(e.to_string()))?;
    let name = &*model.info().name;
    let back = back
        .into_iter()
        .find(|m| m.info().name == name)
        .ok_or_else(|| fail(format!("{name} is not in the text written")))?;
    let read: Vec<f64> = back.parameters().iter().map(|p| p.value).collect();
    if read != values {
        return Err(fail(format!(
            "its parameters read back as {read:?}, not {values:?}"
        )));
    }
    let (a, b) = (
        model
            .linear_system_with(values)
            .map_err(|e| fail(e.to_string()))?,
        back.linear_system(),
    );
    if a.matrices != b.matrices {
        return Err(fail("its matrices differ from the fitted model's".into()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "// k = 3 in a comment\npub model B {\n    parameters { m = 70 kg; k = 35 kN/m; /* k = 2 */ r = 50 %; }\n    coordinates { z }\n    supports { floor }\n    bodies { body: point(m * r * 2) at (0 m, z); }\n    springs { k: body.z - floor.z; }\n}\n";

    #[test]
    fn values_are_replaced_in_the_parameters_block_only_and_read_back() {
        let model = model_file::from_str(TEXT, "b.hvm").unwrap().remove(0);
        let text = with_values("b.hvm", TEXT, &model, &[70.0, 41_000.5, 0.25]).unwrap();
        assert!(text.contains("k = 41000.5 N/m;"), "{text}");
        assert!(text.contains("r = 25.0 %;"), "{text}");
        assert!(text.starts_with("// k = 3 in a comment"));
        assert!(text.contains("/* k = 2 */"));
        assert!(text.contains("springs { k: body.z - floor.z; }"));
    }
}
