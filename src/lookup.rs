//! Finding the model a command names: a built-in model or a model file.

use humanvib::Model;
use humanvib::model_file::FileModel;

use crate::error::CliError;

/// The model called `name`: a built-in model, or a model file (`path.hvm`, or
/// `path.hvm:VARIANT` for one variant of a file that declares several).
pub fn lookup(name: &str) -> Result<&'static dyn Model, CliError> {
    if let Some(m) = humanvib_models::find(name) {
        return Ok(m);
    }
    let (path, variant) = file_name(name)?;
    // The process lives as long as the command; the model with it.
    file_variant(path, variant).map(|m| &*Box::leak(Box::new(m)) as &'static dyn Model)
}

/// The model called `name` as a model file, whose parameters can change: a built-in model
/// compiled from the model file it is written in, or a model file (`path.hvm[:VARIANT]`).
pub fn lookup_file_model(name: &str) -> Result<FileModel, CliError> {
    if let Some(m) = humanvib_models::file_model(name) {
        return Ok(m);
    }
    let (path, variant) = file_name(name)?;
    file_variant(path, variant)
}

/// A model file's path and variant in `name` (`path.hvm[:VARIANT]`), or the error of a
/// name that is neither a built-in model nor a file.
fn file_name(name: &str) -> Result<(&str, Option<&str>), CliError> {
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
    Ok((path, variant))
}

/// The variant `variant` of the model file at `path` (its only model when `None`).
fn file_variant(path: &str, variant: Option<&str>) -> Result<FileModel, CliError> {
    let models = humanvib::model_file::from_path(path).map_err(CliError::ModelFile)?;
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
        Some(m) => Ok(m),
        None => Err(CliError::UnknownVariant {
            path: path.to_string(),
            variant: variant.unwrap_or_default().to_string(),
            variants: names,
        }),
    }
}

/// The text of the model file `name` is written in, and the file's name: a built-in
/// model's source, or the model file itself.
pub fn model_source(name: &str) -> Result<(String, String), CliError> {
    if let Some((file, text)) = humanvib_models::source(name) {
        return Ok((file.to_string(), text.to_string()));
    }
    let (path, _) = file_name(name)?;
    let text =
        humanvib::input::read_capped(path, humanvib::input::MODEL_FILE_LIMIT, "a model file")
            .map_err(|e| CliError::Failed(format!("cannot read {path}: {e}")))?;
    Ok((path.to_string(), text))
}
