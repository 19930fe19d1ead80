//! Levenberg-Marquardt on `min ½ |r(x)|²` with the step `(JᵀJ + μ D) δ = -Jᵀr`, `D` the
//! running maximum of `diag(JᵀJ)` (Moré's scaling, so that the steps do not depend on the
//! variables' units), and `μ` updated from the ratio of the actual to the predicted
//! reduction (Nielsen's rule: `μ · max(1/3, 1 - (2ρ - 1)³)` on success, doubled growth on
//! failure).
//!
//! Ours rather than the `levenberg-marquardt` crate: its 0.15 is built on nalgebra 0.34,
//! the workspace on 0.35 (two nalgebras, a copy of every matrix), and a trial point where
//! the model cannot be evaluated (unstable, no equilibrium) must be a rejected step, not an
//! error.

use super::statistics::gram;
use nalgebra::{DMatrix, DVector};

/// Why the iteration stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Stop {
    /// The residuals are zero.
    ZeroResidual,
    /// The step is below the step tolerance relative to the variables.
    SmallStep,
    /// The gradient is orthogonal to the residuals to the gradient tolerance.
    SmallGradient,
    /// An accepted step reduced the cost by less than the relative cost tolerance.
    SmallReduction,
    /// No step could reduce the cost any more (the damping grew without bound).
    NoProgress,
    /// The iteration limit.
    MaxIterations,
}

impl std::fmt::Display for Stop {
    /// In words, e.g. `the step is below the step tolerance`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stop::ZeroResidual => "the residuals are zero",
            Stop::SmallStep => "the step is below the step tolerance",
            Stop::SmallGradient => "the gradient is below the gradient tolerance",
            Stop::SmallReduction => "the cost decreased by less than the cost tolerance",
            Stop::NoProgress => "no step reduces the cost further",
            Stop::MaxIterations => "the iteration limit was reached",
        })
    }
}

/// The tolerances and the limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative cost reduction below which it stops.
    pub cost: f64,
    /// Step size relative to `|x|` below which it stops.
    pub step: f64,
    /// Largest cosine between the residuals and a column of J below which it stops.
    pub gradient: f64,
    /// Most iterations (accepted or rejected steps).
    pub max_iterations: usize,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            cost: 1e-15,
            step: 1e-13,
            gradient: 1e-13,
            max_iterations: 200,
        }
    }
}

/// The outcome.
pub(crate) struct Outcome {
    pub x: DVector<f64>,
    pub iterations: usize,
    pub stop: Stop,
}

/// The residuals and their Jacobian at a point, written in place by an evaluation (which
/// sizes them), so that the iteration's evaluations reuse two sets of storage.
pub(crate) struct Evaluation {
    pub r: DVector<f64>,
    pub j: DMatrix<f64>,
}

impl Evaluation {
    /// Not sized yet.
    pub fn empty() -> Evaluation {
        Evaluation {
            r: DVector::zeros(0),
            j: DMatrix::zeros(0, 0),
        }
    }

    /// Sized for `rows` residuals and `cols` variables (kept when it already is).
    pub fn size(&mut self, rows: usize, cols: usize) {
        if self.r.len() != rows {
            self.r = DVector::zeros(rows);
        }
        if self.j.shape() != (rows, cols) {
            self.j = DMatrix::zeros(rows, cols);
        }
    }
}

/// The evaluation at a point: `false` where the model cannot be evaluated (a rejected
/// step).
pub(crate) type Eval<'a> = dyn FnMut(&DVector<f64>, &mut Evaluation) -> bool + 'a;

/// Minimizes from `x0`; `eval` writes the residuals and their Jacobian, or says the model
/// cannot be evaluated there (a rejected step). `None` when it cannot be evaluated at `x0`.
pub(crate) fn minimize(x0: DVector<f64>, tol: Tolerances, eval: &mut Eval) -> Option<Outcome> {
    minimize_to(x0, tol, 0.0, eval)
}

/// [`minimize`], stopping too (as [`Stop::ZeroResidual`]) once the cost `½ |r|²` is at or
/// below `enough`.
pub(crate) fn minimize_to(
    x0: DVector<f64>,
    tol: Tolerances,
    enough: f64,
    eval: &mut Eval,
) -> Option<Outcome> {
    let (mut here, mut there) = (Evaluation::empty(), Evaluation::empty());
    if !eval(&x0, &mut here) {
        return None;
    }
    let mut x = x0;
    let mut cost = 0.5 * here.r.norm_squared();
    let mut d = DVector::from_fn(x.len(), |i, _| here.j.column(i).norm_squared().max(1e-300));
    let mut mu = 1e-3;
    let mut nu = 2.0;
    let mut iterations = 0;
    // Jᵀr and JᵀJ, formed once per accepted point (a rejected step keeps them).
    let normal = |j: &DMatrix<f64>, r: &DVector<f64>| (j.tr_mul(r), gram(j));
    let (mut g, mut a) = normal(&here.j, &here.r);
    let stop = loop {
        if cost <= enough {
            break Stop::ZeroResidual;
        }
        let rn = here.r.norm();
        let cosine = (0..x.len())
            .map(|i| g[i].abs() / (here.j.column(i).norm() * rn).max(1e-300))
            .fold(0.0, f64::max);
        if cosine <= tol.gradient {
            break Stop::SmallGradient;
        }
        if iterations >= tol.max_iterations {
            break Stop::MaxIterations;
        }
        iterations += 1;
        for i in 0..x.len() {
            d[i] = d[i].max(a[(i, i)]);
        }
        let mut lhs = a.clone();
        for i in 0..x.len() {
            lhs[(i, i)] += mu * d[i];
        }
        let Some(chol) = lhs.cholesky() else {
            mu *= nu;
            nu *= 2.0;
            continue;
        };
        let step = chol.solve(&-&g);
        if step.norm() <= tol.step * (x.norm() + tol.step) {
            break Stop::SmallStep;
        }
        let trial = &x + &step;
        let predicted = -(g.dot(&step) + 0.5 * step.dot(&(&a * &step)));
        match eval(&trial, &mut there) {
            true if 0.5 * there.r.norm_squared() < cost => {
                let new_cost = 0.5 * there.r.norm_squared();
                let rho = (cost - new_cost) / predicted.max(1e-300);
                let reduction = cost - new_cost;
                x = trial;
                std::mem::swap(&mut here, &mut there);
                (g, a) = normal(&here.j, &here.r);
                let old = cost;
                cost = new_cost;
                mu *= (1.0 - (2.0 * rho - 1.0).powi(3)).max(1.0 / 3.0);
                nu = 2.0;
                if reduction <= tol.cost * old {
                    break Stop::SmallReduction;
                }
            }
            _ => {
                mu *= nu;
                nu *= 2.0;
                if mu > 1e30 {
                    break Stop::NoProgress;
                }
            }
        }
    };
    Some(Outcome {
        x,
        iterations,
        stop,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rosenbrock as least squares, r = (10 (y - x²), 1 - x): the minimum at (1, 1).
    #[test]
    fn rosenbrock_is_solved_from_the_usual_start() {
        let mut evals = 0;
        let mut eval = |x: &DVector<f64>, e: &mut Evaluation| {
            evals += 1;
            e.r = DVector::from_vec(vec![10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0]]);
            e.j = DMatrix::from_row_slice(2, 2, &[-20.0 * x[0], 10.0, -1.0, 0.0]);
            true
        };
        let out = minimize(
            DVector::from_vec(vec![-1.2, 1.0]),
            Tolerances::default(),
            &mut eval,
        )
        .unwrap();
        assert!(
            (out.x[0] - 1.0).abs() < 1e-10 && (out.x[1] - 1.0).abs() < 1e-10,
            "{}",
            out.x
        );
        assert!(out.iterations < 100);
    }

    /// A point where the residuals cannot be evaluated is a rejected step.
    #[test]
    fn an_unevaluable_trial_is_rejected_not_fatal() {
        let mut eval = |x: &DVector<f64>, e: &mut Evaluation| {
            e.r = DVector::from_vec(vec![x[0] - 1.0]);
            e.j = DMatrix::from_element(1, 1, 1.0);
            x[0] > 0.5
        };
        let out = minimize(
            DVector::from_vec(vec![3.0]),
            Tolerances::default(),
            &mut eval,
        )
        .unwrap();
        assert!((out.x[0] - 1.0).abs() < 1e-12);
        assert!(
            minimize(
                DVector::from_vec(vec![0.0]),
                Tolerances::default(),
                &mut eval
            )
            .is_none()
        );
    }
}
