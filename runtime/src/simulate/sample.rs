//! The motion at one reported time, as the observer of [`simulate_with`](super::simulate_with)
//! sees it: the state itself, and what is computed from it when asked.

use super::SimulateError;
use super::support::SupportValues;
use crate::Model;
use crate::motion::MotionState;

/// The state of a run at one reported time, handed to the observer of
/// [`simulate_with`](super::simulate_with): the coordinates and rates (SI, absolute),
/// the supports' motion, the energy balance's integrals, and the outputs and the energy,
/// computed only when asked. It borrows the integrator's state: copy out what is to be kept.
///
/// ```
/// use std::ops::ControlFlow;
/// use humanvib::human_model;
/// use humanvib::simulate::{simulate_with, Initial, SimulateOptions, SupportInput};
///
/// human_model! {
///     /// A pendulum of 1 m.
///     pub model Pendulum {
///         parameters { m = 1 kg; l = 1 m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { th: angle }
///         supports { pivot }
///         bodies { bob: point(m); }
///         joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
///         outputs { bob_x: bob.x; }
///     }
/// }
///
/// let options = SimulateOptions { initial: vec![Initial::value("th", 0.5)], ..SimulateOptions::new(1.0) };
/// let mut peak = 0.0_f64;
/// simulate_with(&Pendulum, &SupportInput::still(), &options, |_, sample| {
///     let th = sample.coordinate("th").unwrap();
///     assert!((sample.outputs().unwrap()[0] - th.sin()).abs() < 1e-15);
///     // Released from rest at 0.5 rad: m g l (1 - cos 0.5) of energy above the bottom.
///     assert!((sample.energy().unwrap() + 9.81 * 0.5f64.cos()).abs() < 1e-9);
///     peak = peak.max(sample.rates()[0].abs());
///     std::ops::ControlFlow::Continue(())
/// })?;
/// // Through the bottom at sqrt(2 g l (1 - cos 0.5)); the nearest reported time, within
/// // 0.5 ms of it, misses by th''' (0.5 ms)^2 / 2 = 1.9e-6 at most.
/// assert!((peak - (2.0 * 9.81 * (1.0 - 0.5f64.cos())).sqrt()).abs() < 2e-6);
/// # Ok::<(), humanvib::simulate::SimulateError>(())
/// ```
pub struct Sample<'a> {
    pub(super) model: &'a dyn Model,
    pub(super) time: f64,
    /// `(q, q', W, E_d)`.
    pub(super) y: &'a [f64],
    pub(super) supports: &'a SupportValues<'a>,
}

impl Sample<'_> {
    fn dof(&self) -> usize {
        (self.y.len() - 2) / 2
    }

    /// Each coordinate's value, SI (m or rad), absolute (the operating point included), in
    /// the order of the model's coordinates.
    pub fn coordinates(&self) -> &[f64] {
        &self.y[..self.dof()]
    }

    /// Each coordinate's rate, m/s or rad/s.
    pub fn rates(&self) -> &[f64] {
        let n = self.dof();
        &self.y[n..2 * n]
    }

    /// The value of coordinate `name` (a string or a model's typed
    /// [`CoordinateName`](crate::CoordinateName)), if the model has it.
    pub fn coordinate(&self, name: impl AsRef<str>) -> Option<f64> {
        let name = name.as_ref();
        let i = self
            .model
            .info()
            .coordinates
            .iter()
            .position(|c| *c == name)?;
        Some(self.coordinates()[i])
    }

    /// The moving supports' displacement along the axis, m.
    pub fn support_displacement(&self) -> f64 {
        self.supports.k.d
    }

    /// The moving supports' acceleration along the axis, m/s².
    pub fn support_acceleration(&self) -> f64 {
        self.supports.k.a
    }

    /// The work the moving supports have done on the model since the start, J (see
    /// [`Simulation::work_in`](super::Simulation::work_in)).
    pub fn work_in(&self) -> f64 {
        self.y[2 * self.dof()]
    }

    /// The energy the dampers have dissipated since the start, J.
    pub fn dissipated(&self) -> f64 {
        self.y[2 * self.dof() + 1]
    }

    /// Each output `y(q, u)`, nonlinear (as written), SI, absolute, in the order of the
    /// model's outputs. Errors: an output that overflows at this state
    /// ([`SimulateError::NotFinite`] naming it), or a state the model refuses.
    pub fn outputs(&self) -> Result<Vec<f64>, SimulateError> {
        let outputs = self.unchecked_outputs()?;
        self.check_outputs(&outputs)?;
        Ok(outputs)
    }

    /// The mechanical energy `T + V`, J (see [`crate::motion::Energy`]). Errors: as
    /// [`Sample::outputs`].
    pub fn energy(&self) -> Result<f64, SimulateError> {
        let energy = self.unchecked_energy()?;
        self.check_energy(energy)?;
        Ok(energy)
    }

    /// The outputs and the energy, both computed before either is checked.
    pub(super) fn outputs_and_energy(&self) -> Result<(Vec<f64>, f64), SimulateError> {
        let (outputs, energy) = (self.unchecked_outputs()?, self.unchecked_energy()?);
        self.check_outputs(&outputs)?;
        self.check_energy(energy)?;
        Ok((outputs, energy))
    }

    fn unchecked_outputs(&self) -> Result<Vec<f64>, SimulateError> {
        let u = &self.supports.u[0];
        self.model
            .outputs_at(self.coordinates(), u)
            .map_err(SimulateError::State)
    }

    fn unchecked_energy(&self) -> Result<f64, SimulateError> {
        let u = &self.supports.u;
        let state = MotionState {
            q: self.coordinates(),
            qd: self.rates(),
            u: &u[0],
            ud: &u[1],
            udd: &u[2],
        };
        let energy = self.model.energy(&state).map_err(SimulateError::State)?;
        Ok(energy.total())
    }

    // A finite state can still overflow what is computed from it; no NaN is returned.
    fn check_outputs(&self, outputs: &[f64]) -> Result<(), SimulateError> {
        let names = self.model.info().outputs.iter();
        match outputs.iter().zip(names).find(|(v, _)| !v.is_finite()) {
            Some((_, name)) => Err(self.not_finite(format!("output {name}"))),
            None => Ok(()),
        }
    }

    fn check_energy(&self, energy: f64) -> Result<(), SimulateError> {
        match energy.is_finite() {
            true => Ok(()),
            false => Err(self.not_finite("energy".to_string())),
        }
    }

    fn not_finite(&self, component: String) -> SimulateError {
        SimulateError::NotFinite {
            model: self.model.info().name.to_string(),
            time_s: self.time,
            component,
        }
    }
}

impl std::fmt::Debug for Sample<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Sample")
            .field("model", &self.model.info().name)
            .field("time", &self.time)
            .field("coordinates", &self.coordinates())
            .field("rates", &self.rates())
            .field("work_in", &self.work_in())
            .field("dissipated", &self.dissipated())
            .finish()
    }
}
