//! The nonlinear equations of motion of a model, `M(q) q'' = f(q, q', u, u', u'')`: the mass
//! matrix and the generalized forces at any state, exact (Lagrange's equations over the
//! model's generated energies with second-order dual numbers; the potential exactly as
//! written, natural lengths and pretensions included). Every generated parameter type has
//! a `motion(&state)` method.
//!
//! ```
//! use humanvib::motion::MotionState;
//! use humanvib::human_model;
//!
//! human_model! {
//!     /// A 2 kg pendulum of 0.5 m.
//!     pub model Pendulum {
//!         parameters { m = 2 kg; l = 0.5 m; }
//!         gravity 9.81 m/s^2 along -z;
//!         coordinates { th: angle }
//!         supports { pivot }
//!         bodies { bob: point(m); }
//!         joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
//!     }
//! }
//!
//! let rest = [0.0, 0.0];
//! let state = MotionState { q: &[1.0], qd: &[3.0], u: &rest, ud: &rest, udd: &rest };
//! let m = PendulumParams::default().motion(&state).unwrap();
//! // m l^2 th'' = -m g l sin th.
//! assert!((m.mass[(0, 0)] - 0.5).abs() < 1e-15);
//! assert!((m.force[0] + 9.81 * 1f64.sin()).abs() < 1e-12);
//! assert!(PendulumParams::default().motion(&MotionState { q: &[], ..state }).is_err());
//! ```

use crate::system::ModelInfo;
pub use humanvib_core::motion::{Motion, MotionState};
use humanvib_core::{Energies, State};

/// A state the equations of motion cannot be evaluated at.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StateError {
    /// A part of the state has the wrong number of entries.
    #[error("model `{model}`: the state's `{part}` has {found} entries; the model has {expected}")]
    Length {
        /// The model's name.
        model: &'static str,
        /// `q`, `qd`, `u`, `ud` or `udd`.
        part: &'static str,
        /// What the model has: its coordinates, or twice its supports.
        expected: usize,
        /// What the state has.
        found: usize,
    },
    /// An entry is NaN or infinite.
    #[error("model `{model}`: the state's `{part}[{index}]` is not finite ({value})")]
    NotFinite {
        /// The model's name.
        model: &'static str,
        /// `q`, `qd`, `u`, `ud` or `udd`.
        part: &'static str,
        /// The entry.
        index: usize,
        /// Its value.
        value: f64,
    },
}

/// The mechanical energy of a model at one state, J: kinetic `T(q, q', u, u')` and potential
/// `V(q, u) = V_g + sum 1/2 k s^2`, exactly as written (natural lengths and pretensions
/// count), so that `T + V` is conserved by an undamped model whose supports are still.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy {
    /// Kinetic energy `T`, J.
    pub kinetic: f64,
    /// Potential energy `V`, J: gravity's and the springs'.
    pub potential: f64,
}

impl Energy {
    /// `T + V`, J.
    ///
    /// ```
    /// let e = humanvib::motion::Energy { kinetic: 1.5, potential: -0.5 };
    /// assert_eq!(e.total(), 1.0);
    /// ```
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential
    }
}

/// Refuses a state of the wrong size or with an entry that is not finite.
fn check_state(info: &ModelInfo, state: &MotionState<'_>) -> Result<(), StateError> {
    let (n, s) = (info.dof(), info.support_vars());
    for (part, values, expected) in [
        ("q", state.q, n),
        ("qd", state.qd, n),
        ("u", state.u, s),
        ("ud", state.ud, s),
        ("udd", state.udd, s),
    ] {
        if values.len() != expected {
            return Err(StateError::Length {
                model: info.name,
                part,
                expected,
                found: values.len(),
            });
        }
        if let Some(index) = values.iter().position(|v| !v.is_finite()) {
            return Err(StateError::NotFinite {
                model: info.name,
                part,
                index,
                value: values[index],
            });
        }
    }
    Ok(())
}

/// The equations of motion of generated energies, after checking the state; called by
/// generated code.
#[doc(hidden)]
pub fn motion_checked<E: Energies>(
    energies: &E,
    info: &'static ModelInfo,
    state: &MotionState<'_>,
) -> Result<Motion, StateError> {
    check_state(info, state)?;
    Ok(humanvib_core::motion::motion(energies, state))
}

/// The outputs `y(q, u)` of generated energies, nonlinear, after checking `q` and `u`;
/// called by generated code.
#[doc(hidden)]
pub fn outputs_checked<E: Energies>(
    energies: &E,
    info: &'static ModelInfo,
    q: &[f64],
    u: &[f64],
) -> Result<Vec<f64>, StateError> {
    let state = MotionState {
        q,
        qd: q,
        u,
        ud: u,
        udd: u,
    };
    check_state(info, &state)?;
    Ok(energies.outputs(q, u))
}

/// The energy of generated energies at `state` (its `udd` is checked but unused), after
/// checking it; called by generated code.
#[doc(hidden)]
pub fn energy_checked<E: Energies>(
    energies: &E,
    info: &'static ModelInfo,
    state: &MotionState<'_>,
) -> Result<Energy, StateError> {
    check_state(info, state)?;
    let (q, u) = (state.q, state.u);
    let kinetic = energies.kinetic(&State {
        q,
        qd: state.qd,
        u,
        ud: state.ud,
    });
    let springs: f64 = energies
        .spring_constants()
        .iter()
        .zip(energies.stretches(q, u))
        .map(|(k, s)| 0.5 * k * s * s)
        .sum();
    Ok(Energy {
        kinetic,
        potential: energies.gravity(q, u) + springs,
    })
}
