//! Frequency-response plots for papers: modulus (on a logarithmic axis, or a linear one)
//! above the phase over a logarithmic frequency axis, with labelled decade and
//! intermediate ticks, the damping in the title, measured points overlaid with their
//! standard deviations as error bars; plotters' SVG backend, drawn to a string, for the
//! page or as a figure file sized for a journal's column ([`style`]).

mod axes;
mod legend;
mod phase;
mod range;
mod residual;
mod shown;
pub mod style;

use plotters::coord::Shift;
use plotters::coord::combinators::{LogCoord, WithKeyPoints};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;

use axes::{
    TickedAxis, format_linear_tick, frequency_axis, linear_range, linear_ticks, modulus_range,
    phase_range, phase_ticks,
};
pub use axes::{format_tick, log_ticks};
use phase::{measured_phases, unwrap_deg};
pub use range::frequency_range;
pub use residual::{COLOUR as RESIDUAL_COLOUR, residual_svg};
pub use style::{COLUMN, SCREEN, Style};

/// The frequency axis of every response plot, Hz: its lowest frequency.
pub const F_MIN: f64 = 0.5;
/// The highest frequency, Hz.
pub const F_MAX: f64 = 80.0;

/// How the modulus axis is scaled (`--modulus-axis`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ModulusAxis {
    /// Logarithmic, ticked at 1, 2 and 5 of each decade.
    #[default]
    Log,
    /// Linear from 0, ticked at 1, 2 or 5 times a power of ten.
    Linear,
}

/// What the user chooses of the response plots (`--from`, `--to`, `--modulus-axis`,
/// `--normalize` of `report` and `fit --report`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotOptions {
    /// The frequency axis's ends, Hz.
    pub frequency_hz: (f64, f64),
    /// The modulus axis.
    pub modulus_axis: ModulusAxis,
    /// Whether an apparent mass is drawn over its value at the lowest frequency plotted.
    pub normalize: bool,
}

impl Default for PlotOptions {
    /// The report's: [`F_MIN`] to [`F_MAX`], a logarithmic modulus, not normalized.
    fn default() -> Self {
        PlotOptions {
            frequency_hz: (F_MIN, F_MAX),
            modulus_axis: ModulusAxis::Log,
            normalize: false,
        }
    }
}

/// The modulus axis's description of a normalized apparent mass whose lowest frequency
/// plotted is `f0` Hz.
pub fn normalized_words(f0: f64) -> String {
    format!("normalized apparent mass |M(f) / M({f0} Hz)|")
}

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
    /// The frequency axis's ends, Hz (the report's by default: [`F_MIN`], [`F_MAX`]); only
    /// the measured points between them are drawn.
    pub frequency_hz: (f64, f64),
    /// The modulus axis.
    pub modulus_axis: ModulusAxis,
    /// Whether each curve and each measured set is drawn over its modulus at its lowest
    /// frequency plotted (an apparent mass, as the literature plots it): the caller names
    /// the axis so ([`normalized_words`]).
    pub normalize: bool,
}

/// The chart as an SVG document, laid out in `style`.
pub fn svg(chart: &Chart, style: &Style) -> Result<String, String> {
    let (curves, measured) = shown::shown(chart);
    let chart = Chart {
        curves: &curves,
        measured: &measured,
        ..*chart
    };
    let mut svg = String::new();
    draw(&mut svg, &chart, style).map_err(|e| format!("plot: {e}"))?;
    Ok(svg)
}

/// The chart as a figure file: an SVG document of its own in the journal-column style,
/// titled (in its `<title>`) with the chart's title and damping.
pub fn figure_file(chart: &Chart) -> Result<String, String> {
    let svg = svg(chart, &COLUMN)?;
    Ok(COLUMN.as_file(
        &svg,
        &format!("{} (damping: {})", chart.title, chart.damping),
    ))
}

type Error = Box<dyn std::error::Error>;

/// The modulus panel's coordinates: a logarithmic frequency axis and the modulus axis `Y`.
type Panel<Y> = Cartesian2d<WithKeyPoints<LogCoord<f64>>, Y>;

/// Draws the title (in a style that has one), the modulus panel and the phase panel into
/// `svg`.
fn draw(svg: &mut String, chart: &Chart, style: &Style) -> Result<(), Error> {
    let strip = legend::height(chart, style);
    let size = (style.size.0, style.size.1 + strip);
    let root = SVGBackend::with_string(svg, size).into_drawing_area();
    root.fill(&WHITE)?;
    let root = match style.title {
        Some((title, damping)) => root
            .titled(chart.title, ("sans-serif", style.font(title)))?
            .titled(
                &format!("damping: {}", chart.damping),
                ("sans-serif", style.font(damping)),
            )?,
        None => root,
    };
    let (top, rest) = root.split_vertically(style.modulus_height);
    draw_modulus(&top, chart, style)?;
    if strip > 0 {
        let (bottom, under) = rest.split_vertically(style.size.1 as i32 - style.modulus_height);
        draw_phase(&bottom, chart, style)?;
        legend::draw(&under, chart, style)?;
    } else {
        draw_phase(&rest, chart, style)?;
    }
    root.present()?;
    Ok(())
}

/// The modulus on its logarithmic or linear axis, with the legend and the measured points'
/// standard deviations as error bars.
fn draw_modulus<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    style: &Style,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    match chart.modulus_axis {
        ModulusAxis::Log => {
            let (y_min, y_max) = modulus_range(chart);
            let (labelled, light) = log_ticks(y_min, y_max);
            let y = (y_min..y_max)
                .log_scale()
                .with_key_points(labelled)
                .with_light_points(light);
            modulus_panel(area, chart, style, y, y_min, &|v| format_tick(*v))
        }
        ModulusAxis::Linear => {
            let (top, step) = linear_range(chart);
            let y = TickedAxis {
                range: (0.0..top).into(),
                ticks: linear_ticks(top, step),
            };
            modulus_panel(area, chart, style, y, 0.0, &|v| {
                format_linear_tick(*v, step)
            })
        }
    }
}

/// The modulus panel on the axis `y`, whose lowest value is `y_min`, its ticks labelled by
/// `label`.
fn modulus_panel<DB: DrawingBackend, Y>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    style: &Style,
    y: Y,
    y_min: f64,
    label: &dyn Fn(&f64) -> String,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let (left, right, top, _) = style.margin;
    let mut c = ChartBuilder::on(area)
        .margin_left(left)
        .margin_right(right)
        .margin_top(top)
        .x_label_area_size(style.x_labels.0)
        .y_label_area_size(style.y_labels)
        .build_cartesian_2d(frequency_axis(chart.frequency_hz), y)?;
    let x_ticks = style.modulus_x_labels;
    let (top, bottom) = (style.margin.2, style.x_labels.0 as i32);
    let desc = fitted_words(chart.modulus, style.modulus_height - top - bottom, style);
    c.configure_mesh()
        .y_desc(desc)
        .x_label_formatter(&|v| {
            if x_ticks {
                format_tick(*v)
            } else {
                String::new()
            }
        })
        .y_label_formatter(label)
        .light_line_style(RGBColor(0xe8, 0xe8, 0xe8))
        .bold_line_style(RGBColor(0xc8, 0xc8, 0xc8))
        .label_style(("sans-serif", style.font(style.tick)))
        .axis_desc_style(("sans-serif", style.font(style.text)))
        .draw()?;
    let (line, sample) = (style.line, style.legend_line);
    for curve in chart.curves {
        let colour = curve.colour;
        let points = curve
            .frequency_hz
            .iter()
            .copied()
            .zip(curve.modulus.iter().copied());
        c.draw_series(LineSeries::new(points, colour.stroke_width(line)))?
            .label(curve.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + sample, y)], colour.stroke_width(line))
            });
    }
    let marker = style.marker;
    for (i, set) in chart.measured.iter().enumerate() {
        let colour = measured_colour(i);
        draw_error_bars(&mut c, set, colour, y_min, style)?;
        c.draw_series(
            set.points
                .iter()
                .map(|&(f, m, _, _)| Circle::new((f, m), marker, colour.filled())),
        )?
        .label(set.label.as_str())
        .legend(move |(x, y)| Circle::new((x + sample / 2, y), marker, colour.filled()));
    }
    if style.legend_row.is_some() {
        return Ok(());
    }
    c.configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(0x99, 0x99, 0x99))
        .label_font(("sans-serif", style.font(style.legend)))
        .draw()?;
    Ok(())
}

/// An axis description that fits `room` (about 0.6 em a character): `words`, or when they
/// do not fit, their part from the first `|` (`|F / a| (kg)` of `apparent mass |F / a|
/// (kg)`).
fn fitted_words<'a>(words: &'a str, room: i32, style: &Style) -> &'a str {
    let fits = |w: &str| 0.6 * style.text * w.chars().count() as f64 <= f64::from(room);
    match words.find('|') {
        Some(at) if !fits(words) => &words[at..],
        _ => words,
    }
}

/// The standard deviations of `set`'s moduli as error bars: a line from m - sd to m + sd
/// (the lower end at the axis's bottom when below it) with a cap at each end.
fn draw_error_bars<DB: DrawingBackend, Y: Ranged<ValueType = f64>>(
    c: &mut ChartContext<'_, DB, Panel<Y>>,
    set: &Points,
    colour: RGBColor,
    y_min: f64,
    style: &Style,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let stroke = colour.stroke_width(style.bar);
    let cap = style.cap;
    let bars: Vec<(f64, f64, f64)> = set
        .points
        .iter()
        .filter_map(|&(f, m, _, sd)| sd.map(|sd| (f, (m - sd).max(y_min), m + sd)))
        .collect();
    c.draw_series(
        bars.iter()
            .map(|&(f, lo, hi)| PathElement::new(vec![(f, lo), (f, hi)], stroke)),
    )?;
    let ends = bars
        .iter()
        .flat_map(|&(f, lo, hi)| [(f, lo), (f, hi)])
        .filter(|&(_, v)| v > y_min);
    c.draw_series(
        ends.map(|at| EmptyElement::at(at) + PathElement::new(vec![(-cap, 0), (cap, 0)], stroke)),
    )?;
    Ok(())
}

/// The phase on a logarithmic frequency axis, each curve unwrapped continuously from its
/// lowest frequency and each measured phase drawn on the curves' branch.
fn draw_phase<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    style: &Style,
) -> Result<(), Error>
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
    let y = TickedAxis {
        range: (lo..hi).into(),
        ticks: phase_ticks(lo, hi),
    };
    let (left, right, _, bottom) = style.margin;
    let mut c = ChartBuilder::on(area)
        .margin_left(left)
        .margin_right(right)
        .margin_bottom(bottom)
        .x_label_area_size(style.x_labels.1)
        .y_label_area_size(style.y_labels)
        .build_cartesian_2d(frequency_axis(chart.frequency_hz), y)?;
    c.configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc(style.phase_desc)
        .x_label_formatter(&|v| format_tick(*v))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .light_line_style(RGBColor(0xe8, 0xe8, 0xe8))
        .bold_line_style(RGBColor(0xc8, 0xc8, 0xc8))
        .label_style(("sans-serif", style.font(style.tick)))
        .axis_desc_style(("sans-serif", style.font(style.text)))
        .draw()?;
    for (curve, phase) in chart.curves.iter().zip(&phases) {
        let points = curve
            .frequency_hz
            .iter()
            .copied()
            .zip(phase.iter().copied());
        c.draw_series(LineSeries::new(
            points,
            curve.colour.stroke_width(style.line),
        ))?;
    }
    for (i, set) in measured.iter().enumerate() {
        let colour = measured_colour(i);
        c.draw_series(
            set.iter()
                .map(|&(f, p)| Circle::new((f, p), style.marker, colour.filled())),
        )?;
    }
    Ok(())
}

/// The colour of the `i`-th set of measured points.
pub(super) fn measured_colour(i: usize) -> RGBColor {
    [
        RGBColor(0, 0, 0),
        RGBColor(0x99, 0x66, 0x00),
        RGBColor(0x66, 0x66, 0x99),
    ][i % 3]
}
