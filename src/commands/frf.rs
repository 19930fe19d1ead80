//! `humanvib frf NAME --input SUPPORTS ...`: frequency responses under support motion.

use std::io::Write;

use humanvib::response::{
    DampedSystem, Excitation, FrequencyGrid, FrequencyResponse, Input, Method,
};
use serde::Serialize;

use crate::args::{FrfArgs, GridArg, QuantityArg};
use crate::error::{CliError, response_error};
use crate::lookup::lookup;
use crate::options::Options;
use crate::output::{write_csv, write_json};

/// The JSON of `humanvib frf --json`. Keys are an interface: add, never rename.
#[derive(Debug, Serialize)]
struct FrfJson<'a> {
    model: &'static str,
    input: &'a [String],
    axis: &'static str,
    output: Option<&'a str>,
    quantity: &'static str,
    damping: &'a str,
    /// The damping in words: the model's own dampers by name for `none`.
    damping_label: String,
    unit: &'static str,
    label: &'a str,
    method: String,
    frequency_hz: &'a [f64],
    magnitude: Vec<f64>,
    phase_deg: Vec<f64>,
}

/// Computes the response and prints it as a table, JSON or CSV.
pub fn run(args: &FrfArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.driven.name)?;
    let name = model.info().name;
    let quantity = args.quantity.quantity(model, args.output.as_deref())?;
    let err = response_error(name);
    let grid = if !args.at.is_empty() {
        FrequencyGrid::from_frequencies(args.at.clone())
    } else {
        match args.grid {
            GridArg::Log => FrequencyGrid::log(args.from, args.to, args.points),
            GridArg::Linear => FrequencyGrid::linear(args.from, args.to, args.points),
        }
    }
    .map_err(&err)?;
    let system =
        DampedSystem::new(&model.linear_system(), args.damping.damping.clone()).map_err(&err)?;
    let input = Input::Support(Excitation::new(&args.driven.input, args.axis.into()));
    let response = system
        .frequency_response(&input, &quantity, &grid, Method::Auto)
        .map_err(&err)?;
    let output = match args.quantity {
        QuantityArg::Transmissibility => args.output.as_deref(),
        _ => None,
    };
    let json = FrfJson {
        model: name,
        input: &args.driven.input,
        axis: args.axis_name(),
        output,
        quantity: args.quantity.name(),
        damping: &args.damping.text,
        damping_label: args.damping.label(model),
        unit: response.unit,
        label: &response.label,
        method: response.method.to_string(),
        frequency_hz: &response.frequency_hz,
        magnitude: response.magnitude(),
        phase_deg: response.phase_deg(),
    };
    if args.json {
        write_json(out, &json)
    } else if args.csv {
        write_frf_csv(out, &json)
    } else {
        write_table(out, options, &json, &response)
    }
}

impl FrfArgs {
    /// `x` or `z`.
    fn axis_name(&self) -> &'static str {
        humanvib::response::Axis::from(self.axis).name()
    }
}

/// `frequency_hz,magnitude_UNIT,phase_deg` (the magnitude's unit: `ratio` for a
/// transmissibility, `kg` for an apparent mass, `N_s_per_m` for an impedance), then one
/// line per frequency, every number exact.
fn write_frf_csv(out: &mut dyn Write, json: &FrfJson) -> Result<(), CliError> {
    let unit = match json.unit {
        "1" => "ratio",
        "kg" => "kg",
        _ => "N_s_per_m",
    };
    write_csv(
        out,
        &format!("frequency_hz,magnitude_{unit},phase_deg"),
        &[json.frequency_hz, &json.magnitude, &json.phase_deg],
    )
}

/// A heading naming what was computed, then aligned columns.
fn write_table(
    out: &mut dyn Write,
    options: &Options,
    json: &FrfJson,
    response: &FrequencyResponse,
) -> Result<(), CliError> {
    writeln!(
        out,
        "{} of {}: {} (damping {}, {} method)",
        json.quantity, json.model, response.label, json.damping_label, json.method
    )?;
    let unit = if json.unit == "1" { "-" } else { json.unit };
    writeln!(
        out,
        "{}",
        options.bold(&format!(
            "{:>14}  {:>14}  {:>10}",
            "frequency_hz",
            format!("magnitude [{unit}]"),
            "phase_deg"
        ))
    )?;
    for i in 0..json.frequency_hz.len() {
        writeln!(
            out,
            "{:>14.4}  {:>14.6}  {:>10.2}",
            json.frequency_hz[i], json.magnitude[i], json.phase_deg[i]
        )?;
    }
    Ok(())
}
