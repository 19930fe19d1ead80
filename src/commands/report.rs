//! `humanvib report [NAME ...] [--measured FILE.csv ...] [--out DIR]`: the HTML report, the
//! default command.

use std::io::Write;

use humanvib::Model;
use humanvib::measured::{MeasuredSet, Quantity};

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
        .map(|m| {
            let set =
                humanvib::measured::read(&m.path).map_err(|e| CliError::Failed(e.to_string()))?;
            Ok((set, m.output.clone()))
        })
        .collect::<Result<Vec<_>, CliError>>()?;
    let mut report = if args.names.is_empty() {
        Report::builtin()
    } else {
        let mut models = Vec::with_capacity(args.names.len());
        for name in &args.names {
            let model = lookup(name)?;
            let model_name = model.info().name;
            if models
                .iter()
                .any(|m: &&'static dyn Model| m.info().name == model_name)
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
    for (set, output) in &sets {
        if let Some(output) = output {
            check_output(set, output, &report.models)?;
        }
    }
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

/// Refuses `FILE.csv:OUTPUT` for a set that is not a transmissibility, and an OUTPUT no
/// model of the report has (naming the outputs they have, and the one meant if one is
/// close).
fn check_output(
    set: &MeasuredSet,
    output: &str,
    models: &[&'static dyn Model],
) -> Result<(), CliError> {
    let file = set.path.display();
    if set.quantity != Quantity::Transmissibility {
        return Err(CliError::Usage(format!(
            "`{file}:{output}`: an output names what a transmissibility is measured at, but \
             {file} holds {} ({})",
            article(set.quantity),
            set.quantity.unit()
        )));
    }
    if models.iter().any(|m| m.info().outputs.contains(&output)) {
        return Ok(());
    }
    let all: Vec<&str> = models
        .iter()
        .flat_map(|m| m.info().outputs.iter().copied())
        .collect();
    let outputs: Vec<String> = models
        .iter()
        .map(|m| format!("`{}`: {}", m.info().name, m.info().outputs.join(", ")))
        .collect();
    Err(CliError::Usage(format!(
        "`{file}:{output}`: no model of the report has the output `{output}`{}; the outputs \
         are {}",
        humanvib::names::did_you_mean_aside(output, all),
        outputs.join("; ")
    )))
}

/// `an apparent mass`, `a transmissibility`, `a mechanical impedance`.
fn article(q: Quantity) -> String {
    match q {
        Quantity::ApparentMass => format!("an {q}"),
        _ => format!("a {q}"),
    }
}
