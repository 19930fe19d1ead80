//! Keyword arguments checked as the command line checks its options: a number that must be
//! finite, a word from a list of choices.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// `value` as a finite number, refused naming `what`.
pub fn finite(what: &str, value: f64) -> PyResult<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(PyValueError::new_err(format!(
            "{what}: `{value}` is not finite"
        )))
    }
}

/// The value of the choice `text` among `choices` (word, value) of the argument `option`,
/// refused naming them.
pub fn choice<T: Copy>(option: &str, text: &str, choices: &[(&str, T)]) -> PyResult<T> {
    match choices.iter().find(|(word, _)| *word == text) {
        Some(&(_, value)) => Ok(value),
        None => {
            let words: Vec<&str> = choices.iter().map(|(w, _)| *w).collect();
            Err(PyValueError::new_err(format!(
                "{option}: `{text}` is not a choice; expected {}",
                words.join(" or ")
            )))
        }
    }
}
