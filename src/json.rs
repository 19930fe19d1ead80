//! The pieces of JSON the commands share: values by name as one object in the model's order
//! (the equilibrium, the springs' static forces and their units), the support variables'
//! names and matrices as arrays of rows. Each command's own JSON type is
//! in its file under `commands/`.
//!
//! The key names are an interface that scripts rely on: keys may be added, never renamed.

use std::borrow::Cow;

use humanvib::ModelInfo;
use nalgebra::DMatrix;
use serde::Serialize;
use serde::ser::SerializeMap;

/// Values by name, serialized as a JSON object in the model's order (or the order given).
#[derive(Debug)]
pub struct ByName<T, K = String>(pub Vec<(K, T)>);

impl<T: Serialize, K: Serialize> Serialize for ByName<T, K> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// The operating point by coordinate.
pub fn equilibrium(info: &ModelInfo) -> ByName<f64> {
    ByName(
        info.coordinates
            .iter()
            .map(|c| c.to_string())
            .zip(info.operating_point.iter().copied())
            .collect(),
    )
}

/// The springs' static forces by spring.
pub fn spring_forces(info: &ModelInfo) -> ByName<f64> {
    ByName(
        info.springs
            .iter()
            .map(|s| s.to_string())
            .zip(info.spring_forces.iter().copied())
            .collect(),
    )
}

/// The springs' force units by spring.
pub fn spring_force_units(info: &ModelInfo) -> ByName<&'static str> {
    ByName(
        info.springs
            .iter()
            .map(|s| s.to_string())
            .zip(info.spring_kinds.iter().map(|k| k.force_unit()))
            .collect(),
    )
}

/// `SUPPORT.x`, `SUPPORT.z` for each support, in the order of the support matrices'
/// columns.
pub fn support_variables(info: &ModelInfo) -> Vec<String> {
    info.supports
        .iter()
        .flat_map(|s| [format!("{s}.x"), format!("{s}.z")])
        .collect()
}

/// A model's names (its coordinates, supports, outputs or springs) as owned strings.
pub fn strings(names: &[Cow<'_, str>]) -> Vec<String> {
    names.iter().map(|n| n.to_string()).collect()
}

/// The rows of `m`, each as an array.
pub fn row_major(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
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
