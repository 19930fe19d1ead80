//! What makes a linearized model wrong, found from its matrices.
//!
//! These checks run in the compiler (as errors on the culprit's span) and again at run time
//! whenever a model is linearized for other parameter values (as `Err`). Each file checks
//! one property: `statics` that the matrices are finite, the springs act, the dampers
//! dissipate and the operating point is an equilibrium; `mass` that M is positive
//! definite; `stability` that no mode has negative or (unless allowed) zero stiffness.

mod mass;
mod stability;
mod statics;

pub use statics::settle_failure;
#[cfg(test)]
mod tests;

use crate::coordinate::CoordinateKind;
use crate::linearize::Linearization;
use nalgebra::{DMatrix, DVector};

/// What a diagnostic is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Culprit {
    /// The model as a whole.
    Model,
    /// A generalized coordinate's declaration, by index.
    Coordinate(usize),
    /// The kinematics a coordinate drives (its joint, or its declaration), by index.
    Kinematics(usize),
    /// A spring, by index.
    Spring(usize),
    /// A parameter, by index.
    Parameter(usize),
}

/// A finding of the checks: `message`, then ` (help: help)` if there is help.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{message}{}", help_suffix(.help))]
pub struct Diagnostic {
    /// What it is about.
    pub culprit: Culprit,
    /// What is wrong.
    pub message: String,
    /// How to put it right.
    pub help: Option<String>,
}

fn help_suffix(help: &Option<String>) -> String {
    help.as_ref()
        .map_or_else(String::new, |h| format!(" (help: {h})"))
}

/// The names the checks speak of.
#[derive(Clone, Copy, Debug)]
pub struct Names<'a> {
    /// Coordinate names, in matrix order.
    pub coordinates: &'a [&'a str],
    /// Coordinate kinds.
    pub kinds: &'a [CoordinateKind],
    /// Spring names.
    pub springs: &'a [&'a str],
    /// Whether the model accepts zero-stiffness modes.
    pub allow_free_modes: bool,
}

fn diag(culprit: Culprit, message: String, help: &str) -> Diagnostic {
    Diagnostic {
        culprit,
        message,
        help: (!help.is_empty()).then(|| help.to_string()),
    }
}

/// Formats a number with 4 significant digits.
///
/// ```
/// use humanvib_core::checks::sig;
///
/// assert_eq!(sig(9.80665), "9.807");
/// assert_eq!(sig(-1234.4), "-1234");
/// assert_eq!(sig(1.5e-7), "1.500e-7");
/// ```
pub fn sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor() as i32;
    if (-3..6).contains(&mag) {
        let decimals = (3 - mag).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.3e}")
    }
}

/// The coordinates that dominate a vector, largest first, in the energy norm of `m`.
fn dominant(v: &DVector<f64>, m: &DMatrix<f64>) -> Vec<usize> {
    let w: Vec<f64> = (0..v.len())
        .map(|i| (v[i] * v[i] * m[(i, i)].abs().max(1e-300)).sqrt())
        .collect();
    let max = w.iter().cloned().fold(0.0, f64::max);
    let mut idx: Vec<usize> = (0..v.len()).filter(|&i| w[i] >= 0.25 * max).collect();
    idx.sort_by(|a, b| w[*b].total_cmp(&w[*a]));
    idx
}

fn list(idx: &[usize], names: &Names<'_>) -> String {
    idx.iter()
        .map(|&i| format!("`{}`", names.coordinates[i]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Checks parameter values given at run time: (name, value, whether it must be positive).
pub fn check_parameters(values: &[(&str, f64, bool)]) -> Vec<Diagnostic> {
    values
        .iter()
        .enumerate()
        .filter(|(_, (_, v, positive))| !v.is_finite() || (*positive && *v <= 0.0))
        .map(|(i, (name, v, positive))| {
            diag(
                Culprit::Parameter(i),
                if *positive {
                    format!("parameter `{name}` must be finite and positive, but it is {v}")
                } else {
                    format!("parameter `{name}` must be finite, but it is {v}")
                },
                "",
            )
        })
        .collect()
}

/// Runs every check; an empty result means the model is sound.
///
/// Matrices that are not finite stop the checks at once; stability and free modes are
/// judged only when every other check passed (they need M positive definite and an
/// equilibrium to mean anything).
pub fn check(lin: &Linearization, names: &Names<'_>) -> Vec<Diagnostic> {
    if let Some(d) = statics::non_finite(lin) {
        return vec![d];
    }
    let kinks = statics::on_kinks(lin, names);
    if !kinks.is_empty() {
        return kinks;
    }
    let mut out = statics::idle_springs(lin, names);
    let factor = mass::positive_definite(&lin.mass, names, &mut out);
    out.extend(statics::damping_gains_energy(&lin.damping));
    out.extend(statics::unbalanced(lin, names));
    if !out.is_empty() {
        return out;
    }
    match factor {
        Some(l) => stability::unstable_or_free(lin, &l, names),
        None => out,
    }
}
