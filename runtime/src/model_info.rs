//! The names and the operating point of a model: what the runtime knows of it besides its
//! matrices.

use crate::CoordinateKind;
use std::borrow::Cow;

/// What the runtime knows of a model besides its matrices.
///
/// Its fields are [`Cow`]s: a model `human_model!` generated borrows them from its constants
/// (its `INFO` is a `const`), and a model file read at run time owns them, so that they are
/// freed with the model. [`Model::info`](crate::Model::info) lends it; a linear system and a
/// mass-and-stiffness share it (`Arc<ModelInfo>`, as
/// [`LinearSystem::info`](crate::LinearSystem::info)); errors and results keep their own
/// copies of the names they quote.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    /// Public name, e.g. `thesis-9dof`.
    pub name: Cow<'static, str>,
    /// What the model is.
    pub description: Cow<'static, str>,
    /// Coordinate names, in matrix order.
    pub coordinates: Cow<'static, [Cow<'static, str>]>,
    /// Coordinate kinds, in matrix order.
    pub kinds: Cow<'static, [CoordinateKind]>,
    /// Support names; each has two displacement variables, x then z.
    pub supports: Cow<'static, [Cow<'static, str>]>,
    /// Spring names.
    pub springs: Cow<'static, [Cow<'static, str>]>,
    /// Whether each spring's stretch is a length (its force in N) or an angle (N*m).
    pub spring_kinds: Cow<'static, [CoordinateKind]>,
    /// The force `k s` each spring carries at the operating point, positive in tension (N,
    /// or N*m for a torsional spring).
    pub spring_forces: Cow<'static, [f64]>,
    /// Output names.
    pub outputs: Cow<'static, [Cow<'static, str>]>,
    /// The operating point, SI: the static equilibrium the matrices are taken at (for the
    /// model's literal parameter values).
    pub operating_point: Cow<'static, [f64]>,
    /// The declared configuration, SI: the `operating_point` as written (unlisted
    /// coordinates zero).
    pub declared_point: Cow<'static, [f64]>,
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

/// Names of a [`ModelInfo`] as owned strings, for an error or a result that keeps them.
pub(crate) fn owned(names: &[Cow<'_, str>]) -> Vec<String> {
    names.iter().map(|n| n.to_string()).collect()
}
