//! The prescribed motion of the moving supports: displacement, velocity and acceleration at
//! any time, exact for every kind of signal.

use crate::response::{Excitation, Record, Sine};
use std::f64::consts::{PI, TAU};

/// A half-sine pulse of support acceleration: `amplitude · sin(π t / duration)` for
/// `0 <= t <= duration`, zero after. The support ends it moving at `2 amplitude duration / π`
/// (a shock that changes the support's velocity, as a jolt of a vehicle does).
///
/// ```
/// use humanvib::response::{Axis, Excitation};
/// use humanvib::simulate::{Pulse, SupportInput, SupportMotion};
///
/// // A 2 g jolt of the seat lasting 50 ms.
/// let jolt = SupportInput {
///     excitation: Excitation::new(["seat"], Axis::Z),
///     motion: SupportMotion::Pulse(Pulse { amplitude: 2.0 * 9.81, duration: 0.05 }),
/// };
/// assert_eq!(jolt.excitation.axis, Axis::Z);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pulse {
    /// Peak acceleration, m/s² (finite).
    pub amplitude: f64,
    /// Length of the pulse, s (finite, > 0).
    pub duration: f64,
}

/// How the moving supports move along their axis, given by their acceleration (m/s²) as in
/// [`crate::response::TimeInput`]; their velocity and displacement are its exact integrals.
///
/// ```
/// use humanvib::response::{Record, Sine};
/// use humanvib::simulate::SupportMotion;
///
/// let sine = SupportMotion::Sine(Sine::hz(4.0).amplitude(1.0)); // 4 Hz, 1 m/s^2
/// let record = "time_s,accel_m_s2\n0,0\n0.5,1\n1,0\n".parse::<Record>().unwrap();
/// assert_ne!(sine, SupportMotion::Record(record));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum SupportMotion {
    /// The supports stay where they are (a release from an initial state).
    Still,
    /// A sine acceleration `A sin(ωt + φ)`: velocity `-A/ω cos(ωt + φ)` and displacement
    /// `-A/ω² sin(ωt + φ)`, the periodic motion without drift (as `time` uses).
    Sine(Sine),
    /// A recorded acceleration, linearly interpolated between samples and zero outside them;
    /// velocity and displacement are the exact integrals of that interpolation from rest at
    /// the first sample (after the last sample the supports keep their final velocity).
    Record(Record),
    /// A half-sine pulse of acceleration.
    Pulse(Pulse),
}

/// The moving supports and their motion.
///
/// ```
/// use humanvib::response::{Axis, Excitation, Sine};
/// use humanvib::simulate::{SupportInput, SupportMotion};
///
/// let seat_sine = SupportInput {
///     excitation: Excitation::new(["seat"], Axis::Z),
///     motion: SupportMotion::Sine(Sine::hz(4.0).amplitude(1.0)),
/// };
/// assert_eq!(seat_sine.motion, SupportMotion::Sine(Sine::hz(4.0).amplitude(1.0)));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SupportInput {
    /// The supports that move together, and the axis.
    pub excitation: Excitation,
    /// Their motion along the axis.
    pub motion: SupportMotion,
}

impl SupportInput {
    /// No support moves.
    ///
    /// ```
    /// let still = humanvib::simulate::SupportInput::still();
    /// assert!(still.excitation.supports.is_empty());
    /// ```
    pub fn still() -> Self {
        SupportInput {
            excitation: Excitation::new(Vec::<usize>::new(), crate::response::Axis::Z),
            motion: SupportMotion::Still,
        }
    }
}

/// Displacement, velocity and acceleration along the axis at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Kinematics {
    pub d: f64,
    pub v: f64,
    pub a: f64,
}

/// The support variables under a prepared motion: `u`, `u'`, `u''` of each (`e` times the
/// axis motion, `e` 1 on each moving one) at the last time asked, and the axis motion there.
#[derive(Clone)]
pub(super) struct SupportValues<'a> {
    motion: &'a Prepared<'a>,
    pub e: Vec<f64>,
    /// Support displacements, rates and accelerations.
    pub u: [Vec<f64>; 3],
    /// The axis motion.
    pub k: Kinematics,
}

impl<'a> SupportValues<'a> {
    pub(super) fn new(motion: &'a Prepared<'a>, e: Vec<f64>) -> Self {
        let s = e.len();
        SupportValues {
            motion,
            e,
            u: std::array::from_fn(|_| vec![0.0; s]),
            k: Kinematics::default(),
        }
    }

    /// The values at time `t`.
    pub(super) fn at(&mut self, t: f64) {
        let k = self.motion.at(t);
        // The still variables stay 0 even when the motion overflows (0 * inf is NaN).
        for (i, &e) in self.e.iter().enumerate() {
            let moving = e != 0.0;
            self.u[0][i] = if moving { e * k.d } else { 0.0 };
            self.u[1][i] = if moving { e * k.v } else { 0.0 };
            self.u[2][i] = if moving { e * k.a } else { 0.0 };
        }
        self.k = k;
    }
}

/// A support motion ready to evaluate: a record's integrals at its samples precomputed.
pub(super) enum Prepared<'a> {
    Still,
    Sine(Sine),
    Pulse(Pulse),
    Record {
        record: &'a Record,
        /// Velocity and displacement at each sample.
        v: Vec<f64>,
        d: Vec<f64>,
    },
}

impl<'a> Prepared<'a> {
    pub(super) fn new(motion: &'a SupportMotion) -> Self {
        match motion {
            SupportMotion::Still => Prepared::Still,
            SupportMotion::Sine(s) => Prepared::Sine(*s),
            SupportMotion::Pulse(p) => Prepared::Pulse(*p),
            SupportMotion::Record(record) => {
                let (t, a) = (record.time(), record.values());
                let (mut v, mut d) = (vec![0.0; t.len()], vec![0.0; t.len()]);
                for k in 1..t.len() {
                    let h = t[k] - t[k - 1];
                    v[k] = v[k - 1] + h * (a[k - 1] + a[k]) / 2.0;
                    d[k] = d[k - 1] + h * v[k - 1] + h * h * (2.0 * a[k - 1] + a[k]) / 6.0;
                }
                Prepared::Record { record, v, d }
            }
        }
    }

    /// The motion at time `t`, s.
    pub(super) fn at(&self, t: f64) -> Kinematics {
        match self {
            Prepared::Still => Kinematics::default(),
            Prepared::Sine(s) => {
                let w = TAU * s.frequency_hz;
                let (sin, cos) = (w * t + s.phase_deg.to_radians()).sin_cos();
                Kinematics {
                    d: -s.amplitude / (w * w) * sin,
                    v: -s.amplitude / w * cos,
                    a: s.amplitude * sin,
                }
            }
            Prepared::Pulse(p) => pulse_at(p, t),
            Prepared::Record { record, v, d } => record_at(record, v, d, t),
        }
    }
}

fn pulse_at(p: &Pulse, t: f64) -> Kinematics {
    let (a, tp) = (p.amplitude, p.duration);
    if t <= 0.0 {
        return Kinematics::default();
    }
    let w = PI / tp;
    if t >= tp {
        let v = 2.0 * a / w;
        return Kinematics {
            d: a * tp / w + v * (t - tp),
            v,
            a: 0.0,
        };
    }
    let (sin, cos) = (w * t).sin_cos();
    Kinematics {
        d: a / w * (t - sin / w),
        v: a / w * (1.0 - cos),
        a: a * sin,
    }
}

fn record_at(record: &Record, v: &[f64], d: &[f64], t: f64) -> Kinematics {
    let (times, values) = (record.time(), record.values());
    let last = times.len() - 1;
    if t <= times[0] {
        return Kinematics::default();
    }
    if t >= times[last] {
        return Kinematics {
            d: d[last] + v[last] * (t - times[last]),
            v: v[last],
            a: 0.0,
        };
    }
    // The segment [t_k, t_k+1] holding t.
    let k = times.partition_point(|&x| x <= t) - 1;
    let tau = t - times[k];
    let slope = (values[k + 1] - values[k]) / (times[k + 1] - times[k]);
    Kinematics {
        d: d[k] + v[k] * tau + values[k] * tau * tau / 2.0 + slope * tau.powi(3) / 6.0,
        v: v[k] + values[k] * tau + slope * tau * tau / 2.0,
        a: values[k] + slope * tau,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each motion's velocity and displacement are the integrals of its acceleration: central
    /// differences of d give v, of v give a.
    #[test]
    fn velocity_and_displacement_integrate_the_acceleration() {
        let record = Record::new(vec![0.1, 0.3, 0.4, 0.9], vec![1.0, -2.0, 0.5, 0.0]).unwrap();
        let motions = [
            SupportMotion::Sine(Sine {
                frequency_hz: 2.0,
                amplitude: 3.0,
                phase_deg: 30.0,
            }),
            SupportMotion::Pulse(Pulse {
                amplitude: 2.0,
                duration: 0.25,
            }),
            SupportMotion::Record(record),
        ];
        for m in &motions {
            let p = Prepared::new(m);
            for i in 1..100 {
                let (t, h) = (0.0123 * i as f64, 1e-6);
                let (lo, mid, hi) = (p.at(t - h), p.at(t), p.at(t + h));
                let dv = (hi.d - lo.d) / (2.0 * h);
                let da = (hi.v - lo.v) / (2.0 * h);
                assert!((dv - mid.v).abs() < 1e-6, "{m:?} at {t}: {dv} vs {}", mid.v);
                assert!(
                    (da - mid.a).abs() < 1e-5 * (1.0 + mid.a.abs()),
                    "{m:?} at {t}"
                );
            }
        }
    }
}
