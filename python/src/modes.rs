//! `Model.modes()`: the undamped natural modes and the damped ones with the model's own
//! dampers, the numbers of `humanvib modes --json`.

use humanvib::damped_modes::damped_or_undamped;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::arrays::{columns, vector};
use crate::errors::modal_error;

/// A model's natural modes, in ascending order of undamped frequency (as `humanvib modes
/// --json`, whose keys the attributes keep).
///
/// >>> modes = humanvib.model("thesis-9dof").modes()
/// >>> modes.shapes.shape
/// (9, 9)
#[pyclass(frozen, module = "humanvib")]
pub struct Modes {
    frequencies_hz: Vec<f64>,
    /// Column j is mode j's shape, mass-normalized (`phi^T M phi = 1`).
    shapes: Vec<Vec<f64>>,
    unit_shapes: Vec<Vec<f64>>,
    damping_ratios: Vec<f64>,
    damped_frequencies_hz: Vec<f64>,
    decay_rates_per_s: Vec<Vec<f64>>,
    residuals: Vec<f64>,
    dof: usize,
}

/// The modes of `model`, solved without the GIL.
pub fn modes(py: Python<'_>, name: &str, system: &humanvib::LinearSystem) -> PyResult<Modes> {
    let solved = py.detach(|| {
        system.modes().map(|modes| {
            let damped = damped_or_undamped(system, &modes);
            (modes, damped)
        })
    });
    let (modes, damped) = solved.map_err(|e| modal_error(name, &e))?;
    Ok(Modes {
        frequencies_hz: modes.frequencies_hz(),
        shapes: modes
            .modes
            .iter()
            .map(|m| m.shape.as_slice().to_vec())
            .collect(),
        unit_shapes: modes
            .modes
            .iter()
            .map(|m| m.unit_shape.as_slice().to_vec())
            .collect(),
        damping_ratios: damped.iter().map(|m| m.damping_ratio).collect(),
        damped_frequencies_hz: damped.iter().map(|m| m.damped_frequency_hz).collect(),
        decay_rates_per_s: damped.into_iter().map(|m| m.decay_rates_per_s).collect(),
        residuals: modes.modes.iter().map(|m| m.residual).collect(),
        dof: system.dof(),
    })
}

impl Modes {
    /// `shapes` as a coordinates x modes array.
    fn as_columns<'py>(&self, py: Python<'py>, shapes: &[Vec<f64>]) -> Bound<'py, PyArray2<f64>> {
        let cols: Vec<&[f64]> = shapes.iter().map(Vec::as_slice).collect();
        columns(py, self.dof, &cols)
    }
}

#[pymethods]
impl Modes {
    /// The undamped natural frequencies, Hz, ascending.
    #[getter]
    fn frequencies_hz<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.frequencies_hz.clone())
    }

    /// The mode shapes as columns (coordinates x modes), mass-normalized:
    /// `shapes.T @ M @ shapes` is the identity.
    #[getter]
    fn shapes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.as_columns(py, &self.shapes)
    }

    /// The same shapes scaled so that each column's largest entry is exactly +1 (the
    /// JSON's `mode_shapes`).
    #[getter]
    fn unit_shapes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.as_columns(py, &self.unit_shapes)
    }

    /// Each mode's damping ratio with the model's own dampers (0 without dampers), above 1
    /// for an overdamped mode.
    #[getter]
    fn damping_ratios<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.damping_ratios.clone())
    }

    /// Each mode's damped natural frequency, Hz (the natural frequency without dampers, 0
    /// for an overdamped mode).
    #[getter]
    fn damped_frequencies_hz<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.damped_frequencies_hz.clone())
    }

    /// Each mode's decay rates, 1/s: one (`zeta w`) for an underdamped mode, two (the
    /// slower first) for an overdamped one, `[0]` without dampers.
    #[getter]
    fn decay_rates_per_s(&self) -> Vec<Vec<f64>> {
        self.decay_rates_per_s.clone()
    }

    /// Each mode's relative residual `|K phi - w^2 M phi| / max(|K phi|, w^2 |M phi|)`.
    #[getter]
    fn residuals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.residuals.clone())
    }

    fn __len__(&self) -> usize {
        self.frequencies_hz.len()
    }

    fn __repr__(&self) -> String {
        let f: Vec<String> = self
            .frequencies_hz
            .iter()
            .map(|f| format!("{f:.4}"))
            .collect();
        format!("<humanvib.Modes: {} Hz>", f.join(", "))
    }
}
