//! The subcommands: each writes its output to `out` and returns what went wrong.

use std::io::Write;

use humanvib::Model;

use crate::args::{Command, ListArgs, ModesArgs};
use crate::error::CliError;
use crate::json::{ListEntry, ModesJson};
use crate::list::write_list;
use crate::report::write_model;

/// Runs `command`, writing its output to `out`.
pub fn run(command: Command, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Summary => summary(out),
        Command::Modes(args) => modes(&args, out),
        Command::List(args) => list(&args, out),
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
fn write_json<T: serde::Serialize>(out: &mut dyn Write, value: &T) -> Result<(), CliError> {
    // Serializing these plain structs to a string cannot fail (non-finite numbers become
    // `null`); output errors come from the write alone.
    let text = serde_json::to_string_pretty(value).map_err(std::io::Error::from)?;
    writeln!(out, "{text}")?;
    Ok(())
}
