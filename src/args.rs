//! The command line: subcommands and their options (clap derive).

use clap::{Args, Parser, Subcommand};

/// Long description shown by `humanvib --help`.
const LONG_ABOUT: &str = "\
Natural frequencies, mode shapes and matrices of human-body vibration models.

Without a subcommand, humanvib prints the summary of every built-in model (the same as \
`humanvib summary`).";

/// Long help of `modes --json`: the JSON interface, key by key.
const MODES_JSON_HELP: &str = "\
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
Extra keys: description; coordinate_kinds (\"length\" or
\"angle\"); coordinate_units (\"m\" or \"rad\");
mass_normalized_shapes (the modes scaled so that phi^T M phi = 1);
residuals (each mode's relative residual).
SI units: kg, kg*m, kg*m^2 in M; N/m, N/rad, N*m/rad in K.";

/// Natural frequencies, mode shapes and matrices of human-body vibration models.
#[derive(Debug, Parser)]
#[command(name = "humanvib", version, long_about = LONG_ABOUT)]
pub struct Cli {
    /// The subcommand; `None` runs the default, see [`Cli::command_or_default`].
    #[command(subcommand)]
    pub command: Option<Command>,
}

impl Cli {
    /// The subcommand to run: the one given, else the default.
    pub fn command_or_default(self) -> Command {
        self.command.unwrap_or_else(default_command)
    }
}

/// What `humanvib` does without a subcommand. The one place that decides it.
pub fn default_command() -> Command {
    Command::Summary
}

/// A subcommand of `humanvib`.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Every built-in model: coordinates, natural frequencies and mode shapes (the default)
    ///
    /// For each built-in model: its name and description, its coordinates (name, kind, SI
    /// unit), its natural frequencies in Hz and its mode shapes as a table (rows are
    /// coordinates, columns are modes; each mode scaled so that its largest entry is +1).
    Summary,
    /// One model's coordinates, natural frequencies and mode shapes, as a table or as JSON
    #[command(after_help = known_models_help())]
    Modes(ModesArgs),
    /// The built-in models: name, number of coordinates and description, one per line
    List(ListArgs),
}

/// Options of `humanvib modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// The model's name (`humanvib list` shows them)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// Print one JSON object (model, coordinates, frequencies_hz, mass, stiffness,
    /// mode_shapes as unit-max shapes) instead of the table
    #[arg(long, long_help = MODES_JSON_HELP)]
    pub json: bool,
}

/// Options of `humanvib list`.
#[derive(Debug, Args)]
pub struct ListArgs {
    /// Print a JSON array of objects with keys name, dof (number of coordinates),
    /// coordinates (names, in matrix order) and description, instead of lines
    #[arg(long)]
    pub json: bool,
}

/// The help line naming the built-in models.
fn known_models_help() -> String {
    format!("Built-in models: {}", humanvib_models::names().join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn no_subcommand_means_summary() {
        let cli = Cli::try_parse_from(["humanvib"]).expect("no arguments parse");
        assert!(matches!(cli.command_or_default(), Command::Summary));
    }
}
