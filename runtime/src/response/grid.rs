//! Frequency grids for sweeps.

use super::ResponseError;

/// Most points a grid may have: a guard against a typo allocating gigabytes.
const MAX_POINTS: usize = 10_000_000;

/// The frequencies of a sweep, in Hz: finite, non-negative and strictly ascending.
///
/// ```
/// use humanvib::response::FrequencyGrid;
///
/// let lin = FrequencyGrid::linear(1.0, 2.0, 5)?;
/// assert_eq!(lin.frequencies_hz(), &[1.0, 1.25, 1.5, 1.75, 2.0]);
/// let log = FrequencyGrid::log(1.0, 100.0, 3)?;
/// assert!((log.frequencies_hz()[1] - 10.0).abs() < 1e-12);
/// assert!(FrequencyGrid::log(0.0, 10.0, 10).is_err());
/// # Ok::<(), humanvib::response::ResponseError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyGrid {
    frequencies_hz: Vec<f64>,
}

impl FrequencyGrid {
    /// `n` equally spaced frequencies from `f0` to `f1` (both included), Hz.
    ///
    /// Needs finite `0 <= f0 < f1` and `2 <= n <= 10^7`.
    pub fn linear(f0: f64, f1: f64, n: usize) -> Result<Self, ResponseError> {
        check_ends(f0, f1, n, false)?;
        let step = (f1 - f0) / (n - 1) as f64;
        let mut frequencies_hz: Vec<f64> = (0..n).map(|k| f0 + step * k as f64).collect();
        frequencies_hz[n - 1] = f1;
        ascending(frequencies_hz, f0, f1)
    }

    /// `n` logarithmically spaced frequencies from `f0` to `f1` (both included), Hz.
    ///
    /// Needs finite `0 < f0 < f1` and `2 <= n <= 10^7`.
    pub fn log(f0: f64, f1: f64, n: usize) -> Result<Self, ResponseError> {
        check_ends(f0, f1, n, true)?;
        // Through the logarithms: f1 / f0 overflows for a grid from 1e-300 to 1e300 Hz.
        let (l0, l1) = (f0.ln(), f1.ln());
        let step = (l1 - l0) / (n - 1) as f64;
        let mut frequencies_hz: Vec<f64> = (0..n).map(|k| (l0 + step * k as f64).exp()).collect();
        (frequencies_hz[0], frequencies_hz[n - 1]) = (f0, f1);
        ascending(frequencies_hz, f0, f1)
    }

    /// A grid of given frequencies, Hz: at least one, each finite and `>= 0`, strictly
    /// ascending.
    pub fn from_frequencies(frequencies_hz: Vec<f64>) -> Result<Self, ResponseError> {
        if frequencies_hz.is_empty() {
            return Err(ResponseError::InvalidGrid {
                reason: "no frequency given".to_string(),
            });
        }
        if frequencies_hz.len() > MAX_POINTS {
            return Err(ResponseError::InvalidGrid {
                reason: format!(
                    "{} frequencies is more than the limit of {MAX_POINTS}",
                    frequencies_hz.len()
                ),
            });
        }
        for (i, &f) in frequencies_hz.iter().enumerate() {
            if !f.is_finite() || f < 0.0 {
                return Err(ResponseError::InvalidGrid {
                    reason: format!("frequency #{i} is {f} Hz; it must be finite and >= 0"),
                });
            }
            if i > 0 && f <= frequencies_hz[i - 1] {
                return Err(ResponseError::InvalidGrid {
                    reason: format!(
                        "frequency #{i} ({f} Hz) does not exceed the one before it ({} Hz); \
                         frequencies must be strictly ascending",
                        frequencies_hz[i - 1]
                    ),
                });
            }
        }
        Ok(FrequencyGrid { frequencies_hz })
    }

    /// The frequencies, Hz, ascending.
    pub fn frequencies_hz(&self) -> &[f64] {
        &self.frequencies_hz
    }

    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.frequencies_hz.len()
    }

    /// Whether the grid is empty (never true for a grid that was built).
    pub fn is_empty(&self) -> bool {
        self.frequencies_hz.is_empty()
    }
}

/// The grid, unless rounding made two neighbours equal (points closer than an ulp).
fn ascending(frequencies_hz: Vec<f64>, f0: f64, f1: f64) -> Result<FrequencyGrid, ResponseError> {
    if frequencies_hz.windows(2).any(|w| w[1] <= w[0]) {
        return Err(ResponseError::InvalidGrid {
            reason: format!(
                "{} points between {f0:e} and {f1:e} Hz are closer than double precision resolves",
                frequencies_hz.len()
            ),
        });
    }
    Ok(FrequencyGrid { frequencies_hz })
}

fn check_ends(f0: f64, f1: f64, n: usize, log: bool) -> Result<(), ResponseError> {
    let kind = if log { "logarithmic" } else { "linear" };
    let invalid = |reason: String| Err(ResponseError::InvalidGrid { reason });
    if !f0.is_finite() || !f1.is_finite() {
        return invalid(format!(
            "the ends of a {kind} grid must be finite, but they are {f0} and {f1} Hz"
        ));
    }
    if log && f0 <= 0.0 {
        return invalid(format!(
            "a logarithmic grid must start above 0 Hz, but it starts at {f0} Hz"
        ));
    }
    if f0 < 0.0 {
        return invalid(format!(
            "a linear grid must start at or above 0 Hz, but it starts at {f0} Hz"
        ));
    }
    if f1 <= f0 {
        return invalid(format!(
            "the end of the grid ({f1} Hz) must exceed its start ({f0} Hz)"
        ));
    }
    if n < 2 {
        return invalid(format!(
            "a {kind} grid needs at least 2 points, but {n} were asked for"
        ));
    }
    if n > MAX_POINTS {
        return invalid(format!("{n} points is more than the limit of {MAX_POINTS}"));
    }
    Ok(())
}
