//! The trapezoidal rule for stiff systems: `y1 = y0 + h/2 (g(t0, y0) + g(t1, y1))`, solved
//! by simplified Newton iterations on `I - h/2 J` (J by forward differences, kept while the
//! iterations converge fast), its local error estimated by step doubling: one step of `h`
//! against two of `h/2`, whose difference is three times the error of the latter (order 2).
//! The two half steps are kept, not extrapolated: extrapolation would lose A-stability.

use super::system::{
    Failure, FirstOrder, Stats, Stop, Tolerances, first_non_finite, min_step, next_step,
};
use super::times::Times;
use nalgebra::{DMatrix, DVector};
use std::ops::ControlFlow;

/// Newton's solver of one trapezoidal step.
struct Solver {
    /// The Jacobian `dg/dy` at the start of the step it was computed at.
    jac: DMatrix<f64>,
    /// Whether `jac` is to be recomputed before the next step.
    stale: bool,
    g: Vec<f64>,
    trial: Vec<f64>,
}

/// Why a step could not be taken: a failed evaluation, or iterations that did not
/// converge (the step is shortened either way).
enum StepFailure {
    Eval(Failure),
    Diverged,
}

impl Solver {
    /// `J = dg/dy` at `(t, y)` by forward differences, `g0 = g(t, y)`.
    fn jacobian(
        &mut self,
        sys: &mut impl FirstOrder,
        t: f64,
        y: &[f64],
        g0: &[f64],
        stats: &mut Stats,
    ) -> Result<(), Failure> {
        let n = y.len();
        self.trial.copy_from_slice(y);
        // g does not depend on the quadratures: their columns stay 0.
        for j in 0..sys.controlled(n) {
            let delta = f64::EPSILON.sqrt() * y[j].abs().max(1e-5);
            self.trial[j] = y[j] + delta;
            sys.eval(t, &self.trial, &mut self.g)?;
            stats.evaluations += 1;
            for i in 0..n {
                self.jac[(i, j)] = (self.g[i] - g0[i]) / delta;
            }
            self.trial[j] = y[j];
        }
        self.stale = false;
        Ok(())
    }

    /// One trapezoidal step of `h` from `(t, y0)` with `g0 = g(t, y0)`: `y1` and `g1`.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        sys: &mut impl FirstOrder,
        t: f64,
        h: f64,
        (y0, g0): (&[f64], &[f64]),
        (y1, g1): (&mut [f64], &mut [f64]),
        tol: &Tolerances,
        stats: &mut Stats,
    ) -> Result<(), StepFailure> {
        let n = y0.len();
        let c = sys.controlled(n);
        let iteration = DMatrix::identity(n, n) - &self.jac * (0.5 * h);
        let lu = iteration.lu();
        for i in 0..n {
            y1[i] = y0[i] + h * g0[i];
        }
        for iter in 0..10 {
            sys.eval(t + h, y1, g1).map_err(StepFailure::Eval)?;
            stats.evaluations += 1;
            let r = DVector::from_fn(n, |i, _| -(y1[i] - y0[i] - 0.5 * h * (g0[i] + g1[i])));
            let delta = lu.solve(&r).ok_or(StepFailure::Diverged)?;
            let mut norm = 0.0;
            for i in 0..n {
                y1[i] += delta[i];
                if i < c {
                    let scale = tol.atol + tol.rtol * y1[i].abs();
                    norm += (delta[i] / scale).powi(2);
                }
            }
            if let Some(i) = first_non_finite(y1) {
                return Err(StepFailure::Eval(Failure::NotFinite(i)));
            }
            if (norm / c as f64).sqrt() < 1e-3 {
                sys.eval(t + h, y1, g1).map_err(StepFailure::Eval)?;
                stats.evaluations += 1;
                if iter > 3 {
                    self.stale = true;
                }
                return Ok(());
            }
        }
        self.stale = true;
        Err(StepFailure::Diverged)
    }
}

/// Integrates from `y0` at the first of `times` to the last, calling `out` at each of them
/// with the state there, until it breaks (cubic Hermite interpolation within a step, from the
/// states and rates at its ends: the method's own order).
pub(super) fn integrate(
    sys: &mut impl FirstOrder,
    y0: &[f64],
    times: &Times,
    tol: &Tolerances,
    out: &mut dyn FnMut(f64, &[f64]) -> ControlFlow<()>,
) -> Result<Stats, Stop> {
    let n = y0.len();
    let (t0, t_end) = (times.get(0), times.end());
    let mut stats = Stats::default();
    let v = || vec![0.0; n];
    let mut s = Solver {
        jac: DMatrix::zeros(n, n),
        stale: true,
        g: v(),
        trial: v(),
    };
    let (mut y, mut g) = (y0.to_vec(), v());
    let (mut ya, mut ga, mut ym, mut gm, mut yb, mut gb) = (v(), v(), v(), v(), v(), v());
    let mut dense = v();
    let fail = |time, step, failure| Stop::Failed {
        time,
        step,
        failure,
    };
    sys.eval(t0, &y, &mut g).map_err(|f| fail(t0, 0.0, f))?;
    stats.evaluations += 1;
    if out(t0, &y).is_break() {
        return Ok(stats);
    }
    let (mut t, mut next) = (t0, 1);
    let mut h = (t_end - t0) * 1e-4;
    while next < times.len() {
        let last = next_step(&stats, tol, t, &mut h, t_end)?;
        if s.stale {
            s.jacobian(sys, t, &y, &g, &mut stats)
                .map_err(|f| fail(t, h, f))?;
        }
        let trial = s
            .step(sys, t, h, (&y, &g), (&mut ya, &mut ga), tol, &mut stats)
            .and_then(|()| {
                s.step(
                    sys,
                    t,
                    h / 2.0,
                    (&y, &g),
                    (&mut ym, &mut gm),
                    tol,
                    &mut stats,
                )
            })
            .and_then(|()| {
                s.step(
                    sys,
                    t + h / 2.0,
                    h / 2.0,
                    (&ym, &gm),
                    (&mut yb, &mut gb),
                    tol,
                    &mut stats,
                )
            });
        let (err, worst) = match trial {
            Ok(()) => {
                let c = sys.controlled(n);
                doubling_error(&ya[..c], &yb[..c], &y[..c], tol)
            }
            Err(e) => {
                stats.rejected += 1;
                h *= 0.25;
                if h < min_step(t) {
                    return Err(match e {
                        StepFailure::Eval(f) => fail(t, h, f),
                        StepFailure::Diverged => Stop::StepTooSmall {
                            time: t,
                            step: h,
                            component: 0,
                        },
                    });
                }
                s.stale = true;
                continue;
            }
        };
        if err <= 1.0 {
            stats.accepted += 1;
            let t_new = if last { t_end } else { t + h };
            sys.accepted(t, t_new - t, &mut |theta, out| {
                hermite(&y, &g, &yb, &gb, h, theta, out);
            });
            while next < times.len() && times.get(next) <= t_new {
                hermite(&y, &g, &yb, &gb, h, (times.get(next) - t) / h, &mut dense);
                if out(times.get(next), &dense).is_break() {
                    return Ok(stats);
                }
                next += 1;
            }
            std::mem::swap(&mut y, &mut yb);
            std::mem::swap(&mut g, &mut gb);
            t = t_new;
            h *= (0.9 * err.max(1e-10).powf(-1.0 / 3.0)).clamp(0.2, 5.0);
        } else {
            stats.rejected += 1;
            let h_new = h * (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.9);
            if h_new < min_step(t) {
                return Err(Stop::StepTooSmall {
                    time: t,
                    step: h_new,
                    component: worst,
                });
            }
            h = h_new;
        }
    }
    Ok(stats)
}

/// The weighted RMS of `(yb - ya) / 3` and its largest component.
fn doubling_error(ya: &[f64], yb: &[f64], y: &[f64], tol: &Tolerances) -> (f64, usize) {
    let (mut sum, mut worst, mut at) = (0.0, -1.0, 0);
    for i in 0..y.len() {
        let scale = tol.atol + tol.rtol * y[i].abs().max(yb[i].abs());
        let r = ((yb[i] - ya[i]) / 3.0 / scale).powi(2);
        sum += r;
        if r > worst {
            (worst, at) = (r, i);
        }
    }
    ((sum / y.len().max(1) as f64).sqrt(), at)
}

/// Cubic Hermite interpolation at fraction `theta` of a step of `h` between `(y0, g0)` and
/// `(y1, g1)`.
fn hermite(y0: &[f64], g0: &[f64], y1: &[f64], g1: &[f64], h: f64, theta: f64, out: &mut [f64]) {
    let (t2, t3) = (theta * theta, theta * theta * theta);
    let (h00, h10, h01, h11) = (
        2.0 * t3 - 3.0 * t2 + 1.0,
        t3 - 2.0 * t2 + theta,
        -2.0 * t3 + 3.0 * t2,
        t3 - t2,
    );
    for i in 0..y0.len() {
        out[i] = h00 * y0[i] + h10 * h * g0[i] + h01 * y1[i] + h11 * h * g1[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stiff linear system: y0' = -1e6 (y0 - cos t) - sin t has the slow solution cos t.
    struct Stiff;
    impl FirstOrder for Stiff {
        fn eval(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Failure> {
            dy[0] = -1e6 * (y[0] - t.cos()) - t.sin();
            Ok(())
        }
    }

    #[test]
    fn a_stiff_equation_takes_steps_far_beyond_its_fast_time_scale() {
        let tol = Tolerances {
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 100_000,
        };
        let mut last = 0.0;
        let times = Times::Given {
            times: &[0.0, 2.0],
            from_zero: true,
        };
        let stats = integrate(&mut Stiff, &[1.0], &times, &tol, &mut |_, y| {
            last = y[0];
            ControlFlow::Continue(())
        })
        .unwrap();
        assert!((last - 2f64.cos()).abs() < 1e-6, "{last}");
        // An explicit method would need more than 2e6 / 3.3 steps.
        assert!(stats.accepted < 5_000, "{stats:?}");
    }
}
