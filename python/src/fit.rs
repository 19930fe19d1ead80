//! `humanvib.fit`: a model's parameters fitted to measured frequency responses, as `humanvib
//! fit` fits them (the same options, by the same names, with the same defaults), the data
//! given as CSV files or as arrays; the result is a [`FitResult`].

mod data;
mod result;

use humanvib::Model as _;
use humanvib::fit::{Bounds, DataSet, FitError, FitOptions, fit_from};
use humanvib::measured::MeasuredQuantity;
use humanvib::response::{Excitation, Quantity};
use humanvib::sensitivity::SensitivityError;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub use result::FitResult;

use crate::errors::{DataError, error_at, model_error};
use crate::model::Model;
use crate::response::Supports;

/// One name for every data set, or one each.
pub struct PerSet(Vec<String>);

impl<'a, 'py> FromPyObject<'a, 'py> for PerSet {
    type Error = PyErr;
    fn extract(ob: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        crate::response::names(ob, "expected a name or a list of names").map(PerSet)
    }
}

/// The quantity of a measured set as `quantity=` names it.
fn measured_quantity(text: &str) -> PyResult<MeasuredQuantity> {
    match text {
        "transmissibility" => Ok(MeasuredQuantity::Transmissibility),
        "apparent-mass" => Ok(MeasuredQuantity::ApparentMass),
        "impedance" => Ok(MeasuredQuantity::Impedance),
        other => Err(PyValueError::new_err(format!(
            "quantity: `{other}` is not a choice; expected transmissibility, apparent-mass \
             or impedance"
        ))),
    }
}

/// `quantity=`'s spelling of a measured quantity.
fn quantity_name(q: MeasuredQuantity) -> &'static str {
    match q {
        MeasuredQuantity::Transmissibility => "transmissibility",
        MeasuredQuantity::ApparentMass => "apparent-mass",
        MeasuredQuantity::Impedance => "impedance",
    }
}

/// Each data set's output: its own, else `output=`'s one for every transmissibility or
/// the transmissibilities' in order (as `--output`).
fn outputs(
    quantities: &[MeasuredQuantity],
    own: &[Option<String>],
    given: &[String],
) -> PyResult<Vec<Option<String>>> {
    let wanted = quantities
        .iter()
        .zip(own)
        .filter(|(q, o)| **q == MeasuredQuantity::Transmissibility && o.is_none())
        .count();
    if given.len() > 1 && given.len() != wanted {
        return Err(PyValueError::new_err(format!(
            "{} outputs for {wanted} transmissibility data sets: give output= once for all, \
             or one per transmissibility data set",
            given.len()
        )));
    }
    let mut next = given.iter();
    Ok(quantities
        .iter()
        .zip(own)
        .map(|(q, o)| match (q, o) {
            (_, Some(o)) => Some(o.clone()),
            (MeasuredQuantity::Transmissibility, None) if given.len() == 1 => {
                Some(given[0].clone())
            }
            (MeasuredQuantity::Transmissibility, None) => next.next().cloned(),
            _ => None,
        })
        .collect())
}

/// `bounds=`: name -> (LO, HI), either side None.
fn bounds(given: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, Bounds)>> {
    let Some(dict) = given else {
        return Ok(Vec::new());
    };
    let mut out = Vec::with_capacity(dict.len());
    for (k, v) in dict.iter() {
        let name: String = k.extract()?;
        let bad = |why: &str| PyValueError::new_err(format!("bounds[{name:?}]: {why}"));
        let (lo, hi): (Option<f64>, Option<f64>) = v
            .extract()
            .map_err(|_| bad("expected (LO, HI), either None, e.g. (10e3, 80e3)"))?;
        if lo.is_some_and(|v| !v.is_finite()) || hi.is_some_and(|v| !v.is_finite()) {
            return Err(bad("a bound must be finite (None for no bound)"));
        }
        if let (Some(l), Some(h)) = (lo, hi)
            && l >= h
        {
            return Err(bad("LO must be below HI"));
        }
        out.push((name, Bounds { lo, hi }));
    }
    Ok(out)
}

/// The starting values: the model's, with `start=`'s in place.
fn starting_values(model: &Model, given: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<f64>> {
    let mut values: Vec<f64> = model.file.parameters().iter().map(|p| p.value).collect();
    for (k, v) in given.into_iter().flat_map(|d| d.iter()) {
        let name: String = k.extract()?;
        let value: f64 = v.extract()?;
        if !value.is_finite() {
            return Err(PyValueError::new_err(format!(
                "start[{name:?}]: {value} is not finite"
            )));
        }
        let j = humanvib::sensitivity::parameter_indices(&model.file, &[name.as_str()])
            .map_err(|e| PyValueError::new_err(format!("start[{name:?}]: {e}")))?[0];
        values[j] = value;
    }
    Ok(values)
}

/// A fit's refusal as the exception its cause calls for, worded as `humanvib fit` words it
/// (`MODEL: problem`).
fn fit_error(py: Python<'_>, model: &str, e: FitError) -> PyErr {
    let message = format!("{model}: {e}");
    match e {
        FitError::QuantityMismatch { .. } | FitError::TooFewData { .. } => {
            error_at::<DataError>(py, message, None, None)
        }
        FitError::Sensitivity(SensitivityError::Model(_)) => model_error(py, message, None, None),
        _ => PyValueError::new_err(message),
    }
}

/// Fits the parameters `free` of `model` to measured frequency responses, as `humanvib fit`
/// does, and returns a `FitResult` (the fitted model among it).
///
/// `data` is a list of data sets, each a CSV file's path (the format of
/// `docs/calibration.md`, as `--data`) or a dict of arrays: `frequencies_hz` and `modulus`
/// (SI: kg, 1 or N s/m), and optionally `phase_deg`, `sd` (the modulus's standard
/// deviation) or `weight`, `sd_phase_deg`, with `quantity` (`apparent-mass`,
/// `transmissibility` or `impedance`; else `quantity=`'s), `output` (a transmissibility's)
/// and `name` (the set's name in messages and results; `data[i]` when not given).
/// `input` names the moving supports (one excitation for every set), `quantity` the
/// quantity of every set or of each (default: a file's modulus unit's), `output` the output
/// of every transmissibility or of each, `axis` the direction; `bounds` maps a parameter to
/// `(LO, HI)` (SI, either None), `start` to its starting value (SI; default the model's);
/// `phase_weight` weighs a phase residual (radians) against a relative modulus residual;
/// `continuation=False` is `--no-continuation`. A fit that does not converge is returned
/// (`converged` False, the reason in `warnings`); the data's errors raise `DataError`, bad
/// arguments `ValueError`. The GIL is released while it fits.
///
/// >>> m = humanvib.load("docs/calibration/seated-2dof.hvm")
/// >>> r = humanvib.fit(m, data=["docs/calibration/seated-am.csv"], input="seat",
/// ...                  free=["k1", "c1", "k2", "c2"])
/// >>> r.converged, round(r.values["k2"] / 1e3)
/// (True, 181)
// The keyword arguments are `humanvib fit`'s options.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (model, *, data, input, free, quantity=None, output=None, axis="z",
                    bounds=None, start=None, phase_weight=1.0, continuation=true))]
pub fn fit(
    py: Python<'_>,
    model: PyRef<'_, Model>,
    data: Vec<Bound<'_, PyAny>>,
    input: Supports,
    free: Vec<String>,
    quantity: Option<PerSet>,
    output: Option<PerSet>,
    axis: &str,
    bounds: Option<Bound<'_, PyDict>>,
    start: Option<Bound<'_, PyDict>>,
    phase_weight: f64,
    continuation: bool,
) -> PyResult<FitResult> {
    let name = model.name_str();
    let input = excitation(&model, input, axis)?;
    let quantity = quantity.map_or(Vec::new(), |q| q.0);
    if quantity.len() > 1 && quantity.len() != data.len() {
        return Err(PyValueError::new_err(format!(
            "{} data sets but {} quantities: give quantity= once for all, or one per data set",
            data.len(),
            quantity.len()
        )));
    }
    let quantity: Vec<MeasuredQuantity> = quantity
        .iter()
        .map(|q| measured_quantity(q))
        .collect::<PyResult<_>>()?;
    let sets = data::sets(py, &data, &quantity)?;
    let quantities: Vec<MeasuredQuantity> = (0..sets.len())
        .map(|i| match quantity.len() {
            0 => sets[i].0.quantity,
            n => quantity[i.min(n - 1)],
        })
        .collect();
    let own: Vec<Option<String>> = sets.iter().map(|s| s.1.clone()).collect();
    let outputs = outputs(&quantities, &own, &output.map_or(Vec::new(), |o| o.0))?;
    let mut fitted = Vec::with_capacity(sets.len());
    for (((measured, _), q), output) in sets.into_iter().zip(&quantities).zip(outputs) {
        let quantity: Quantity =
            crate::response::quantity(name, &model.file.info().outputs, quantity_name(*q), output)?;
        fitted.push(DataSet {
            measured,
            input: input.clone(),
            quantity,
        });
    }
    let bounds = self::bounds(bounds.as_ref())?;
    if !phase_weight.is_finite() {
        return Err(PyValueError::new_err(format!(
            "phase_weight: {phase_weight} is not finite"
        )));
    }
    let options = FitOptions {
        phase_weight,
        continuation,
        ..FitOptions::default()
    };
    let start = starting_values(&model, start.as_ref())?;
    let file = &model.file;
    let report = py.detach(|| fit_from(file, &start, &free, &bounds, &fitted, &options));
    let report = report.map_err(|e| fit_error(py, name, e))?;
    FitResult::new(py, &model, &fitted, report)
}

/// The support motion of `input` along `axis`: each support named once.
fn excitation(model: &Model, input: Supports, axis: &str) -> PyResult<Excitation> {
    let input = input.0;
    if input.is_empty() {
        return Err(PyValueError::new_err(format!(
            "input is required; the supports of `{}` are: {}",
            model.name_str(),
            model.file.info().supports.join(", ")
        )));
    }
    if let Some(i) = (1..input.len()).find(|&i| input[..i].contains(&input[i])) {
        return Err(PyValueError::new_err(format!(
            "input names `{}` twice: the supports moving are one excitation for every data \
             set, given once (e.g. input=\"seat\" or input=[\"seat\", \"floor\"])",
            input[i]
        )));
    }
    Ok(Excitation::new(&input, crate::response::axis(axis)?))
}
