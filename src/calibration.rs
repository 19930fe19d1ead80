//! What `sensitivity` and `fit` share: the parameters named on the command line, the
//! support motion asked for, and their errors (the quantity is `QuantityArg::quantity`, as
//! for `frf`).

use humanvib::Model;
use humanvib::model_file::FileModel;
use humanvib::response::Excitation;
use humanvib::sensitivity::{SensitivityError, parameter_indices};

use crate::cli::axis::AxisArg;
use crate::error::CliError;

/// The indices of the parameters `names` (`all` for every one), each named once.
pub fn parameters(model: &FileModel, names: &[String]) -> Result<Vec<usize>, CliError> {
    if names.len() == 1 && names[0] == "all" {
        return Ok((0..model.parameters().len()).collect());
    }
    let indices = parameter_indices(model, names).map_err(|e| CliError::Usage(e.to_string()))?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(CliError::Usage(format!("parameter `{n}` is named twice")));
        }
    }
    Ok(indices)
}

/// The support motion of `input` along `axis`, refused when no support is named.
pub fn excitation(
    model: &FileModel,
    input: &[String],
    axis: AxisArg,
) -> Result<Excitation, CliError> {
    if input.is_empty() {
        return Err(CliError::Usage(format!(
            "--input is required for a response; the supports of `{}` are: {}",
            model.info().name,
            model.info().supports.join(", ")
        )));
    }
    Ok(Excitation::new(input, axis.into()))
}

/// A sensitivity's error as the command's, naming the model (exit 2).
pub fn sensitivity_error(model: &str) -> impl Fn(SensitivityError) -> CliError {
    move |e| CliError::Failed(format!("{model}: {e}"))
}
