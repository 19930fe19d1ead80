//! The page of `humanvib fit --report DIR`: per data set, measured against fitted modulus
//! and phase, and the residuals; then the parameters' table and their correlations.

use humanvib::fit::{DataSet, FitResult};
use plotters::prelude::*;

use super::markup::escape;
use crate::error::CliError;

const MEASURED: RGBColor = RGBColor(0xc0, 0x39, 0x2b);
const FITTED: RGBColor = RGBColor(0x1f, 0x5f, 0xa8);

/// A series: label, colour, whether drawn as points, (Hz, value).
type Series<'a> = (&'a str, RGBColor, bool, Vec<(f64, f64)>);

/// One chart over a logarithmic frequency axis, as SVG.
fn chart(title: &str, y: &str, log_y: bool, series: &[Series<'_>]) -> Result<String, String> {
    let xs = series.iter().flat_map(|s| s.3.iter().map(|p| p.0));
    let (x0, x1) = xs.fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|s| s.3.iter().map(|p| p.1))
        .collect();
    let (mut y0, mut y1) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if log_y {
        y0 = (y0 * 0.8).max(1e-12);
        y1 = (y1 * 1.25).max(y0 * 10.0);
    } else {
        let pad = ((y1 - y0) * 0.08).max(1e-9);
        (y0, y1) = (y0 - pad, y1 + pad);
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
        let e = |e: &dyn std::fmt::Display| e.to_string();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let mut b = ChartBuilder::on(&root);
        b.caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60);
        macro_rules! draw {
            ($chart:expr) => {{
                let mut c = $chart.map_err(|x| e(&x))?;
                c.configure_mesh()
                    .x_desc("frequency (Hz)")
                    .y_desc(y)
                    .light_line_style(RGBColor(0xee, 0xee, 0xee))
                    .draw()
                    .map_err(|x| e(&x))?;
                for (label, colour, points, data) in series {
                    let colour = *colour;
                    let drawn = if *points {
                        c.draw_series(data.iter().map(|&p| Circle::new(p, 2, colour.filled())))
                    } else {
                        c.draw_series(LineSeries::new(
                            data.iter().copied(),
                            colour.stroke_width(2),
                        ))
                    };
                    drawn
                        .map_err(|x| e(&x))?
                        .label(*label)
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                        });
                }
                c.configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(RGBColor(0x99, 0x99, 0x99))
                    .draw()
                    .map_err(|x| e(&x))?;
            }};
        }
        if log_y {
            draw!(b.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()));
        } else {
            draw!(b.build_cartesian_2d((x0..x1).log_scale(), y0..y1));
        }
        root.present().map_err(|x| e(&x))?;
    }
    Ok(svg)
}

/// The figures of one data set.
fn set_section(set: &DataSet, fitted: &humanvib::fit::SetResidual) -> Result<String, String> {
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
    let modulus = [
        ("measured", MEASURED, true, zip(&measured)),
        ("fitted", FITTED, false, zip(&fitted.modulus)),
    ];
    html += &chart(
        "modulus",
        &format!("|{}| ({unit})", set.quantity.name()),
        true,
        &modulus,
    )?;
    if set.measured.has_phase() {
        let phase: Vec<f64> = pts.iter().map(|p| p.phase_deg.unwrap_or(0.0)).collect();
        let series = [
            ("measured", MEASURED, true, zip(&phase)),
            ("fitted", FITTED, false, zip(&fitted.phase_deg)),
        ];
        html += &chart("phase", "phase (deg)", false, &series)?;
    }
    let relative: Vec<f64> = (0..pts.len())
        .map(|i| 100.0 * (fitted.modulus[i] - measured[i]) / measured[i].max(1e-300))
        .collect();
    html += &chart(
        "residual",
        "fitted - measured (% of measured)",
        false,
        &[("modulus", FITTED, true, zip(&relative))],
    )?;
    Ok(html)
}

/// The page, generated whole before anything is written.
pub fn page(model: &str, data: &[DataSet], r: &FitResult) -> Result<String, CliError> {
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
        "</table>\n<p>{} residuals, {} degrees of freedom; {} iterations, {} evaluations; stopped: {}.</p>\n",
        r.residuals,
        r.degrees_of_freedom,
        r.iterations,
        r.evaluations,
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
        body += &set_section(set, s).map_err(fail)?;
    }
    let title = format!("Fit of {}", escape(model));
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>body {{ font-family: sans-serif; max-width: 980px; margin: 2em auto; }} table {{ border-collapse: collapse; }} td, th {{ border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }}</style>\n</head>\n<body>\n<h1>{title}</h1>\n{body}</body>\n</html>\n"
    ))
}
