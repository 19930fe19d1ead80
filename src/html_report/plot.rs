//! Transmissibility plots: plotters' SVG backend, drawn to a string.

use humanvib::LinearSystem;
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
use plotters::prelude::*;

/// The output the transmissibilities are of.
pub const OUTPUT: &str = "head_z";
/// The curves: the supports that move together, the curve's label and colour.
const CURVES: [(&[&str], &str, RGBColor); 3] = [
    (&["seat"], "seat to head", RGBColor(0x1f, 0x5f, 0xa8)),
    (
        &["seat", "backrest"],
        "seat and backrest to head",
        RGBColor(0x2e, 0x8b, 0x57),
    ),
    (
        &["floor"],
        "foot (floor) to head",
        RGBColor(0xc0, 0x39, 0x2b),
    ),
];
/// The frequency range, Hz.
const F_MIN: f64 = 0.5;
const F_MAX: f64 = 80.0;
/// The modal damping ratio given to undamped models.
pub const ADDED_DAMPING: f64 = 0.05;

/// A transmissibility plot and how it was computed.
pub struct Plot {
    /// The SVG document.
    pub svg: String,
    /// The labels of the curves drawn.
    pub curves: Vec<&'static str>,
    /// The labels of the curves left out because they are zero at every frequency.
    pub zero: Vec<&'static str>,
    /// Whether the light modal damping was added (the model has no dampers).
    pub added_damping: bool,
    /// Each drawn curve's peak: label, peak magnitude, its frequency in Hz.
    pub peaks: Vec<(&'static str, f64, f64)>,
}

/// Whether the model declares any damping.
pub fn is_damped(system: &LinearSystem) -> bool {
    system.damping.iter().any(|v| *v != 0.0) || system.support_damping.iter().any(|v| *v != 0.0)
}

/// The `head_z` transmissibility from the seat (alone, and with the backrest) and from the
/// floor, vertically, where the model has that output and those supports; `Ok(None)` when
/// it has no such curve.
pub fn transmissibility(system: &LinearSystem, title: &str) -> Result<Option<Plot>, String> {
    if system.output(OUTPUT).is_none() {
        return Ok(None);
    }
    let wanted: Vec<_> = CURVES
        .iter()
        .filter(|(supports, _, _)| supports.iter().all(|s| system.support(s).is_some()))
        .collect();
    if wanted.is_empty() {
        return Ok(None);
    }
    let added_damping = !is_damped(system);
    let damping = if added_damping {
        Damping::Modal(ADDED_DAMPING)
    } else {
        Damping::Model
    };
    let damped = DampedSystem::new(system, damping).map_err(|e| e.to_string())?;
    let grid = FrequencyGrid::log(F_MIN, F_MAX, 500).map_err(|e| e.to_string())?;
    let mut curves = Vec::new();
    let mut zero = Vec::new();
    for (supports, label, colour) in wanted {
        let response = damped
            .frequency_response(
                &Input::Support(Excitation::new(supports.iter().copied(), Axis::Z)),
                &Quantity::Transmissibility {
                    output: OUTPUT.into(),
                },
                &grid,
                Method::Auto,
            )
            .map_err(|e| format!("{label}: {e}"))?;
        let points: Vec<(f64, f64)> = response
            .frequency_hz
            .iter()
            .copied()
            .zip(response.magnitude())
            .collect();
        if points.iter().all(|p| p.1 < 1e-12) {
            zero.push(*label);
        } else {
            curves.push((*label, *colour, points));
        }
    }
    let all = curves.iter().flat_map(|c| c.2.iter().map(|p| p.1));
    let (lo, hi) = all.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    let y_max = (hi * 2.0).max(2.0);
    let y_min = lo.max(y_max * 1e-5).min(0.5) * 0.7;
    let peaks = curves
        .iter()
        .map(|(label, _, points)| {
            let (f, m) = points
                .iter()
                .copied()
                .fold((0.0, 0.0), |best, p| if p.1 > best.1 { p } else { best });
            (*label, m, f)
        })
        .collect();
    let mut svg = String::new();
    draw(&mut svg, title, &curves, (y_min, y_max)).map_err(|e| format!("plot: {e}"))?;
    Ok(Some(Plot {
        svg,
        curves: curves.iter().map(|c| c.0).collect(),
        zero,
        added_damping,
        peaks,
    }))
}

/// A curve: label, colour, points (Hz, magnitude).
type Curve = (&'static str, RGBColor, Vec<(f64, f64)>);

/// Draws the curves on logarithmic axes into `svg`.
fn draw(
    svg: &mut String,
    title: &str,
    curves: &[Curve],
    (y_min, y_max): (f64, f64),
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::with_string(svg, (640, 380)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(58)
        .build_cartesian_2d((F_MIN..F_MAX).log_scale(), (y_min..y_max).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc("transmissibility |head_z / support_z|")
        .x_label_formatter(&|v| format_tick(*v))
        .y_label_formatter(&|v| format_tick(*v))
        .light_line_style(RGBColor(0xee, 0xee, 0xee))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .draw()?;
    for (label, colour, points) in curves {
        let colour = *colour;
        chart
            .draw_series(LineSeries::new(
                points.iter().copied(),
                colour.stroke_width(2),
            ))?
            .label(*label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(0x99, 0x99, 0x99))
        .label_font(("sans-serif", 13))
        .draw()?;
    root.present()?;
    Ok(())
}

/// A tick label: `0.5`, `2`, `10`, `1e-3`.
fn format_tick(v: f64) -> String {
    if (0.01..1e4).contains(&v) {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.0e}")
    }
}
