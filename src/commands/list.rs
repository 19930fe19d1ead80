//! `humanvib list [--json]`: the built-in models, one line each (and an indented line of
//! their supports and outputs) or as a JSON array.

use std::borrow::Cow;
use std::io::{self, Write};

use clap::Args;
use humanvib::ModelInfo;
use serde::Serialize;

use crate::cli::format::{JsonFormat, json_help};
use crate::error::CliError;
use crate::output::write_json;
use crate::text::{one_line, reflowed};

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print a JSON array of objects with keys name, dof (number of coordinates), coordinates \
(names, in matrix order) and description, instead of lines";

/// Options of `humanvib list`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, None)))]
pub struct ListArgs {
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// One entry of `humanvib list --json`.
#[derive(Debug, Serialize)]
struct ListEntry {
    /// The model's name.
    name: String,
    /// Number of coordinates.
    dof: usize,
    /// Coordinate names, in matrix order.
    coordinates: Vec<String>,
    /// Output names.
    outputs: Vec<String>,
    /// Support names.
    supports: Vec<String>,
    /// What the model is (paragraphs separated by a blank line).
    description: String,
}

impl ListEntry {
    /// The entry of a model.
    fn new(info: &ModelInfo) -> Self {
        ListEntry {
            name: info.name.to_string(),
            dof: info.dof(),
            coordinates: crate::json::strings(&info.coordinates),
            outputs: crate::json::strings(&info.outputs),
            supports: crate::json::strings(&info.supports),
            description: reflowed(&info.description),
        }
    }
}

/// The built-in models, as lines or as a JSON array.
pub fn run(args: &ListArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let infos: Vec<_> = humanvib_models::builtin()
        .into_iter()
        .map(|m| m.info())
        .collect();
    if args.format.json {
        let entries: Vec<ListEntry> = infos.iter().map(|i| ListEntry::new(i)).collect();
        write_json(out, &entries)
    } else {
        Ok(write_list(out, &infos)?)
    }
}

/// Writes one line per model: name, number of coordinates and description, in aligned
/// columns; under it, indented, the model's supports and outputs.
fn write_list(out: &mut dyn Write, models: &[&ModelInfo]) -> io::Result<()> {
    let name_width = models.iter().map(|m| m.name.len()).max().unwrap_or(0);
    let dof_width = models
        .iter()
        .map(|m| m.dof().to_string().len())
        .max()
        .unwrap_or(0);
    for m in models {
        writeln!(
            out,
            "{:<name_width$}  {:>dof_width$} dof  {}",
            m.name,
            m.dof(),
            one_line(&m.description)
        )?;
        writeln!(
            out,
            "{:name_width$}  supports: {}; outputs: {}",
            "",
            names(&m.supports),
            names(&m.outputs)
        )?;
    }
    Ok(())
}

/// `a, b, c`, or `none`.
fn names(list: &[Cow<'_, str>]) -> String {
    if list.is_empty() {
        "none".into()
    } else {
        list.join(", ")
    }
}
