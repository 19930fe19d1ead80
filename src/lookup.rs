//! Finding the model a command names: a built-in model or a model file
//! ([`humanvib_models::lookup`], which the Python package shares).

use humanvib::Model;
use humanvib::model_file::FileModel;
use humanvib_models::lookup::{file_model_named, file_name, file_variant};

use crate::error::CliError;

/// The model called `name`: a built-in model, or a model file (`path.hvm`, or
/// `path.hvm:VARIANT` for one variant of a file that declares several).
pub fn lookup(name: &str) -> Result<&'static dyn Model, CliError> {
    if let Some(m) = humanvib_models::find(name) {
        return Ok(m);
    }
    let (path, variant) = file_name(name)?;
    // The process lives as long as the command; the model with it.
    let model = file_variant(path, variant)?;
    Ok(&*Box::leak(Box::new(model)) as &'static dyn Model)
}

/// The model called `name` as a model file, whose parameters can change: a built-in model
/// compiled from the model file it is written in, or a model file (`path.hvm[:VARIANT]`).
pub fn lookup_file_model(name: &str) -> Result<FileModel, CliError> {
    Ok(file_model_named(name)?)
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
