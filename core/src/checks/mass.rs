//! The mass matrix: symmetric positive definite.

use super::{Culprit, Diagnostic, Names, diag, dominant, list};
use nalgebra::DMatrix;

/// Pushes what makes `mass` not positive definite onto `out` (a coordinate without inertia,
/// or a combination of coordinates that moves no mass); returns its Cholesky factor `L`
/// if it is positive definite.
pub(super) fn positive_definite(
    mass: &DMatrix<f64>,
    names: &Names<'_>,
    out: &mut Vec<Diagnostic>,
) -> Option<DMatrix<f64>> {
    let n = mass.nrows();
    let mass_scale = mass.amax().max(f64::MIN_POSITIVE);
    let mut inertia_ok = true;
    for i in 0..n {
        if mass[(i, i)] <= 1e-12 * mass_scale {
            inertia_ok = false;
            out.push(diag(
                Culprit::Coordinate(i),
                format!(
                    "coordinate `{}` has no inertia: no body moves when it changes, so the mass matrix is singular",
                    names.coordinates[i]
                ),
                "place a body with it (`at (..., ...)`) or let it drive a joint that carries a body",
            ));
        }
    }
    // Positive definite to a relative tolerance: a Cholesky that succeeds on a matrix that
    // is singular but for rounding would hide a combination of coordinates without mass.
    let mass_eig = nalgebra::SymmetricEigen::try_new(mass.clone(), 1e-14, 10_000);
    let min_eig = mass_eig.as_ref().and_then(|e| {
        e.eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, v)| (k, *v))
    });
    let singular = match min_eig {
        Some((_, v)) => v <= 1e-10 * mass_scale,
        None => true,
    };
    let factor = if singular {
        None
    } else {
        nalgebra::Cholesky::new(mass.clone()).map(|c| c.l())
    };
    if inertia_ok && factor.is_none() {
        let dom = match (&mass_eig, min_eig) {
            (Some(e), Some((k, _))) => dominant(
                &e.eigenvectors.column(k).into_owned(),
                &DMatrix::identity(n, n),
            ),
            _ => vec![],
        };
        out.push(diag(
            dom.first()
                .map_or(Culprit::Model, |&i| Culprit::Coordinate(i)),
            format!(
                "the mass matrix is not positive definite: a combination of {} moves no mass",
                list(&dom, names)
            ),
            "two coordinates may describe the same motion; remove one",
        ));
    }
    factor
}
