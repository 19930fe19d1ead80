//! The fit itself: the checks of its request, the direct fit, the frequency continuation,
//! and the report's findings.

use super::lm::{self, Stop};
use super::problem::Problem;
use super::report::{FitReport, SetResidual, Stage, report};
use super::transform::{Bounds, Map};
use super::{DataSet, FitError, FitOptions, continuation, statistics, verdict};
use crate::ParameterValues;
use crate::model_file::FileModel;
use crate::sensitivity::{Parametric, check_request, parameter_indices};
use nalgebra::{DMatrix, DVector};

/// Fits the parameters `free` (names: strings or typed names) of `model` (a model file or
/// a `human_model!` model, see [`Parametric`]) to `data`, from the model's written values;
/// `bounds` as `(name, bounds)`. See the [module](super).
pub fn fit<M: Parametric, S: AsRef<str>>(
    model: &M,
    free: &[S],
    bounds: &[(S, Bounds)],
    data: &[DataSet],
    options: &FitOptions,
) -> Result<FitReport, FitError> {
    let file = model.file_model()?;
    let start: Vec<f64> = file.parameters().iter().map(|p| p.value).collect();
    fit_file(file, &start, free, bounds, data, options)
}

/// [`fit`] from the parameter values `start`: a generated model's parameter struct, or SI
/// values in declaration order for a model file (not one per parameter is refused with
/// [`SensitivityError::ValueCount`]). [`Fit`](super::Fit) names the same request piece by
/// piece.
///
/// [`SensitivityError::ValueCount`]: crate::sensitivity::SensitivityError::ValueCount
pub fn fit_from<M: Parametric, S: AsRef<str>>(
    model: &M,
    start: &M::Values,
    free: &[S],
    bounds: &[(S, Bounds)],
    data: &[DataSet],
    options: &FitOptions,
) -> Result<FitReport, FitError> {
    fit_file(
        model.file_model()?,
        &start.to_si(),
        free,
        bounds,
        data,
        options,
    )
}

/// [`fit_from`] on a model file, from values in declaration order.
fn fit_file<S: AsRef<str>>(
    model: &FileModel,
    start: &[f64],
    free: &[S],
    bounds: &[(S, Bounds)],
    data: &[DataSet],
    options: &FitOptions,
) -> Result<FitReport, FitError> {
    check_request(model, start, &[])?;
    let (free_idx, maps) = prepare(model, start, free, bounds, data)?;
    solve(model, start, &free_idx, &maps, data, options)
}

/// The checks of a request: the free parameters' indices and each one's map onto its
/// bounds.
pub(super) fn prepare<S: AsRef<str>, T: AsRef<str>>(
    model: &FileModel,
    start: &[f64],
    free: &[S],
    bounds: &[(T, Bounds)],
    data: &[DataSet],
) -> Result<(Vec<usize>, Vec<Map>), FitError> {
    let free_idx = parameter_indices(model, free)?;
    if free_idx.is_empty() {
        return Err(FitError::NoParameters);
    }
    for (i, j) in free_idx.iter().enumerate() {
        if free_idx[..i].contains(j) {
            return Err(FitError::NamedTwice {
                name: model.parameters()[*j].name.clone(),
            });
        }
    }
    let maps = maps(model, start, &free_idx, bounds)?;
    if data.is_empty() {
        return Err(FitError::NoData);
    }
    for set in data {
        set.check_quantity()?;
    }
    Ok((free_idx, maps))
}

/// The fit of a checked request: the direct fit, the frequency continuation when it does
/// not match its data, and the report with its verdicts.
pub(super) fn solve(
    model: &FileModel,
    start: &[f64],
    free_idx: &[usize],
    maps: &[Map],
    data: &[DataSet],
    options: &FitOptions,
) -> Result<FitReport, FitError> {
    let mut problem = Problem::new(model, start, free_idx, maps, data, options.phase_weight);
    let x0 = DVector::from_iterator(
        free_idx.len(),
        free_idx
            .iter()
            .zip(maps)
            .map(|(&j, m)| m.inverse(start[j]).expect("checked inside")),
    );
    // The start must evaluate: its error is the user's to see.
    let first = &problem.slots[problem.residuals(start, true)?].at;
    if first.r.len() <= free_idx.len() {
        return Err(FitError::TooFewData {
            residuals: first.r.len(),
            params: free_idx.len(),
        });
    }
    identifiable(model, free_idx, &first.j, start)?;
    problem.start = Some(x0.clone());
    let kind = options.jacobian;
    let direct = lm::minimize(x0.clone(), options.tolerances, &mut |x, out| {
        problem.at(x, kind, out)
    })
    .expect("the start evaluated");
    let mut values = problem.params(&direct.x);
    let mut x_end = direct.x.clone();
    let (mut r, mut j) = problem.owned(&values)?;
    // Besides the start's.
    let direct_stage = Stage {
        bands: 1,
        iterations: direct.iterations,
        evaluations: problem.evaluations - 1,
        stop: direct.stop,
    };
    let (mut stop, mut bands, mut direct_rms, mut continued) = (direct.stop, 1, None, None);
    let rms = |r: &DVector<f64>| r.norm() / (r.len() as f64).sqrt();
    let cuts = continuation::cuts(data);
    if options.continuation && rms(&r) > MATCHED && !cuts.is_empty() {
        direct_rms = Some(rms(&r));
        let before = problem.evaluations;
        let (x, band_iterations, evaluated) = continuation::approach(&problem, options, &cuts, x0);
        let mut stage = Stage {
            bands: cuts.len() + 1,
            iterations: band_iterations,
            evaluations: evaluated,
            stop: Stop::NoProgress,
        };
        if let Some(out) = lm::minimize(x, options.tolerances, &mut |x, e| problem.at(x, kind, e)) {
            let v = problem.params(&out.x);
            let (rc, jc) = problem.owned(&v)?;
            (stage.iterations, stage.stop) = (stage.iterations + out.iterations, out.stop);
            // Kept only when it found another minimum, not the same one more closely.
            if rc.norm() < (1.0 - SAME_MINIMUM) * r.norm() {
                (values, r, j, stop, bands) = (v, rc, jc, out.stop, cuts.len() + 1);
                x_end = out.x;
            }
        }
        stage.evaluations += problem.evaluations - before;
        continued = Some(stage);
    }
    // What became non-identifiable during the fit is reported with the result, not
    // refused after the work.
    let fitted_p: Vec<f64> = free_idx.iter().map(|&k| values[k]).collect();
    let (unused, groups) = statistics::unidentified(&j, &fitted_p);
    let mut lost: Vec<usize> = unused.clone();
    lost.extend(groups.iter().flatten().filter(|&&i| !unused.contains(&i)));
    lost.sort_unstable();
    lost.dedup();
    let responses = problem.responses(&values)?;
    let mut result = report(
        model,
        free_idx,
        start,
        values,
        (maps, &x_end, &lost),
        &r,
        &j,
        data,
        &responses,
        &problem.weights,
        &direct_stage,
        continued.as_ref(),
        stop,
    )?;
    result.bands = bands;
    result.direct_rms = direct_rms;
    result.direct = direct_stage;
    result.continuation = continued;
    let judged: Vec<verdict::Judged> = (0..free_idx.len())
        .map(|i| verdict::Judged {
            name: &result.names[i],
            unit: &result.units[i],
            map: maps[i],
            start: result.start[i],
            fitted: result.fitted[i],
        })
        .collect();
    result.warnings = verdict::warnings(result.stop, &judged, &result.correlation);
    let name = |i: usize| result.names[i].clone();
    result.warnings.extend(verdict::unidentified(
        &unused.into_iter().map(name).collect::<Vec<_>>(),
        &groups
            .into_iter()
            .map(|g| g.into_iter().map(name).collect())
            .collect::<Vec<_>>(),
    ));
    if rms(&r) > MATCHED {
        result.warnings.extend(systematic(data, &result.sets));
    }
    result.converged = !result.warnings.iter().any(|w| w.finding.unconverged());
    Ok(result)
}

/// The warnings of the data sets whose residuals run in too few runs of one sign for noise
/// (points of weight 0 left out), modulus and phase apart.
fn systematic(data: &[DataSet], sets: &[SetResidual]) -> Vec<verdict::Warning> {
    let mut out = Vec::new();
    for (set, fitted) in data.iter().zip(sets) {
        let kept =
            || (set.measured.points.iter().enumerate()).filter(|(_, p)| p.weight != Some(0.0));
        let path = set.measured.path.display().to_string();
        let modulus = kept().map(|(i, p)| fitted.modulus[i] - p.modulus);
        if let Some((count, mean, true)) = verdict::runs(modulus) {
            out.push(verdict::systematic(&path, "modulus", count, mean));
        }
        if set.measured.has_phase() {
            let phase = kept().map(|(i, p)| {
                let d = fitted.phase_deg[i] - p.phase_deg.unwrap_or(0.0);
                (d + 180.0).rem_euclid(360.0) - 180.0
            });
            if let Some((count, mean, true)) = verdict::runs(phase) {
                out.push(verdict::systematic(&path, "phase", count, mean));
            }
        }
    }
    out
}

/// The relative difference of the residuals' norms below which two fits found the same
/// minimum.
const SAME_MINIMUM: f64 = 1e-3;

/// The r.m.s. of the weighted residuals below which a fit matches its data and no other
/// start is tried.
const MATCHED: f64 = 1e-6;

fn maps(
    model: &FileModel,
    start: &[f64],
    free: &[usize],
    bounds: &[(impl AsRef<str>, Bounds)],
) -> Result<Vec<Map>, FitError> {
    let named = parameter_indices(
        model,
        &bounds.iter().map(|b| b.0.as_ref()).collect::<Vec<_>>(),
    )?;
    for (i, &j) in named.iter().enumerate() {
        let name = &model.parameters()[j].name;
        if named[..i].contains(&j) {
            return Err(FitError::Repeated {
                name: name.to_string(),
                what: "bounds",
            });
        }
        if !free.contains(&j) {
            return Err(FitError::BoundsNotFree {
                name: name.to_string(),
                free: free
                    .iter()
                    .map(|&k| model.parameters()[k].name.to_string())
                    .collect(),
            });
        }
        let b = bounds[i].1;
        let finite = |v: Option<f64>| v.is_none_or(f64::is_finite);
        let empty = matches!((b.lo, b.hi), (Some(lo), Some(hi)) if lo >= hi);
        if !finite(b.lo) || !finite(b.hi) || empty {
            return Err(FitError::EmptyBounds {
                name: name.to_string(),
                bounds: b,
            });
        }
    }
    free.iter()
        .map(|&j| {
            let p = &model.parameters()[j];
            let b = named
                .iter()
                .position(|&k| k == j)
                .map_or_else(Bounds::default, |i| bounds[i].1);
            let map = Map::new(b, p.positive);
            map.inverse(start[j])
                .map(|_| map)
                .ok_or_else(|| FitError::OutsideBounds {
                    name: p.name.clone(),
                    value: start[j],
                    lo: b
                        .lo
                        .unwrap_or(if p.positive { 0.0 } else { f64::NEG_INFINITY }),
                    hi: b.hi.unwrap_or(f64::INFINITY),
                })
        })
        .collect()
}

fn identifiable(
    model: &FileModel,
    free: &[usize],
    j: &DMatrix<f64>,
    values: &[f64],
) -> Result<(), FitError> {
    let p: Vec<f64> = free.iter().map(|&k| values[k]).collect();
    let (unused, groups) = statistics::unidentified(j, &p);
    if unused.is_empty() && groups.is_empty() {
        return Ok(());
    }
    let name = |i: usize| model.parameters()[free[i]].name.clone();
    Err(FitError::NotIdentifiable {
        unused: unused.into_iter().map(name).collect(),
        groups: groups
            .into_iter()
            .map(|g| g.into_iter().map(name).collect())
            .collect(),
    })
}
