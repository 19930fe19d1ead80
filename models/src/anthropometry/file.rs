//! Dimension files: a subject's Table 3.1 in TOML, in centimetres.
//!
//! ```toml
//! name = "subject-17"     # optional; "subject" when absent
//! body_mass_kg = 61.5     # optional; the 15 ellipsoids' mass when absent
//!
//! [dimensions]            # all 33, keys L1 ... L33, values in cm
//! L1 = 171.2              # standing height
//! L2 = 59.0               # shoulder height (seated)
//! # ...
//! L33 = 29.1              # upper leg length
//! ```

use super::chain::Chain;
use super::dimensions::{Anthropometry, Dimension};
use super::segments::Truncation;
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

/// What is wrong with a dimension file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DimensionsErrorKind {
    /// Not TOML, a value of the wrong type, or a top-level key other than `name`,
    /// `body_mass_kg` and `dimensions` (the parser's message).
    #[error("{0}")]
    Syntax(String),
    /// A key in `[dimensions]` that is not `L1` ... `L33`.
    #[error("unknown dimension `{0}`: the keys are L1 ... L33 of Table 3.1, in cm")]
    UnknownDimension(String),
    /// A dimension that the file does not give (its line is that of `[dimensions]`).
    #[error("missing dimension {0} in [dimensions]")]
    MissingDimension(Dimension),
    /// A dimension that is zero, negative or not finite.
    #[error("dimension {dimension} must be a positive length in cm, got {value_cm}")]
    NotPositive {
        /// Which.
        dimension: Dimension,
        /// The value written, cm.
        value_cm: f64,
    },
    /// A `body_mass_kg` that is zero, negative or not finite.
    #[error("body_mass_kg must be a positive mass in kg, got {0}")]
    InvalidBodyMass(f64),
}

/// A refused dimension file: what, and where (1-based line and column, in characters).
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Dimension, DimensionsErrorKind};
///
/// let mut text = Anthropometry::indian_male_50().to_toml();
/// text = text.replace("L9 = 33.7", "L9 = -33.7");
/// let err = Anthropometry::from_toml_str(&text).unwrap_err();
/// assert!(matches!(err.kind, DimensionsErrorKind::NotPositive { dimension: Dimension::L9, .. }));
/// assert!(err.to_string().starts_with(&format!("line {}, column", err.line)));
/// assert!(err.to_string().contains("L9 (Neck Circumference)"));
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("line {line}, column {column}: {kind}")]
pub struct DimensionsError {
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1.
    pub column: usize,
    /// What is wrong.
    pub kind: DimensionsErrorKind,
}

/// Line and column (1-based, in characters) of a byte offset.
fn position(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: Option<String>,
    body_mass_kg: Option<Spanned<f64>>,
    dimensions: Spanned<BTreeMap<Spanned<String>, Spanned<f64>>>,
}

impl Anthropometry {
    /// Reads a dimension file: TOML, all 33 dimensions in cm under `[dimensions]` with keys
    /// `L1` ... `L33` (Table 3.1's numbers, not names), an optional `name` ("subject" when
    /// absent) and an optional `body_mass_kg` (the 15 ellipsoids' mass when absent):
    ///
    /// ```toml
    /// name = "subject-17"
    /// body_mass_kg = 61.5
    ///
    /// [dimensions]
    /// L1 = 171.2      # standing height
    /// L2 = 59.0       # shoulder height (seated)
    /// # ... every key up to
    /// L33 = 29.1      # upper leg length
    /// ```
    ///
    /// A missing, unknown or non-positive dimension, a bad body mass, and any TOML error
    /// are refused with the line and column they are at; never panics.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Dimension, DimensionsErrorKind};
    ///
    /// let text = Anthropometry::indian_male_50().to_toml();
    /// let s = Anthropometry::from_toml_str(&text)?;
    /// assert!((s.get(Dimension::L18) - 0.389).abs() < 1e-12);
    ///
    /// let err = Anthropometry::from_toml_str("[dimensions]\nL1 = 170\nL34 = 3\n").unwrap_err();
    /// assert_eq!((err.line, err.column), (3, 1));
    /// assert_eq!(err.kind, DimensionsErrorKind::UnknownDimension("L34".into()));
    /// # Ok::<(), humanvib_models::anthropometry::DimensionsError>(())
    /// ```
    pub fn from_toml_str(text: &str) -> Result<Anthropometry, DimensionsError> {
        let at = |offset: usize, kind: DimensionsErrorKind| {
            let (line, column) = position(text, offset);
            DimensionsError { line, column, kind }
        };
        let raw: RawFile = toml::from_str(text).map_err(|e| {
            let offset = e.span().map_or(0, |s| s.start);
            at(
                offset,
                DimensionsErrorKind::Syntax(e.message().trim().to_owned()),
            )
        })?;

        // Problems in the order they appear in the file, then what is missing.
        let mut entries: Vec<_> = raw.dimensions.get_ref().iter().collect();
        entries.sort_by_key(|(k, _)| k.span().start);
        let mut cm: [Option<f64>; 33] = [None; 33];
        for (key, value) in entries {
            let Some(d) = Dimension::from_key(key.get_ref()) else {
                let kind = DimensionsErrorKind::UnknownDimension(key.get_ref().clone());
                return Err(at(key.span().start, kind));
            };
            let v = *value.get_ref();
            if !(v.is_finite() && v > 0.0) {
                let kind = DimensionsErrorKind::NotPositive {
                    dimension: d,
                    value_cm: v,
                };
                return Err(at(value.span().start, kind));
            }
            cm[d.index()] = Some(v);
        }
        let mut dims = [0.0; 33];
        for d in Dimension::ALL {
            match cm[d.index()] {
                Some(v) => dims[d.index()] = v / 100.0,
                None => {
                    let kind = DimensionsErrorKind::MissingDimension(d);
                    return Err(at(raw.dimensions.span().start, kind));
                }
            }
        }

        let name = raw.name.unwrap_or_else(|| "subject".to_owned());
        let body_mass = match raw.body_mass_kg {
            Some(m) => {
                let v = *m.get_ref();
                if !(v.is_finite() && v > 0.0) {
                    return Err(at(m.span().start, DimensionsErrorKind::InvalidBodyMass(v)));
                }
                v
            }
            None => {
                let s = Anthropometry::from_parts(name.clone(), 1.0, dims);
                Chain::new(&s, Truncation::Printed).segment_mass_kg()
            }
        };
        Ok(Anthropometry::from_parts(name, body_mass, dims))
    }

    /// The subject as a dimension file that [`Anthropometry::from_toml_str`] reads back
    /// (values in cm, each line commented with the dimension's name).
    ///
    /// ```
    /// use humanvib_models::anthropometry::Anthropometry;
    ///
    /// let s = Anthropometry::indian_male_50();
    /// let text = s.to_toml();
    /// assert!(text.contains("L1 = 164.8"));
    /// assert_eq!(Anthropometry::from_toml_str(&text)?.dimensions_cm(), s.dimensions_cm());
    /// # Ok::<(), humanvib_models::anthropometry::DimensionsError>(())
    /// ```
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        out.push_str(
            "# A humanvib subject: the 33 dimensions of Table 3.1 (keys L1 ... L33), in cm.\n",
        );
        out.push_str(&format!("name = {}\n", toml_string(self.name())));
        out.push_str(&format!(
            "body_mass_kg = {:?}\n\n[dimensions]\n",
            self.body_mass_kg()
        ));
        for d in Dimension::ALL {
            // Rounded to 1e-9 cm so that metres-to-centimetres round-off does not show.
            let v = (self.get_cm(d) * 1e9).round() / 1e9;
            let key = format!("{} = {:?}", d.key(), v);
            out.push_str(&format!("{key:<15} # {}\n", d.label()));
        }
        out
    }
}

/// A TOML basic string.
fn toml_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::{position, toml_string};

    #[test]
    fn positions_are_one_based_and_count_characters() {
        let t = "ab\nçd = 1\n";
        assert_eq!(position(t, 0), (1, 1));
        assert_eq!(position(t, 3), (2, 1));
        assert_eq!(position(t, 5), (2, 2)); // after the two-byte ç
        assert_eq!(position(t, 1000), (3, 1));
    }

    #[test]
    fn names_are_quoted_for_toml() {
        assert_eq!(toml_string(r#"a "b" \ c"#), r#""a \"b\" \\ c""#);
        assert_eq!(toml_string("x\ty"), r#""x\u0009y""#);
    }
}
