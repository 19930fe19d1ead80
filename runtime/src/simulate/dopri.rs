//! Dormand–Prince 5(4) with step-size control and the 4th-order continuous extension
//! (Hairer, Nørsett and Wanner, Solving ODEs I, II.4-II.6): FSAL, seven stages, six
//! evaluations per step, allocation-free after its buffers.

use super::system::{FirstOrder, Stats, Stop, Tolerances, first_non_finite, min_step, next_step};
use super::times::Times;
use std::ops::ControlFlow;

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// The 5th-order weights minus the embedded 4th-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// The continuous extension's weights.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// The weighted RMS norm `sqrt(mean((e_i / (atol + rtol max(|a_i|, |b_i|)))^2))` and the
/// component with the largest term.
fn error_norm(e: &[f64], a: &[f64], b: &[f64], tol: &Tolerances) -> (f64, usize) {
    let (mut sum, mut worst, mut at) = (0.0, -1.0, 0);
    for i in 0..e.len() {
        let r = e[i] / (tol.atol + tol.rtol * a[i].abs().max(b[i].abs()));
        let r2 = r * r;
        sum += r2;
        if r2 > worst {
            (worst, at) = (r2, i);
        }
    }
    ((sum / e.len().max(1) as f64).sqrt(), at)
}

/// Hairer's starting step: an explicit Euler step whose change is 1 % of the state, refined
/// by an estimate of the second derivative.
fn initial_step(
    sys: &mut impl FirstOrder,
    y0: &[f64],
    f0: &[f64],
    tol: &Tolerances,
    span: f64,
    scratch: (&mut [f64], &mut [f64]),
) -> f64 {
    let (y1, f1) = scratch;
    let c = sys.controlled(y0.len());
    let zero = vec![0.0; c];
    let d0 = error_norm(&y0[..c], &y0[..c], &zero, tol).0;
    let d1 = error_norm(&f0[..c], &y0[..c], &zero, tol).0;
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(span);
    for i in 0..y0.len() {
        y1[i] = y0[i] + h0 * f0[i];
    }
    if sys.eval(h0, y1, f1).is_err() {
        return h0 * 1e-3;
    }
    for i in 0..y0.len() {
        y1[i] = (f1[i] - f0[i]) / h0;
    }
    let d2 = error_norm(&y1[..c], &y0[..c], &zero, tol).0;
    let big = d1.max(d2);
    let h1 = if big <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / big).powf(0.2)
    };
    (100.0 * h0).min(h1).min(span)
}

/// The buffers of one integration.
struct Work {
    k: [Vec<f64>; 7],
    y: Vec<f64>,
    y_new: Vec<f64>,
    stage: Vec<f64>,
    err: Vec<f64>,
    /// The continuous extension of the last step, `rcont[0..5]`.
    rcont: [Vec<f64>; 5],
    dense: Vec<f64>,
}

impl Work {
    fn new(n: usize) -> Work {
        let v = || vec![0.0; n];
        Work {
            k: std::array::from_fn(|_| v()),
            y: v(),
            y_new: v(),
            stage: v(),
            err: v(),
            rcont: std::array::from_fn(|_| v()),
            dense: v(),
        }
    }

    /// Stages 2 to 7 of a step of `h` from `(t, y)`, `k[0]` holding `g(t, y)`.
    fn stages(&mut self, sys: &mut impl FirstOrder, t: f64, h: f64) -> Result<(), super::Failure> {
        let n = self.y.len();
        for s in 1..7 {
            for i in 0..n {
                let mut acc = 0.0;
                for j in 0..s {
                    acc += A[s][j] * self.k[j][i];
                }
                self.stage[i] = self.y[i] + h * acc;
            }
            if s == 6 {
                self.y_new.copy_from_slice(&self.stage);
            }
            if let Some(i) = first_non_finite(&self.stage) {
                return Err(super::Failure::NotFinite(i));
            }
            sys.eval(t + C[s] * h, &self.stage, &mut self.k[s])?;
        }
        for i in 0..n {
            let mut acc = 0.0;
            for j in 0..7 {
                acc += E[j] * self.k[j][i];
            }
            self.err[i] = h * acc;
        }
        Ok(())
    }

    /// The continuous extension of the accepted step from `y` to `y_new`.
    fn prepare_dense(&mut self, h: f64) {
        for i in 0..self.y.len() {
            let diff = self.y_new[i] - self.y[i];
            let bspl = h * self.k[0][i] - diff;
            let mut d = 0.0;
            for j in 0..7 {
                d += D[j] * self.k[j][i];
            }
            self.rcont[0][i] = self.y[i];
            self.rcont[1][i] = diff;
            self.rcont[2][i] = bspl;
            self.rcont[3][i] = diff - h * self.k[6][i] - bspl;
            self.rcont[4][i] = h * d;
        }
    }

    /// The state at fraction `theta` of the last step, into `dense`.
    fn interpolate(&mut self, theta: f64) {
        let t1 = 1.0 - theta;
        let r = &self.rcont;
        for i in 0..self.y.len() {
            self.dense[i] =
                r[0][i] + theta * (r[1][i] + t1 * (r[2][i] + theta * (r[3][i] + t1 * r[4][i])));
        }
    }
}

/// Integrates from `y0` at the first of `times` to the last, calling `out` at each of them
/// with the state there, until it breaks.
pub(super) fn integrate(
    sys: &mut impl FirstOrder,
    y0: &[f64],
    times: &Times,
    tol: &Tolerances,
    out: &mut dyn FnMut(f64, &[f64]) -> ControlFlow<()>,
) -> Result<Stats, Stop> {
    let n = y0.len();
    let c = sys.controlled(n);
    let (t0, t_end) = (times.get(0), times.end());
    let mut w = Work::new(n);
    let mut stats = Stats::default();
    w.y.copy_from_slice(y0);
    let fail = |time, step, failure| Stop::Failed {
        time,
        step,
        failure,
    };
    sys.eval(t0, &w.y, &mut w.k[0])
        .map_err(|f| fail(t0, 0.0, f))?;
    stats.evaluations += 1;
    if out(t0, &w.y).is_break() {
        return Ok(stats);
    }
    let mut next = 1;
    let (mut t, mut facold) = (t0, 1e-4_f64);
    let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
    let mut h = initial_step(sys, y0, &w.k[0].clone(), tol, t_end - t0, (&mut a, &mut b));
    stats.evaluations += 2;
    let mut rejected_last = false;
    while next < times.len() {
        let last = next_step(&stats, tol, t, &mut h, t_end)?;
        if h < min_step(t) {
            let (_, at) = error_norm(&w.err[..c], &w.y[..c], &w.y_new[..c], tol);
            return Err(Stop::StepTooSmall {
                time: t,
                step: h,
                component: at,
            });
        }
        let trial = w.stages(sys, t, h);
        stats.evaluations += 6;
        let err = match trial {
            Ok(()) => error_norm(&w.err[..c], &w.y[..c], &w.y_new[..c], tol).0,
            Err(failure) => {
                // A trial state that fails is a rejected step, shortened hard.
                stats.rejected += 1;
                h *= 0.25;
                if h < min_step(t) {
                    return Err(fail(t, h, failure));
                }
                rejected_last = true;
                continue;
            }
        };
        // Hairer's PI controller (beta = 0.04, safety 0.9, h grows at most 10-fold and shrinks at most 5-fold).
        let fac11 = err.powf(0.17);
        if err <= 1.0 && err.is_finite() {
            let fac = (fac11 / facold.powf(0.04) / 0.9).clamp(0.1, 5.0);
            let mut h_new = h / fac;
            facold = err.max(1e-4);
            stats.accepted += 1;
            w.prepare_dense(h);
            let t_new = if last { t_end } else { t + h };
            sys.accepted(t, t_new - t, &mut |theta, y| {
                w.interpolate(theta);
                y.copy_from_slice(&w.dense);
            });
            while next < times.len() && times.get(next) <= t_new {
                w.interpolate((times.get(next) - t) / h);
                if out(times.get(next), &w.dense).is_break() {
                    return Ok(stats);
                }
                next += 1;
            }
            std::mem::swap(&mut w.y, &mut w.y_new);
            w.k.swap(0, 6);
            t = t_new;
            if rejected_last {
                h_new = h_new.min(h);
            }
            rejected_last = false;
            h = h_new;
        } else {
            stats.rejected += 1;
            let fac = if err.is_finite() {
                (fac11 / 0.9).min(5.0)
            } else {
                5.0
            };
            h /= fac;
            rejected_last = true;
        }
    }
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::system::Failure;

    /// y' = -y, y' = y (two components), and x' = x^2, which blows up at t = 1 / x(0).
    struct Test(u8);
    impl FirstOrder for Test {
        fn eval(&mut self, _: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Failure> {
            match self.0 {
                0 => {
                    dy[0] = -y[0];
                    dy[1] = y[1];
                }
                _ => dy[0] = y[0] * y[0],
            }
            first_non_finite(dy).map_or(Ok(()), |i| Err(Failure::NotFinite(i)))
        }
    }

    fn given(times: &[f64]) -> Times<'_> {
        Times::Given {
            times,
            from_zero: true,
        }
    }

    fn tol(rtol: f64) -> Tolerances {
        Tolerances {
            rtol,
            atol: rtol * 1e-2,
            max_steps: 1_000_000,
        }
    }

    #[test]
    fn exponentials_are_integrated_to_the_tolerance_at_every_output_time() {
        let times: Vec<f64> = (0..=40).map(|i| 0.05 * i as f64).collect();
        let mut got = Vec::new();
        let stats = integrate(
            &mut Test(0),
            &[1.0, 1.0],
            &given(&times),
            &tol(1e-10),
            &mut |t, y| {
                got.push((t, y[0], y[1]));
                ControlFlow::Continue(())
            },
        )
        .unwrap();
        assert_eq!(got.len(), times.len());
        for (t, a, b) in got {
            assert!((a - (-t).exp()).abs() < 1e-9, "{t}: {a}");
            assert!((b - t.exp()).abs() < 1e-9 * t.exp(), "{t}: {b}");
        }
        assert!(stats.accepted > 10 && stats.accepted < 400, "{stats:?}");
    }

    #[test]
    fn a_solution_that_blows_up_stops_at_its_pole() {
        let stop = integrate(
            &mut Test(1),
            &[1.0],
            &given(&[0.0, 2.0]),
            &tol(1e-8),
            &mut |_, _| ControlFlow::Continue(()),
        )
        .unwrap_err();
        let time = match stop {
            Stop::StepTooSmall {
                time, component, ..
            } => {
                assert_eq!(component, 0);
                time
            }
            Stop::Failed { time, failure, .. } => {
                assert_eq!(failure, Failure::NotFinite(0));
                time
            }
            other => panic!("{other:?}"),
        };
        assert!((time - 1.0).abs() < 1e-3, "{time}");
    }
}
