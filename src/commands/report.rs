//! `humanvib report [NAME ...] [--measured FILE.csv ...] [--out DIR]`: the HTML report, the
//! default command.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::Args;
use humanvib::Model;
use humanvib::measured::{MeasuredQuantity, MeasuredSet};

use crate::cli::model::known_models_help;
use crate::cli::plot::PlotArgs;
use crate::error::CliError;
use crate::html_report::frequency_range;
use crate::html_report::{Measured, PlotOptions, Report, ReportModel, write_report};
use crate::lookup::{lookup, lookup_file_model};
use crate::options::Options;

/// The directory `humanvib report` writes to by default.
pub const DEFAULT_REPORT_DIR: &str = "humanvib-report";

/// Options of `humanvib report`.
#[derive(Debug, Args)]
#[command(after_help = known_models_help())]
pub struct ReportArgs {
    /// The models to report on: built-in models (`humanvib list`) or model files
    /// `FILE.hvm` (`FILE.hvm:VARIANT` for one variant of a file that declares several);
    /// without any, every built-in model
    #[arg(value_name = "NAME")]
    pub names: Vec<String>,
    /// Measured data to overlay on the plots of its quantity, told by the unit of its modulus
    /// column: `frequency_hz,modulus_UNIT[,phase_deg][,sd_UNIT|weight][,sd_phase_deg]`, UNIT `kg` (apparent
    /// mass), `1` or `ratio` (transmissibility), `N*s/m` (impedance, drawn on the apparent
    /// mass as Z / (i w)); repeatable. A transmissibility goes on the plot of the model's
    /// vertical output (`head_z`, else the first output ending in `_z`), or on OUTPUT's with
    /// `FILE.csv:OUTPUT`
    #[arg(long, value_name = "FILE.csv[:OUTPUT]", value_parser = parse_measured)]
    pub measured: Vec<MeasuredArg>,
    /// The directory to write the report into (created if missing)
    #[arg(long, value_name = "DIR", default_value = DEFAULT_REPORT_DIR)]
    pub out: PathBuf,
    /// How the plots are drawn
    #[command(flatten)]
    pub plot: PlotArgs,
}

/// A `--measured` value of `report`: the file, and the output a transmissibility belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredArg {
    /// The measured-data file.
    pub path: PathBuf,
    /// The output named after the file (`FILE.csv:OUTPUT`), if any.
    pub output: Option<String>,
}

/// Parses `FILE.csv[:OUTPUT]`: a path that is an existing file is the file whole (a name
/// with a colon in it), else the text after the last colon names the output.
fn parse_measured(text: &str) -> Result<MeasuredArg, String> {
    let whole = MeasuredArg {
        path: PathBuf::from(text),
        output: None,
    };
    if Path::new(text).is_file() {
        return Ok(whole);
    }
    match text.rsplit_once(':') {
        Some((path, output)) if !path.is_empty() && !output.contains(['/', '\\']) => {
            if output.is_empty() {
                return Err(format!("`{text}`: the output after `:` is missing"));
            }
            Ok(MeasuredArg {
                path: PathBuf::from(path),
                output: Some(output.to_string()),
            })
        }
        _ => Ok(whole),
    }
}

/// Writes the report, then prints its summary lines (unless `--quiet`) and its path last.
/// Every model is looked up and every measured file read before anything is written: an
/// unknown name, a bad model file or a bad measured file is an error naming it, and no page
/// is written.
pub fn run(args: &ReportArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let plot = plot_options(&args.plot)?;
    let sets = args
        .measured
        .iter()
        .map(|m| {
            let set = humanvib::measured::from_path(&m.path)
                .map_err(|e| CliError::Failed(e.to_string()))?;
            Ok((set, m.output.clone()))
        })
        .collect::<Result<Vec<_>, CliError>>()?;
    let mut report = if args.names.is_empty() {
        Report::builtin()
    } else {
        let mut models = Vec::with_capacity(args.names.len());
        for name in &args.names {
            let model = lookup(name)?;
            let model_name = model.info().name.to_string();
            if models
                .iter()
                .any(|m: &ReportModel| m.model.info().name == model_name)
            {
                return Err(CliError::Usage(format!(
                    "the model `{model_name}` is named twice (`{name}`): each model once"
                )));
            }
            // Its parameters as its model file writes them (a built-in's from the file it
            // is compiled from).
            let parameters = Some(lookup_file_model(name)?.parameters().to_vec());
            models.push(ReportModel { model, parameters });
        }
        Report {
            models,
            builtin: false,
            measured: Measured::default(),
            plot,
        }
    };
    report.plot = plot;
    for (set, output) in &sets {
        if let Some(output) = output {
            let models: Vec<&dyn Model> = report.models.iter().map(|m| &*m.model).collect();
            check_output(set, output, &models)?;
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

/// The report's plots as `--from`, `--to`, `--modulus-axis` and `--normalize` ask: 0.5 to
/// 80 Hz by default.
fn plot_options(args: &PlotArgs) -> Result<PlotOptions, CliError> {
    let default = PlotOptions::default();
    let frequency_hz = frequency_range(
        args.from,
        args.to,
        default.frequency_hz,
        "the report's default",
    )
    .map_err(CliError::Usage)?;
    Ok(PlotOptions {
        frequency_hz,
        modulus_axis: args.modulus_axis.into(),
        normalize: args.normalize,
    })
}

/// Refuses `FILE.csv:OUTPUT` for a set that is not a transmissibility, and an OUTPUT no
/// model of the report has (naming the outputs they have, and the one meant if one is
/// close).
fn check_output(set: &MeasuredSet, output: &str, models: &[&dyn Model]) -> Result<(), CliError> {
    let file = set.path.display();
    if set.quantity != MeasuredQuantity::Transmissibility {
        return Err(CliError::Usage(format!(
            "`{file}:{output}`: an output names what a transmissibility is measured at, but \
             {file} holds {} ({})",
            article(set.quantity),
            set.quantity.unit()
        )));
    }
    if models
        .iter()
        .any(|m| m.info().outputs.iter().any(|o| o == output))
    {
        return Ok(());
    }
    let all: Vec<&str> = models
        .iter()
        .flat_map(|m| m.info().outputs.iter().map(|o| o.as_ref()))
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
fn article(q: MeasuredQuantity) -> String {
    match q {
        MeasuredQuantity::ApparentMass => format!("an {q}"),
        _ => format!("a {q}"),
    }
}
