//! The JSON output of `modes --json`, `list --json` and `matrices --format json`.
//!
//! The key names are an interface that scripts rely on: keys may be added, never renamed.

use humanvib::damped_modes::{DampedMode, damped_modes_of};
use humanvib::modal::Modes;
use humanvib::{LinearSystem, ModelInfo};
use nalgebra::DMatrix;
use serde::Serialize;
use serde::ser::SerializeMap;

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
    /// The static equilibrium the matrices are taken at: coordinate -> value, in
    /// `coordinate_units`.
    pub equilibrium: ByName<f64>,
    /// Each spring's static force `k s` there, positive in tension: spring -> value, in N
    /// (N*m for a torsional spring, see `spring_force_units`).
    pub spring_forces_n: ByName<f64>,
    /// Each spring's force unit: spring -> `N` or `N*m`.
    pub spring_force_units: ByName<&'static str>,
    /// Natural frequencies in Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// Each mode's damping ratio with the model's own dampers (0 without dampers), entry i
    /// that of undamped mode i (`humanvib::damped_modes`, which says how a state eigenvalue
    /// is given to an undamped mode); above 1 for an overdamped mode.
    pub damping_ratios: Vec<f64>,
    /// Each mode's damped natural frequency, Hz (the natural frequencies without dampers),
    /// 0 for an overdamped mode.
    pub damped_frequencies_hz: Vec<f64>,
    /// Each mode's decay rates, 1/s: one (`zeta w`) for an underdamped mode, two (the
    /// slower first) for an overdamped one; `[0]` without dampers.
    pub decay_rates_per_s: Vec<Vec<f64>>,
    /// Output names.
    pub outputs: &'static [&'static str],
    /// Support names.
    pub supports: &'static [&'static str],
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
        let damped = damped(system, modes);
        ModesJson {
            model: info.name,
            description: reflowed(info.description),
            coordinates: info.coordinates,
            coordinate_kinds: info.kinds.iter().map(|k| k.as_str()).collect(),
            coordinate_units: info.kinds.iter().map(|k| k.unit()).collect(),
            equilibrium: equilibrium(info),
            spring_forces_n: spring_forces(info),
            spring_force_units: spring_force_units(info),
            frequencies_hz: modes.frequencies_hz(),
            damping_ratios: damped.iter().map(|m| m.damping_ratio).collect(),
            damped_frequencies_hz: damped.iter().map(|m| m.damped_frequency_hz).collect(),
            decay_rates_per_s: damped.iter().map(|m| m.decay_rates_per_s.clone()).collect(),
            outputs: info.outputs,
            supports: info.supports,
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

/// The damped modes with the model's dampers, entry i that of undamped mode i; without
/// dampers, or where the state matrix's eigenvalues cannot be had, the undamped modes
/// (ratio 0).
pub fn damped(system: &LinearSystem, modes: &Modes) -> Vec<DampedMode> {
    let undamped = || {
        modes
            .frequencies_hz()
            .into_iter()
            .map(|f| DampedMode {
                natural_frequency_hz: f,
                damping_ratio: 0.0,
                damped_frequency_hz: f,
                decay_rates_per_s: vec![0.0],
            })
            .collect()
    };
    if system.damping.iter().all(|v| *v == 0.0) {
        return undamped();
    }
    damped_modes_of(&system.damping, modes).unwrap_or_else(undamped)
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
    /// Output names.
    pub outputs: &'static [&'static str],
    /// Support names.
    pub supports: &'static [&'static str],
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
            outputs: info.outputs,
            supports: info.supports,
            description: reflowed(info.description),
        }
    }
}

/// A model's matrices (`humanvib matrices NAME --format json`).
#[derive(Debug, Serialize)]
pub struct MatricesJson {
    /// The model's name.
    pub model: &'static str,
    /// Coordinate names, in matrix order (the rows of every matrix).
    pub coordinates: &'static [&'static str],
    /// SI unit (`m` or `rad`), per coordinate.
    pub coordinate_units: Vec<&'static str>,
    /// The static equilibrium the matrices are taken at: coordinate -> value, in
    /// `coordinate_units`.
    pub equilibrium: ByName<f64>,
    /// Each spring's static force there: spring -> value, in N (N*m for a torsional
    /// spring, see `spring_force_units`).
    pub spring_forces_n: ByName<f64>,
    /// Each spring's force unit: spring -> `N` or `N*m`.
    pub spring_force_units: ByName<&'static str>,
    /// Support variable names, `SUPPORT.x`, `SUPPORT.z` per support (the columns of the
    /// support matrices).
    pub support_variables: Vec<String>,
    /// SI unit of each support variable (`m`).
    pub support_variable_units: Vec<&'static str>,
    /// M, row-major.
    pub mass: Vec<Vec<f64>>,
    /// K, row-major.
    pub stiffness: Vec<Vec<f64>>,
    /// C (the model's own dampers), row-major.
    pub damping: Vec<Vec<f64>>,
    /// Mu: support-acceleration coupling, row-major.
    pub support_mass: Vec<Vec<f64>>,
    /// Ku: support-displacement coupling, row-major.
    pub support_stiffness: Vec<Vec<f64>>,
    /// Cu: support-velocity coupling, row-major.
    pub support_damping: Vec<Vec<f64>>,
    /// Muu: inertia moving rigidly with the supports (support variables squared).
    pub support_mass_uu: Vec<Vec<f64>>,
    /// Kuu: support-support stiffness.
    pub support_stiffness_uu: Vec<Vec<f64>>,
    /// Cuu: support-support damping.
    pub support_damping_uu: Vec<Vec<f64>>,
}

impl MatricesJson {
    /// The matrices of `system`.
    pub fn new(system: &LinearSystem) -> Self {
        let info = &system.info;
        MatricesJson {
            model: info.name,
            coordinates: info.coordinates,
            coordinate_units: info.kinds.iter().map(|k| k.unit()).collect(),
            equilibrium: equilibrium(info),
            spring_forces_n: spring_forces(info),
            spring_force_units: spring_force_units(info),
            support_variables: support_variables(info),
            support_variable_units: vec!["m"; info.support_vars()],
            mass: row_major(&system.mass),
            stiffness: row_major(&system.stiffness),
            damping: row_major(&system.damping),
            support_mass: row_major(&system.support_mass),
            support_stiffness: row_major(&system.support_stiffness),
            support_damping: row_major(&system.support_damping),
            support_mass_uu: row_major(&system.support_mass_uu),
            support_stiffness_uu: row_major(&system.support_stiffness_uu),
            support_damping_uu: row_major(&system.support_damping_uu),
        }
    }
}

/// Values by name, serialized as a JSON object in the model's order.
#[derive(Debug)]
pub struct ByName<T>(pub Vec<(&'static str, T)>);

impl<T: Serialize> Serialize for ByName<T> {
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
            .copied()
            .zip(info.operating_point.iter().copied())
            .collect(),
    )
}

/// The springs' static forces by spring.
pub fn spring_forces(info: &ModelInfo) -> ByName<f64> {
    ByName(
        info.springs
            .iter()
            .copied()
            .zip(info.spring_forces.iter().copied())
            .collect(),
    )
}

/// The springs' force units by spring.
pub fn spring_force_units(info: &ModelInfo) -> ByName<&'static str> {
    ByName(
        info.springs
            .iter()
            .copied()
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
