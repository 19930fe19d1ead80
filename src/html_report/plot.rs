//! Frequency-response plots for papers: modulus on logarithmic axes above the phase, with
//! labelled decade and intermediate ticks, the damping in the title, measured points
//! overlaid; plotters' SVG backend, drawn to a string.

use plotters::coord::Shift;
use plotters::coord::combinators::{BindKeyPoints, LogCoord, WithKeyPoints};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// The frequency axis of every response plot, Hz: its lowest frequency.
pub const F_MIN: f64 = 0.5;
/// The highest frequency, Hz.
pub const F_MAX: f64 = 80.0;

/// The plot's size in pixels: wide, the modulus above the phase.
const SIZE: (u32, u32) = (960, 640);
/// The height of the modulus panel, pixels (the phase panel takes the rest).
const MODULUS_HEIGHT: i32 = 380;

/// A computed curve: label, colour and its values at each frequency.
#[derive(Clone, Debug)]
pub struct Curve {
    /// The legend's label.
    pub label: String,
    /// The line's colour.
    pub colour: RGBColor,
    /// The frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// The modulus at each frequency.
    pub modulus: Vec<f64>,
    /// The phase at each frequency, degrees, in (-180, 180].
    pub phase_deg: Vec<f64>,
}

/// Measured points to overlay: label, and for each point its frequency, modulus, optional
/// phase and optional standard deviation of the modulus.
#[derive(Clone, Debug)]
pub struct Points {
    /// The legend's label.
    pub label: String,
    /// (frequency Hz, modulus, phase in degrees, standard deviation of the modulus).
    pub points: Vec<(f64, f64, Option<f64>, Option<f64>)>,
}

/// What one plot shows.
pub struct Chart<'a> {
    /// The title, naming the model and the quantity.
    pub title: &'a str,
    /// The line under it: the damping the curves are computed with.
    pub damping: &'a str,
    /// The modulus axis's description, with its unit.
    pub modulus: &'a str,
    /// The computed curves.
    pub curves: &'a [Curve],
    /// The measured points.
    pub measured: &'a [Points],
    /// The frequency axis's ends, Hz (the report's: [`F_MIN`], [`F_MAX`]).
    pub frequency_hz: (f64, f64),
}

/// The chart as an SVG document.
pub fn svg(chart: &Chart) -> Result<String, String> {
    let mut svg = String::new();
    draw(&mut svg, chart).map_err(|e| format!("plot: {e}"))?;
    Ok(svg)
}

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
fn phase_ticks(lo: f64, hi: f64) -> Vec<f64> {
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
fn measured_phases(chart: &Chart, unwrapped: &[Vec<f64>]) -> Vec<Vec<(f64, f64)>> {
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

/// The modulus range: the curves' and points' extremes with a margin, at most five decades
/// below the largest value.
fn modulus_range(chart: &Chart) -> (f64, f64) {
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

/// The phase range, in multiples of 45 degrees, at least 90 degrees wide.
fn phase_range(phases: &[Vec<f64>], measured: &[Vec<(f64, f64)>]) -> (f64, f64) {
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
fn frequency_axis((lo, hi): (f64, f64)) -> WithKeyPoints<LogCoord<f64>> {
    let (labelled, light) = log_ticks(lo, hi);
    (lo..hi)
        .log_scale()
        .with_key_points(labelled)
        .with_light_points(light)
}

type Error = Box<dyn std::error::Error>;

/// Draws the title, the modulus panel and the phase panel into `svg`.
fn draw(svg: &mut String, chart: &Chart) -> Result<(), Error> {
    let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root
        .titled(chart.title, ("sans-serif", 19))?
        .titled(&format!("damping: {}", chart.damping), ("sans-serif", 15))?;
    let (top, bottom) = root.split_vertically(MODULUS_HEIGHT);
    draw_modulus(&top, chart)?;
    draw_phase(&bottom, chart)?;
    root.present()?;
    Ok(())
}

/// The modulus on logarithmic axes, with the legend.
fn draw_modulus<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let (y_min, y_max) = modulus_range(chart);
    let (labelled, light) = log_ticks(y_min, y_max);
    let mut c = ChartBuilder::on(area)
        .margin_left(12)
        .margin_right(24)
        .margin_top(8)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(
            frequency_axis(chart.frequency_hz),
            (y_min..y_max)
                .log_scale()
                .with_key_points(labelled)
                .with_light_points(light),
        )?;
    c.configure_mesh()
        .y_desc(chart.modulus)
        .x_label_formatter(&|v| format_tick(*v))
        .y_label_formatter(&|v| format_tick(*v))
        .light_line_style(RGBColor(0xe8, 0xe8, 0xe8))
        .bold_line_style(RGBColor(0xc8, 0xc8, 0xc8))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    for curve in chart.curves {
        let colour = curve.colour;
        let points = curve
            .frequency_hz
            .iter()
            .copied()
            .zip(curve.modulus.iter().copied());
        c.draw_series(LineSeries::new(points, colour.stroke_width(2)))?
            .label(curve.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2))
            });
    }
    for (i, set) in chart.measured.iter().enumerate() {
        let colour = measured_colour(i);
        let bars = set.points.iter().filter_map(|&(f, m, _, sd)| {
            sd.map(|sd| PathElement::new(vec![(f, (m - sd).max(y_min)), (f, m + sd)], colour))
        });
        c.draw_series(bars)?;
        c.draw_series(
            set.points
                .iter()
                .map(|&(f, m, _, _)| Circle::new((f, m), 4, colour.filled())),
        )?
        .label(set.label.as_str())
        .legend(move |(x, y)| Circle::new((x + 11, y), 4, colour.filled()));
    }
    c.configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(0x99, 0x99, 0x99))
        .label_font(("sans-serif", 15))
        .draw()?;
    Ok(())
}

/// The phase on a logarithmic frequency axis, each curve unwrapped continuously from its
/// lowest frequency and each measured phase drawn on the curves' branch.
fn draw_phase<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, chart: &Chart) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let phases: Vec<Vec<f64>> = chart
        .curves
        .iter()
        .map(|c| unwrap_deg(&c.phase_deg))
        .collect();
    let measured = measured_phases(chart, &phases);
    let (lo, hi) = phase_range(&phases, &measured);
    let y = PhaseAxis {
        range: (lo..hi).into(),
        ticks: phase_ticks(lo, hi),
    };
    let mut c = ChartBuilder::on(area)
        .margin_left(12)
        .margin_right(24)
        .margin_bottom(8)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(frequency_axis(chart.frequency_hz), y)?;
    c.configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc("phase (degrees)")
        .x_label_formatter(&|v| format_tick(*v))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .light_line_style(RGBColor(0xe8, 0xe8, 0xe8))
        .bold_line_style(RGBColor(0xc8, 0xc8, 0xc8))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    for (curve, phase) in chart.curves.iter().zip(&phases) {
        let points = curve
            .frequency_hz
            .iter()
            .copied()
            .zip(phase.iter().copied());
        c.draw_series(LineSeries::new(points, curve.colour.stroke_width(2)))?;
    }
    for (i, set) in measured.iter().enumerate() {
        let colour = measured_colour(i);
        c.draw_series(
            set.iter()
                .map(|&(f, p)| Circle::new((f, p), 4, colour.filled())),
        )?;
    }
    Ok(())
}

/// A linear phase axis ticked at the given degrees (plotters' key-point binding has no
/// default label format for `f64`, which the mesh needs).
struct PhaseAxis {
    range: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ranged for PhaseAxis {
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

/// The colour of the `i`-th set of measured points.
fn measured_colour(i: usize) -> RGBColor {
    [
        RGBColor(0, 0, 0),
        RGBColor(0x99, 0x66, 0x00),
        RGBColor(0x66, 0x66, 0x99),
    ][i % 3]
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
