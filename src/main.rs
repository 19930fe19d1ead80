//! `humanvib`: natural frequencies, mode shapes and matrices of the built-in human-body
//! vibration models.
//!
//! Exit status: 0 on success, 2 for a usage error, an unknown model name, a bad option
//! value, a failed analysis or an output path that cannot be written, 1 for an error
//! writing standard output. A closed output pipe (`humanvib | head`) ends the
//! program quietly.
//!
//! Subcommand names, option names and the JSON keys their help documents are an interface
//! that other people's scripts rely on: options and keys may be added, never renamed.

mod calibration;
mod cli;
mod commands;
mod error;
mod fit_points;
mod html_report;
mod json;
mod lookup;
mod model_text;
mod options;
mod output;
mod stdout;
mod table;
mod text;

use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

use clap::Parser;

use crate::commands::Command;
use crate::error::CliError;
use crate::options::Options;

/// Long description shown by `humanvib --help`.
const LONG_ABOUT: &str = "\
Natural frequencies, mode shapes, matrices, frequency and time responses of human-body \
vibration models, ISO 2631-1 weightings, and the thesis's anthropometric chain.

Without a subcommand, humanvib writes the HTML report into `humanvib-report/` (the same as \
`humanvib report`); `humanvib summary` prints every built-in model's modes as text.

NAME is a built-in model (`humanvib list`) or a model file `FILE.hvm`, or \
`FILE.hvm:VARIANT` for one variant of a file that declares several.

Exit status: 0 on success, 2 for a usage error, an unknown model, a bad option value, a \
failed analysis or an output path that cannot be written, 1 for an error writing standard \
output.";

/// Natural frequencies, mode shapes and matrices of human-body vibration models.
#[derive(Debug, Parser)]
#[command(name = "humanvib", version, long_about = LONG_ABOUT)]
struct Cli {
    /// Print no progress bars and no summary lines
    #[arg(long, short = 'q', global = true)]
    quiet: bool,
    /// The subcommand; `None` runs the default (`Command::default`).
    #[command(subcommand)]
    command: Option<Command>,
}

fn main() -> ExitCode {
    // Prints help, version or a usage error itself; a usage error exits with status 2.
    let cli = Cli::parse();
    let options = Options::detect(cli.quiet);
    let mut out: Box<dyn Write> = if stdout::was_closed() {
        Box::new(stdout::Closed)
    } else {
        Box::new(BufWriter::new(io::stdout().lock()))
    };
    let command = cli.command.unwrap_or_default();
    let result = commands::run(command, &options, &mut out);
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

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn no_subcommand_means_report() {
        let cli = Cli::try_parse_from(["humanvib"]).expect("no arguments parse");
        match cli.command.unwrap_or_default() {
            Command::Report(args) => {
                assert_eq!(args.out, std::path::PathBuf::from("humanvib-report"))
            }
            other => panic!("{other:?}"),
        }
    }
}
