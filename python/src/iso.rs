//! ISO 2631-1 from Python: `humanvib.weighting(name, frequencies_hz)` (the gains of
//! `humanvib weighting`), `humanvib.evaluate(...)` (the evaluation of `humanvib time
//! --weighting`: a_w, MTVV, VDV, peak, crest factor, comfort reactions) and
//! `humanvib.comfort_reactions(a_w)`.

use humanvib::iso2631::{Weighting, WeightingError, comfort_reactions as reactions_of};
use nalgebra::Complex;
use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::complex_vector;

/// The weighting `name` (`Wk`, `wk` or `k`), refused in the words of the CLI's argument.
pub fn weighting_named(name: &str) -> PyResult<Weighting> {
    name.parse::<Weighting>().map_err(|_| {
        PyValueError::new_err(format!(
            "weighting: `{name}`: expected one of Wk, Wd, Wc, We, Wj, Wf"
        ))
    })
}

/// A weighting's or an evaluation's refusal, as the CLI words it.
pub fn weighting_error(e: WeightingError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The gain of the ISO 2631-1 frequency weighting `name` (`Wk`, `Wd`, `Wc`, `We`, `Wj` or
/// `Wf`) at each of `frequencies_hz` (each finite and >= 0): one complex value per
/// frequency, whose modulus and phase are `humanvib weighting NAME --json`'s `magnitude`
/// and `phase_deg`.
///
/// >>> import numpy as np
/// >>> h = humanvib.weighting("Wk", [1.0, 6.3])
/// >>> np.round(np.abs(h), 3)
/// array([0.482, 1.054])
#[pyfunction]
pub fn weighting<'py>(
    py: Python<'py>,
    name: &str,
    frequencies_hz: PyArrayLike1<'py, f64, AllowTypeChange>,
) -> PyResult<Bound<'py, PyArray1<Complex<f64>>>> {
    let w = weighting_named(name)?;
    let gains = frequencies_hz
        .as_slice()?
        .iter()
        .map(|&f| {
            if f.is_finite() && f >= 0.0 {
                w.gain(f).map_err(weighting_error)
            } else {
                Err(PyValueError::new_err(format!(
                    "frequencies must be positive (or 0 Hz), not {f} Hz"
                )))
            }
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(complex_vector(py, gains))
}

/// The ISO 2631-1 evaluation of a weighted acceleration history (the `evaluation` of
/// `humanvib time --weighting W --json`, whose keys the attributes keep).
///
/// >>> import numpy as np
/// >>> t = np.arange(0, 10.0005, 1e-3)
/// >>> e = humanvib.evaluate(np.sin(2 * np.pi * 6.3 * t), 1e-3, "Wk")
/// >>> e.comfort_reactions
/// ['fairly uncomfortable']
#[pyclass(frozen, module = "humanvib")]
pub struct Evaluation {
    /// The weighting applied, e.g. `Wk`.
    #[pyo3(get)]
    weighting: &'static str,
    /// The history's duration `(N - 1) dt`, s.
    #[pyo3(get)]
    duration_s: f64,
    /// The weighted r.m.s. acceleration a_w, m/s^2.
    #[pyo3(get)]
    a_w_m_s2: f64,
    /// The maximum transient vibration value (running r.m.s. over 1 s), m/s^2.
    #[pyo3(get)]
    mtvv_m_s2: f64,
    /// The vibration dose value, m/s^1.75.
    #[pyo3(get)]
    vdv_m_s175: f64,
    /// The largest weighted acceleration's magnitude, m/s^2.
    #[pyo3(get)]
    peak_m_s2: f64,
    /// `peak_m_s2 / a_w_m_s2` (0 for a still history).
    #[pyo3(get)]
    crest_factor: f64,
    /// The comfort reactions of ISO 2631-1 Annex C whose ranges hold a_w (they overlap).
    #[pyo3(get)]
    comfort_reactions: Vec<&'static str>,
}

#[pymethods]
impl Evaluation {
    fn __repr__(&self) -> String {
        format!(
            "<humanvib.Evaluation {}: a_w {} m/s^2, MTVV {} m/s^2, VDV {} m/s^1.75>",
            self.weighting, self.a_w_m_s2, self.mtvv_m_s2, self.vdv_m_s175
        )
    }
}

/// `history` (m/s^2, step `time_step` s) weighted with `w` and evaluated, as `humanvib
/// time --weighting` evaluates the output's acceleration.
pub fn evaluation(w: Weighting, history: &[f64], time_step: f64) -> PyResult<Evaluation> {
    let humanvib::iso2631::Evaluation {
        weighting,
        duration,
        a_w,
        mtvv,
        vdv,
        peak,
        crest_factor,
    } = humanvib::iso2631::evaluate(w, history, time_step).map_err(weighting_error)?;
    let reactions = reactions_of(a_w).map_err(weighting_error)?;
    let comfort_reactions = reactions.into_iter().map(|r| r.description()).collect();
    Ok(Evaluation {
        weighting: weighting.name(),
        duration_s: duration,
        a_w_m_s2: a_w,
        mtvv_m_s2: mtvv,
        vdv_m_s175: vdv,
        peak_m_s2: peak,
        crest_factor,
        comfort_reactions,
    })
}

/// The ISO 2631-1 evaluation of the acceleration history `acceleration_m_s2`, sampled
/// every `time_step_s` seconds (at least two samples), weighted with `weighting`: a_w,
/// MTVV, VDV, peak, crest factor and comfort reactions, as `humanvib time --weighting`
/// evaluates an output.
///
/// >>> import numpy as np
/// >>> t = np.arange(0, 2.0005, 5e-4)
/// >>> humanvib.evaluate(0.1 * np.sin(2 * np.pi * 4 * t), 5e-4, "Wd").weighting
/// 'Wd'
#[pyfunction]
#[pyo3(signature = (acceleration_m_s2, time_step_s, weighting="Wk"))]
pub fn evaluate(
    py: Python<'_>,
    acceleration_m_s2: PyArrayLike1<'_, f64, AllowTypeChange>,
    time_step_s: f64,
    weighting: &str,
) -> PyResult<Evaluation> {
    let w = weighting_named(weighting)?;
    let history = acceleration_m_s2.as_slice()?.to_vec();
    if let Some(i) = history.iter().position(|a| !a.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "acceleration_m_s2[{i}] is {}: the history must be finite",
            history[i]
        )));
    }
    py.detach(|| evaluation(w, &history, time_step_s))
}

/// The comfort reactions of ISO 2631-1 Annex C whose ranges hold the weighted r.m.s.
/// acceleration `a_w_m_s2` (finite, >= 0); the ranges overlap, so there may be two.
///
/// >>> humanvib.comfort_reactions(0.55)
/// ['a little uncomfortable', 'fairly uncomfortable']
#[pyfunction]
pub fn comfort_reactions(a_w_m_s2: f64) -> PyResult<Vec<&'static str>> {
    let reactions = reactions_of(a_w_m_s2).map_err(weighting_error)?;
    Ok(reactions.into_iter().map(|r| r.description()).collect())
}
