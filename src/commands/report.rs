//! `humanvib report [NAME ...] [--measured FILE.csv ...] [--out DIR]`: the HTML report, the
//! default command.

use std::io::Write;

use crate::args::ReportArgs;
use crate::error::CliError;
use crate::html_report::{Measured, Report, write_report};
use crate::lookup::lookup;
use crate::options::Options;

/// Writes the report, then prints its summary lines (unless `--quiet`) and its path last.
/// Every model is looked up and every measured file read before anything is written: an
/// unknown name, a bad model file or a bad measured file is an error naming it, and no page
/// is written.
pub fn run(args: &ReportArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let sets = args
        .measured
        .iter()
        .map(humanvib::measured::read)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| CliError::Failed(e.to_string()))?;
    let mut report = if args.names.is_empty() {
        Report::builtin()
    } else {
        let mut models = Vec::with_capacity(args.names.len());
        for name in &args.names {
            let model = lookup(name)?;
            let model_name = model.info().name;
            if models
                .iter()
                .any(|m: &&'static dyn humanvib::Model| m.info().name == model_name)
            {
                return Err(CliError::Usage(format!(
                    "the model `{model_name}` is named twice (`{name}`): each model once"
                )));
            }
            models.push(model);
        }
        Report {
            models,
            builtin: false,
            measured: Measured::default(),
        }
    };
    report.measured = Measured::from_sets(&sets);
    let summary = write_report(&args.out, &report, options.quiet)
        .map_err(|e| CliError::Failed(e.to_string()))?;
    if !options.quiet {
        for line in &summary.lines {
            writeln!(out, "{line}")?;
        }
    }
    writeln!(out, "{}", summary.path.display())?;
    Ok(())
}
