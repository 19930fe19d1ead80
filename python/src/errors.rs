//! humanvib's errors as Python exceptions: `ModelError` for a model text or a model that is
//! not sound (with `file`, `line` and `column` where the text is at fault), `DataError` for
//! measured data, `ValueError` for an argument the call cannot take. Messages are the
//! command-line program's.

use humanvib::model_file::LoadError;
use humanvib_models::lookup::LookupError;
use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    humanvib,
    ModelError,
    PyException,
    "A model text that does not compile, or a model that is not sound at the parameter \
     values asked for. `file`, `line` and `column` (1-based) name the first mistake's place \
     in a model text, and are None otherwise."
);
pyo3::create_exception!(
    humanvib,
    DataError,
    PyException,
    "Measured data or a record that cannot be used: a file that cannot be read, a column \
     or a value that is wrong. The message names the file, line and column; `file`, \
     `line` and `column` (1-based) hold them, None where not known (`line` and `column` \
     for data given as arrays, whose message names the array and the index)."
);

/// `err` with its `file`, `line` and `column` set (None where not known).
fn placed(py: Python<'_>, err: PyErr, file: Option<&str>, place: Option<(usize, usize)>) -> PyErr {
    let value = err.value(py);
    let set = || -> PyResult<()> {
        value.setattr("file", file)?;
        value.setattr("line", place.map(|p| p.0))?;
        value.setattr("column", place.map(|p| p.1))?;
        Ok(())
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// An exception of type `E` with `message`, and `file`, `line`, `column` set (None where
/// not known).
pub fn error_at<E: pyo3::PyTypeInfo>(
    py: Python<'_>,
    message: String,
    file: Option<&str>,
    place: Option<(usize, usize)>,
) -> PyErr {
    placed(py, PyErr::new::<E, _>(message), file, place)
}

/// A `ModelError` with `message`, and `file`, `line`, `column` set (None where not known).
pub fn model_error(
    py: Python<'_>,
    message: String,
    file: Option<&str>,
    place: Option<(usize, usize)>,
) -> PyErr {
    error_at::<ModelError>(py, message, file, place)
}

/// A measured-data file refused: its message (`file:line:column: problem`), and the place.
pub fn measured_error(py: Python<'_>, e: &humanvib::measured::MeasuredError) -> PyErr {
    use humanvib::measured::MeasuredError;
    let (file, place) = match e {
        MeasuredError::At {
            path, line, column, ..
        } => (path, Some((*line, *column))),
        MeasuredError::Read { path, .. } => (path, None),
        _ => return DataError::new_err(e.to_string()),
    };
    let file = file.display().to_string();
    error_at::<DataError>(py, e.to_string(), Some(&file), place)
}

/// A model file refused: its message, and the first mistake's place.
pub fn load_error(py: Python<'_>, e: &LoadError) -> PyErr {
    let file = match e {
        LoadError::Text(m) => Some(m.path.clone()),
        LoadError::Read { path, .. } => Some(path.display().to_string()),
        _ => None,
    };
    let place = e.errors().first().map(|t| (t.line, t.column));
    model_error(py, e.to_string(), file.as_deref(), place)
}

/// A lookup's refusal: a model file's as [`load_error`], a name or variant as `ValueError`.
pub fn lookup_error(py: Python<'_>, e: LookupError) -> PyErr {
    match &e {
        LookupError::ModelFile(load) => load_error(py, load),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// A model that is not sound at the values asked for (no place in a text).
pub fn unsound(py: Python<'_>, e: &humanvib::ModelError) -> PyErr {
    model_error(py, e.to_string(), None, None)
}

/// A `ValueError` of a response of `model`, worded as `humanvib frf` words it.
pub fn response_error(model: &str, e: &humanvib::response::ResponseError) -> PyErr {
    PyValueError::new_err(format!("`{model}`: {e}"))
}

/// The runtime's refusal to compute modes, as `humanvib modes` words it.
pub fn modal_error(model: &str, e: &humanvib::modal::ModalError) -> PyErr {
    PyValueError::new_err(format!("cannot compute the modes of `{model}`: {e}"))
}
