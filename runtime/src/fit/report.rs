//! What a fit reports: the fitted values, their statistics and the residuals per data set.

use super::lm::Stop;
use super::problem::Weights;
use super::statistics::{self, t975};
use super::transform::Map;
use super::verdict::Warning;
use super::{DataSet, FitError};
use crate::model_file::FileModel;
use crate::response::phase_degrees;
use nalgebra::{Complex, DMatrix, DVector};

/// The residual summary of one data set at the optimum.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SetResidual {
    /// The r.m.s. of `|H| - y`, in the data's unit.
    pub modulus_rms: f64,
    /// The r.m.s. of the relative `(|H| - y) / y`.
    pub relative_rms: f64,
    /// The r.m.s. of the phase difference, degrees, when the data have phases.
    pub phase_rms_deg: Option<f64>,
    /// The fitted model's modulus at each measured frequency.
    pub modulus: Vec<f64>,
    /// Its phase, degrees.
    pub phase_deg: Vec<f64>,
}

/// A fit's result.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FitReport {
    /// The free parameters' names.
    pub names: Vec<String>,
    /// Their SI units.
    pub units: Vec<String>,
    /// Their starting values.
    pub start: Vec<f64>,
    /// Their fitted values.
    pub fitted: Vec<f64>,
    /// Every parameter's value after the fit (the free ones fitted), in declaration order.
    pub values: Vec<f64>,
    /// Their standard errors.
    pub standard_errors: Vec<f64>,
    /// Their 95 % intervals (low, high), symmetric in the variable each is fitted in and
    /// mapped back (see the [module](super)).
    pub intervals: Vec<(f64, f64)>,
    /// Their correlation matrix.
    pub correlation: DMatrix<f64>,
    /// The residuals' mean square `s²` the covariance is scaled by (1 with standard
    /// deviations).
    pub residual_variance: f64,
    /// The number `m` of residuals the fit minimized: one per measured point, two (modulus
    /// and phase) per point of a data set with phases.
    pub residuals: usize,
    /// `m - n`.
    pub degrees_of_freedom: usize,
    /// Per data set.
    pub sets: Vec<SetResidual>,
    /// Optimizer iterations (accepted and rejected steps) in all: [`FitReport::direct`]'s
    /// and [`FitReport::continuation`]'s.
    pub iterations: usize,
    /// Model evaluations (residuals, each with its Jacobian when exact) in all.
    pub evaluations: usize,
    /// The direct fit over all the data.
    pub direct: Stage,
    /// The frequency continuation, when it was tried.
    pub continuation: Option<Stage>,
    /// Why the reported fit stopped.
    pub stop: Stop,
    /// The frequency bands the reported fit went through: 1 for the direct fit over all
    /// the data, more when frequency continuation found the lower cost.
    pub bands: usize,
    /// The relative r.m.s. of the residuals the direct fit stopped at, when frequency
    /// continuation was tried after it.
    pub direct_rms: Option<f64>,
    /// What the numbers do not say by themselves, one entry per finding (see
    /// [`Warning`]).
    pub warnings: Vec<Warning>,
    /// Whether the reported fit converged: it did not stop on its iteration limit, and no
    /// parameter ran off or ended at a bound ([`Finding::unconverged`](super::Finding::unconverged)).
    pub converged: bool,
}

/// One stage of a fit: the direct fit over all the data (at most
/// [`Tolerances::max_iterations`](super::Tolerances::max_iterations) iterations), or the frequency continuation (each band
/// below the full one at most 20, then all the data at most
/// [`Tolerances::max_iterations`](super::Tolerances::max_iterations)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Stage {
    /// The frequency bands: 1 for the direct fit, the bands below the full one and the full
    /// one for the continuation.
    pub bands: usize,
    /// Optimizer iterations (accepted and rejected steps), of every band.
    pub iterations: usize,
    /// Model evaluations, of every band.
    pub evaluations: usize,
    /// Why its last fit (over all the data) stopped.
    pub stop: Stop,
}

#[allow(clippy::too_many_arguments)]
pub(super) fn report(
    model: &FileModel,
    free: &[usize],
    start: &[f64],
    values: Vec<f64>,
    (maps, x, lost): (&[Map], &DVector<f64>, &[usize]),
    r: &DVector<f64>,
    j: &DMatrix<f64>,
    data: &[DataSet],
    responses: &[Vec<Complex<f64>>],
    weights: &[Weights],
    direct: &Stage,
    continued: Option<&Stage>,
    stop: Stop,
) -> Result<FitReport, FitError> {
    let iterations = direct.iterations + continued.map_or(0, |s| s.iterations);
    let evaluations = direct.evaluations + continued.map_or(0, |s| s.evaluations);
    let (m, n) = (r.len(), free.len());
    let dof = m - n;
    let all_sd = weights.iter().all(|w| w.sd);
    let s2 = if all_sd {
        1.0
    } else {
        r.norm_squared() / dof as f64
    };
    // The parameters still determined, with those that are not held at their values.
    let kept: Vec<usize> = (0..n).filter(|i| !lost.contains(i)).collect();
    let part = if kept.len() == n {
        statistics::covariance(j, s2)
    } else {
        statistics::covariance(&j.select_columns(&kept), s2)
    }
    .ok_or(FitError::SingularCovariance)?;
    let mut cov = DMatrix::zeros(n, n);
    for (a, &i) in kept.iter().enumerate() {
        for (b, &k) in kept.iter().enumerate() {
            cov[(i, k)] = part[(a, b)];
        }
    }
    // Unbounded for what the data do not determine, and correlated with nothing.
    for &i in lost {
        cov[(i, i)] = f64::INFINITY;
    }
    let se: Vec<f64> = (0..n).map(|i| cov[(i, i)].max(0.0).sqrt()).collect();
    let t = t975(dof);
    let fitted: Vec<f64> = free.iter().map(|&k| values[k]).collect();
    // In the optimizer's variable x (ln p, or the logistic's), where the residuals are
    // closer to linear, and mapped back: `se_x = se_p / (dp/dx)`.
    let intervals = (0..n)
        .map(|i| statistics::interval(maps[i], x[i], se[i], t))
        .collect();
    let correlation = DMatrix::from_fn(n, n, |a, b| {
        match (a == b, lost.contains(&a) || lost.contains(&b)) {
            (true, _) => 1.0,
            (false, true) => 0.0,
            (false, false) => cov[(a, b)] / (se[a] * se[b]).max(1e-300),
        }
    });
    let mut sets = Vec::with_capacity(data.len());
    for (set, values_at) in data.iter().zip(responses) {
        let modulus: Vec<f64> = values_at.iter().map(|v| v.norm()).collect();
        let phase_deg: Vec<f64> = values_at.iter().map(|&v| phase_degrees(v)).collect();
        let pts = &set.measured.points;
        let k = pts.len() as f64;
        let rms = |f: &dyn Fn(usize) -> f64| {
            ((0..pts.len()).map(|i| f(i).powi(2)).sum::<f64>() / k).sqrt()
        };
        let modulus_rms = rms(&|i| modulus[i] - pts[i].modulus);
        let relative_rms = rms(&|i| (modulus[i] - pts[i].modulus) / pts[i].modulus.max(1e-300));
        let phase_rms_deg = set.measured.has_phase().then(|| {
            rms(&|i| {
                (phase_deg[i] - pts[i].phase_deg.unwrap_or(0.0) + 180.0).rem_euclid(360.0) - 180.0
            })
        });
        sets.push(SetResidual {
            modulus_rms,
            relative_rms,
            phase_rms_deg,
            modulus,
            phase_deg,
        });
    }
    Ok(FitReport {
        names: free
            .iter()
            .map(|&k| model.parameters()[k].name.clone())
            .collect(),
        units: free
            .iter()
            .map(|&k| model.parameters()[k].unit.clone())
            .collect(),
        start: free.iter().map(|&k| start[k]).collect(),
        fitted,
        values,
        standard_errors: se,
        intervals,
        correlation,
        residual_variance: s2,
        residuals: m,
        degrees_of_freedom: dof,
        sets,
        iterations,
        evaluations,
        stop,
        bands: 1,
        direct_rms: None,
        direct: *direct,
        continuation: continued.copied(),
        warnings: Vec::new(),
        converged: true,
    })
}
