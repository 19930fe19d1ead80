//! `humanvib anthropometry [--preset NAME | --file DIMS.toml] [--json]`: the thesis's
//! anthropometric chain for one subject.

use std::io::Write;

use humanvib_models::anthropometry::{Anthropometry, PRESETS, Report};

use crate::args::{AnthropometryArgs, SubjectArgs};
use crate::commands::write_json;
use crate::error::CliError;

/// Prints every intermediate table and the frequencies of every model of the chain (seated
/// and standing), or the JSON.
pub fn run(args: &AnthropometryArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let subject = load_subject(&args.subject)?;
    let report = Report::with(&subject, args.subject.truncation, args.subject.girth_radii)
        .map_err(|e| CliError::Failed(format!("subject `{}`: {e}", subject.name())))?;
    if args.json {
        write_json(out, &report)
    } else {
        write!(out, "{report}")?;
        Ok(())
    }
}

/// The subject of `--file`, else of `--preset`.
pub fn load_subject(args: &SubjectArgs) -> Result<Anthropometry, CliError> {
    match &args.file {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|source| CliError::Read {
                path: path.clone(),
                source,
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
