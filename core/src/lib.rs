//! What humanvib runs at run time, apart from the model compiler: a model's [`Energies`]
//! and the [`State`] they are evaluated at, their dual-number [`linearize`](fn@linearize)ation
//! into [`Matrices`] at the operating point, the static equilibrium of the potential as
//! written and the operating point it decides ([`equilibrium`]), the nonlinear
//! equations of motion by Lagrange's equations ([`motion`]), the [`checks`] of a linearized
//! model, the assembly of M and K from specialized parts ([`assemble_mass_stiffness`]), and
//! small dense linear algebra ([`linalg`]); and the name [`names::closest`] to a misspelt
//! one, for every message that refuses a name.
//!
//! Both the compiler (`humanvib-engine`, at compile time) and the runtime (`humanvib`, for
//! other parameter values) use it; it depends on no parser.

pub mod checks;
pub mod coordinate;
pub mod description;
pub mod dual;
pub mod energies;
pub mod equilibrium;
pub mod linalg;
pub mod linearize;
pub mod mass_stiffness;
pub mod motion;
pub mod names;
pub mod spring_law;

pub use coordinate::CoordinateKind;
pub use energies::{Energies, State};
pub use linearize::{Layout, Linearization, Matrices, Parts, assemble, linearize};
pub use mass_stiffness::{MassStiffnessLinearization, MassStiffnessParts, assemble_mass_stiffness};
pub use spring_law::SpringLaw;
