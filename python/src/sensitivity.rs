//! `Model.sensitivity(...)`: exact derivatives of the natural frequencies or of a frequency
//! response with respect to the model's parameters, as `humanvib sensitivity --json` gives
//! them: a table with labelled rows and columns.

use humanvib::Model as _;
use humanvib::nalgebra::DMatrix;
use humanvib::response::{Excitation, Quantity};
use humanvib::sensitivity::{Linearized, frequencies, parameter_indices, response};
use numpy::PyArray2;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::vector;
use crate::model::Model;
use crate::response::{Supports, axis};

/// What one row of a sensitivity table is.
#[derive(Clone, Debug)]
struct Row {
    /// `frequency` (of a mode), `modulus` or `phase_deg` (of a response).
    quantity: &'static str,
    /// The mode, from 1, for a frequency.
    mode: Option<usize>,
    /// The frequency, Hz, for a response.
    frequency_hz: Option<f64>,
    /// The quantity's value there, in `unit`.
    value: f64,
    /// Its unit.
    unit: &'static str,
}

impl Row {
    /// The natural frequency `hz` of mode `mode` (from 1).
    fn mode(mode: usize, hz: f64) -> Row {
        Row {
            quantity: "frequency",
            mode: Some(mode),
            frequency_hz: None,
            value: hz,
            unit: "Hz",
        }
    }
}

/// The derivatives of a model's natural frequencies or frequency response with respect to
/// some of its parameters (`Model.sensitivity`): `values[i, j]` is the derivative of row
/// `i` (`rows[i]`) with respect to parameter `columns[j]`, in the row's unit per SI unit
/// of the parameter, or `(p / y) dy/dp` when `normalized` (`p dy/dp`, degrees, for a
/// phase). The attributes are the keys of `humanvib sensitivity --json` (`params` is
/// `columns`); `values` is a new array on each access.
///
/// >>> s = humanvib.model("fairley-griffin-1989").sensitivity(of="frequencies")
/// >>> s.values.shape == (len(s.rows), len(s.columns))
/// True
#[pyclass(frozen, module = "humanvib")]
pub struct Sensitivity {
    /// The model's name.
    #[pyo3(get)]
    model: String,
    /// What was differentiated: `frequencies`, `transmissibility`, `apparent-mass` or
    /// `impedance`.
    #[pyo3(get)]
    of: &'static str,
    /// The parameters differentiated by, one per column.
    #[pyo3(get)]
    columns: Vec<String>,
    /// The parameters' values, SI.
    #[pyo3(get)]
    param_values: Vec<f64>,
    /// The parameters' SI units.
    #[pyo3(get)]
    param_units: Vec<String>,
    frequency_hz: Option<Vec<f64>>,
    table: Vec<Vec<f64>>,
    row_list: Vec<Row>,
    /// Whether the values are `(p / y) dy/dp`.
    #[pyo3(get)]
    normalized: bool,
}

#[pymethods]
impl Sensitivity {
    /// The table: one row per quantity, one column per parameter (a new array).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let cols = self.columns.len();
        Array2::from_shape_fn((self.table.len(), cols), |(i, j)| self.table[i][j]).into_pyarray(py)
    }

    /// What each row is: a dict with `quantity` (`frequency`, `modulus` or `phase_deg`),
    /// `mode` (from 1, for a frequency) or `frequency_hz` (for a response), `value` (the
    /// quantity there) and `unit`.
    #[getter]
    fn rows<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.row_list
            .iter()
            .map(|r| {
                let d = PyDict::new(py);
                d.set_item("quantity", r.quantity)?;
                if let Some(m) = r.mode {
                    d.set_item("mode", m)?;
                }
                if let Some(f) = r.frequency_hz {
                    d.set_item("frequency_hz", f)?;
                }
                d.set_item("value", r.value)?;
                d.set_item("unit", r.unit)?;
                Ok(d)
            })
            .collect()
    }

    /// The parameters differentiated by (the JSON's name of `columns`).
    #[getter]
    fn params(&self) -> Vec<String> {
        self.columns.clone()
    }

    /// The response's frequencies, Hz (None for `frequencies`).
    #[getter]
    fn frequency_hz<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.frequency_hz.clone().map(|f| vector(py, f))
    }

    fn __repr__(&self) -> String {
        format!(
            "<humanvib.Sensitivity of {} of {}: {} rows x {} parameters>",
            self.of,
            self.model,
            self.row_list.len(),
            self.columns.len()
        )
    }
}

/// `params=`: None or `all` for every parameter, else a name or a list of names, each
/// once.
fn parameters(
    file: &humanvib::model_file::FileModel,
    given: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<usize>> {
    let names: Vec<String> = match given {
        None => Vec::new(),
        Some(one) if one.is_instance_of::<pyo3::types::PyString>() => vec![one.extract()?],
        Some(list) => list.extract().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(
                "params: expected a parameter's name, a list of names or `all`",
            )
        })?,
    };
    if given.is_none() || names == ["all"] {
        return Ok((0..file.parameters().len()).collect());
    }
    if names.is_empty() {
        return Err(PyValueError::new_err(
            "params: name at least one parameter, or `all`",
        ));
    }
    let indices =
        parameter_indices(file, &names).map_err(|e| PyValueError::new_err(e.to_string()))?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(PyValueError::new_err(format!(
                "parameter `{n}` is named twice"
            )));
        }
    }
    Ok(indices)
}

/// The rows and the derivatives of a response sensitivity: modulus then phase at each
/// frequency.
fn response_rows(
    r: &humanvib::sensitivity::ResponseSensitivity,
    unit: &'static str,
    params: usize,
) -> (Vec<Row>, DMatrix<f64>) {
    let (dm, dp) = (r.modulus_derivatives(), r.phase_derivatives_deg());
    let (modulus, phase) = (r.modulus(), r.phase_deg());
    let mut rows = Vec::with_capacity(2 * r.frequency_hz.len());
    let mut d = DMatrix::zeros(2 * r.frequency_hz.len(), params);
    for (i, &f) in r.frequency_hz.iter().enumerate() {
        for (k, quantity, value, unit, derivatives) in [
            (0, "modulus", modulus[i], unit, &dm),
            (1, "phase_deg", phase[i], "deg", &dp),
        ] {
            rows.push(Row {
                quantity,
                mode: None,
                frequency_hz: Some(f),
                value,
                unit,
            });
            d.set_row(2 * i + k, &derivatives.row(i));
        }
    }
    (rows, d)
}

/// `derivatives` as the table of `values`: normalized when asked for; refused where a
/// normalization divides by 0 or a derivative is not finite.
fn table(
    name: &str,
    rows: &[Row],
    derivatives: &DMatrix<f64>,
    p: &[f64],
    columns: &[String],
    normalized: bool,
) -> PyResult<Vec<Vec<f64>>> {
    let mut out = Vec::with_capacity(rows.len());
    for (i, row) in rows.iter().enumerate() {
        if normalized && row.quantity != "phase_deg" && row.value == 0.0 {
            return Err(PyValueError::new_err(format!(
                "{name}: the {} is 0, so its normalized sensitivity is undefined; set \
                 normalized=False",
                row.quantity
            )));
        }
        let values: Vec<f64> = (0..p.len())
            .map(|j| match (normalized, row.quantity) {
                (false, _) => derivatives[(i, j)],
                (true, "phase_deg") => derivatives[(i, j)] * p[j],
                (true, _) => derivatives[(i, j)] * p[j] / row.value,
            })
            .collect();
        if let Some(j) = values.iter().position(|v| !v.is_finite()) {
            let at = row
                .frequency_hz
                .map_or(String::new(), |f| format!(" at {f} Hz"));
            return Err(PyValueError::new_err(format!(
                "{name}: the derivative of the {}{at} with respect to `{}` is not finite (the \
                 {} is {})",
                row.quantity, columns[j], row.quantity, row.value
            )));
        }
        out.push(values);
    }
    Ok(out)
}

#[pymethods]
impl Model {
    /// Exact derivatives (dual numbers, no finite differences) of `of` with respect to the
    /// parameters `params` (names, or None / `all` for every one), at the model's values,
    /// as `humanvib sensitivity --json` computes them: `of="frequencies"` (the natural
    /// frequencies, Hz, one row per mode) or a response, `transmissibility` (of `output`),
    /// `apparent-mass` or `impedance`, under the motion of the supports `input` along
    /// `axis` at the frequencies `at` (Hz, each > 0; two rows per frequency, modulus and
    /// phase in degrees). `normalized` reports `(p / y) dy/dp` (for a phase `p dy/dp`).
    /// Computed without the GIL.
    ///
    /// >>> m = humanvib.model("fairley-griffin-1989")
    /// >>> s = m.sensitivity(of="apparent-mass", input="seat", at=[2.0, 5.0],
    /// ...                   params=["m_suspended"], normalized=True)
    /// >>> s.columns, [r["quantity"] for r in s.rows]
    /// (['m_suspended'], ['modulus', 'phase_deg', 'modulus', 'phase_deg'])
    // The keyword arguments are `humanvib sensitivity`'s options.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (*, of, params=None, at=None, input=None, output=None, axis="z", normalized=false))]
    fn sensitivity(
        &self,
        py: Python<'_>,
        of: &str,
        params: Option<&Bound<'_, PyAny>>,
        at: Option<Vec<f64>>,
        input: Option<Supports>,
        output: Option<String>,
        axis: &str,
        normalized: bool,
    ) -> PyResult<Sensitivity> {
        let name = self.name_str().to_string();
        let file = &self.file;
        let indices = parameters(file, params)?;
        let values: Vec<f64> = file.parameters().iter().map(|p| p.value).collect();
        let err = |e: humanvib::sensitivity::SensitivityError| {
            PyValueError::new_err(format!("{name}: {e}"))
        };
        let (of, quantity) = match of {
            "frequencies" => ("frequencies", None),
            "transmissibility" => {
                let output = output.ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "output is required for the transmissibility; the outputs of `{name}` \
                         are: {}",
                        file.info().outputs.join(", ")
                    ))
                })?;
                (
                    "transmissibility",
                    Some(Quantity::Transmissibility {
                        output: output.into(),
                    }),
                )
            }
            "apparent-mass" => ("apparent-mass", Some(Quantity::ApparentMass)),
            "impedance" => ("impedance", Some(Quantity::Impedance)),
            other => {
                return Err(PyValueError::new_err(format!(
                    "of: `{other}` is not a choice; expected frequencies, transmissibility, \
                     apparent-mass or impedance"
                )));
            }
        };
        let request = match quantity {
            None => None,
            Some(q) => {
                let input = input.map(|s| s.0).unwrap_or_default();
                if input.is_empty() {
                    return Err(PyValueError::new_err(format!(
                        "input is required for a response; the supports of `{name}` are: {}",
                        file.info().supports.join(", ")
                    )));
                }
                let at = at.unwrap_or_default();
                if at.is_empty() {
                    return Err(PyValueError::new_err(
                        "at=[F1, F2, ...] (Hz) is required for a response",
                    ));
                }
                if let Some(f) = at.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
                    return Err(PyValueError::new_err(format!(
                        "frequencies must be positive, not {f} Hz"
                    )));
                }
                Some((Excitation::new(&input, self::axis(axis)?), q, at))
            }
        };
        let computed = py.detach(|| {
            let lin = Linearized::new(file, &values, &indices)?;
            Ok(match &request {
                None => {
                    let f = frequencies(&lin)?;
                    let rows = f.frequencies_hz.iter().enumerate();
                    let rows = rows.map(|(i, &hz)| Row::mode(i + 1, hz)).collect();
                    (lin.names, rows, f.derivatives)
                }
                Some((input, q, at)) => {
                    let r = response(&lin, input, q, at)?;
                    let (rows, d) = response_rows(&r, q.unit(), indices.len());
                    (lin.names, rows, d)
                }
            })
        });
        let (columns, rows, derivatives) = computed.map_err(err)?;
        let p: Vec<f64> = indices.iter().map(|&j| values[j]).collect();
        let table = table(&name, &rows, &derivatives, &p, &columns, normalized)?;
        Ok(Sensitivity {
            model: name,
            of,
            param_units: indices
                .iter()
                .map(|&j| file.parameters()[j].unit.clone())
                .collect(),
            param_values: p,
            columns,
            frequency_hz: request.map(|(_, _, at)| at),
            table,
            row_list: rows,
            normalized,
        })
    }
}
