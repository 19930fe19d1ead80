//! The phase of a response plot: each curve unwrapped continuously from its lowest
//! frequency, each measured phase on the curves' branch.

use super::{Chart, Curve};

/// The phase made continuous: each jump of more than 180 degrees between neighbours taken
/// as a wrap and undone, so that a curve crossing -180 degrees is drawn without a cliff.
pub fn unwrap_deg(phase: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(phase.len());
    let mut shift = 0.0;
    for (i, p) in phase.iter().enumerate() {
        if i > 0 {
            let step = p - phase[i - 1];
            if step > 180.0 {
                shift -= 360.0;
            } else if step < -180.0 {
                shift += 360.0;
            }
        }
        out.push(p + shift);
    }
    out
}

/// The value of the curve `(frequency_hz, value)` at `f` Hz, linear in the logarithm of the
/// frequency between its neighbours (its end value outside it).
fn at_frequency(frequency_hz: &[f64], value: &[f64], f: f64) -> Option<f64> {
    let n = frequency_hz.len().min(value.len());
    if n == 0 {
        return None;
    }
    let i = frequency_hz[..n].partition_point(|x| *x < f);
    if i == 0 {
        return Some(value[0]);
    }
    if i == n {
        return Some(value[n - 1]);
    }
    let (f0, f1) = (frequency_hz[i - 1].ln(), frequency_hz[i].ln());
    let t = if f1 > f0 {
        (f.ln() - f0) / (f1 - f0)
    } else {
        1.0
    };
    Some(value[i - 1] + t * (value[i] - value[i - 1]))
}

/// A measured phase `p` (degrees) at `f` Hz on the branch of the unwrapped curves: moved
/// by the multiple of 360 degrees that brings it nearest to a curve at that frequency (the
/// nearest curve's; unmoved without curves).
pub fn on_branch(f: f64, p: f64, curves: &[Curve], unwrapped: &[Vec<f64>]) -> f64 {
    let values: Vec<f64> = curves
        .iter()
        .zip(unwrapped)
        .filter_map(|(c, phase)| at_frequency(&c.frequency_hz, phase, f))
        .collect();
    let distance = |v: f64| {
        values
            .iter()
            .map(|c| (c - v).abs())
            .fold(f64::INFINITY, f64::min)
    };
    values
        .iter()
        .map(|c| p + 360.0 * ((c - p) / 360.0).round())
        .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
        .unwrap_or(p)
}

/// The measured phases of a chart, each on the branch of its curves ([`on_branch`]): per
/// set, per point, `(frequency, phase)` for the points that have one.
pub(super) fn measured_phases(chart: &Chart, unwrapped: &[Vec<f64>]) -> Vec<Vec<(f64, f64)>> {
    chart
        .measured
        .iter()
        .map(|set| {
            set.points
                .iter()
                .filter_map(|&(f, _, p, _)| {
                    p.map(|p| (f, on_branch(f, p, chart.curves, unwrapped)))
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::style::BLACK;

    #[test]
    fn a_wrapped_phase_is_made_continuous() {
        assert_eq!(
            unwrap_deg(&[-90.0, -170.0, 170.0, 90.0, 10.0]),
            [-90.0, -170.0, -190.0, -270.0, -350.0]
        );
        assert_eq!(unwrap_deg(&[170.0, -170.0]), [170.0, 190.0]);
    }

    /// A curve falling linearly in log f from 0 to -360 degrees over 1-100 Hz, wrapped
    /// into (-180, 180] as a response's phase is, and unwrapped: a point measured at
    /// 10 Hz (-180 on the curve) as 170 lands at -190, one at 50 Hz given as 60 at -300.
    #[test]
    fn a_measured_phase_goes_on_the_curves_branch() {
        let f: Vec<f64> = (0..=100).map(|i| 10f64.powf(f64::from(i) / 50.0)).collect();
        let true_phase: Vec<f64> = f.iter().map(|f| -180.0 * f.log10()).collect();
        let wrapped: Vec<f64> = true_phase
            .iter()
            .map(|p| 180.0 - (180.0 - p).rem_euclid(360.0))
            .collect();
        let curve = Curve {
            label: "c".into(),
            colour: BLACK,
            frequency_hz: f.clone(),
            modulus: vec![1.0; f.len()],
            phase_deg: wrapped.clone(),
        };
        let unwrapped = vec![unwrap_deg(&wrapped)];
        for (u, t) in unwrapped[0].iter().zip(&true_phase) {
            assert!((u - t).abs() < 1e-9, "{u} against {t}");
        }
        let curves = [curve];
        assert!((on_branch(10.0, 170.0, &curves, &unwrapped) + 190.0).abs() < 1e-9);
        // At 50 Hz the curve is at -180 log10(50) = -305.8: -300 is the nearest of 60 - 360 k.
        assert!((on_branch(50.0, 60.0, &curves, &unwrapped) + 300.0).abs() < 1e-9);
        assert!((on_branch(1.0, -10.0, &curves, &unwrapped) + 10.0).abs() < 1e-9);
        assert_eq!(on_branch(3.0, 40.0, &[], &[]), 40.0, "no curve: unmoved");
    }
}
