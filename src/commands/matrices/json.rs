//! The JSON of `humanvib matrices NAME --format json`. Keys are an interface: add, never
//! rename.

use humanvib::LinearSystem;
use serde::Serialize;

use crate::json::{
    ByName, equilibrium, row_major, spring_force_units, spring_forces, support_variables,
};

/// A model's matrices (`humanvib matrices NAME --format json`).
#[derive(Debug, Serialize)]
pub struct MatricesJson {
    /// The model's name.
    pub model: String,
    /// Coordinate names, in matrix order (the rows of every matrix).
    pub coordinates: Vec<String>,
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
            model: info.name.to_string(),
            coordinates: crate::json::strings(&info.coordinates),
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
