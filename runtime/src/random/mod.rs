//! Random vibration: a linear model's response to a support acceleration given by its power
//! spectral density (PSD).
//!
//! A stationary random support acceleration of one-sided PSD `G(f)` ((m/s²)²/Hz, [`Psd`])
//! gives at an output of transmissibility `H(f)` the PSD `|H(f)|² G(f)`, whose integral is
//! the output acceleration's mean square; with an ISO 2631-1 weighting `W(f)` the weighted
//! mean square is `∫ |H|² W² G df` ([`random_response`]).
//!
//! **The integration rule and the grid.** Every integral is the trapezoidal rule on one grid
//! ([`band_grid`]): from the band's lower to its upper frequency, through every frequency of
//! the PSD between them, each interval between two of those cut into equal steps no longer
//! than `(to - from) / (points - 1)`. `G` is linear between its own frequencies, so `∫ G df`
//! is exact; `∫ |H|² G df` converges as the step squared, or faster.

mod psd;
mod response;

pub use psd::{PSD_HEADER, PSD_UNITS, Psd, PsdError, PsdProblem};
pub use response::{Band, RandomResponse, Series, band_grid, random_response};

use crate::iso2631::WeightingError;
use crate::response::ResponseError;

/// Why a random response could not be computed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RandomError {
    /// A band outside the PSD's frequencies, empty, or with fewer than two points.
    #[error(
        "the band {from} Hz to {to} Hz ({points} points) must lie within the PSD's \
         frequencies, {first} Hz to {last} Hz, with from < to and at least 2 points; a PSD is \
         not extrapolated"
    )]
    Band {
        /// The band's lower frequency, Hz.
        from: f64,
        /// Its upper frequency, Hz.
        to: f64,
        /// The points asked for.
        points: usize,
        /// The PSD's first frequency, Hz.
        first: f64,
        /// The PSD's last frequency, Hz.
        last: f64,
    },
    /// The frequency response could not be computed (an unknown support or output, ...).
    #[error(transparent)]
    Response(#[from] ResponseError),
    /// The weighting could not be evaluated.
    #[error(transparent)]
    Weighting(#[from] WeightingError),
}

/// `∫ y dx` by the trapezoidal rule on the points `(x, y)`.
///
/// ```
/// assert_eq!(humanvib::random::trapezoid(&[0.0, 1.0, 3.0], &[0.0, 2.0, 2.0]), 5.0);
/// ```
pub fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| 0.5 * (x[1] - x[0]) * (y[0] + y[1]))
        .sum()
}
