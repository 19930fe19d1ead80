//! Stability and free modes, from the generalized eigenvalues of (K, M).

use super::{Culprit, Diagnostic, Names, diag, dominant, list, sig};
use crate::linearize::Linearization;
use nalgebra::DMatrix;

/// The modes with negative stiffness (an unstable equilibrium), and, unless the model
/// allows them, those with zero stiffness (free modes); `l` is the Cholesky factor of M.
pub(super) fn unstable_or_free(
    lin: &Linearization,
    l: &DMatrix<f64>,
    names: &Names<'_>,
) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let Some(a) = l
        .solve_lower_triangular(&lin.stiffness)
        .and_then(|x| l.solve_lower_triangular(&x.transpose()))
    else {
        return out;
    };
    let mut a = a;
    crate::linalg::symmetrize(&mut a);
    // The usual case, every eigenvalue far above the thresholds below (1e-6 of the largest
    // against 1e-9), is shown by the eigenvalues alone, without the modes' vectors.
    if a.iter().all(|x| x.is_finite()) {
        let values = a.symmetric_eigenvalues();
        let scale = values.amax().max(f64::MIN_POSITIVE);
        if values.iter().all(|&lambda| lambda > 1e-6 * scale) {
            return out;
        }
    }
    let Some(eig) = nalgebra::SymmetricEigen::try_new(a, 1e-14, 10_000) else {
        out.push(diag(
            Culprit::Model,
            "the eigenvalue iteration did not converge while checking stability".into(),
            "",
        ));
        return out;
    };
    let scale = eig.eigenvalues.amax().max(f64::MIN_POSITIVE);
    let lt = l.transpose();
    let mut free: Vec<usize> = Vec::new();
    let mut weakest_free = 0.0f64;
    for (k, &lambda) in eig.eigenvalues.iter().enumerate() {
        let y = eig.eigenvectors.column(k).into_owned();
        let phi = lt.solve_upper_triangular(&y).unwrap_or(y);
        if lambda < -1e-9 * scale {
            out.push(unstable(lin, &dominant(&phi, &lin.mass), lambda, names));
        } else if lambda.abs() <= 1e-9 * scale && !names.allow_free_modes {
            weakest_free = weakest_free.max(lambda.abs());
            for i in dominant(&phi, &lin.mass) {
                if !free.contains(&i) {
                    free.push(i);
                }
            }
        }
    }
    if free.is_empty() {
        return out;
    }
    // Rounding leaves about 1e-13 of the stiffest mode in a truly free one; more than that
    // is a spring, only too weak to tell from none.
    if weakest_free > 1e-12 * scale {
        out.push(diag(
            Culprit::Coordinate(free[0]),
            format!(
                "the model has a nearly free mode: {} is held only by omega^2 = {} rad^2/s^2, below 1e-9 of its stiffest mode's {} rad^2/s^2, too weak to tell from a free mode",
                list(&free, names),
                sig(weakest_free),
                sig(scale)
            ),
            "stiffen the weak spring or soften the stiffest ones (their modes must be within a factor 1e9), or write `allow free_modes;` if the model is meant to float",
        ));
    } else {
        out.push(diag(
            Culprit::Coordinate(free[0]),
            format!(
                "the model has a free (zero-stiffness) mode: {} can move without any spring resisting",
                list(&free, names)
            ),
            "add a spring that holds them, or write `allow free_modes;` if the model is meant to float",
        ));
    }
    out
}

/// A mode of eigenvalue `lambda < 0` in the coordinates `dom`, naming those of them that
/// have a negative stiffness of their own.
fn unstable(lin: &Linearization, dom: &[usize], lambda: f64, names: &Names<'_>) -> Diagnostic {
    let negs: Vec<String> = dom
        .iter()
        .filter(|&&i| lin.stiffness[(i, i)] < 0.0)
        .map(|&i| {
            format!(
                "`{}` has stiffness {} {}",
                names.coordinates[i],
                sig(lin.stiffness[(i, i)]),
                names.kinds[i].stiffness_unit()
            )
        })
        .collect();
    let detail = if negs.is_empty() {
        String::new()
    } else {
        format!("; {}", negs.join(", "))
    };
    let hang = "a pendulum meant to hang rests below its pin (`centre (0 m, -l/2)`)";
    // An angle with negative stiffness of its own: standing on a torsional spring needs at
    // least that much more on it (K's diagonal must be positive; for a single pendulum this
    // is exactly the weight's m g l less the spring it has).
    let stand = dom
        .iter()
        .find(|&&i| lin.stiffness[(i, i)] < 0.0 && names.kinds[i] == crate::CoordinateKind::Angle)
        .map(|&i| {
            format!(
                "; one meant to stand on a torsional spring needs at least {} N*m/rad more on `{}` (its weight's m g l less the springs it has)",
                sig(-lin.stiffness[(i, i)]),
                names.coordinates[i]
            )
        })
        .unwrap_or_default();
    diag(
        dom.first()
            .map_or(Culprit::Model, |&i| Culprit::Kinematics(i)),
        format!(
            "the operating point is an unstable equilibrium: a mode in {} has negative stiffness (omega^2 = {} rad^2/s^2){detail}",
            list(dom, names),
            sig(lambda)
        ),
        &format!("{hang}{stand}"),
    )
}
