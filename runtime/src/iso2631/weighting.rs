//! The frequency weightings: their constants, their analog transfer functions, and their
//! application to spectra and frequency responses.

use super::WeightingError;
use crate::response::FrequencyResponse;
use nalgebra::Complex;
use std::f64::consts::{FRAC_1_SQRT_2, TAU};
use std::fmt;
use std::str::FromStr;

/// A frequency weighting of ISO 2631-1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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
    pub(super) fn stages(self) -> Vec<Stage> {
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
    pub(super) fn highest_corner(self) -> f64 {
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
pub(super) struct Stage {
    pub(super) num: [f64; 3],
    pub(super) den: [f64; 3],
    /// The frequency (rad/s) at which the digital stage is made to equal the analog one.
    pub(super) warp: f64,
}

impl Stage {
    pub(super) fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let plain = self.plain(s);
        if plain.is_finite() {
            return plain;
        }
        // Far above the band (|s| beyond about 1e77) the polynomials' squares overflow the
        // complex division.
        self.scaled(s)
    }

    /// `num(s) / den(s)` as written.
    fn plain(&self, s: Complex<f64>) -> Complex<f64> {
        let p = |c: [f64; 3]| (s * c[2] + c[1]) * s + c[0];
        p(self.num) / p(self.den)
    }

    /// The same ratio with numerator and denominator divided by s^2 (at an s that is itself
    /// infinite, 2 pi f beyond f64, its limit: 1/s = 0).
    fn scaled(&self, s: Complex<f64>) -> Complex<f64> {
        let r = if s.is_finite() {
            s.inv()
        } else {
            Complex::new(0.0, 0.0)
        };
        let q = |c: [f64; 3]| (r * c[0] + c[1]) * r + c[2];
        q(self.num) / q(self.den)
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    /// Where both forms of a stage's ratio are finite (|s| = 2 pi 1e60), the scaled form
    /// used far above the band equals the plain one.
    #[test]
    fn the_scaled_ratio_equals_the_plain_one_where_both_are_finite() {
        let s = Complex::new(0.0, TAU * 1e60);
        for w in Weighting::ALL {
            for stage in w.stages() {
                let (plain, scaled) = (stage.plain(s), stage.scaled(s));
                assert!(plain.is_finite(), "{w:?}");
                assert!(
                    (plain - scaled).norm() <= 1e-14 * plain.norm().max(1e-300),
                    "{w:?}"
                );
            }
        }
    }
}
