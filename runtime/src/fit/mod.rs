//! Fitting a model's parameters to measured frequency responses: Levenberg-Marquardt with
//! the exact Jacobian of [`crate::sensitivity`].
//!
//! # The residuals
//!
//! For every measured point of every data set, the modulus residual is
//! `(|H| - y) / sd` when the point has a standard deviation, else the relative
//! `√w (|H| - y) / max(y, 1e-3 · max y)` (`w` its weight, 1 when none is given): data sets of
//! different units (kg, 1) then weigh alike. A data set with phases adds, per point,
//! `(arg H - φ) / sd_φ` when the point has a phase standard deviation, else
//! `W √w (arg H - φ)` in radians, the difference folded into (-π, π], `W` the phase weight.
//!
//! # The parameters
//!
//! A positive parameter is fitted in `ln p`; a bounded one through a logistic map onto its
//! bounds (see [`Bounds`]): every trial value is allowed, and nothing is clipped.
//!
//! # Frequency continuation
//!
//! A fit whose weighted residuals end above 1e-6 r.m.s. (it does not match its data) is
//! tried again from the same start over growing frequency bands, the data up to
//! `f_max / 1.1^k` Hz for k down to 1, each band from where the one below ended, then over
//! all the data; it is reported when its residuals' norm is lower by more than 0.1 %
//! ([`FitReport::bands`] > 1). It brings a model whose resonances start on the wrong side
//! of the measured ones across them, from the lowest up, where the direct fit stops in
//! front of the wall of residual a lightly damped resonance raises between them.
//! [`FitOptions::continuation`] turns it off.
//!
//! # What is reported
//!
//! At the optimum, with `J` the Jacobian in the parameters themselves: the covariance
//! `s² (JᵀJ)⁻¹`, with `s²` the residuals' mean square `|r|² / (m - n)` (or 1 when every
//! residual has a standard deviation: every point's modulus, and its phase when the set has
//! phases; the residuals are then in standard deviations), the
//! standard errors, the 95 % intervals and the correlations. An interval is
//! `x ± t(0.975, m - n) · se_x` in the variable `x` the parameter is fitted in (`ln p` for a
//! positive one, the logistic's for a bounded one), `se_x = se / (dp/dx)`, mapped back: a
//! positive parameter's is positive and asymmetric, a bounded one's inside its bounds.
//! A fit that stopped on its iteration limit, or whose parameter ran off (to a bound, to
//! 1e-6 or 1e6 times its start), did not converge ([`FitReport::converged`]); that and two
//! parameters correlated above 0.999 are [`FitReport::warnings`], naming the parameters.
//! Parameters the data cannot determine at the start (no effect on the residuals, or
//! groups that act only together, such as two that enter as a product) are an error naming
//! them, never numbers; those that become so during the fit are a warning with the result,
//! their standard errors unbounded.
//!
//! A fit that does not match its data (weighted residuals above 1e-6 r.m.s.) is also
//! judged by its residuals' signs: noise puts them above and below the data at random, a
//! model that does not follow the data in long runs of one sign over neighbouring
//! frequencies. A data set whose modulus (or phase) residuals have far fewer runs than
//! noise gives ([`SYSTEMATIC`]) is a [`Finding::Systematic`] warning: the fit stopped at a
//! local minimum, or the model cannot follow these data. It does not make the fit
//! unconverged (the optimizer did stop at a minimum), but it is never a plain success.
//!
//! [`Fit`] builds a request and runs it (its documentation has an example); [`fit`] and
//! [`fit_from`] take the same request in one call.

mod builder;
mod continuation;
mod data;
mod driver;
mod lm;
mod problem;
mod report;
mod statistics;
mod transform;
mod verdict;

pub use builder::Fit;
pub use data::DataSet;
pub use driver::{fit, fit_from};
pub use lm::{Stop, Tolerances};
pub use report::{FitReport, SetResidual, Stage};
pub use statistics::t975;
pub use transform::Bounds;
pub use verdict::{CORRELATED, Finding, RUN_OFF, SYSTEMATIC, SYSTEMATIC_POINTS, Warning};

use crate::measured::MeasuredQuantity;
use crate::sensitivity::SensitivityError;

/// How the Jacobian is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Jacobian {
    /// Exact ([`crate::sensitivity`]).
    #[default]
    Exact,
    /// Forward differences in the optimizer's variables (for comparison): one evaluation
    /// more per free parameter.
    ForwardDifference,
}

/// The options of a fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// The weight of a phase residual (radians) against a modulus residual.
    pub phase_weight: f64,
    /// The optimizer's tolerances.
    pub tolerances: Tolerances,
    /// The Jacobian.
    pub jacobian: Jacobian,
    /// Whether a fit that does not match the data is tried again by frequency continuation
    /// (see the [module](self)).
    pub continuation: bool,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            phase_weight: 1.0,
            tolerances: Tolerances::default(),
            jacobian: Jacobian::Exact,
            continuation: true,
        }
    }
}

/// Why a fit could not be done.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FitError {
    /// An unknown parameter, or a model that cannot be evaluated (linearized, solved for its
    /// responses) at the starting values.
    #[error(transparent)]
    Sensitivity(#[from] SensitivityError),
    /// The list of parameters to fit is empty.
    #[error("no parameter to fit")]
    NoParameters,
    /// A parameter named twice in the list of parameters to fit.
    #[error("parameter `{name}` is named twice")]
    NamedTwice {
        /// The parameter.
        name: String,
    },
    /// The covariance of the fitted parameters cannot be computed: `JᵀJ` at the optimum is
    /// singular even with the parameters the data no longer determine held.
    #[error("the fitted parameters' covariance is singular")]
    SingularCovariance,
    /// A data set whose unit says another quantity than it is fitted as.
    #[error("`{path}` holds {found} (its modulus column's unit), but it is fitted as {expected}")]
    QuantityMismatch {
        /// The data's file.
        path: String,
        /// What its unit says.
        found: MeasuredQuantity,
        /// What it is fitted as.
        expected: &'static str,
    },
    /// A starting value outside its bounds, or bounds that are empty.
    #[error(
        "parameter `{name}` starts at {value}, which is not strictly inside its bounds {lo}..{hi}"
    )]
    OutsideBounds {
        /// The parameter.
        name: String,
        /// Its starting value.
        value: f64,
        /// Its lower bound (or -inf, 0 for a positive parameter).
        lo: f64,
        /// Its upper bound (or inf).
        hi: f64,
    },
    /// A data set of a transmissibility given without the output it is of.
    #[error(
        "`{path}` holds a transmissibility: name the output it is of (DataSet::transmissibility)"
    )]
    NoOutput {
        /// The data's file (or [`MeasuredSet::IN_MEMORY`](crate::measured::MeasuredSet::IN_MEMORY)).
        path: String,
    },
    /// A parameter given two starting values, or two bounds.
    #[error("parameter `{name}` is given {what} twice")]
    Repeated {
        /// The parameter.
        name: String,
        /// What is given twice: `starting values` or `bounds`.
        what: &'static str,
    },
    /// A starting value that is infinite or NaN.
    #[error("parameter `{name}` cannot start at {value}: a starting value is finite")]
    NotFinite {
        /// The parameter.
        name: String,
        /// The value given.
        value: f64,
    },
    /// Bounds for a parameter that is not fitted (they would bound nothing).
    #[error("bounds are given for `{name}`, which is not among the free parameters ({})", .free.join(", "))]
    BoundsNotFree {
        /// The parameter.
        name: String,
        /// The free parameters.
        free: Vec<String>,
    },
    /// Bounds that hold no value: the lower not below the upper, or one not finite.
    #[error("the bounds of `{name}` hold no value: {lo}..{hi} (the lower must be below the upper, each finite)", lo = side(.bounds.lo), hi = side(.bounds.hi))]
    EmptyBounds {
        /// The parameter.
        name: String,
        /// Its bounds.
        bounds: Bounds,
    },
    /// No data set to fit.
    #[error("no data to fit: give at least one data set")]
    NoData,
    /// Fewer residuals than parameters.
    #[error("{residuals} residuals cannot determine {params} parameters")]
    TooFewData {
        /// Residuals.
        residuals: usize,
        /// Free parameters.
        params: usize,
    },
    /// Parameters the data do not determine.
    #[error("{}", not_identifiable(.unused, .groups))]
    NotIdentifiable {
        /// Parameters with no effect on the data.
        unused: Vec<String>,
        /// Groups of parameters that act only together.
        groups: Vec<Vec<String>>,
    },
}

/// One side of a bound in words: its value, or nothing when there is none.
fn side(bound: Option<f64>) -> String {
    bound.map_or_else(String::new, |v| v.to_string())
}

fn not_identifiable(unused: &[String], groups: &[Vec<String>]) -> String {
    let mut parts = Vec::new();
    if !unused.is_empty() {
        parts.push(format!(
            "the data do not depend on {}",
            unused
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    for g in groups {
        parts.push(format!(
            "{} act only together (the data determine a combination of them, not each)",
            g.iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    format!(
        "parameters not identifiable: {}; fix some of them or add data",
        parts.join("; ")
    )
}

#[cfg(test)]
mod chain_tests;
#[cfg(test)]
#[path = "../../../macros/engine/tests/support/random.rs"]
mod random;
#[cfg(test)]
mod tests;
