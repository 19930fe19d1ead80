//! What the Jacobian at the optimum says about the fitted values: covariance, standard
//! errors, 95 % intervals, correlations, and which parameters the data cannot tell apart.

use super::transform::Map;
use nalgebra::{DMatrix, DVector};

/// The interval `x ± t se_x` of a parameter fitted in the variable `x` (`p = map(x)`,
/// `se_x = se_p / (dp/dx)`, the delta method), mapped back to `p`: for a positive
/// parameter `[p e^{-t se_p / p}, p e^{t se_p / p}]`, positive and asymmetric; for a
/// bounded one inside its bounds; for a free one `p ± t se_p`.
pub(crate) fn interval(map: Map, x: f64, se_p: f64, t: f64) -> (f64, f64) {
    let slope = map.slope(x);
    let half = if slope > 0.0 {
        t * se_p / slope
    } else {
        f64::INFINITY
    };
    (map.value(x - half), map.value(x + half))
}

/// The 97.5 % quantile of Student's t with `nu` degrees of freedom, by the Cornish-Fisher
/// expansion around the normal quantile (Abramowitz and Stegun 26.7.5; better than 1e-4
/// relative from 5 degrees of freedom on, 1e-7 from 50).
pub fn t975(nu: usize) -> f64 {
    let z: f64 = 1.959_963_984_540_054;
    let n = nu as f64;
    let (z3, z5, z7, z9) = (z.powi(3), z.powi(5), z.powi(7), z.powi(9));
    z + (z3 + z) / (4.0 * n)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n.powi(3))
        + (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z) / (92160.0 * n.powi(4))
}

/// The parameters the residuals do not determine: those with no effect at all, and groups
/// acting together (a direction in which the residuals do not change, to 1e-8 relative of
/// the best-determined one), as indices. `j` is the Jacobian in the parameters, `p` their
/// values (the columns are compared as relative sensitivities `p ∂r/∂p`).
pub(crate) fn unidentified(j: &DMatrix<f64>, p: &[f64]) -> (Vec<usize>, Vec<Vec<usize>>) {
    let n = j.ncols();
    let scale = |c: usize| if p[c] != 0.0 { p[c].abs() } else { 1.0 };
    let norms: Vec<f64> = (0..n).map(|c| scale(c) * j.column(c).norm()).collect();
    let largest = norms.iter().cloned().fold(0.0, f64::max);
    let unused: Vec<usize> = (0..n)
        .filter(|&c| norms[c] <= 1e-12 * largest || largest == 0.0)
        .collect();
    let used: Vec<usize> = (0..n).filter(|c| !unused.contains(c)).collect();
    let mut groups = Vec::new();
    if used.len() > 1 && !clearly_independent(j, &used) {
        // Each used column scaled to unit norm (`p ∂r/∂p` over its norm).
        let mut scaled = j.clone();
        for &c in &used {
            scaled.column_mut(c).scale_mut(scale(c) / norms[c]);
        }
        let m = if used.len() == n {
            scaled
        } else {
            scaled.select_columns(&used)
        };
        // The singular values and right vectors of m are R's, m = QR: a small SVD.
        let svd = if m.nrows() > m.ncols() {
            m.qr().r().svd(false, true)
        } else {
            m.svd(false, true)
        };
        let vt = svd.v_t.expect("asked for V");
        let smax = svd.singular_values.max();
        for (k, &s) in svd.singular_values.iter().enumerate() {
            if s <= 1e-8 * smax {
                let v = vt.row(k);
                let group: Vec<usize> = (0..used.len())
                    .filter(|&i| v[i].abs() > 0.05)
                    .map(|i| used[i])
                    .collect();
                if !group.is_empty() {
                    groups.push(group);
                }
            }
        }
    }
    (unused, groups)
}

/// The usual case of [`unidentified`], decided without a QR: the cosines `G` between the
/// columns `used` of `j` (the Gram matrix of the unit columns, which the scaling by `p`
/// leaves alone) with `G - 1e-6 I` positive definite. Then every singular value of the
/// unit columns is above 1e-3, far from the 1e-8 of the largest (at most `sqrt(n)`) that
/// makes a group, and rounding in `G` (about `n m ε` for `m` residuals) cannot move it
/// there. `false` sends the columns to the QR and SVD.
fn clearly_independent(j: &DMatrix<f64>, used: &[usize]) -> bool {
    let a = gram(j);
    let (_, mut g) = equilibrated(&DMatrix::from_fn(used.len(), used.len(), |x, y| {
        a[(used[x], used[y])]
    }));
    for i in 0..used.len() {
        g[(i, i)] -= 1e-6;
    }
    g.cholesky().is_some()
}

/// `JᵀJ`, each entry of the upper triangle one dot product of two columns, mirrored.
pub(crate) fn gram(j: &DMatrix<f64>) -> DMatrix<f64> {
    let p = j.ncols();
    let mut a = DMatrix::zeros(p, p);
    for c in 0..p {
        for r in 0..=c {
            let x = j.column(r).dot(&j.column(c));
            (a[(r, c)], a[(c, r)]) = (x, x);
        }
    }
    a
}

/// `D A D` with `D = diag(a_ii)^-1/2` (unit diagonal: for a Gram matrix, its columns'
/// cosines), and `diag(a_ii)^1/2`.
fn equilibrated(a: &DMatrix<f64>) -> (DVector<f64>, DMatrix<f64>) {
    let scale = DVector::from_fn(a.nrows(), |i, _| a[(i, i)].sqrt().max(1e-300));
    let b = DMatrix::from_fn(a.nrows(), a.ncols(), |r, c| {
        a[(r, c)] / (scale[r] * scale[c])
    });
    (scale, b)
}

/// The covariance `s² (JᵀJ)⁻¹` of parameters with Jacobian `j`, or `None` when `JᵀJ` is
/// singular.
pub(crate) fn covariance(j: &DMatrix<f64>, s2: f64) -> Option<DMatrix<f64>> {
    // Equilibrated, for a well-scaled inverse: (D A D)^-1 = D^-1 A^-1 D^-1.
    let (scale, b) = equilibrated(&gram(j));
    let inv = b.cholesky()?.inverse();
    Some(DMatrix::from_fn(inv.nrows(), inv.ncols(), |r, c| {
        s2 * inv[(r, c)] / (scale[r] * scale[c])
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A positive parameter's interval is `p e^{±t se/p}` (so `sqrt(lo hi) = p`), a bounded
    /// one's the logistic's `x ± t se_x` mapped back, and a free one's `p ± t se`.
    #[test]
    fn intervals_are_symmetric_in_the_fitted_variable() {
        let (p, se, t) = (200.0f64, 300.0, 2.0);
        let (lo, hi) = interval(Map::Above(0.0), p.ln(), se, t);
        assert!((lo - p * (-t * se / p).exp()).abs() < 1e-12 * p, "{lo}");
        assert!((hi - p * (t * se / p).exp()).abs() < 1e-12 * hi, "{hi}");
        assert!(lo > 0.0 && ((lo * hi).sqrt() - p).abs() < 1e-12 * p);
        // Bounded to 100..400: s = 1/3, x = ln(s / (1 - s)), dp/dx = 300 s (1 - s).
        let (a, b) = (100.0, 400.0);
        let s = (p - a) / (b - a);
        let x = (s / (1.0 - s)).ln();
        let half = t * se / ((b - a) * s * (1.0 - s));
        let logistic = |x: f64| a + (b - a) / (1.0 + (-x).exp());
        let (lo, hi) = interval(Map::Logistic { lo: a, hi: b }, x, se, t);
        assert!((lo - logistic(x - half)).abs() < 1e-9 && (hi - logistic(x + half)).abs() < 1e-9);
        assert!(lo > a && hi < b && lo < p && p < hi, "{lo} {hi}");
        assert_eq!(interval(Map::Free, -3.0, 0.5, 2.0), (-4.0, -2.0));
    }

    /// The upper triangle mirrored: nalgebra's `JᵀJ` on an unsymmetric-looking J.
    #[test]
    fn the_gram_matrix_is_jt_j() {
        let j = DMatrix::from_fn(7, 3, |r, c| ((r * 3 + c) as f64).sin() + c as f64);
        assert!((gram(&j) - j.tr_mul(&j)).norm() < 1e-13 * j.norm_squared());
    }

    #[test]
    fn t_quantiles_match_the_tables() {
        // Printed two-sided 95 % values of Student's t.
        for (nu, t) in [
            (10, 2.228139),
            (30, 2.042272),
            (100, 1.983972),
            (1000, 1.962339),
        ] {
            assert!((t975(nu) - t).abs() < 2e-4 * t, "{nu}: {}", t975(nu));
        }
    }

    /// Two columns `x` and `x + δ y` (`x`, `y` orthogonal unit vectors): singular values
    /// about `sqrt(2)` and `δ / sqrt(2)`. A group only below 1e-8 of the largest, on
    /// either side of the Gram matrix's shortcut (taken above 1e-3).
    #[test]
    fn a_group_is_a_singular_value_below_1e_8_of_the_largest() {
        let x = [0.5, 0.5, 0.5, 0.5];
        let y = [0.5, -0.5, 0.5, -0.5];
        let j = |delta: f64| DMatrix::from_fn(4, 2, |r, c| x[r] + c as f64 * delta * y[r]);
        let groups = |delta: f64| unidentified(&j(delta), &[1.0, 1.0]).1;
        // Far above: the shortcut says so; between it and the threshold: the SVD does.
        assert!(clearly_independent(&j(0.5), &[0, 1]) && groups(0.5).is_empty());
        assert!(!clearly_independent(&j(1e-5), &[0, 1]) && groups(1e-5).is_empty());
        assert!(groups(1e-7).is_empty());
        assert_eq!(groups(1e-9), [vec![0, 1]]);
    }

    #[test]
    fn a_product_and_an_unused_parameter_are_found() {
        // r_i = a b x_i: a and b act only as a product; c not at all; d alone.
        let (a, b, d) = (2.0, 3.0, 0.5f64);
        let xs = [1.0f64, 2.0, 3.0, 4.0];
        let j = DMatrix::from_fn(4, 4, |r, c| match c {
            0 => b * xs[r],
            1 => a * xs[r],
            2 => 0.0,
            _ => (xs[r] * d).sin(),
        });
        let (unused, groups) = unidentified(&j, &[a, b, 1.0, d]);
        assert_eq!(unused, [2]);
        assert_eq!(groups, [vec![0, 1]]);
    }
}
