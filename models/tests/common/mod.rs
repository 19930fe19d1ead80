//! Checks shared by the thesis-model tests (each test file uses some of them).
#![allow(dead_code)]

use humanvib::LinearSystem;
use humanvib::modal::Modes;
use nalgebra::{DMatrix, SMatrix};

/// Every mode's reported residual, and the residual recomputed from its definition
/// |K phi - lambda M phi| / max(|K phi|, lambda |M phi|) with the model's own matrices,
/// are below 1e-10.
pub fn assert_residuals_below_1e_10(sys: &LinearSystem, modes: &Modes) {
    for (k, mode) in modes.modes.iter().enumerate() {
        assert!(
            mode.residual < 1e-10,
            "mode {k}: residual {}",
            mode.residual
        );
        let phi = &mode.shape;
        let kphi = &sys.stiffness * phi;
        let mphi = &sys.mass * phi;
        let r = (&kphi - &mphi * mode.eigenvalue).norm()
            / kphi.norm().max(mode.eigenvalue * mphi.norm());
        assert!(r < 1e-10, "mode {k}: recomputed residual {r}");
    }
}

/// A generated constant matrix as a dynamic one.
pub fn dm<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

/// Entry by entry within `rel` of the larger magnitude, with a floor of `floor` times the
/// largest entry of `want` for entries that are zero (or nearly) in one of them.
pub fn assert_matrix_rel(
    what: &str,
    got: &DMatrix<f64>,
    want: &DMatrix<f64>,
    rel: f64,
    floor: f64,
) {
    assert_eq!(got.shape(), want.shape(), "{what}: shape");
    let floor = floor * want.amax();
    for i in 0..want.nrows() {
        for j in 0..want.ncols() {
            let (a, b) = (got[(i, j)], want[(i, j)]);
            assert!(
                (a - b).abs() <= rel * a.abs().max(b.abs()) + floor,
                "{what}[{i}, {j}]: {a} vs {b}"
            );
        }
    }
}
