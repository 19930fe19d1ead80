//! ISO 2631-1 frequency weightings and the evaluation of whole-body vibration.
//!
//! The weightings Wk, Wd, Wc, We, Wj and Wf are defined (ISO 2631-1:1997, identically
//! ISO 8041-1:2017 Table 3) as the product of four analog stages, with `s = i 2π f`,
//! `ω_i = 2π f_i` and `Q1 = Q2 = 1/√2`:
//!
//! ```text
//! high-pass band limit   Hh(s) = 1 / (1 + ω1/(Q1 s) + (ω1/s)²)
//! low-pass band limit    Hl(s) = 1 / (1 + s/(Q2 ω2) + (s/ω2)²)
//! a-v transition         Ht(s) = K (1 + s/ω3) / (1 + s/(Q4 ω4) + (s/ω4)²)
//! upward step            Hs(s) = (ω5/ω6)² (1 + s/(Q5 ω5) + (s/ω5)²) / (1 + s/(Q6 ω6) + (s/ω6)²)
//! H = Hh Hl Ht Hs
//! ```
//!
//! A term `s/ω` whose corner is infinite is 0, and a stage whose corners are all infinite
//! is 1. [`Weighting::gain`] evaluates `H` at any frequency; [`weight_spectrum`] applies it
//! to a spectrum; [`WeightingFilter`] is its digital counterpart for time histories.
//!
//! Evaluation (ISO 2631-1, 6.2-6.3): the weighted r.m.s. `a_w` ([`rms`]), the running
//! r.m.s. with linear integration over `τ = 1 s` ([`running_rms`]) and its maximum, the
//! maximum transient vibration value MTVV ([`mtvv`]), the vibration dose value
//! `VDV = (∫ a_w⁴ dt)^{1/4}` ([`vdv`]), and the comfort reactions of Annex C
//! ([`comfort_reactions`]), whose ranges overlap.
//!
//! ```
//! use humanvib::iso2631::{comfort_reactions, ComfortReaction, Weighting};
//!
//! // Wk is about 0.48 at 1 Hz, near 1.05 at 5-6.3 Hz: vertical seat vibration is most
//! // felt between 4 and 8 Hz.
//! assert!((Weighting::Wk.magnitude(1.0)? - 0.482).abs() < 0.001);
//! assert!(Weighting::Wk.magnitude(5.0)? > 1.0);
//! assert_eq!(
//!     comfort_reactions(0.55)?,
//!     vec![ComfortReaction::ALittleUncomfortable, ComfortReaction::FairlyUncomfortable]
//! );
//! # Ok::<(), humanvib::iso2631::WeightingError>(())
//! ```

use crate::response::FrequencyResponse;
use nalgebra::Complex;
use std::f64::consts::{FRAC_1_SQRT_2, TAU};
use std::fmt;
use std::str::FromStr;

/// The running r.m.s. integration time of ISO 2631-1 for MTVV, s.
pub const INTEGRATION_TIME: f64 = 1.0;

/// A frequency weighting of ISO 2631-1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// Vertical (z) on the seat and at the feet, for health, comfort and perception.
    Wk,
    /// Horizontal (x, y), for health, comfort and perception.
    Wd,
    /// Seat-back, fore-and-aft (x).
    Wc,
    /// Rotational vibration (roll, pitch, yaw).
    We,
    /// Vertical at the head of a recumbent person.
    Wj,
    /// Vertical, for motion sickness.
    Wf,
}

/// The constants of one weighting (frequencies in Hz; `None` is an infinite corner).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightingParameters {
    /// High-pass band limit `f1` (with `Q1 = 1/√2`).
    pub f1: f64,
    /// Low-pass band limit `f2` (with `Q2 = 1/√2`).
    pub f2: f64,
    /// a-v transition numerator corner `f3`.
    pub f3: Option<f64>,
    /// a-v transition denominator corner `f4`; `None` makes the stage 1.
    pub f4: Option<f64>,
    /// Quality factor `Q4` (unused without `f4`).
    pub q4: f64,
    /// Upward step numerator corner `f5`; `None` (with `f6`) makes the stage 1.
    pub f5: Option<f64>,
    /// Quality factor `Q5` (unused without `f5`).
    pub q5: f64,
    /// Upward step denominator corner `f6`.
    pub f6: Option<f64>,
    /// Quality factor `Q6` (unused without `f6`).
    pub q6: f64,
    /// Gain `K` of the a-v transition.
    pub k: f64,
}

impl Weighting {
    /// Every weighting, in the order of the standard's table.
    pub const ALL: [Weighting; 6] = [
        Weighting::Wk,
        Weighting::Wd,
        Weighting::Wc,
        Weighting::We,
        Weighting::Wj,
        Weighting::Wf,
    ];

    /// The weighting's symbol, e.g. `Wk`.
    pub fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wc => "Wc",
            Weighting::We => "We",
            Weighting::Wj => "Wj",
            Weighting::Wf => "Wf",
        }
    }

    /// What the weighting is for.
    pub fn usage(self) -> &'static str {
        match self {
            Weighting::Wk => "vertical z, seat and feet (health, comfort)",
            Weighting::Wd => "horizontal x, y",
            Weighting::Wc => "seat-back x",
            Weighting::We => "rotational",
            Weighting::Wj => "vertical, head (recumbent)",
            Weighting::Wf => "motion sickness, z",
        }
    }

    /// The constants of ISO 2631-1 (ISO 8041-1 Table 3).
    pub fn parameters(self) -> WeightingParameters {
        let band = |f3: Option<f64>, f4: Option<f64>, q4: f64| WeightingParameters {
            f1: 0.4,
            f2: 100.0,
            f3,
            f4,
            q4,
            f5: None,
            q5: 0.0,
            f6: None,
            q6: 0.0,
            k: 1.0,
        };
        match self {
            Weighting::Wk => WeightingParameters {
                f5: Some(2.37),
                q5: 0.91,
                f6: Some(3.35),
                q6: 0.91,
                ..band(Some(12.5), Some(12.5), 0.63)
            },
            Weighting::Wd => band(Some(2.0), Some(2.0), 0.63),
            Weighting::Wc => band(Some(8.0), Some(8.0), 0.63),
            Weighting::We => band(Some(1.0), Some(1.0), 0.63),
            Weighting::Wj => WeightingParameters {
                f5: Some(3.75),
                q5: 0.91,
                f6: Some(5.32),
                q6: 0.91,
                ..band(None, None, 0.0)
            },
            Weighting::Wf => WeightingParameters {
                f1: 0.08,
                f2: 0.63,
                f3: None,
                f4: Some(0.25),
                q4: 0.86,
                f5: Some(0.0625),
                q5: 0.80,
                f6: Some(0.10),
                q6: 0.80,
                k: 1.0,
            },
        }
    }

    /// The analog transfer function `H(s)` at any complex `s` (rad/s), as the product of
    /// the four stages. `H(i 2π f)` is [`Weighting::gain`].
    pub fn transfer(self, s: Complex<f64>) -> Complex<f64> {
        self.stages()
            .iter()
            .map(|stage| stage.eval(s))
            .product::<Complex<f64>>()
    }

    /// The complex gain `H(i 2π f)` at `frequency_hz` (finite, `>= 0`).
    pub fn gain(self, frequency_hz: f64) -> Result<Complex<f64>, WeightingError> {
        if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
            return Err(WeightingError::InvalidFrequency {
                value: frequency_hz,
            });
        }
        Ok(self.transfer(Complex::new(0.0, TAU * frequency_hz)))
    }

    /// The weighting factor `|H(i 2π f)|` at `frequency_hz` (finite, `>= 0`).
    pub fn magnitude(self, frequency_hz: f64) -> Result<f64, WeightingError> {
        Ok(self.gain(frequency_hz)?.norm())
    }

    /// The stages as ratios of polynomials in `s`, each with the frequency (rad/s) its
    /// digital counterpart is pre-warped at.
    fn stages(self) -> Vec<Stage> {
        let p = self.parameters();
        let w = |f: f64| TAU * f;
        let (w1, w2) = (w(p.f1), w(p.f2));
        let q = FRAC_1_SQRT_2;
        let mut stages = vec![
            // Hh = s² / (s² + ω1/Q1 s + ω1²), the same as 1 / (1 + ω1/(Q1 s) + (ω1/s)²).
            Stage {
                num: [0.0, 0.0, 1.0],
                den: [w1 * w1, w1 / q, 1.0],
                warp: w1,
            },
            Stage {
                num: [1.0, 0.0, 0.0],
                den: [1.0, 1.0 / (q * w2), 1.0 / (w2 * w2)],
                warp: w2,
            },
        ];
        if let Some(f4) = p.f4 {
            let w4 = w(f4);
            let inv3 = p.f3.map_or(0.0, |f3| 1.0 / w(f3));
            stages.push(Stage {
                num: [p.k, p.k * inv3, 0.0],
                den: [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)],
                warp: w4,
            });
        } else if p.k != 1.0 {
            stages.push(Stage {
                num: [p.k, 0.0, 0.0],
                den: [1.0, 0.0, 0.0],
                warp: w1,
            });
        }
        if let (Some(f5), Some(f6)) = (p.f5, p.f6) {
            let (w5, w6) = (w(f5), w(f6));
            let g = (w5 / w6) * (w5 / w6);
            stages.push(Stage {
                num: [g, g / (p.q5 * w5), g / (w5 * w5)],
                den: [1.0, 1.0 / (p.q6 * w6), 1.0 / (w6 * w6)],
                warp: (w5 * w6).sqrt(),
            });
        }
        stages
    }

    /// The highest corner frequency, Hz: a digital filter needs its sampling rate above
    /// twice this.
    fn highest_corner(self) -> f64 {
        let p = self.parameters();
        [Some(p.f1), Some(p.f2), p.f3, p.f4, p.f5, p.f6]
            .into_iter()
            .flatten()
            .fold(0.0, f64::max)
    }
}

impl fmt::Display for Weighting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Weighting {
    type Err = WeightingError;

    /// Parses a symbol such as `Wk`, `wk` or `k`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim().to_ascii_lowercase();
        let t = t.strip_prefix('w').unwrap_or(&t);
        Ok(match t {
            "k" => Weighting::Wk,
            "d" => Weighting::Wd,
            "c" => Weighting::Wc,
            "e" => Weighting::We,
            "j" => Weighting::Wj,
            "f" => Weighting::Wf,
            _ => {
                return Err(WeightingError::Unknown {
                    name: s.to_string(),
                });
            }
        })
    }
}

/// One stage `(n0 + n1 s + n2 s²) / (d0 + d1 s + d2 s²)`.
#[derive(Clone, Copy, Debug)]
struct Stage {
    num: [f64; 3],
    den: [f64; 3],
    warp: f64,
}

impl Stage {
    fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let p = |c: [f64; 3]| (s * c[2] + c[1]) * s + c[0];
        p(self.num) / p(self.den)
    }

    /// The bilinear transform `s = c (1 - z⁻¹) / (1 + z⁻¹)` with `c = ω_p / tan(ω_p T / 2)`,
    /// so that the digital stage equals the analog one exactly at `ω_p`.
    fn digital(&self, sample_period: f64) -> Biquad {
        let c = self.warp / (self.warp * sample_period / 2.0).tan();
        let map = |p: [f64; 3]| {
            [
                p[0] + p[1] * c + p[2] * c * c,
                2.0 * (p[0] - p[2] * c * c),
                p[0] - p[1] * c + p[2] * c * c,
            ]
        };
        let (b, a) = (map(self.num), map(self.den));
        Biquad {
            b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]],
            a: [a[1] / a[0], a[2] / a[0]],
            state: [0.0; 2],
        }
    }
}

/// `y = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²) x`, transposed direct form II.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    state: [f64; 2],
}

impl Biquad {
    #[inline]
    fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.state[0];
        self.state[0] = self.b[1] * x - self.a[0] * y + self.state[1];
        self.state[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    fn response(&self, z_inv: Complex<f64>) -> Complex<f64> {
        let num = (z_inv * self.b[2] + self.b[1]) * z_inv + self.b[0];
        let den = (z_inv * self.a[1] + self.a[0]) * z_inv + 1.0;
        num / den
    }
}

/// A digital weighting filter for uniformly sampled time histories: each analog stage
/// mapped by the bilinear transform, pre-warped at its own corner (`f1`, `f2`, `f4`, and
/// `√(f5 f6)`), so that the band limits and transitions fall where the standard puts them.
///
/// The sampling rate must exceed twice the weighting's highest corner (200 Hz for all but
/// Wf). The bilinear transform compresses frequencies towards the Nyquist frequency, so
/// for gains within about 1 % up to 80 Hz sample at 2 kHz or more; below 20 Hz, 500 Hz
/// suffices. The filter is causal and starts at rest, like an instrument.
///
/// ```
/// use humanvib::iso2631::{Weighting, WeightingFilter};
///
/// let filter = WeightingFilter::new(Weighting::Wk, 2000.0)?;
/// let analog = Weighting::Wk.magnitude(8.0)?;
/// assert!((filter.response(8.0)?.norm() - analog).abs() < 1e-3 * analog);
/// # Ok::<(), humanvib::iso2631::WeightingError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    sample_rate_hz: f64,
    sections: Vec<Biquad>,
}

impl WeightingFilter {
    /// The filter of `weighting` at `sample_rate_hz` samples per second.
    pub fn new(weighting: Weighting, sample_rate_hz: f64) -> Result<Self, WeightingError> {
        let corner = weighting.highest_corner();
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 2.0 * corner) {
            return Err(WeightingError::InvalidSampleRate {
                value: sample_rate_hz,
                weighting,
                minimum: 2.0 * corner,
            });
        }
        let period = 1.0 / sample_rate_hz;
        Ok(WeightingFilter {
            weighting,
            sample_rate_hz,
            sections: weighting
                .stages()
                .iter()
                .map(|s| s.digital(period))
                .collect(),
        })
    }

    /// The weighting.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The sampling rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// Filters one sample, continuing from the filter's state.
    pub fn process(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |v, s| s.step(v))
    }

    /// Filters a sequence of samples, continuing from the filter's state.
    pub fn filter(&mut self, samples: &[f64]) -> Vec<f64> {
        samples.iter().map(|&x| self.process(x)).collect()
    }

    /// Returns the filter to rest.
    pub fn reset(&mut self) {
        for s in &mut self.sections {
            s.state = [0.0; 2];
        }
    }

    /// The digital filter's complex gain at `frequency_hz` (finite, `>= 0`), to compare
    /// with the analog [`Weighting::gain`].
    pub fn response(&self, frequency_hz: f64) -> Result<Complex<f64>, WeightingError> {
        if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
            return Err(WeightingError::InvalidFrequency {
                value: frequency_hz,
            });
        }
        let theta = TAU * frequency_hz / self.sample_rate_hz;
        let z_inv = Complex::new(theta.cos(), -theta.sin());
        Ok(self
            .sections
            .iter()
            .map(|s| s.response(z_inv))
            .product::<Complex<f64>>())
    }
}

/// Why a weighting or an evaluation could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum WeightingError {
    /// A frequency that is negative or not finite.
    InvalidFrequency {
        /// The frequency given, Hz.
        value: f64,
    },
    /// A sampling rate too low for the weighting (or not finite).
    InvalidSampleRate {
        /// The sampling rate given, Hz.
        value: f64,
        /// The weighting.
        weighting: Weighting,
        /// The rate it must exceed, Hz.
        minimum: f64,
    },
    /// A time step or integration time that is not finite and positive.
    InvalidTime {
        /// What it is (`time_step`, `integration_time`).
        parameter: &'static str,
        /// Its value, s.
        value: f64,
    },
    /// A signal with too few samples.
    TooFewSamples {
        /// The number found.
        found: usize,
        /// The number needed.
        needed: usize,
    },
    /// A sample that is not finite.
    NonFiniteSample {
        /// The sample, counted from 0.
        index: usize,
    },
    /// A spectrum whose frequencies and values differ in number.
    LengthMismatch {
        /// Number of frequencies.
        frequencies: usize,
        /// Number of values.
        values: usize,
    },
    /// An r.m.s. value that is negative or not finite.
    InvalidValue {
        /// The value given, m/s².
        value: f64,
    },
    /// A weighting symbol that is not one of the standard's.
    Unknown {
        /// The text given.
        name: String,
    },
}

impl fmt::Display for WeightingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WeightingError::InvalidFrequency { value } => write!(
                f,
                "frequency {value} Hz is invalid: it must be finite and >= 0"
            ),
            WeightingError::InvalidSampleRate {
                value,
                weighting,
                minimum,
            } => write!(
                f,
                "sampling rate {value} Hz is too low for {weighting}: it must exceed \
                 {minimum} Hz (twice the weighting's highest corner)"
            ),
            WeightingError::InvalidTime { parameter, value } => write!(
                f,
                "`{parameter}` is {value} s, but it must be finite and > 0"
            ),
            WeightingError::TooFewSamples { found, needed } => write!(
                f,
                "the signal has {found} samples; at least {needed} are needed"
            ),
            WeightingError::NonFiniteSample { index } => {
                write!(f, "sample {index} of the signal is not finite")
            }
            WeightingError::LengthMismatch {
                frequencies,
                values,
            } => write!(
                f,
                "the spectrum has {frequencies} frequencies but {values} values"
            ),
            WeightingError::InvalidValue { value } => write!(
                f,
                "the r.m.s. value {value} m/s^2 is invalid: it must be finite and >= 0"
            ),
            WeightingError::Unknown { name } => write!(
                f,
                "unknown weighting `{name}`; the weightings are Wk, Wd, Wc, We, Wj, Wf"
            ),
        }
    }
}

impl std::error::Error for WeightingError {}

/// Multiplies each value of a spectrum by the weighting's complex gain at its frequency.
///
/// ```
/// use humanvib::iso2631::{weight_spectrum, Weighting};
/// use nalgebra::Complex;
///
/// let one = Complex::new(1.0, 0.0);
/// let weighted = weight_spectrum(Weighting::Wd, &[1.0, 10.0], &[one, one])?;
/// assert_eq!(weighted[0], Weighting::Wd.gain(1.0)?);
/// # Ok::<(), humanvib::iso2631::WeightingError>(())
/// ```
pub fn weight_spectrum(
    weighting: Weighting,
    frequency_hz: &[f64],
    values: &[Complex<f64>],
) -> Result<Vec<Complex<f64>>, WeightingError> {
    if frequency_hz.len() != values.len() {
        return Err(WeightingError::LengthMismatch {
            frequencies: frequency_hz.len(),
            values: values.len(),
        });
    }
    frequency_hz
        .iter()
        .zip(values)
        .map(|(&f, &v)| Ok(weighting.gain(f)? * v))
        .collect()
}

/// A frequency response weighted by `weighting` (e.g. a frequency-weighted
/// seat-to-head transmissibility); its label and unit say so.
pub fn weight_response(
    weighting: Weighting,
    response: &FrequencyResponse,
) -> Result<FrequencyResponse, WeightingError> {
    Ok(FrequencyResponse {
        values: weight_spectrum(weighting, &response.frequency_hz, &response.values)?,
        label: format!("{weighting}-weighted {}", response.label),
        ..response.clone()
    })
}

/// A time history (uniform step `time_step`, s) weighted by `weighting` through a
/// [`WeightingFilter`] that starts at rest.
pub fn weighted_history(
    weighting: Weighting,
    samples: &[f64],
    time_step: f64,
) -> Result<Vec<f64>, WeightingError> {
    check_signal(samples, time_step, 1)?;
    Ok(WeightingFilter::new(weighting, 1.0 / time_step)?.filter(samples))
}

fn check_signal(samples: &[f64], time_step: f64, needed: usize) -> Result<(), WeightingError> {
    if !(time_step.is_finite() && time_step > 0.0) {
        return Err(WeightingError::InvalidTime {
            parameter: "time_step",
            value: time_step,
        });
    }
    if samples.len() < needed {
        return Err(WeightingError::TooFewSamples {
            found: samples.len(),
            needed,
        });
    }
    if let Some(index) = samples.iter().position(|v| !v.is_finite()) {
        return Err(WeightingError::NonFiniteSample { index });
    }
    Ok(())
}

/// `∫ x^p dt` from the first to each sample, by the trapezoidal rule (`out[0] = 0`).
fn cumulative(samples: &[f64], time_step: f64, power: i32) -> Vec<f64> {
    let mut out = Vec::with_capacity(samples.len());
    let mut total = 0.0;
    let mut previous = None;
    for &x in samples {
        let v = x.abs().powi(power);
        if let Some(p) = previous {
            total += 0.5 * (p + v) * time_step;
        }
        out.push(total);
        previous = Some(v);
    }
    out
}

/// The r.m.s. `sqrt(1/T ∫ a² dt)` of a uniformly sampled signal over its duration
/// `T = (N - 1) time_step`, by the trapezoidal rule (exact for a sine sampled at more than
/// two points per period over whole periods). Needs at least 2 samples.
///
/// ```
/// use humanvib::iso2631::rms;
///
/// let dt = 1e-3;
/// let a: Vec<f64> = (0..=2000).map(|k| 2.0 * (std::f64::consts::TAU * 5.0 * k as f64 * dt).sin()).collect();
/// assert!((rms(&a, dt)? - 2.0 / 2f64.sqrt()).abs() < 1e-12);
/// # Ok::<(), humanvib::iso2631::WeightingError>(())
/// ```
pub fn rms(samples: &[f64], time_step: f64) -> Result<f64, WeightingError> {
    check_signal(samples, time_step, 2)?;
    let integral = cumulative(samples, time_step, 2)[samples.len() - 1];
    Ok((integral / (time_step * (samples.len() - 1) as f64)).sqrt())
}

/// The running r.m.s. with linear integration (ISO 2631-1 eq. 2):
/// `a(t0) = sqrt(1/τ ∫_{t0-τ}^{t0} a² dt)` at every sample time `t0`, the signal being zero
/// before it starts (as an instrument that starts at rest sees it). `τ` is
/// `integration_time` (1 s for the MTVV); a window edge between samples is interpolated.
pub fn running_rms(
    samples: &[f64],
    time_step: f64,
    integration_time: f64,
) -> Result<Vec<f64>, WeightingError> {
    check_signal(samples, time_step, 1)?;
    if !(integration_time.is_finite() && integration_time > 0.0) {
        return Err(WeightingError::InvalidTime {
            parameter: "integration_time",
            value: integration_time,
        });
    }
    let integral = cumulative(samples, time_step, 2);
    let window = integration_time / time_step;
    Ok((0..samples.len())
        .map(|k| {
            let start = k as f64 - window;
            let before = if start <= 0.0 {
                0.0
            } else {
                let i = start.floor() as usize;
                let w = start - i as f64;
                let next = integral[(i + 1).min(samples.len() - 1)];
                integral[i] + w * (next - integral[i])
            };
            ((integral[k] - before).max(0.0) / integration_time).sqrt()
        })
        .collect())
}

/// The maximum transient vibration value: the largest running r.m.s. with `τ = 1 s`.
pub fn mtvv(samples: &[f64], time_step: f64) -> Result<f64, WeightingError> {
    Ok(running_rms(samples, time_step, INTEGRATION_TIME)?
        .into_iter()
        .fold(0.0, f64::max))
}

/// The vibration dose value `VDV = (∫ a⁴ dt)^{1/4}` over the signal, m/s^1.75, by the
/// trapezoidal rule. For a sine of amplitude `A` over whole periods, `A (3T/8)^{1/4}`.
pub fn vdv(samples: &[f64], time_step: f64) -> Result<f64, WeightingError> {
    check_signal(samples, time_step, 2)?;
    Ok(cumulative(samples, time_step, 4)[samples.len() - 1].powf(0.25))
}

/// The vibration total value `sqrt(Σ (k_i a_i)²)` of axes' weighted r.m.s. values `a_i`
/// with multiplying factors `k_i` (for health on the seat: 1.4 for x and y, 1 for z).
pub fn vibration_total_value(axes: &[(f64, f64)]) -> f64 {
    axes.iter()
        .map(|(a, k)| (k * a) * (k * a))
        .sum::<f64>()
        .sqrt()
}

/// The evaluation of one weighted time history.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The weighting applied.
    pub weighting: Weighting,
    /// The signal's duration `T = (N - 1) dt`, s.
    pub duration: f64,
    /// The weighted r.m.s. acceleration `a_w`, m/s².
    pub a_w: f64,
    /// The maximum transient vibration value (running r.m.s., 1 s), m/s².
    pub mtvv: f64,
    /// The vibration dose value, m/s^1.75.
    pub vdv: f64,
    /// The largest weighted acceleration magnitude, m/s².
    pub peak: f64,
    /// `peak / a_w`: the standard's basic method suits crest factors up to 9.
    pub crest_factor: f64,
}

impl Evaluation {
    /// `MTVV / a_w`; above 1.5 the standard recommends the running r.m.s. method too.
    pub fn mtvv_ratio(&self) -> f64 {
        self.mtvv / self.a_w
    }

    /// `VDV / (a_w T^{1/4})`; above 1.75 the standard recommends the VDV too.
    pub fn vdv_ratio(&self) -> f64 {
        self.vdv / (self.a_w * self.duration.powf(0.25))
    }

    /// The comfort reactions whose ranges contain `a_w`.
    pub fn reactions(&self) -> Vec<ComfortReaction> {
        reactions_of(self.a_w)
    }
}

/// Weights an acceleration history (m/s², uniform step `time_step`) with `weighting` and
/// evaluates it: `a_w`, MTVV, VDV, peak and crest factor.
///
/// ```
/// use humanvib::iso2631::{evaluate, Weighting};
///
/// // 10 s of 1 m/s² at 6.3 Hz, sampled at 1 kHz.
/// let dt = 1e-3;
/// let a: Vec<f64> = (0..=10_000).map(|k| (std::f64::consts::TAU * 6.3 * k as f64 * dt).sin()).collect();
/// let e = evaluate(Weighting::Wk, &a, dt)?;
/// let expected = Weighting::Wk.magnitude(6.3)? / 2f64.sqrt();
/// assert!((e.a_w - expected).abs() < 0.01 * expected);
/// # Ok::<(), humanvib::iso2631::WeightingError>(())
/// ```
pub fn evaluate(
    weighting: Weighting,
    samples: &[f64],
    time_step: f64,
) -> Result<Evaluation, WeightingError> {
    check_signal(samples, time_step, 2)?;
    let weighted = weighted_history(weighting, samples, time_step)?;
    let a_w = rms(&weighted, time_step)?;
    let peak = weighted.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    Ok(Evaluation {
        weighting,
        duration: time_step * (samples.len() - 1) as f64,
        a_w,
        mtvv: mtvv(&weighted, time_step)?,
        vdv: vdv(&weighted, time_step)?,
        peak,
        crest_factor: if a_w > 0.0 { peak / a_w } else { 0.0 },
    })
}

/// A reaction to vibration comfort in public transport (ISO 2631-1, Annex C).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ComfortReaction {
    /// `a_w < 0.315 m/s²`.
    NotUncomfortable,
    /// `0.315 ≤ a_w ≤ 0.63 m/s²`.
    ALittleUncomfortable,
    /// `0.5 ≤ a_w ≤ 1 m/s²`.
    FairlyUncomfortable,
    /// `0.8 ≤ a_w ≤ 1.6 m/s²`.
    Uncomfortable,
    /// `1.25 ≤ a_w ≤ 2.5 m/s²`.
    VeryUncomfortable,
    /// `a_w > 2 m/s²`.
    ExtremelyUncomfortable,
}

impl ComfortReaction {
    /// Every reaction, from the mildest.
    pub const ALL: [ComfortReaction; 6] = [
        ComfortReaction::NotUncomfortable,
        ComfortReaction::ALittleUncomfortable,
        ComfortReaction::FairlyUncomfortable,
        ComfortReaction::Uncomfortable,
        ComfortReaction::VeryUncomfortable,
        ComfortReaction::ExtremelyUncomfortable,
    ];

    /// The standard's wording, e.g. `a little uncomfortable`.
    pub fn description(self) -> &'static str {
        match self {
            ComfortReaction::NotUncomfortable => "not uncomfortable",
            ComfortReaction::ALittleUncomfortable => "a little uncomfortable",
            ComfortReaction::FairlyUncomfortable => "fairly uncomfortable",
            ComfortReaction::Uncomfortable => "uncomfortable",
            ComfortReaction::VeryUncomfortable => "very uncomfortable",
            ComfortReaction::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }

    /// The range of `a_w`, m/s²: lower and upper bound, `None` where it is open (the first
    /// range excludes 0.315, the last excludes 2; the others include their bounds).
    pub fn range(self) -> (Option<f64>, Option<f64>) {
        match self {
            ComfortReaction::NotUncomfortable => (None, Some(0.315)),
            ComfortReaction::ALittleUncomfortable => (Some(0.315), Some(0.63)),
            ComfortReaction::FairlyUncomfortable => (Some(0.5), Some(1.0)),
            ComfortReaction::Uncomfortable => (Some(0.8), Some(1.6)),
            ComfortReaction::VeryUncomfortable => (Some(1.25), Some(2.5)),
            ComfortReaction::ExtremelyUncomfortable => (Some(2.0), None),
        }
    }

    fn contains(self, a_w: f64) -> bool {
        match self.range() {
            (None, Some(hi)) => a_w < hi,
            (Some(lo), None) => a_w > lo,
            (Some(lo), Some(hi)) => (lo..=hi).contains(&a_w),
            (None, None) => true,
        }
    }
}

impl fmt::Display for ComfortReaction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

fn reactions_of(a_w: f64) -> Vec<ComfortReaction> {
    ComfortReaction::ALL
        .into_iter()
        .filter(|r| r.contains(a_w))
        .collect()
}

/// Every comfort reaction whose range contains `a_w` (m/s², finite, `>= 0`), mildest
/// first: the standard's ranges overlap, so a value may have two.
pub fn comfort_reactions(a_w: f64) -> Result<Vec<ComfortReaction>, WeightingError> {
    if !(a_w.is_finite() && a_w >= 0.0) {
        return Err(WeightingError::InvalidValue { value: a_w });
    }
    Ok(reactions_of(a_w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn digital_stages_match_at_their_warp_frequency() {
        for w in Weighting::ALL {
            let fs = 1000.0;
            for stage in w.stages() {
                let d = stage.digital(1.0 / fs);
                let theta = stage.warp / fs;
                assert!(theta < PI);
                let z_inv = Complex::new(theta.cos(), -theta.sin());
                let analog = stage.eval(Complex::new(0.0, stage.warp));
                let digital = d.response(z_inv);
                assert!((analog - digital).norm() < 1e-9 * analog.norm(), "{w}");
            }
        }
    }
}
