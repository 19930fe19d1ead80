//! `humanvib weighting NAME --at F1,F2,...`: an ISO 2631-1 weighting's gain.

use std::io::Write;

use clap::Args;
use humanvib::iso2631::Weighting;
use serde::Serialize;

use crate::cli::format::{JsonFormat, json_help};
use crate::cli::values::{parse_weighting, parse_weighting_frequency};
use crate::error::CliError;
use crate::options::Options;
use crate::output::write_json;

/// The help of `--json` in `-h`.
const JSON_HELP: &str =
    "Print one JSON object (weighting, frequency_hz, magnitude, phase_deg) instead of the table";

/// Options of `humanvib weighting`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, None)))]
pub struct WeightingArgs {
    /// The weighting: Wk, Wd, Wc, We, Wj or Wf
    #[arg(value_name = "NAME", value_parser = parse_weighting)]
    pub name: Weighting,
    /// The frequencies, Hz (comma-separated, each >= 0)
    #[arg(long, value_name = "F1,F2,...", value_delimiter = ',', required = true,
          allow_hyphen_values = true, value_parser = parse_weighting_frequency)]
    pub at: Vec<f64>,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// The JSON of `humanvib weighting --json`.
#[derive(Debug, Serialize)]
struct WeightingJson {
    /// The weighting's symbol, e.g. `Wk`.
    weighting: &'static str,
    /// What it is for.
    usage: &'static str,
    /// The frequencies, Hz.
    frequency_hz: Vec<f64>,
    /// `|H|`.
    magnitude: Vec<f64>,
    /// `arg H`, degrees.
    phase_deg: Vec<f64>,
}

/// The weighting's magnitude and phase at each frequency, as a table or JSON.
pub fn run(args: &WeightingArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let w = args.name;
    let gains = args
        .at
        .iter()
        .map(|&f| w.gain(f))
        .collect::<Result<Vec<_>, _>>()
        .map_err(CliError::Weighting)?;
    let json = WeightingJson {
        weighting: w.name(),
        usage: w.usage(),
        frequency_hz: args.at.clone(),
        magnitude: gains.iter().map(|g| g.norm()).collect(),
        phase_deg: gains
            .iter()
            .map(|&g| humanvib::response::phase_degrees(g))
            .collect(),
    };
    if args.format.json {
        return write_json(out, &json);
    }
    writeln!(out, "{} ({})", options.bold(w.name()), w.usage())?;
    writeln!(
        out,
        "{}",
        options.bold(&format!(
            "{:>14}  {:>10}  {:>10}",
            "frequency_hz", "magnitude", "phase_deg"
        ))
    )?;
    for i in 0..json.frequency_hz.len() {
        writeln!(
            out,
            "{:>14}  {:>10.4}  {:>10.2}",
            json.frequency_hz[i], json.magnitude[i], json.phase_deg[i]
        )?;
    }
    Ok(())
}
