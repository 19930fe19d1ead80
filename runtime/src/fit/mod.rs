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
//! ([`FitResult::bands`] > 1). It brings a model whose resonances start on the wrong side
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
//! 1e-6 or 1e6 times its start), did not converge ([`FitResult::converged`]); that and two
//! parameters correlated above 0.999 are [`FitResult::warnings`], naming the parameters.
//! Parameters the data cannot determine at the start (no effect on the residuals, or
//! groups that act only together, such as two that enter as a product) are an error naming
//! them, never numbers; those that become so during the fit are a warning with the result,
//! their standard errors unbounded.
//!
//! ```
//! use humanvib::fit::{fit, DataSet, FitOptions};
//! use humanvib::measured::{MeasuredPoint, MeasuredSet, Quantity as Measured};
//! use humanvib::response::{Axis, Excitation, Quantity};
//!
//! let text = "pub model S { parameters { m = 50 kg; k = 40 kN/m; c = 800 N*s/m; }
//!     coordinates { z } supports { seat } bodies { body: point(m) at (0 m, z); }
//!     springs { k: body.z - seat.z; } dampers { c: body.z - seat.z; } }";
//! let model = &humanvib::model_file::load_text("s.hvm", text).unwrap()[0];
//! // The apparent mass m (k + iωc) / (k - ω²m + iωc) of k = 50 kN/m, c = 1 kN*s/m.
//! let (m, k, c) = (50.0, 50e3, 1e3);
//! let points = (1..=40).map(|i| {
//!     let w = std::f64::consts::TAU * 0.5 * i as f64;
//!     let h = humanvib::nalgebra::Complex::new(k, w * c) * m
//!         / humanvib::nalgebra::Complex::new(k - w * w * m, w * c);
//!     MeasuredPoint { frequency_hz: 0.5 * i as f64, modulus: h.norm(),
//!         phase_deg: Some(h.arg().to_degrees()), sd: None, weight: None, sd_phase_deg: None }
//! }).collect();
//! let data = DataSet {
//!     measured: MeasuredSet { path: "am.csv".into(), quantity: Measured::ApparentMass, points, comments: vec![] },
//!     input: Excitation::new(["seat"], Axis::Z),
//!     quantity: Quantity::ApparentMass,
//! };
//! let result = fit(model, &["k", "c"], &[], &[data], &FitOptions::default())?;
//! assert!((result.fitted[0] - k).abs() < 1e-8 * k);
//! assert!((result.fitted[1] - c).abs() < 1e-8 * c);
//! # Ok::<(), humanvib::fit::FitError>(())
//! ```

mod continuation;
mod lm;
mod statistics;
mod transform;
mod verdict;

pub use lm::{Stop, Tolerances};
pub use statistics::t975;
pub use transform::Bounds;
pub use verdict::{CORRELATED, Finding, RUN_OFF, Warning};

use crate::ModelError;
use crate::measured::{MeasuredSet, Quantity as Measured};
use crate::model_file::FileModel;
use crate::response::phase_degrees;
use crate::response::{Excitation, Quantity};
use crate::sensitivity::{Linearized, SensitivityError, Sweeps, parameter_indices, response_into};
use lm::Evaluation;
use nalgebra::{Complex, DMatrix, DVector};
use transform::Map;

/// One measured data set and what it measures.
#[derive(Clone, Debug)]
pub struct DataSet {
    /// The measurements.
    pub measured: MeasuredSet,
    /// The support motion they were made under.
    pub input: Excitation,
    /// The quantity (its output, for a transmissibility).
    pub quantity: Quantity,
}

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

/// The residual summary of one data set at the optimum.
#[derive(Clone, Debug, PartialEq)]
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
pub struct FitResult {
    /// The free parameters' names.
    pub names: Vec<&'static str>,
    /// Their SI units.
    pub units: Vec<&'static str>,
    /// Their starting values.
    pub start: Vec<f64>,
    /// Their fitted values.
    pub fitted: Vec<f64>,
    /// Every parameter's value after the fit (the free ones fitted), in declaration order.
    pub values: Vec<f64>,
    /// Their standard errors.
    pub standard_errors: Vec<f64>,
    /// Their 95 % intervals (low, high), symmetric in the variable each is fitted in and
    /// mapped back (see the [module](self)).
    pub intervals: Vec<(f64, f64)>,
    /// Their correlation matrix.
    pub correlation: DMatrix<f64>,
    /// The residuals' mean square `s²` the covariance is scaled by (1 with standard
    /// deviations).
    pub residual_variance: f64,
    /// The number of residuals and the degrees of freedom `m - n`.
    pub residuals: usize,
    /// `m - n`.
    pub degrees_of_freedom: usize,
    /// Per data set.
    pub sets: Vec<SetResidual>,
    /// Optimizer iterations (accepted and rejected steps) in all: [`FitResult::direct`]'s
    /// and [`FitResult::continuation`]'s.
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
    /// parameter ran off or ended at a bound ([`Finding::unconverged`]).
    pub converged: bool,
}

/// One stage of a fit: the direct fit over all the data (at most
/// [`Tolerances::max_iterations`] iterations), or the frequency continuation (each band
/// below the full one at most 20, then all the data at most
/// [`Tolerances::max_iterations`]).
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// Why a fit could not be done.
#[derive(Clone, Debug, thiserror::Error)]
pub enum FitError {
    /// An unknown parameter or a model that cannot be evaluated.
    #[error(transparent)]
    Sensitivity(#[from] SensitivityError),
    /// The model cannot be linearized at the starting values.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// No parameter to fit, or one named twice.
    #[error("{0}")]
    Parameters(String),
    /// A data set whose unit says another quantity than it is fitted as.
    #[error("`{path}` holds {found} (its modulus column's unit), but it is fitted as {expected}")]
    QuantityMismatch {
        /// The data's file.
        path: String,
        /// What its unit says.
        found: Measured,
        /// What it is fitted as.
        expected: &'static str,
    },
    /// A starting value outside its bounds, or bounds that are empty.
    #[error(
        "parameter `{name}` starts at {value}, which is not strictly inside its bounds {lo}..{hi}"
    )]
    OutsideBounds {
        /// The parameter.
        name: &'static str,
        /// Its starting value.
        value: f64,
        /// Its lower bound (or -inf, 0 for a positive parameter).
        lo: f64,
        /// Its upper bound (or inf).
        hi: f64,
    },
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
        unused: Vec<&'static str>,
        /// Groups of parameters that act only together.
        groups: Vec<Vec<&'static str>>,
    },
}

fn not_identifiable(unused: &[&str], groups: &[Vec<&str>]) -> String {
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

/// The weights of one data set's points.
struct Weights {
    /// Multiplies the modulus residual: one over its scale (0 for a point of weight 0).
    inverse_scale: Vec<f64>,
    /// `e^{-iφ}` of each measured phase `φ`, so that the phase residual is
    /// `arg(v e^{-iφ})`, already in `(-π, π]` (1 without a phase).
    unwound: Vec<Complex<f64>>,
    /// Multiplies the phase residual (`√w · W`), 0 when there is no phase.
    phase: Vec<f64>,
    /// Whether every residual has a standard deviation: every point's modulus, and its
    /// phase when the set has phases.
    sd: bool,
}

fn weights(set: &MeasuredSet, phase_weight: f64) -> Weights {
    let top = set.points.iter().map(|p| p.modulus).fold(0.0, f64::max);
    let has_phase = set.has_phase();
    let n = set.points.len();
    let mut w = Weights {
        inverse_scale: Vec::with_capacity(n),
        unwound: Vec::with_capacity(n),
        phase: Vec::with_capacity(n),
        sd: set
            .points
            .iter()
            .all(|p| p.sd.is_some() && (!has_phase || p.sd_phase_deg.is_some())),
    };
    for p in &set.points {
        let root = p.weight.unwrap_or(1.0).sqrt();
        let scale = match p.sd {
            Some(sd) => sd,
            None if root == 0.0 => f64::INFINITY,
            None => p.modulus.max(1e-3 * top).max(1e-300) / root,
        };
        w.inverse_scale.push(1.0 / scale);
        let phase = p.phase_deg.filter(|_| has_phase).unwrap_or(0.0);
        w.unwound
            .push(Complex::from_polar(1.0, -phase.to_radians()));
        // In standard deviations when the phase has one, else weighted as the modulus.
        w.phase.push(match p.sd_phase_deg {
            _ if !has_phase => 0.0,
            Some(sd) => 1.0 / sd.to_radians(),
            None => phase_weight * root,
        });
    }
    w
}

/// The number of residuals of `data`: one per point, two with a phase.
fn residual_count(data: &[DataSet]) -> usize {
    data.iter()
        .map(|s| s.measured.points.len() * if s.measured.has_phase() { 2 } else { 1 })
        .sum()
}

/// One evaluation of a [`Problem`]; its storage is reused by the next.
struct Evaluated {
    /// The parameter values (empty before the first, or after a failed one).
    values: Vec<f64>,
    /// The residuals and their Jacobian in the parameters (not in x; no columns without
    /// the exact Jacobian).
    at: Evaluation,
    /// The model's response and its derivatives, per data set.
    sweeps: Vec<Sweeps>,
    /// A data set's factors from a response's derivative to its rows' (modulus, phase).
    factors: Vec<(f64, f64)>,
}

impl Evaluated {
    fn empty(sets: usize) -> Evaluated {
        Evaluated {
            values: Vec::new(),
            at: Evaluation::empty(),
            sweeps: (0..sets).map(|_| Sweeps::default()).collect(),
            factors: Vec::new(),
        }
    }
}

/// The slot of [`Problem::slots`] a forward difference's evaluations use.
const SCRATCH: usize = 2;

/// The model and data of a fit, evaluated at the optimizer's variables.
struct Problem<'a> {
    model: &'a FileModel,
    values: Vec<f64>,
    free: Vec<usize>,
    maps: Vec<Map>,
    data: &'a [DataSet],
    phase_weight: f64,
    weights: Vec<Weights>,
    /// Each data set's frequencies, Hz.
    frequencies: Vec<Vec<f64>>,
    evaluations: usize,
    /// The last two exact evaluations, the newer at `newest`, and the forward
    /// differences' at [`SCRATCH`]. Two are kept because the optimizer's first point is
    /// the start, evaluated before, and the point it ends at (the last evaluated, or the
    /// one before when the last step was rejected) is evaluated again for the report.
    slots: [Evaluated; 3],
    newest: usize,
    /// The optimizer's variables at the start, whose values are `values`.
    start: Option<DVector<f64>>,
}

impl<'a> Problem<'a> {
    fn new(
        model: &'a FileModel,
        values: &[f64],
        free: &[usize],
        maps: &[Map],
        data: &'a [DataSet],
        phase_weight: f64,
    ) -> Self {
        Problem {
            model,
            values: values.to_vec(),
            free: free.to_vec(),
            maps: maps.to_vec(),
            data,
            phase_weight,
            weights: data
                .iter()
                .map(|d| weights(&d.measured, phase_weight))
                .collect(),
            frequencies: data
                .iter()
                .map(|d| d.measured.points.iter().map(|p| p.frequency_hz).collect())
                .collect(),
            evaluations: 0,
            slots: [0, 1, 2].map(|_| Evaluated::empty(data.len())),
            newest: 0,
            start: None,
        }
    }

    /// The same fit on other data (a band of the frequency continuation), from the same
    /// values.
    fn on<'b>(&self, data: &'b [DataSet]) -> Problem<'b>
    where
        'a: 'b,
    {
        Problem::new(
            self.model,
            &self.values,
            &self.free,
            &self.maps,
            data,
            self.phase_weight,
        )
    }

    fn params(&self, x: &DVector<f64>) -> Vec<f64> {
        // The optimizer's start is the user's start exactly, not its round trip through
        // the maps.
        if self.start.as_ref() == Some(x) {
            return self.values.clone();
        }
        let mut v = self.values.clone();
        for (i, &j) in self.free.iter().enumerate() {
            v[j] = self.maps[i].value(x[i]);
        }
        v
    }

    /// Evaluates the residuals at `values`, and their Jacobian in the parameters (not in
    /// x) when `jacobian`, and gives the slot that holds them.
    fn residuals(&mut self, values: &[f64], jacobian: bool) -> Result<usize, SensitivityError> {
        if jacobian && let Some(k) = (0..2).find(|&k| self.slots[k].values == values) {
            return Ok(k);
        }
        self.evaluations += 1;
        // Over the older of the two kept; it becomes the newer once it holds an evaluation.
        let k = if jacobian { 1 - self.newest } else { SCRATCH };
        let params = if jacobian { &self.free[..] } else { &[] };
        let slot = &mut self.slots[k];
        slot.values.clear();
        evaluate(
            self.model,
            values,
            params,
            self.data,
            &self.weights,
            &self.frequencies,
            slot,
        )?;
        slot.values.extend_from_slice(values);
        if jacobian {
            self.newest = k;
        }
        Ok(k)
    }

    /// The model's responses at `values`, per data set: kept from the evaluation there.
    fn responses(&mut self, values: &[f64]) -> Result<Vec<Vec<Complex<f64>>>, SensitivityError> {
        let k = self.residuals(values, true)?;
        Ok(self.slots[k]
            .sweeps
            .iter()
            .map(|s| s.values.clone())
            .collect())
    }

    /// The residuals and their Jacobian at `values`, copied out.
    fn owned(&mut self, values: &[f64]) -> Result<(DVector<f64>, DMatrix<f64>), SensitivityError> {
        let e = &self.slots[self.residuals(values, true)?];
        Ok((e.at.r.clone(), e.at.j.clone()))
    }

    /// Writes the residuals and the Jacobian in x at `x` into `out`; `false` where the
    /// model cannot be evaluated.
    fn at(&mut self, x: &DVector<f64>, kind: Jacobian, out: &mut Evaluation) -> bool {
        let values = self.params(x);
        if values.iter().any(|v| !v.is_finite()) {
            return false;
        }
        let exact = kind == Jacobian::Exact;
        let Ok(k) = self.residuals(&values, exact) else {
            return false;
        };
        let rows = self.slots[k].at.r.len();
        out.size(rows, self.free.len());
        out.r.copy_from(&self.slots[k].at.r);
        // By columns, as slices: nalgebra's column iterators are strided.
        let columns = out.j.as_mut_slice().chunks_exact_mut(rows.max(1));
        if exact {
            let jacobian = self.slots[k].at.j.as_slice().chunks_exact(rows.max(1));
            for (c, (o, d)) in columns.zip(jacobian).enumerate() {
                let s = self.maps[c].slope(x[c]);
                o.iter_mut().zip(d).for_each(|(o, d)| *o = d * s);
            }
            return true;
        }
        for (c, o) in columns.enumerate() {
            let h = f64::EPSILON.sqrt() * x[c].abs().max(1.0);
            let mut xh = x.clone();
            xh[c] += h;
            if self.residuals(&self.params(&xh), false).is_err() {
                return false;
            }
            let rh = self.slots[SCRATCH].at.r.as_slice();
            for ((o, a), b) in o.iter_mut().zip(rh).zip(out.r.as_slice()) {
                *o = (a - b) / h;
            }
        }
        true
    }
}

/// Evaluates the residuals of `data` (weighted as `weights`, at the data sets'
/// `frequencies`) at `values`, and their Jacobian in the parameters `params`, into `out`
/// (its storage reused).
fn evaluate(
    model: &FileModel,
    values: &[f64],
    params: &[usize],
    data: &[DataSet],
    weights: &[Weights],
    frequencies: &[Vec<f64>],
    out: &mut Evaluated,
) -> Result<(), SensitivityError> {
    let lin = Linearized::for_fit(model, values, params)?;
    out.at.size(residual_count(data), params.len());
    let (r, j, factors) = (&mut out.at.r, &mut out.at.j, &mut out.factors);
    let mut row = 0;
    for (((set, w), f), s) in data
        .iter()
        .zip(weights)
        .zip(frequencies)
        .zip(&mut out.sweeps)
    {
        response_into(&lin, &set.input, &set.quantity, f, s)?;
        let (nf, first) = (f.len(), row);
        let phases = set.measured.has_phase();
        // The residuals, and each point's factors from `dv` to the rows' derivatives.
        factors.clear();
        for (i, p) in set.measured.points.iter().enumerate() {
            let h = s.values[i];
            // Not `norm()`'s overflow-safe hypot: a response's square is far from the
            // floating-point range's ends.
            let square = h.norm_sqr();
            let (modulus, inverse) = (square.sqrt(), 1.0 / square);
            let (scale, phase) = (w.inverse_scale[i], w.phase[i]);
            r[row] = (modulus - p.modulus) * scale;
            if phases {
                // musl's atan2 (the `libm` crate): within an ulp, as the system's, in
                // two thirds of its instructions.
                let z = h * w.unwound[i];
                r[row + 1] = phase * libm::atan2(z.im, z.re);
            }
            // `d|v| = Re(v̄ dv) / |v|`, `d arg v = Im(v̄ dv) / |v|²`, scaled; one division,
            // beside the square root rather than after it.
            factors.push((scale * modulus * inverse, phase * inverse));
            row += if phases { 2 } else { 1 };
        }
        // The Jacobian column by column, as slices (no index arithmetic per entry).
        let height = j.nrows();
        for c in 0..params.len() {
            let column = &mut j.as_mut_slice()[c * height + first..c * height + row];
            let terms = s.derivatives[c * nf..(c + 1) * nf]
                .iter()
                .zip(&s.values)
                .zip(factors.iter());
            if phases {
                for (o, ((dv, h), (m, a))) in column.chunks_exact_mut(2).zip(terms) {
                    let w = h.conj() * dv;
                    (o[0], o[1]) = (w.re * m, w.im * a);
                }
            } else {
                for (o, ((dv, h), (m, _))) in column.iter_mut().zip(terms) {
                    *o = (h.conj() * dv).re * m;
                }
            }
        }
    }
    Ok(())
}

/// Fits the parameters `free` of `model` to `data`, from the model's written values;
/// `bounds` as `(name, bounds)`. See the [module](self).
pub fn fit<S: AsRef<str>>(
    model: &FileModel,
    free: &[S],
    bounds: &[(S, Bounds)],
    data: &[DataSet],
    options: &FitOptions,
) -> Result<FitResult, FitError> {
    let start: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    fit_from(model, &start, free, bounds, data, options)
}

/// [`fit`] from the parameter values `start` (SI, every parameter in declaration order).
pub fn fit_from<S: AsRef<str>>(
    model: &FileModel,
    start: &[f64],
    free: &[S],
    bounds: &[(S, Bounds)],
    data: &[DataSet],
    options: &FitOptions,
) -> Result<FitResult, FitError> {
    let free_idx = parameter_indices(model, free)?;
    if free_idx.is_empty() {
        return Err(FitError::Parameters("no parameter to fit".into()));
    }
    for (i, j) in free_idx.iter().enumerate() {
        if free_idx[..i].contains(j) {
            return Err(FitError::Parameters(format!(
                "parameter `{}` is named twice",
                model.parameters()[*j].name
            )));
        }
    }
    for set in data {
        let expected = match set.quantity {
            Quantity::ApparentMass => Measured::ApparentMass,
            Quantity::Impedance => Measured::Impedance,
            _ => Measured::Transmissibility,
        };
        if set.measured.quantity != expected {
            return Err(FitError::QuantityMismatch {
                path: set.measured.path.display().to_string(),
                found: set.measured.quantity,
                expected: set.quantity.name(),
            });
        }
    }
    let maps = maps(model, start, &free_idx, bounds)?;
    let mut problem = Problem::new(model, start, &free_idx, &maps, data, options.phase_weight);
    let x0 = DVector::from_iterator(
        free_idx.len(),
        free_idx
            .iter()
            .zip(&maps)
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
    identifiable(model, &free_idx, &first.j, start)?;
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
        &free_idx,
        start,
        values,
        (&maps, &x_end, &lost),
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
            name: result.names[i],
            unit: result.units[i],
            map: maps[i],
            start: result.start[i],
            fitted: result.fitted[i],
        })
        .collect();
    result.warnings = verdict::warnings(result.stop, &judged, &result.correlation);
    let name = |i: usize| result.names[i];
    result.warnings.extend(verdict::unidentified(
        &unused.into_iter().map(name).collect::<Vec<_>>(),
        &groups
            .into_iter()
            .map(|g| g.into_iter().map(name).collect())
            .collect::<Vec<_>>(),
    ));
    result.converged = !result.warnings.iter().any(|w| w.finding.unconverged());
    Ok(result)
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
                .ok_or(FitError::OutsideBounds {
                    name: p.name,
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
    let name = |i: usize| model.parameters()[free[i]].name;
    Err(FitError::NotIdentifiable {
        unused: unused.into_iter().map(name).collect(),
        groups: groups
            .into_iter()
            .map(|g| g.into_iter().map(name).collect())
            .collect(),
    })
}

#[allow(clippy::too_many_arguments)]
fn report(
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
) -> Result<FitResult, FitError> {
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
    .ok_or_else(|| FitError::Parameters("the fitted parameters' covariance is singular".into()))?;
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
    Ok(FitResult {
        names: free.iter().map(|&k| model.parameters()[k].name).collect(),
        units: free.iter().map(|&k| model.parameters()[k].unit).collect(),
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

#[cfg(test)]
mod chain_tests;
#[cfg(test)]
mod tests;
