//! # humanvib
//!
//! Vibration of the human body, from a model written once. A model is declared with
//! [`human_model!`]: bodies, coordinates, joints, springs, supports and gravity, with units.
//! The macro derives the model's energies, linearizes them with dual numbers at compile time,
//! checks the result (a model that is wrong does not compile) and emits the mass and
//! stiffness matrices as constants. This crate solves them: natural frequencies and mode
//! shapes ([`modal`]).
//!
//! ```
//! use humanvib::{human_model, Model};
//!
//! human_model! {
//!     /// A mass on a spring, standing on the floor.
//!     pub model Bouncer {
//!         parameters { m = 70 kg; k = 35 kN/m; }
//!         gravity 9.81 m/s^2 along -z;
//!         coordinates { z }
//!         supports { floor }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - floor.z; }
//!     }
//! }
//!
//! let modes = Bouncer.linear_system().modes().unwrap();
//! let f = (35_000.0f64 / 70.0).sqrt() / (2.0 * std::f64::consts::PI);
//! assert!((modes.frequencies_hz()[0] - f).abs() < 1e-9 * f);
//! ```
//!
//! Features: `model-files` (default) reads models from text at run time ([`model_file`]);
//! `serde` (off by default) derives `serde::Serialize` on the result types, so that results
//! can be stored: the modes, damped modes, frequency and time responses, simulations and
//! their stats, fit reports, sensitivities, state spaces, energies, powers and ISO 2631-1
//! evaluations, with nalgebra's vectors and matrices through its own `serde-serialize`.
//! All but one also derive `serde::Deserialize`: a frequency response, whose quantity and
//! unit are the library's own words (`&'static str`), is written only. The command-line
//! program's JSON is its own format, not this one.

// Generated code names this crate `::humanvib`; inside the crate that name is `self`.
extern crate self as humanvib;

pub mod damped_modes;
#[cfg(feature = "model-files")]
pub mod equations;
#[cfg(feature = "model-files")]
mod file_energies;
#[cfg(feature = "model-files")]
pub mod fit;
mod generated;
mod hooks;
pub mod input;
pub mod iso2631;
pub mod measured;
pub mod modal;
#[cfg(feature = "model-files")]
pub mod model_file;
mod model_info;
#[cfg(feature = "model-files")]
pub mod model_write;
pub mod motion;
mod parameter_values;
pub mod power;
pub mod random;
pub mod response;
#[cfg(feature = "model-files")]
pub mod sensitivity;
pub mod simulate;
pub mod snapshot;
pub mod state_space;
mod system;
pub mod typed_names;

pub use humanvib_core::CoordinateKind;
pub use humanvib_core::checks::Diagnostic;
pub use humanvib_core::description::{self, Description};
/// The name closest to a misspelt one, for "did you mean `k3`?" in messages.
pub use humanvib_core::names;
// Not inlined: an inlined copy would show its fields as nalgebra's expanded
// `Matrix<f64, Dyn, Dyn, VecStorage<..>>`; the core's own page shows `DMatrix<f64>`.
#[doc(no_inline)]
pub use humanvib_core::Matrices;
/// The language it reads is documented in [`language`].
pub use humanvib_macros::human_model;
pub use model_info::ModelInfo;
/// The matrix library of every matrix here (`DMatrix`), and of the constants generated
/// models hold (`SMatrix`): re-exported so that users name the same version's types.
pub use nalgebra;
pub use parameter_values::ParameterValues;
pub use system::{LinearSystem, MassStiffness, Model, ModelError};
pub use typed_names::{CoordinateName, OutputName, ParameterName, SupportName};

/// What generated code needs; not part of the public API: the energies a model implements
/// and the state they are evaluated at, and the constructors and checks it calls.
#[doc(hidden)]
pub mod __private {
    pub use crate::generated::{Generated, Recompiled};
    pub use crate::hooks::{
        check_parameters, linear_system_from_constants, linearize_checked, mass_stiffness_checked,
    };
    pub use crate::motion::{
        energy_checked, motion_arrays, motion_checked, motion_checked_into, outputs_checked,
        springs_checked,
    };
    pub use crate::power::power_checked;
    pub use humanvib_core::{Energies, MassStiffnessParts, SpringLaw, State};
    pub use nalgebra;
    pub use num_dual;
}

/// The language reference: what a `human_model!` declaration (or a model file) may hold and
/// what it means. Its Rust examples compile and run as doctests, so it cannot drift from the
/// language.
///
#[doc = include_str!("../../docs/language.md")]
pub mod language {}

/// The tutorial: a first model, step by step, to its modes, responses, time simulation and
/// snapshot tests. Its Rust examples compile and run as doctests.
///
#[doc = include_str!("../../docs/tutorial.md")]
// Its snapshot test is shown as the user's crate writes it, with `#[test]`.
#[allow(clippy::test_attr_in_doctest)]
pub mod tutorial {}

/// The calibration guide: measured data, sensitivities, and fitting a model's parameters to
/// measurements, from the command line and from Rust ([`fit::Fit`]). Its Rust examples
/// compile and run as doctests.
///
#[doc = include_str!("../../docs/calibration.md")]
pub mod calibration {}

// The README's Rust example compiles and runs as a doctest too.

#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct Readme;
