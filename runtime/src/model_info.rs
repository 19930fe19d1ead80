//! The names and the operating point of a model: what the runtime knows of it besides its
//! matrices.

use crate::CoordinateKind;

/// What the runtime knows of a model besides its matrices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelInfo {
    /// Public name, e.g. `thesis-9dof`.
    pub name: &'static str,
    /// What the model is.
    pub description: &'static str,
    /// Coordinate names, in matrix order.
    pub coordinates: &'static [&'static str],
    /// Coordinate kinds, in matrix order.
    pub kinds: &'static [CoordinateKind],
    /// Support names; each has two displacement variables, x then z.
    pub supports: &'static [&'static str],
    /// Spring names.
    pub springs: &'static [&'static str],
    /// Whether each spring's stretch is a length (its force in N) or an angle (N*m).
    pub spring_kinds: &'static [CoordinateKind],
    /// The force `k s` each spring carries at the operating point, positive in tension (N,
    /// or N*m for a torsional spring).
    pub spring_forces: &'static [f64],
    /// Output names.
    pub outputs: &'static [&'static str],
    /// The operating point, SI: the static equilibrium the matrices are taken at (for the
    /// model's literal parameter values).
    pub operating_point: &'static [f64],
    /// The declared configuration, SI: the `operating_point` as written (unlisted
    /// coordinates zero).
    pub declared_point: &'static [f64],
    /// Whether the operating point is the equilibrium reached from `declared_point` (no
    /// `operating_point` section, or `operating_point settle`); else it is `declared_point`
    /// itself, checked to be an equilibrium.
    pub settle: bool,
    /// Whether zero-stiffness modes are accepted.
    pub allow_free_modes: bool,
}

impl ModelInfo {
    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }
    /// Number of support displacement variables.
    pub fn support_vars(&self) -> usize {
        2 * self.supports.len()
    }
}
