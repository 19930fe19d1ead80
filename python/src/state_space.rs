//! `Model.state_space(...)`: A, B, C, D and the names of states, inputs and outputs, as
//! `humanvib matrices --state-space` gives them.

use humanvib::response::{DampedSystem, Excitation};
use humanvib::state_space::{StateInput, StateOutput};
use numpy::PyArray2;
use pyo3::prelude::*;

use crate::arrays::matrix;
use crate::errors::response_error;
use crate::response::{Supports, axis, damping};

/// The state-space form `x' = A x + B w`, `y = C x + D w` of a model under support
/// accelerations.
///
/// >>> ss = humanvib.model("fairley-griffin-1989").state_space(input="seat")
/// >>> ss.states, ss.inputs
/// (['z', "z'", 'u[seat.z]', "u'[seat.z]"], ['a[seat.z]'])
#[pyclass(frozen, module = "humanvib")]
pub struct StateSpace {
    inner: humanvib::state_space::StateSpace,
}

/// The state-space form of the model `name` of `system` for `Model.state_space`'s arguments.
pub fn state_space(
    py: Python<'_>,
    name: &str,
    system: &humanvib::LinearSystem,
    input: Supports,
    output: Option<Vec<String>>,
    damping_text: Option<&str>,
    axis_text: &str,
) -> PyResult<StateSpace> {
    let err = |e| response_error(name, &e);
    let axis = axis(axis_text)?;
    let damped = DampedSystem::new(system, damping(damping_text)?).map_err(err)?;
    let inputs: Vec<StateInput> = input
        .0
        .iter()
        .map(|group| {
            StateInput::SupportAcceleration(Excitation::new(group.split('+').map(str::trim), axis))
        })
        .collect();
    let outputs: Vec<StateOutput> = match output {
        Some(names) => names
            .into_iter()
            .map(|o| StateOutput::Acceleration(o.into()))
            .collect(),
        None => system
            .info
            .outputs
            .iter()
            .map(|o| StateOutput::Acceleration(o.into()))
            .collect(),
    };
    let inner = py
        .detach(|| humanvib::state_space::StateSpace::new(&damped, &inputs, &outputs))
        .map_err(err)?;
    Ok(StateSpace { inner })
}

#[pymethods]
impl StateSpace {
    /// The state matrix A (states x states).
    #[getter]
    fn a<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.a)
    }

    /// The input matrix B (states x inputs).
    #[getter]
    fn b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.b)
    }

    /// The output matrix C (outputs x states).
    #[getter]
    fn c<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.c)
    }

    /// The feedthrough matrix D (outputs x inputs).
    #[getter]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.d)
    }

    /// The states: the coordinates `z1`, their rates `z1'`, then `u[seat.z]`, `u'[seat.z]`
    /// of each input.
    #[getter]
    fn states(&self) -> Vec<String> {
        self.inner.states.clone()
    }

    /// The inputs, e.g. `a[seat.z]` (m/s^2).
    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.inner.inputs.clone()
    }

    /// The outputs, e.g. `acc[head_z]` (m/s^2).
    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.inner.outputs.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "<humanvib.StateSpace: {} states, {} inputs, {} outputs>",
            self.inner.states.len(),
            self.inner.inputs.len(),
            self.inner.outputs.len()
        )
    }
}
