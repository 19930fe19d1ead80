//! `Model.time(...)`: the linear time response to a support acceleration, with its r.m.s.
//! values and ISO 2631-1 evaluation, as `humanvib time --json` gives them.

use humanvib::response::{DampedSystem, Excitation, Signal, TimeInput, TimeOptions};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::array_getters;
use crate::errors::response_error;
use crate::iso::{Evaluation, evaluation, weighting_named};
use crate::model::Model;
use crate::options::finite;
use crate::response::{Supports, axis, damping};
use crate::signal::{SignalKind, SineOrder, record, sine};

/// The longest automatic time step of a sine with a weighting, s (as `humanvib time`: the
/// digital weighting within about 1 % up to 80 Hz); a record keeps its own interval.
const WEIGHTING_TIME_STEP: f64 = 5e-4;

/// A time response (`Model.time`): the times, the support acceleration and the output's
/// displacement and acceleration at each, their r.m.s. values from `settle_s` on, and the
/// ISO 2631-1 evaluation when a weighting was asked for. Attributes are the keys of
/// `humanvib time --json`; every array is a new one on each access.
///
/// >>> m = humanvib.model("fairley-griffin-1989")
/// >>> r = m.time(input="seat", output="upper_body_z", sine=(4.0, 1.0), duration=2.0)
/// >>> r.time_s.shape == r.acceleration_m_s2.shape
/// True
#[pyclass(frozen, module = "humanvib")]
pub struct TimeResponse {
    /// The model's name.
    #[pyo3(get)]
    model: String,
    /// The supports that move together.
    #[pyo3(get)]
    input: Vec<String>,
    /// `z` or `x`.
    #[pyo3(get)]
    axis: &'static str,
    /// The output.
    #[pyo3(get)]
    output: String,
    /// The damping as given (`none`: the model's own dampers).
    #[pyo3(get)]
    damping: String,
    signal: SignalKind,
    /// The simulated time, s.
    #[pyo3(get)]
    duration_s: f64,
    /// The time step used, s.
    #[pyo3(get)]
    time_step_s: f64,
    /// The r.m.s. values and the evaluation use the response from this time on, s.
    #[pyo3(get)]
    settle_s: f64,
    time: Vec<f64>,
    input_acceleration: Vec<f64>,
    displacement: Vec<f64>,
    acceleration: Vec<f64>,
    rms: [f64; 3],
    evaluation: Option<Py<Evaluation>>,
}

#[pymethods]
impl TimeResponse {
    /// The signal: `kind` `sine` (with `frequency_hz`, `amplitude_m_s2`, `phase_deg`) or
    /// `record` (with `path`, None for arrays, and `samples`).
    #[getter]
    fn signal<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.signal.to_dict(py)
    }

    /// The r.m.s. values from `settle_s` on: `input_m_s2`, `displacement_m`,
    /// `acceleration_m_s2`.
    #[getter]
    fn rms<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (k, v) in ["input_m_s2", "displacement_m", "acceleration_m_s2"]
            .into_iter()
            .zip(self.rms)
        {
            dict.set_item(k, v)?;
        }
        Ok(dict)
    }

    /// The ISO 2631-1 evaluation of the output's acceleration from `settle_s` on (an
    /// `Evaluation`), None without a weighting.
    #[getter]
    fn evaluation(&self, py: Python<'_>) -> Option<Py<Evaluation>> {
        self.evaluation.as_ref().map(|e| e.clone_ref(py))
    }

    fn __repr__(&self) -> String {
        format!(
            "<humanvib.TimeResponse of {} at {}: {} s in steps of {:e} s>",
            self.model, self.output, self.duration_s, self.time_step_s
        )
    }
}

array_getters!(TimeResponse {
    /// The times, s: 0, dt, ..., duration.
    time_s => time;
    /// The support acceleration at each time, m/s^2.
    input_m_s2 => input_acceleration;
    /// The output's displacement at each time, m (or rad), from the equilibrium.
    displacement_m => displacement;
    /// The output's acceleration at each time, m/s^2 (or rad/s^2).
    acceleration_m_s2 => acceleration;
});

/// The signal of `sine=` or `record=` (exactly one), and its description.
fn time_signal(
    sine_given: Option<&Bound<'_, PyAny>>,
    record_given: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Signal, SignalKind)> {
    match (sine_given, record_given) {
        (Some(s), None) => {
            let s = sine(s, SineOrder::FrequencyFirst)?;
            Ok((Signal::Sine(s), SignalKind::Sine(s)))
        }
        (None, Some(r)) => {
            let (r, path) = record(r)?;
            let samples = r.len();
            Ok((Signal::Record(r), SignalKind::Record { path, samples }))
        }
        (None, None) => Err(PyValueError::new_err(
            "give the support acceleration: sine=(F, A) or record=FILE.csv",
        )),
        (Some(_), Some(_)) => Err(PyValueError::new_err(
            "sine and record: give one support acceleration, not both",
        )),
    }
}

#[pymethods]
impl Model {
    /// The linear time response of the output `output` to an acceleration of the supports
    /// `input` (one name, or a list moving together) along `axis`, over `duration` s, by
    /// Newmark's average-acceleration method, as `humanvib time --json` computes it.
    ///
    /// The acceleration is `sine=(F, A)` or `(F, A, PHASE)` (Hz, m/s^2, degrees; or a dict
    /// `{"frequency_hz": F, "amplitude_m_s2": A, "phase_deg": P}`), or `record=`, a CSV
    /// file's path (time in s, acceleration in m/s^2) or a pair `(times_s, values_m_s2)`.
    /// `damping` is as for `frf`; the r.m.s. values and the evaluation use the response
    /// from `settle` s on; `dt` is the time step (default: a record's own interval; for a
    /// sine 1/20 of the shortest natural period or 1/100 of the sine's, whichever is
    /// smaller, and at most 0.5 ms with a weighting); `weighting` (`Wk`, `Wd`, ...)
    /// evaluates the output's acceleration by ISO 2631-1. Computed without the GIL.
    ///
    /// >>> m = humanvib.model("fairley-griffin-1989")
    /// >>> r = m.time(input="seat", output="upper_body_z", sine=(5.0, 1.0), duration=4.0,
    /// ...            settle=2.0, weighting="Wk")
    /// >>> r.evaluation.weighting, r.settle_s
    /// ('Wk', 2.0)
    // The keyword arguments are `humanvib time`'s options.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (*, input, output, duration, sine=None, record=None, axis="z", damping=None, settle=0.0, dt=None, weighting=None))]
    fn time(
        &self,
        py: Python<'_>,
        input: Supports,
        output: String,
        duration: f64,
        sine: Option<&Bound<'_, PyAny>>,
        record: Option<&Bound<'_, PyAny>>,
        axis: &str,
        damping: Option<&str>,
        settle: f64,
        dt: Option<f64>,
        weighting: Option<&str>,
    ) -> PyResult<TimeResponse> {
        let name = self.name_str().to_string();
        let err = |e| response_error(&name, &e);
        let (signal, kind) = time_signal(sine, record)?;
        let weighting = weighting.map(weighting_named).transpose()?;
        let axis = self::axis(axis)?;
        let system = DampedSystem::new(&self.system, self::damping(damping)?).map_err(err)?;
        let time_input = TimeInput::Support {
            excitation: Excitation::new(&input.0, axis),
            acceleration: signal,
        };
        let mut options = TimeOptions {
            duration: finite("duration", duration)?,
            time_step: dt.map(|dt| finite("dt", dt)).transpose()?,
            settle: finite("settle", settle)?,
        };
        let outputs = [output.as_str().into()];
        let is_record = matches!(kind, SignalKind::Record { .. });
        let computed = py.detach(|| {
            let first = system.time_response(&time_input, &outputs, &options)?;
            if weighting.is_some()
                && dt.is_none()
                && !is_record
                && first.time_step > WEIGHTING_TIME_STEP
            {
                options.time_step = Some(WEIGHTING_TIME_STEP);
                return system.time_response(&time_input, &outputs, &options);
            }
            Ok(first)
        });
        let mut response = computed.map_err(err)?;
        let history = response.outputs.remove(0);
        let evaluation = match weighting {
            None => None,
            Some(w) => {
                let settled = &history.acceleration[response.first_settled()..];
                let e = py.detach(|| evaluation(w, settled, response.time_step))?;
                Some(Py::new(py, e)?)
            }
        };
        Ok(TimeResponse {
            model: name,
            input: input.0,
            axis: axis.name(),
            output: history.name.to_string(),
            damping: damping.unwrap_or("none").to_string(),
            signal: kind,
            duration_s: duration,
            time_step_s: response.time_step,
            settle_s: response.settle,
            time: response.time,
            input_acceleration: response.input,
            displacement: history.displacement,
            acceleration: history.acceleration,
            rms: [
                response.rms_input,
                history.rms_displacement,
                history.rms_acceleration,
            ],
            evaluation,
        })
    }
}
