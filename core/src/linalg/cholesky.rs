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
/// triangle of `a` is read. A pivot (what is left of `a_jj`, `l_jj^2`) at or below
/// `relative_floor * a_jj` is refused: 0 refuses only non-positive pivots, a few `n ε`
/// also rows that lost all but their last digits to earlier ones.
///
/// The factorization is `nalgebra::Cholesky`'s (it measured faster than a hand-written
/// one at the sizes of human models, `docs/performance.md`); what this adds is the floor
/// and, when it breaks down, which row and what pivot.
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
    let Some(factor) = nalgebra::Cholesky::new(a.clone()) else {
        return Err(breakdown(a));
    };
    let l = factor.unpack();
    for j in 0..a.nrows() {
        let pivot = l[(j, j)] * l[(j, j)];
        if pivot <= relative_floor * a[(j, j)] {
            return Err(CholeskyError::NotPositive { index: j, pivot });
        }
    }
    if all_finite(&l) {
        Ok(l)
    } else {
        Err(CholeskyError::NotFinite)
    }
}

/// Why `a` has no Cholesky factor: the first row `k` whose pivot
/// `a_kk - |L_k^-1 a_k|^2` (`L_k` the factor of the leading `k x k` block, `a_k` row `k`
/// left of the diagonal) is not positive, or not finite.
fn breakdown(a: &DMatrix<f64>) -> CholeskyError {
    for k in 0..a.nrows() {
        let row = a.view((k, 0), (1, k)).transpose();
        let pivot = if k == 0 {
            a[(0, 0)]
        } else {
            let Some(lead) = nalgebra::Cholesky::new(a.view((0, 0), (k, k)).clone_owned()) else {
                return CholeskyError::NotFinite;
            };
            let w = lead.l_dirty().solve_lower_triangular(&row);
            a[(k, k)] - w.map_or(f64::NAN, |w| w.norm_squared())
        };
        if !pivot.is_finite() {
            return CholeskyError::NotFinite;
        }
        if pivot <= 0.0 {
            return CholeskyError::NotPositive { index: k, pivot };
        }
    }
    CholeskyError::NotFinite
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

/// Solves `a x = b` in place for symmetric positive definite `a` (overwritten by its
/// Cholesky factor), without allocating; `Err(j)` when pivot `j` is not positive (or
/// below 1e-14 of the largest diagonal entry).
///
/// ```
/// use humanvib_core::linalg::cholesky_solve_in_place;
/// use nalgebra::DMatrix;
///
/// // [[4, 2], [2, 5]] x = [8, 12]: x = [1, 2].
/// let (mut a, mut b) = (DMatrix::from_row_slice(2, 2, &[4.0, 2.0, 2.0, 5.0]), [8.0, 12.0]);
/// cholesky_solve_in_place(&mut a, &mut b).unwrap();
/// assert!((b[0] - 1.0).abs() < 1e-15 && (b[1] - 2.0).abs() < 1e-15);
/// ```
pub fn cholesky_solve_in_place(a: &mut DMatrix<f64>, b: &mut [f64]) -> Result<(), usize> {
    let n = b.len();
    let scale = (0..n).fold(0.0f64, |m, i| m.max(a[(i, i)].abs()));
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        if d.is_nan() || d <= 1e-14 * scale {
            return Err(j);
        }
        let d = d.sqrt();
        a[(j, j)] = d;
        for i in j + 1..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s / d;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[(i, k)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[(k, i)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    Ok(())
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

    /// By hand: L of the leading 2 x 2 block is [[2, 0], [1, 2]]; row 2 left of the
    /// diagonal (2, 3) gives w = L^-1 (2, 3) = (1, 1), so the pivot is 2 - |w|^2 = 0, and
    /// with a_22 = 2.5 it is 0.5, refused by a floor of 0.25 (0.5 <= 0.25 * 2.5).
    #[test]
    fn names_the_row_and_the_pivot_where_it_breaks_down() {
        let mut a = DMatrix::from_row_slice(3, 3, &[4.0, 2.0, 2.0, 2.0, 5.0, 3.0, 2.0, 3.0, 2.0]);
        assert_eq!(
            cholesky(&a, 0.0),
            Err(CholeskyError::NotPositive {
                index: 2,
                pivot: 0.0
            })
        );
        a[(2, 2)] = 2.5;
        let l = cholesky(&a, 0.0).expect("positive definite");
        assert!((l[(2, 2)] * l[(2, 2)] - 0.5).abs() < 1e-15);
        match cholesky(&a, 0.25) {
            Err(CholeskyError::NotPositive { index: 2, pivot }) => {
                assert!((pivot - 0.5).abs() < 1e-15)
            }
            other => panic!("{other:?}"),
        }
        a[(1, 1)] = f64::NAN;
        assert_eq!(cholesky(&a, 0.0), Err(CholeskyError::NotFinite));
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

    #[test]
    fn cholesky_solves_a_positive_definite_system_and_names_a_bad_pivot() {
        let a =
            nalgebra::DMatrix::from_row_slice(3, 3, &[4.0, 2.0, 0.4, 2.0, 5.0, 1.0, 0.4, 1.0, 3.0]);
        let x = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = (&a * nalgebra::DVector::from_column_slice(&x))
            .iter()
            .copied()
            .collect();
        super::cholesky_solve_in_place(&mut a.clone(), &mut b).unwrap();
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
        let mut singular = nalgebra::DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]);
        assert_eq!(
            super::cholesky_solve_in_place(&mut singular, &mut [1.0, 1.0]),
            Err(1)
        );
    }
}
