//! The subject of the anthropometric commands (`anthropometry`, `population`): a preset or
//! a dimension file, and how the chain rounds.

use std::path::PathBuf;

use clap::{ArgGroup, Args};
use humanvib_models::anthropometry::{Anthropometry, GirthRadii, PRESETS, Truncation};

use crate::error::CliError;

/// Which subject: a preset or a dimension file.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("subject").args(["preset", "file"])))]
pub struct SubjectArgs {
    /// A preset subject
    #[arg(long, value_name = "NAME", default_value = "indian-male-50")]
    pub preset: String,
    /// A dimension file (TOML, dimensions L1 ... L33 in cm; see docs/anthropometry.md)
    #[arg(long, value_name = "DIMS.toml")]
    pub file: Option<PathBuf>,
    /// The truncation integral I: `printed` (3.66, as the thesis) or `exact` (ln 39)
    #[arg(long, value_name = "I", default_value = "printed", value_parser = parse_truncation)]
    pub truncation: Truncation,
    /// The girth radii L/2pi of neck, arms and legs: `printed` (rounded to 0.01 cm, as
    /// Table 3.2) or `exact`
    #[arg(long, value_name = "R", default_value = "printed", value_parser = parse_girth_radii)]
    pub girth_radii: GirthRadii,
}

/// Parses a girth-radius choice.
fn parse_girth_radii(text: &str) -> Result<GirthRadii, String> {
    match text {
        "printed" => Ok(GirthRadii::Printed),
        "exact" => Ok(GirthRadii::Exact),
        other => Err(format!(
            "`{other}` is not a choice; expected printed or exact"
        )),
    }
}

/// Parses a truncation choice.
fn parse_truncation(text: &str) -> Result<Truncation, String> {
    match text.trim().to_ascii_lowercase().as_str() {
        "printed" => Ok(Truncation::Printed),
        "exact" => Ok(Truncation::Exact),
        _ => Err("expected `printed` (I = 3.66) or `exact` (I = ln 39)".into()),
    }
}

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
