//! Errors of the response computations.

use super::ItemKind;
use crate::modal::ModalError;
use std::fmt;

/// Why a response could not be computed. Every variant names its culprit.
#[derive(Clone, Debug, PartialEq)]
pub enum ResponseError {
    /// A support, output or coordinate that the model does not have.
    Unknown {
        /// What was looked for.
        kind: ItemKind,
        /// The name (in backquotes) or index (`#i`) given.
        name: String,
        /// The model's names of that kind, in order.
        known: Vec<&'static str>,
    },
    /// An excitation without any support.
    NoSupportSelected {
        /// The model's supports.
        known: Vec<&'static str>,
    },
    /// The same support listed twice in one excitation.
    DuplicateSupport {
        /// The support.
        name: &'static str,
    },
    /// A frequency grid that cannot be built.
    InvalidGrid {
        /// What is wrong, with the values given.
        reason: String,
    },
    /// A damping parameter out of range.
    InvalidDamping {
        /// The parameter (`alpha`, `beta`, `zeta[3]`, ...).
        parameter: String,
        /// Its value.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// Per-mode damping ratios whose number is not the number of modes.
    DampingRatioCount {
        /// The number of modes (coordinates).
        expected: usize,
        /// The number of ratios given.
        found: usize,
    },
    /// The modal method was asked for, but the damping matrix does not diagonalize in the
    /// undamped modes.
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
    Modal(ModalError),
    /// A matrix of the system has the wrong shape.
    Shape {
        /// The matrix, as named in `LinearSystem`.
        matrix: &'static str,
        /// Its expected rows and columns.
        expected: (usize, usize),
        /// Its rows and columns.
        found: (usize, usize),
    },
    /// A matrix of the system has a NaN or infinite entry.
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
    Singular {
        /// The frequency, Hz.
        frequency_hz: f64,
    },
    /// A quantity that is undefined at 0 Hz (it divides by the support acceleration or
    /// velocity) on a grid that contains 0 Hz.
    ZeroFrequency {
        /// The quantity.
        quantity: &'static str,
    },
    /// A quantity that does not go with the input (e.g. an apparent mass under an applied
    /// force).
    QuantityInput {
        /// The quantity.
        quantity: &'static str,
        /// The input it needs.
        needs: &'static str,
    },
    /// A time-response setting or signal out of range.
    InvalidTime {
        /// The setting or signal (`duration`, `time_step`, `sine[0].frequency_hz`, ...).
        parameter: String,
        /// Its value.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// The time step and duration ask for more steps than the limit.
    TooManySteps {
        /// The steps asked for.
        steps: f64,
        /// The limit.
        limit: usize,
    },
    /// A time response without any output.
    NoOutputSelected {
        /// The model's outputs.
        known: Vec<&'static str>,
    },
    /// A state-space form without any input.
    NoInputSelected,
    /// Text that does not parse (an axis, a damping choice).
    Parse {
        /// What was parsed.
        what: &'static str,
        /// The text given.
        text: String,
        /// What was expected.
        expected: &'static str,
    },
}

impl fmt::Display for ResponseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ResponseError::Unknown { kind, name, known } => {
                write!(f, "the model has no {kind} {name}")?;
                if known.is_empty() {
                    write!(f, " (it has no {kind}s)")
                } else {
                    write!(f, "; its {kind}s are: {}", known.join(", "))
                }
            }
            ResponseError::NoSupportSelected { known } => write!(
                f,
                "the excitation names no support; the model's supports are: {}",
                if known.is_empty() {
                    "(none)".to_string()
                } else {
                    known.join(", ")
                }
            ),
            ResponseError::DuplicateSupport { name } => {
                write!(f, "support `{name}` is listed twice in one excitation")
            }
            ResponseError::InvalidGrid { reason } => write!(f, "invalid frequency grid: {reason}"),
            ResponseError::InvalidDamping {
                parameter,
                value,
                requirement,
            } => write!(
                f,
                "invalid damping: `{parameter}` is {value}, but it {requirement}"
            ),
            ResponseError::DampingRatioCount { expected, found } => write!(
                f,
                "modal damping needs one ratio for all modes or one per mode ({expected}), \
                 but {found} were given"
            ),
            ResponseError::NonClassicalDamping {
                mode_a,
                mode_b,
                coupling,
                tolerance,
            } => write!(
                f,
                "the model's damping is not classical: it couples modes {mode_a} and {mode_b} \
                 (relative coupling {coupling:.3e} > {tolerance:e}), so modal superposition \
                 does not apply; use the direct method, or Rayleigh or modal damping"
            ),
            ResponseError::Modal(e) => write!(f, "the modes could not be computed: {e}"),
            ResponseError::Shape {
                matrix,
                expected,
                found,
            } => write!(
                f,
                "matrix `{matrix}` is {}×{} but must be {}×{}",
                found.0, found.1, expected.0, expected.1
            ),
            ResponseError::NonFinite { matrix, row, col } => write!(
                f,
                "matrix `{matrix}` has a non-finite entry at row {row}, column {col}"
            ),
            ResponseError::Singular { frequency_hz } => write!(
                f,
                "the response is not finite at {frequency_hz} Hz: the dynamic stiffness is \
                 singular there (an undamped resonance, or a free mode at 0 Hz); add damping \
                 or move the grid"
            ),
            ResponseError::ZeroFrequency { quantity } => write!(
                f,
                "the {quantity} is undefined at 0 Hz (it divides by the support motion's \
                 acceleration or velocity); start the grid above 0 Hz"
            ),
            ResponseError::QuantityInput { quantity, needs } => {
                write!(f, "the {quantity} needs {needs}")
            }
            ResponseError::InvalidTime {
                parameter,
                value,
                requirement,
            } => write!(
                f,
                "invalid time response setting: `{parameter}` is {value}, but it {requirement}"
            ),
            ResponseError::TooManySteps { steps, limit } => write!(
                f,
                "the time response would take {steps:.0} steps, more than the limit of {limit}; \
                 shorten the duration or lengthen the time step"
            ),
            ResponseError::NoOutputSelected { known } => write!(
                f,
                "no output was selected; the model's outputs are: {}",
                if known.is_empty() {
                    "(none)".to_string()
                } else {
                    known.join(", ")
                }
            ),
            ResponseError::NoInputSelected => f.write_str(
                "no input was selected: give a support acceleration or a force at a coordinate",
            ),
            ResponseError::Parse {
                what,
                text,
                expected,
            } => write!(f, "invalid {what} `{text}`: expected {expected}"),
        }
    }
}

impl std::error::Error for ResponseError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ResponseError::Modal(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ModalError> for ResponseError {
    fn from(e: ModalError) -> Self {
        ResponseError::Modal(e)
    }
}
