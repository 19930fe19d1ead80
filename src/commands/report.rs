//! `humanvib report [--out DIR]`: the HTML report, the default command.

use std::io::Write;

use crate::args::ReportArgs;
use crate::error::CliError;
use crate::html_report::write_report;
use crate::options::Options;

/// Writes the report, then prints its summary lines (unless `--quiet`) and its path last.
pub fn run(args: &ReportArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let summary =
        write_report(&args.out, options.quiet).map_err(|e| CliError::Failed(e.to_string()))?;
    if !options.quiet {
        for line in &summary.lines {
            writeln!(out, "{line}")?;
        }
    }
    writeln!(out, "{}", summary.path.display())?;
    Ok(())
}
