//! `humanvib modes NAME [--json]`: one model's natural frequencies and mode shapes.

use std::io::Write;

use crate::args::ModesArgs;
use crate::error::CliError;
use crate::json::ModesJson;
use crate::lookup::lookup;
use crate::model_text::write_model;
use crate::output::write_json;

/// One model's text summary, or its JSON object.
pub fn run(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.name)?;
    if !args.json {
        return write_model(out, model);
    }
    let system = model.linear_system();
    let modes = system.modes().map_err(|source| CliError::Modal {
        model: model.info().name,
        source,
    })?;
    write_json(out, &ModesJson::new(&system, &modes))
}
