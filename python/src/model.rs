//! `humanvib.Model`: a model compiled from its model file, its names and values, its
//! matrices, and the model at other parameter values.

use humanvib::model_file::FileModel;
use humanvib::{LinearSystem, Model as _};
use numpy::PyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;

use crate::arrays::matrix;
use crate::errors::unsound;

/// A model: its names, parameters (SI) and static equilibrium, its matrices at that
/// equilibrium, and what is computed from them (`modes()`, `frf(...)`,
/// `state_space(...)`). Made by `humanvib.model`, `load` or `parse`; immutable:
/// `with_parameters` gives a new model.
///
/// >>> import humanvib
/// >>> m = humanvib.model("fairley-griffin-1989")
/// >>> m.coordinates, m.supports
/// (['z'], ['seat'])
/// >>> m.mass.shape
/// (1, 1)
#[pyclass(frozen, module = "humanvib")]
pub struct Model {
    pub(crate) file: FileModel,
    pub(crate) system: LinearSystem,
    /// Where its text is, for a fitted model's file (`FitResult.write`).
    pub(crate) origin: Option<Origin>,
}

/// Where a model's text comes from: what a fitted model's file is written from.
#[derive(Clone, Debug)]
pub enum Origin {
    /// A built-in model, by name.
    Builtin(String),
    /// A model file, by path (without `:VARIANT`).
    File(String),
    /// A text given to `parse`, and the name its messages give.
    Text {
        /// The name.
        name: String,
        /// The text.
        text: std::sync::Arc<str>,
    },
}

impl Origin {
    /// The model text's file name and the text, read again for a model file (as `humanvib
    /// fit --out` reads it).
    pub fn source(&self) -> Result<(String, String), String> {
        match self {
            Origin::Builtin(name) => humanvib_models::source(name)
                .map(|(file, text)| (file.to_string(), text.to_string()))
                .ok_or_else(|| format!("`{name}` is not a built-in model")),
            Origin::File(path) => humanvib::input::read_capped(
                std::path::Path::new(path),
                humanvib::input::MODEL_FILE_LIMIT,
                "a model file",
            )
            .map(|text| (path.clone(), text))
            .map_err(|e| format!("cannot read {path}: {e}")),
            Origin::Text { name, text } => Ok((name.clone(), text.to_string())),
        }
    }
}

impl Model {
    /// The model of `file` at its parameter values, its text at `origin`.
    pub fn with_origin(file: FileModel, origin: Option<Origin>) -> Model {
        let system = file.linear_system();
        Model {
            file,
            system,
            origin,
        }
    }

    /// The model's name.
    pub fn name_str(&self) -> &str {
        &self.file.info().name
    }
}

/// A model's names (its coordinates, supports, outputs or springs) as string slices.
fn names<'a>(list: &'a [Cow<'_, str>]) -> Vec<&'a str> {
    list.iter().map(|n| n.as_ref()).collect()
}

/// A dict of `names` to `values`, in the model's order (a dict keeps its insertion order).
fn by_name<'py, 'a, T: IntoPyObject<'py> + Copy>(
    py: Python<'py>,
    names: impl IntoIterator<Item = &'a str>,
    values: impl IntoIterator<Item = T>,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (k, v) in names.into_iter().zip(values) {
        dict.set_item(k, v)?;
    }
    Ok(dict)
}

#[pymethods]
impl Model {
    /// The model's name, e.g. `thesis-9dof`.
    #[getter]
    fn name(&self) -> &str {
        self.name_str()
    }

    /// What the model is, as written in its model file.
    #[getter]
    fn description(&self) -> &str {
        &self.file.info().description
    }

    /// The coordinates' names, in matrix order.
    #[getter]
    fn coordinates(&self) -> Vec<&str> {
        names(&self.file.info().coordinates)
    }

    /// `length` or `angle`, per coordinate.
    #[getter]
    fn coordinate_kinds(&self) -> Vec<&'static str> {
        self.file.info().kinds.iter().map(|k| k.as_str()).collect()
    }

    /// The SI unit (`m` or `rad`) of each coordinate.
    #[getter]
    fn coordinate_units(&self) -> Vec<&'static str> {
        self.file.info().kinds.iter().map(|k| k.unit()).collect()
    }

    /// The parameters: name -> value (SI), in declaration order.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = self.file.parameters();
        by_name(
            py,
            p.iter().map(|p| p.name.as_str()),
            p.iter().map(|p| p.value),
        )
    }

    /// The parameters' SI units: name -> unit (`kg`, `N/m`, ...).
    #[getter]
    fn parameter_units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = self.file.parameters();
        by_name(
            py,
            p.iter().map(|p| p.name.as_str()),
            p.iter().map(|p| p.unit.as_str()),
        )
    }

    /// The supports' names; each has two displacement variables, x then z.
    #[getter]
    fn supports(&self) -> Vec<&str> {
        names(&self.file.info().supports)
    }

    /// `SUPPORT.x`, `SUPPORT.z` for each support: the columns of the support couplings.
    #[getter]
    fn support_variables(&self) -> Vec<String> {
        let info = self.file.info();
        info.supports
            .iter()
            .flat_map(|s| [format!("{s}.x"), format!("{s}.z")])
            .collect()
    }

    /// The outputs' names.
    #[getter]
    fn outputs(&self) -> Vec<&str> {
        names(&self.file.info().outputs)
    }

    /// The springs' names.
    #[getter]
    fn springs(&self) -> Vec<&str> {
        names(&self.file.info().springs)
    }

    /// The static equilibrium the matrices are taken at: coordinate -> value, in
    /// `coordinate_units`.
    #[getter]
    fn equilibrium<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let info = self.file.info();
        by_name(
            py,
            info.coordinates.iter().map(|c| c.as_ref()),
            self.file.operating_point().iter().copied(),
        )
    }

    /// The model at other parameter values (SI; those not named keep theirs): a new model,
    /// this one unchanged. Its equilibrium is found again where the model settles.
    ///
    /// >>> m = humanvib.model("fairley-griffin-1989")
    /// >>> heavier = m.with_parameters(m_suspended=2 * m.parameters["m_suspended"])
    /// >>> bool(heavier.mass[0, 0] == 2 * m.mass[0, 0])
    /// True
    #[pyo3(signature = (**values))]
    fn with_parameters(
        &self,
        py: Python<'_>,
        values: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Model> {
        let mut all: Vec<f64> = self.file.parameters().iter().map(|p| p.value).collect();
        let given: Vec<(String, f64)> = match values {
            Some(dict) => dict
                .iter()
                .map(|(k, v)| Ok((k.extract()?, v.extract()?)))
                .collect::<PyResult<_>>()?,
            None => Vec::new(),
        };
        for (name, value) in given {
            let i = self.file.parameter_index(&name).ok_or_else(|| {
                let names = self.file.parameters().iter().map(|p| p.name.as_str());
                PyValueError::new_err(format!(
                    "`{}` has no parameter `{name}`{}; its parameters are: {}",
                    self.name_str(),
                    humanvib::names::did_you_mean_aside(&name, names.clone()),
                    names.collect::<Vec<_>>().join(", ")
                ))
            })?;
            all[i] = value;
        }
        let file = &self.file;
        let changed = py.detach(|| file.with_parameters(&all));
        changed
            .map(|file| Model::with_origin(file, self.origin.clone()))
            .map_err(|e| unsound(py, &e))
    }

    /// The mass matrix M (SI), a new array.
    #[getter]
    fn mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.mass)
    }

    /// The stiffness matrix K (SI), a new array.
    #[getter]
    fn stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.stiffness)
    }

    /// The damping matrix C of the model's own dampers (SI), a new array.
    #[getter]
    fn damping<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.damping)
    }

    /// Mu: the coupling of the coordinates to the supports' accelerations (coordinates x
    /// `support_variables`).
    #[getter]
    fn support_mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.support_mass)
    }

    /// Ku: the coupling to the supports' displacements.
    #[getter]
    fn support_stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.support_stiffness)
    }

    /// Cu: the coupling to the supports' velocities.
    #[getter]
    fn support_damping<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.support_damping)
    }

    /// Muu: the inertia moving rigidly with the supports (support variables squared).
    #[getter]
    fn support_mass_uu<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.support_mass_uu)
    }

    /// Kuu: the support-support stiffness.
    #[getter]
    fn support_stiffness_uu<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.support_stiffness_uu)
    }

    /// Cuu: the support-support damping.
    #[getter]
    fn support_damping_uu<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.support_damping_uu)
    }

    /// Yq: the outputs' displacements by coordinate (outputs x coordinates).
    #[getter]
    fn output_coordinates<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.output_coordinates)
    }

    /// Yu: the outputs' displacements by support variable (outputs x support variables).
    #[getter]
    fn output_supports<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.system.output_supports)
    }

    /// The natural modes: undamped frequencies and mass-normalized shapes, and the damping
    /// ratios and damped frequencies with the model's own dampers (as `humanvib modes
    /// --json`).
    ///
    /// >>> modes = humanvib.model("thesis-9dof").modes()
    /// >>> len(modes.frequencies_hz)
    /// 9
    fn modes(&self, py: Python<'_>) -> PyResult<crate::modes::Modes> {
        crate::modes::modes(py, self.name_str(), &self.system)
    }

    /// The frequency response at `frequencies_hz` under the motion of the supports
    /// `input` (one name, or a list moving together) along `axis`: one complex value per
    /// frequency, as `humanvib frf` computes it. `quantity` is `transmissibility` (the
    /// output's acceleration over the supports', `output` required), `apparent-mass` (the
    /// supports' force over their acceleration, kg) or `impedance` (over their velocity,
    /// N s/m); `damping` None or `none` keeps the model's own dampers, `rayleigh:A,B` or
    /// `modal:ZETA` (`modal:Z1,Z2,...` one per mode) replaces them.
    ///
    /// >>> m = humanvib.model("fairley-griffin-1989")
    /// >>> h = m.frf([0.5, 5.0], input="seat", quantity="apparent-mass")
    /// >>> h.dtype
    /// dtype('complex128')
    // The keyword arguments are `humanvib frf`'s options.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (frequencies_hz, *, input, output=None, quantity="transmissibility", damping=None, axis="z"))]
    fn frf<'py>(
        &self,
        py: Python<'py>,
        frequencies_hz: numpy::PyArrayLike1<'py, f64, numpy::AllowTypeChange>,
        input: crate::response::Supports,
        output: Option<String>,
        quantity: &str,
        damping: Option<&str>,
        axis: &str,
    ) -> PyResult<Bound<'py, numpy::PyArray1<nalgebra::Complex<f64>>>> {
        let frequencies = frequencies_hz.as_slice()?.to_vec();
        let request = crate::response::Request::new(
            self.name_str(),
            &self.system,
            input,
            output,
            quantity,
            damping,
            axis,
        )?;
        let values = request.frf(py, self.name_str(), frequencies)?;
        Ok(crate::arrays::complex_vector(py, values))
    }

    /// The state-space form `x' = A x + B w`, `y = C x + D w` (as `humanvib matrices
    /// --state-space`): states `[q; q']` then each input's support displacement and
    /// velocity, inputs the support accelerations (each entry of `input` one input, a name
    /// or a list of supports moving together, or `a+b`), outputs the accelerations of
    /// `output` (every output when None).
    ///
    /// >>> ss = humanvib.model("fairley-griffin-1989").state_space(input="seat")
    /// >>> ss.a.shape
    /// (4, 4)
    #[pyo3(signature = (*, input, output=None, damping=None, axis="z"))]
    fn state_space(
        &self,
        py: Python<'_>,
        input: crate::response::Supports,
        output: Option<Vec<String>>,
        damping: Option<&str>,
        axis: &str,
    ) -> PyResult<crate::state_space::StateSpace> {
        crate::state_space::state_space(
            py,
            self.name_str(),
            &self.system,
            input,
            output,
            damping,
            axis,
        )
    }

    fn __repr__(&self) -> String {
        let info = self.file.info();
        format!(
            "<humanvib.Model '{}': {} coordinates, {} supports, {} outputs>",
            info.name,
            info.dof(),
            info.supports.len(),
            info.outputs.len()
        )
    }
}
