//! Products of the small, mostly zero matrices of human models.

use nalgebra::DMatrix;

/// `a b`. When at least half of `b` is zeros (mass and stiffness matrices mostly are), in
/// plain loops over contiguous columns that skip them: at the sizes of human models the
/// general product spends more on packing and set-up than on arithmetic. A fuller `b`
/// goes to nalgebra's product, which measured faster on dense factors from n = 11 on
/// (`docs/performance.md`).
///
/// ```
/// use humanvib_core::linalg::matmul;
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 3.0, 4.0]);
/// let b = DMatrix::from_row_slice(2, 1, &[1.0, -1.0]);
/// assert_eq!(matmul(&a, &b), DMatrix::from_row_slice(2, 1, &[-1.0, -1.0]));
/// ```
pub fn matmul(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, m, p) = (a.nrows(), a.ncols(), b.ncols());
    assert_eq!(m, b.nrows(), "matmul: inner dimensions");
    let (ad, bd) = (a.as_slice(), b.as_slice());
    if 2 * bd.iter().filter(|&&v| v == 0.0).count() < bd.len() {
        return a * b;
    }
    let mut c = DMatrix::zeros(n, p);
    if n == 0 {
        return c;
    }
    for (j, cj) in c.as_mut_slice().chunks_exact_mut(n).enumerate() {
        for (q, aq) in ad.chunks_exact(n).enumerate() {
            let f = bd[q + j * m];
            if f == 0.0 {
                continue;
            }
            for (ci, ai) in cj.iter_mut().zip(aq) {
                *ci += ai * f;
            }
        }
    }
    c
}

/// A square matrix as the left factor of products with dense matrices: its non-zero
/// entries when they are at most half of it, else the dense matrix. Either way each
/// product entry sums the non-zero terms in the order of the inner index.
///
/// ```
/// use humanvib_core::linalg::Factor;
/// use nalgebra::DMatrix;
///
/// let l = DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 0.0, 3.0]);
/// let k = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 2.0]);
/// // L K L^T = [[4, 6], [6, 18]].
/// assert_eq!(Factor::new(&l).congruence(&k), DMatrix::from_row_slice(2, 2, &[4.0, 6.0, 6.0, 18.0]));
/// ```
pub enum Factor<'a> {
    /// `n` and the `(row, column, value)` entries, column by column.
    Sparse(usize, Vec<(usize, usize, f64)>),
    /// More than half full.
    Dense(&'a DMatrix<f64>),
}

impl<'a> Factor<'a> {
    /// The factor `a` (square).
    pub fn new(a: &'a DMatrix<f64>) -> Self {
        let n = a.nrows();
        // Branch-free: every entry is written, only the non-zero ones are kept.
        let mut entries = vec![(0, 0, 0.0); n * n];
        let mut len = 0;
        for (q, column) in a.as_slice().chunks_exact(n.max(1)).enumerate() {
            for (i, &v) in column.iter().enumerate() {
                entries[len] = (i, q, v);
                len += usize::from(v != 0.0);
            }
        }
        if 2 * len > n * n {
            return Factor::Dense(a);
        }
        entries.truncate(len);
        Factor::Sparse(n, entries)
    }

    /// `A X`.
    pub fn mul(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        match self {
            Factor::Dense(a) => matmul(a, x),
            Factor::Sparse(..) => self.mul_columns(x, &(0..x.ncols()).collect::<Vec<_>>()),
        }
    }

    /// `A X[:, columns]`.
    pub fn mul_columns(&self, x: &DMatrix<f64>, columns: &[usize]) -> DMatrix<f64> {
        let n = x.nrows();
        match self {
            Factor::Dense(a) => matmul(
                a,
                &DMatrix::from_fn(n, columns.len(), |r, c| x[(r, columns[c])]),
            ),
            Factor::Sparse(_, entries) => {
                let xd = x.as_slice();
                let mut out = DMatrix::zeros(n, columns.len());
                for (oc, &c) in out.as_mut_slice().chunks_exact_mut(n).zip(columns) {
                    let xc = &xd[c * n..(c + 1) * n];
                    for &(i, q, v) in entries {
                        oc[i] += v * xc[q];
                    }
                }
                out
            }
        }
    }

    /// `A K A^T` for symmetric `K`, exactly symmetric: the lower triangle of `A (A K)^T`,
    /// mirrored. With `A = L^-1` (`M = L L^T`) it is the generalized eigenproblem
    /// `(K, M)` as a standard one.
    pub fn congruence(&self, k: &DMatrix<f64>) -> DMatrix<f64> {
        let b = self.mul(k);
        let mut a = match self {
            Factor::Dense(l) => matmul(l, &b.transpose()),
            Factor::Sparse(n, entries) => {
                let n = *n;
                let bd = b.as_slice();
                let mut a = DMatrix::zeros(n, n);
                for (j, aj) in a.as_mut_slice().chunks_exact_mut(n).enumerate() {
                    // Column j of A is A times row j of B.
                    for &(i, q, v) in entries {
                        aj[i] += v * bd[q * n + j];
                    }
                }
                a
            }
        };
        let n = a.nrows();
        for j in 0..n {
            for i in j + 1..n {
                a[(j, i)] = a[(i, j)];
            }
        }
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::samples::{close, symmetric};

    #[test]
    fn matmul_matches_nalgebra() {
        for (n, m, p) in [(1, 1, 1), (2, 3, 4), (11, 11, 11), (30, 7, 30)] {
            let a = DMatrix::from_fn(n, m, |i, j| ((i * 5 + j * 3) % 11) as f64 - 4.5);
            let b = DMatrix::from_fn(m, p, |i, j| {
                if (i + j) % 3 == 0 {
                    0.0
                } else {
                    1.0 + i as f64 - 0.5 * j as f64
                }
            });
            assert!(close(&matmul(&a, &b), &(&a * &b)));
        }
        assert_eq!(
            matmul(&DMatrix::zeros(0, 3), &DMatrix::zeros(3, 2)).shape(),
            (0, 2)
        );
    }

    #[test]
    fn factor_products_match_dense_products_both_ways() {
        for sparse in [true, false] {
            let a = symmetric(7, sparse);
            let factor = Factor::new(&a);
            assert_eq!(matches!(factor, Factor::Sparse(..)), sparse);
            let x = DMatrix::from_fn(7, 7, |i, j| ((i * 5 + j * 3) % 11) as f64 - 4.5);
            assert!(close(&factor.mul(&x), &(&a * &x)));
            let order = [3, 0, 6, 1, 5, 2, 4];
            let picked = DMatrix::from_fn(7, 7, |r, c| x[(r, order[c])]);
            assert!(close(&factor.mul_columns(&x, &order), &(&a * &picked)));
            let k = symmetric(7, !sparse);
            let congruence = factor.congruence(&k);
            assert!(close(&congruence, &(&a * &k * a.transpose())));
            assert_eq!(congruence, congruence.transpose());
        }
    }
}
