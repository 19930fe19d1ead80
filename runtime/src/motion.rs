//! The nonlinear equations of motion of a model, `M(q) q'' = f(q, q', u, u', u'')`: the mass
//! matrix and the generalized forces at any state, exact (Lagrange's equations over the
//! model's generated energies with second-order dual numbers; the potential exactly as
//! written, natural lengths and pretensions included). Every generated parameter type has
//! a `motion_into(&state, &mut mass, &mut force)` method, straight-line code derived from
//! the model's graph at compile time that allocates nothing (the dual-number path for a
//! model too large for it), and `motion(&state)` through it.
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
//! // The same into buffers, without allocating.
//! let (mut mass, mut force) = (humanvib::nalgebra::DMatrix::zeros(1, 1), humanvib::nalgebra::DVector::zeros(1));
//! PendulumParams::default().motion_into(&state, &mut mass, &mut force).unwrap();
//! assert_eq!((mass, force), (m.mass, m.force));
//! assert!(PendulumParams::default().motion(&MotionState { q: &[], ..state }).is_err());
//! ```

use crate::model_info::ModelInfo;
pub use humanvib_core::motion::{Motion, MotionState};
use humanvib_core::{Energies, State};
use nalgebra::{DMatrix, DVector};

/// A state the equations of motion cannot be evaluated at.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StateError {
    /// A part of the state has the wrong number of entries.
    #[error("model `{model}`: the state's `{part}` has {found} entries; the model has {expected}")]
    Length {
        /// The model's name.
        model: String,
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
        model: String,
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
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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

/// Checks that `state` has `n` coordinates and rates and `s` support variables of each kind,
/// all finite, part by part in the order `q`, `qd`, `u`, `ud`, `udd`; the error names
/// `model`.
pub(crate) fn check_state(
    model: &str,
    n: usize,
    s: usize,
    state: &MotionState<'_>,
) -> Result<(), StateError> {
    for (part, values, expected) in [
        ("q", state.q, n),
        ("qd", state.qd, n),
        ("u", state.u, s),
        ("ud", state.ud, s),
        ("udd", state.udd, s),
    ] {
        if values.len() != expected {
            return Err(StateError::Length {
                model: model.to_string(),
                part,
                expected,
                found: values.len(),
            });
        }
        if let Some(index) = values.iter().position(|v| !v.is_finite()) {
            return Err(StateError::NotFinite {
                model: model.to_string(),
                part,
                index,
                value: values[index],
            });
        }
    }
    Ok(())
}

/// The equations of motion of generated energies, after checking the state; called by
/// generated code for a model too large for straight-line equations of motion.
#[doc(hidden)]
pub fn motion_checked<E: Energies>(
    energies: &E,
    info: &ModelInfo,
    state: &MotionState<'_>,
) -> Result<Motion, StateError> {
    check_state(&info.name, info.dof(), info.support_vars(), state)?;
    Ok(humanvib_core::motion::motion(energies, state))
}

/// [`motion_checked`] into `mass` and `force`, resized if their shapes are wrong.
#[doc(hidden)]
pub fn motion_checked_into<E: Energies>(
    energies: &E,
    info: &ModelInfo,
    state: &MotionState<'_>,
    mass: &mut DMatrix<f64>,
    force: &mut DVector<f64>,
) -> Result<(), StateError> {
    let m = motion_checked(energies, info, state)?;
    *mass = m.mass;
    *force = m.force;
    Ok(())
}

/// A checked state as arrays of the model's sizes, for straight-line code.
#[doc(hidden)]
pub struct StateArrays<'a, const N: usize, const S: usize> {
    /// Coordinates.
    pub q: &'a [f64; N],
    /// Their rates.
    pub qd: &'a [f64; N],
    /// Support displacements.
    pub u: &'a [f64; S],
    /// Their rates.
    pub ud: &'a [f64; S],
    /// Their accelerations.
    pub udd: &'a [f64; S],
}

/// Checks `state` ([`check_state`]) and views it as arrays; `mass` and `force` as arrays of
/// `NN = N * N` and `N` entries, replaced by zeros first if their shapes are wrong (the only
/// allocation). Called by generated code.
#[doc(hidden)]
#[allow(clippy::type_complexity)]
pub fn motion_arrays<'a, 'm, const N: usize, const S: usize, const NN: usize>(
    info: &ModelInfo,
    state: &MotionState<'a>,
    mass: &'m mut DMatrix<f64>,
    force: &'m mut DVector<f64>,
) -> Result<(StateArrays<'a, N, S>, &'m mut [f64; NN], &'m mut [f64; N]), StateError> {
    const { assert!(NN == N * N, "the mass matrix has N * N entries") };
    check_state(&info.name, N, S, state)?;
    if mass.shape() != (N, N) {
        *mass = DMatrix::zeros(N, N);
    }
    if force.len() != N {
        *force = DVector::zeros(N);
    }
    let arrays = StateArrays {
        q: state.q.try_into().expect("checked"),
        qd: state.qd.try_into().expect("checked"),
        u: state.u.try_into().expect("checked"),
        ud: state.ud.try_into().expect("checked"),
        udd: state.udd.try_into().expect("checked"),
    };
    let m = mass.as_mut_slice().try_into().expect("resized");
    let f = force.as_mut_slice().try_into().expect("resized");
    Ok((arrays, m, f))
}

/// The outputs `y(q, u)` of generated energies, nonlinear, after checking `q` and `u`;
/// called by generated code.
#[doc(hidden)]
pub fn outputs_checked<E: Energies>(
    energies: &E,
    info: &ModelInfo,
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
    check_state(&info.name, info.dof(), info.support_vars(), &state)?;
    Ok(energies.outputs(q, u))
}

/// Each spring's stretch at `(q, u)` and its law, after checking them; called by generated
/// code.
#[doc(hidden)]
pub fn springs_checked<E: Energies>(
    energies: &E,
    info: &ModelInfo,
    q: &[f64],
    u: &[f64],
) -> Result<Vec<(f64, humanvib_core::SpringLaw)>, StateError> {
    let state = MotionState {
        q,
        qd: q,
        u,
        ud: u,
        udd: u,
    };
    check_state(&info.name, info.dof(), info.support_vars(), &state)?;
    Ok(energies
        .stretches(q, u)
        .into_iter()
        .zip(energies.spring_laws())
        .collect())
}

/// The energy of generated energies at `state` (its `udd` is checked but unused), after
/// checking it; called by generated code.
#[doc(hidden)]
pub fn energy_checked<E: Energies>(
    energies: &E,
    info: &ModelInfo,
    state: &MotionState<'_>,
) -> Result<Energy, StateError> {
    check_state(&info.name, info.dof(), info.support_vars(), state)?;
    let (q, u) = (state.q, state.u);
    let kinetic = energies.kinetic(&State {
        q,
        qd: state.qd,
        u,
        ud: state.ud,
    });
    let springs: f64 = energies
        .spring_laws()
        .iter()
        .zip(energies.stretches(q, u))
        .map(|(law, s)| law.potential(s))
        .sum();
    Ok(Energy {
        kinetic,
        potential: energies.gravity(q, u) + springs,
    })
}
