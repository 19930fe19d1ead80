//! `humanvib.FitResult`: what `humanvib.fit` returns, by the keys of `humanvib fit --json`,
//! with the fitted model and its model file.

use humanvib::fit::{FitReport, Stage};
use humanvib::model_file;
use humanvib::model_write::with_values;
use numpy::PyArray2;
use pyo3::exceptions::{PyOSError, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::arrays::{matrix, vector};
use crate::errors::{model_error, unsound};
use crate::model::Model;

/// What a data set was, beside its residuals.
struct SetInfo {
    path: String,
    quantity: &'static str,
    unit: &'static str,
    frequencies_hz: Vec<f64>,
    modulus: Vec<f64>,
    phase_deg: Option<Vec<f64>>,
}

/// A fit's result, by the keys of `humanvib fit --json`: `params` (each `name`, `unit`,
/// `start`, `value`, `standard_error`, `interval_95`), `correlation`, `data` (per set),
/// `residuals`, `degrees_of_freedom`, `residual_variance`, `iterations`, `evaluations`,
/// `stop`, `direct`, `continuation`, `bands`, `direct_rms`, `converged`, `warnings`;
/// `values`, `standard_errors` and `intervals_95` by name; `model`, the fitted model, and
/// `write(path)`, its model file. A value the data do not bound (a parameter no longer
/// identifiable) is None, as `null` in the JSON.
///
/// >>> r = humanvib.fit(humanvib.load("docs/calibration/seated-2dof.hvm"),
/// ...                  data=["docs/calibration/seated-am.csv"], input="seat",
/// ...                  free=["k1", "c1"], continuation=False)
/// >>> [p["name"] for p in r.params], r.correlation.shape
/// (['k1', 'c1'], (2, 2))
#[pyclass(frozen, module = "humanvib")]
pub struct FitResult {
    report: FitReport,
    sets: Vec<SetInfo>,
    model: Py<Model>,
    /// The number of residuals fitted.
    #[pyo3(get)]
    residuals: usize,
    /// Residuals minus free parameters.
    #[pyo3(get)]
    degrees_of_freedom: usize,
    /// The residuals' mean square the covariance is scaled by (1 in standard deviations).
    #[pyo3(get)]
    residual_variance: f64,
    /// Optimizer iterations, of both stages.
    #[pyo3(get)]
    iterations: usize,
    /// Model evaluations, of both stages.
    #[pyo3(get)]
    evaluations: usize,
    /// Why the reported fit stopped, in words.
    #[pyo3(get)]
    stop: String,
    /// 1 for the direct fit, more when frequency continuation found a lower minimum.
    #[pyo3(get)]
    bands: usize,
    /// The r.m.s. of the weighted residuals the direct fit stopped at, when continuation
    /// was tried after it.
    #[pyo3(get)]
    direct_rms: Option<f64>,
    /// Whether the reported fit converged.
    #[pyo3(get)]
    converged: bool,
}

/// `v`, or None where it is not finite (unbounded: `null` in the JSON).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// A stage as the JSON's `direct` and `continuation`.
fn stage<'py>(py: Python<'py>, s: &Stage) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("bands", s.bands)?;
    d.set_item("iterations", s.iterations)?;
    d.set_item("evaluations", s.evaluations)?;
    d.set_item("stop", s.stop.to_string())?;
    Ok(d)
}

impl FitResult {
    /// The result of fitting `model` to `data`.
    pub fn new(
        py: Python<'_>,
        model: &Model,
        data: &[humanvib::fit::DataSet],
        report: FitReport,
    ) -> PyResult<FitResult> {
        let fitted = py.detach(|| model.file.with_parameters(&report.values));
        let fitted = fitted.map_err(|e| unsound(py, &e))?;
        let sets = data
            .iter()
            .map(|d| SetInfo {
                path: d.measured.path.display().to_string(),
                quantity: d.quantity.name(),
                unit: d.quantity.unit(),
                frequencies_hz: d.measured.points.iter().map(|p| p.frequency_hz).collect(),
                modulus: d.measured.points.iter().map(|p| p.modulus).collect(),
                phase_deg: d.measured.points.iter().map(|p| p.phase_deg).collect(),
            })
            .collect();
        Ok(FitResult {
            residuals: report.residuals,
            degrees_of_freedom: report.degrees_of_freedom,
            residual_variance: report.residual_variance,
            iterations: report.iterations,
            evaluations: report.evaluations,
            stop: report.stop.to_string(),
            bands: report.bands,
            direct_rms: report.direct_rms,
            converged: report.converged,
            report,
            sets,
            model: Py::new(py, Model::with_origin(fitted, model.origin.clone()))?,
        })
    }

    /// Free parameter name -> `f(i)`, in the order of `free`.
    fn by_name<'py, T: IntoPyObject<'py>>(
        &self,
        py: Python<'py>,
        f: impl Fn(usize) -> T,
    ) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (i, name) in self.report.names.iter().enumerate() {
            d.set_item(name, f(i))?;
        }
        Ok(d)
    }

    /// The 95 % interval of the `i`-th parameter, None where unbounded.
    fn interval(&self, i: usize) -> Option<(f64, f64)> {
        let (lo, hi) = self.report.intervals[i];
        finite(lo).zip(finite(hi))
    }
}

#[pymethods]
impl FitResult {
    /// The fitted model: the model at the fitted values (a new `Model`).
    ///
    /// >>> r = humanvib.fit(humanvib.load("docs/calibration/seated-2dof.hvm"),
    /// ...                  data=["docs/calibration/seated-am.csv"], input="seat", free=["k1"])
    /// >>> r.model.parameters["k1"] == r.values["k1"]
    /// True
    #[getter]
    fn model(&self, py: Python<'_>) -> Py<Model> {
        self.model.clone_ref(py)
    }

    /// The free parameters, as the JSON's `params`: dicts of `name`, `unit`, `start`,
    /// `value`, `standard_error` and `interval_95` (SI).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let r = &self.report;
        let list = PyList::empty(py);
        for i in 0..r.names.len() {
            let d = PyDict::new(py);
            d.set_item("name", &r.names[i])?;
            d.set_item("unit", &r.units[i])?;
            d.set_item("start", r.start[i])?;
            d.set_item("value", r.fitted[i])?;
            d.set_item("standard_error", finite(r.standard_errors[i]))?;
            d.set_item("interval_95", self.interval(i))?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// Fitted value by parameter name (SI).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.by_name(py, |i| self.report.fitted[i])
    }

    /// Standard error by parameter name (SI), None where unbounded.
    #[getter]
    fn standard_errors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.by_name(py, |i| finite(self.report.standard_errors[i]))
    }

    /// The 95 % interval `(low, high)` by parameter name (SI), None where unbounded.
    #[getter]
    fn intervals_95<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.by_name(py, |i| self.interval(i))
    }

    /// The fitted parameters' correlation matrix, in the order of `params` (a new array).
    #[getter]
    fn correlation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.report.correlation)
    }

    /// Per data set, as the JSON's `data`: `path` (the file, or the set's `name`),
    /// `quantity`, `unit`, `points`, `modulus_rms`, `relative_rms`, `phase_rms_deg` (None
    /// without phases), and as arrays `frequencies_hz`, `measured_modulus`,
    /// `fitted_modulus`, `measured_phase_deg` (None without phases), `fitted_phase_deg`.
    #[getter]
    fn data<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for (s, r) in self.sets.iter().zip(&self.report.sets) {
            let d = PyDict::new(py);
            d.set_item("path", &s.path)?;
            d.set_item("quantity", s.quantity)?;
            d.set_item("unit", s.unit)?;
            d.set_item("points", s.frequencies_hz.len())?;
            d.set_item("modulus_rms", r.modulus_rms)?;
            d.set_item("relative_rms", r.relative_rms)?;
            d.set_item("phase_rms_deg", r.phase_rms_deg)?;
            d.set_item("frequencies_hz", vector(py, s.frequencies_hz.clone()))?;
            d.set_item("measured_modulus", vector(py, s.modulus.clone()))?;
            d.set_item("fitted_modulus", vector(py, r.modulus.clone()))?;
            let phase = s.phase_deg.clone().map(|p| vector(py, p));
            d.set_item("measured_phase_deg", phase)?;
            d.set_item("fitted_phase_deg", vector(py, r.phase_deg.clone()))?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The direct fit: `bands`, `iterations`, `evaluations`, `stop`.
    #[getter]
    fn direct<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        stage(py, &self.report.direct)
    }

    /// The frequency continuation as `direct`, None when it was not tried.
    #[getter]
    fn continuation<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.report
            .continuation
            .as_ref()
            .map(|s| stage(py, s))
            .transpose()
    }

    /// The verdict's findings: dicts of `kind` (`iteration-limit`, `ran-off`, `at-bound`,
    /// `correlated`, `not-identifiable`), `parameters` and `message`.
    #[getter]
    fn warnings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for w in &self.report.warnings {
            let d = PyDict::new(py);
            d.set_item("kind", w.finding.name())?;
            d.set_item("parameters", w.parameters.clone())?;
            d.set_item("message", &w.message)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// Writes the fitted model's file to `path`, as `humanvib fit --out`: the model's text
    /// with each fitted parameter's value replaced (SI), read back and compared matrix for
    /// matrix first. A fit that did not converge writes nothing (`RuntimeError`) unless
    /// `keep_unconverged`.
    ///
    /// >>> import os, tempfile
    /// >>> r = humanvib.fit(humanvib.load("docs/calibration/seated-2dof.hvm"),
    /// ...                  data=["docs/calibration/seated-am.csv"], input="seat", free=["k1"])
    /// >>> path = os.path.join(tempfile.mkdtemp(), "fitted.hvm")
    /// >>> r.write(path)
    /// >>> humanvib.load(path).parameters["k1"] == r.values["k1"]
    /// True
    #[pyo3(signature = (path, *, keep_unconverged=false))]
    fn write(
        &self,
        py: Python<'_>,
        path: std::path::PathBuf,
        keep_unconverged: bool,
    ) -> PyResult<()> {
        let name = self.model.get().name_str();
        if !self.report.converged && !keep_unconverged {
            return Err(PyRuntimeError::new_err(format!(
                "{name}: the fit did not converge; nothing was written (keep_unconverged=True \
                 writes the file anyway)"
            )));
        }
        let origin = self.model.get().origin.as_ref().ok_or_else(|| {
            model_error(
                py,
                format!("{name}: the model's text is not known"),
                None,
                None,
            )
        })?;
        let (file, source) = origin
            .source()
            .map_err(|e| model_error(py, e, None, None))?;
        let text = py.detach(|| -> Result<String, String> {
            let models = model_file::from_str(&source, &file).map_err(|e| e.to_string())?;
            let base = models
                .iter()
                .find(|m| humanvib::Model::info(*m).name == name)
                .ok_or_else(|| format!("{name} is not in {file}"))?;
            with_values(&file, &source, base, &self.report.values).map_err(|e| e.to_string())
        });
        let text = text.map_err(|e| model_error(py, e, None, None))?;
        std::fs::write(&path, text)
            .map_err(|e| PyOSError::new_err(format!("cannot write {}: {e}", path.display())))
    }

    fn __repr__(&self) -> String {
        format!(
            "<humanvib.FitResult '{}': {} parameters, {}>",
            self.model.get().name_str(),
            self.report.names.len(),
            if self.report.converged {
                "converged"
            } else {
                "not converged"
            }
        )
    }
}
