//! The text output of `humanvib list`: one line per model.

use std::io::{self, Write};

use humanvib::ModelInfo;

use crate::text::one_line;

/// Writes one line per model: name, number of coordinates and description, in aligned
/// columns.
pub fn write_list(out: &mut dyn Write, models: &[&ModelInfo]) -> io::Result<()> {
    let name_width = models.iter().map(|m| m.name.len()).max().unwrap_or(0);
    let dof_width = models
        .iter()
        .map(|m| m.dof().to_string().len())
        .max()
        .unwrap_or(0);
    for m in models {
        writeln!(
            out,
            "{:<name_width$}  {:>dof_width$} dof  {}",
            m.name,
            m.dof(),
            one_line(m.description)
        )?;
    }
    Ok(())
}
