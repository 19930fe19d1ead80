//! `A = L L^T` for symmetric positive definite `A`.

use super::all_finite;
use super::triangular::lower_inverse;
use nalgebra::DMatrix;

/// Where a Cholesky factorization broke down.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CholeskyError {
    /// The pivot of row `index` is at or below the floor (`A` is not positive definite, or
    /// the row is a combination of earlier rows to working precision).
    NotPositive {
        /// The row (0-based).
        index: usize,
        /// The pivot found there.
        pivot: f64,
    },
    /// A pivot or an entry of `L` is not finite (overflow, or NaN in `A`).
    NotFinite,
}

/// The lower-triangular `L` with `A = L L^T` (its upper triangle zero); only the lower
/// triangle of `a` is read. A pivot (what is left of `a_jj`) at or below
/// `relative_floor * a_jj` is refused: 0 refuses only non-positive pivots, a few `n ε`
/// also rows that lost all but their last digits to earlier ones.
///
/// Right-looking, in place on the lower triangle of a copy: entry (i, j) receives
/// `a_ij - l_i0 l_j0 - l_i1 l_j1 - ...` in the same order as the dot-product form (so the
/// same values), but each update is a contiguous column operation. At n up to 30 it beats
/// `nalgebra::Cholesky`, whose set-up costs more than the arithmetic.
///
/// ```
/// use humanvib_core::linalg::{cholesky, CholeskyError};
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::from_row_slice(2, 2, &[4.0, 2.0, 2.0, 5.0]);
/// let l = cholesky(&a, 0.0).unwrap();
/// assert_eq!(l, DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 1.0, 2.0]));
/// let singular = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]);
/// assert_eq!(cholesky(&singular, 0.0), Err(CholeskyError::NotPositive { index: 1, pivot: 0.0 }));
/// ```
pub fn cholesky(a: &DMatrix<f64>, relative_floor: f64) -> Result<DMatrix<f64>, CholeskyError> {
    let n = a.nrows();
    let mut l = a.clone();
    let ld = l.as_mut_slice();
    for j in 0..n {
        let pivot = ld[j * n + j];
        if !pivot.is_finite() {
            return Err(CholeskyError::NotFinite);
        }
        if pivot <= relative_floor * a[(j, j)] {
            return Err(CholeskyError::NotPositive { index: j, pivot });
        }
        let diagonal = pivot.sqrt();
        let (left, right) = ld.split_at_mut((j + 1) * n);
        let column = &mut left[j * n..];
        column[j] = diagonal;
        for v in &mut column[j + 1..] {
            *v /= diagonal;
        }
        let column = &column[..];
        for (c, later) in right.chunks_exact_mut(n).enumerate() {
            let q = j + 1 + c;
            let f = column[q];
            for (x, y) in later[q..].iter_mut().zip(&column[q..]) {
                *x -= y * f;
            }
        }
    }
    for j in 1..n {
        ld[j * n..j * n + j].fill(0.0);
    }
    if all_finite(&l) {
        Ok(l)
    } else {
        Err(CholeskyError::NotFinite)
    }
}

/// `L^-1` for the Cholesky factor `L` of a symmetric positive definite `a` (only the lower
/// triangle of `a` is read), or `None` if a pivot is not positive and finite.
/// `|L^-1|_F^-2` bounds the smallest eigenvalue of `a` from below, and `L^-1 K L^-T` has
/// the generalized eigenvalues of `(K, a)`.
///
/// ```
/// use humanvib_core::linalg::inverse_cholesky_factor;
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::from_row_slice(2, 2, &[4.0, 2.0, 2.0, 5.0]);
/// let li = inverse_cholesky_factor(&a).unwrap();
/// let back = (li.transpose() * &li).try_inverse().unwrap(); // (L^-T L^-1)^-1 = L L^T
/// assert!((back - &a).amax() < 1e-14);
/// assert!(inverse_cholesky_factor(&DMatrix::from_row_slice(1, 1, &[-1.0])).is_none());
/// ```
pub fn inverse_cholesky_factor(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    lower_inverse(&cholesky(a, 0.0).ok()?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::samples::{close, positive_definite, positive_definites};

    #[test]
    fn matches_nalgebra() {
        for a in positive_definites() {
            let want = a.clone().cholesky().unwrap().l();
            assert!(close(&cholesky(&a, 0.0).unwrap(), &want));
            let want_inverse = want.try_inverse().unwrap();
            assert!(close(&inverse_cholesky_factor(&a).unwrap(), &want_inverse));
        }
    }

    #[test]
    fn reads_only_the_lower_triangle() {
        let a = positive_definite(5, false);
        let mut b = a.clone();
        b[(0, 4)] = 1e300;
        b[(1, 3)] = f64::NAN;
        assert_eq!(cholesky(&b, 0.0), cholesky(&a, 0.0));
    }

    #[test]
    fn refuses_what_is_not_positive_definite() {
        // [[1, 2], [2, 1]] has eigenvalues 3 and -1: the second pivot is 1 - 4 = -3.
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        assert_eq!(
            cholesky(&a, 0.0),
            Err(CholeskyError::NotPositive {
                index: 1,
                pivot: -3.0
            })
        );
        // The second pivot is about 1e-10 of its diagonal: above a zero floor, below 1e-9.
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0 + 1e-10]);
        assert!(cholesky(&a, 0.0).is_ok());
        assert!(matches!(
            cholesky(&a, 1e-9),
            Err(CholeskyError::NotPositive { index: 1, .. })
        ));
        let nan = DMatrix::from_row_slice(1, 1, &[f64::NAN]);
        assert_eq!(cholesky(&nan, 0.0), Err(CholeskyError::NotFinite));
        let huge = DMatrix::from_row_slice(2, 2, &[1e-300, 1e300, 1e300, 1.0]);
        assert!(cholesky(&huge, 0.0).is_err());
    }
}
