//! `humanvib modes NAME [--json]`: one model's natural frequencies and mode shapes.

use std::io::Write;

use clap::Args;

use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::ModelArg;
use crate::error::CliError;
use crate::json::ModesJson;
use crate::lookup::lookup;
use crate::model_text::write_model;
use crate::output::write_json;

/// Long help of `modes --json`: the JSON interface, key by key.
const JSON_LONG_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys:
  model           the model's name
  coordinates     coordinate names, in matrix order
  frequencies_hz  natural frequencies in Hz, ascending
  mass            mass matrix, an array of rows (SI units)
  stiffness       stiffness matrix, an array of rows (SI units)
  mode_shapes     one array per mode, in the order of
                  frequencies_hz, entries in coordinate order;
                  unit-max shapes: each mode scaled so that its
                  entry of largest magnitude is exactly +1
  equilibrium     the static equilibrium the matrices are taken
                  at: coordinate -> value, in coordinate_units
  spring_forces_n each spring's static force k s there, positive
                  in tension: spring -> value, N (N*m for a
                  torsional spring, see spring_force_units)
  damping_ratios  each mode's damping ratio with the model's own
                  dampers (0 without dampers), entry i that of
                  mode i of frequencies_hz; above 1 when overdamped
  damped_frequencies_hz
                  each mode's damped natural frequency, Hz (0 for
                  an overdamped mode)
  decay_rates_per_s
                  each mode's decay rates, 1/s: [zeta w] for an
                  underdamped mode, [slow, fast] (its two real
                  rates) for an overdamped one
  outputs, supports
                  the model's output and support names
Extra keys: description; coordinate_kinds (\"length\" or
\"angle\"); coordinate_units (\"m\" or \"rad\");
spring_force_units (spring -> \"N\" or \"N*m\");
mass_normalized_shapes (the modes scaled so that phi^T M phi = 1);
residuals (each mode's relative residual).
SI units: kg, kg*m, kg*m^2 in M; N/m, N/rad, N*m/rad in K.";

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print one JSON object (model, coordinates, frequencies_hz, mass, stiffness, mode_shapes as \
unit-max shapes) instead of the table";

/// Options of `humanvib modes`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, Some(JSON_LONG_HELP))))]
pub struct ModesArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// One model's text summary, or its JSON object.
pub fn run(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.model.name)?;
    if !args.format.json {
        return write_model(out, model);
    }
    let system = model.linear_system();
    let modes = system.modes().map_err(|source| CliError::Modal {
        model: model.info().name,
        source,
    })?;
    write_json(out, &ModesJson::new(&system, &modes))
}
