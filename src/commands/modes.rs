//! `humanvib modes NAME [--json]`: one model's natural frequencies and mode shapes.

use std::io::Write;

use clap::Args;
use humanvib::LinearSystem;
use humanvib::modal::Modes;
use serde::Serialize;

use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{ModelArg, known_models_help};
use crate::error::CliError;
use crate::json::{ByName, equilibrium, row_major, spring_force_units, spring_forces};
use crate::lookup::lookup;
use crate::model_text::write_model;
use crate::output::write_json;
use crate::text::reflowed;
use humanvib::damped_modes::damped_or_undamped as damped;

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
#[command(after_help = known_models_help())]
pub struct ModesArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// One model's matrices and modes (`humanvib modes NAME --json`).
#[derive(Debug, Serialize)]
struct ModesJson {
    /// The model's name.
    model: String,
    /// What the model is (paragraphs separated by a blank line).
    description: String,
    /// Coordinate names, in matrix order.
    coordinates: Vec<String>,
    /// `length` or `angle`, per coordinate.
    coordinate_kinds: Vec<&'static str>,
    /// SI unit (`m` or `rad`), per coordinate.
    coordinate_units: Vec<&'static str>,
    /// The static equilibrium the matrices are taken at: coordinate -> value, in
    /// `coordinate_units`.
    equilibrium: ByName<f64>,
    /// Each spring's static force `k s` there, positive in tension: spring -> value, in N
    /// (N*m for a torsional spring, see `spring_force_units`).
    spring_forces_n: ByName<f64>,
    /// Each spring's force unit: spring -> `N` or `N*m`.
    spring_force_units: ByName<&'static str>,
    /// Natural frequencies in Hz, ascending.
    frequencies_hz: Vec<f64>,
    /// Each mode's damping ratio with the model's own dampers (0 without dampers), entry i
    /// that of undamped mode i (`humanvib::damped_modes`, which says how a state eigenvalue
    /// is given to an undamped mode); above 1 for an overdamped mode.
    damping_ratios: Vec<f64>,
    /// Each mode's damped natural frequency, Hz (the natural frequencies without dampers),
    /// 0 for an overdamped mode.
    damped_frequencies_hz: Vec<f64>,
    /// Each mode's decay rates, 1/s: one (`zeta w`) for an underdamped mode, two (the
    /// slower first) for an overdamped one; `[0]` without dampers.
    decay_rates_per_s: Vec<Vec<f64>>,
    /// Output names.
    outputs: Vec<String>,
    /// Support names.
    supports: Vec<String>,
    /// Mass matrix, row-major, SI.
    mass: Vec<Vec<f64>>,
    /// Stiffness matrix, row-major, SI.
    stiffness: Vec<Vec<f64>>,
    /// One unit-max shape per mode (largest entry exactly +1), in frequency order.
    mode_shapes: Vec<Vec<f64>>,
    /// The same modes mass-normalized (`φᵀ M φ = 1`).
    mass_normalized_shapes: Vec<Vec<f64>>,
    /// Relative residual of each mode.
    residuals: Vec<f64>,
}

impl ModesJson {
    /// Collects the JSON object of a model from its system and modes.
    fn new(system: &LinearSystem, modes: &Modes) -> Self {
        let info = &system.info;
        let damped = damped(system, modes);
        ModesJson {
            model: info.name.to_string(),
            description: reflowed(&info.description),
            coordinates: crate::json::strings(&info.coordinates),
            coordinate_kinds: info.kinds.iter().map(|k| k.as_str()).collect(),
            coordinate_units: info.kinds.iter().map(|k| k.unit()).collect(),
            equilibrium: equilibrium(info),
            spring_forces_n: spring_forces(info),
            spring_force_units: spring_force_units(info),
            frequencies_hz: modes.frequencies_hz(),
            damping_ratios: damped.iter().map(|m| m.damping_ratio).collect(),
            damped_frequencies_hz: damped.iter().map(|m| m.damped_frequency_hz).collect(),
            decay_rates_per_s: damped.iter().map(|m| m.decay_rates_per_s.clone()).collect(),
            outputs: crate::json::strings(&info.outputs),
            supports: crate::json::strings(&info.supports),
            mass: row_major(&system.mass),
            stiffness: row_major(&system.stiffness),
            mode_shapes: modes
                .modes
                .iter()
                .map(|m| m.unit_shape.iter().copied().collect())
                .collect(),
            mass_normalized_shapes: modes
                .modes
                .iter()
                .map(|m| m.shape.iter().copied().collect())
                .collect(),
            residuals: modes.modes.iter().map(|m| m.residual).collect(),
        }
    }
}

/// One model's text summary, or its JSON object.
pub fn run(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.model.name)?;
    let model: &dyn humanvib::Model = &*model;
    if !args.format.json {
        return write_model(out, model);
    }
    let system = model.linear_system();
    let modes = system.modes().map_err(|source| CliError::Modal {
        model: model.info().name.to_string(),
        source,
    })?;
    write_json(out, &ModesJson::new(&system, &modes))
}
