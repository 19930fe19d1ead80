//! What the integrators integrate: a first-order system `y' = g(t, y)`, how one of its
//! evaluations fails, and how a run stops.

/// A first-order system `y' = g(t, y)`.
pub(super) trait FirstOrder {
    /// `dy = g(t, y)`.
    fn eval(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Failure>;

    /// How many leading components of a state of `len` the step control weighs; the others
    /// are quadratures (integrals along the solution, which `g` does not depend on),
    /// integrated with the same stages and steps.
    fn controlled(&self, len: usize) -> usize {
        len
    }

    /// Called after each accepted step from `t` of `h` with the method's continuous
    /// extension over it: `dense(theta, y)` writes the state at `t + theta h` into `y`.
    fn accepted(&mut self, _t: f64, _h: f64, _dense: &mut dyn FnMut(f64, &mut [f64])) {}
}

/// Why `g` could not be evaluated at a state: an integrator shortens the step and retries,
/// since a trial state may be wild where the solution is not.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Failure {
    /// Component `i` of `y` or of `g` is not finite.
    NotFinite(usize),
    /// The mass matrix's pivot at this coordinate is not positive.
    Singular(usize),
    /// Support variable `j`'s prescribed motion is not finite (the input overflowed).
    Support(usize),
}

/// Why an integration stopped before the end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Stop {
    /// The last failure when the step could not be shortened further, at `time` (the last
    /// accepted time), with the step size tried.
    Failed {
        time: f64,
        step: f64,
        failure: Failure,
    },
    /// The step size collapsed at `time`; `component` had the largest error.
    StepTooSmall {
        time: f64,
        step: f64,
        component: usize,
    },
    /// `steps` steps were taken by `time`.
    TooManySteps { time: f64, steps: usize },
}

/// Tolerances and the step limit.
#[derive(Clone, Copy, Debug)]
pub(super) struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
    pub max_steps: usize,
}

/// What an integration did.
///
/// ```
/// let s = humanvib::simulate::Stats::default();
/// assert_eq!((s.accepted, s.rejected, s.evaluations), (0, 0, 0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps (an error too large, or a trial state that failed).
    pub rejected: usize,
    /// Evaluations of the equations of motion (the Jacobian's included).
    pub evaluations: usize,
}

/// The first non-finite entry of `y`.
pub(super) fn first_non_finite(y: &[f64]) -> Option<usize> {
    y.iter().position(|v| !v.is_finite())
}

/// The smallest step allowed at time `t` (below it, `t + h == t` in practice).
pub(super) fn min_step(t: f64) -> f64 {
    16.0 * f64::EPSILON * t.abs().max(1e-3)
}

/// Before a step from `t`: the step budget (`TooManySteps` once spent), and `h` shortened
/// to end exactly at `t_end` when it would reach it or leave less than a minimal step;
/// whether this is the last step.
pub(super) fn next_step(
    stats: &Stats,
    tol: &Tolerances,
    t: f64,
    h: &mut f64,
    t_end: f64,
) -> Result<bool, Stop> {
    let steps = stats.accepted + stats.rejected;
    if steps >= tol.max_steps {
        return Err(Stop::TooManySteps { time: t, steps });
    }
    let last = t + *h >= t_end || t_end - (t + *h) < min_step(t_end);
    if last {
        *h = t_end - t;
    }
    Ok(last)
}
