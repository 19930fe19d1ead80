//! An 11-coordinate seated-body system shaped like the thesis's, badly scaled (stiff
//! translations beside soft rotations, so that the modal solver's refinement runs), which
//! the modal tests check and the modal benchmark times.

#![allow(dead_code)]

use nalgebra::{DMatrix, DVector};

/// Adds a spring of stiffness `k` acting on `u_i - r u_j` (`j = None`: to
/// ground). Each element is positive semi-definite, so sums of them are too.
pub fn spring(stiffness: &mut DMatrix<f64>, k: f64, i: usize, j: Option<(usize, f64)>) {
    stiffness[(i, i)] += k;
    if let Some((j, r)) = j {
        stiffness[(j, j)] += k * r * r;
        stiffness[(i, j)] -= k * r;
        stiffness[(j, i)] -= k * r;
    }
}

/// 11 coordinates: 9 translations with springs of 1e5..4e6 N/m and masses
/// 0.1..20 kg, 2 rotations with 10 N·m/rad springs and inertias 0.27 and
/// 0.09, and lever springs and an inertia coupling between stiff
/// translations and soft rotations. Without refinement, the low modes'
/// residuals are about 4e-10 here (nalgebra 0.35).
pub fn badly_scaled_system() -> (DMatrix<f64>, DMatrix<f64>) {
    let masses = [
        18.13, 18.13, 8.06, 8.06, 9.70, 9.70, 14.76, 0.1, 2.80, 0.27, 0.09,
    ];
    let mut mass = DMatrix::from_diagonal(&DVector::from_row_slice(&masses));
    for (i, j, c) in [
        (0, 2, 0.4),
        (1, 3, 0.4),
        (4, 6, 0.2),
        (7, 10, 0.02),
        (9, 10, 0.01),
    ] {
        mass[(i, j)] = c;
        mass[(j, i)] = c;
    }
    let mut stiffness = DMatrix::zeros(11, 11);
    spring(&mut stiffness, 2.0e6, 0, None);
    spring(&mut stiffness, 1.5e6, 1, None);
    spring(&mut stiffness, 1.0e6, 2, Some((0, 1.0)));
    spring(&mut stiffness, 1.0e6, 3, Some((1, 1.0)));
    spring(&mut stiffness, 4.0e6, 4, Some((2, 1.0)));
    spring(&mut stiffness, 3.0e6, 5, Some((3, 1.0)));
    spring(&mut stiffness, 3.0e5, 6, Some((4, 1.0)));
    spring(&mut stiffness, 1.0e5, 7, Some((5, 1.0)));
    spring(&mut stiffness, 2.0e5, 8, Some((6, 1.0)));
    spring(&mut stiffness, 2.0e5, 8, Some((7, 1.0)));
    // Lever: 1e6 N/m acting on u8 - 3 mm · θ9 (9 N·m/rad, cross -3000).
    spring(&mut stiffness, 1.0e6, 8, Some((9, 3.0e-3)));
    // 4e6 N/m on u7 - 1.5 mm · θ10 (9 N·m/rad, cross -6000).
    spring(&mut stiffness, 4.0e6, 7, Some((10, 1.5e-3)));
    spring(&mut stiffness, 10.0, 9, None);
    spring(&mut stiffness, 8.0, 10, Some((9, 1.0)));
    (mass, stiffness)
}
