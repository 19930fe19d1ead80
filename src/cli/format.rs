//! `--json`: a command's output as one JSON object instead of text, declared once for every
//! command. Each command gives it the help that names its keys
//! (`#[command(mut_arg("json", json_help(...)))]`); a command with `--csv` too declares that
//! `--csv` conflicts with it.

use clap::{Arg, Args};

/// `--json`.
#[derive(Debug, Args)]
pub struct JsonFormat {
    /// Print one JSON object instead of the text
    #[arg(long)]
    pub json: bool,
}

/// Gives `--json` its help: `help` for `-h`, and `long_help` (if any, else `help`) for
/// `--help`.
pub fn json_help(help: &'static str, long_help: Option<&'static str>) -> impl FnOnce(Arg) -> Arg {
    move |arg| arg.help(help).long_help(long_help)
}
