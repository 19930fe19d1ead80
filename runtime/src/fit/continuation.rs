//! Frequency continuation: the fit repeated over growing frequency bands, each started
//! where the one below ended, so that the model's resonances are brought onto the data's
//! one at a time, from the lowest up.
//!
//! A local method started with a resonance on the wrong side of a measured one meets a
//! wall of residual between them (the modulus peaks as the model's resonance crosses each
//! measured frequency) and stops in front of it; the lighter the damping, the higher the
//! wall. Below the lowest measured resonance the response is smooth in the parameters;
//! fitted there first, the model's lowest resonance starts the next band close to the
//! measured one, and so on up.

use super::lm::{self, Tolerances};
use super::problem::{Problem, residual_count};
use super::{DataSet, FitOptions};
use nalgebra::DVector;

/// The ratio between the upper frequencies of consecutive bands.
const RATIO: f64 = 1.1;

/// The r.m.s. of the weighted residuals at which a band is close enough to go on to the
/// next.
const CLOSE_ENOUGH: f64 = 1e-4;

/// The upper frequencies of the bands below the full one, lowest first: the highest
/// measured frequency divided by [`RATIO`] once, twice, ..., while above [`RATIO`] times
/// the lowest measured frequency.
pub(super) fn cuts(data: &[DataSet]) -> Vec<f64> {
    let f = data
        .iter()
        .flat_map(|s| s.measured.points.iter().map(|p| p.frequency_hz));
    let (lo, hi) = f.fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
    let mut cuts = Vec::new();
    let mut cut = hi / RATIO;
    while cut > lo * RATIO {
        cuts.push(cut);
        cut /= RATIO;
    }
    cuts.reverse();
    cuts
}

/// Fits `fit`'s data below `cuts` in turn from `x0`, each band to [`CLOSE_ENOUGH`] or a
/// few iterations, and returns where the last ended, the iterations and the evaluations.
pub(super) fn approach(
    fit: &Problem,
    options: &FitOptions,
    cuts: &[f64],
    x0: DVector<f64>,
) -> (DVector<f64>, usize, usize) {
    let tolerances = Tolerances {
        cost: 1e-10,
        step: 1e-8,
        max_iterations: 20,
        ..options.tolerances
    };
    let (mut x, mut iterations, mut evaluations) = (x0, 0, 0);
    for &cut in cuts {
        let points = below(fit.data, cut);
        let mut band = fit.on(&points);
        let enough = 0.5 * CLOSE_ENOUGH.powi(2) * residual_count(&points) as f64;
        let kind = options.jacobian;
        if let Some(out) = lm::minimize_to(x.clone(), tolerances, enough, &mut |x, e| {
            band.at(x, kind, e)
        }) {
            x = out.x;
            iterations += out.iterations;
        }
        evaluations += band.evaluations;
    }
    (x, iterations, evaluations)
}

/// The data's points at or below `cut` Hz (data sets left with none are dropped).
pub(super) fn below(data: &[DataSet], cut: f64) -> Vec<DataSet> {
    data.iter()
        .filter_map(|set| {
            let mut s = set.clone();
            s.measured.points.retain(|p| p.frequency_hz <= cut);
            (!s.measured.points.is_empty()).then_some(s)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
    use crate::response::{Axis, Excitation, Quantity};

    fn set(points: &[(f64, f64)]) -> DataSet {
        DataSet {
            measured: MeasuredSet {
                path: "t.csv".into(),
                quantity: MeasuredQuantity::Transmissibility,
                points: points
                    .iter()
                    .map(|&(f, m)| MeasuredPoint {
                        frequency_hz: f,
                        modulus: m,
                        phase_deg: None,
                        sd: None,
                        weight: None,
                        sd_phase_deg: None,
                    })
                    .collect(),
                comments: vec![],
            },
            input: Excitation::new(["seat"], Axis::Z),
            quantity: Quantity::Transmissibility {
                output: "head_z".into(),
            },
        }
    }

    /// 1 to 60 Hz: bands up to 60/1.1^k Hz while above 1.1 Hz, 41 of them, and the band
    /// below a cut holds the points at or below it.
    #[test]
    fn the_bands_grow_by_a_tenth_from_the_lowest_frequency() {
        let pts: Vec<(f64, f64)> = (0..=118).map(|i| (1.0 + 0.5 * i as f64, 1.0)).collect();
        let data = [set(&pts)];
        let c = cuts(&data);
        // 60 / 1.1^k > 1.1 for k <= ln(60 / 1.1) / ln(1.1) = 41.96.
        assert_eq!(c.len(), 41);
        assert!(
            (c[40] - 60.0 / 1.1).abs() < 1e-12 && (c[0] - 60.0 / 1.1f64.powi(41)).abs() < 1e-12
        );
        assert!(c.windows(2).all(|w| (w[1] / w[0] - 1.1).abs() < 1e-12));
        let b = below(&data, 10.2);
        assert_eq!(b[0].measured.points.len(), 19);
        assert!(below(&data, 0.5).is_empty());
        assert_eq!(residual_count(&b), 19);
    }
}
