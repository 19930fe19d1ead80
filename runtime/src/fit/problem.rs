//! The model and data of a fit, evaluated at the optimizer's variables: the residuals'
//! weights, and the residuals and their Jacobian at a point.

use super::DataSet;
use super::Jacobian;
use super::lm::Evaluation;
use super::transform::Map;
use crate::measured::MeasuredSet;
use crate::model_file::FileModel;
use crate::sensitivity::{Linearized, SensitivityError, Sweeps, response_into};
use nalgebra::{Complex, DMatrix, DVector};

/// The weights of one data set's points.
pub(super) struct Weights {
    /// Multiplies the modulus residual: one over its scale (0 for a point of weight 0).
    inverse_scale: Vec<f64>,
    /// `e^{-iφ}` of each measured phase `φ`, so that the phase residual is
    /// `arg(v e^{-iφ})`, already in `(-π, π]` (1 without a phase).
    unwound: Vec<Complex<f64>>,
    /// Multiplies the phase residual (`√w · W`), 0 when there is no phase.
    phase: Vec<f64>,
    /// Whether every residual has a standard deviation: every point's modulus, and its
    /// phase when the set has phases.
    pub(super) sd: bool,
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
pub(super) fn residual_count(data: &[DataSet]) -> usize {
    data.iter()
        .map(|s| s.measured.points.len() * if s.measured.has_phase() { 2 } else { 1 })
        .sum()
}

/// One evaluation of a [`Problem`]; its storage is reused by the next.
pub(super) struct Evaluated {
    /// The parameter values (empty before the first, or after a failed one).
    values: Vec<f64>,
    /// The residuals and their Jacobian in the parameters (not in x; no columns without
    /// the exact Jacobian).
    pub(super) at: Evaluation,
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
pub(super) struct Problem<'a> {
    model: &'a FileModel,
    values: Vec<f64>,
    free: Vec<usize>,
    maps: Vec<Map>,
    pub(super) data: &'a [DataSet],
    phase_weight: f64,
    pub(super) weights: Vec<Weights>,
    /// Each data set's frequencies, Hz.
    frequencies: Vec<Vec<f64>>,
    pub(super) evaluations: usize,
    /// The last two exact evaluations, the newer at `newest`, and the forward
    /// differences' at [`SCRATCH`]. Two are kept because the optimizer's first point is
    /// the start, evaluated before, and the point it ends at (the last evaluated, or the
    /// one before when the last step was rejected) is evaluated again for the report.
    pub(super) slots: [Evaluated; 3],
    newest: usize,
    /// The optimizer's variables at the start, whose values are `values`.
    pub(super) start: Option<DVector<f64>>,
}

impl<'a> Problem<'a> {
    pub(super) fn new(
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
    pub(super) fn on<'b>(&self, data: &'b [DataSet]) -> Problem<'b>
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

    pub(super) fn params(&self, x: &DVector<f64>) -> Vec<f64> {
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
    pub(super) fn residuals(
        &mut self,
        values: &[f64],
        jacobian: bool,
    ) -> Result<usize, SensitivityError> {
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
    pub(super) fn responses(
        &mut self,
        values: &[f64],
    ) -> Result<Vec<Vec<Complex<f64>>>, SensitivityError> {
        let k = self.residuals(values, true)?;
        Ok(self.slots[k]
            .sweeps
            .iter()
            .map(|s| s.values.clone())
            .collect())
    }

    /// The residuals and their Jacobian at `values`, copied out.
    pub(super) fn owned(
        &mut self,
        values: &[f64],
    ) -> Result<(DVector<f64>, DMatrix<f64>), SensitivityError> {
        let e = &self.slots[self.residuals(values, true)?];
        Ok((e.at.r.clone(), e.at.j.clone()))
    }

    /// Writes the residuals and the Jacobian in x at `x` into `out`; `false` where the
    /// model cannot be evaluated.
    pub(super) fn at(&mut self, x: &DVector<f64>, kind: Jacobian, out: &mut Evaluation) -> bool {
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
