//! Finding a model by the name a user gives: a built-in model, or a model file
//! (`path.hvm`, or `path.hvm:VARIANT` for one variant of a file that declares several).
//! The command-line program and the Python package look models up here, so that a name
//! means the same model, and a wrong one the same message, in both.

use humanvib::Model;
use humanvib::model_file::{FileModel, LoadError};

/// Why no model goes by a name.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LookupError {
    /// No built-in model has this name, and it does not name a model file.
    #[error(
        "unknown model `{name}`{}; the built-in models are: {}",
        humanvib::names::did_you_mean_aside(.name, .known.iter().copied()),
        .known.join(", ")
    )]
    UnknownModel {
        /// The name asked for.
        name: String,
        /// The names of the built-in models.
        known: Vec<&'static str>,
    },
    /// A model file was refused.
    #[error("{0}")]
    ModelFile(LoadError),
    /// A model file has no variant of this name.
    #[error(
        "`{path}` has no model `{variant}`{}; its models are: {}",
        humanvib::names::did_you_mean_aside(.variant, .variants.iter().map(String::as_str)),
        .variants.join(", ")
    )]
    UnknownVariant {
        /// The file.
        path: String,
        /// The name asked for.
        variant: String,
        /// The models the file declares.
        variants: Vec<String>,
    },
    /// A model file declares several variants and none was chosen.
    #[error(
        "`{path}` declares several models; choose one as `{path}:NAME`, NAME one of: {}",
        .variants.join(", ")
    )]
    ChooseVariant {
        /// The file.
        path: String,
        /// Its variants.
        variants: Vec<String>,
    },
}

/// The model called `name` as a model file, whose parameters can change: a built-in model
/// compiled from the model file it is written in, or a model file (`path.hvm[:VARIANT]`).
///
/// ```
/// use humanvib::Model;
/// let m = humanvib_models::lookup::file_model_named("thesis-9dof").unwrap();
/// assert_eq!(m.info().name, "thesis-9dof");
/// let e = humanvib_models::lookup::file_model_named("thesis-9dfo").unwrap_err();
/// assert!(e.to_string().contains("did you mean `thesis-9dof`"), "{e}");
/// ```
pub fn file_model_named(name: &str) -> Result<FileModel, LookupError> {
    if let Some(m) = crate::file_model(name) {
        return Ok(m);
    }
    let (path, variant) = file_name(name)?;
    file_variant(path, variant)
}

/// A model file's path and variant in `name` (`path.hvm[:VARIANT]`), or the error of a
/// name that is neither a built-in model nor a file.
pub fn file_name(name: &str) -> Result<(&str, Option<&str>), LookupError> {
    let (path, variant) = split_variant(name);
    if !(path.ends_with(".hvm") || path.contains('/') || std::path::Path::new(path).is_file()) {
        return Err(LookupError::UnknownModel {
            name: name.to_string(),
            known: crate::names(),
        });
    }
    Ok((path, variant))
}

/// `path.hvm:VARIANT` split into the path and the variant; any other name whole, without
/// a variant.
///
/// ```
/// use humanvib_models::lookup::split_variant;
/// assert_eq!(split_variant("a/b.hvm:v1"), ("a/b.hvm", Some("v1")));
/// assert_eq!(split_variant("c:/b.hvm"), ("c:/b.hvm", None));
/// ```
pub fn split_variant(name: &str) -> (&str, Option<&str>) {
    match name.rsplit_once(':') {
        Some((p, v)) if p.ends_with(".hvm") => (p, Some(v)),
        _ => (name, None),
    }
}

/// The variant `variant` of the model file at `path` (its only model when `None`).
pub fn file_variant(path: &str, variant: Option<&str>) -> Result<FileModel, LookupError> {
    let models = humanvib::model_file::from_path(path).map_err(LookupError::ModelFile)?;
    choose_variant(path, models, variant)
}

/// The variant `variant` of `models`, the models compiled from the file `path` (its only
/// model when `None`).
pub fn choose_variant(
    path: &str,
    models: Vec<FileModel>,
    variant: Option<&str>,
) -> Result<FileModel, LookupError> {
    let names: Vec<String> = models.iter().map(|m| m.info().name.to_string()).collect();
    let chosen = match variant {
        Some(v) => models.into_iter().find(|m| m.info().name == v),
        None if models.len() == 1 => models.into_iter().next(),
        None => {
            return Err(LookupError::ChooseVariant {
                path: path.to_string(),
                variants: names,
            });
        }
    };
    chosen.ok_or_else(|| LookupError::UnknownVariant {
        path: path.to_string(),
        variant: variant.unwrap_or_default().to_string(),
        variants: names,
    })
}
