//! `humanvib summary`: the text summary of every built-in model.

use std::io::Write;

use crate::error::CliError;
use crate::model_text::write_model;

/// Every built-in model's text summary, separated by empty lines. A model whose modes fail
/// does not stop the others; the failures are returned together at the end.
pub fn run(out: &mut dyn Write) -> Result<(), CliError> {
    let mut failures = Vec::new();
    for (i, model) in humanvib_models::builtin().into_iter().enumerate() {
        if i > 0 {
            writeln!(out)?;
        }
        match write_model(out, model) {
            Ok(()) => {}
            Err(e @ CliError::Modal { .. }) => failures.push(e),
            Err(e) => return Err(e),
        }
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::Several(failures))
    }
}
