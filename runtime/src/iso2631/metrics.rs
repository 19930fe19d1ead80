//! The evaluation of weighted time histories (ISO 2631-1, 6.2-6.3): r.m.s., running r.m.s.,
//! MTVV, VDV and the vibration total value.

use super::comfort::{ComfortReaction, reactions_of};
use super::filter::weighted_history;
use super::{Weighting, WeightingError, check_signal};
use crate::response::trapezoidal_rms;

/// The running r.m.s. integration time of ISO 2631-1 for MTVV, s.
pub const INTEGRATION_TIME: f64 = 1.0;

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
    Ok(trapezoidal_rms(samples, time_step))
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
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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
