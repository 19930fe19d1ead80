//! Finite matrices, springs that act, dampers that dissipate, and equilibrium.

use super::{Culprit, Diagnostic, Names, diag, sig};
use crate::linearize::Linearization;
use nalgebra::DMatrix;

/// Not finite at the operating point (then nothing else can be judged).
pub(super) fn non_finite(lin: &Linearization) -> Option<Diagnostic> {
    let finite = |m: &DMatrix<f64>| m.iter().all(|v| v.is_finite());
    let ok = finite(&lin.mass)
        && finite(&lin.stiffness)
        && finite(&lin.damping)
        && finite(&lin.support_mass)
        && finite(&lin.support_stiffness)
        && lin.gradient.iter().all(|v| v.is_finite());
    (!ok).then(|| {
        diag(
            Culprit::Model,
            "the model's matrices are not finite at the operating point".into(),
            "look for a division by zero or the square root of a negative number at the operating point",
        )
    })
}

/// A spring whose stretch does not change with any coordinate does nothing to the model.
pub(super) fn idle_springs(lin: &Linearization, names: &Names<'_>) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for (i, name) in names.springs.iter().enumerate() {
        let g = lin.stretch_gradients.row(i);
        if g.iter().all(|v| *v == 0.0) {
            out.push(diag(
                Culprit::Spring(i),
                format!("spring `{name}` does not depend on any coordinate at the operating point"),
                "its stretch must change when the model moves, e.g. `head.z - upper_torso.z`",
            ));
        }
    }
    out
}

/// Dissipation is never negative: C positive semi-definite.
pub(super) fn damping_gains_energy(damping: &DMatrix<f64>) -> Option<Diagnostic> {
    if damping.amax() <= 0.0 {
        return None;
    }
    let e = nalgebra::SymmetricEigen::try_new(damping.clone(), 1e-14, 10_000)?;
    let scale = e.eigenvalues.amax();
    e.eigenvalues.iter().any(|&l| l < -1e-9 * scale).then(|| {
        diag(
            Culprit::Model,
            "the damping matrix is not positive semi-definite: some motion would gain energy from the dampers".into(),
            "every damper's constant must be positive",
        )
    })
}

/// Equilibrium: what gravity does that no spring balances.
pub(super) fn unbalanced(lin: &Linearization, names: &Names<'_>) -> Vec<Diagnostic> {
    let gscale = lin
        .gravity_force
        .amax()
        .max(lin.gradient.amax())
        .max(f64::MIN_POSITIVE);
    let mut out = Vec::new();
    for i in 0..lin.mass.nrows() {
        let r = lin.gradient[i];
        if r.abs() > 1e-9 * gscale && r.abs() > 1e-12 {
            let kind = names.kinds[i];
            out.push(diag(
                Culprit::Kinematics(i),
                format!(
                    "the operating point is not an equilibrium: gravity exerts a generalized force of {} {} on `{}` that no spring balances",
                    sig(-r),
                    kind.force_unit(),
                    names.coordinates[i]
                ),
                "add a spring that carries this load, or move the operating point to where the forces balance (a pendulum hangs straight down: check the signs of its kinematics)",
            ));
        }
    }
    out
}
