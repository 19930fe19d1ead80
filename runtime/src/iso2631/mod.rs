//! ISO 2631-1 frequency weightings and the evaluation of whole-body vibration.
//!
//! The weightings Wk, Wd, Wc, We, Wj and Wf are defined (ISO 2631-1:1997, identically
//! ISO 8041-1:2017 Table 3) as the product of four analog stages, with `s = i 2π f`,
//! `ω_i = 2π f_i` and `Q1 = Q2 = 1/√2`:
//!
//! ```text
//! high-pass band limit   Hh(s) = 1 / (1 + ω1/(Q1 s) + (ω1/s)²)
//! low-pass band limit    Hl(s) = 1 / (1 + s/(Q2 ω2) + (s/ω2)²)
//! a-v transition         Ht(s) = K (1 + s/ω3) / (1 + s/(Q4 ω4) + (s/ω4)²)
//! upward step            Hs(s) = (ω5/ω6)² (1 + s/(Q5 ω5) + (s/ω5)²) / (1 + s/(Q6 ω6) + (s/ω6)²)
//! H = Hh Hl Ht Hs
//! ```
//!
//! A term `s/ω` whose corner is infinite is 0, and a stage whose corners are all infinite
//! is 1. [`Weighting::gain`] evaluates `H` at any frequency; [`weight_spectrum`] applies it
//! to a spectrum; [`WeightingFilter`] is its digital counterpart for time histories.
//!
//! Evaluation (ISO 2631-1, 6.2-6.3): the weighted r.m.s. `a_w` ([`rms`]), the running
//! r.m.s. with linear integration over `τ = 1 s` ([`running_rms`]) and its maximum, the
//! maximum transient vibration value MTVV ([`mtvv`]), the vibration dose value
//! `VDV = (∫ a_w⁴ dt)^{1/4}` ([`vdv`]), and the comfort reactions of Annex C
//! ([`comfort_reactions`]), whose ranges overlap.
//!
//! ```
//! use humanvib::iso2631::{comfort_reactions, ComfortReaction, Weighting};
//!
//! // Wk is about 0.48 at 1 Hz, near 1.05 at 5-6.3 Hz: vertical seat vibration is most
//! // felt between 4 and 8 Hz.
//! assert!((Weighting::Wk.magnitude(1.0)? - 0.482).abs() < 0.001);
//! assert!(Weighting::Wk.magnitude(5.0)? > 1.0);
//! assert_eq!(
//!     comfort_reactions(0.55)?,
//!     vec![ComfortReaction::ALittleUncomfortable, ComfortReaction::FairlyUncomfortable]
//! );
//! # Ok::<(), humanvib::iso2631::WeightingError>(())
//! ```

mod comfort;
mod filter;
mod metrics;
mod weighting;

pub use comfort::{ComfortReaction, comfort_reactions};
pub use filter::{WeightingFilter, weighted_history};
pub use metrics::{
    Evaluation, INTEGRATION_TIME, evaluate, mtvv, rms, running_rms, vdv, vibration_total_value,
};
pub use weighting::{Weighting, WeightingParameters, weight_response, weight_spectrum};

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

/// Checks a uniformly sampled signal: a finite positive step, at least `needed` samples, all
/// finite.
fn check_signal(samples: &[f64], time_step: f64, needed: usize) -> Result<(), WeightingError> {
    if !(time_step.is_finite() && time_step > 0.0) {
        return Err(WeightingError::InvalidTime {
            parameter: "time_step",
            value: time_step,
        });
    }
    if samples.len() < needed {
        return Err(WeightingError::TooFewSamples {
            found: samples.len(),
            needed,
        });
    }
    if let Some(index) = samples.iter().position(|v| !v.is_finite()) {
        return Err(WeightingError::NonFiniteSample { index });
    }
    Ok(())
}
