//! Where a run starts: the static equilibrium of the written potential nearest the
//! operating point (a model's springs may have natural lengths that its operating point does
//! not balance exactly under gravity, and a run started off its equilibrium would begin with
//! a sag that no linear response has).

use super::SimulateError;
use crate::Model;
use crate::motion::MotionState;

/// Newton steps at most.
const MAX_ITERATIONS: usize = 50;

/// The equilibrium `f(q, 0) = 0` nearest `q0`, the supports at rest, by chord Newton steps
/// `q += K⁻¹ f` with the linearization's stiffness `K` (the exact Jacobian at the
/// equilibrium, so each step gains many digits). A model whose `K` is singular (free modes)
/// starts at `q0`.
pub(super) fn equilibrium(model: &dyn Model, q0: &[f64]) -> Result<Vec<f64>, SimulateError> {
    let info = model.info();
    let (n, s) = (info.dof(), info.support_vars());
    let lu = model.linear_system().stiffness.clone().lu();
    if !lu.is_invertible() || info.allow_free_modes {
        return Ok(q0.to_vec());
    }
    let (zeros, rest) = (vec![0.0; n], vec![0.0; s]);
    let mut q = q0.to_vec();
    let mut scale = 0.0f64;
    for _ in 0..MAX_ITERATIONS {
        let state = MotionState {
            q: &q,
            qd: &zeros,
            u: &rest,
            ud: &rest,
            udd: &rest,
        };
        let f = model.motion(&state).map_err(SimulateError::State)?.force;
        scale = scale.max(f.amax());
        let Some(dq) = lu.solve(&f) else { break };
        for i in 0..n {
            q[i] += dq[i];
        }
        let size = q.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        if dq.amax() <= 1e-14 * size {
            return Ok(q);
        }
        if !dq.iter().all(|v| v.is_finite()) {
            break;
        }
    }
    let state = MotionState {
        q: &q,
        qd: &zeros,
        u: &rest,
        ud: &rest,
        udd: &rest,
    };
    let f = model.motion(&state).map_err(SimulateError::State)?.force;
    let i = f.iamax();
    Err(SimulateError::NoEquilibrium {
        model: info.name,
        coordinate: info.coordinates[i],
        force: f[i],
        scale,
    })
}
