//! The JSON output of `modes --json` and `list --json`.
//!
//! The key names are an interface that scripts rely on: keys may be added, never renamed.

use humanvib::modal::Modes;
use humanvib::{LinearSystem, ModelInfo};
use nalgebra::DMatrix;
use serde::Serialize;

use crate::text::reflowed;

/// One model's matrices and modes (`humanvib modes NAME --json`).
#[derive(Debug, Serialize)]
pub struct ModesJson {
    /// The model's name.
    pub model: &'static str,
    /// What the model is (paragraphs separated by a blank line).
    pub description: String,
    /// Coordinate names, in matrix order.
    pub coordinates: &'static [&'static str],
    /// `length` or `angle`, per coordinate.
    pub coordinate_kinds: Vec<&'static str>,
    /// SI unit (`m` or `rad`), per coordinate.
    pub coordinate_units: Vec<&'static str>,
    /// Natural frequencies in Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// Mass matrix, row-major, SI.
    pub mass: Vec<Vec<f64>>,
    /// Stiffness matrix, row-major, SI.
    pub stiffness: Vec<Vec<f64>>,
    /// One unit-max shape per mode (largest entry exactly +1), in frequency order.
    pub mode_shapes: Vec<Vec<f64>>,
    /// The same modes mass-normalized (`φᵀ M φ = 1`).
    pub mass_normalized_shapes: Vec<Vec<f64>>,
    /// Relative residual of each mode.
    pub residuals: Vec<f64>,
}

impl ModesJson {
    /// Collects the JSON object of a model from its system and modes.
    pub fn new(system: &LinearSystem, modes: &Modes) -> Self {
        let info = &system.info;
        ModesJson {
            model: info.name,
            description: reflowed(info.description),
            coordinates: info.coordinates,
            coordinate_kinds: info.kinds.iter().map(|k| k.as_str()).collect(),
            coordinate_units: info.kinds.iter().map(|k| k.unit()).collect(),
            frequencies_hz: modes.frequencies_hz(),
            mass: row_major(&system.mass),
            stiffness: row_major(&system.stiffness),
            mode_shapes: modes
                .modes
                .iter()
                .map(|m| m.unit_shape.iter().copied().collect())
                .collect(),
            mass_normalized_shapes: modes
                .modes
                .iter()
                .map(|m| m.shape.iter().copied().collect())
                .collect(),
            residuals: modes.modes.iter().map(|m| m.residual).collect(),
        }
    }
}

/// One entry of `humanvib list --json`.
#[derive(Debug, Serialize)]
pub struct ListEntry {
    /// The model's name.
    pub name: &'static str,
    /// Number of coordinates.
    pub dof: usize,
    /// Coordinate names, in matrix order.
    pub coordinates: &'static [&'static str],
    /// What the model is (paragraphs separated by a blank line).
    pub description: String,
}

impl ListEntry {
    /// The entry of a model.
    pub fn new(info: &ModelInfo) -> Self {
        ListEntry {
            name: info.name,
            dof: info.dof(),
            coordinates: info.coordinates,
            description: reflowed(info.description),
        }
    }
}

/// The rows of `m`, each as an array.
fn row_major(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_major_keeps_rows() {
        let m = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(
            row_major(&m),
            vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0]]
        );
    }
}
