//! The Python extension module `humanvib._humanvib`, which the package `humanvib`
//! (`python/humanvib/__init__.py`) re-exports: models by name, from files and from text,
//! their matrices, modes and frequency responses as NumPy arrays, and humanvib's errors as
//! Python exceptions. Built by maturin (`pip install ./python`); tested from Python
//! (`python/tests/`).

mod arrays;
mod errors;
mod fit;
mod iso;
mod model;
mod modes;
mod options;
mod population;
mod response;
mod sensitivity;
mod signal;
mod simulate;
mod state_space;
mod time;

use humanvib_models::lookup::{LookupError, choose_variant, file_variant, split_variant};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::{load_error, lookup_error};
use crate::model::{Model, Origin};

/// The built-in model `name` (`humanvib.models()` lists them), compiled from its model
/// file so that its parameters can change.
///
/// >>> humanvib.model("thesis-9dof").name
/// 'thesis-9dof'
#[pyfunction(name = "model")]
fn builtin_model(py: Python<'_>, name: &str) -> PyResult<Model> {
    let found = py.detach(|| humanvib_models::file_model(name));
    let origin = Some(Origin::Builtin(name.to_string()));
    found.map(|f| Model::with_origin(f, origin)).ok_or_else(|| {
        lookup_error(
            py,
            LookupError::UnknownModel {
                name: name.to_string(),
                known: humanvib_models::names(),
            },
        )
    })
}

/// The model in the model file `path` (`FILE.hvm`), or one variant of a file that
/// declares several (`FILE.hvm:VARIANT`). A file that does not compile raises
/// `ModelError` with the first mistake's `file`, `line` and `column`.
///
/// >>> humanvib.load("examples/models/fairley-griffin-1989.hvm").name
/// 'fairley-griffin-1989'
#[pyfunction]
fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Model> {
    let text = path
        .to_str()
        .ok_or_else(|| PyValueError::new_err(format!("path {path:?} is not valid UTF-8")))?;
    let (file, variant) = split_variant(text);
    let loaded = py.detach(|| file_variant(file, variant));
    let origin = Some(Origin::File(file.to_string()));
    loaded
        .map(|f| Model::with_origin(f, origin))
        .map_err(|e| lookup_error(py, e))
}

/// The model written in `text` (what a model file holds); `variant` chooses one of a
/// family, and `name` is the file name messages give (`ModelError.file`).
///
/// >>> m = humanvib.parse('''
/// ...     pub model Bouncer {
/// ...         parameters { m = 70 kg; k = 35 kN/m; }
/// ...         coordinates { z }
/// ...         supports { floor }
/// ...         bodies { body: point(m) at (0 m, z); }
/// ...         springs { k: body.z - floor.z; }
/// ...     }''')
/// >>> m.stiffness
/// array([[35000.]])
#[pyfunction]
#[pyo3(signature = (text, *, variant=None, name="<text>"))]
fn parse(py: Python<'_>, text: &str, variant: Option<&str>, name: &str) -> PyResult<Model> {
    let compiled = py.detach(|| humanvib::model_file::from_str(text, name));
    let models = compiled.map_err(|e| load_error(py, &e))?;
    let origin = Some(Origin::Text {
        name: name.to_string(),
        text: text.into(),
    });
    choose_variant(name, models, variant)
        .map(|f| Model::with_origin(f, origin))
        .map_err(|e| lookup_error(py, e))
}

/// The names of the built-in models.
///
/// >>> "thesis-11dof" in humanvib.models()
/// True
#[pyfunction]
fn models() -> Vec<&'static str> {
    humanvib_models::names()
}

/// The module: functions, classes and exceptions.
#[pymodule]
fn _humanvib(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(builtin_model, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(parse, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_class::<fit::FitResult>()?;
    m.add_class::<Model>()?;
    m.add_class::<modes::Modes>()?;
    m.add_class::<state_space::StateSpace>()?;
    m.add_function(wrap_pyfunction!(iso::weighting, m)?)?;
    m.add_function(wrap_pyfunction!(iso::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(iso::comfort_reactions, m)?)?;
    m.add_class::<iso::Evaluation>()?;
    m.add_class::<time::TimeResponse>()?;
    m.add_class::<simulate::Simulation>()?;
    m.add_function(wrap_pyfunction!(population::anthropometry, m)?)?;
    m.add_function(wrap_pyfunction!(population::population, m)?)?;
    m.add_class::<sensitivity::Sensitivity>()?;
    let py = m.py();
    m.add("ModelError", py.get_type::<errors::ModelError>())?;
    m.add("DataError", py.get_type::<errors::DataError>())?;
    Ok(())
}
