//! `humanvib report`: one self-contained HTML page about every built-in model, or the models
//! named (inline SVG and CSS, nothing loaded from the network, no JavaScript): for each, its
//! description, a diagram in the sagittal plane, its natural frequencies beside the thesis's
//! printed ones, its mode shapes as pictures, and its frequency responses; for the built-in
//! set, the validation of the anthropometric chain against the thesis's tables.

mod against_people;
mod error;
mod figure;
pub mod figure_files;
pub mod fit_page;
mod markup;
mod model_section;
mod page_text;
mod parameters;
mod pdf;
mod plot;
mod response_section;
mod responses;
mod thesis;

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use humanvib::Model;
use humanvib::model_file::Parameter;

use crate::lookup::NamedModel;

use error::{ErrorKind, ReportError};
use markup::{anchor, escape};
use model_section::model_page;
use page_text::{HEAD, INTRODUCTION};
pub use plot::{ModulusAxis, PlotOptions, frequency_range};
pub use response_section::Measured;

/// What [`write_report`] wrote: the page's path and one summary line per model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReportSummary {
    /// The page, `DIR/index.html`.
    pub path: PathBuf,
    /// One line per model: name, number of coordinates, first natural frequencies. Empty
    /// when `quiet`.
    pub lines: Vec<String>,
}

/// A model of the report, with its parameters as written.
pub struct ReportModel {
    /// The model.
    pub model: NamedModel,
    /// Its parameters as its model file writes them (`None`: not known, no table).
    pub parameters: Option<Vec<Parameter>>,
}

impl ReportModel {
    /// Built-in models with their parameters, each model file compiled once.
    pub fn builtins(models: Vec<&'static dyn Model>) -> Vec<ReportModel> {
        let mut loaded: Vec<(&str, Vec<humanvib::model_file::FileModel>)> = Vec::new();
        models
            .into_iter()
            .map(|model| {
                let name = &*model.info().name;
                let parameters = humanvib_models::source(name).and_then(|(file, text)| {
                    if !loaded.iter().any(|(f, _)| *f == file) {
                        let models = humanvib::model_file::from_str(text, file).ok()?;
                        loaded.push((file, models));
                    }
                    let (_, models) = loaded.iter().find(|(f, _)| *f == file)?;
                    let m = models.iter().find(|m| m.info().name == name)?;
                    Some(m.parameters().to_vec())
                });
                ReportModel {
                    model: NamedModel::Builtin(model),
                    parameters,
                }
            })
            .collect()
    }
}

/// What a report is about.
pub struct Report {
    /// The models, in the page's order.
    pub models: Vec<ReportModel>,
    /// Whether these are the built-in models (no names given): the page then says so and
    /// ends with the validation of the anthropometric chain.
    pub builtin: bool,
    /// Measured points to overlay on the plots of their quantity.
    pub measured: Measured,
    /// How the response plots are drawn.
    pub plot: PlotOptions,
}

impl Report {
    /// The report of every built-in model.
    pub fn builtin() -> Report {
        Report {
            models: ReportModel::builtins(humanvib_models::builtin()),
            builtin: true,
            measured: Measured::default(),
            plot: PlotOptions::default(),
        }
    }
}

/// Writes `DIR/index.html` about the report's models, creating `DIR`, and each of its plots
/// as `DIR/figures/NAME.svg` and `NAME.pdf` ([`figure_files`]). The page and the figures are
/// generated completely before anything is written: if generation fails, nothing is. With
/// `quiet` the summary has no lines (the caller still prints the path).
pub fn write_report(
    dir: &Path,
    report: &Report,
    quiet: bool,
) -> Result<ReportSummary, ReportError> {
    let (html, lines, figures) = render(report)?;
    fs::create_dir_all(dir).map_err(|source| {
        ReportError(ErrorKind::Io {
            path: dir.to_path_buf(),
            source,
        })
    })?;
    let path = dir.join("index.html");
    let mut files = figure_files::files(dir, &figures)
        .map_err(|message| ReportError(ErrorKind::Figure { message }))?;
    files.insert(0, (path.clone(), html.into_bytes()));
    let refs: Vec<(&Path, &[u8])> = files
        .iter()
        .map(|(p, c)| (p.as_path(), c.as_slice()))
        .collect();
    // Whole or not at all: a failed or interrupted run leaves the old page and figures.
    crate::output::write_files(&refs).map_err(|e| {
        ReportError(ErrorKind::Io {
            path: e.path,
            source: e.source,
        })
    })?;
    Ok(ReportSummary {
        path,
        lines: if quiet { Vec::new() } else { lines },
    })
}

/// The page, the summary lines and the figure files.
type Rendered = (String, Vec<String>, Vec<figure_files::FigureFile>);

/// The page, the summary lines and the figure files.
fn render(report: &Report) -> Result<Rendered, ReportError> {
    let pages = report
        .models
        .iter()
        .map(|m| model_page(m, &report.measured, &report.plot))
        .collect::<Result<Vec<_>, _>>()?;
    let mut s = String::with_capacity(1 << 20);
    s.push_str(HEAD);
    let _ = write!(
        s,
        "<header><h1>humanvib: {}</h1>\n<p class=\"meta\">Generated by <code>humanvib \
         report</code>, version {}</p></header>\n<main>\n<section id=\"introduction\">\
         <h2>Introduction</h2>\n",
        if report.builtin {
            "the built-in human-body vibration models"
        } else {
            "human-body vibration models"
        },
        env!("CARGO_PKG_VERSION")
    );
    if report.builtin {
        s.push_str(INTRODUCTION);
    } else {
        let models: Vec<&dyn Model> = report.models.iter().map(|m| &*m.model).collect();
        s.push_str(&page_text::chosen_introduction(&models));
    }
    s.push_str("</section>\n<nav id=\"contents\"><h2>Contents</h2><ol>\n");
    s.push_str("<li><a href=\"#introduction\">Introduction</a></li>\n");
    for p in &pages {
        let _ = writeln!(
            s,
            "<li><a href=\"#{}\">{}</a></li>",
            anchor(&p.name),
            escape(&p.name)
        );
    }
    if report.builtin {
        s.push_str(
            "<li><a href=\"#against-people\">Where the thesis's models stand against \
             people</a></li>\n<li><a href=\"#validation\">Validation of the anthropometric \
             chain</a></li>\n",
        );
    }
    s.push_str("</ol></nav>\n");
    let mut figures = Vec::new();
    for p in &pages {
        s.push_str(&p.html);
        figures.extend(p.figures.iter().cloned());
    }
    if report.builtin {
        s.push_str(&against_people::section_html(&report.plot, &mut figures)?);
        s.push_str("<section id=\"validation\"><h2>Validation of the anthropometric chain</h2>\n");
        s.push_str(&thesis::validation_html());
        s.push_str("</section>\n");
    }
    s.push_str("</main>\n</body>\n</html>\n");
    Ok((s, pages.into_iter().map(|p| p.summary).collect(), figures))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }

    #[test]
    fn nothing_is_written_when_the_directory_cannot_be_created() {
        let base =
            std::env::temp_dir().join(format!("humanvib-report-unit-{}", std::process::id()));
        fs::create_dir_all(&base).unwrap();
        let file = base.join("a-file");
        fs::write(&file, "x").unwrap();
        let err = write_report(&file.join("sub"), &Report::builtin(), true).unwrap_err();
        assert!(err.to_string().contains("a-file"), "{err}");
        fs::remove_dir_all(&base).unwrap();
    }
}
