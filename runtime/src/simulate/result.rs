//! A computed simulation: the states, outputs and energy at the reported times.

use super::system::Stats;

/// The motion of a model over time, at the reported times.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    /// The model's name.
    pub model: &'static str,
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
    /// Steps and evaluations.
    pub stats: Stats,
}

impl Simulation {
    /// The index of coordinate `name` in [`Simulation::coordinates`], given the model's
    /// coordinate names.
    ///
    /// ```
    /// use humanvib::simulate::Simulation;
    /// # let s = Simulation { model: "m", time: vec![], coordinates: vec![], rates: vec![],
    /// #     outputs: vec![], support_displacement: vec![], support_acceleration: vec![],
    /// #     energy: vec![], stats: Default::default() };
    /// assert_eq!(Simulation::index(&["x", "th"], "th"), Some(1));
    /// ```
    pub fn index(names: &[&str], name: &str) -> Option<usize> {
        names.iter().position(|n| *n == name)
    }
}
