//! The subcommands, one file each, and the dispatcher that runs the one asked for. Each
//! writes its output to `out` and returns what went wrong; what they share lives outside
//! this folder, so nothing here is imported back by the code it calls.

mod anthropometry;
mod equations;
mod fit;
mod frf;
mod list;
mod matrices;
mod modes;
mod population;
mod report;
mod sensitivity;
mod simulate;
mod summary;
mod time;
mod weighting;

use std::io::Write;

use crate::args::Command;
use crate::error::CliError;
use crate::options::Options;

/// Runs `command`, writing its output to `out`.
pub fn run(command: Command, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Report(args) => report::run(&args, options, out),
        Command::Summary => summary::run(out),
        Command::Modes(args) => modes::run(&args, out),
        Command::List(args) => list::run(&args, out),
        Command::Frf(args) => frf::run(&args, options, out),
        Command::Time(args) => time::run(&args, options, out),
        Command::Simulate(args) => simulate::run(&args, options, out),
        Command::Weighting(args) => weighting::run(&args, options, out),
        Command::Matrices(args) => matrices::run(&args, out),
        Command::Anthropometry(args) => anthropometry::run(&args, out),
        Command::Population(args) => population::run(&args, options, out),
        Command::Sensitivity(args) => sensitivity::run(&args, out),
        Command::Fit(args) => fit::run(&args, options, out),
        Command::Equations(args) => equations::run(&args, out),
    }
}
