//! Small dense linear algebra, one kernel per file, for the sizes of human models (1 to 30
//! coordinates). A kernel of ours is here because it measured faster than nalgebra's own
//! at these sizes (`benches/linalg.rs`; the figures are in `docs/performance.md`): the
//! complex LU solve, the triangular inverse, products with mostly-zero factors. Cholesky
//! measured slower and is nalgebra's, with the pivot floor and the breakdown row the
//! checks report on top; everything else is nalgebra's.

pub mod cholesky;
pub mod lu;
pub mod product;
pub mod symmetric;
pub mod triangular;

pub use cholesky::{CholeskyError, cholesky, cholesky_solve_in_place, inverse_cholesky_factor};
pub use lu::{row_major, solve_complex_in_place};
pub use product::{Factor, matmul};
pub use symmetric::{symmetric_part, symmetrize, symmetrized};
pub use triangular::{lower_inverse, lower_inverse_transposed};

/// Whether every entry of a contiguous matrix is finite. Without early exit, so that it
/// vectorizes.
pub fn all_finite<R, C, S>(a: &nalgebra::Matrix<f64, R, C, S>) -> bool
where
    R: nalgebra::Dim,
    C: nalgebra::Dim,
    S: nalgebra::RawStorage<f64, R, C> + nalgebra::IsContiguous,
{
    a.as_slice().iter().fold(true, |ok, v| ok & v.is_finite())
}

#[cfg(test)]
pub(crate) mod samples {
    use nalgebra::DMatrix;

    /// A symmetric matrix with a few zeros (`sparse`: a tridiagonal band) or none.
    pub fn symmetric(n: usize, sparse: bool) -> DMatrix<f64> {
        DMatrix::from_fn(n, n, |i, j| {
            let (a, b) = (i.min(j), i.max(j));
            if sparse && b > a + 1 {
                0.0
            } else {
                1.0 + (3 * a + 7 * b) as f64 * 0.37 + if a == b { 10.0 } else { 0.0 }
            }
        })
    }

    /// A symmetric positive definite matrix: `S S^T + I`.
    pub fn positive_definite(n: usize, sparse: bool) -> DMatrix<f64> {
        let s = symmetric(n, sparse);
        &s * s.transpose() + DMatrix::identity(n, n)
    }

    /// The positive definite samples of every size the models use (1 to 30), banded and full.
    pub fn positive_definites() -> impl Iterator<Item = DMatrix<f64>> {
        [1, 2, 6, 11, 30]
            .into_iter()
            .flat_map(|n| [true, false].map(|sparse| positive_definite(n, sparse)))
    }

    /// `|a - b| <= 1e-13 |b|` entrywise, relative to the largest entry of `b`.
    pub fn close(a: &DMatrix<f64>, b: &DMatrix<f64>) -> bool {
        a.shape() == b.shape() && (a - b).amax() <= 1e-13 * b.amax()
    }
}
