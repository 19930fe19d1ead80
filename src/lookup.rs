//! Finding the model a command names: a built-in model or a model file
//! ([`humanvib_models::lookup`], which the Python package shares).

use std::ops::Deref;

use humanvib::Model;
use humanvib::model_file::FileModel;
use humanvib_models::lookup::{file_model_named, file_name, file_variant};

use crate::error::CliError;

/// A model a command names: one of the program's built-in models, or a model file read for
/// the command (freed with it).
pub enum NamedModel {
    /// A built-in model.
    Builtin(&'static dyn Model),
    /// A model read from a model file.
    File(Box<FileModel>),
}

impl Deref for NamedModel {
    type Target = dyn Model;
    fn deref(&self) -> &(dyn Model + 'static) {
        match self {
            NamedModel::Builtin(m) => *m,
            NamedModel::File(m) => &**m,
        }
    }
}

/// The model called `name`: a built-in model, or a model file (`path.hvm`, or
/// `path.hvm:VARIANT` for one variant of a file that declares several).
pub fn lookup(name: &str) -> Result<NamedModel, CliError> {
    if let Some(m) = humanvib_models::find(name) {
        return Ok(NamedModel::Builtin(m));
    }
    let (path, variant) = file_name(name)?;
    Ok(NamedModel::File(Box::new(file_variant(path, variant)?)))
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
