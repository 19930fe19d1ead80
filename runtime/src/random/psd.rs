//! A one-sided power spectral density of a support's acceleration, and its CSV file.

use crate::input::At;
use std::path::{Path, PathBuf};

/// A one-sided power spectral density `G(f)` of an acceleration, in (m/s²)²/Hz, given at
/// strictly increasing positive frequencies (at least two) and linear in frequency between
/// them: `∫ G df` over the band is the mean square, so `sqrt(∫ G df)` is the r.m.s.
///
/// ```
/// use humanvib::random::Psd;
///
/// let g = Psd::new(vec![1.0, 3.0], vec![0.5, 1.5])?;
/// assert_eq!(g.value_at(2.0), Some(1.0));
/// assert_eq!(g.value_at(4.0), None);
/// assert_eq!(g.mean_square(), 2.0);
/// # Ok::<(), humanvib::random::PsdError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Psd {
    frequency_hz: Vec<f64>,
    values: Vec<f64>,
}

/// The unit of every PSD here: (m/s²)²/Hz.
pub const PSD_UNITS: &str = "(m/s^2)^2/Hz";

/// The header of a PSD file.
pub const PSD_HEADER: &str = "frequency_hz,psd_m2_s4_per_hz";

/// What is wrong at a place in a PSD file (or in the values given to [`Psd::new`]).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PsdProblem {
    /// No header line (the file is empty or only comments).
    #[error("no header: expected `{PSD_HEADER}`")]
    Empty,
    /// A header other than `frequency_hz,psd_m2_s4_per_hz`.
    #[error("the header must be `{PSD_HEADER}`, not `{0}`")]
    Header(String),
    /// A data line with another number of fields than two.
    #[error("{0} fields, but a PSD line has 2 (frequency_hz, psd_m2_s4_per_hz)")]
    FieldCount(usize),
    /// A field that is not a number.
    #[error("{column} `{text}` is not a number")]
    NotANumber {
        /// The column's name.
        column: &'static str,
        /// The field.
        text: String,
    },
    /// A field that is infinite or NaN.
    #[error("{column} {text} is not finite")]
    NotFinite {
        /// The column's name.
        column: &'static str,
        /// The field.
        text: String,
    },
    /// A negative spectral density.
    #[error("psd_m2_s4_per_hz {0} is negative; a power spectral density is >= 0")]
    Negative(String),
    /// A frequency that is zero or negative.
    #[error("frequency_hz {0} must be positive")]
    NotPositive(String),
    /// A frequency not above the one before it.
    #[error(
        "frequency {found} Hz does not exceed the previous {previous} Hz; frequencies must be \
         strictly increasing"
    )]
    NotIncreasing {
        /// The previous line's frequency, Hz.
        previous: f64,
        /// This line's, Hz.
        found: f64,
    },
    /// Fewer than two frequencies.
    #[error("a PSD needs at least 2 frequencies, but it has {0}")]
    TooFewPoints(usize),
    /// Frequencies and values of different lengths (in [`Psd::new`]).
    #[error("{frequencies} frequencies but {values} values")]
    LengthMismatch {
        /// Number of frequencies.
        frequencies: usize,
        /// Number of values.
        values: usize,
    },
}

/// Why a PSD could not be built or read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PsdError {
    /// The file could not be read (missing, not UTF-8, over the size cap); the system's error
    /// is the [`source`](std::error::Error::source).
    #[error("cannot read PSD `{}`: {source}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why it could not be read.
        #[source]
        source: std::io::Error,
    },
    /// A mistake in the file's text, at its file, line and column.
    #[error(transparent)]
    At(#[from] At<PsdProblem>),
    /// Values given to [`Psd::new`] that do not make a PSD; `index` is the point, from 0.
    #[error("point {index}: {problem}")]
    Value {
        /// The point, from 0.
        index: usize,
        /// What is wrong.
        problem: PsdProblem,
    },
}

impl Psd {
    /// A PSD of `values` ((m/s²)²/Hz, finite, `>= 0`) at `frequency_hz` (finite, positive,
    /// strictly increasing, at least two).
    pub fn new(frequency_hz: Vec<f64>, values: Vec<f64>) -> Result<Self, PsdError> {
        let fail = |index, problem| PsdError::Value { index, problem };
        if frequency_hz.len() != values.len() {
            let p = PsdProblem::LengthMismatch {
                frequencies: frequency_hz.len(),
                values: values.len(),
            };
            return Err(fail(0, p));
        }
        for (i, (&f, &g)) in frequency_hz.iter().zip(&values).enumerate() {
            check_point(f, g, (i > 0).then(|| frequency_hz[i - 1]))
                .map_err(|(_, problem)| fail(i, problem))?;
        }
        if frequency_hz.len() < 2 {
            return Err(fail(0, PsdProblem::TooFewPoints(frequency_hz.len())));
        }
        Ok(Psd {
            frequency_hz,
            values,
        })
    }

    /// Reads a PSD file (at most [`crate::input::DATA_FILE_LIMIT`] bytes): the header
    /// `frequency_hz,psd_m2_s4_per_hz`, then one `frequency,density` line per frequency;
    /// blank lines and lines starting with `#` are skipped. Every error names the file, the
    /// line and the column.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, PsdError> {
        let path = path.as_ref();
        let limit = crate::input::DATA_FILE_LIMIT;
        let read = |path, source| PsdError::Read { path, source };
        let text = crate::input::read_capped_or(path, limit, "a PSD file", read)?;
        Psd::from_text(&text, path)
    }

    /// Parses a PSD file's text (see [`Psd::from_path`]); `origin` names it in errors.
    ///
    /// ```
    /// use humanvib::random::Psd;
    ///
    /// let e = Psd::from_text("frequency_hz,psd_m2_s4_per_hz\n1,0.1\n2, -0.1\n", "floor.csv")
    ///     .unwrap_err();
    /// assert_eq!(
    ///     e.to_string(),
    ///     "floor.csv:3:4: psd_m2_s4_per_hz -0.1 is negative; a power spectral density is >= 0"
    /// );
    /// ```
    pub fn from_text(text: &str, origin: impl AsRef<Path>) -> Result<Self, PsdError> {
        let path = origin.as_ref();
        let at = |line, column, problem| {
            let path = path.to_path_buf();
            PsdError::At(At {
                path,
                line,
                column,
                problem,
            })
        };
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let (mut header, mut last_line) = (false, 1);
        let (mut frequency_hz, mut values) = (Vec::new(), Vec::new());
        for (i, raw) in text.lines().enumerate() {
            let line = raw.trim_end_matches('\r');
            last_line = i + 1;
            if line.trim().is_empty() || line.trim_start().starts_with('#') {
                continue;
            }
            let fields = crate::measured::fields(line);
            if !header {
                let names: Vec<&str> = fields.iter().map(|f| f.1).collect();
                if names.join(",") != PSD_HEADER {
                    return Err(at(
                        last_line,
                        1,
                        PsdProblem::Header(line.trim().to_string()),
                    ));
                }
                header = true;
                continue;
            }
            if fields.len() != 2 {
                let column = fields.get(2).map_or(1, |f| f.0);
                return Err(at(last_line, column, PsdProblem::FieldCount(fields.len())));
            }
            let f =
                number(fields[0].1, "frequency_hz").map_err(|p| at(last_line, fields[0].0, p))?;
            let g = number(fields[1].1, "psd_m2_s4_per_hz")
                .map_err(|p| at(last_line, fields[1].0, p))?;
            check_point(f, g, frequency_hz.last().copied()).map_err(|(which, p)| {
                let column = fields[which].0;
                at(last_line, column, p)
            })?;
            frequency_hz.push(f);
            values.push(g);
        }
        if !header {
            return Err(at(last_line, 1, PsdProblem::Empty));
        }
        if frequency_hz.len() < 2 {
            return Err(at(
                last_line,
                1,
                PsdProblem::TooFewPoints(frequency_hz.len()),
            ));
        }
        Ok(Psd {
            frequency_hz,
            values,
        })
    }

    /// The frequencies, Hz, increasing.
    pub fn frequency_hz(&self) -> &[f64] {
        &self.frequency_hz
    }

    /// The densities, (m/s²)²/Hz.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The lowest frequency, Hz.
    pub fn first_hz(&self) -> f64 {
        self.frequency_hz[0]
    }

    /// The highest frequency, Hz.
    pub fn last_hz(&self) -> f64 {
        self.frequency_hz[self.frequency_hz.len() - 1]
    }

    /// `G(f)` by linear interpolation between the given frequencies; `None` outside them
    /// (a PSD is not extrapolated).
    pub fn value_at(&self, frequency_hz: f64) -> Option<f64> {
        let f = &self.frequency_hz;
        if !(frequency_hz >= f[0] && frequency_hz <= self.last_hz()) {
            return None;
        }
        let k = f.partition_point(|&x| x < frequency_hz);
        if f[k] == frequency_hz {
            return Some(self.values[k]);
        }
        let w = (frequency_hz - f[k - 1]) / (f[k] - f[k - 1]);
        Some(self.values[k - 1] + w * (self.values[k] - self.values[k - 1]))
    }

    /// The mean square `∫ G df` over the PSD's own range, (m/s²)² (exact for the piecewise
    /// linear `G`: the trapezoidal rule on its own points).
    pub fn mean_square(&self) -> f64 {
        super::trapezoid(&self.frequency_hz, &self.values)
    }

    /// The PSD as the text of a PSD file (every number exact: it reads back bit for bit).
    pub fn to_csv(&self) -> String {
        let mut text = format!("{PSD_HEADER}\n");
        for (f, g) in self.frequency_hz.iter().zip(&self.values) {
            text.push_str(&format!("{f},{g}\n"));
        }
        text
    }
}

/// Checks a point; the error carries the field at fault (0 frequency, 1 density).
fn check_point(f: f64, g: f64, previous: Option<f64>) -> Result<(), (usize, PsdProblem)> {
    for (field, (x, column)) in [(f, "frequency_hz"), (g, "psd_m2_s4_per_hz")]
        .into_iter()
        .enumerate()
    {
        if !x.is_finite() {
            let text = x.to_string();
            return Err((field, PsdProblem::NotFinite { column, text }));
        }
    }
    if f <= 0.0 {
        return Err((0, PsdProblem::NotPositive(f.to_string())));
    }
    if let Some(previous) = previous
        && f <= previous
    {
        return Err((0, PsdProblem::NotIncreasing { previous, found: f }));
    }
    if g < 0.0 {
        return Err((1, PsdProblem::Negative(g.to_string())));
    }
    Ok(())
}

fn number(text: &str, column: &'static str) -> Result<f64, PsdProblem> {
    let v: f64 = text.parse().map_err(|_| PsdProblem::NotANumber {
        column,
        text: text.to_string(),
    })?;
    let text = text.to_string();
    v.is_finite()
        .then_some(v)
        .ok_or(PsdProblem::NotFinite { column, text })
}
