//! The text summary of one model (`humanvib summary`, `humanvib modes`): heading,
//! description, coordinates, supports and outputs, natural frequencies, the damped modes
//! of a model with dampers, and the mode-shape table.

use std::io::Write;

use humanvib::damped_modes::DampedMode;
use humanvib::modal::{ModalError, Modes};
use humanvib::{Model, ModelInfo};

use crate::error::CliError;
use crate::table::mode_table;
use crate::text::{WIDTH, fixed3, wrap_items, wrap_text};
use humanvib::damped_modes::damped_or_undamped as damped;

/// Indentation of the lines under a section title.
const INDENT: &str = "  ";

/// Writes the whole text summary of `model`. The heading and coordinates are written even
/// when the modes cannot be computed; then the error is returned.
pub fn write_model(out: &mut dyn Write, model: &dyn Model) -> Result<(), CliError> {
    let system = model.linear_system();
    let modes = system.modes();
    let dampers = damper_names(model);
    let damped_modes = match &modes {
        Ok(modes) if !dampers.is_empty() => Some((dampers, damped(&system, modes))),
        _ => None,
    };
    write_summary(out, model.info(), modes)?;
    match damped_modes {
        Some((dampers, modes)) => write_damped_modes(out, &dampers, &modes),
        None => Ok(()),
    }
}

/// The names of the model's own dampers, in its order.
pub fn damper_names(model: &dyn Model) -> Vec<String> {
    model
        .describe()
        .dampers
        .into_iter()
        .map(|d| d.name)
        .collect()
}

/// The model's own damping in words (what `--damping none` means for it): its dampers by
/// name, or that it has none.
pub fn own_damping_words(model: &dyn Model) -> String {
    let dampers = damper_names(model);
    if dampers.is_empty() {
        "none: the model has no dampers".into()
    } else {
        format!("the model's own dampers: {}", dampers.join(", "))
    }
}

/// Writes the text summary of a model described by `info` with the outcome of its modal
/// analysis.
fn write_summary(
    out: &mut dyn Write,
    info: &ModelInfo,
    modes: Result<Modes, ModalError>,
) -> Result<(), CliError> {
    write_heading(out, info)?;
    write_coordinates(out, info)?;
    write_names(out, "Supports:", &info.supports)?;
    write_names(out, "Outputs:", &info.outputs)?;
    let modes = modes.map_err(|source| CliError::Modal {
        model: info.name.to_string(),
        source,
    })?;
    write_modes(out, info, &modes)
}

/// A section of names (the supports, the outputs), wrapped; `none` when there are none.
fn write_names(
    out: &mut dyn Write,
    title: &str,
    names: &[std::borrow::Cow<'_, str>],
) -> Result<(), CliError> {
    writeln!(out)?;
    writeln!(out, "{title}")?;
    if names.is_empty() {
        writeln!(out, "{INDENT}none")?;
    }
    for line in wrap_items(names, INDENT, ", ", WIDTH) {
        writeln!(out, "{line}")?;
    }
    Ok(())
}

/// The damped modes with the model's own dampers (named): each mode's natural frequency,
/// damping ratio and damped natural frequency.
fn write_damped_modes(
    out: &mut dyn Write,
    dampers: &[String],
    modes: &[DampedMode],
) -> Result<(), CliError> {
    writeln!(out)?;
    writeln!(out, "Damped modes, with the model's own dampers:")?;
    for line in wrap_text(&format!("dampers: {}", dampers.join(", ")), INDENT, WIDTH) {
        writeln!(out, "{line}")?;
    }
    writeln!(
        out,
        "{INDENT}{:>4}  {:>12}  {:>13}  {:>11}",
        "mode", "natural (Hz)", "damping ratio", "damped (Hz)"
    )?;
    for (i, m) in modes.iter().enumerate() {
        writeln!(
            out,
            "{INDENT}{:>4}  {:>12}  {:>13}  {:>11}",
            i + 1,
            fixed3(m.natural_frequency_hz),
            fixed3(m.damping_ratio),
            fixed3(m.damped_frequency_hz)
        )?;
    }
    Ok(())
}

/// The name with the number of coordinates, underlined, then the description.
fn write_heading(out: &mut dyn Write, info: &ModelInfo) -> Result<(), CliError> {
    let heading = format!(
        "{} ({})",
        info.name,
        crate::text::count(info.dof(), "coordinate", "coordinates")
    );
    writeln!(out, "{heading}")?;
    writeln!(out, "{}", "=".repeat(heading.chars().count()))?;
    for line in wrap_text(&info.description, "", WIDTH) {
        writeln!(out, "{line}")?;
    }
    Ok(())
}

/// One line per coordinate: number, name, kind and SI unit.
fn write_coordinates(out: &mut dyn Write, info: &ModelInfo) -> Result<(), CliError> {
    writeln!(out)?;
    writeln!(out, "Coordinates:")?;
    let name_width = info.coordinates.iter().map(|c| c.len()).max().unwrap_or(0);
    let number_width = info.dof().to_string().len();
    for (i, name) in info.coordinates.iter().enumerate() {
        let (kind, unit) = kind_and_unit(info, i);
        writeln!(
            out,
            "{INDENT}{:>number_width$}  {name:<name_width$}  {kind:<6}  {unit}",
            i + 1
        )?;
    }
    Ok(())
}

/// The natural frequencies, then the table of unit-max mode shapes.
fn write_modes(out: &mut dyn Write, info: &ModelInfo, modes: &Modes) -> Result<(), CliError> {
    writeln!(out)?;
    writeln!(out, "Natural frequencies (Hz):")?;
    let frequencies: Vec<String> = modes.frequencies_hz().into_iter().map(fixed3).collect();
    for line in wrap_items(&frequencies, INDENT, "  ", WIDTH) {
        writeln!(out, "{line}")?;
    }
    writeln!(out)?;
    writeln!(
        out,
        "Mode shapes (each mode scaled so that its largest entry is +1):"
    )?;
    let labels: Vec<String> = (0..info.dof())
        .map(|i| format!("{} [{}]", info.coordinates[i], kind_and_unit(info, i).1))
        .collect();
    for line in mode_table(&labels, modes, INDENT, WIDTH) {
        writeln!(out, "{line}")?;
    }
    Ok(())
}

/// The kind (`length`, `angle`) and SI unit (`m`, `rad`) of coordinate `i`, `?` if unknown.
fn kind_and_unit(info: &ModelInfo, i: usize) -> (&'static str, &'static str) {
    info.kinds
        .get(i)
        .map_or(("?", "?"), |k| (k.as_str(), k.unit()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use humanvib::modal::solve;
    use nalgebra::DMatrix;

    #[test]
    fn a_modal_failure_keeps_the_heading_and_names_the_model() {
        let model = humanvib_models::builtin()[0];
        let info = ModelInfo {
            name: "massless".into(),
            description: "A test model\nwith no mass.".into(),
            ..model.info().clone()
        };
        let n = info.dof();
        let failed = solve(&DMatrix::zeros(n, n), &DMatrix::identity(n, n));
        let mut out = Vec::new();
        let err = write_summary(&mut out, &info, failed).expect_err("no mass");
        assert!(
            matches!(
                &err,
                CliError::Modal {
                    model,
                    ..
                } if model == "massless"
            ),
            "{err:?}"
        );
        assert_eq!(err.exit_code(), 2);
        let text = String::from_utf8(out).expect("utf-8");
        let heading = format!(
            "massless ({})\n",
            crate::text::count(n, "coordinate", "coordinates")
        );
        assert!(text.starts_with(&heading), "{text}");
        assert!(text.contains("A test model with no mass."), "{text}");
        assert!(text.contains(&*info.coordinates[0]), "{text}");
        assert!(!text.contains("Natural frequencies"), "{text}");
    }

    #[test]
    fn every_builtin_summary_fits_the_width() {
        for model in humanvib_models::builtin() {
            let mut out = Vec::new();
            write_model(&mut out, model).expect("the built-in models solve");
            let text = String::from_utf8(out).expect("utf-8");
            assert!(text.lines().all(|l| l.chars().count() <= WIDTH), "{text}");
        }
    }
}
