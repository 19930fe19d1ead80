//! `humanvib weighting NAME --at F1,F2,...`: an ISO 2631-1 weighting's gain.

use std::io::Write;

use serde::Serialize;

use crate::args::WeightingArgs;
use crate::error::CliError;
use crate::options::Options;
use crate::output::write_json;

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
    if args.json {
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
