//! Small dense kernels the sweeps call once per frequency, without allocating.

use nalgebra::{Complex, DMatrix};

/// Solves `A x = b` in place by Gaussian elimination with partial pivoting (an LU
/// factorization applied to `b` as it is built). `a` is row-major `n × n` and is destroyed;
/// `x` holds `b` on entry and `x` on return. Returns `false` when a pivot is zero or not
/// finite (the matrix is singular to working precision or holds NaN).
pub(crate) fn solve_complex_in_place(
    a: &mut [Complex<f64>],
    x: &mut [Complex<f64>],
    n: usize,
) -> bool {
    debug_assert_eq!(a.len(), n * n);
    debug_assert_eq!(x.len(), n);
    for k in 0..n {
        // |re| + |im| ranks pivots as well as the modulus, without a square root.
        let mut p = k;
        let mut best = a[k * n + k].l1_norm();
        for i in k + 1..n {
            let v = a[i * n + k].l1_norm();
            if v > best {
                best = v;
                p = i;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if p != k {
            for j in k..n {
                a.swap(k * n + j, p * n + j);
            }
            x.swap(k, p);
        }
        let inv = a[k * n + k].inv();
        for i in k + 1..n {
            let factor = a[i * n + k] * inv;
            if factor == Complex::new(0.0, 0.0) {
                continue;
            }
            for j in k + 1..n {
                let t = a[k * n + j];
                a[i * n + j] -= factor * t;
            }
            let t = x[k];
            x[i] -= factor * t;
        }
    }
    for k in (0..n).rev() {
        let mut s = x[k];
        for j in k + 1..n {
            s -= a[k * n + j] * x[j];
        }
        x[k] = s / a[k * n + k];
    }
    x.iter().all(|v| v.re.is_finite() && v.im.is_finite())
}

/// The entries of `m` in row-major order.
pub(crate) fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    let mut out = Vec::with_capacity(m.len());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            out.push(m[(i, j)]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pivoting_system() {
        // [[0, 1], [2, 3]] x = [1, 5] needs a row swap; x = [1, 1].
        let c = |re: f64| Complex::new(re, 0.0);
        let mut a = vec![c(0.0), c(1.0), c(2.0), c(3.0)];
        let mut x = vec![c(1.0), c(5.0)];
        assert!(solve_complex_in_place(&mut a, &mut x, 2));
        assert!((x[0] - c(1.0)).norm() < 1e-15 && (x[1] - c(1.0)).norm() < 1e-15);
    }

    #[test]
    fn reports_singular() {
        let c = |re: f64| Complex::new(re, 0.0);
        let mut a = vec![c(1.0), c(2.0), c(2.0), c(4.0)];
        let mut x = vec![c(1.0), c(1.0)];
        assert!(!solve_complex_in_place(&mut a, &mut x, 2));
    }
}
