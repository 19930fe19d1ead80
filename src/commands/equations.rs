//! `humanvib equations NAME [--latex|--text] [--linear|--nonlinear]`: the model's T, V, D
//! and its linearized M, K, C (or M(q) and f) as expressions in its parameters.

use std::io::Write;

use humanvib::Model;
use humanvib::equations::{Form, Style, of_text};

use crate::args::EquationsArgs;
use crate::error::CliError;
use crate::lookup::{lookup_file_model, model_source};

/// Prints the equations of the model named.
pub fn run(args: &EquationsArgs, out: &mut dyn Write) -> Result<(), CliError> {
    // The model is found (and its file checked) as every command finds it.
    let model = lookup_file_model(&args.name)?;
    let (path, text) = model_source(&args.name)?;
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
    let name = model.info().name;
    let equations = of_text(&path, &text, name, form)
        .map_err(|e| CliError::Failed(format!("cannot print the equations of `{name}`: {e}")))?;
    out.write_all(equations.render(style).as_bytes())?;
    Ok(())
}
