//! `A x = b` for a small dense complex `A`, without allocating: what a frequency sweep calls
//! once per frequency.

use nalgebra::{Complex, DMatrix};

/// Solves `A x = b` in place by Gaussian elimination with partial pivoting (an LU
/// factorization applied to `b` as it is built). `a` is row-major `n × n` and is destroyed;
/// `x` holds `b` on entry and `x` on return. Returns `false` when a pivot is zero or not
/// finite (the matrix is singular to working precision or holds NaN).
///
/// ```
/// use humanvib_core::linalg::solve_complex_in_place;
/// use nalgebra::Complex;
///
/// // [[i, 0], [0, 2]] x = [1, 4]: x = [-i, 2].
/// let c = Complex::new;
/// let mut a = [c(0.0, 1.0), c(0.0, 0.0), c(0.0, 0.0), c(2.0, 0.0)];
/// let mut x = [c(1.0, 0.0), c(4.0, 0.0)];
/// assert!(solve_complex_in_place(&mut a, &mut x, 2));
/// assert_eq!(x, [c(0.0, -1.0), c(2.0, 0.0)]);
/// ```
pub fn solve_complex_in_place(a: &mut [Complex<f64>], x: &mut [Complex<f64>], n: usize) -> bool {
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

/// The entries of `m` in row-major order (the layout [`solve_complex_in_place`] reads).
///
/// ```
/// use humanvib_core::linalg::row_major;
/// use nalgebra::DMatrix;
///
/// let m = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 3.0, 4.0]);
/// assert_eq!(row_major(&m), [1.0, 2.0, 3.0, 4.0]);
/// ```
pub fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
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

    fn c(re: f64) -> Complex<f64> {
        Complex::new(re, 0.0)
    }

    #[test]
    fn solves_a_pivoting_system() {
        // [[0, 1], [2, 3]] x = [1, 5] needs a row swap; x = [1, 1].
        let mut a = vec![c(0.0), c(1.0), c(2.0), c(3.0)];
        let mut x = vec![c(1.0), c(5.0)];
        assert!(solve_complex_in_place(&mut a, &mut x, 2));
        assert!((x[0] - c(1.0)).norm() < 1e-15 && (x[1] - c(1.0)).norm() < 1e-15);
    }

    #[test]
    fn reports_singular() {
        let mut a = vec![c(1.0), c(2.0), c(2.0), c(4.0)];
        let mut x = vec![c(1.0), c(1.0)];
        assert!(!solve_complex_in_place(&mut a, &mut x, 2));
    }

    #[test]
    fn matches_nalgebra_on_a_dynamic_stiffness() {
        // K - w^2 M + i w C of a chain, as the frequency sweeps build it.
        for n in [2, 9, 15, 30] {
            let a = DMatrix::from_fn(n, n, |i, j| {
                let d = i.abs_diff(j);
                let re = match d {
                    0 => 4.0 - 0.3 * (i as f64),
                    1 => -1.5,
                    _ => 0.01 / d as f64,
                };
                Complex::new(re, if d <= 1 { 0.2 } else { 0.0 })
            });
            let b = nalgebra::DVector::from_fn(n, |i, _| Complex::new(1.0 + i as f64, -0.5));
            let want = a.clone().lu().solve(&b).unwrap();
            let mut rows: Vec<Complex<f64>> = (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| a[(i, j)])
                .collect();
            let mut x: Vec<Complex<f64>> = b.iter().copied().collect();
            assert!(solve_complex_in_place(&mut rows, &mut x, n));
            let scale = want.iter().map(|v| v.norm()).fold(0.0, f64::max);
            for (got, want) in x.iter().zip(want.iter()) {
                assert!((got - want).norm() <= 1e-13 * scale);
            }
        }
    }
}
