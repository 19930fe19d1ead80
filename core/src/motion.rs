//! The nonlinear equations of motion `M(q) q'' = f(q, q', u, u', u'')` of a model, from its
//! energies by Lagrange's equations, exact at any state (second-order dual numbers over
//! all of `(q, q', u, u')`):
//!
//! `d/dt dT/dq' - dT/dq + dV/dq + dD/dq' = 0`, with
//! `d/dt dT/dq' = M q'' + T_{q'q} q' + T_{q'u} u' + T_{q'u'} u''`,
//!
//! so `M = T_{q'q'}` and `f = dT/dq - T_{q'q} q' - T_{q'u} u' - T_{q'u'} u'' - dV/dq - dD/dq'`,
//! with `V = V_g + sum 1/2 k s^2` the potential exactly as written (its natural lengths and
//! pretensions count) and `D = sum 1/2 c s'^2` the dissipation. This is the reference the
//! generated straight-line code is held to, and what a time integration of a model read at
//! run time evaluates.

use crate::dual::{parts, parts_lazy, seed};
use crate::energies::{Energies, State};
use nalgebra::{DMatrix, DVector};

/// The state of the equations of motion at one instant.
#[derive(Clone, Copy, Debug)]
pub struct MotionState<'a> {
    /// Coordinates, SI.
    pub q: &'a [f64],
    /// Their rates.
    pub qd: &'a [f64],
    /// Support displacements (x, z per support).
    pub u: &'a [f64],
    /// Their rates.
    pub ud: &'a [f64],
    /// Their accelerations.
    pub udd: &'a [f64],
}

/// `M(q)` and `f` of `M(q) q'' = f` at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// The mass matrix `d2T/dq' dq'` there (n x n, symmetric).
    pub mass: DMatrix<f64>,
    /// The generalized forces `f` (n): gravity, springs, dampers, the velocity-product terms
    /// and the supports' motion.
    pub force: DVector<f64>,
}

/// The equations of motion of `e` at state `x`.
///
/// ```
/// use humanvib_core::motion::{motion, MotionState};
/// # use humanvib_core::{Energies, State};
/// # use num_dual::DualNum;
/// /// A simple pendulum, 2 kg at 0.5 m, its angle from hanging straight down.
/// struct Pendulum;
/// impl Energies for Pendulum {
///     fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
///         s.qd[0].powi(2) * (0.5 * 2.0 * 0.25)
///     }
///     fn dissipation<D: DualNum<Primitive = f64>>(&self, _: &State<'_, D>) -> D {
///         D::zero()
///     }
///     fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> D {
///         -q[0].cos() * (2.0 * 9.81 * 0.5)
///     }
///     fn stretches<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> {
///         vec![]
///     }
///     fn spring_constants(&self) -> Vec<f64> {
///         vec![]
///     }
///     fn outputs<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> {
///         vec![]
///     }
/// }
/// let state = MotionState { q: &[1.0], qd: &[3.0], u: &[], ud: &[], udd: &[] };
/// let m = motion(&Pendulum, &state);
/// // m l^2 th'' = -m g l sin th.
/// assert!((m.mass[(0, 0)] - 0.5).abs() < 1e-15);
/// assert!((m.force[0] + 9.81 * 1f64.sin()).abs() < 1e-12);
/// ```
pub fn motion<E: Energies>(e: &E, x: &MotionState<'_>) -> Motion {
    let (n, s) = (x.q.len(), x.u.len());
    let w = 2 * n + 2 * s;
    let mut point = Vec::with_capacity(w);
    for part in [x.q, x.qd, x.u, x.ud] {
        point.extend_from_slice(part);
    }
    let vars = seed(&point);
    let (q, rest) = vars.split_at(n);
    let (qd, rest) = rest.split_at(n);
    let (u, ud) = rest.split_at(s);
    let state = State { q, qd, u, ud };
    let (_, gt, ht) = parts(e.kinetic(&state), w);
    let (_, gd, _) = parts(e.dissipation(&state), w);
    let mut gv = parts(e.gravity(q, u), w).1;
    for (law, st) in e.spring_laws().iter().zip(e.stretches(q, u)) {
        let (sv, g, _) = parts_lazy(st, w);
        gv += g * law.force(sv);
    }
    let (iq, iqd, iu, iud) = (0, n, 2 * n, 2 * n + s);
    let block = |r0: usize, c0: usize, c: usize| ht.view((r0, c0), (n, c)).into_owned();
    let mass = crate::linalg::symmetric_part(&ht.view((iqd, iqd), (n, n)).into_owned());
    let vec = |v: &[f64]| DVector::from_column_slice(v);
    let force = gt.rows(iq, n).into_owned()
        - block(iqd, iq, n) * vec(x.qd)
        - block(iqd, iu, s) * vec(x.ud)
        - block(iqd, iud, s) * vec(x.udd)
        - gv.rows(iq, n)
        - gd.rows(iqd, n);
    Motion { mass, force }
}

#[cfg(test)]
mod tests;
