//! The axes of a response plot: logarithmic frequency and modulus axes with labelled
//! decade and intermediate ticks, a linear modulus axis from 0 at 1, 2 or 5 times a power
//! of ten, the phase axis in multiples of 45 degrees, their ranges.

use plotters::coord::combinators::{BindKeyPoints, LogCoord, WithKeyPoints};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::Chart;
#[cfg(test)]
use super::Curve;

/// The ticks of a logarithmic axis from `lo` to `hi`: the labelled ones (1, 2 and 5 in each
/// decade for up to three decades, 1 and 3 up to five, else each decade) and the light
/// grid lines (every integer multiple of each decade's power, up to six decades).
pub fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let decades = (hi / lo).log10();
    let labelled: &[f64] = if decades <= 3.0 {
        &[1.0, 2.0, 5.0]
    } else if decades <= 5.0 {
        &[1.0, 3.0]
    } else {
        &[1.0]
    };
    let light: &[f64] = if decades <= 6.0 {
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
    } else {
        &[1.0]
    };
    let in_range = |v: &f64| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9);
    let multiples = |ms: &[f64]| -> Vec<f64> {
        let (first, last) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        (first..=last)
            .flat_map(|e| ms.iter().map(move |m| m * 10f64.powi(e)))
            .filter(in_range)
            .collect()
    };
    (multiples(labelled), multiples(light))
}

/// The ticks of the phase axis from `lo` to `hi` degrees (multiples of 45, 90 or 180).
pub(super) fn phase_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let step = if hi - lo <= 180.0 {
        45.0
    } else if hi - lo <= 540.0 {
        90.0
    } else {
        180.0
    };
    let first = (lo / step).ceil() as i32;
    let last = (hi / step).floor() as i32;
    (first..=last).map(|i| f64::from(i) * step).collect()
}

/// The modulus range: the curves' and points' extremes with a margin, at most five decades
/// below the largest value.
pub(super) fn modulus_range(chart: &Chart) -> (f64, f64) {
    let computed = chart.curves.iter().flat_map(|c| c.modulus.iter().copied());
    let measured = chart
        .measured
        .iter()
        .flat_map(|m| m.points.iter().map(|p| p.1));
    let (lo, hi) = computed
        .chain(measured)
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if hi <= 0.0 {
        return (0.1, 10.0);
    }
    (lo.max(hi * 1e-5) / 1.5, hi * 1.5)
}

/// The linear modulus axis: from 0 to the first multiple of its tick step at or above
/// the curves' and points' largest value (with their standard deviations) and 5 % more,
/// the step 1, 2 or 5 times a power of ten giving 4 to 10 intervals. Returns the top and
/// the step.
pub(super) fn linear_range(chart: &Chart) -> (f64, f64) {
    let computed = chart.curves.iter().flat_map(|c| c.modulus.iter().copied());
    let measured = chart
        .measured
        .iter()
        .flat_map(|m| m.points.iter().map(|p| p.1 + p.3.unwrap_or(0.0)));
    let hi = computed
        .chain(measured)
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let hi = if hi > 0.0 { hi * 1.05 } else { 1.0 };
    let power = 10f64.powf((hi / 10.0).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * power)
        .find(|step| hi / step <= 10.0)
        .unwrap_or(10.0 * power);
    ((hi / step).ceil() * step, step)
}

/// The ticks of a linear axis from 0 to `top`, every `step`.
pub(super) fn linear_ticks(top: f64, step: f64) -> Vec<f64> {
    let n = (top / step).round() as i32;
    (0..=n).map(|i| f64::from(i) * step).collect()
}

/// A linear axis's tick label: `v` with as many decimals as `step` needs (`0`, `0.5`,
/// `20`, `1.25`).
pub(super) fn format_linear_tick(v: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let decimals = if (step * 10f64.powi(decimals as i32)).fract().abs() > 1e-9 {
        decimals + 1
    } else {
        decimals
    };
    format!("{v:.decimals$}")
}

/// The phase range, in multiples of 45 degrees, at least 90 degrees wide.
pub(super) fn phase_range(phases: &[Vec<f64>], measured: &[Vec<(f64, f64)>]) -> (f64, f64) {
    let measured = measured.iter().flatten().map(|p| p.1);
    let (lo, hi) = phases
        .iter()
        .flatten()
        .copied()
        .chain(measured)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (-180.0, 180.0);
    }
    let (lo, hi) = ((lo / 45.0).floor() * 45.0, (hi / 45.0).ceil() * 45.0);
    if hi - lo < 90.0 {
        let mid = ((lo + hi) / 2.0 / 45.0).round() * 45.0;
        (mid - 45.0, mid + 45.0)
    } else {
        (lo, hi)
    }
}

/// The frequency axis from `lo` to `hi` Hz: logarithmic, with its ticks.
pub(super) fn frequency_axis((lo, hi): (f64, f64)) -> WithKeyPoints<LogCoord<f64>> {
    let (labelled, light) = log_ticks(lo, hi);
    (lo..hi)
        .log_scale()
        .with_key_points(labelled)
        .with_light_points(light)
}

/// A linear axis ticked at the given values, the phase's and a linear modulus's (plotters'
/// key-point binding has no default label format for `f64`, which the mesh needs).
pub(super) struct TickedAxis {
    pub(super) range: RangedCoordf64,
    pub(super) ticks: Vec<f64>,
}

impl Ranged for TickedAxis {
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.range.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.range.range()
    }
}

/// A tick label: `0.5`, `2`, `10`, `1e-3`.
pub fn format_tick(v: f64) -> String {
    if (0.01..1e4).contains(&v) {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.0e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_frequency_axis_is_labelled_at_1_2_5_of_each_decade() {
        let (labelled, light) = log_ticks(0.5, 80.0);
        assert_eq!(labelled, [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0]);
        // 0.5 ... 0.9, 1 ... 9, 10 ... 80: 5 + 9 + 8 lines.
        assert_eq!(light.len(), 22);
        assert!((light[0] - 0.5).abs() < 1e-12 && (light[21] - 80.0).abs() < 1e-9);
    }

    #[test]
    fn wide_axes_are_labelled_more_sparsely() {
        assert_eq!(
            log_ticks(2e-3, 3.0).0.len(),
            7,
            "1e-2, 3e-2, 0.1, 0.3, 1, 3 and 3e-3"
        );
        let (labelled, light) = log_ticks(1e-6, 10.0);
        assert_eq!(labelled.len(), 8, "one per decade");
        assert_eq!(light.len(), 8, "one per decade");
    }

    #[test]
    fn a_linear_axis_has_4_to_10_intervals_of_1_2_or_5_times_a_power_of_ten() {
        // 51.6 kg and 5 % more: 54.18, in steps of 10 up to 60.
        let (top, step) = linear_step_for(51.6);
        assert_eq!((top, step), (60.0, 10.0));
        assert_eq!(
            linear_ticks(top, step),
            [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
        );
        // 1.6 (a normalized peak): 1.68, steps of 0.2 up to 1.8.
        let (top, step) = linear_step_for(1.6);
        assert!(
            (top - 1.8).abs() < 1e-12 && (step - 0.2).abs() < 1e-12,
            "{top} {step}"
        );
        assert_eq!(format_linear_tick(1.4000000000000001, step), "1.4");
        assert_eq!(format_linear_tick(0.0, step), "0.0");
        // 9.6: 10.08, steps of 2 up to 12.
        assert_eq!(linear_step_for(9.6), (12.0, 2.0));
        assert_eq!(format_linear_tick(12.0, 2.0), "12");
        assert_eq!(format_linear_tick(0.75, 0.25), "0.75");
    }

    /// The linear axis of a chart whose largest value is `hi`.
    fn linear_step_for(hi: f64) -> (f64, f64) {
        let curve = Curve {
            label: String::new(),
            colour: RGBColor(0, 0, 0),
            frequency_hz: vec![1.0, 2.0],
            modulus: vec![hi / 2.0, hi],
            phase_deg: vec![0.0, 0.0],
        };
        let curves = [curve];
        linear_range(&Chart {
            title: "",
            damping: "",
            modulus: "",
            curves: &curves,
            measured: &[],
            frequency_hz: (1.0, 2.0),
            modulus_axis: super::super::ModulusAxis::Linear,
            normalize: false,
        })
    }

    #[test]
    fn phase_ticks_are_multiples_of_45_degrees() {
        assert_eq!(
            phase_ticks(-180.0, 0.0),
            [-180.0, -135.0, -90.0, -45.0, 0.0]
        );
        assert_eq!(
            phase_ticks(-360.0, 90.0),
            [-360.0, -270.0, -180.0, -90.0, 0.0, 90.0]
        );
    }
}
