//! The arguments of `Model.frf` and `Model.state_space` as the runtime's choices, refused
//! in the words of the command-line program's options, and the response computed.

use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
use nalgebra::Complex;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::response_error;

/// Supports named by one string or a list of strings.
pub struct Supports(pub Vec<String>);

impl<'a, 'py> FromPyObject<'a, 'py> for Supports {
    type Error = PyErr;
    fn extract(ob: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        names(ob, "input: expected a support's name or a list of names").map(Supports)
    }
}

/// One name or a list of names, else a `TypeError` saying `expected`.
pub fn names(ob: pyo3::Borrowed<'_, '_, PyAny>, expected: &str) -> PyResult<Vec<String>> {
    if let Ok(one) = ob.extract::<String>() {
        return Ok(vec![one]);
    }
    ob.extract::<Vec<String>>()
        .map_err(|_| pyo3::exceptions::PyTypeError::new_err(expected.to_string()))
}

/// `z` or `x`, as `--axis` takes it.
pub fn axis(text: &str) -> PyResult<Axis> {
    match text {
        "z" => Ok(Axis::Z),
        "x" => Ok(Axis::X),
        other => Err(PyValueError::new_err(format!(
            "axis: `{other}` is not a choice; expected z or x"
        ))),
    }
}

/// The damping `text` names, as `--damping` takes it: None, `none` or `model` the model's
/// own dampers, `rayleigh:ALPHA,BETA` or `modal:ZETA` (one per mode, `modal:Z1,Z2,...`)
/// in their place.
pub fn damping(text: Option<&str>) -> PyResult<Damping> {
    let Some(text) = text.map(str::trim) else {
        return Ok(Damping::Model);
    };
    // `zero` (the model's own dampers removed) is the runtime's, not a choice of the
    // command line's `--damping`.
    match text.parse::<Damping>() {
        Ok(Damping::Zero) | Err(_) => Err(PyValueError::new_err(format!(
            "damping: `{text}`: expected `none` (the model's own dampers), \
             `rayleigh:ALPHA,BETA` or `modal:ZETA`"
        ))),
        Ok(d) => Ok(d),
    }
}

/// The quantity `text` names (`transmissibility`, `apparent-mass` or `impedance`, as
/// `--quantity` takes it) for the model `name` with outputs `outputs`; a transmissibility
/// needs its `output`.
pub fn quantity(
    name: &str,
    outputs: &[std::borrow::Cow<'_, str>],
    text: &str,
    output: Option<String>,
) -> PyResult<Quantity> {
    Ok(match text {
        "transmissibility" => Quantity::Transmissibility {
            output: output
                .ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "output is required for the transmissibility; the outputs of \
                         `{name}` are: {}",
                        outputs.join(", ")
                    ))
                })?
                .into(),
        },
        "apparent-mass" => Quantity::ApparentMass,
        "impedance" => Quantity::Impedance,
        other => {
            return Err(PyValueError::new_err(format!(
                "quantity: `{other}` is not a choice; expected transmissibility, \
                 apparent-mass or impedance"
            )));
        }
    })
}

/// A frequency response asked for: the input, the quantity, the damped system.
pub struct Request {
    input: Input,
    quantity: Quantity,
    system: DampedSystem,
}

impl Request {
    /// The request of `Model.frf`'s arguments for the model `name` of `system`.
    pub fn new(
        name: &str,
        system: &humanvib::LinearSystem,
        input: Supports,
        output: Option<String>,
        quantity: &str,
        damping_text: Option<&str>,
        axis_text: &str,
    ) -> PyResult<Request> {
        let quantity = self::quantity(name, &system.info.outputs, quantity, output)?;
        let system = DampedSystem::new(system, damping(damping_text)?)
            .map_err(|e| response_error(name, &e))?;
        let input = Input::Support(Excitation::new(&input.0, axis(axis_text)?));
        Ok(Request {
            input,
            quantity,
            system,
        })
    }

    /// The response at `frequencies` (Hz), computed without the GIL.
    pub fn frf(
        &self,
        py: Python<'_>,
        name: &str,
        frequencies: Vec<f64>,
    ) -> PyResult<Vec<Complex<f64>>> {
        let response = py.detach(|| {
            let grid = FrequencyGrid::from_frequencies(frequencies)?;
            self.system
                .frequency_response(&self.input, &self.quantity, &grid, Method::Auto)
        });
        response
            .map(|r| r.values)
            .map_err(|e| response_error(name, &e))
    }
}
