//! The model a command works on (`NAME`), and the supports that move it (`--input`).

use clap::Args;

/// The value name of an `--input` of supports.
pub const SUPPORTS: &str = "SUPPORT[,SUPPORT...]";

/// `NAME`: the model a command works on.
#[derive(Debug, Args)]
pub struct ModelArg {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
}

/// The model and its moving supports: the first arguments of `frf` and `time`.
#[derive(Debug, Args)]
pub struct DrivenArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// The moving supports, moving together (e.g. `seat` or `seat,floor`)
    #[arg(long, value_name = SUPPORTS, value_delimiter = ',', required = true)]
    pub input: Vec<String>,
}

/// The help line naming the built-in models, after the options of a command that takes a
/// model.
pub fn known_models_help() -> String {
    format!("Built-in models: {}", humanvib_models::names().join(", "))
}
