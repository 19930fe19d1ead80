//! Checks shared by the thesis-model tests (each test file uses some of them).
#![allow(dead_code)]

use humanvib::LinearSystem;
use humanvib::modal::Modes;
use humanvib_models::anthropometry::{Anthropometry, Chain, GirthRadii, Truncation};
use nalgebra::{DMatrix, SMatrix};

/// The names of the models an anthropometric chain fills, in their order.
pub const CHAIN_MODEL_NAMES: [&str; 12] = [
    "thesis-9dof",
    "thesis-11dof",
    "seated-lumped-backrest",
    "seated-pendulum-backrest",
    "seated-lumped-free",
    "seated-pendulum-free",
    "seated-lumped-backrest-damped",
    "seated-pendulum-backrest-damped",
    "seated-lumped-free-damped",
    "seated-pendulum-free-damped",
    "standing-15seg",
    "standing-15seg-planar",
];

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

/// The seated models' coordinates, in matrix order: lumped arms (9) and pendulum arms (11).
pub const COORDS_9: [&str; 9] = ["z1", "x1", "z2", "x2", "z3", "x3", "z4", "x4", "z5"];
/// With the arms' two angles.
pub const COORDS_11: [&str; 11] = [
    "z1", "x1", "z2", "x2", "z3", "x3", "z4", "x4", "z5", "th1", "th2",
];

/// Table 3.7's masses (kg, m4 lumped with the arms and alone, the reading notes), the arms'
/// lengths (m) and gravity (m/s^2).
pub mod table_3_7 {
    pub const M1: f64 = 18.13;
    pub const M2: f64 = 8.06;
    pub const M3: f64 = 9.70;
    pub const M4_LUMPED: f64 = 14.76;
    pub const M4_ALONE: f64 = 10.395;
    pub const M5: f64 = 2.80;
    pub const M6: f64 = 2.092;
    pub const M7: f64 = 2.276;
    pub const L1: f64 = 0.312;
    pub const L2: f64 = 0.389;
    pub const G: f64 = 9.81;
}

/// The 9-DOF stiffness matrix printed in section 3.8 (`k=[...]`; also the translational
/// block of the 11-DOF matrix printed in section 4.6), N/m, row by row.
#[rustfmt::skip]
pub const PRINTED_K9: [[f64; 9]; 9] = [
    [209860.0,       0.0,        0.0,       0.0,        0.0,        0.0,        0.0,        0.0,       0.0],
    [     0.0,  474190.0,        0.0, -327280.0,        0.0,        0.0,        0.0,        0.0,       0.0],
    [     0.0,       0.0,  3433800.0,       0.0,  -578660.0,        0.0,  -714770.0,        0.0,       0.0],
    [     0.0, -327280.0,        0.0, 1926700.0,        0.0,        0.0,        0.0,        0.0,       0.0],
    [     0.0,       0.0,  -578660.0,       0.0,  1034700.0,        0.0,  -456040.0,        0.0,       0.0],
    [     0.0,       0.0,        0.0,       0.0,        0.0,  1306990.0,        0.0, -1306990.0,       0.0],
    [     0.0,       0.0,  -714770.0,       0.0,  -456040.0,        0.0,  2225780.0,        0.0, -261900.0],
    [     0.0,       0.0,        0.0,       0.0,        0.0, -1306990.0,        0.0,  3949910.0,       0.0],
    [     0.0,       0.0,        0.0,       0.0,        0.0,        0.0,  -261900.0,        0.0,  261900.0],
];

/// The thesis's subject (Table 3.1) through the chain with the printed truncation.
pub fn chain() -> Chain {
    Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed)
}

/// The same with the exact girth radii.
pub fn exact_radii_chain() -> Chain {
    Chain::with(
        &Anthropometry::indian_male_50(),
        Truncation::Printed,
        GirthRadii::Exact,
    )
}
