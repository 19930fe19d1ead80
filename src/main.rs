//! `humanvib`: natural frequencies, mode shapes and matrices of the built-in human-body
//! vibration models.
//!
//! Exit status: 0 on success, 2 for a usage error, an unknown model name, a bad option
//! value, a failed analysis or an output path that cannot be written, 1 for an error
//! writing standard output. A closed output pipe (`humanvib | head`) ends the
//! program quietly.

mod args;
mod cmd_anthropometry;
mod cmd_frf;
mod cmd_matrices;
mod cmd_population;
mod cmd_report;
mod cmd_time;
mod cmd_weighting;
mod commands;
mod error;
mod json;
mod list;
mod report;
mod report_html;
mod table;
mod text;

use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

use clap::Parser;

use crate::args::Cli;
use crate::error::CliError;

fn main() -> ExitCode {
    // Prints help, version or a usage error itself; a usage error exits with status 2.
    let cli = Cli::parse();
    let options = commands::Options::detect(cli.quiet);
    let mut out = BufWriter::new(io::stdout().lock());
    let result = commands::run(cli.command_or_default(), &options, &mut out);
    let flushed = out.flush().map_err(CliError::from);
    match result.and(flushed) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            e.report(&mut io::stderr().lock());
            ExitCode::from(e.exit_code())
        }
    }
}
