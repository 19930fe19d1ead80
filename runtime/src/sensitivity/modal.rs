//! Derivatives of the natural frequencies and mode shapes.

use super::{Linearized, SensitivityError};
use nalgebra::{DMatrix, DVector};

/// The natural frequencies and mode shapes with their derivatives.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FrequencySensitivity {
    /// The natural frequencies, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// `df_i / dp_j`, Hz per SI unit of the parameter (one row per mode, one column per
    /// parameter).
    pub derivatives: DMatrix<f64>,
    /// The mass-normalized mode shapes (one column per mode).
    pub shapes: DMatrix<f64>,
    /// `dφ_i / dp_j` of the mass-normalized shapes: one matrix per parameter, one column
    /// per mode.
    pub shape_derivatives: Vec<DMatrix<f64>>,
}

/// The natural frequencies of `lin` and their derivatives with respect to its parameters.
///
/// Errors: the modes cannot be computed, or two frequencies coincide (to 1e-9 relative),
/// where neither has a derivative.
pub fn frequencies(lin: &Linearized) -> Result<FrequencySensitivity, SensitivityError> {
    let modes = lin.system.modes()?;
    let n = modes.len();
    let f: Vec<f64> = modes.frequencies_hz();
    for i in 1..n {
        if (f[i] - f[i - 1]).abs() <= 1e-9 * f[i].abs() {
            return Err(SensitivityError::RepeatedFrequency {
                first: i,
                second: i + 1,
                frequency_hz: f[i],
            });
        }
    }
    let shapes = DMatrix::from_columns(
        &modes
            .modes
            .iter()
            .map(|m| m.shape.clone())
            .collect::<Vec<DVector<f64>>>(),
    );
    let lambda: Vec<f64> = modes.modes.iter().map(|m| m.eigenvalue).collect();
    let p = lin.params.len();
    let mut derivatives = DMatrix::zeros(n, p);
    let mut shape_derivatives = Vec::with_capacity(p);
    for (j, d) in lin.derivatives.iter().enumerate() {
        let mut ds = DMatrix::zeros(n, n);
        for i in 0..n {
            let phi = shapes.column(i);
            let a = &d.stiffness - &d.mass * lambda[i];
            let a_phi = &a * phi;
            let dlambda = phi.dot(&a_phi);
            derivatives[(i, j)] = if f[i] > 0.0 {
                dlambda / (8.0 * std::f64::consts::PI.powi(2) * f[i])
            } else {
                0.0
            };
            let mut dphi = phi * (-0.5 * phi.dot(&(&d.mass * phi)));
            for k in (0..n).filter(|&k| k != i) {
                let phik = shapes.column(k);
                dphi += phik * (phik.dot(&a_phi) / (lambda[i] - lambda[k]));
            }
            ds.set_column(i, &dphi);
        }
        shape_derivatives.push(ds);
    }
    Ok(FrequencySensitivity {
        frequencies_hz: f,
        derivatives,
        shapes,
        shape_derivatives,
    })
}
