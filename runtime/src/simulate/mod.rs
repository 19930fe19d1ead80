//! Time simulation of the nonlinear equations of motion `M(q) q'' = f(q, q', u, u', u'')`
//! (see [`crate::motion`]): large motions, where the linearization of [`crate::response`]
//! no longer holds.
//!
//! The first-order system `y = (q, q')`, `y' = (q', M(q)^-1 f)` (M symmetric positive
//! definite: Cholesky) is integrated by an adaptive method ([`Integrator`]), the moving supports
//! following a prescribed motion ([`SupportMotion`]: a sine, a record or a pulse of their
//! acceleration, whose velocity and displacement are its exact integrals).
//!
//! The run starts at the model's operating point (the static equilibrium of its potential
//! as written, see `docs/language.md`), at rest relative to
//! the supports' quasi-static motion as `time` starts (`q = q_eq + S u(0)`, `q' = S u'(0)`,
//! `S = -K⁺ Ku` of the linearization; at rest when no support moves), then the given
//! [`Initial`] values replace their entries. A run whose state becomes non-finite, whose mass matrix turns
//! singular or whose step size collapses stops with an error naming the time and the
//! coordinate ([`SimulateError`]): no NaN is ever returned.
//!
//! [`simulate`] keeps every reported state in a [`Simulation`]; [`simulate_with`] hands each
//! to an observer as a [`Sample`] and keeps none, for a long record or a run that stops at
//! an event.
//!
//! ```
//! use humanvib::human_model;
//! use humanvib::simulate::{simulate, Initial, SimulateOptions, SupportInput};
//!
//! human_model! {
//!     /// A pendulum of 1 m.
//!     pub model Pendulum {
//!         parameters { m = 1 kg; l = 1 m; }
//!         gravity 9.81 m/s^2 along -z;
//!         coordinates { th: angle }
//!         supports { pivot }
//!         bodies { bob: point(m); }
//!         joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
//!     }
//! }
//!
//! let options = SimulateOptions {
//!     initial: vec![Initial::value("th", 0.01)],
//!     ..SimulateOptions::new(2.0)
//! };
//! let run = simulate(&Pendulum, &SupportInput::still(), &options)?;
//! // Small swings: th(t) = 0.01 cos(sqrt(g / l) t).
//! let th = run.coordinates[0].last().unwrap();
//! assert!((th - 0.01 * (9.81f64.sqrt() * 2.0).cos()).abs() < 1e-7);
//! # Ok::<(), humanvib::simulate::SimulateError>(())
//! ```

mod dopri;
mod equations;
mod error;
mod events;
mod options;
mod result;
mod sample;
mod support;
mod system;
mod times;
mod trapezoid;

pub use error::SimulateError;
pub use events::{SpringEvent, Switch};
pub use options::{Initial, Integrator, SimulateOptions};
pub use result::Simulation;
pub use sample::Sample;
pub use support::{Pulse, SupportInput, SupportMotion};
pub use system::Stats;

use crate::Model;
use crate::response::{DampedSystem, Damping, ResponseError};
use equations::Equations;
use std::ops::ControlFlow;
use support::{Prepared, SupportValues};
use system::{Failure, Stop, Tolerances};
use times::output_times;

/// Simulates `model` under the support motion `input` with `options`: see the
/// [module](self).
///
/// Errors: an unknown support or coordinate, an option out of range, a signal that is not
/// finite, and a run that fails part-way (non-finite, singular, a collapsing step, too many
/// steps), each naming its culprit.
///
/// ```
/// use humanvib::human_model;
/// use humanvib::response::{Axis, Excitation, Sine};
/// use humanvib::simulate::{simulate, SimulateOptions, SupportInput, SupportMotion};
///
/// human_model! {
///     /// A mass on a spring, standing on the floor.
///     pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///         outputs { body_z: body.z; }
///     }
/// }
///
/// // Shaken at 0.5 Hz, far below its 3.6 Hz, the body rides on the floor: it moves
/// // with the floor's 1 m/s^2 / (2 pi 0.5 Hz)^2 = 0.1 m to within 3 %.
/// let input = SupportInput {
///     excitation: Excitation::new(["floor"], Axis::Z),
///     motion: SupportMotion::Sine(Sine::hz(0.5).amplitude(1.0)),
/// };
/// let run = simulate(&Bouncer, &input, &SimulateOptions::new(2.0)).unwrap();
/// let rest = -70.0 * 9.81 / 35_000.0;
/// let body = run.output("body_z").unwrap();
/// for (y, d) in body.iter().zip(&run.support_displacement) {
///     assert!((y - rest - d).abs() < 0.03 * 0.1);
/// }
/// ```
pub fn simulate(
    model: &dyn Model,
    input: &SupportInput,
    options: &SimulateOptions,
) -> Result<Simulation, SimulateError> {
    let info = model.info();
    let n = info.dof();
    let capacity = output_times(options)?.len();
    let series = || Vec::with_capacity(capacity);
    let mut run = Simulation {
        model: info.name.to_string(),
        coordinate_names: crate::model_info::owned(&info.coordinates),
        output_names: crate::model_info::owned(&info.outputs),
        time: series(),
        coordinates: vec![series(); n],
        rates: vec![series(); n],
        outputs: vec![series(); info.outputs.len()],
        support_displacement: series(),
        support_acceleration: series(),
        energy: series(),
        work_in: series(),
        dissipated: series(),
        stats: Stats::default(),
        events: Vec::new(),
    };
    // The first output that fails is the error, unless the integration fails: it runs on.
    let mut failed = None;
    (run.stats, run.events) = run_with(model, input, options, |t, sample| {
        if failed.is_none() {
            failed = record(&mut run, t, sample).err();
        }
        ControlFlow::Continue(())
    })?;
    match failed {
        Some(error) => Err(error),
        None => Ok(run),
    }
}

/// Appends `sample` at `t`, with its outputs, supports and energy, to `run`.
fn record(run: &mut Simulation, t: f64, sample: &Sample) -> Result<(), SimulateError> {
    let (outputs, energy) = sample.outputs_and_energy()?;
    run.time.push(t);
    for (series, &v) in run.coordinates.iter_mut().zip(sample.coordinates()) {
        series.push(v);
    }
    for (series, &v) in run.rates.iter_mut().zip(sample.rates()) {
        series.push(v);
    }
    for (series, v) in run.outputs.iter_mut().zip(outputs) {
        series.push(v);
    }
    run.support_displacement.push(sample.support_displacement());
    run.support_acceleration.push(sample.support_acceleration());
    run.energy.push(energy);
    run.work_in.push(sample.work_in());
    run.dissipated.push(sample.dissipated());
    Ok(())
}

/// Simulates `model` as [`simulate`] does, keeping nothing: `observer` is called at each
/// reported time in turn (those of [`SimulateOptions::times`] or
/// [`SimulateOptions::output_step`], the same times as [`simulate`]'s, the state there
/// interpolated by the method's dense output within the step that reaches it) with the
/// time, s, and the [`Sample`] there, and returns [`ControlFlow::Break`] to end the run at
/// that time (an event: a threshold crossed, a state found) or [`ControlFlow::Continue`].
/// The states are [`simulate`]'s bit for bit, which is a caller of this; a long run or a
/// fine output step costs no memory when the observer keeps nothing.
///
/// Returns the steps taken to the end or to the break. Errors: those of [`simulate`];
/// the outputs and the energy are checked when the observer asks for them
/// ([`Sample::outputs`], [`Sample::energy`]).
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
///     }
/// }
///
/// // Released at 0.01 rad, stopped when it first swings through the bottom.
/// let options = SimulateOptions {
///     initial: vec![Initial::value("th", 0.01)],
///     output_step: Some(1e-3),
///     ..SimulateOptions::new(10.0)
/// };
/// let mut bottom = None;
/// let stats = simulate_with(&Pendulum, &SupportInput::still(), &options, |t, sample| {
///     if sample.coordinates()[0] > 0.0 {
///         return ControlFlow::Continue(());
///     }
///     bottom = Some(t);
///     ControlFlow::Break(())
/// })?;
/// // A quarter period of small swings, pi / 2 sqrt(l / g), to within the output step.
/// let quarter = std::f64::consts::FRAC_PI_2 / 9.81f64.sqrt();
/// let bottom = bottom.unwrap();
/// assert!(bottom >= quarter && bottom - quarter < 1e-3);
/// assert!(stats.accepted > 0);
/// # Ok::<(), humanvib::simulate::SimulateError>(())
/// ```
pub fn simulate_with(
    model: &dyn Model,
    input: &SupportInput,
    options: &SimulateOptions,
    observer: impl FnMut(f64, &Sample<'_>) -> ControlFlow<()>,
) -> Result<Stats, SimulateError> {
    run_with(model, input, options, observer).map(|(stats, _)| stats)
}

/// [`simulate_with`], with the springs' switchings it found.
fn run_with(
    model: &dyn Model,
    input: &SupportInput,
    options: &SimulateOptions,
    mut observer: impl FnMut(f64, &Sample<'_>) -> ControlFlow<()>,
) -> Result<(Stats, Vec<SpringEvent>), SimulateError> {
    let info = model.info();
    let (n, s) = (info.dof(), info.support_vars());
    let times = output_times(options)?;
    let tol = tolerances(options)?;
    let moving = input.motion != SupportMotion::Still;
    check_motion(&input.motion)?;
    let e = if moving {
        input
            .excitation
            .vector(&model.linear_system())
            .map_err(SimulateError::Input)?
    } else {
        vec![0.0; s]
    };
    let prepared = Prepared::new(&input.motion);
    let powers = moving || !model.describe().dampers.is_empty();
    let mut supports = SupportValues::new(&prepared, e);
    let mut y0 = initial_state(model, input, &mut supports, options)?;
    // The supports' work and the dissipated energy, from 0.
    y0.extend([0.0, 0.0]);
    let mut eq = Equations::new(model, supports.clone(), powers);
    supports.at(times.get(0));
    eq.watch = events::Watch::new(model, &y0[..n], &supports.u[0]);
    // A first reported time after 0 was reached from 0, which is not reported.
    let mut skip = !times.reports_zero();
    let mut observe = |t: f64, y: &[f64]| {
        if std::mem::take(&mut skip) {
            return ControlFlow::Continue(());
        }
        supports.at(t);
        let sample = Sample {
            model,
            time: t,
            y,
            supports: &supports,
        };
        observer(t, &sample)
    };
    let stats = match options.method {
        Integrator::DormandPrince => dopri::integrate(&mut eq, &y0, &times, &tol, &mut observe),
        Integrator::Trapezoid => trapezoid::integrate(&mut eq, &y0, &times, &tol, &mut observe),
    }
    .map_err(|stop| stopped(info, options.method, n, stop))?;
    Ok((stats, eq.watch.map_or_else(Vec::new, |w| w.events)))
}

/// The tolerances, checked.
fn tolerances(options: &SimulateOptions) -> Result<Tolerances, SimulateError> {
    let bad = |option: &str, value: f64, requirement| SimulateError::Option {
        option: option.to_string(),
        value,
        requirement,
    };
    if !(options.rtol.is_finite() && (1e-14..1.0).contains(&options.rtol)) {
        return Err(bad("rtol", options.rtol, "must be in [1e-14, 1)"));
    }
    if !(options.atol.is_finite() && options.atol > 0.0) {
        return Err(bad("atol", options.atol, "must be finite and > 0"));
    }
    if options.max_steps == 0 {
        return Err(bad("max_steps", 0.0, "must be at least 1"));
    }
    Ok(Tolerances {
        rtol: options.rtol,
        atol: options.atol,
        max_steps: options.max_steps,
    })
}

/// Refuses a signal that is not finite or out of range, naming the field.
fn check_motion(motion: &SupportMotion) -> Result<(), SimulateError> {
    let invalid = |parameter: &str, value: f64, requirement| {
        SimulateError::Input(ResponseError::InvalidTime {
            parameter: parameter.to_string(),
            value,
            requirement,
        })
    };
    match motion {
        SupportMotion::Sine(sine) => {
            if !(sine.frequency_hz.is_finite() && sine.frequency_hz > 0.0) {
                return Err(invalid(
                    "sine.frequency_hz",
                    sine.frequency_hz,
                    "must be finite and > 0",
                ));
            }
            for (field, value) in [
                ("sine.amplitude", sine.amplitude),
                ("sine.phase_deg", sine.phase_deg),
            ] {
                if !value.is_finite() {
                    return Err(invalid(field, value, "must be finite"));
                }
            }
        }
        SupportMotion::Pulse(p) => {
            if !p.amplitude.is_finite() {
                return Err(invalid("pulse.amplitude", p.amplitude, "must be finite"));
            }
            if !(p.duration.is_finite() && p.duration > 0.0) {
                return Err(invalid(
                    "pulse.duration",
                    p.duration,
                    "must be finite and > 0",
                ));
            }
        }
        SupportMotion::Still | SupportMotion::Record(_) => {}
    }
    Ok(())
}

/// The starting state: see the [module](self).
fn initial_state(
    model: &dyn Model,
    input: &SupportInput,
    supports: &mut SupportValues,
    options: &SimulateOptions,
) -> Result<Vec<f64>, SimulateError> {
    let info = model.info();
    let n = info.dof();
    let mut y = vec![0.0; 2 * n];
    y[..n].copy_from_slice(&info.operating_point);
    if input.motion != SupportMotion::Still {
        let system = DampedSystem::new(&model.linear_system(), Damping::Model)
            .map_err(SimulateError::Input)?;
        supports.at(0.0);
        let influence = system.quasi_static_influence();
        for i in 0..n {
            for j in 0..supports.e.len() {
                y[i] += influence[(i, j)] * supports.u[0][j];
                y[n + i] += influence[(i, j)] * supports.u[1][j];
            }
        }
    }
    for initial in &options.initial {
        let Some(i) = info
            .coordinates
            .iter()
            .position(|c| *c == initial.coordinate)
        else {
            return Err(SimulateError::UnknownCoordinate {
                model: info.name.to_string(),
                name: initial.coordinate.clone(),
                known: crate::model_info::owned(&info.coordinates),
            });
        };
        if !initial.value.is_finite() {
            return Err(SimulateError::Option {
                option: format!("initial `{}`", initial.coordinate),
                value: initial.value,
                requirement: "must be finite",
            });
        }
        y[if initial.rate { n + i } else { i }] = initial.value;
    }
    Ok(y)
}

/// The error of a run that stopped, naming the coordinate (`name'` for a rate).
fn stopped(info: &crate::ModelInfo, method: Integrator, n: usize, stop: Stop) -> SimulateError {
    let component = |i: usize| {
        if i >= 2 * n {
            let what = ["the supports' work", "the dissipated energy"];
            return what[(i - 2 * n).min(1)].to_string();
        }
        let name = info
            .coordinates
            .get(i % n.max(1))
            .map_or("?", |c| c.as_ref());
        if i >= n {
            format!("{name}'")
        } else {
            name.to_string()
        }
    };
    match stop {
        Stop::Failed {
            time,
            failure: Failure::NotFinite(i),
            ..
        } => SimulateError::NotFinite {
            model: info.name.to_string(),
            time_s: time,
            component: component(i),
        },
        Stop::Failed {
            time,
            failure: Failure::Support(j),
            ..
        } => SimulateError::NotFinite {
            model: info.name.to_string(),
            time_s: time,
            component: format!(
                "support {}.{}",
                info.supports.get(j / 2).map_or("?", |s| s.as_ref()),
                if j % 2 == 0 { "x" } else { "z" }
            ),
        },
        Stop::Failed {
            time,
            failure: Failure::Singular(i),
            ..
        } => SimulateError::SingularMass {
            model: info.name.to_string(),
            time_s: time,
            coordinate: info
                .coordinates
                .get(i)
                .map_or("?", |c| c.as_ref())
                .to_string(),
        },
        Stop::StepTooSmall {
            time,
            step,
            component: i,
        } => SimulateError::StepTooSmall {
            model: info.name.to_string(),
            time_s: time,
            step_s: step,
            component: component(i),
            method: method.name(),
        },
        Stop::TooManySteps { time, steps } => SimulateError::TooManySteps {
            model: info.name.to_string(),
            time_s: time,
            steps,
        },
    }
}
