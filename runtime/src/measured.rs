//! Measured frequency responses read from CSV: what a model is calibrated against.
//!
//! ```text
//! # comment lines start with '#' (source, subjects, conditions)
//! frequency_hz,modulus_kg,phase_deg,sd_kg
//! 0.5,52.1,-1.2,0.8
//! 1.0,53.4,-2.9,0.8
//! ```
//!
//! * The first column is `frequency_hz` (Hz, positive, strictly increasing).
//! * The second is `modulus_UNIT` (or `magnitude_UNIT`, so that `humanvib frf --csv` output
//!   reads back); the unit names the quantity: `kg` apparent mass, `1` or `ratio`
//!   transmissibility, `N*s/m` or `N_s_per_m` mechanical impedance. Moduli are finite and
//!   not negative.
//! * Then, in any order and each at most once: `phase_deg` (degrees, any finite value),
//!   either `sd_UNIT` (the standard deviation of the modulus, in a unit of the same
//!   quantity, positive) or `weight` (a relative weight, not negative, not all zero), and
//!   with `phase_deg`, `sd_phase_deg` (the standard deviation of the phase, degrees,
//!   positive).
//! * Blank lines and lines starting with `#` are skipped; the comments are kept.
//! * Fields are separated by commas; a line with a semicolon is refused as such (a
//!   spreadsheet's export with `;` between fields and `,` as the decimal point).
//!
//! Every error names the file, the line and the column (`file:line:column: problem`).
//!
//! ```
//! use humanvib::measured::{self, MeasuredQuantity};
//!
//! let set = measured::from_str("# seat 1\nfrequency_hz,modulus_kg,phase_deg\n2,60,-5\n4,71.5,-20\n", "am.csv")?;
//! assert_eq!(set.quantity, MeasuredQuantity::ApparentMass);
//! assert_eq!(set.points[1].modulus, 71.5);
//! assert_eq!(set.points[1].phase_deg, Some(-20.0));
//! assert_eq!(set.comments, ["seat 1"]);
//!
//! let e = measured::from_str("frequency_hz,modulus_kg\n2,-60\n", "am.csv").unwrap_err();
//! assert_eq!(e.to_string(), "am.csv:2:3: modulus_kg -60 is negative");
//! # Ok::<(), humanvib::measured::MeasuredError>(())
//! ```

use std::fmt;
use std::path::{Path, PathBuf};

/// The quantity a measured set holds, named by the unit of its modulus.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeasuredQuantity {
    /// Apparent mass, kg.
    ApparentMass,
    /// Transmissibility, dimensionless.
    Transmissibility,
    /// Mechanical impedance, N·s/m.
    Impedance,
}

impl MeasuredQuantity {
    /// The quantity a unit written in a column name stands for (`kg`, `1`, `ratio`,
    /// `N*s/m`, `N_s_per_m`), if any.
    pub fn from_unit(unit: &str) -> Option<MeasuredQuantity> {
        match unit {
            "kg" => Some(MeasuredQuantity::ApparentMass),
            "1" | "ratio" => Some(MeasuredQuantity::Transmissibility),
            "N*s/m" | "N_s_per_m" => Some(MeasuredQuantity::Impedance),
            _ => None,
        }
    }

    /// The SI unit of the modulus: `kg`, `1` or `N*s/m`.
    pub fn unit(self) -> &'static str {
        match self {
            MeasuredQuantity::ApparentMass => "kg",
            MeasuredQuantity::Transmissibility => "1",
            MeasuredQuantity::Impedance => "N*s/m",
        }
    }

    /// The quantity's name: `apparent mass`, `transmissibility` or `mechanical impedance`.
    pub fn name(self) -> &'static str {
        match self {
            MeasuredQuantity::ApparentMass => "apparent mass",
            MeasuredQuantity::Transmissibility => "transmissibility",
            MeasuredQuantity::Impedance => "mechanical impedance",
        }
    }
}

impl fmt::Display for MeasuredQuantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One measured frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasuredPoint {
    /// The frequency, Hz.
    pub frequency_hz: f64,
    /// The modulus, in the set's [`MeasuredQuantity::unit`].
    pub modulus: f64,
    /// The phase, degrees, if measured.
    pub phase_deg: Option<f64>,
    /// The standard deviation of the modulus, same unit, if given.
    pub sd: Option<f64>,
    /// A relative weight, if given instead of a standard deviation.
    pub weight: Option<f64>,
    /// The standard deviation of the phase, degrees, if given.
    pub sd_phase_deg: Option<f64>,
}

/// A measured frequency response: one quantity at increasing frequencies.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredSet {
    /// Where it was read from (the origin given to [`from_str`]).
    pub path: PathBuf,
    /// The quantity, from the modulus column's unit.
    pub quantity: MeasuredQuantity,
    /// The points, by increasing frequency.
    pub points: Vec<MeasuredPoint>,
    /// The comment lines, without their `#` and surrounding spaces.
    pub comments: Vec<String>,
}

impl MeasuredSet {
    /// Whether every point has a phase.
    pub fn has_phase(&self) -> bool {
        self.points.iter().all(|p| p.phase_deg.is_some())
    }
}

/// What is wrong at a place in a measured-data file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Problem {
    /// No header line (the file is empty or only comments).
    #[error(
        "no header: expected `frequency_hz,modulus_UNIT[,phase_deg][,sd_UNIT|weight][,sd_phase_deg]`"
    )]
    Empty,
    /// A header but no data line.
    #[error("no data lines after the header")]
    NoPoints,
    /// The first column is not `frequency_hz`.
    #[error("the first column must be `frequency_hz`, not `{0}`")]
    FirstColumn(String),
    /// No modulus column after the frequency.
    #[error(
        "the second column must be the modulus, `modulus_UNIT` with UNIT kg, 1, ratio, N*s/m \
         or N_s_per_m{}", found_text(.0)
    )]
    MissingModulus(Option<String>),
    /// A modulus or standard-deviation column with an unknown unit.
    #[error("unknown unit `{unit}` in `{column}`; the units are kg, 1, ratio, N*s/m, N_s_per_m")]
    UnknownUnit {
        /// The column's name.
        column: String,
        /// The unit read.
        unit: String,
    },
    /// A column this format does not have.
    #[error(
        "unknown column `{name}`{}; the columns after `frequency_hz` and the modulus are: {}",
        crate::names::did_you_mean_aside(.name, .known.iter().map(String::as_str)),
        .known.join(", ")
    )]
    UnknownColumn {
        /// The column's name.
        name: String,
        /// The columns the file may have after frequency and modulus: `phase_deg`, the
        /// standard deviation in the modulus's unit, `weight`, `sd_phase_deg`.
        known: Vec<String>,
    },
    /// Fields separated by semicolons (a spreadsheet's export in some locales), not commas.
    #[error(
        "this file seems to use ';' between fields; humanvib reads comma-separated values \
         (with '.' as the decimal point)"
    )]
    Semicolons,
    /// A column given twice, or both a standard deviation and a weight.
    #[error("column `{0}` repeats a column already given (phase once; sd or weight, once)")]
    DuplicateColumn(String),
    /// A standard deviation in a unit of another quantity than the modulus.
    #[error("`{column}` is in {found}, but the modulus is {expected}")]
    SdUnit {
        /// The column's name.
        column: String,
        /// The quantity of its unit.
        found: MeasuredQuantity,
        /// The quantity of the modulus.
        expected: MeasuredQuantity,
    },
    /// A data line with another number of fields than the header.
    #[error("{found} fields, but the header has {expected}")]
    FieldCount {
        /// The header's number of columns.
        expected: usize,
        /// This line's.
        found: usize,
    },
    /// A field that is not a number.
    #[error("{column} `{text}` is not a number")]
    NotANumber {
        /// The column's name.
        column: String,
        /// The field.
        text: String,
    },
    /// A field that is infinite or NaN.
    #[error("{column} {text} is not finite")]
    NotFinite {
        /// The column's name.
        column: String,
        /// The field.
        text: String,
    },
    /// A negative modulus or weight.
    #[error("{column} {text} is negative")]
    Negative {
        /// The column's name.
        column: String,
        /// The field.
        text: String,
    },
    /// A frequency that is zero or negative, or a standard deviation that is zero.
    #[error("{column} {text} must be positive")]
    NotPositive {
        /// The column's name.
        column: String,
        /// The field.
        text: String,
    },
    /// A frequency not above the one before it.
    #[error(
        "frequency {found} Hz does not exceed the previous {previous} Hz; frequencies must be strictly increasing"
    )]
    NotIncreasing {
        /// The previous line's frequency, Hz.
        previous: f64,
        /// This line's, Hz.
        found: f64,
    },
    /// Weights that are all zero.
    #[error("every weight is zero")]
    AllWeightsZero,
    /// A phase's standard deviation without a phase.
    #[error(
        "`sd_phase_deg` is the standard deviation of the phase, but there is no `phase_deg` column"
    )]
    SdPhaseWithoutPhase,
    /// A point made in memory that has a value (the column named) the first point has not,
    /// or has not one the first point has: a set's points have the same columns.
    #[error("this point and the first differ in having `{0}`: every point has it, or none")]
    Uneven(String),
}

fn found_text(found: &Option<String>) -> String {
    match found {
        Some(c) => format!(", not `{c}`"),
        None => String::new(),
    }
}

/// Why a measured-data file was refused.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MeasuredError {
    /// The file could not be read (missing, not UTF-8, over the size cap); the system's
    /// error is the [`source`](std::error::Error::source).
    #[error("cannot read measured data `{}`: {source}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why it could not be read.
        #[source]
        source: std::io::Error,
    },
    /// A mistake in the file's text.
    #[error("{}:{line}:{column}: {problem}", .path.display())]
    At {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// The column (character), from 1.
        column: usize,
        /// What is wrong.
        problem: Problem,
    },
    /// A set made in memory of no points ([`MeasuredSet::from_points`]).
    #[error("no points: a measured set has at least one")]
    NoPoints,
    /// A mistake in a point of a set made in memory ([`MeasuredSet::from_points`]).
    #[error("point {index} (from 0): {problem}")]
    Point {
        /// The point's index in the points given, from 0.
        index: usize,
        /// What is wrong.
        problem: Problem,
    },
}

impl MeasuredError {
    /// The problem, for a mistake in the text or in a point.
    pub fn problem(&self) -> Option<&Problem> {
        match self {
            MeasuredError::At { problem, .. } | MeasuredError::Point { problem, .. } => {
                Some(problem)
            }
            MeasuredError::Read { .. } | MeasuredError::NoPoints => None,
        }
    }
}

/// Reads the measured-data file at `path` (at most [`crate::input::DATA_FILE_LIMIT`]
/// bytes); see the [module](self) for the format.
pub fn from_path(path: impl AsRef<Path>) -> Result<MeasuredSet, MeasuredError> {
    let path = path.as_ref();
    let limit = crate::input::DATA_FILE_LIMIT;
    let read = |path, source| MeasuredError::Read { path, source };
    let text = crate::input::read_capped_or(path, limit, "a measured-data file", read)?;
    from_str(&text, path)
}

/// What a column holds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Column {
    Frequency,
    Modulus,
    Phase,
    Sd,
    Weight,
    SdPhase,
}

/// A line's fields with the column (character, from 1) each starts at, trimmed.
pub(crate) fn fields(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for piece in line.split(',') {
        let lead = piece.len() - piece.trim_start().len();
        let column = line[..start + lead].chars().count() + 1;
        out.push((column, piece.trim()));
        start += piece.len() + 1;
    }
    out
}

/// Parses measured data from `text`; `origin` names it in errors and in the result.
pub fn from_str(text: &str, origin: impl AsRef<Path>) -> Result<MeasuredSet, MeasuredError> {
    let path = origin.as_ref().to_path_buf();
    let at = |line: usize, column: usize, problem: Problem| MeasuredError::At {
        path: path.clone(),
        line,
        column,
        problem,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut comments = Vec::new();
    let mut header: Option<(MeasuredQuantity, Vec<(Column, String)>)> = None;
    let mut points: Vec<MeasuredPoint> = Vec::new();
    let mut last_line = 1;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        last_line = line_no;
        let line = raw.trim_end_matches('\r');
        let trimmed = line.trim();
        if trimmed.is_empty() {
            continue;
        }
        if let Some(c) = trimmed.strip_prefix('#') {
            comments.push(c.trim().to_string());
            continue;
        }
        if let Some(at_semicolon) = line.find(';') {
            let column = line[..at_semicolon].chars().count() + 1;
            return Err(at(line_no, column, Problem::Semicolons));
        }
        let f = fields(line);
        match &header {
            None => header = Some(read_header(&f).map_err(|(c, p)| at(line_no, c, p))?),
            Some((_, columns)) => {
                let point =
                    read_point(&f, columns, points.last()).map_err(|(c, p)| at(line_no, c, p))?;
                points.push(point);
            }
        }
    }
    let Some((quantity, columns)) = header else {
        return Err(at(last_line, 1, Problem::Empty));
    };
    if points.is_empty() {
        return Err(at(last_line, 1, Problem::NoPoints));
    }
    if columns.iter().any(|c| c.0 == Column::Weight) && points.iter().all(|p| p.weight == Some(0.0))
    {
        return Err(at(last_line, 1, Problem::AllWeightsZero));
    }
    Ok(MeasuredSet {
        path,
        quantity,
        points,
        comments,
    })
}

type Located = (usize, Problem);

fn read_header(f: &[(usize, &str)]) -> Result<(MeasuredQuantity, Vec<(Column, String)>), Located> {
    let (c0, first) = f[0];
    if first != "frequency_hz" {
        return Err((c0, Problem::FirstColumn(first.to_string())));
    }
    let Some(&(c1, second)) = f.get(1) else {
        return Err((c0 + first.len(), Problem::MissingModulus(None)));
    };
    let unit = second
        .strip_prefix("modulus_")
        .or_else(|| second.strip_prefix("magnitude_"))
        .ok_or_else(|| (c1, Problem::MissingModulus(Some(second.to_string()))))?;
    let quantity = MeasuredQuantity::from_unit(unit).ok_or_else(|| {
        let p = Problem::UnknownUnit {
            column: second.to_string(),
            unit: unit.to_string(),
        };
        (c1, p)
    })?;
    let mut columns = vec![
        (Column::Frequency, first.to_string()),
        (Column::Modulus, second.to_string()),
    ];
    for &(c, name) in &f[2..] {
        let kind = if name == "phase_deg" {
            Column::Phase
        } else if name == "weight" {
            Column::Weight
        } else if name == "sd_phase_deg" {
            Column::SdPhase
        } else if let Some(unit) = name.strip_prefix("sd_") {
            let found = MeasuredQuantity::from_unit(unit).ok_or_else(|| {
                let p = Problem::UnknownUnit {
                    column: name.to_string(),
                    unit: unit.to_string(),
                };
                (c, p)
            })?;
            if found != quantity {
                let p = Problem::SdUnit {
                    column: name.to_string(),
                    found,
                    expected: quantity,
                };
                return Err((c, p));
            }
            Column::Sd
        } else {
            let known = vec![
                "phase_deg".to_string(),
                format!("sd_{unit}"),
                "weight".to_string(),
                "sd_phase_deg".to_string(),
            ];
            let name = name.to_string();
            return Err((c, Problem::UnknownColumn { name, known }));
        };
        let clash = |k: Column| match kind {
            Column::Sd | Column::Weight => matches!(k, Column::Sd | Column::Weight),
            _ => k == kind,
        };
        if columns.iter().any(|(k, _)| clash(*k)) {
            return Err((c, Problem::DuplicateColumn(name.to_string())));
        }
        columns.push((kind, name.to_string()));
    }
    if let Some(&(c, _)) = f.iter().find(|x| x.1 == "sd_phase_deg")
        && !columns.iter().any(|k| k.0 == Column::Phase)
    {
        return Err((c, Problem::SdPhaseWithoutPhase));
    }
    Ok((quantity, columns))
}

fn read_point(
    f: &[(usize, &str)],
    columns: &[(Column, String)],
    previous: Option<&MeasuredPoint>,
) -> Result<MeasuredPoint, Located> {
    if f.len() != columns.len() {
        let p = Problem::FieldCount {
            expected: columns.len(),
            found: f.len(),
        };
        return Err((f.get(columns.len()).map_or(1, |x| x.0), p));
    }
    let mut point = MeasuredPoint {
        frequency_hz: 0.0,
        modulus: 0.0,
        phase_deg: None,
        sd: None,
        weight: None,
        sd_phase_deg: None,
    };
    for (&(c, text), (kind, name)) in f.iter().zip(columns) {
        let value = number(text, name).map_err(|p| (c, p))?;
        let check = |bad: bool, p: fn(String, String) -> Problem| {
            if bad {
                Err((c, p(name.clone(), text.to_string())))
            } else {
                Ok(())
            }
        };
        let negative = |column, text| Problem::Negative { column, text };
        let not_positive = |column, text| Problem::NotPositive { column, text };
        match kind {
            Column::Frequency => {
                check(value <= 0.0, not_positive)?;
                if let Some(prev) = previous
                    && value <= prev.frequency_hz
                {
                    let p = Problem::NotIncreasing {
                        previous: prev.frequency_hz,
                        found: value,
                    };
                    return Err((c, p));
                }
                point.frequency_hz = value;
            }
            Column::Modulus => {
                check(value < 0.0, negative)?;
                point.modulus = value;
            }
            Column::Phase => point.phase_deg = Some(value),
            Column::Sd => {
                check(value <= 0.0, not_positive)?;
                point.sd = Some(value);
            }
            Column::Weight => {
                check(value < 0.0, negative)?;
                point.weight = Some(value);
            }
            Column::SdPhase => {
                check(value <= 0.0, not_positive)?;
                point.sd_phase_deg = Some(value);
            }
        }
    }
    Ok(point)
}

fn number(text: &str, column: &str) -> Result<f64, Problem> {
    let v: f64 = text.parse().map_err(|_| Problem::NotANumber {
        column: column.to_string(),
        text: text.to_string(),
    })?;
    if !v.is_finite() {
        return Err(Problem::NotFinite {
            column: column.to_string(),
            text: text.to_string(),
        });
    }
    Ok(v)
}

mod points;
#[cfg(test)]
mod tests;
