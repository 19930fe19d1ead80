//! A model's equations of motion as a first-order system: `y = (q, q', W, E_d)`,
//! `y' = (q', M(q)^-1 f, P_supports, 2 D)`, the supports moving as prescribed: the
//! supports' work and the dissipated energy are quadratures along the motion
//! ([`crate::power`]).

use super::events::Watch;
use super::support::SupportValues;
use super::system::{Failure, FirstOrder};
use crate::Model;
use crate::motion::{MotionState, StateError};
use humanvib_core::linalg::cholesky_solve_in_place;
use nalgebra::{DMatrix, DVector};

/// The equations of motion of `model` under the support values `supports`.
pub(super) struct Equations<'a> {
    pub model: &'a dyn Model,
    /// The supports at the time evaluated.
    pub supports: SupportValues<'a>,
    /// Whether the power flows are computed (a support moves or the model has dampers);
    /// otherwise both are 0.
    pub powers: bool,
    /// The springs with a gap or a contact, watched for their switchings.
    pub watch: Option<Watch>,
    mass: DMatrix<f64>,
    force: DVector<f64>,
}

impl<'a> Equations<'a> {
    pub(super) fn new(model: &'a dyn Model, supports: SupportValues<'a>, powers: bool) -> Self {
        let n = model.info().dof();
        Equations {
            model,
            supports,
            powers,
            watch: None,
            mass: DMatrix::zeros(n, n),
            force: DVector::zeros(n),
        }
    }
}

impl FirstOrder for Equations<'_> {
    fn eval(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Failure> {
        let n = self.force.len();
        self.supports.at(t);
        let u = &self.supports.u;
        let state = MotionState {
            q: &y[..n],
            qd: &y[n..2 * n],
            u: &u[0],
            ud: &u[1],
            udd: &u[2],
        };
        self.model
            .motion_into(&state, &mut self.mass, &mut self.force)
            .map_err(|e| failure(e, n))?;
        dy[..n].copy_from_slice(&y[n..2 * n]);
        dy[n..2 * n].copy_from_slice(self.force.as_slice());
        cholesky_solve_in_place(&mut self.mass, &mut dy[n..2 * n]).map_err(Failure::Singular)?;
        if let Some(i) = super::system::first_non_finite(&dy[..2 * n]) {
            return Err(Failure::NotFinite(i));
        }
        let (motion, power) = dy.split_at_mut(2 * n);
        if self.powers {
            let p = self
                .model
                .power(&state, &motion[n..])
                .map_err(|e| failure(e, n))?;
            power.copy_from_slice(&[p.supports, p.dissipated]);
        } else {
            power.fill(0.0);
        }
        match super::system::first_non_finite(power) {
            Some(i) => Err(Failure::NotFinite(2 * n + i)),
            None => Ok(()),
        }
    }

    fn controlled(&self, _: usize) -> usize {
        2 * self.force.len()
    }

    fn accepted(&mut self, t: f64, h: f64, dense: &mut dyn FnMut(f64, &mut [f64])) {
        let Some(watch) = self.watch.as_mut() else {
            return;
        };
        let (n, supports) = (self.force.len(), &mut self.supports);
        let mut y = vec![0.0; 2 * n + 2];
        let mut state = |theta: f64| {
            dense(theta, &mut y);
            supports.at(t + theta * h);
            (y[..n].to_vec(), supports.u[0].clone())
        };
        watch.step(self.model, t, h, &mut state);
    }
}

/// The failure of an evaluation at a state the model refused.
fn failure(error: StateError, n: usize) -> Failure {
    match error {
        StateError::NotFinite { part, index, .. } => match part {
            "q" => Failure::NotFinite(index),
            "qd" | "qdd" => Failure::NotFinite(n + index),
            _ => Failure::Support(index),
        },
        // The sizes are the model's own; only a non-finite support value is left.
        StateError::Length { .. } => Failure::NotFinite(0),
    }
}
