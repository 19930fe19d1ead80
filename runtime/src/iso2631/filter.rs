//! The weightings realized as digital filters, for time histories.

use super::weighting::{Stage, Weighting};
use super::{WeightingError, check_signal};
use nalgebra::Complex;
use std::f64::consts::TAU;

/// `y = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²) x`, transposed direct form II.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    state: [f64; 2],
}

impl Biquad {
    /// The stage mapped by the bilinear transform `s = c (1 - z⁻¹) / (1 + z⁻¹)` with
    /// `c = ω_p / tan(ω_p T / 2)`, so that the digital stage equals the analog one exactly
    /// at `ω_p`.
    fn from_stage(stage: &Stage, sample_period: f64) -> Biquad {
        let c = stage.warp / (stage.warp * sample_period / 2.0).tan();
        let map = |p: [f64; 3]| {
            [
                p[0] + p[1] * c + p[2] * c * c,
                2.0 * (p[0] - p[2] * c * c),
                p[0] - p[1] * c + p[2] * c * c,
            ]
        };
        let (b, a) = (map(stage.num), map(stage.den));
        Biquad {
            b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]],
            a: [a[1] / a[0], a[2] / a[0]],
            state: [0.0; 2],
        }
    }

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
                .map(|s| Biquad::from_stage(s, period))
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn digital_stages_match_at_their_warp_frequency() {
        for w in Weighting::ALL {
            let fs = 1000.0;
            for stage in w.stages() {
                let d = Biquad::from_stage(&stage, 1.0 / fs);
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
