//! Why a weighting or an evaluation could not be computed.

use super::Weighting;

/// Why a weighting or an evaluation could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WeightingError {
    /// A frequency that is negative or not finite.
    #[error("frequency {value} Hz is invalid: it must be finite and >= 0")]
    InvalidFrequency {
        /// The frequency given, Hz.
        value: f64,
    },
    /// A sampling rate too low for the weighting (or not finite).
    #[error(
        "sampling rate {value} Hz is too low for {weighting}: it must exceed {minimum} Hz \
         (twice the weighting's highest corner)"
    )]
    InvalidSampleRate {
        /// The sampling rate given, Hz.
        value: f64,
        /// The weighting.
        weighting: Weighting,
        /// The rate it must exceed, Hz.
        minimum: f64,
    },
    /// A time step or integration time that is not finite and positive.
    #[error("`{parameter}` is {value} s, but it must be finite and > 0")]
    InvalidTime {
        /// What it is (`time_step`, `integration_time`).
        parameter: &'static str,
        /// Its value, s.
        value: f64,
    },
    /// A signal with too few samples.
    #[error("the signal has {found} samples; at least {needed} are needed")]
    TooFewSamples {
        /// The number found.
        found: usize,
        /// The number needed.
        needed: usize,
    },
    /// A sample that is not finite.
    #[error("sample {index} of the signal is not finite")]
    NonFiniteSample {
        /// The sample, counted from 0.
        index: usize,
    },
    /// A spectrum whose frequencies and values differ in number.
    #[error("the spectrum has {frequencies} frequencies but {values} values")]
    LengthMismatch {
        /// Number of frequencies.
        frequencies: usize,
        /// Number of values.
        values: usize,
    },
    /// An r.m.s. value that is negative or not finite.
    #[error("the r.m.s. value {value} m/s^2 is invalid: it must be finite and >= 0")]
    InvalidValue {
        /// The value given, m/s².
        value: f64,
    },
    /// A weighting symbol that is not one of the standard's.
    #[error("unknown weighting `{name}`; the weightings are Wk, Wd, Wc, We, Wj, Wf")]
    Unknown {
        /// The text given.
        name: String,
    },
}
