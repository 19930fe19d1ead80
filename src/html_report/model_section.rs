//! One model's section of the page: description, diagram and facts, natural frequencies
//! beside the thesis's, mode-shape pictures and the frequency responses.

use std::fmt::Write as _;

use humanvib::modal::Modes;
use humanvib::{CoordinateKind, LinearSystem, ModelInfo};

use super::ReportModel;
use super::error::{ErrorKind, ReportError};
use super::figure::Figure;
use super::figure_files::FigureFile;
use super::markup::{anchor, escape};
use super::parameters;
use super::plot::PlotOptions;
use super::response_section::{Measured, responses_html};
use super::responses::is_damped;
use super::thesis;

/// How many natural frequencies a summary line shows.
const SUMMARY_FREQUENCIES: usize = 4;

/// One model's computed content.
pub struct ModelPage {
    /// The model's name.
    pub name: String,
    /// Its section of the page.
    pub html: String,
    /// Its summary line.
    pub summary: String,
    /// Its plots as figure files.
    pub figures: Vec<FigureFile>,
}

/// A model's section (with its parameters' table when they are known) and summary line,
/// its plots drawn as `plot` asks.
pub fn model_page(
    entry: &ReportModel,
    measured: &Measured,
    plot: &PlotOptions,
) -> Result<ModelPage, ReportError> {
    let model = &*entry.model;
    let info = model.info();
    let system = model.linear_system();
    let modes = system.modes().map_err(|source| {
        ReportError(ErrorKind::Modal {
            model: info.name.to_string(),
            source,
        })
    })?;
    let figure = Figure::new(&model.describe());
    let mut figures = Vec::new();
    let responses =
        responses_html(model, &system, measured, plot, &mut figures).map_err(|message| {
            ReportError(ErrorKind::Plot {
                model: info.name.to_string(),
                message,
            })
        })?;

    let mut s = String::new();
    let _ = writeln!(
        s,
        "<section class=\"model\" id=\"{}\" data-model=\"{}\"><h2>{}</h2>",
        anchor(&info.name),
        escape(&info.name),
        escape(&info.name)
    );
    let _ = writeln!(
        s,
        "<p class=\"description\">{}</p>",
        escape(&info.description)
    );
    s.push_str(&overview(info, &system, &figure));
    // The parameters beside the natural frequencies.
    s.push_str("<div class=\"tables\">");
    if let Some(p) = &entry.parameters {
        let _ = write!(s, "<div>{}</div>", parameters::table_html(p));
    }
    s.push_str("<div><h3>Natural frequencies</h3>\n");
    s.push_str(&frequency_table(info, &modes));
    s.push_str("</div></div>\n");
    s.push_str(&mode_pictures(info, &system, &figure, &modes));
    s.push_str(&responses);
    s.push_str("</section>\n");
    Ok(ModelPage {
        name: info.name.to_string(),
        html: s,
        summary: summary_line(info, &modes.frequencies_hz()),
        figures,
    })
}

/// The diagram with its caption beside the model's facts.
fn overview(info: &ModelInfo, system: &LinearSystem, figure: &Figure) -> String {
    let mut s = String::from("<div class=\"overview\">\n<figure class=\"diagram\">");
    let view = if figure.frontal {
        "seen from the front"
    } else {
        "in the sagittal plane"
    };
    s.push_str(&figure.diagram_svg(&format!("{}: the model {view}", info.name)));
    let mut caption = String::from(if figure.frontal {
        "The model seen from the front (right limbs on the left, z up; fore-and-aft motion \
         drawn sideways, its springs beside the vertical ones). Circles: masses; zigzags: \
         springs"
    } else {
        "The model in the sagittal plane (x forward, z up). Circles: masses; zigzags: springs"
    });
    let dampers = figure.damper_names();
    if !dampers.is_empty() {
        let _ = write!(
            caption,
            "; dashpots: the dampers ({}), beside the springs they share their ends with",
            dampers.join(", ")
        );
    }
    caption.push_str("; hatched lines: the supports.");
    let _ = writeln!(s, "<figcaption>{}</figcaption></figure>", escape(&caption));
    s.push_str(&facts(system));
    s.push_str("</div>\n");
    s
}

/// One picture per mode, captioned with its frequency and its largest coordinate.
fn mode_pictures(
    info: &ModelInfo,
    system: &LinearSystem,
    figure: &Figure,
    modes: &Modes,
) -> String {
    let mut s = String::from("<h3>Mode shapes</h3>\n<div class=\"modes\">\n");
    for (i, mode) in modes.modes.iter().enumerate() {
        let label = format!("mode {}: {:.2} Hz", i + 1, mode.frequency_hz);
        let dominant = dominant(system, mode.unit_shape.as_slice());
        s.push_str("<figure class=\"mode\">");
        s.push_str(&figure.mode_svg(mode.shape.as_slice(), &format!("{}, {label}", info.name)));
        let _ = writeln!(
            s,
            "<figcaption>{}<br><small>largest: {}</small></figcaption></figure>",
            escape(&label),
            escape(&dominant)
        );
    }
    s.push_str("</div>\n");
    s
}

/// The summary line: name, number of coordinates, the first natural frequencies.
fn summary_line(info: &ModelInfo, frequencies: &[f64]) -> String {
    let shown: Vec<String> = frequencies
        .iter()
        .take(SUMMARY_FREQUENCIES)
        .map(|f| format!("{f:.2}"))
        .collect();
    let more = if frequencies.len() > SUMMARY_FREQUENCIES {
        ", ..."
    } else {
        ""
    };
    format!(
        "{}: {} dof, {}{more} Hz",
        info.name,
        info.dof(),
        shown.join(", ")
    )
}

/// The model's coordinates, supports, springs and outputs as a definition list.
fn facts(system: &LinearSystem) -> String {
    let info = &system.info;
    let coordinates: Vec<String> = info
        .coordinates
        .iter()
        .zip(info.kinds.iter())
        .map(|(c, k)| match k {
            CoordinateKind::Angle => format!("{c} (rad)"),
            _ => format!("{c} (m)"),
        })
        .collect();
    let list = |items: &[std::borrow::Cow<'_, str>]| {
        if items.is_empty() {
            "none".to_string()
        } else {
            items.join(", ")
        }
    };
    let mass: f64 = (0..system.dof())
        .filter(|&i| info.kinds[i] != CoordinateKind::Angle)
        .map(|i| system.mass[(i, i)])
        .fold(0.0, f64::max);
    let mut s = String::from("<dl class=\"facts\">");
    for (term, value) in [
        ("coordinates", coordinates.join(", ")),
        ("supports", list(&info.supports)),
        ("springs", list(&info.springs)),
        ("outputs", list(&info.outputs)),
        (
            "damping",
            if is_damped(system) {
                "declared by the model".to_string()
            } else {
                "none (undamped)".to_string()
            },
        ),
        ("largest translational mass entry", format!("{mass:.2} kg")),
    ] {
        let _ = write!(s, "<dt>{term}</dt><dd>{}</dd>", escape(&value));
    }
    s.push_str("</dl>\n");
    s
}

/// Whether `info` is a built-in model's (the static information compiled into it), not a
/// model file's that happens to share a built-in's name.
fn is_builtin(info: &ModelInfo) -> bool {
    humanvib_models::builtin()
        .iter()
        .any(|b| std::ptr::eq(b.info(), info))
}

/// The natural frequencies, with the thesis's printed lists beside them where it has them
/// (for a built-in model only; a model file's page says nothing of the thesis).
fn frequency_table(info: &ModelInfo, modes: &Modes) -> String {
    let builtin = is_builtin(info);
    let f = modes.frequencies_hz();
    let printed = thesis::printed_frequencies(&info.name).filter(|_| builtin);
    let mut s =
        String::from("<table class=\"frequencies\"><thead><tr><th>mode</th><th>computed (Hz)</th>");
    let columns: Vec<(&str, Vec<Option<f64>>)> = match &printed {
        Some((cols, _)) => cols
            .iter()
            .map(|c| (c.heading, thesis::align(&f, c.values)))
            .collect(),
        None => Vec::new(),
    };
    for (heading, _) in &columns {
        let _ = write!(s, "<th>{} (Hz)</th>", escape(heading));
    }
    s.push_str("</tr></thead><tbody>\n");
    for (i, fi) in f.iter().enumerate() {
        let _ = write!(s, "<tr><td>{}</td><td class=\"num\">{fi:.3}</td>", i + 1);
        for (_, values) in &columns {
            match values[i] {
                Some(v) => {
                    let _ = write!(
                        s,
                        "<td class=\"num\">{v} <small>({:+.1} %)</small></td>",
                        100.0 * (fi / v - 1.0)
                    );
                }
                None => s.push_str("<td class=\"num\">-</td>"),
            }
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</tbody></table>\n");
    match printed {
        Some((_, note)) => {
            let _ = writeln!(
                s,
                "<p class=\"note\">{} Percentages: the computed value against the printed one.</p>",
                escape(note)
            );
        }
        None if builtin => {
            s.push_str("<p class=\"note\">The thesis prints no frequencies for this model.</p>\n")
        }
        None => {}
    }
    s
}

/// The coordinate with the largest entry of a unit-max shape.
fn dominant(system: &LinearSystem, shape: &[f64]) -> String {
    let i = shape
        .iter()
        .enumerate()
        .fold(
            (0, 0.0),
            |best, (i, v)| if v.abs() > best.1 { (i, v.abs()) } else { best },
        )
        .0;
    system
        .info
        .coordinates
        .get(i)
        .map_or_else(String::new, |c| (*c).to_string())
}
