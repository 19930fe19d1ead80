//! Vectors and matrices handed to Python: always new NumPy arrays that own their data, so
//! that nothing a caller writes into one reaches the model.

use nalgebra::{Complex, DMatrix};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;

/// `m` as a new 2-D array (C order).
pub fn matrix<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn(m.shape(), |(i, j)| m[(i, j)]).into_pyarray(py)
}

/// The columns `columns` as a new 2-D array, one column each (rows x columns).
pub fn columns<'py>(py: Python<'py>, rows: usize, columns: &[&[f64]]) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((rows, columns.len()), |(i, j)| columns[j][i]).into_pyarray(py)
}

/// `v` as a new 1-D array.
pub fn vector<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// `v` as a new 1-D complex array.
pub fn complex_vector<'py>(
    py: Python<'py>,
    v: Vec<Complex<f64>>,
) -> Bound<'py, PyArray1<Complex<f64>>> {
    PyArray1::from_vec(py, v)
}

/// A `#[pymethods]` block of getters, each returning a new 1-D array of a `Vec<f64>` of the
/// class (`name => field.path;`, its doc comment above it), so that no caller's write
/// reaches the result.
macro_rules! array_getters {
    ($class:ty { $( $(#[$doc:meta])* $name:ident => $($field:ident).+ ; )* }) => {
        #[pyo3::pymethods]
        impl $class {
            $(
                $(#[$doc])*
                #[getter]
                fn $name<'py>(
                    &self,
                    py: pyo3::Python<'py>,
                ) -> pyo3::Bound<'py, numpy::PyArray1<f64>> {
                    $crate::arrays::vector(py, self.$($field).+.clone())
                }
            )*
        }
    };
}
pub(crate) use array_getters;
