//! The damped natural modes of a model with dampers: the eigenvalues of its state matrix
//! `[[0, I], [-M^-1 K, -M^-1 C]]`, each mode's pair `-zeta w +- i w sqrt(1 - zeta^2)`. Works
//! for damping of any kind, classical or not.

use crate::LinearSystem;
use nalgebra::DMatrix;

/// One damped mode: its undamped-equivalent natural frequency, damping ratio and damped
/// natural frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampedMode {
    /// `w / 2 pi`, Hz: the modulus of the mode's eigenvalue.
    pub natural_frequency_hz: f64,
    /// `zeta = -Re(lambda) / |lambda|` (1 or more for an overdamped mode).
    pub damping_ratio: f64,
    /// `Im(lambda) / 2 pi`, Hz: `w sqrt(1 - zeta^2)`, 0 for an overdamped mode.
    pub damped_frequency_hz: f64,
}

/// The damped modes of `system` (its own dampers, `C`), ascending by natural frequency, or
/// `None` when M is singular or the eigenvalue iteration does not converge.
///
/// ```
/// use humanvib::{human_model, Model};
/// use humanvib::damped_modes::damped_modes;
///
/// human_model! {
///     /// A mass on a spring and a damper: zeta = c / (2 sqrt(k m)) = 0.1.
///     pub model Damped {
///         parameters { m = 4 kg; k = 400 N/m; c = 8 N*s/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { b: point(m) at (0 m, z); }
///         springs { k: b.z - floor.z; }
///         dampers { c: b.z - floor.z; }
///     }
/// }
///
/// let modes = damped_modes(&Damped.linear_system()).unwrap();
/// let fn_hz = 10.0 / std::f64::consts::TAU;
/// assert!((modes[0].natural_frequency_hz - fn_hz).abs() < 1e-12);
/// assert!((modes[0].damping_ratio - 0.1).abs() < 1e-12);
/// assert!((modes[0].damped_frequency_hz - fn_hz * 0.99f64.sqrt()).abs() < 1e-12);
/// ```
pub fn damped_modes(system: &LinearSystem) -> Option<Vec<DampedMode>> {
    let n = system.mass.nrows();
    let inv = system.mass.clone().cholesky()?.inverse();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n))
        .copy_from(&(-&inv * &system.stiffness));
    a.view_mut((n, n), (n, n))
        .copy_from(&(-&inv * &system.damping));
    let lambdas = nalgebra::Schur::try_new(a, 1e-14, 100_000)?.complex_eigenvalues();
    let tau = std::f64::consts::TAU;
    let scale = lambdas.iter().fold(0.0f64, |m, l| m.max(l.norm()));
    let mut modes = Vec::with_capacity(n);
    // One of each conjugate pair (the upper half plane)...
    for l in lambdas.iter().filter(|l| l.im > 1e-12 * scale) {
        modes.push(DampedMode {
            natural_frequency_hz: l.norm() / tau,
            damping_ratio: -l.re / l.norm(),
            damped_frequency_hz: l.im / tau,
        });
    }
    // ... and the real ones in pairs, nearest first: an overdamped (or free) mode has two,
    // r1 r2 = w^2 and r1 + r2 = -2 zeta w.
    let mut real: Vec<f64> = lambdas
        .iter()
        .filter(|l| l.im.abs() <= 1e-12 * scale)
        .map(|l| l.re)
        .collect();
    real.sort_by(|a, b| b.total_cmp(a));
    for pair in real.chunks(2) {
        let (r1, r2) = (pair[0], pair.get(1).copied().unwrap_or(0.0));
        let w = (r1 * r2).abs().sqrt();
        modes.push(DampedMode {
            natural_frequency_hz: w / tau,
            damping_ratio: if w > 0.0 { -(r1 + r2) / (2.0 * w) } else { 0.0 },
            damped_frequency_hz: 0.0,
        });
    }
    modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    modes.truncate(n);
    Some(modes)
}
