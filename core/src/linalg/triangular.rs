//! The inverse of a lower-triangular matrix.

use super::all_finite;
use nalgebra::DMatrix;

/// `L^-T` for a lower-triangular `L` with a non-zero diagonal (so `L^-1` by rows), by
/// row-oriented forward substitution (each row's divisions are independent of one
/// another); `None` if it is not finite. Only the lower triangle of `l` is read.
///
/// ```
/// use humanvib_core::linalg::lower_inverse_transposed;
/// use nalgebra::DMatrix;
///
/// let l = DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 1.0, 4.0]);
/// // L^-1 = [[1/2, 0], [-1/8, 1/4]].
/// let want = DMatrix::from_row_slice(2, 2, &[0.5, -0.125, 0.0, 0.25]);
/// assert_eq!(lower_inverse_transposed(&l).unwrap(), want);
/// ```
pub fn lower_inverse_transposed(l: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = l.nrows();
    let ld = l.as_slice();
    // Row i of L^-1 (entries 0..=i) is column i of the result.
    let mut t = vec![0.0; n * n];
    for i in 0..n {
        let (done, rest) = t.split_at_mut(i * n);
        let row = &mut rest[..=i];
        row[i] = 1.0;
        for p in 0..i {
            let lip = ld[p * n + i];
            for (x, y) in row[..=p].iter_mut().zip(&done[p * n..=p * n + p]) {
                *x -= lip * y;
            }
        }
        let d = ld[i * n + i];
        for x in row.iter_mut() {
            *x /= d;
        }
    }
    let t = DMatrix::from_vec(n, n, t);
    all_finite(&t).then_some(t)
}

/// `L^-1` for a lower-triangular `L` with a non-zero diagonal: the transpose of
/// [`lower_inverse_transposed`].
pub fn lower_inverse(l: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    lower_inverse_transposed(l).map(|t| t.transpose())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::samples::{close, positive_definites};

    #[test]
    fn matches_nalgebra() {
        for a in positive_definites() {
            let l = a.cholesky().unwrap().l();
            let want = l.clone().try_inverse().unwrap();
            assert!(close(&lower_inverse(&l).unwrap(), &want));
            assert!(close(
                &lower_inverse_transposed(&l).unwrap(),
                &want.transpose()
            ));
        }
    }

    #[test]
    fn refuses_a_zero_diagonal() {
        let l = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 1.0, 0.0]);
        assert!(lower_inverse(&l).is_none());
    }
}
