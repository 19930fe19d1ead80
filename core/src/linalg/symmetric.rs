//! The symmetric part of a square matrix.

use nalgebra::DMatrix;
use std::borrow::Cow;

/// `(A + A^T) / 2`.
///
/// ```
/// use humanvib_core::linalg::symmetric_part;
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 4.0, 3.0]);
/// assert_eq!(symmetric_part(&a), DMatrix::from_row_slice(2, 2, &[1.0, 3.0, 3.0, 3.0]));
/// ```
pub fn symmetric_part(a: &DMatrix<f64>) -> DMatrix<f64> {
    let mut s = a.clone();
    symmetrize(&mut s);
    s
}

/// Replaces the square `a` by its [`symmetric_part`] in place, entry for entry the same
/// numbers.
///
/// ```
/// use humanvib_core::linalg::{symmetric_part, symmetrize};
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 4.0, 3.0]);
/// let mut b = a.clone();
/// symmetrize(&mut b);
/// assert_eq!(b, symmetric_part(&a));
/// ```
pub fn symmetrize(a: &mut DMatrix<f64>) {
    for j in 0..a.ncols() {
        for i in j + 1..a.nrows() {
            let x = (a[(i, j)] + a[(j, i)]) * 0.5;
            (a[(i, j)], a[(j, i)]) = (x, x);
        }
    }
}

/// [`symmetric_part`], borrowed when `A` is exactly symmetric (the usual case for assembled
/// mass and stiffness matrices, which then are not copied).
pub fn symmetrized(a: &DMatrix<f64>) -> Cow<'_, DMatrix<f64>> {
    let n = a.nrows();
    let exact = (0..n).all(|j| (j + 1..n).all(|i| a[(i, j)] == a[(j, i)]));
    if exact {
        Cow::Borrowed(a)
    } else {
        Cow::Owned(symmetric_part(a))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::samples::symmetric;

    #[test]
    fn symmetrized_borrows_exactly_symmetric_matrices_only() {
        let a = symmetric(4, false);
        assert!(matches!(symmetrized(&a), Cow::Borrowed(_)));
        let mut b = a.clone();
        b[(0, 3)] += 1e-12;
        let owned = symmetrized(&b);
        assert!(matches!(owned, Cow::Owned(_)));
        assert_eq!(*owned, symmetric_part(&b));
        assert_eq!(*owned, owned.transpose());
        // The mean of the two entries, by hand.
        assert_eq!(owned[(3, 0)], (a[(0, 3)] + b[(0, 3)]) / 2.0);
    }
}
