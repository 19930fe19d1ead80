//! The static-preload rule: the springs carry the static load at the operating point.
//!
//! The coordinates are measured from the operating point, and each spring holds the force
//! it takes on when the model, built unstressed at the operating point, settles under
//! gravity (the linear static deflection `K_s dq = -dV_g/dq`, `K_s = G^T diag(k) G` with
//! the stretch gradients `G`, solved in the least-squares, smallest-norm sense). Gravity is
//! therefore balanced wherever springs can balance it, and what is left over is a
//! generalized force that no spring resists: the operating point is then not an
//! equilibrium. A preloaded spring whose stretch is a nonlinear function of the
//! coordinates adds the geometric stiffness `force * d2s/dq2`.

use crate::linalg::inverse_cholesky_factor;
use nalgebra::{DMatrix, DVector};

/// x minimizing |A x - b| for symmetric positive semi-definite A, with the smallest norm.
pub(crate) fn least_squares_psd(a: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let n = a.nrows();
    if n == 0 || b.iter().all(|v| *v == 0.0) {
        return DVector::zeros(n);
    }
    // Jacobi-like iteration on a small symmetric matrix converges; cap it anyway.
    let Some(eig) = nalgebra::SymmetricEigen::try_new(a.clone(), 1e-15, 10_000) else {
        return DVector::zeros(n);
    };
    let scale = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut x = DVector::zeros(n);
    for (i, &l) in eig.eigenvalues.iter().enumerate() {
        if l > 1e-12 * scale && l > 0.0 {
            let v = eig.eigenvectors.column(i);
            x += v * (v.dot(b) / l);
        }
    }
    x
}

/// The static deflection `K_s dq = b` in the least-squares, smallest-norm sense, as
/// [`least_squares_psd`] gives it, for `K_s = G^T diag(k) G` with stretch gradients `G`.
///
/// Coordinates that no spring's stretch depends on (zero columns of `G`) span part of the
/// null space of `K_s` exactly; they get no deflection. On the others `K_s` is usually
/// positive definite: then a Cholesky solve gives the same solution, and is used when a
/// bound on the smallest eigenvalue (`1 / |L^-1|_F^2`) shows that the least-squares
/// solution would keep every eigenvalue (the bound exceeds `1e-10` of the trace, a margin
/// of 100 over its cut-off). Otherwise the eigen-decomposition decides.
pub(crate) fn preload_displacement(
    ks: &DMatrix<f64>,
    g: &DMatrix<f64>,
    b: &DVector<f64>,
) -> DVector<f64> {
    let n = ks.nrows();
    if n == 0 || b.iter().all(|v| *v == 0.0) {
        return DVector::zeros(n);
    }
    let active: Vec<usize> = (0..n)
        .filter(|&j| g.column(j).iter().any(|v| *v != 0.0))
        .collect();
    let m = active.len();
    if m > 0 {
        let kr = DMatrix::from_fn(m, m, |r, c| ks[(active[r], active[c])]);
        if let Some(li) = inverse_cholesky_factor(&kr) {
            let bound = 1.0 / li.norm_squared();
            if bound.is_finite() && bound > 1e-10 * kr.trace() {
                let br = DVector::from_fn(m, |r, _| b[active[r]]);
                let xr = li.tr_mul(&(&li * br));
                let mut x = DVector::zeros(n);
                for (r, &j) in active.iter().enumerate() {
                    x[j] = xr[r];
                }
                return x;
            }
        }
    }
    least_squares_psd(ks, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cholesky_path_and_the_least_squares_path_agree() {
        // Two springs in series, k1 = 300 and k2 = 100: K_s = [[400, -100], [-100, 100]];
        // loads b = [1, 2] give dq = K_s^-1 b = [1/100, 3/100] (by hand: det = 30000).
        let g = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, -1.0, 1.0]);
        let ks = DMatrix::from_row_slice(2, 2, &[400.0, -100.0, -100.0, 100.0]);
        let b = DVector::from_row_slice(&[1.0, 2.0]);
        let want = DVector::from_row_slice(&[0.01, 0.03]);
        assert!((preload_displacement(&ks, &g, &b) - &want).amax() < 1e-15);
        assert!((least_squares_psd(&ks, &b) - &want).amax() < 1e-15);
    }

    #[test]
    fn a_coordinate_no_spring_holds_gets_no_deflection() {
        // One spring on q0 (k = 50), none on q1: dq = [b0 / 50, 0].
        let g = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
        let ks = DMatrix::from_row_slice(2, 2, &[50.0, 0.0, 0.0, 0.0]);
        let b = DVector::from_row_slice(&[10.0, 3.0]);
        let dq = preload_displacement(&ks, &g, &b);
        assert_eq!(dq[1], 0.0);
        assert!((dq[0] - 0.2).abs() < 1e-15);
    }
}
