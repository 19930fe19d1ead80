//! A model's equations of motion as a first-order system: `y = (q, q')`,
//! `y' = (q', M(q)^-1 f)`, the supports moving as prescribed.

use super::support::Prepared;
use super::system::{Failure, FirstOrder};
use crate::Model;
use crate::motion::{MotionState, StateError};
use humanvib_core::linalg::cholesky_solve_in_place;
use nalgebra::{DMatrix, DVector};

/// The equations of motion of `model` under support motion `motion` of the support
/// variables `e` (1 on each moving one).
pub(super) struct Equations<'a> {
    pub model: &'a dyn Model,
    pub motion: &'a Prepared<'a>,
    pub e: Vec<f64>,
    /// Support displacements, rates and accelerations at the time evaluated.
    pub u: [Vec<f64>; 3],
    mass: DMatrix<f64>,
    force: DVector<f64>,
}

impl<'a> Equations<'a> {
    pub(super) fn new(model: &'a dyn Model, motion: &'a Prepared<'a>, e: Vec<f64>) -> Self {
        let (n, s) = (model.info().dof(), e.len());
        Equations {
            model,
            motion,
            e,
            u: std::array::from_fn(|_| vec![0.0; s]),
            mass: DMatrix::zeros(n, n),
            force: DVector::zeros(n),
        }
    }

    /// The support variables at time `t` into `self.u`.
    pub(super) fn supports_at(&mut self, t: f64) {
        let k = self.motion.at(t);
        // The still variables stay 0 even when the motion overflows (0 * inf is NaN).
        for (i, &e) in self.e.iter().enumerate() {
            let moving = e != 0.0;
            self.u[0][i] = if moving { e * k.d } else { 0.0 };
            self.u[1][i] = if moving { e * k.v } else { 0.0 };
            self.u[2][i] = if moving { e * k.a } else { 0.0 };
        }
    }
}

impl FirstOrder for Equations<'_> {
    fn eval(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Failure> {
        let n = y.len() / 2;
        self.supports_at(t);
        let state = MotionState {
            q: &y[..n],
            qd: &y[n..],
            u: &self.u[0],
            ud: &self.u[1],
            udd: &self.u[2],
        };
        match self
            .model
            .motion_into(&state, &mut self.mass, &mut self.force)
        {
            Ok(()) => {}
            Err(StateError::NotFinite { part, index, .. }) => {
                return Err(match part {
                    "q" => Failure::NotFinite(index),
                    "qd" => Failure::NotFinite(n + index),
                    _ => Failure::Support(index),
                });
            }
            // The sizes are the model's own; only a non-finite support value is left.
            Err(StateError::Length { .. }) => return Err(Failure::NotFinite(0)),
        }
        dy[..n].copy_from_slice(&y[n..]);
        dy[n..].copy_from_slice(self.force.as_slice());
        cholesky_solve_in_place(&mut self.mass, &mut dy[n..]).map_err(Failure::Singular)?;
        match super::system::first_non_finite(dy) {
            Some(i) => Err(Failure::NotFinite(i)),
            None => Ok(()),
        }
    }
}
