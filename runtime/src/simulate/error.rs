//! Why a simulation failed: every variant names its culprit, and a run that fails part-way
//! names the time and the coordinate.

use crate::motion::StateError;
use crate::response::ResponseError;

/// Why a simulation could not be run or stopped.
///
/// ```
/// use humanvib::human_model;
/// use humanvib::simulate::{simulate, Initial, SimulateError, SimulateOptions, SupportInput};
///
/// human_model! {
///     /// A mass on a spring.
///     pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///     }
/// }
///
/// let options = SimulateOptions {
///     initial: vec![Initial::value("y", 1.0)],
///     ..SimulateOptions::new(1.0)
/// };
/// let e = simulate(&Bouncer, &SupportInput::still(), &options).unwrap_err();
/// assert!(matches!(e, SimulateError::UnknownCoordinate { .. }));
/// assert_eq!(e.to_string(), "model `bouncer` has no coordinate `y`; its coordinates are: z");
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulateError {
    /// The moving supports or their signal are wrong (an unknown support, a bad sine).
    #[error("{0}")]
    Input(ResponseError),
    /// An option out of range.
    #[error("invalid simulation option: `{option}` is {value}, but it {requirement}")]
    Option {
        /// The option (`rtol`, `duration`, `times[3]`, ...).
        option: String,
        /// Its value.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// An initial value for a coordinate the model does not have.
    #[error(
        "model `{model}` has no coordinate `{name}`{}; its coordinates are: {}",
        humanvib_core::names::did_you_mean_aside(.name, .known.iter().map(String::as_str)),
        .known.join(", ")
    )]
    UnknownCoordinate {
        /// The model's name.
        model: String,
        /// The name given.
        name: String,
        /// The model's coordinates.
        known: Vec<String>,
    },
    /// The model refused the starting state.
    #[error("{0}")]
    State(StateError),
    /// A coordinate or its rate became NaN or infinite, and no shorter step avoided it.
    #[error(
        "model `{model}`: `{component}` became non-finite at t = {time_s:.6} s (the motion blew \
         up, or the input or the model overflowed)"
    )]
    NotFinite {
        /// The model's name.
        model: String,
        /// The time of the last finite state, s.
        time_s: f64,
        /// The coordinate, or its rate as `name'`.
        component: String,
    },
    /// The mass matrix stopped being positive definite (a singular configuration).
    #[error(
        "model `{model}`: the mass matrix is not positive definite at t = {time_s:.6} s (at \
         coordinate `{coordinate}`): the configuration is singular"
    )]
    SingularMass {
        /// The model's name.
        model: String,
        /// The time, s.
        time_s: f64,
        /// The coordinate whose pivot failed.
        coordinate: String,
    },
    /// The step size collapsed: the motion blows up (or, with the explicit method, the
    /// model is too stiff for it).
    #[error(
        "model `{model}`: the step size fell to {step_s:.3e} s at t = {time_s:.6} s, driven by \
         `{component}`: the motion blows up there, or the model is too stiff for the {method} \
         method"
    )]
    StepTooSmall {
        /// The model's name.
        model: String,
        /// The time, s.
        time_s: f64,
        /// The step size, s.
        step_s: f64,
        /// The component with the largest error.
        component: String,
        /// The method's name.
        method: &'static str,
    },
    /// More steps than allowed.
    #[error(
        "model `{model}`: {steps} steps reached at t = {time_s:.6} s without finishing; raise \
         `max_steps`, loosen `rtol` or use the implicit method for a stiff model"
    )]
    TooManySteps {
        /// The model's name.
        model: String,
        /// The time reached, s.
        time_s: f64,
        /// The steps taken.
        steps: usize,
    },
}
