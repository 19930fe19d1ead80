//! The power flows of a model at one state: what its moving supports put in and what its
//! dampers take out, so that `T + V - W + D_dissipated` stays constant along a motion.
//!
//! With the supports' variables `u` as coordinates whose motion is prescribed, Lagrange's
//! equation of support variable `j` gives the generalized force the support exerts on the
//! model to move as prescribed, through the springs, dampers and joints attached to it:
//!
//! `F_j = d/dt (dT/du'_j) - dT/du_j + dV/du_j + dD/du'_j`.
//!
//! Its power `sum_j F_j u'_j` is the supports' (`W' `); the dampers' is `2 D`,
//! `D = sum 1/2 c s'^2`. As `T` is a quadratic form in the rates `(q', u')` and `D` too,
//! `d(T + V)/dt = sum_j F_j u'_j - 2 D` along every motion of the equations of motion. The
//! derivatives are exact, by dual numbers; `F_j` needs the coordinates' accelerations `q''`,
//! which the caller passes (the equations of motion's).

use crate::model_info::ModelInfo;
use crate::motion::{MotionState, StateError, check_state};
use humanvib_core::{Energies, State};
use num_dual::{Dual64, HyperDual64};

/// The power flows of a model at one state, W.
///
/// ```
/// use humanvib::{human_model, Model};
/// use humanvib::motion::MotionState;
///
/// human_model! {
///     /// A mass on a spring and a damper to the floor.
///     pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; c = 500 N*s/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///         dampers { c: body.z - floor.z; }
///     }
/// }
///
/// // The floor (its z the second support variable) 1 mm up and rising at 0.2 m/s, the body
/// // 1 cm up and rising at 0.1 m/s: the floor acts on the spring and the damper with
/// // F = -k (z - u) - c (z' - u') = -315 N + 50 N = -265 N, so its power is F u' = -53 W
/// // (the body does work on the floor); the damper takes c (z' - u')^2 = 5 W.
/// let (u, ud, udd) = ([0.0, 0.001], [0.0, 0.2], [0.0, 0.0]);
/// let state = MotionState { q: &[0.01], qd: &[0.1], u: &u, ud: &ud, udd: &udd };
/// let p = Bouncer.power(&state, &[0.0]).unwrap();
/// assert!((p.supports + 53.0).abs() < 1e-9, "{p:?}");
/// assert!((p.dissipated - 5.0).abs() < 1e-12, "{p:?}");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Power {
    /// The supports' power on the model, `sum_j F_j u'_j`, W (see the [module](self)): 0
    /// when no support moves.
    pub supports: f64,
    /// The dampers' power, `2 D = sum c s'^2`, W: what they dissipate, never negative.
    pub dissipated: f64,
}

/// The power flows of generated energies at `state` with the coordinates' accelerations
/// `qdd`, after checking both; called by generated code.
#[doc(hidden)]
pub fn power_checked<E: Energies>(
    energies: &E,
    info: &ModelInfo,
    state: &MotionState<'_>,
    qdd: &[f64],
) -> Result<Power, StateError> {
    check_state(&info.name, info.dof(), info.support_vars(), state)?;
    if qdd.len() != info.dof() {
        return Err(StateError::Length {
            model: info.name.to_string(),
            part: "qdd",
            expected: info.dof(),
            found: qdd.len(),
        });
    }
    if let Some(index) = qdd.iter().position(|v| !v.is_finite()) {
        return Err(StateError::NotFinite {
            model: info.name.to_string(),
            part: "qdd",
            index,
            value: qdd[index],
        });
    }
    let (q, qd, u, ud) = (state.q, state.qd, state.u, state.ud);
    // sum_j u'_j d/dt (dT/du'_j): the mixed second derivative of T along u' in the rates of
    // the supports (eps1) and along the motion (q', q'', u', u'') (eps2).
    let hyper = |x: &[f64], e1: Option<&[f64]>, e2: &[f64]| -> Vec<HyperDual64> {
        (0..x.len())
            .map(|i| HyperDual64::new(x[i], e1.map_or(0.0, |e| e[i]), e2[i], 0.0))
            .collect()
    };
    let (hq, hqd) = (hyper(q, None, qd), hyper(qd, None, qdd));
    let (hu, hud) = (hyper(u, None, ud), hyper(ud, Some(ud), state.udd));
    let inertial = energies
        .kinetic(&State {
            q: &hq,
            qd: &hqd,
            u: &hu,
            ud: &hud,
        })
        .eps1eps2;
    // sum_j u'_j d/du_j of T and V, and sum_j u'_j dD/du'_j with D itself.
    let dual = |x: &[f64], e: Option<&[f64]>| -> Vec<Dual64> {
        (0..x.len())
            .map(|i| Dual64::new(x[i], e.map_or(0.0, |e| e[i])))
            .collect()
    };
    let (dq, dqd) = (dual(q, None), dual(qd, None));
    let (du_moving, du_still) = (dual(u, Some(ud)), dual(u, None));
    let (dud_moving, dud_still) = (dual(ud, Some(ud)), dual(ud, None));
    let kinetic = energies.kinetic(&State {
        q: &dq,
        qd: &dqd,
        u: &du_moving,
        ud: &dud_still,
    });
    let springs = energies
        .spring_laws()
        .iter()
        .zip(energies.stretches(&dq, &du_moving))
        .map(|(law, s)| law.potential(s))
        .fold(Dual64::from(0.0), |sum, v| sum + v);
    let potential = energies.gravity(&dq, &du_moving) + springs;
    let dissipation = energies.dissipation(&State {
        q: &dq,
        qd: &dqd,
        u: &du_still,
        ud: &dud_moving,
    });
    Ok(Power {
        supports: inertial - kinetic.eps + potential.eps + dissipation.eps,
        dissipated: 2.0 * dissipation.re,
    })
}
