//! The page of `humanvib fit --report DIR`: per data set, measured against fitted modulus
//! and phase, and the residuals; then the parameters' table and their correlations.

use humanvib::Model;
use humanvib::fit::{DataSet, FitReport};
use humanvib::model_file::FileModel;
use humanvib::response::{DampedSystem, Damping, FrequencyGrid, Input, Method, Quantity};
use plotters::prelude::*;

use super::figure_files::{FigureFile, stem};
use super::markup::escape;
use super::plot::{self, COLUMN, Chart, Curve, ModulusAxis, Points, SCREEN, residual_svg};
use crate::error::CliError;
use crate::text::{count, engineering};

/// The fitted curve's colour (the residuals' too).
const FITTED: RGBColor = plot::RESIDUAL_COLOUR;

/// How the fit page's plots are drawn: `--from`, `--to` (each by default the data set's
/// lowest and highest frequency), `--modulus-axis`, `--normalize`.
#[derive(Clone, Copy, Debug, Default)]
pub struct FitPlot {
    /// The plots' lowest frequency, Hz, if given.
    pub from: Option<f64>,
    /// Their highest, Hz, if given.
    pub to: Option<f64>,
    /// The modulus axis.
    pub modulus_axis: ModulusAxis,
    /// Whether an apparent mass is drawn over its value at the lowest frequency plotted.
    pub normalize: bool,
}

impl FitPlot {
    /// The frequency axis of the data set's plots: `--from` and `--to`, each by default
    /// the data's; an error naming the data when the lowest is not below the highest.
    pub fn range(&self, set: &DataSet) -> Result<(f64, f64), String> {
        let f: Vec<f64> = set.measured.points.iter().map(|p| p.frequency_hz).collect();
        plot::frequency_range(
            self.from,
            self.to,
            frequency_span(&f),
            &format!("that of the data in {}", set.measured.path.display()),
        )
    }
}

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

/// The figures of one data set, drawn as `options` asks, on the page and (pushed onto
/// `figures`) as files named `MODEL-DATA-QUANTITY` and `MODEL-DATA-QUANTITY-residual`, DATA
/// the data file's name without extension.
fn set_section(
    model: &FileModel,
    values: &[f64],
    set: &DataSet,
    fitted: &humanvib::fit::SetResidual,
    options: &FitPlot,
    figures: &mut Vec<FigureFile>,
) -> Result<String, String> {
    let pts = &set.measured.points;
    let f: Vec<f64> = pts.iter().map(|p| p.frequency_hz).collect();
    let unit = set.quantity.unit();
    let measured: Vec<f64> = pts.iter().map(|p| p.modulus).collect();
    let mut html = format!(
        "<h2>{} ({})</h2>\n",
        escape(&set.measured.path.display().to_string()),
        escape(set.quantity.name())
    );
    // Modulus and phase as the report draws responses, over the data's frequencies or
    // those asked for.
    let frequency_hz = options.range(set)?;
    let curve = fitted_curve(model, values, set, frequency_hz)?;
    let normalize = options.normalize && set.quantity == Quantity::ApparentMass;
    let normalized = plot::normalized_words(frequency_hz.0);
    let points = Points {
        label: "measured".into(),
        points: pts
            .iter()
            .map(|p| (p.frequency_hz, p.modulus, p.phase_deg, p.sd))
            .collect(),
    };
    let title = format!("{}: {}", set.measured.path.display(), set.quantity.name());
    let chart = Chart {
        title: &title,
        damping: "the model's own dampers",
        modulus: &if normalize {
            normalized
        } else {
            format!("|{}| ({unit})", set.quantity.name())
        },
        curves: &[curve],
        measured: &[points],
        frequency_hz,
        modulus_axis: options.modulus_axis,
        normalize,
    };
    html += &plot::svg(&chart, &SCREEN)?;
    let data = set
        .measured
        .path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let name = stem(&[&model.info().name, &data, set.quantity.name()]);
    figures.push(FigureFile {
        stem: name.clone(),
        svg: plot::figure_file(&chart)?,
    });
    // The residuals of the points on the frequency axis.
    let (lo, hi) = frequency_hz;
    let relative: Vec<(f64, f64)> = (0..pts.len())
        .filter(|&i| f[i] >= lo * (1.0 - 1e-9) && f[i] <= hi * (1.0 + 1e-9))
        .map(|i| {
            let r = 100.0 * (fitted.modulus[i] - measured[i]) / measured[i].max(1e-300);
            (f[i], r)
        })
        .collect();
    html += &residual_svg(frequency_hz, &relative, &SCREEN)?;
    figures.push(FigureFile {
        stem: format!("{name}-residual"),
        svg: COLUMN.as_file(
            &residual_svg(frequency_hz, &relative, &COLUMN)?,
            &format!("{title}: residual"),
        ),
    });
    Ok(html)
}

/// The page, generated whole before anything is written, and its plots as figure files,
/// drawn as `options` asks.
pub fn page(
    model: &FileModel,
    data: &[DataSet],
    r: &FitReport,
    options: &FitPlot,
) -> Result<(String, Vec<FigureFile>), CliError> {
    let mut figures = Vec::new();
    let fail = |e: String| CliError::Failed(format!("the fit report: {e}"));
    let mut body = String::new();
    body += "<h2>Parameters</h2>\n<table>\n<tr><th>parameter</th><th>start</th><th>fitted</th><th>standard error</th><th>95 % interval</th></tr>\n";
    for i in 0..r.names.len() {
        let value = |v: f64| escape(&engineering(v, &r.units[i]));
        body += &format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>[{}, {}]</td></tr>\n",
            escape(&r.names[i]),
            value(r.start[i]),
            value(r.fitted[i]),
            value(r.standard_errors[i]),
            value(r.intervals[i].0),
            value(r.intervals[i].1)
        );
    }
    body += "<p>Values in engineering units with 4 significant figures; <code>fit --json</code> gives them in SI.</p>\n";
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
        escape(&r.stop.to_string())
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
        body += &set_section(model, &r.values, set, s, options, &mut figures).map_err(fail)?;
    }
    let title = format!("Fit of {}", escape(&model.info().name));
    let html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>body {{ font-family: sans-serif; max-width: 980px; margin: 2em auto; }} table {{ border-collapse: collapse; }} td, th {{ border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }}</style>\n</head>\n<body>\n<h1>{title}</h1>\n{body}</body>\n</html>\n"
    );
    Ok((html, figures))
}
