//! The data sets of `humanvib.fit`: CSV files read as `humanvib fit --data` reads them, or
//! arrays checked by the same rules (positive, strictly increasing frequencies; finite,
//! non-negative moduli; positive standard deviations; a standard deviation or a weight).

use humanvib::measured::{self, MeasuredPoint, MeasuredQuantity, MeasuredSet, Problem};
use numpy::{AllowTypeChange, PyArrayLike1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{DataError, error_at, measured_error};

/// The keys a data set given as arrays may have.
const KEYS: [&str; 9] = [
    "frequencies_hz",
    "modulus",
    "phase_deg",
    "sd",
    "weight",
    "sd_phase_deg",
    "quantity",
    "output",
    "name",
];

/// A measured set, and the output it names for itself (arrays only).
pub type Set = (MeasuredSet, Option<String>);

/// Each entry of `data=`: a path read as a CSV file, a dict of arrays checked. `quantity`
/// is `quantity=`'s (one for all or one each), the quantity of a set of arrays without its
/// own.
pub fn sets(
    py: Python<'_>,
    data: &[Bound<'_, PyAny>],
    quantity: &[MeasuredQuantity],
) -> PyResult<Vec<Set>> {
    if data.is_empty() {
        return Err(PyValueError::new_err(
            "data: give at least one data set (a CSV file's path or a dict of arrays)",
        ));
    }
    let mut sets = Vec::with_capacity(data.len());
    for (i, item) in data.iter().enumerate() {
        if let Ok(dict) = item.cast::<PyDict>() {
            let given = quantity
                .get(i.min(quantity.len().saturating_sub(1)))
                .copied();
            sets.push(arrays(py, i, dict, given)?);
        } else if let Ok(path) = item.extract::<std::path::PathBuf>() {
            let set = py.detach(|| measured::from_path(&path));
            sets.push((set.map_err(|e| measured_error(py, &e))?, None));
        } else {
            return Err(PyValueError::new_err(format!(
                "data[{i}]: expected a CSV file's path or a dict of arrays, not {}",
                item.get_type().name()?
            )));
        }
    }
    Ok(sets)
}

/// A column of a set of arrays, if given.
fn column(dict: &Bound<'_, PyDict>, key: &str) -> PyResult<Option<Vec<f64>>> {
    match dict.get_item(key)? {
        None => Ok(None),
        Some(v) if v.is_none() => Ok(None),
        Some(v) => {
            let a: PyArrayLike1<'_, f64, AllowTypeChange> = v.extract().map_err(|_| {
                PyValueError::new_err(format!("`{key}`: expected a 1-D array of numbers"))
            })?;
            Ok(Some(a.as_slice()?.to_vec()))
        }
    }
}

/// A text entry of a set of arrays, if given.
fn text(dict: &Bound<'_, PyDict>, key: &str) -> PyResult<Option<String>> {
    match dict.get_item(key)? {
        None => Ok(None),
        Some(v) if v.is_none() => Ok(None),
        Some(v) => v
            .extract()
            .map(Some)
            .map_err(|_| PyValueError::new_err(format!("`{key}`: expected a string"))),
    }
}

/// The `i`-th data set, given as a dict of arrays; `given` is `quantity=`'s for it.
fn arrays(
    py: Python<'_>,
    i: usize,
    dict: &Bound<'_, PyDict>,
    given: Option<MeasuredQuantity>,
) -> PyResult<Set> {
    for key in dict.keys() {
        let key: String = key.extract()?;
        if !KEYS.contains(&key.as_str()) {
            return Err(PyValueError::new_err(format!(
                "data[{i}]: unknown key `{key}`{}; the keys are: {}",
                humanvib::names::did_you_mean_aside(&key, KEYS.iter().copied()),
                KEYS.join(", ")
            )));
        }
    }
    let name = text(dict, "name")?.unwrap_or_else(|| format!("data[{i}]"));
    let quantity = match text(dict, "quantity")? {
        Some(q) => super::measured_quantity(&q)?,
        None => given.ok_or_else(|| {
            PyValueError::new_err(format!(
                "{name}: arrays carry no unit: give its `quantity` (apparent-mass, \
                 transmissibility or impedance) or quantity="
            ))
        })?,
    };
    let need = |key: &str| {
        column(dict, key)?
            .ok_or_else(|| PyValueError::new_err(format!("{name}: `{key}` is required (an array)")))
    };
    let columns = Columns {
        frequencies: need("frequencies_hz")?,
        modulus: need("modulus")?,
        phase: column(dict, "phase_deg")?,
        sd: column(dict, "sd")?,
        weight: column(dict, "weight")?,
        sd_phase: column(dict, "sd_phase_deg")?,
    };
    let points = columns.points().map_err(|problem| {
        error_at::<DataError>(py, format!("{name}: {problem}"), Some(&name), None)
    })?;
    let set = MeasuredSet {
        path: name.into(),
        quantity,
        points,
        comments: Vec::new(),
    };
    Ok((set, text(dict, "output")?))
}

/// The arrays of one data set.
struct Columns {
    frequencies: Vec<f64>,
    modulus: Vec<f64>,
    phase: Option<Vec<f64>>,
    sd: Option<Vec<f64>>,
    weight: Option<Vec<f64>>,
    sd_phase: Option<Vec<f64>>,
}

/// `key[i] value` as a problem names a field.
fn field(key: &str, i: usize, value: f64) -> (String, String) {
    (format!("{key}[{i}]"), value.to_string())
}

impl Columns {
    /// The points, each value checked as the CSV reader checks it.
    fn points(&self) -> Result<Vec<MeasuredPoint>, String> {
        let n = self.frequencies.len();
        if n == 0 {
            return Err("no points: `frequencies_hz` is empty".into());
        }
        let optional = [
            ("phase_deg", &self.phase),
            ("sd", &self.sd),
            ("weight", &self.weight),
            ("sd_phase_deg", &self.sd_phase),
        ];
        let lengths = std::iter::once(("modulus", Some(&self.modulus)))
            .chain(optional.iter().map(|(k, v)| (*k, v.as_ref())));
        for (key, values) in lengths {
            if let Some(v) = values.filter(|v| v.len() != n) {
                return Err(format!(
                    "`{key}` has {} values but `frequencies_hz` {n}",
                    v.len()
                ));
            }
        }
        if self.sd.is_some() && self.weight.is_some() {
            return Err("give `sd` or `weight`, not both".into());
        }
        if self.sd_phase.is_some() && self.phase.is_none() {
            return Err(
                "`sd_phase_deg` is the standard deviation of the phase, but there is no \
                 `phase_deg`"
                    .into(),
            );
        }
        let points = (0..n)
            .map(|i| self.point(i))
            .collect::<Result<Vec<_>, Problem>>()
            .map_err(|p| p.to_string())?;
        if points.iter().all(|p| p.weight == Some(0.0)) {
            return Err(Problem::AllWeightsZero.to_string());
        }
        Ok(points)
    }

    /// The `i`-th point, checked.
    fn point(&self, i: usize) -> Result<MeasuredPoint, Problem> {
        let at = |v: &Option<Vec<f64>>| v.as_ref().map(|v| v[i]);
        let finite = |key: &str, v: f64| {
            if v.is_finite() {
                return Ok(v);
            }
            let (column, text) = field(key, i, v);
            Err(Problem::NotFinite { column, text })
        };
        let positive = |key: &str, v: f64| {
            let v = finite(key, v)?;
            if v > 0.0 {
                return Ok(v);
            }
            let (column, text) = field(key, i, v);
            Err(Problem::NotPositive { column, text })
        };
        let not_negative = |key: &str, v: f64| {
            let v = finite(key, v)?;
            if v >= 0.0 {
                return Ok(v);
            }
            let (column, text) = field(key, i, v);
            Err(Problem::Negative { column, text })
        };
        let frequency_hz = positive("frequencies_hz", self.frequencies[i])?;
        if i > 0 && frequency_hz <= self.frequencies[i - 1] {
            return Err(Problem::NotIncreasing {
                previous: self.frequencies[i - 1],
                found: frequency_hz,
            });
        }
        Ok(MeasuredPoint {
            frequency_hz,
            modulus: not_negative("modulus", self.modulus[i])?,
            phase_deg: at(&self.phase)
                .map(|v| finite("phase_deg", v))
                .transpose()?,
            sd: at(&self.sd).map(|v| positive("sd", v)).transpose()?,
            weight: at(&self.weight)
                .map(|v| not_negative("weight", v))
                .transpose()?,
            sd_phase_deg: at(&self.sd_phase)
                .map(|v| positive("sd_phase_deg", v))
                .transpose()?,
        })
    }
}
