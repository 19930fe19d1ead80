//! `humanvib equations NAME [--latex|--text] [--linear|--nonlinear]`: the model's T, V, D
//! and its linearized M, K, C (or M(q) and f) as expressions in its parameters.

use std::io::Write;

use clap::Args;
use humanvib::Model;
use humanvib::equations::{Form, Style, of_text};

use crate::cli::model::{ModelArg, known_models_help};
use crate::error::CliError;
use crate::lookup::{lookup_file_model, model_source};

/// Options of `humanvib equations`.
#[derive(Debug, Args)]
#[command(after_help = known_models_help())]
pub struct EquationsArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// Print a LaTeX fragment (amsmath's align*) instead of text
    #[arg(long, conflicts_with = "text")]
    pub latex: bool,
    /// Print text: one `NAME = EXPRESSION` line each, under `#` comments (the default)
    #[arg(long)]
    pub text: bool,
    /// Print M, K and C linearized at the operating point (the default)
    #[arg(long, conflicts_with = "nonlinear")]
    pub linear: bool,
    /// Print the nonlinear M(q) and f of M(q) q'' = f(q, q', u, u', u'') instead (models of
    /// at most 12 coordinates)
    #[arg(long)]
    pub nonlinear: bool,
}

/// Prints the equations of the model named.
pub fn run(args: &EquationsArgs, out: &mut dyn Write) -> Result<(), CliError> {
    // The model is found (and its file checked) as every command finds it.
    let model = lookup_file_model(&args.model.name)?;
    let (path, text) = model_source(&args.model.name)?;
    let form = if args.nonlinear {
        Form::Nonlinear
    } else {
        Form::Linear
    };
    let style = if args.latex {
        Style::Latex
    } else {
        Style::Text
    };
    let name = &*model.info().name;
    let equations = of_text(&path, &text, name, form)
        .map_err(|e| CliError::Failed(format!("cannot print the equations of `{name}`: {e}")))?;
    out.write_all(equations.render(style).as_bytes())?;
    Ok(())
}
