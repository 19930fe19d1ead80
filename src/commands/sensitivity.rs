//! `humanvib sensitivity NAME --of frequencies|QUANTITY ...`: exact derivatives of the
//! natural frequencies or of a frequency response with respect to the model's parameters.

use std::io::Write;

use clap::{Args, ValueEnum};
use humanvib::Model;
use humanvib::sensitivity::{Linearized, frequencies, response};
use serde::Serialize;

use crate::calibration::{excitation, parameters, sensitivity_error};
use crate::cli::axis::AxisArg;
use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{ModelArg, SUPPORTS, known_models_help};
use crate::cli::quantity::QuantityArg;
use crate::cli::values::parse_positive_frequency;
use crate::error::CliError;
use crate::lookup::lookup_file_model;
use crate::output::write_json;

/// What `humanvib sensitivity` differentiates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum OfArg {
    /// The natural frequencies (Hz)
    Frequencies,
    /// An output's acceleration over the support acceleration (1)
    Transmissibility,
    /// The moving supports' total force over their acceleration (kg)
    ApparentMass,
    /// The moving supports' total force over their velocity (N*s/m)
    Impedance,
}

impl OfArg {
    /// The command-line spelling, also the JSON `of`.
    pub fn name(self) -> &'static str {
        match self {
            OfArg::Frequencies => "frequencies",
            OfArg::Transmissibility => "transmissibility",
            OfArg::ApparentMass => "apparent-mass",
            OfArg::Impedance => "impedance",
        }
    }
}

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print one JSON object (model, of, params, frequency_hz, rows, values, normalized, units) \
instead of the table";

/// Options of `humanvib sensitivity`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, None)))]
#[command(after_help = known_models_help())]
pub struct SensitivityArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// What to differentiate
    #[arg(long, value_enum)]
    pub of: OfArg,
    /// The moving supports, for a response (e.g. `seat`)
    #[arg(long, value_name = SUPPORTS, value_delimiter = ',')]
    pub input: Vec<String>,
    /// The output, for the transmissibility (e.g. `head_z`)
    #[arg(long, value_name = "OUTPUT")]
    pub output: Option<String>,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// The frequencies of a response, Hz (each > 0)
    #[arg(long, value_name = "F1,F2,...", value_delimiter = ',', allow_hyphen_values = true,
          value_parser = parse_positive_frequency)]
    pub at: Vec<f64>,
    /// The parameters to differentiate by, or `all`
    #[arg(
        long,
        value_name = "P1,P2,...|all",
        value_delimiter = ',',
        default_value = "all"
    )]
    pub params: Vec<String>,
    /// Report (p / y) dy/dp instead of dy/dp (for a phase, p dy/dp in degrees)
    #[arg(long)]
    pub normalized: bool,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// What one row of `values` is.
#[derive(Debug, Serialize)]
struct Row {
    /// `frequency` (of a mode), `modulus` or `phase_deg` (of a response).
    quantity: &'static str,
    /// The mode, from 1, for a frequency.
    #[serde(skip_serializing_if = "Option::is_none")]
    mode: Option<usize>,
    /// The frequency, Hz, for a response.
    #[serde(skip_serializing_if = "Option::is_none")]
    frequency_hz: Option<f64>,
    /// The quantity's value there, in `unit`.
    value: f64,
    /// Its unit.
    unit: &'static str,
}

/// The JSON of `humanvib sensitivity --json`. Keys are an interface: add, never rename.
#[derive(Debug, Serialize)]
struct SensitivityJson {
    model: String,
    of: &'static str,
    params: Vec<String>,
    /// The parameters' values, SI.
    param_values: Vec<f64>,
    /// The parameters' SI units.
    param_units: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    frequency_hz: Option<Vec<f64>>,
    /// What each row is.
    rows: Vec<Row>,
    /// One row per quantity, one column per parameter: dy/dp in the row's unit per SI unit
    /// of the parameter, or (p / y) dy/dp when normalized (p dy/dp, degrees, for a phase).
    values: Vec<Vec<f64>>,
    normalized: bool,
}

/// Computes the derivatives and prints them as a table or JSON.
pub fn run(args: &SensitivityArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup_file_model(&args.model.name)?;
    let name = &*model.info().name;
    let params = parameters(&model, &args.params)?;
    let values: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    let err = sensitivity_error(name);
    let lin = Linearized::new(&model, &values, &params).map_err(&err)?;
    let (rows, derivatives, frequency_hz) = match args.of {
        OfArg::Frequencies => {
            let f = frequencies(&lin).map_err(&err)?;
            let rows = (0..f.frequencies_hz.len())
                .map(|i| Row {
                    quantity: "frequency",
                    mode: Some(i + 1),
                    frequency_hz: None,
                    value: f.frequencies_hz[i],
                    unit: "Hz",
                })
                .collect();
            (rows, f.derivatives, None)
        }
        of => {
            let q = match of {
                OfArg::Transmissibility => QuantityArg::Transmissibility,
                OfArg::ApparentMass => QuantityArg::ApparentMass,
                _ => QuantityArg::Impedance,
            };
            let q = q.quantity(&model, args.output.as_deref())?;
            let input = excitation(&model, &args.input, args.axis)?;
            if args.at.is_empty() {
                return Err(CliError::Usage(
                    "--at F1,F2,... (Hz) is required for a response".into(),
                ));
            }
            let r = response(&lin, &input, &q, &args.at).map_err(&err)?;
            let (dm, dp) = (r.modulus_derivatives(), r.phase_derivatives_deg());
            let (modulus, phase) = (r.modulus(), r.phase_deg());
            let unit = q.unit();
            let mut rows = Vec::new();
            let mut d = humanvib::nalgebra::DMatrix::zeros(2 * args.at.len(), params.len());
            for (i, &f) in args.at.iter().enumerate() {
                rows.push(Row {
                    quantity: "modulus",
                    mode: None,
                    frequency_hz: Some(f),
                    value: modulus[i],
                    unit,
                });
                rows.push(Row {
                    quantity: "phase_deg",
                    mode: None,
                    frequency_hz: Some(f),
                    value: phase[i],
                    unit: "deg",
                });
                d.set_row(2 * i, &dm.row(i));
                d.set_row(2 * i + 1, &dp.row(i));
            }
            (rows, d, Some(args.at.clone()))
        }
    };
    let table: Vec<Vec<f64>> = (0..rows.len())
        .map(|i| {
            (0..params.len())
                .map(|j| {
                    let d = derivatives[(i, j)];
                    match (args.normalized, rows[i].quantity) {
                        (false, _) => Ok(d),
                        (true, "phase_deg") => Ok(d * values[params[j]]),
                        (true, _) if rows[i].value == 0.0 => Err(CliError::Failed(format!(
                            "{name}: the {} is 0, so its normalized sensitivity is undefined; \
                             drop --normalized",
                            rows[i].quantity
                        ))),
                        (true, _) => Ok(d * values[params[j]] / rows[i].value),
                    }
                })
                .collect()
        })
        .collect::<Result<_, _>>()?;
    // A modulus of exactly 0 has no derivative (nor a phase): named, never printed as NaN.
    for (row, values) in rows.iter().zip(&table) {
        if let Some(j) = values.iter().position(|v| !v.is_finite()) {
            let at = row
                .frequency_hz
                .map_or(String::new(), |f| format!(" at {f} Hz"));
            return Err(CliError::Failed(format!(
                "{name}: the derivative of the {}{at} with respect to `{}` is not finite \
                 (the {} is {})",
                row.quantity, lin.names[j], row.quantity, row.value
            )));
        }
    }
    let json = SensitivityJson {
        model: name.to_string(),
        of: args.of.name(),
        params: lin.names.clone(),
        param_values: params.iter().map(|&j| values[j]).collect(),
        param_units: params
            .iter()
            .map(|&j| model.parameters()[j].unit.clone())
            .collect(),
        frequency_hz,
        rows,
        values: table,
        normalized: args.normalized,
    };
    if args.format.json {
        write_json(out, &json)
    } else {
        write_table(out, &json)
    }
}

/// One line per row, one column per parameter.
fn write_table(out: &mut dyn Write, json: &SensitivityJson) -> Result<(), CliError> {
    let what = if json.normalized {
        "(p / y) dy/dp (phase: p dy/dp, deg)"
    } else {
        "dy/dp, per SI unit of p"
    };
    writeln!(out, "{}: sensitivity of {}, {what}", json.model, json.of)?;
    write!(out, "{:<24}", "")?;
    for (p, u) in json.params.iter().zip(&json.param_units) {
        write!(out, " {:>14}", format!("{p} [{u}]"))?;
    }
    writeln!(out)?;
    for (row, values) in json.rows.iter().zip(&json.values) {
        let label = match (row.mode, row.frequency_hz) {
            (Some(m), _) => format!("f{m} = {:.4} Hz", row.value),
            (None, Some(f)) => format!("{} @ {f} Hz", row.quantity),
            _ => row.quantity.to_string(),
        };
        write!(out, "{label:<24}")?;
        for v in values {
            write!(out, " {v:>14.6e}")?;
        }
        writeln!(out)?;
    }
    Ok(())
}
