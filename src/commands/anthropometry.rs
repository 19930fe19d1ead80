//! `humanvib anthropometry [--preset NAME | --file DIMS.toml] [--json]`: the thesis's
//! anthropometric chain for one subject.

use std::io::Write;

use humanvib_models::anthropometry::SubjectTables;

use crate::args::AnthropometryArgs;
use crate::error::CliError;
use crate::output::write_json;
use crate::subject::load_subject;

/// Prints every intermediate table and the frequencies of every model of the chain (seated
/// and standing), or the JSON.
pub fn run(args: &AnthropometryArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let subject = load_subject(&args.subject)?;
    let tables = SubjectTables::with(&subject, args.subject.truncation, args.subject.girth_radii)
        .map_err(|e| CliError::Failed(format!("subject `{}`: {e}", subject.name())))?;
    if args.json {
        write_json(out, &tables)
    } else {
        write!(out, "{tables}")?;
        Ok(())
    }
}
