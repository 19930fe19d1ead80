//! `humanvib frf NAME --input SUPPORTS ...`: frequency responses under support motion.

use std::io::Write;

use clap::builder::RangedU64ValueParser;
use clap::{Args, ValueEnum};
use humanvib::response::{
    DampedSystem, Excitation, FrequencyGrid, FrequencyResponse, Input, Method,
};
use serde::Serialize;

use crate::cli::axis::AxisArg;
use crate::cli::damping::{DampingArg, parse_damping};
use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{DrivenArgs, known_models_help};
use crate::cli::quantity::QuantityArg;
use crate::cli::values::{parse_frequency_bound, parse_positive_frequency};
use crate::error::{CliError, response_error};
use crate::lookup::lookup;
use crate::options::Options;
use crate::output::{write_csv, write_json};

/// Long help of `frf --json`.
const JSON_LONG_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys:
  model         the model's name
  input         the moving supports' names (an array)
  axis          \"x\" or \"z\"
  output        the output's name (null for apparent-mass and impedance)
  quantity      transmissibility, apparent-mass or impedance
  damping       the --damping value
  unit          the unit of magnitude: 1, kg or N*s/m
  frequency_hz  the frequencies (an array)
  magnitude     |H| at each frequency
  phase_deg     arg H in degrees, in (-180, 180]; positive is a lead
Extra keys: label, method (modal or direct), damping_label (the damping
in words: the model's own dampers by name for `none`).";

/// Long help of `frf --damping`: what replaced damping couples to the supports.
const FRF_DAMPING_HELP: &str = "\
Damping: `none` (the model's own dampers only, C, Cu, Cuu as linearized; the thesis's
models have none), `rayleigh:ALPHA,BETA` (C = ALPHA M + BETA K) or `modal:ZETA` (every mode;
`modal:Z1,Z2,...` one per mode). Rayleigh and modal damping replace the model's dampers,
and act on the motion relative to the supports' quasi-static motion q_s = S u
(S = -K^+ Ku): a rigid motion of the supports is not damped, and the support coupling is
Cu = -C S, Cuu = S^T C S. The BETA K part is a damper BETA k beside every spring k, to
the supports too: Cu = BETA Ku, Cuu = BETA Kuu. So for one mass on a spring to the seat,
C = c acts as a damper c between the mass and the seat.";

/// The frequency spacing of `humanvib frf`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum GridArg {
    /// Logarithmically spaced
    Log,
    /// Equally spaced
    Linear,
}

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print one JSON object (model, input, output, quantity, frequency_hz, magnitude, phase_deg, \
axis, damping, unit) instead of the table";

/// Options of `humanvib frf`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, Some(JSON_LONG_HELP))))]
#[command(after_help = known_models_help())]
pub struct FrfArgs {
    /// The model and the supports that move it
    #[command(flatten)]
    pub driven: DrivenArgs,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// The output (e.g. `head_z`); required for transmissibility, ignored otherwise
    #[arg(long, value_name = "OUTPUT")]
    pub output: Option<String>,
    /// Lowest frequency, Hz
    #[arg(long, value_name = "F0", default_value = "0.5", allow_negative_numbers = true,
          value_parser = parse_frequency_bound)]
    pub from: f64,
    /// Highest frequency, Hz
    #[arg(long, value_name = "F1", default_value = "80", allow_negative_numbers = true,
          value_parser = parse_frequency_bound)]
    pub to: f64,
    /// Number of frequencies (2 or more)
    #[arg(long, value_name = "N", default_value = "200", allow_negative_numbers = true,
          value_parser = RangedU64ValueParser::<usize>::new().range(2..=10_000_000))]
    pub points: usize,
    /// Evaluate at exactly these frequencies, Hz (each > 0, ascending), instead of a grid
    /// from --from to --to
    #[arg(long, value_name = "F1,F2,...", value_delimiter = ',', allow_hyphen_values = true,
          value_parser = parse_positive_frequency,
          conflicts_with_all = ["from", "to", "points", "grid"])]
    pub at: Vec<f64>,
    /// Damping: `none` (the model's own dampers only; the thesis's models have none),
    /// `rayleigh:ALPHA,BETA` (C = ALPHA M + BETA K) or `modal:ZETA` (every mode)
    #[arg(long, value_name = "DAMPING", default_value = "none", value_parser = parse_damping,
          long_help = FRF_DAMPING_HELP)]
    pub damping: DampingArg,
    /// The quantity
    #[arg(long, value_enum, default_value = "transmissibility")]
    pub quantity: QuantityArg,
    /// The frequency spacing
    #[arg(long, value_enum, default_value = "log")]
    pub grid: GridArg,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
    /// Print CSV with the header `frequency_hz,magnitude_UNIT,phase_deg` (UNIT: ratio, kg or
    /// N_s_per_m) instead of the table
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
}

/// The JSON of `humanvib frf --json`. Keys are an interface: add, never rename.
#[derive(Debug, Serialize)]
struct FrfJson<'a> {
    model: String,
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
    let model = lookup(&args.driven.model.name)?;
    let model: &dyn humanvib::Model = &*model;
    let name = &*model.info().name;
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
        model: name.to_string(),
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
    if args.format.json {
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

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    /// `frf`'s options alone, as the command line parses them.
    #[derive(Debug, Parser)]
    struct Frf {
        #[command(flatten)]
        args: FrfArgs,
    }

    #[test]
    fn points_need_two() {
        let frf = |points: &str| {
            Frf::try_parse_from(["frf", "m", "--input", "seat", "--points", points])
                .map(|f| f.args.points)
        };
        assert!(frf("1").is_err());
        assert_eq!(frf("2").ok(), Some(2));
        assert_eq!(frf("10000000").ok(), Some(10_000_000));
        assert!(frf("10000001").is_err());
    }
}
