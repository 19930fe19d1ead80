//! `humanvib anthropometry [--preset NAME | --file DIMS.toml] [--json]`: the thesis's
//! anthropometric chain for one subject.

use std::io::Write;

use clap::Args;
use humanvib_models::anthropometry::SubjectTables;

use crate::cli::format::{JsonFormat, json_help};
use crate::cli::subject::{SubjectArgs, load_subject};
use crate::error::CliError;
use crate::output::write_json;

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print one JSON object (subject, constants, segments, joint_springs, model_springs, \
model_masses, arm_lengths_m, models) instead of the tables";

/// Options of `humanvib anthropometry`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, None)))]
pub struct AnthropometryArgs {
    /// The subject.
    #[command(flatten)]
    pub subject: SubjectArgs,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// Prints every intermediate table and the frequencies of every model of the chain (seated
/// and standing), or the JSON.
pub fn run(args: &AnthropometryArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let subject = load_subject(&args.subject)?;
    let tables = SubjectTables::with(&subject, args.subject.truncation, args.subject.girth_radii)
        .map_err(|e| CliError::Failed(format!("subject `{}`: {e}", subject.name())))?;
    if args.format.json {
        write_json(out, &tables)
    } else {
        write!(out, "{tables}")?;
        Ok(())
    }
}
