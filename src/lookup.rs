//! Finding the model a command names: a built-in model or a model file.

use humanvib::Model;

use crate::error::CliError;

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
        None => Err(CliError::UnknownVariant {
            path: path.to_string(),
            variant: variant.unwrap_or_default().to_string(),
            variants: names,
        }),
    }
}
