//! The subcommands: each writes its output to `out` and returns what went wrong.

use std::io::{IsTerminal, Write};
use std::path::Path;

use humanvib::Model;

use crate::args::{Command, ListArgs, ModesArgs};
use crate::error::CliError;
use crate::json::{ListEntry, ModesJson};
use crate::list::write_list;
use crate::report::write_model;
use crate::{
    cmd_anthropometry, cmd_frf, cmd_matrices, cmd_population, cmd_report, cmd_time, cmd_weighting,
};

/// What every subcommand may consult besides its own options.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// `--quiet`: no progress bars, no summary lines.
    pub quiet: bool,
    /// Whether text output may carry ANSI colours (standard output is a terminal and
    /// `NO_COLOR` is not set).
    pub color: bool,
    /// Whether progress bars may be drawn (standard error is a terminal, not `--quiet`).
    pub progress: bool,
}

impl Options {
    /// The options of this process: `quiet` as given, colours and progress bars only on
    /// terminals.
    pub fn detect(quiet: bool) -> Self {
        let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        Options {
            quiet,
            color: !no_color && std::io::stdout().is_terminal(),
            progress: !quiet && std::io::stderr().is_terminal(),
        }
    }

    /// `text` in bold when colours are on.
    pub fn bold(&self, text: &str) -> String {
        if self.color {
            format!("\x1b[1m{text}\x1b[0m")
        } else {
            text.to_string()
        }
    }
}

/// Runs `command`, writing its output to `out`.
pub fn run(command: Command, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Report(args) => cmd_report::run(&args, options, out),
        Command::Summary => summary(out),
        Command::Modes(args) => modes(&args, out),
        Command::List(args) => list(&args, out),
        Command::Frf(args) => cmd_frf::run(&args, options, out),
        Command::Time(args) => cmd_time::run(&args, options, out),
        Command::Weighting(args) => cmd_weighting::run(&args, options, out),
        Command::Matrices(args) => cmd_matrices::run(&args, out),
        Command::Anthropometry(args) => cmd_anthropometry::run(&args, out),
        Command::Population(args) => cmd_population::run(&args, options, out),
    }
}

/// Every built-in model's report, separated by empty lines. A model whose modes fail does
/// not stop the others; the failures are returned together at the end.
fn summary(out: &mut dyn Write) -> Result<(), CliError> {
    let mut failures = Vec::new();
    for (i, model) in humanvib_models::builtin().into_iter().enumerate() {
        if i > 0 {
            writeln!(out)?;
        }
        match write_model(out, model) {
            Ok(()) => {}
            Err(e @ CliError::Modal { .. }) => failures.push(e),
            Err(e) => return Err(e),
        }
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::Several(failures))
    }
}

/// One model's report, or its JSON object.
fn modes(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.name)?;
    if !args.json {
        return write_model(out, model);
    }
    let system = model.linear_system();
    let modes = system.modes().map_err(|source| CliError::Modal {
        model: model.info().name,
        source,
    })?;
    write_json(out, &ModesJson::new(&system, &modes))
}

/// The built-in models, as lines or as a JSON array.
fn list(args: &ListArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let infos: Vec<_> = humanvib_models::builtin()
        .into_iter()
        .map(|m| m.info())
        .collect();
    if args.json {
        let entries: Vec<ListEntry> = infos.iter().map(|i| ListEntry::new(i)).collect();
        write_json(out, &entries)
    } else {
        Ok(write_list(out, &infos)?)
    }
}

/// The model called `name`: a built-in model, or a model file (`path.hvm`, or
/// `path.hvm:VARIANT` for one variant of a file that declares several).
pub fn lookup(name: &str) -> Result<&'static dyn Model, CliError> {
    if let Some(m) = humanvib_models::find(name) {
        return Ok(m);
    }
    let (path, variant) = match name.rsplit_once(':') {
        Some((p, v)) if p.ends_with(".hvm") => (p, Some(v)),
        _ => (name, None),
    };
    if !(path.ends_with(".hvm") || path.contains('/') || std::path::Path::new(path).is_file()) {
        return Err(CliError::UnknownModel {
            name: name.to_string(),
            known: humanvib_models::names(),
        });
    }
    let models = humanvib::model_file::load_file(path).map_err(CliError::ModelFile)?;
    let names: Vec<&'static str> = models.iter().map(|m| m.info().name).collect();
    let chosen = match variant {
        Some(v) => models.into_iter().find(|m| m.info().name == v),
        None if models.len() == 1 => models.into_iter().next(),
        None => {
            return Err(CliError::ChooseVariant {
                path: path.to_string(),
                variants: names,
            });
        }
    };
    match chosen {
        // The process lives as long as the command; the model with it.
        Some(m) => Ok(Box::leak(Box::new(m))),
        None => Err(CliError::UnknownModel {
            name: variant.unwrap_or_default().to_string(),
            known: names,
        }),
    }
}

/// `value` as pretty-printed JSON and a newline.
pub fn write_json<T: serde::Serialize>(out: &mut dyn Write, value: &T) -> Result<(), CliError> {
    // Serializing these plain structs to a string cannot fail (non-finite numbers become
    // `null`); output errors come from the write alone.
    let text = serde_json::to_string_pretty(value).map_err(std::io::Error::from)?;
    writeln!(out, "{text}")?;
    Ok(())
}

/// `value` as pretty-printed JSON and a newline, in memory.
pub fn json_text<T: serde::Serialize>(value: &T) -> String {
    // As in `write_json`: these plain structs always serialize.
    let mut text = serde_json::to_string_pretty(value).unwrap_or_default();
    text.push('\n');
    text
}

/// Writes `content` to the file `path` (created or truncated; its directory must exist),
/// or to `out` when there is no path. A file that cannot be written is an error naming it.
pub fn emit(out: &mut dyn Write, path: Option<&Path>, content: &[u8]) -> Result<(), CliError> {
    match path {
        None => Ok(out.write_all(content)?),
        Some(path) => std::fs::write(path, content).map_err(|source| CliError::Write {
            path: path.to_path_buf(),
            source,
        }),
    }
}

/// The runtime's error of a response of `model`, as the command's error.
pub fn response_error(
    model: &'static str,
) -> impl Fn(humanvib::response::ResponseError) -> CliError {
    move |source| CliError::Response { model, source }
}

/// `x` as the shortest text that reads back as the same `f64` (exponent form for very
/// large and very small magnitudes).
pub fn exact(x: f64) -> String {
    format!("{x:?}")
}
