//! Time responses by Newmark's average-acceleration method.

use super::{DampedSystem, Excitation, ItemKind, Record, ResponseError, Selector};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::TAU;

/// Most time steps a response may take.
const MAX_STEPS: usize = 10_000_000;

/// The fewest time steps a given time step may leave in a period of the fastest sine: at
/// 10, Newmark's period error `(ω dt)² / 12` is 3 %, and below it the input is no longer
/// resolved (at 2 a sine is sampled at its zeros).
const MIN_STEPS_PER_PERIOD: f64 = 10.0;

/// A sine `amplitude · sin(2π frequency_hz · t + phase)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sine {
    /// Frequency, Hz (finite, > 0).
    pub frequency_hz: f64,
    /// Amplitude: m/s² for a support acceleration, N (or N·m) for a force.
    pub amplitude: f64,
    /// Phase at `t = 0`, degrees.
    pub phase_deg: f64,
}

impl Sine {
    /// A sine of `frequency_hz` Hz, unit amplitude and zero phase; name the amplitude (and
    /// the phase) with [`Sine::amplitude`] and [`Sine::phase_deg`], so that frequency and
    /// amplitude cannot trade places:
    ///
    /// ```
    /// use humanvib::response::Sine;
    ///
    /// let seat = Sine::hz(4.0).amplitude(0.8).phase_deg(90.0); // 4 Hz, 0.8 m/s^2, 90 deg
    /// assert_eq!(
    ///     seat,
    ///     Sine { frequency_hz: 4.0, amplitude: 0.8, phase_deg: 90.0 }
    /// );
    /// assert_eq!(Sine::hz(4.0).amplitude, 1.0);
    /// ```
    #[must_use]
    pub fn hz(frequency_hz: f64) -> Self {
        Sine {
            frequency_hz,
            amplitude: 1.0,
            phase_deg: 0.0,
        }
    }

    /// The same sine with amplitude `amplitude` (m/s² for a support acceleration, N or N·m
    /// for a force).
    #[must_use]
    pub fn amplitude(self, amplitude: f64) -> Self {
        Sine { amplitude, ..self }
    }

    /// The same sine with phase `phase_deg` at `t = 0`, degrees.
    #[must_use]
    pub fn phase_deg(self, phase_deg: f64) -> Self {
        Sine { phase_deg, ..self }
    }

    fn omega(&self) -> f64 {
        TAU * self.frequency_hz
    }

    fn angle(&self, t: f64) -> f64 {
        self.omega() * t + self.phase_deg.to_radians()
    }
}

/// A time signal: a support acceleration (m/s²) or a force (N).
#[derive(Clone, Debug, PartialEq)]
pub enum Signal {
    /// One sine.
    Sine(Sine),
    /// A sum of sines.
    Sines(Vec<Sine>),
    /// A sampled record, linearly interpolated between samples and zero outside them.
    Record(Record),
}

impl Signal {
    /// The signal's value at time `t`, s.
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Signal::Sine(s) => s.amplitude * s.angle(t).sin(),
            Signal::Sines(list) => list.iter().map(|s| s.amplitude * s.angle(t).sin()).sum(),
            Signal::Record(r) => r.value_at(t),
        }
    }

    fn sines(&self) -> &[Sine] {
        match self {
            Signal::Sine(s) => std::slice::from_ref(s),
            Signal::Sines(list) => list,
            Signal::Record(_) => &[],
        }
    }

    /// Velocity and displacement of a sum of sines, exactly: `(-A/ω cos, -A/ω² sin)`.
    fn exact_integrals(&self, t: f64) -> (f64, f64) {
        self.sines().iter().fold((0.0, 0.0), |(v, d), s| {
            let (w, a) = (s.omega(), s.angle(t));
            (
                v - s.amplitude / w * a.cos(),
                d - s.amplitude / (w * w) * a.sin(),
            )
        })
    }

    fn check(&self) -> Result<(), ResponseError> {
        if let Signal::Sines(list) = self
            && list.is_empty()
        {
            return Err(ResponseError::InvalidTime {
                parameter: "sines".to_string(),
                value: 0.0,
                requirement: "must hold at least one sine",
            });
        }
        for (i, s) in self.sines().iter().enumerate() {
            let name = |field: &str| format!("sine[{i}].{field}");
            if !(s.frequency_hz.is_finite() && s.frequency_hz > 0.0) {
                return Err(ResponseError::InvalidTime {
                    parameter: name("frequency_hz"),
                    value: s.frequency_hz,
                    requirement: "must be finite and > 0",
                });
            }
            for (field, value) in [("amplitude", s.amplitude), ("phase_deg", s.phase_deg)] {
                if !value.is_finite() {
                    return Err(ResponseError::InvalidTime {
                        parameter: name(field),
                        value,
                        requirement: "must be finite",
                    });
                }
            }
        }
        Ok(())
    }

    /// The time step the signal itself needs: 100 steps per period of its fastest sine, or
    /// the record's smallest sampling interval.
    fn time_step(&self) -> f64 {
        match self {
            Signal::Record(r) => r.min_time_step(),
            _ => 1.0 / (100.0 * self.fastest_hz()),
        }
    }

    /// The frequency of the fastest sine, Hz (0 for a record).
    fn fastest_hz(&self) -> f64 {
        self.sines()
            .iter()
            .fold(0.0_f64, |a, s| a.max(s.frequency_hz))
    }
}

/// What drives a time response.
///
/// # How support motion enters
///
/// The equations are integrated in the model's own (absolute) coordinates,
/// `M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u) + F`, so that outputs are the same
/// `y = Yq q + Yu u` as in the frequency domain. The support's displacement `u` and velocity
/// `u'` along the axis come from its acceleration:
///
/// * for sines, exactly: acceleration `A sin(ωt + φ)` has velocity `-A/ω cos(ωt + φ)` and
///   displacement `-A/ω² sin(ωt + φ)` (the periodic motion, without drift);
/// * for a record, by the same trapezoidal rule that Newmark's average-acceleration method
///   (γ = 1/2, β = 1/4) applies to the coordinates, from rest: `v += dt (a_n + a_{n+1}) / 2`,
///   `d += dt v_n + dt² (a_n + a_{n+1}) / 4`. A body that moves rigidly with the supports
///   then follows them exactly, so no spurious deformation comes from the integration. A
///   record whose velocity does not return to zero drifts, as the real support would: a
///   baseline correction is the caller's choice.
///
/// The body starts in the quasi-static state of the support's initial motion,
/// `q(0) = S u(0)`, `q'(0) = S u'(0)` with `S = -K⁺ Ku` (at rest when the support starts
/// from rest), so a sine input does not begin with a jolt of the supports against a body
/// at rest; the remaining transient decays with the damping. Under an applied force the
/// body starts at rest.
#[derive(Clone, Debug, PartialEq)]
pub enum TimeInput {
    /// Prescribed motion of supports moving together, given by their acceleration (m/s²).
    Support {
        /// The moving supports and the axis.
        excitation: Excitation,
        /// Their acceleration along the axis, m/s².
        acceleration: Signal,
    },
    /// A generalized force at one coordinate (N or N·m), the supports held still.
    Force {
        /// The coordinate the force acts on.
        coordinate: Selector,
        /// The force.
        force: Signal,
    },
}

/// Settings of a time response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeOptions {
    /// Simulated time from 0, s (finite, > 0).
    pub duration: f64,
    /// Time step, s. `None` chooses, for a record, the record's own (smallest) sampling
    /// interval, so that its samples are integrated as they are and not resampled; for
    /// sines, the smaller of 1/20 of the shortest natural period and 1/100 of the fastest
    /// sine's period. The step is shortened so that a whole number of steps fills
    /// `duration`.
    ///
    /// A step given must not exceed the duration, nor 1/10 of the
    /// fastest sine's period, nor a record's smallest sampling interval (a coarser step
    /// would skip samples), and it must leave at least one step after `settle`; otherwise
    /// the response is refused with [`ResponseError::TimeStepTooCoarse`], not clamped.
    pub time_step: Option<f64>,
    /// The r.m.s. values use the part of the response from this time on, s (`0 <= settle <
    /// duration`), so that the start-up transient can be left out.
    pub settle: f64,
}

impl TimeOptions {
    /// `duration` seconds, automatic time step, r.m.s. over the whole response.
    pub fn new(duration: f64) -> Self {
        TimeOptions {
            duration,
            time_step: None,
            settle: 0.0,
        }
    }
}

/// The time history of one output.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OutputHistory {
    /// The output's name.
    pub name: String,
    /// Displacement `y = Yq q + Yu u` at each time, m (or rad).
    pub displacement: Vec<f64>,
    /// Acceleration `y'' = Yq q'' + Yu u''` at each time, m/s² (or rad/s²).
    pub acceleration: Vec<f64>,
    /// R.m.s. of the displacement from `settle` on.
    pub rms_displacement: f64,
    /// R.m.s. of the acceleration from `settle` on.
    pub rms_acceleration: f64,
}

/// A computed time response.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TimeResponse {
    /// The times, s: `0, dt, 2 dt, ..., duration`.
    pub time: Vec<f64>,
    /// The time step used, s.
    pub time_step: f64,
    /// The start of the r.m.s. window, s.
    pub settle: f64,
    /// The input at each time: support acceleration (m/s²) or force (N).
    pub input: Vec<f64>,
    /// R.m.s. of the input from `settle` on.
    pub rms_input: f64,
    /// The chosen outputs, in the order asked for.
    pub outputs: Vec<OutputHistory>,
}

impl TimeResponse {
    /// The index of the first sample of the r.m.s. window, at or after `settle`.
    pub fn first_settled(&self) -> usize {
        first_settled(self.settle, self.time_step)
    }
}

impl DampedSystem {
    /// The response to `input` of the chosen `outputs` over `options.duration`, by Newmark's
    /// average-acceleration method (γ = 1/2, β = 1/4: unconditionally stable, no numerical
    /// damping; its period error is about `(ω dt)² / 12`). See [`TimeInput`] for how
    /// support motion enters.
    ///
    /// ```
    /// use humanvib::{human_model, Model};
    /// use humanvib::response::{
    ///     Axis, DampedSystem, Damping, Excitation, Signal, Sine, TimeInput, TimeOptions,
    /// };
    ///
    /// human_model! {
    ///     pub model Sprung {
    ///         parameters { m = 50 kg; k = 50 kN/m; }
    ///         gravity 9.81 m/s^2 along -z;
    ///         coordinates { z }
    ///         supports { seat }
    ///         bodies { body: point(m) at (0 m, z); }
    ///         springs { k: body.z - seat.z; }
    ///         outputs { body_z: body.z; }
    ///     }
    /// }
    ///
    /// let system = DampedSystem::new(&Sprung.linear_system(), Damping::Modal(0.2))?;
    /// let input = TimeInput::Support {
    ///     excitation: Excitation::new(["seat"], Axis::Z),
    ///     acceleration: Signal::Sine(Sine::hz(1.0).amplitude(1.0)),
    /// };
    /// let options = TimeOptions { settle: 4.0, ..TimeOptions::new(6.0) };
    /// let response = system.time_response(&input, &["body_z".into()], &options)?;
    /// // Far below resonance (5 Hz) the body follows the seat: r.m.s. near 1/√2 m/s².
    /// let rms = response.outputs[0].rms_acceleration;
    /// assert!((rms - 0.5f64.sqrt()).abs() < 0.05);
    /// # Ok::<(), humanvib::response::ResponseError>(())
    /// ```
    pub fn time_response(
        &self,
        input: &TimeInput,
        outputs: &[Selector],
        options: &TimeOptions,
    ) -> Result<TimeResponse, ResponseError> {
        let s = &self.system;
        if outputs.is_empty() {
            return Err(ResponseError::NoOutputSelected {
                known: crate::model_info::owned(&s.info.outputs),
            });
        }
        let outputs: Vec<usize> = outputs
            .iter()
            .map(|o| o.resolve(ItemKind::Output, &s.info.outputs))
            .collect::<Result<_, _>>()?;
        let drive = self.drive(input, &outputs)?;
        drive.signal.check()?;
        let (steps, dt) = self.steps(drive.signal, options)?;
        let histories = self.newmark(&drive, &outputs, steps, dt)?;
        let first = first_settled(options.settle, dt).min(steps);
        let rms_input = trapezoidal_rms(&histories.input[first..], dt);
        let outputs = outputs
            .iter()
            .zip(histories.outputs)
            .map(|(&o, (displacement, acceleration))| {
                let rms_displacement = trapezoidal_rms(&displacement[first..], dt);
                let rms_acceleration = trapezoidal_rms(&acceleration[first..], dt);
                OutputHistory {
                    name: s.info.outputs[o].to_string(),
                    displacement,
                    acceleration,
                    rms_displacement,
                    rms_acceleration,
                }
            })
            .collect::<Vec<_>>();
        if outputs
            .iter()
            .any(|o| !(o.rms_displacement.is_finite() && o.rms_acceleration.is_finite()))
        {
            return Err(ResponseError::InvalidTime {
                parameter: "response".to_string(),
                value: f64::INFINITY,
                requirement: "must stay finite (the input or the model overflowed)",
            });
        }
        Ok(TimeResponse {
            time: histories.time,
            time_step: dt,
            settle: options.settle,
            input: histories.input,
            rms_input,
            outputs,
        })
    }

    /// How `input` forces the equations of motion, and the chosen outputs' support parts.
    fn drive<'a>(
        &self,
        input: &'a TimeInput,
        outputs: &[usize],
    ) -> Result<Drive<'a>, ResponseError> {
        let s = &self.system;
        let n = s.dof();
        Ok(match input {
            TimeInput::Support {
                excitation,
                acceleration,
            } => {
                let e = DVector::from_vec(excitation.vector(s)?);
                Drive {
                    signal: acceleration,
                    me: &s.support_mass * &e,
                    ce: &self.cu * &e,
                    ke: &s.support_stiffness * &e,
                    fe: DVector::zeros(n),
                    ye: outputs
                        .iter()
                        .map(|&o| s.output_supports.row(o).dot(&e.transpose()))
                        .collect(),
                    influence: Some(&self.quasi_static * &e),
                }
            }
            TimeInput::Force { coordinate, force } => {
                let j = coordinate.resolve(ItemKind::Coordinate, &s.info.coordinates)?;
                let mut fe = DVector::zeros(n);
                fe[j] = 1.0;
                Drive {
                    signal: force,
                    me: DVector::zeros(n),
                    ce: DVector::zeros(n),
                    ke: DVector::zeros(n),
                    fe,
                    ye: vec![0.0; outputs.len()],
                    influence: None,
                }
            }
        })
    }

    /// Newmark's average-acceleration integration over `steps` steps of `dt` from the
    /// starting state of [`TimeInput`], recording the input and the outputs at every time.
    fn newmark(
        &self,
        drive: &Drive,
        outputs: &[usize],
        steps: usize,
        dt: f64,
    ) -> Result<Histories, ResponseError> {
        let s = &self.system;
        let n = s.dof();
        let (mass, damping, stiffness) = (&s.mass, &self.c, &s.stiffness);
        let (mut a_s, mut v_s, mut d_s) = drive.kinematics(0.0);
        let (mut q, mut qd) = match &drive.influence {
            Some(influence) => (influence * d_s, influence * v_s),
            None => (DVector::zeros(n), DVector::zeros(n)),
        };
        let initial = drive.forcing(a_s, v_s, d_s) - damping * &qd - stiffness * &q;
        let mut qdd = mass
            .clone()
            .lu()
            .solve(&initial)
            .ok_or(ResponseError::Singular { frequency_hz: 0.0 })?;
        let (gamma, beta) = (0.5, 0.25);
        let effective: DMatrix<f64> = mass + damping * (gamma * dt) + stiffness * (beta * dt * dt);
        let effective = effective.lu();

        let rows: Vec<_> = outputs
            .iter()
            .map(|&o| s.output_coordinates.row(o).transpose())
            .collect();
        let mut histories = Histories::with_capacity(outputs.len(), steps + 1);
        let mut record = |t: f64, a: f64, d: f64, q: &DVector<f64>, qdd: &DVector<f64>| {
            histories.time.push(t);
            histories.input.push(a);
            for (k, (disp, acc)) in histories.outputs.iter_mut().enumerate() {
                disp.push(rows[k].dot(q) + drive.ye[k] * d);
                acc.push(rows[k].dot(qdd) + drive.ye[k] * a);
            }
        };
        record(0.0, a_s, d_s, &q, &qdd);
        for step in 1..=steps {
            let t = step as f64 * dt;
            let (a_next, mut v_next, mut d_next) = drive.kinematics(t);
            if !drive.exact() {
                v_next = v_s + dt * 0.5 * (a_s + a_next);
                d_next = d_s + dt * v_s + dt * dt * 0.25 * (a_s + a_next);
            }
            let q_pred = &q + &qd * dt + &qdd * ((0.5 - beta) * dt * dt);
            let qd_pred = &qd + &qdd * ((1.0 - gamma) * dt);
            let rhs =
                drive.forcing(a_next, v_next, d_next) - damping * &qd_pred - stiffness * &q_pred;
            qdd = effective
                .solve(&rhs)
                .ok_or(ResponseError::Singular { frequency_hz: 0.0 })?;
            q = q_pred + &qdd * (beta * dt * dt);
            qd = qd_pred + &qdd * (gamma * dt);
            (a_s, v_s, d_s) = (a_next, v_next, d_next);
            record(t, a_s, d_s, &q, &qdd);
        }
        Ok(histories)
    }

    /// The number of steps and the step that fills the duration exactly.
    fn steps(&self, signal: &Signal, options: &TimeOptions) -> Result<(usize, f64), ResponseError> {
        let invalid = |parameter: &str, value: f64, requirement| {
            Err(ResponseError::InvalidTime {
                parameter: parameter.to_string(),
                value,
                requirement,
            })
        };
        let duration = options.duration;
        if !(duration.is_finite() && duration > 0.0) {
            return invalid("duration", duration, "must be finite and > 0");
        }
        if !(options.settle.is_finite() && options.settle >= 0.0 && options.settle < duration) {
            return invalid(
                "settle",
                options.settle,
                "must be finite, >= 0 and less than the duration",
            );
        }
        let wanted = match options.time_step {
            Some(dt) if dt.is_finite() && dt > 0.0 => {
                check_time_step(dt, signal, duration)?;
                dt
            }
            Some(dt) => return invalid("time_step", dt, "must be finite and > 0"),
            None if matches!(signal, Signal::Record(_)) => signal.time_step().min(duration),
            None => {
                let f_max = self
                    .modes()
                    .modes
                    .iter()
                    .fold(0.0_f64, |a, m| a.max(m.frequency_hz));
                let modal = if f_max > 0.0 {
                    1.0 / (20.0 * f_max)
                } else {
                    f64::INFINITY
                };
                modal.min(signal.time_step()).min(duration)
            }
        };
        // The relative slack keeps a step that is a whole fraction of the duration, up to
        // rounding, from adding a step.
        let steps = (duration / wanted * (1.0 - 1e-9)).ceil().max(1.0);
        if steps > MAX_STEPS as f64 {
            return Err(ResponseError::TooManySteps {
                steps,
                limit: MAX_STEPS,
            });
        }
        let steps = steps as usize;
        let dt = duration / steps as f64;
        // The r.m.s. window [settle, duration] must hold two samples at least.
        if first_settled(options.settle, dt) >= steps {
            return match options.time_step {
                Some(given) => Err(ResponseError::TimeStepTooCoarse {
                    time_step: given,
                    limit: duration - options.settle,
                    reason: "the time from `settle` to the duration, so that the r.m.s. \
                             window holds a step",
                }),
                None => invalid(
                    "settle",
                    options.settle,
                    "must leave a time step before the duration",
                ),
            };
        }
        Ok((steps, dt))
    }
}

/// The index of the first sample at or after `settle` on steps of `dt` (a sample within
/// rounding of `settle` counts as at it).
fn first_settled(settle: f64, dt: f64) -> usize {
    (settle / dt * (1.0 - 1e-9)).ceil().max(0.0) as usize
}

/// Refuses a given time step `dt` that exceeds the duration, 1/`MIN_STEPS_PER_PERIOD`
/// of the fastest sine's period or a record's smallest sampling interval.
fn check_time_step(dt: f64, signal: &Signal, duration: f64) -> Result<(), ResponseError> {
    let (limit, reason) = match signal {
        Signal::Record(r) => (
            r.min_time_step(),
            "the record's smallest sampling interval (a coarser step would skip samples)",
        ),
        _ => (
            1.0 / (MIN_STEPS_PER_PERIOD * signal.fastest_hz()),
            "1/10 of the fastest sine's period",
        ),
    };
    // A relative slack of 1e-9 accepts a step equal to the limit up to rounding (a record's
    // intervals written in decimal).
    let too_coarse = |limit: f64| dt > limit * (1.0 + 1e-9);
    if too_coarse(duration) {
        return Err(ResponseError::TimeStepTooCoarse {
            time_step: dt,
            limit: duration,
            reason: "the duration",
        });
    }
    if too_coarse(limit) {
        return Err(ResponseError::TimeStepTooCoarse {
            time_step: dt,
            limit,
            reason,
        });
    }
    Ok(())
}

/// The forcing `g(t) = -(me a + ce v + ke d)` of support motion (with the quasi-static
/// `influence` `S e` that starts the body) or `fe f(t)` of a force, and the outputs'
/// support parts `ye`.
struct Drive<'a> {
    signal: &'a Signal,
    me: DVector<f64>,
    ce: DVector<f64>,
    ke: DVector<f64>,
    fe: DVector<f64>,
    ye: Vec<f64>,
    influence: Option<DVector<f64>>,
}

impl Drive<'_> {
    /// Whether the support's velocity and displacement are known exactly (sines), rather
    /// than integrated from a record.
    fn exact(&self) -> bool {
        !matches!(self.signal, Signal::Record(_))
    }

    /// Support acceleration, velocity and displacement along the axis at `t` (the last two
    /// zero for a record, whose integrals the integrator carries).
    fn kinematics(&self, t: f64) -> (f64, f64, f64) {
        let a = self.signal.value(t);
        if self.exact() {
            let (v, d) = self.signal.exact_integrals(t);
            (a, v, d)
        } else {
            (a, 0.0, 0.0)
        }
    }

    /// The generalized force on the coordinates for support (or force) values `a, v, d`.
    fn forcing(&self, a: f64, v: f64, d: f64) -> DVector<f64> {
        if self.influence.is_some() {
            -(&self.me * a + &self.ce * v + &self.ke * d)
        } else {
            &self.fe * a
        }
    }
}

/// The recorded times, inputs and each output's displacement and acceleration.
struct Histories {
    time: Vec<f64>,
    input: Vec<f64>,
    outputs: Vec<(Vec<f64>, Vec<f64>)>,
}

impl Histories {
    fn with_capacity(outputs: usize, samples: usize) -> Self {
        Histories {
            time: Vec::with_capacity(samples),
            input: Vec::with_capacity(samples),
            outputs: (0..outputs)
                .map(|_| (Vec::with_capacity(samples), Vec::with_capacity(samples)))
                .collect(),
        }
    }
}

/// `sqrt(∫ x² dt / T)` by the trapezoidal rule over samples `dt` apart; the one sample's
/// magnitude when there is only one, 0 when there is none.
pub(crate) fn trapezoidal_rms(samples: &[f64], dt: f64) -> f64 {
    match samples.len() {
        0 => 0.0,
        1 => samples[0].abs(),
        len => {
            let inner: f64 = samples[1..len - 1].iter().map(|v| v * v).sum();
            let ends = 0.5 * (samples[0] * samples[0] + samples[len - 1] * samples[len - 1]);
            ((inner + ends) * dt / (dt * (len - 1) as f64)).sqrt()
        }
    }
}
