//! Finite matrices, springs that act, dampers that dissipate, and equilibrium.

use super::{Culprit, Diagnostic, Names, diag, sig};
use crate::equilibrium::{CLAIM_TOLERANCE, SettleError, unbalanced_forces};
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

/// A spring whose stretch sits on a kink of its law (an edge of its clearance, a contact at
/// its edge): its stiffness jumps there, so the model has no tangent stiffness to linearize.
pub(super) fn on_kinks(lin: &Linearization, names: &Names<'_>) -> Vec<Diagnostic> {
    lin.spring_kinks
        .iter()
        .map(|&(i, edge)| {
            diag(
                Culprit::Spring(i),
                format!(
                    "spring `{}` is on a kink of its law at the operating point (its stretch is {}, where its stiffness jumps), so the model has no linearization there",
                    names.springs[i],
                    sig(edge)
                ),
                "move the operating point off the edge: a load, a preload in the stretch, or another clearance",
            )
        })
        .collect()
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

/// Equilibrium: a generalized force left unbalanced at a declared operating point, beyond
/// [`CLAIM_TOLERANCE`] of the coordinate's force scale.
pub(super) fn unbalanced(lin: &Linearization, names: &Names<'_>) -> Vec<Diagnostic> {
    unbalanced_forces(&lin.gradient, &lin.force_scale, CLAIM_TOLERANCE)
        .into_iter()
        .map(|(i, force, _)| {
            diag(
                Culprit::Kinematics(i),
                format!(
                    "the operating point is not an equilibrium of the potential as written: an unbalanced generalized force of {} {} acts on `{}`",
                    sig(force),
                    names.kinds[i].force_unit(),
                    names.coordinates[i]
                ),
                SETTLE_HELP,
            )
        })
        .collect()
}

const SETTLE_HELP: &str = "write `operating_point settle { ... }` to let the engine find the equilibrium from there, give the springs the natural lengths that carry the load there (`body.z - seat.z - 0.3 m`), or add a spring that carries it (a pendulum hangs straight down: check the signs of its kinematics)";

/// Why no equilibrium was found from the declared configuration.
pub fn settle_failure(e: &SettleError, names: &Names<'_>) -> Diagnostic {
    match e {
        SettleError::Unbalanced {
            coordinate,
            force,
            iterations,
            ..
        } => diag(
            Culprit::Kinematics(*coordinate),
            format!(
                "no static equilibrium found from the declared configuration: after {}, an unbalanced generalized force of {} {} still acts on `{}`",
                newton_steps(*iterations),
                sig(*force),
                names.kinds[*coordinate].force_unit(),
                names.coordinates[*coordinate]
            ),
            "add a spring that holds it, or start the search nearer the equilibrium it should find (`operating_point settle { ... }`; a pendulum hangs straight down: check the signs of its kinematics)",
        ),
        SettleError::NotFinite { iterations: 0 } => diag(
            Culprit::Model,
            "the model's potential is not finite in its declared configuration".into(),
            "look for a division by zero or the square root of a negative number there",
        ),
        SettleError::NotFinite { iterations } => diag(
            Culprit::Model,
            format!(
                "no static equilibrium found from the declared configuration: the potential is not finite after {}",
                newton_steps(*iterations)
            ),
            "look for a division by zero or the square root of a negative number on the way, or start the search nearer the equilibrium (`operating_point settle { ... }`)",
        ),
    }
}

fn newton_steps(n: usize) -> String {
    if n == 1 {
        "1 Newton step".into()
    } else {
        format!("{n} Newton steps")
    }
}
