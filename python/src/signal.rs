//! The support signals of `Model.time` and `Model.simulate`, as their `sine=`, `record=`
//! and `pulse=` arguments give them, and the `signal` of the results (the JSON's).

use humanvib::response::{Record, RecordError, Sine};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};

use crate::errors::DataError;
use crate::options::finite;

/// The order of a sine's two numbers in a tuple: the CLI's `--sine` of the command.
#[derive(Clone, Copy)]
pub enum SineOrder {
    /// `time`: `(F, A[, PHASE])`.
    FrequencyFirst,
    /// `simulate`: `(AMP, FREQ[, PHASE])`.
    AmplitudeFirst,
}

/// A sine from a dict with the JSON's keys (`frequency_hz`, `amplitude_m_s2`, optionally
/// `phase_deg`) or a tuple of two or three numbers in the CLI's `order`.
pub fn sine(given: &Bound<'_, PyAny>, order: SineOrder) -> PyResult<Sine> {
    let (frequency_hz, amplitude, phase_deg) = if let Ok(dict) = given.cast::<PyDict>() {
        let key = |k: &str| -> PyResult<Option<f64>> {
            dict.get_item(k)?.map(|v| v.extract::<f64>()).transpose()
        };
        for k in dict.keys() {
            let k: String = k.extract()?;
            if !["frequency_hz", "amplitude_m_s2", "phase_deg"].contains(&k.as_str()) {
                return Err(PyValueError::new_err(format!(
                    "sine: unknown key `{k}`; expected frequency_hz, amplitude_m_s2 and \
                     optionally phase_deg"
                )));
            }
        }
        let needed = |k: &str| {
            key(k)?.ok_or_else(|| PyValueError::new_err(format!("sine: `{k}` is missing")))
        };
        (
            needed("frequency_hz")?,
            needed("amplitude_m_s2")?,
            key("phase_deg")?.unwrap_or(0.0),
        )
    } else {
        let numbers: Vec<f64> = given
            .extract()
            .map_err(|_| PyTypeError::new_err("sine: expected a tuple of numbers or a dict"))?;
        let expected = match order {
            SineOrder::FrequencyFirst => "(F, A): frequency in Hz, amplitude in m/s^2",
            SineOrder::AmplitudeFirst => "(AMP, FREQ): amplitude in m/s^2, frequency in Hz",
        };
        if !(2..=3).contains(&numbers.len()) {
            return Err(PyValueError::new_err(format!(
                "sine: expected {expected}, optionally a phase in degrees third"
            )));
        }
        let (f, a) = match order {
            SineOrder::FrequencyFirst => (numbers[0], numbers[1]),
            SineOrder::AmplitudeFirst => (numbers[1], numbers[0]),
        };
        (f, a, numbers.get(2).copied().unwrap_or(0.0))
    };
    Ok(Sine {
        frequency_hz: finite("sine's frequency", frequency_hz)?,
        amplitude: finite("sine's amplitude", amplitude)?,
        phase_deg: finite("sine's phase", phase_deg)?,
    })
}

/// A record from a CSV file's path (refused as `DataError` with the CLI's message) or a
/// pair `(times_s, accelerations_m_s2)` of arrays (refused as `ValueError`); and its path
/// when it was read from a file.
pub fn record(given: &Bound<'_, PyAny>) -> PyResult<(Record, Option<String>)> {
    if let Ok(path) = given.extract::<std::path::PathBuf>() {
        let shown = path.display().to_string();
        let read = given.py().detach(|| Record::from_path(&path));
        return match read {
            Ok(r) => Ok((r, Some(shown))),
            Err(e @ RecordError::Read { .. }) => Err(DataError::new_err(e.to_string())),
            Err(e) => Err(DataError::new_err(format!("{shown}: {e}"))),
        };
    }
    let (time, values): (Vec<f64>, Vec<f64>) = given.extract().map_err(|_| {
        PyTypeError::new_err("record: expected a CSV file's path or a pair (times_s, values_m_s2)")
    })?;
    let record =
        Record::new(time, values).map_err(|e| PyValueError::new_err(format!("record: {e}")))?;
    Ok((record, None))
}

/// What a result says its signal was (the JSON's `signal`), made into a new dict on each
/// access.
#[derive(Clone, Debug)]
pub enum SignalKind {
    /// No support moves (`simulate` without a signal).
    Still,
    /// A sine.
    Sine(Sine),
    /// A record, with its file's path when read from one.
    Record {
        /// The file, None for arrays.
        path: Option<String>,
        /// Its number of samples.
        samples: usize,
    },
    /// A half-sine pulse of `simulate`.
    Pulse(humanvib::simulate::Pulse),
}

impl SignalKind {
    /// The JSON's `signal` object as a dict: `kind` and its numbers.
    pub fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        match self {
            SignalKind::Still => dict.set_item("kind", "still")?,
            SignalKind::Sine(s) => {
                dict.set_item("kind", "sine")?;
                dict.set_item("frequency_hz", s.frequency_hz)?;
                dict.set_item("amplitude_m_s2", s.amplitude)?;
                dict.set_item("phase_deg", s.phase_deg)?;
            }
            SignalKind::Record { path, samples } => {
                dict.set_item("kind", "record")?;
                dict.set_item("path", path)?;
                dict.set_item("samples", samples)?;
            }
            SignalKind::Pulse(p) => {
                dict.set_item("kind", "pulse")?;
                dict.set_item("amplitude_m_s2", p.amplitude)?;
                dict.set_item("duration_s", p.duration)?;
            }
        }
        Ok(dict)
    }
}
