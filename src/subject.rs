//! The subject of the anthropometric commands: a preset or a dimension file.

use humanvib_models::anthropometry::{Anthropometry, PRESETS};

use crate::args::SubjectArgs;
use crate::error::CliError;

/// The subject of `--file`, else of `--preset`.
pub fn load_subject(args: &SubjectArgs) -> Result<Anthropometry, CliError> {
    match &args.file {
        Some(path) => {
            let limit = humanvib::input::DATA_FILE_LIMIT;
            let text =
                humanvib::input::read_capped(path, limit, "a subject file").map_err(|source| {
                    CliError::Read {
                        path: path.clone(),
                        source,
                    }
                })?;
            Anthropometry::from_toml_str(&text).map_err(|e| CliError::Invalid {
                path: path.clone(),
                message: e.to_string(),
            })
        }
        None => Anthropometry::preset(&args.preset).ok_or_else(|| {
            CliError::Usage(format!(
                "unknown preset `{}`; the presets are: {}",
                args.preset,
                PRESETS.join(", ")
            ))
        }),
    }
}
