//! How a simulation is run: its length, output times, tolerances, method and initial values.

/// The integration method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Integrator {
    /// Dormand–Prince 5(4), explicit, adaptive, with 4th-order dense output: the default,
    /// for every model whose fastest mode the tolerance resolves anyway.
    #[default]
    DormandPrince,
    /// The trapezoidal rule (implicit, A-stable, order 2, no numerical damping: the
    /// average-acceleration rule of `time`), its error estimated by step doubling, solved by
    /// simplified Newton iterations on a finite-difference Jacobian: for stiff models at
    /// moderate tolerances, when modes far above the motion's frequencies would limit an
    /// explicit step without being excited.
    Trapezoid,
}

impl Integrator {
    /// The method's name in messages.
    ///
    /// ```
    /// assert_eq!(humanvib::simulate::Integrator::default().name(), "Dormand-Prince 5(4)");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Integrator::DormandPrince => "Dormand-Prince 5(4)",
            Integrator::Trapezoid => "trapezoidal",
        }
    }
}

/// A starting value given by the user: a coordinate's value (SI, absolute, replacing its
/// operating-point value) or, with `rate`, its rate.
#[derive(Clone, Debug, PartialEq)]
pub struct Initial {
    /// The coordinate's name.
    pub coordinate: String,
    /// Whether the value is the coordinate's rate (m/s or rad/s) instead of its value.
    pub rate: bool,
    /// The value, SI.
    pub value: f64,
}

impl Initial {
    /// The coordinate `coordinate` (a string or a model's typed
    /// [`CoordinateName`](crate::CoordinateName)) starting at `value` (SI).
    ///
    /// ```
    /// let i = humanvib::simulate::Initial::value("th", 2.0);
    /// assert!(!i.rate);
    /// ```
    pub fn value(coordinate: impl AsRef<str>, value: f64) -> Self {
        Initial {
            coordinate: coordinate.as_ref().to_string(),
            rate: false,
            value,
        }
    }

    /// The coordinate `coordinate` (a string or a model's typed
    /// [`CoordinateName`](crate::CoordinateName)) starting with rate `value` (SI).
    ///
    /// ```
    /// let i = humanvib::simulate::Initial::rate("th", 0.5);
    /// assert!(i.rate);
    /// ```
    pub fn rate(coordinate: impl AsRef<str>, value: f64) -> Self {
        Initial {
            coordinate: coordinate.as_ref().to_string(),
            rate: true,
            value,
        }
    }
}

/// Settings of a simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulateOptions {
    /// Simulated time from 0, s (finite, > 0).
    pub duration: f64,
    /// The times to report, s, ascending, in `[0, duration]`; `None`: `output_step` apart.
    pub times: Option<Vec<f64>>,
    /// The spacing of reported times when `times` is `None`, s; `None`: `duration / 1000`.
    pub output_step: Option<f64>,
    /// Relative tolerance of each step (finite, in [1e-14, 1)).
    pub rtol: f64,
    /// Absolute tolerance of each step, SI (m, rad, m/s, rad/s; finite, > 0).
    pub atol: f64,
    /// The method.
    pub method: Integrator,
    /// Starting values; every other coordinate starts at its equilibrium (or operating-point)
    /// value, at rest relative to the supports' quasi-static motion (see [`super::simulate`]).
    pub initial: Vec<Initial>,
    /// Most steps (accepted and rejected) before giving up.
    pub max_steps: usize,
}

impl SimulateOptions {
    /// `duration` seconds, 1001 reported times, `rtol = 1e-10`, `atol = 1e-12`,
    /// Dormand–Prince, from the operating point. The tolerances are tight because the
    /// error of Dormand–Prince accumulates as a drift of the energy proportional to them:
    /// at these an undamped model's energy drifts by about 3e-8 of its oscillation's over
    /// 100 periods (3e-6 at `rtol = 1e-8`), at some 170 steps per period.
    ///
    /// ```
    /// let o = humanvib::simulate::SimulateOptions::new(2.0);
    /// assert_eq!((o.duration, o.rtol, o.atol), (2.0, 1e-10, 1e-12));
    /// ```
    pub fn new(duration: f64) -> Self {
        SimulateOptions {
            duration,
            times: None,
            output_step: None,
            rtol: 1e-10,
            atol: 1e-12,
            method: Integrator::default(),
            initial: Vec::new(),
            max_steps: 10_000_000,
        }
    }
}
