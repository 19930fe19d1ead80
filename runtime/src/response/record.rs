//! Sampled records (time, value) and their CSV reader.

use std::path::{Path, PathBuf};
use std::str::FromStr;

/// A sampled signal: strictly increasing times (s) and finite values (an acceleration in
/// m/s², or a force in N), at least two samples. Between samples it is linearly
/// interpolated; outside them it is zero.
///
/// ```
/// use humanvib::response::Record;
///
/// let record: Record = "time_s,accel_m_s2\n0,0\n0.5,1\n1.0,0\n".parse()?;
/// assert_eq!(record.len(), 3);
/// assert_eq!(record.value_at(0.25), 0.5);
/// assert_eq!(record.value_at(2.0), 0.0);
/// # Ok::<(), humanvib::response::RecordError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    time: Vec<f64>,
    values: Vec<f64>,
}

/// Why a record could not be built or read.
///
/// ```
/// use humanvib::response::{Record, RecordError};
/// use std::error::Error;
///
/// let e = Record::from_path("no/such/record.csv").unwrap_err();
/// assert!(matches!(e, RecordError::Read { .. }));
/// let io = e.source().unwrap().downcast_ref::<std::io::Error>().unwrap();
/// assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RecordError {
    /// The file could not be read (missing, not UTF-8, over the size cap); the system's
    /// error is the [`source`](std::error::Error::source).
    #[error("cannot read record `{}`: {source}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why it could not be read.
        #[source]
        source: std::io::Error,
    },
    /// A line of CSV text without exactly two fields.
    #[error("line {line}: expected 2 columns (time, value), found {found}: `{content}`")]
    Columns {
        /// The line, counted from 1.
        line: usize,
        /// Its number of fields.
        found: usize,
        /// The line, trimmed.
        content: String,
    },
    /// A field that is not a number.
    #[error("line {line}: the {field} `{text}` is not a number")]
    NotANumber {
        /// The line, counted from 1.
        line: usize,
        /// Which field: `time` or `value`.
        field: &'static str,
        /// The field as written.
        text: String,
    },
    /// A field that is infinite or NaN.
    #[error("line {line}: the {field} `{text}` is not finite")]
    NotFinite {
        /// The line, counted from 1.
        line: usize,
        /// Which field: `time` or `value`.
        field: &'static str,
        /// The field as written.
        text: String,
    },
    /// A line whose time does not exceed the one before it.
    #[error(
        "line {line}: time {time} s does not exceed the previous time {previous} s; times \
         must be strictly increasing"
    )]
    NotIncreasing {
        /// The line, counted from 1.
        line: usize,
        /// Its time, s.
        time: f64,
        /// The previous line's, s.
        previous: f64,
    },
    /// A sample given to [`Record::new`] whose time or value is not finite.
    #[error("sample {index}: time {time} and value {value} must both be finite")]
    SampleNotFinite {
        /// The sample, counted from 0.
        index: usize,
        /// Its time.
        time: f64,
        /// Its value.
        value: f64,
    },
    /// A sample given to [`Record::new`] whose time does not exceed the one before it.
    #[error(
        "sample {index}: time {time} s does not exceed the previous time {previous} s; times \
         must be strictly increasing"
    )]
    SampleNotIncreasing {
        /// The sample, counted from 0.
        index: usize,
        /// Its time, s.
        time: f64,
        /// The previous sample's, s.
        previous: f64,
    },
    /// Fewer than two samples.
    #[error("a record needs at least 2 samples (time, value), but it has {found}")]
    TooFewSamples {
        /// The number found.
        found: usize,
    },
    /// Times and values of different lengths.
    #[error("a record needs as many values as times, but it has {times} times and {values} values")]
    LengthMismatch {
        /// Number of times.
        times: usize,
        /// Number of values.
        values: usize,
    },
}

impl FromStr for Record {
    type Err = RecordError;

    /// Reads two-column CSV text: time in s, value (acceleration in m/s² or force in N).
    ///
    /// Columns are separated by a comma, a semicolon, a tab or spaces. Blank lines and
    /// lines starting with `#` are skipped, and so is one header line before the first
    /// sample (any line whose first field is not a number). Errors name the line.
    fn from_str(text: &str) -> Result<Self, RecordError> {
        let mut time = Vec::new();
        let mut values = Vec::new();
        let mut header_allowed = true;
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let content = raw.trim().trim_start_matches('\u{feff}');
            if content.is_empty() || content.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = split_fields(content);
            let first = fields.first().and_then(|f| f.parse::<f64>().ok());
            if first.is_none() && header_allowed && time.is_empty() {
                header_allowed = false;
                continue;
            }
            header_allowed = false;
            if fields.len() != 2 {
                return Err(RecordError::Columns {
                    line,
                    found: fields.len(),
                    content: content.to_string(),
                });
            }
            let parse = |text: &str, field: &'static str| -> Result<f64, RecordError> {
                let value = text.parse::<f64>().map_err(|_| RecordError::NotANumber {
                    line,
                    field,
                    text: text.to_string(),
                })?;
                if value.is_finite() {
                    Ok(value)
                } else {
                    Err(RecordError::NotFinite {
                        line,
                        field,
                        text: text.to_string(),
                    })
                }
            };
            let t = parse(fields[0], "time")?;
            let v = parse(fields[1], "value")?;
            if let Some(&previous) = time.last()
                && t <= previous
            {
                return Err(RecordError::NotIncreasing {
                    line,
                    time: t,
                    previous,
                });
            }
            time.push(t);
            values.push(v);
        }
        if time.len() < 2 {
            return Err(RecordError::TooFewSamples { found: time.len() });
        }
        Ok(Record { time, values })
    }
}

impl Record {
    /// A record of `time` (s, finite, strictly increasing) and `values` (finite).
    pub fn new(time: Vec<f64>, values: Vec<f64>) -> Result<Self, RecordError> {
        if time.len() != values.len() {
            return Err(RecordError::LengthMismatch {
                times: time.len(),
                values: values.len(),
            });
        }
        for (index, (&t, &v)) in time.iter().zip(&values).enumerate() {
            if !t.is_finite() || !v.is_finite() {
                return Err(RecordError::SampleNotFinite {
                    index,
                    time: t,
                    value: v,
                });
            }
            if index > 0 && t <= time[index - 1] {
                return Err(RecordError::SampleNotIncreasing {
                    index,
                    time: t,
                    previous: time[index - 1],
                });
            }
        }
        if time.len() < 2 {
            return Err(RecordError::TooFewSamples { found: time.len() });
        }
        Ok(Record { time, values })
    }

    /// Reads a two-column CSV file (at most [`crate::input::RECORD_FILE_LIMIT`] bytes); see
    /// the [`FromStr`] impl.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, RecordError> {
        let limit = crate::input::RECORD_FILE_LIMIT;
        let read = |path, source| RecordError::Read { path, source };
        crate::input::read_capped_or(path.as_ref(), limit, "a record file", read)?.parse()
    }

    /// The times, s.
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// The values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there are no samples (never for a record that was built).
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The time of the last sample, s.
    pub fn end_time(&self) -> f64 {
        self.time[self.time.len() - 1]
    }

    /// The smallest interval between two samples, s.
    pub fn min_time_step(&self) -> f64 {
        self.time
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }

    /// The value at `t` by linear interpolation; zero before the first and after the last
    /// sample.
    pub fn value_at(&self, t: f64) -> f64 {
        let (time, values) = (&self.time, &self.values);
        if !(t >= time[0] && t <= self.end_time()) {
            return 0.0;
        }
        // The first sample after t (binary search), so t lies in [time[k-1], time[k]].
        let k = time.partition_point(|&x| x <= t);
        if k == 0 {
            return values[0];
        }
        if k == time.len() {
            return values[k - 1];
        }
        let w = (t - time[k - 1]) / (time[k] - time[k - 1]);
        values[k - 1] + w * (values[k] - values[k - 1])
    }
}

/// The fields of a line, split on commas, semicolons, tabs or runs of spaces; a trailing
/// separator (as spreadsheets write) adds no field.
fn split_fields(line: &str) -> Vec<&str> {
    let separator = if line.contains(',') {
        Some(',')
    } else if line.contains(';') {
        Some(';')
    } else if line.contains('\t') {
        Some('\t')
    } else {
        None
    };
    let mut fields: Vec<&str> = match separator {
        Some(c) => line.split(c).map(str::trim).collect(),
        None => line.split_whitespace().collect(),
    };
    while fields.len() > 2 && fields.last() == Some(&"") {
        fields.pop();
    }
    fields
}
