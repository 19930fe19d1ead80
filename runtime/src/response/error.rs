//! Errors of the response computations.

use super::ItemKind;
use crate::modal::ModalError;

/// Why a response could not be computed. Every variant names its culprit.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ResponseError {
    /// A support, output or coordinate that the model does not have.
    #[error("the model has no {kind} {name}{}{}", near(.name, .known), known_list(.kind, .known))]
    Unknown {
        /// What was looked for.
        kind: ItemKind,
        /// The name (in backquotes) or index (`#i`) given.
        name: String,
        /// The model's names of that kind, in order.
        known: Vec<String>,
    },
    /// An excitation without any support.
    #[error("the excitation names no support; the model's supports are: {}", or_none(.known))]
    NoSupportSelected {
        /// The model's supports.
        known: Vec<String>,
    },
    /// The same support listed twice in one excitation.
    #[error("support `{name}` is listed twice in one excitation")]
    DuplicateSupport {
        /// The support.
        name: String,
    },
    /// A frequency grid that cannot be built.
    #[error("invalid frequency grid: {reason}")]
    InvalidGrid {
        /// What is wrong, with the values given.
        reason: String,
    },
    /// A damping parameter out of range.
    #[error("invalid damping: `{parameter}` is {value}, but it {requirement}")]
    InvalidDamping {
        /// The parameter (`alpha`, `beta`, `zeta[3]`, ...).
        parameter: String,
        /// Its value.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// Per-mode damping ratios whose number is not the number of modes.
    #[error(
        "modal damping needs one ratio for all modes or one per mode ({expected}), but {found} \
         were given"
    )]
    DampingRatioCount {
        /// The number of modes (coordinates).
        expected: usize,
        /// The number of ratios given.
        found: usize,
    },
    /// The modal method was asked for, but the damping matrix does not diagonalize in the
    /// undamped modes.
    #[error(
        "the model's damping is not classical: it couples modes {mode_a} and {mode_b} \
         (relative coupling {coupling:.3e} > {tolerance:e}), so modal superposition does not \
         apply; use the direct method, or Rayleigh or modal damping"
    )]
    NonClassicalDamping {
        /// First mode of the worst coupled pair (0-based, ascending frequency).
        mode_a: usize,
        /// Second mode of that pair.
        mode_b: usize,
        /// `|Φᵀ C Φ|_ab / √(|Φᵀ C Φ|_aa |Φᵀ C Φ|_bb)`.
        coupling: f64,
        /// The largest coupling accepted.
        tolerance: f64,
    },
    /// The modes of the model could not be computed.
    #[error("the modes could not be computed: {0}")]
    Modal(#[from] ModalError),
    /// A matrix of the system has the wrong shape.
    #[error(
        "matrix `{matrix}` is {}×{} but must be {}×{}",
        .found.0, .found.1, .expected.0, .expected.1
    )]
    Shape {
        /// The matrix, as named in `LinearSystem`.
        matrix: &'static str,
        /// Its expected rows and columns.
        expected: (usize, usize),
        /// Its rows and columns.
        found: (usize, usize),
    },
    /// A matrix of the system has a NaN or infinite entry.
    #[error("matrix `{matrix}` has a non-finite entry at row {row}, column {col}")]
    NonFinite {
        /// The matrix, as named in `LinearSystem`.
        matrix: &'static str,
        /// Row of the first such entry.
        row: usize,
        /// Its column.
        col: usize,
    },
    /// The response is not finite at a frequency: the dynamic stiffness is singular there
    /// (an undamped resonance hit exactly, or a free mode at 0 Hz).
    #[error(
        "the response is not finite at {} Hz: the dynamic stiffness is singular there (an \
         undamped resonance, or a free mode at 0 Hz) or too large for double precision; add \
         damping or move the grid",
        compact(.frequency_hz)
    )]
    Singular {
        /// The frequency, Hz.
        frequency_hz: f64,
    },
    /// A quantity that is undefined at 0 Hz (it divides by the support acceleration or
    /// velocity) on a grid that contains 0 Hz.
    #[error(
        "the {quantity} is undefined at 0 Hz (it divides by the support motion's acceleration \
         or velocity); start the grid above 0 Hz"
    )]
    ZeroFrequency {
        /// The quantity.
        quantity: &'static str,
    },
    /// A quantity that does not go with the input (e.g. an apparent mass under an applied
    /// force).
    #[error("the {quantity} needs {needs}")]
    QuantityInput {
        /// The quantity.
        quantity: &'static str,
        /// The input it needs.
        needs: &'static str,
    },
    /// A time-response setting or signal out of range.
    #[error("invalid time response setting: `{parameter}` is {value}, but it {requirement}")]
    InvalidTime {
        /// The setting or signal (`duration`, `time_step`, `sine[0].frequency_hz`, ...).
        parameter: String,
        /// Its value.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// A time step given that is too coarse for the duration, the signal or the r.m.s.
    /// window: it would be clamped, or would skip or blur the input.
    #[error(
        "the time step {time_step} s is too coarse: it must be at most {} s, {reason}",
        significant(*.limit)
    )]
    TimeStepTooCoarse {
        /// The time step given, s.
        time_step: f64,
        /// The longest it may be, s.
        limit: f64,
        /// Why (what the limit is).
        reason: &'static str,
    },
    /// The time step and duration ask for more steps than the limit.
    #[error(
        "the time response would take {steps:.0} steps, more than the limit of {limit}; \
         shorten the duration or lengthen the time step"
    )]
    TooManySteps {
        /// The steps asked for.
        steps: f64,
        /// The limit.
        limit: usize,
    },
    /// A time response without any output.
    #[error("no output was selected; the model's outputs are: {}", or_none(.known))]
    NoOutputSelected {
        /// The model's outputs.
        known: Vec<String>,
    },
    /// A state-space form without any input.
    #[error("no input was selected: give a support acceleration or a force at a coordinate")]
    NoInputSelected,
    /// Text that does not parse (an axis, a damping choice).
    #[error("invalid {what} `{text}`: expected {expected}")]
    Parse {
        /// What was parsed.
        what: &'static str,
        /// The text given.
        text: String,
        /// What was expected.
        expected: &'static str,
    },
}

/// ` (did you mean `b`?)` when a known name is near the one given (in backquotes), else
/// nothing.
fn near(name: &str, known: &[String]) -> String {
    humanvib_core::names::did_you_mean_aside(
        name.trim_matches('`'),
        known.iter().map(String::as_str),
    )
}

/// `; its supports are: a, b`, or ` (it has no supports)`.
fn known_list(kind: &ItemKind, known: &[String]) -> String {
    if known.is_empty() {
        format!(" (it has no {kind}s)")
    } else {
        format!("; its {kind}s are: {}", known.join(", "))
    }
}

/// The names joined by commas, or `(none)`.
fn or_none(known: &[String]) -> String {
    if known.is_empty() {
        "(none)".to_string()
    } else {
        known.join(", ")
    }
}

/// `x` to 10 significant digits, printed shortest (`0.001`, not `0.0009999999999998899`).
fn significant(x: f64) -> f64 {
    format!("{x:.9e}").parse().unwrap_or(x)
}

/// A number as `{}` prints it, but in exponent form where that would run to dozens of
/// digits (1e150, 1e-300).
fn compact(x: &f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-6..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
