//! `humanvib`: natural frequencies, mode shapes and matrices of the built-in human-body
//! vibration models.
//!
//! Exit status: 0 on success, 2 for a usage error, an unknown model name, a bad option
//! value, a failed analysis or an output path that cannot be written, 1 for an error
//! writing standard output. A closed output pipe (`humanvib | head`) ends the
//! program quietly.

mod args;
mod calibration;
mod commands;
mod error;
mod html_report;
mod json;
mod lookup;
mod model_text;
mod model_write;
mod options;
mod output;
mod stdout;
mod subject;
mod table;
mod text;
mod values;

use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

use clap::Parser;

use crate::args::Cli;
use crate::error::CliError;
use crate::options::Options;

fn main() -> ExitCode {
    // Prints help, version or a usage error itself; a usage error exits with status 2.
    let cli = Cli::parse();
    let options = Options::detect(cli.quiet);
    let mut out: Box<dyn Write> = if stdout::was_closed() {
        Box::new(stdout::Closed)
    } else {
        Box::new(BufWriter::new(io::stdout().lock()))
    };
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
