//! A computed simulation: the states, outputs and energy balance at the reported times.

use super::system::Stats;

/// The motion of a model over time, at the reported times: made by
/// [`simulate`](super::simulate), read by name with [`Simulation::coordinate`] and
/// [`Simulation::output`] or by index (`run.coordinates[i][k]`).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Simulation {
    /// The model's name.
    pub model: String,
    /// Its coordinates' names, in the order of `coordinates` and `rates`.
    pub coordinate_names: Vec<String>,
    /// Its outputs' names, in the order of `outputs`.
    pub output_names: Vec<String>,
    /// The reported times, s.
    pub time: Vec<f64>,
    /// Each coordinate's value at each time (`coordinates[i][k]`: coordinate `i` at
    /// `time[k]`), SI (m or rad), absolute (the operating point included).
    pub coordinates: Vec<Vec<f64>>,
    /// Each coordinate's rate at each time, m/s or rad/s.
    pub rates: Vec<Vec<f64>>,
    /// Each output `y(q, u)` at each time, nonlinear (as written), SI, absolute.
    pub outputs: Vec<Vec<f64>>,
    /// The moving supports' displacement along the axis at each time, m.
    pub support_displacement: Vec<f64>,
    /// Their acceleration at each time, m/s².
    pub support_acceleration: Vec<f64>,
    /// The mechanical energy `T + V` at each time, J (see [`crate::motion::Energy`]).
    pub energy: Vec<f64>,
    /// The work `W` the moving supports have done on the model since the start, at each
    /// time, J: the integral of their power `sum_j F_j u'_j` ([`crate::power`]), 0 when
    /// no support moves.
    pub work_in: Vec<f64>,
    /// The energy the dampers have dissipated since the start, at each time, J: the
    /// integral of `2 D`. `energy - work_in + dissipated` stays at its start value.
    pub dissipated: Vec<f64>,
    /// Steps and evaluations.
    pub stats: Stats,
    /// The switchings of the springs with a gap or a contact, in time order: each impact
    /// (an idle spring engaging) and separation (an engaged one going idle), with the time
    /// located in the step that crosses it. Empty for a model without such springs.
    pub events: Vec<super::SpringEvent>,
}

impl Simulation {
    /// The series of coordinate `name` (a string or a model's typed
    /// [`CoordinateName`](crate::CoordinateName)), if the model has it.
    ///
    /// ```
    /// use humanvib::human_model;
    /// use humanvib::simulate::{simulate, SimulateOptions, SupportInput};
    ///
    /// human_model! {
    ///     /// A mass on a spring.
    ///     pub model Bouncer {
    ///         parameters { m = 70 kg; k = 35 kN/m; }
    ///         coordinates { z }
    ///         supports { floor }
    ///         bodies { body: point(m) at (0 m, z); }
    ///         springs { k: body.z - floor.z; }
    ///         outputs { body_z: body.z; }
    ///     }
    /// }
    ///
    /// let run = simulate(&Bouncer, &SupportInput::still(), &SimulateOptions::new(0.1)).unwrap();
    /// assert_eq!(run.coordinate("z").unwrap().len(), run.time.len());
    /// assert_eq!(run.output("body_z"), run.coordinate("z"));
    /// assert!(run.coordinate("x").is_none());
    /// ```
    pub fn coordinate(&self, name: impl AsRef<str>) -> Option<&[f64]> {
        let name = name.as_ref();
        let i = self.coordinate_names.iter().position(|n| *n == name)?;
        Some(&self.coordinates[i])
    }

    /// The series of output `name` (a string or a model's typed
    /// [`OutputName`](crate::OutputName)), if the model has it.
    ///
    /// ```
    /// use humanvib::human_model;
    /// use humanvib::simulate::{simulate, Initial, SimulateOptions, SupportInput};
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
    /// let options = SimulateOptions { initial: vec![Initial::value("th", 1.0)], ..SimulateOptions::new(0.5) };
    /// let run = simulate(&Pendulum, &SupportInput::still(), &options).unwrap();
    /// let (x, th) = (run.output("bob_x").unwrap(), run.coordinate("th").unwrap());
    /// assert!((x[0] - th[0].sin()).abs() < 1e-15);
    /// ```
    pub fn output(&self, name: impl AsRef<str>) -> Option<&[f64]> {
        let name = name.as_ref();
        let i = self.output_names.iter().position(|n| *n == name)?;
        Some(&self.outputs[i])
    }
}
