//! `Model.simulate(...)`: the nonlinear equations of motion integrated in time, as
//! `humanvib simulate --json` gives them.

use humanvib::Model as _;
use humanvib::response::Excitation;
use humanvib::simulate::{
    Initial, Integrator, Pulse, SimulateError, SimulateOptions, Simulation as Run, SupportInput,
    SupportMotion,
};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{array_getters, vector};
use crate::model::Model;
use crate::options::{choice, finite};
use crate::response::axis;
use crate::signal::{SignalKind, SineOrder, record, sine};

/// A simulation (`Model.simulate`): the reported times, every coordinate, rate and output
/// at each, the mechanical energy and its balance, the support motion. Attributes are the
/// keys of `humanvib simulate --json`; the series are new arrays on each access
/// (`coordinates`, `rates`, `outputs`: dicts of name -> array, in the model's order).
///
/// >>> run = humanvib.model("fairley-griffin-1989").simulate(duration=1.0)
/// >>> len(run.time_s), list(run.coordinates)
/// (1001, ['z'])
#[pyclass(frozen, module = "humanvib")]
pub struct Simulation {
    run: Run,
    /// The supports that moved together (empty when none moved).
    #[pyo3(get)]
    input: Vec<String>,
    /// `z` or `x`.
    #[pyo3(get)]
    axis: &'static str,
    signal: SignalKind,
    /// The simulated time, s.
    #[pyo3(get)]
    duration_s: f64,
    /// The integration method's name.
    #[pyo3(get)]
    method: &'static str,
    /// The relative tolerance of each step.
    #[pyo3(get)]
    rtol: f64,
    /// The absolute tolerance of each step, SI.
    #[pyo3(get)]
    atol: f64,
    /// The SI unit of each coordinate, `m` or `rad`.
    units: Vec<&'static str>,
}

/// `names` -> a new array of each series.
fn named<'py>(
    py: Python<'py>,
    names: &[String],
    series: &[Vec<f64>],
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (name, values) in names.iter().zip(series) {
        dict.set_item(name, vector(py, values.clone()))?;
    }
    Ok(dict)
}

#[pymethods]
impl Simulation {
    /// The model's name.
    #[getter]
    fn model(&self) -> &str {
        &self.run.model
    }

    /// Coordinate name -> its values at each time (absolute, SI).
    #[getter]
    fn coordinates<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        named(py, &self.run.coordinate_names, &self.run.coordinates)
    }

    /// Coordinate name -> its rate at each time (SI).
    #[getter]
    fn rates<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        named(py, &self.run.coordinate_names, &self.run.rates)
    }

    /// Output name -> its values y(q, u) at each time (nonlinear, SI).
    #[getter]
    fn outputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        named(py, &self.run.output_names, &self.run.outputs)
    }

    /// Coordinate name -> its SI unit (`m` or `rad`).
    #[getter]
    fn coordinate_units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (name, unit) in self.run.coordinate_names.iter().zip(&self.units) {
            dict.set_item(name, unit)?;
        }
        Ok(dict)
    }

    /// The signal: `kind` `still`, `sine` (`frequency_hz`, `amplitude_m_s2`, `phase_deg`),
    /// `record` (`path`, None for arrays, `samples`) or `pulse` (`amplitude_m_s2`,
    /// `duration_s`).
    #[getter]
    fn signal<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.signal.to_dict(py)
    }

    /// The integrator's cost: `accepted`, `rejected` (steps) and `evaluations`.
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = &self.run.stats;
        let dict = PyDict::new(py);
        dict.set_item("accepted", s.accepted)?;
        dict.set_item("rejected", s.rejected)?;
        dict.set_item("evaluations", s.evaluations)?;
        Ok(dict)
    }

    fn __repr__(&self) -> String {
        format!(
            "<humanvib.Simulation of {}: {} s, {} times>",
            self.run.model,
            self.duration_s,
            self.run.time.len()
        )
    }
}

array_getters!(Simulation {
    /// The reported times, s.
    time_s => run.time;
    /// The mechanical energy T + V at each time, J.
    energy_j => run.energy;
    /// The work the moving supports have done on the model since the start, J.
    work_in_j => run.work_in;
    /// The energy the dampers have dissipated since the start, J: `energy_j - work_in_j +
    /// dissipated_j` stays at its start value.
    dissipated_j => run.dissipated;
    /// The moving supports' displacement along `axis` at each time, m.
    support_displacement_m => run.support_displacement;
    /// The moving supports' acceleration along `axis` at each time, m/s^2.
    support_acceleration_m_s2 => run.support_acceleration;
});

/// `initial=`: a dict `COORD` or `COORD'` (a rate) -> value, SI.
fn initial_values(given: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<Initial>> {
    let Some(dict) = given else {
        return Ok(Vec::new());
    };
    dict.iter()
        .map(|(k, v)| {
            let key: String = k.extract()?;
            let value = finite(&format!("initial[{key:?}]"), v.extract()?)?;
            let (name, rate) = match key.trim().strip_suffix('\'') {
                Some(n) => (n.trim(), true),
                None => (key.trim(), false),
            };
            if name.is_empty() {
                return Err(PyValueError::new_err(format!(
                    "initial: `{key}`: the coordinate's name is missing"
                )));
            }
            Ok(Initial {
                coordinate: name.to_string(),
                rate,
                value,
            })
        })
        .collect()
}

/// `method=` as `--method` takes it.
fn integrator(text: &str) -> PyResult<Integrator> {
    let methods = [
        ("dormand-prince", Integrator::DormandPrince),
        ("trapezoid", Integrator::Trapezoid),
    ];
    choice("method", text, &methods)
}

/// `pulse=(AMP, DURATION)`: peak m/s^2, length s (> 0).
fn pulse(given: &Bound<'_, PyAny>) -> PyResult<Pulse> {
    let (amplitude, duration): (f64, f64) = given.extract().map_err(|_| {
        PyTypeError::new_err("pulse: expected (AMP, DURATION): peak in m/s^2, length in s")
    })?;
    let amplitude = finite("pulse's amplitude", amplitude)?;
    let duration = finite("pulse's length", duration)?;
    if duration <= 0.0 {
        return Err(PyValueError::new_err(format!(
            "pulse: the pulse's length must be > 0 s, not {duration}"
        )));
    }
    Ok(Pulse {
        amplitude,
        duration,
    })
}

/// The support motion of `sine=`, `record=` or `pulse=` (at most one), and its description.
fn motion(
    sine_given: Option<&Bound<'_, PyAny>>,
    record_given: Option<&Bound<'_, PyAny>>,
    pulse_given: Option<&Bound<'_, PyAny>>,
) -> PyResult<(SupportMotion, SignalKind)> {
    match (sine_given, record_given, pulse_given) {
        (None, None, None) => Ok((SupportMotion::Still, SignalKind::Still)),
        (Some(s), None, None) => {
            let s = sine(s, SineOrder::AmplitudeFirst)?;
            Ok((SupportMotion::Sine(s), SignalKind::Sine(s)))
        }
        (None, Some(r), None) => {
            let (r, path) = record(r)?;
            let samples = r.len();
            Ok((
                SupportMotion::Record(r),
                SignalKind::Record { path, samples },
            ))
        }
        (None, None, Some(p)) => {
            let p = pulse(p)?;
            Ok((SupportMotion::Pulse(p), SignalKind::Pulse(p)))
        }
        _ => Err(PyValueError::new_err(
            "sine, record and pulse: give one support motion, not several",
        )),
    }
}

/// A simulation's refusal: a bad argument as `ValueError`, a run that failed part-way as
/// `RuntimeError`; the CLI's message.
fn simulate_error(e: SimulateError) -> PyErr {
    match e {
        SimulateError::Input(_)
        | SimulateError::Option { .. }
        | SimulateError::UnknownCoordinate { .. }
        | SimulateError::State(_) => PyValueError::new_err(e.to_string()),
        e => PyRuntimeError::new_err(e.to_string()),
    }
}

#[pymethods]
impl Model {
    /// The nonlinear equations of motion integrated over `duration` s from the
    /// equilibrium (or `initial`), as `humanvib simulate --json` integrates them.
    ///
    /// The supports `input` (one name, or a list moving together) move along `axis` by
    /// `sine=(AMP, FREQ)` or `(AMP, FREQ, PHASE)` (m/s^2, Hz, degrees: the CLI's order; or a
    /// dict `{"frequency_hz": F, "amplitude_m_s2": A, "phase_deg": P}`), `record=` (a CSV
    /// file's path or a pair `(times_s, values_m_s2)`) or `pulse=(AMP, DURATION)` (a
    /// half-sine, m/s^2 and s); without one they stay still. `initial` maps a coordinate
    /// to its starting value (SI) or `"COORD'"` to its rate. `rtol`, `atol`,
    /// `output_step` (default duration / 1000) and `method` (`dormand-prince` or
    /// `trapezoid`) are the CLI's options. Computed without the GIL.
    ///
    /// >>> m = humanvib.model("fairley-griffin-1989")
    /// >>> run = m.simulate(duration=0.5, initial={"z": m.equilibrium["z"] + 0.001})
    /// >>> bool(abs(run.energy_j[-1] - run.energy_j[0] + run.dissipated_j[-1]) < 1e-9)
    /// True
    // The keyword arguments are `humanvib simulate`'s options.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (*, duration, input=None, sine=None, record=None, pulse=None, axis="z", initial=None, rtol=1e-10, atol=1e-12, output_step=None, method="dormand-prince"))]
    fn simulate(
        &self,
        py: Python<'_>,
        duration: f64,
        input: Option<crate::response::Supports>,
        sine: Option<&Bound<'_, PyAny>>,
        record: Option<&Bound<'_, PyAny>>,
        pulse: Option<&Bound<'_, PyAny>>,
        axis: &str,
        initial: Option<&Bound<'_, PyDict>>,
        rtol: f64,
        atol: f64,
        output_step: Option<f64>,
        method: &str,
    ) -> PyResult<Simulation> {
        let (motion, signal) = motion(sine, record, pulse)?;
        let input = input.map(|s| s.0).unwrap_or_default();
        if input.is_empty() != matches!(signal, SignalKind::Still) {
            return Err(PyValueError::new_err(if input.is_empty() {
                "input: name the moving supports of the signal (e.g. input=\"seat\")"
            } else {
                "input: give the supports' motion: sine=, record= or pulse="
            }));
        }
        let axis = self::axis(axis)?;
        let options = SimulateOptions {
            output_step: output_step.map(|s| finite("output_step", s)).transpose()?,
            rtol: finite("rtol", rtol)?,
            atol: finite("atol", atol)?,
            method: integrator(method)?,
            initial: initial_values(initial)?,
            ..SimulateOptions::new(finite("duration", duration)?)
        };
        let support = SupportInput {
            excitation: Excitation::new(&input, axis),
            motion,
        };
        let file = &self.file;
        let run = py
            .detach(|| humanvib::simulate::simulate(file, &support, &options))
            .map_err(simulate_error)?;
        Ok(Simulation {
            units: self.file.info().kinds.iter().map(|k| k.unit()).collect(),
            run,
            input,
            axis: axis.name(),
            signal,
            duration_s: duration,
            method: options.method.name(),
            rtol,
            atol,
        })
    }
}
