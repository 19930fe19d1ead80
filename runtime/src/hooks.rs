//! The functions generated code calls (through `humanvib::__private`, not part of the public
//! API): the linear system from the emitted constants, the parameters' check, the checked
//! run-time linearization, and the specialized mass and stiffness, checked.

use crate::model_info::ModelInfo;
use crate::system::{LinearSystem, MassStiffness, ModelError, linearize_checked_at, quick_checks};
use humanvib_core::checks;
use humanvib_core::{Energies, MassStiffnessParts, Matrices};
use nalgebra::DMatrix;
use std::sync::Arc;

/// Builds a system from column-major slices (as generated constants hold them), in the
/// order M, K, C, Mu, Ku, Cu, Muu, Kuu, Cuu; called by generated code.
#[doc(hidden)]
pub fn linear_system_from_constants(
    info: &ModelInfo,
    blocks: [&[f64]; 9],
    output_coordinates: &[f64],
    output_supports: &[f64],
) -> LinearSystem {
    let no = info.outputs.len();
    let n = info.dof();
    let s = info.support_vars();
    let m = |r: usize, c: usize, v: &[f64]| DMatrix::from_column_slice(r, c, v);
    LinearSystem {
        info: Arc::new(info.clone()),
        matrices: Matrices {
            mass: m(n, n, blocks[0]),
            stiffness: m(n, n, blocks[1]),
            damping: m(n, n, blocks[2]),
            support_mass: m(n, s, blocks[3]),
            support_stiffness: m(n, s, blocks[4]),
            support_damping: m(n, s, blocks[5]),
            support_mass_uu: m(s, s, blocks[6]),
            support_stiffness_uu: m(s, s, blocks[7]),
            support_damping_uu: m(s, s, blocks[8]),
            output_coordinates: m(no, n, output_coordinates),
            output_supports: m(no, s, output_supports),
        },
    }
}

/// Checks parameter values before a run-time linearization; called by generated code.
#[doc(hidden)]
pub fn check_parameters(info: &ModelInfo, values: &[(&str, f64, bool)]) -> Result<(), ModelError> {
    let diagnostics = checks::check_parameters(values);
    if diagnostics.is_empty() {
        Ok(())
    } else {
        Err(ModelError {
            model: info.name.to_string(),
            diagnostics,
        })
    }
}

/// Linearizes generated energies and checks them; called by generated code.
#[doc(hidden)]
pub fn linearize_checked<E: Energies>(
    energies: &E,
    info: &ModelInfo,
) -> Result<LinearSystem, ModelError> {
    linearize_checked_at(energies, &Arc::new(info.clone())).map(|(system, _)| system)
}

/// Mass and stiffness from their specialized parts, checked; called by generated code.
/// `full` is the model's full `linearize()`, run when a cheap check cannot decide.
#[doc(hidden)]
pub fn mass_stiffness_checked(
    info: &ModelInfo,
    parts: MassStiffnessParts,
    full: impl FnOnce() -> Result<LinearSystem, ModelError>,
) -> Result<MassStiffness, ModelError> {
    let lin = humanvib_core::assemble_mass_stiffness(parts);
    if !lin.exact {
        return full().map(|sys| MassStiffness::from(&sys));
    }
    match quick_checks(&lin, info) {
        Some(eigenvalues) => Ok(MassStiffness {
            info: Arc::new(info.clone()),
            mass: lin.mass,
            stiffness: lin.stiffness,
            eigenvalues,
        }),
        None => full().map(|sys| MassStiffness::from(&sys)),
    }
}
