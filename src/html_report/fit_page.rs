//! The page of `humanvib fit --report DIR`: per data set, measured against fitted modulus
//! and phase, and the residuals; then the parameters' table and their correlations.

use humanvib::Model;
use humanvib::fit::{DataSet, FitResult};
use humanvib::model_file::FileModel;
use humanvib::response::{DampedSystem, Damping, FrequencyGrid, Input, Method};
use plotters::prelude::*;

use super::markup::escape;
use super::plot::{self, Chart, Curve, Points};
use crate::error::CliError;
use crate::text::count;

const FITTED: RGBColor = RGBColor(0x1f, 0x5f, 0xa8);

/// The frequency axis's ends for data at `f` Hz (widened around a single frequency).
fn frequency_span(f: &[f64]) -> (f64, f64) {
    let lo = f.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = f.iter().copied().fold(0.0, f64::max);
    if hi > lo {
        (lo, hi)
    } else {
        (lo / 1.5, hi * 1.5)
    }
}

/// The residuals `points` (Hz, %) over the logarithmic frequency axis `(x0, x1)`, as
/// points, as SVG.
fn residual_chart((x0, x1): (f64, f64), points: &[(f64, f64)]) -> Result<String, String> {
    let (y0, y1) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let pad = ((y1 - y0) * 0.08).max(1e-9);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let (labelled, light) = plot::log_ticks(x0, x1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (960, 320)).into_drawing_area();
        let e = |e: &dyn std::fmt::Display| e.to_string();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let mut c = ChartBuilder::on(&root)
            .caption("residual", ("sans-serif", 17))
            .margin(10)
            .margin_right(24)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (x0..x1)
                    .log_scale()
                    .with_key_points(labelled)
                    .with_light_points(light),
                y0..y1,
            )
            .map_err(|x| e(&x))?;
        c.configure_mesh()
            .x_desc("frequency (Hz)")
            .y_desc("fitted - measured (% of measured)")
            .x_label_formatter(&|v| plot::format_tick(*v))
            .light_line_style(RGBColor(0xe8, 0xe8, 0xe8))
            .bold_line_style(RGBColor(0xc8, 0xc8, 0xc8))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(|x| e(&x))?;
        c.draw_series(points.iter().map(|&p| Circle::new(p, 3, FITTED.filled())))
            .map_err(|x| e(&x))?;
        root.present().map_err(|x| e(&x))?;
    }
    Ok(svg)
}

/// The number of frequencies of a fitted curve.
const CURVE_POINTS: usize = 400;

/// The fitted model's response to the data set's excitation over `(lo, hi)` Hz, densely,
/// with the model's own dampers (as the fit computes it).
fn fitted_curve(
    model: &FileModel,
    values: &[f64],
    set: &DataSet,
    (lo, hi): (f64, f64),
) -> Result<Curve, String> {
    let system = model
        .linear_system_with(values)
        .map_err(|e| e.to_string())?;
    let damped = DampedSystem::new(&system, Damping::Model).map_err(|e| e.to_string())?;
    let grid = FrequencyGrid::log(lo, hi, CURVE_POINTS).map_err(|e| e.to_string())?;
    let response = damped
        .frequency_response(
            &Input::Support(set.input.clone()),
            &set.quantity,
            &grid,
            Method::Auto,
        )
        .map_err(|e| e.to_string())?;
    Ok(Curve {
        label: "fitted".into(),
        colour: FITTED,
        modulus: response.magnitude(),
        phase_deg: response.phase_deg(),
        frequency_hz: response.frequency_hz,
    })
}

/// The figures of one data set.
fn set_section(
    model: &FileModel,
    values: &[f64],
    set: &DataSet,
    fitted: &humanvib::fit::SetResidual,
) -> Result<String, String> {
    let pts = &set.measured.points;
    let f: Vec<f64> = pts.iter().map(|p| p.frequency_hz).collect();
    let unit = set.quantity.unit();
    let zip = |v: &[f64]| f.iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
    let measured: Vec<f64> = pts.iter().map(|p| p.modulus).collect();
    let mut html = format!(
        "<h2>{} ({})</h2>\n",
        escape(&set.measured.path.display().to_string()),
        escape(set.quantity.name())
    );
    // Modulus and phase as the report draws responses, over the data's frequencies.
    let frequency_hz = frequency_span(&f);
    let curve = fitted_curve(model, values, set, frequency_hz)?;
    let points = Points {
        label: "measured".into(),
        points: pts
            .iter()
            .map(|p| (p.frequency_hz, p.modulus, p.phase_deg, p.sd))
            .collect(),
    };
    html += &plot::svg(&Chart {
        title: &format!("{}: {}", set.measured.path.display(), set.quantity.name()),
        damping: "the model's own dampers",
        modulus: &format!("|{}| ({unit})", set.quantity.name()),
        curves: &[curve],
        measured: &[points],
        frequency_hz,
    })?;
    let relative: Vec<f64> = (0..pts.len())
        .map(|i| 100.0 * (fitted.modulus[i] - measured[i]) / measured[i].max(1e-300))
        .collect();
    html += &residual_chart(frequency_hz, &zip(&relative))?;
    Ok(html)
}

/// The page, generated whole before anything is written.
pub fn page(model: &FileModel, data: &[DataSet], r: &FitResult) -> Result<String, CliError> {
    let fail = |e: String| CliError::Failed(format!("the fit report: {e}"));
    let mut body = String::new();
    body += "<h2>Parameters</h2>\n<table>\n<tr><th>parameter</th><th>unit</th><th>start</th><th>fitted</th><th>standard error</th><th>95 % interval</th></tr>\n";
    for i in 0..r.names.len() {
        body += &format!(
            "<tr><td>{}</td><td>{}</td><td>{:.6e}</td><td>{:.6e}</td><td>{:.3e}</td><td>[{:.6e}, {:.6e}]</td></tr>\n",
            escape(r.names[i]),
            escape(r.units[i]),
            r.start[i],
            r.fitted[i],
            r.standard_errors[i],
            r.intervals[i].0,
            r.intervals[i].1
        );
    }
    body += "</table>\n<h2>Correlations</h2>\n<table>\n<tr><th></th>";
    for n in &r.names {
        body += &format!("<th>{}</th>", escape(n));
    }
    body += "</tr>\n";
    for (i, n) in r.names.iter().enumerate() {
        body += &format!("<tr><th>{}</th>", escape(n));
        for j in 0..r.names.len() {
            body += &format!("<td>{:.3}</td>", r.correlation[(i, j)]);
        }
        body += "</tr>\n";
    }
    body += &format!(
        "</table>\n<p>{}, {}; {}, {}; stopped: {}.</p>\n",
        count(r.residuals, "residual", "residuals"),
        count(
            r.degrees_of_freedom,
            "degree of freedom",
            "degrees of freedom"
        ),
        count(r.iterations, "iteration", "iterations"),
        count(r.evaluations, "evaluation", "evaluations"),
        escape(r.stop.describe())
    );
    if let Some(rms) = r.direct_rms {
        body += &format!(
            "<p>The direct fit stopped at r.m.s. {rms:.3e} of the weighted residuals; {}.</p>\n",
            if r.bands > 1 {
                format!(
                    "this is the fit by frequency continuation over {} growing bands, which found a lower minimum",
                    r.bands
                )
            } else {
                "frequency continuation found no lower minimum, and this is the direct fit".into()
            }
        );
    }
    for (set, s) in data.iter().zip(&r.sets) {
        body += &set_section(model, &r.values, set, s).map_err(fail)?;
    }
    let title = format!("Fit of {}", escape(model.info().name));
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>body {{ font-family: sans-serif; max-width: 980px; margin: 2em auto; }} table {{ border-collapse: collapse; }} td, th {{ border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }}</style>\n</head>\n<body>\n<h1>{title}</h1>\n{body}</body>\n</html>\n"
    ))
}
