//! The generated 11-DOF multibody model against hand formulas (chapter 4, with the printed
//! contradictions resolved as the reading notes describe: hanging arms, symmetric mass
//! matrix, upper torso alone m4 = M3 = 10.395 kg).
//!
//! The expected matrices are built here from the parameters with the Lagrangian of a
//! double pendulum hanging from the upper torso, and solved with a generalized eigen-solver
//! written here (Cholesky, then a symmetric eigen-solution), not with humanvib's.

mod common;

use common::table_3_7::{G, L1, L2, M1, M2, M3, M4_ALONE, M5, M6, M7};
use common::{COORDS_11, PRINTED_K9};
use humanvib::Model;
use humanvib::modal::solve;
use humanvib_models::thesis::Thesis11Dof;
use nalgebra::{DMatrix, SymmetricEigen};

const N: usize = 11;
const COORDS: [&str; N] = COORDS_11;
const Z4: usize = 6;
const X4: usize = 7;
const TH1: usize = 9;
const TH2: usize = 10;

/// The upper torso alone (the arms are their own bodies), the reading notes' m4 = M3.
const M4: f64 = M4_ALONE;

/// The hand mass matrix: point masses of the trunk, and the arms' kinetic energy
/// T = 1/2 m6 |r6'|^2 + 1/2 m7 |r7'|^2 with r6 = r4 + l1/2 (sin th1, -cos th1),
/// r7 = r4 + l1 (sin th1, -cos th1) + l2/2 (sin th2, -cos th2), at th1 = th2 = 0.
fn hand_mass() -> DMatrix<f64> {
    let mut m = DMatrix::zeros(N, N);
    for (i, v) in [M1, M1, M2, M2, M3, M3, M4, M4, M5].into_iter().enumerate() {
        m[(i, i)] = v;
    }
    m[(Z4, Z4)] += M6 + M7;
    m[(X4, X4)] += M6 + M7;
    let sym = |m: &mut DMatrix<f64>, i: usize, j: usize, v: f64| {
        m[(i, j)] = v;
        m[(j, i)] = v;
    };
    sym(&mut m, X4, TH1, M6 * L1 / 2.0 + M7 * L1);
    sym(&mut m, X4, TH2, M7 * L2 / 2.0);
    // z4-th1 and z4-th2 carry sin(0) = 0.
    sym(&mut m, Z4, TH1, 0.0);
    sym(&mut m, Z4, TH2, 0.0);
    m[(TH1, TH1)] = M6 * L1 * L1 / 4.0 + M7 * L1 * L1;
    sym(&mut m, TH1, TH2, M7 * L1 * L2 / 2.0);
    m[(TH2, TH2)] = M7 * L2 * L2 / 4.0;
    m
}

/// The hand stiffness matrix: the printed 9-DOF springs and the arms' gravity
/// V = m6 g z6 + m7 g z7, whose second derivatives at th = 0 are the pendulum stiffnesses.
fn hand_stiffness() -> DMatrix<f64> {
    let mut k = DMatrix::zeros(N, N);
    for i in 0..9 {
        for j in 0..9 {
            k[(i, j)] = PRINTED_K9[i][j];
        }
    }
    k[(TH1, TH1)] = (M6 * L1 / 2.0 + M7 * L1) * G;
    k[(TH2, TH2)] = M7 * G * L2 / 2.0;
    k
}

/// Generalized eigenvalues of (M, K), ascending, by a method written here: M = L L^T,
/// A = L^-1 K L^-T (explicit inverse of L), A y = lambda y.
fn hand_eigenvalues(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let l = m.clone().cholesky().expect("M positive definite").l();
    let linv = l.try_inverse().unwrap();
    let a = &linv * k * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::try_new(a, 1e-15, 100_000).unwrap();
    let mut v: Vec<f64> = eig.eigenvalues.iter().copied().collect();
    v.sort_by(f64::total_cmp);
    v
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (tolerance {tol})"
    );
}

#[test]
fn coordinates() {
    assert_eq!(Thesis11Dof::COORDINATES, COORDS);
}

#[test]
fn mass_is_symmetric() {
    let m = Thesis11Dof::MASS;
    for i in 0..N {
        for j in 0..N {
            assert_eq!(m[(i, j)], m[(j, i)], "M[{}, {}]", COORDS[i], COORDS[j]);
        }
    }
}

#[test]
fn mass_entries_from_the_lagrangian() {
    let m = Thesis11Dof::MASS;
    let tol = 1e-12;
    assert_close("M[x4, th1]", m[(X4, TH1)], M6 * L1 / 2.0 + M7 * L1, tol);
    assert_close("M[x4, th2]", m[(X4, TH2)], M7 * L2 / 2.0, tol);
    assert_close(
        "M[th1, th1]",
        m[(TH1, TH1)],
        M6 * L1 * L1 / 4.0 + M7 * L1 * L1,
        tol,
    );
    assert_close("M[th1, th2]", m[(TH1, TH2)], M7 * L1 * L2 / 2.0, tol);
    assert_close("M[th2, th2]", m[(TH2, TH2)], M7 * L2 * L2 / 4.0, tol);
    assert_close("M[x4, x4]", m[(X4, X4)], M4 + M6 + M7, tol);
    assert_close("M[z4, z4]", m[(Z4, Z4)], M4 + M6 + M7, tol);
    assert_close("M[z4, th1]", m[(Z4, TH1)], 0.0, tol);
    assert_close("M[z4, th2]", m[(Z4, TH2)], 0.0, tol);
    // The x4 and z4 diagonals are the 14.76 kg of the printed 9-DOF matrix, to its rounding.
    assert!((m[(Z4, Z4)] - 14.76).abs() < 0.005);
    // The whole matrix equals the hand matrix.
    let h = hand_mass();
    for i in 0..N {
        for j in 0..N {
            assert_close(
                &format!("M[{}, {}]", COORDS[i], COORDS[j]),
                m[(i, j)],
                h[(i, j)],
                tol,
            );
        }
    }
}

#[test]
fn stiffness_entries() {
    let k = Thesis11Dof::STIFFNESS;
    assert_close(
        "K[th1, th1]",
        k[(TH1, TH1)],
        (M6 * L1 / 2.0 + M7 * L1) * G,
        1e-9,
    );
    assert_close("K[th2, th2]", k[(TH2, TH2)], M7 * G * L2 / 2.0, 1e-9);
    // The printed 11-DOF matrix's 10.1 and 4.33 N*m/rad, to their rounding.
    assert!((k[(TH1, TH1)] - 10.1).abs() < 0.1);
    assert!((k[(TH2, TH2)] - 4.33).abs() < 0.02);
    for i in 0..9 {
        for j in 0..9 {
            assert_close(
                &format!("K[{}, {}]", COORDS[i], COORDS[j]),
                k[(i, j)],
                PRINTED_K9[i][j],
                1.0,
            );
        }
    }
    // No stiffness couples the arms to each other or to the trunk.
    for i in 0..N {
        for j in 0..N {
            if i != j && (i >= 9 || j >= 9) {
                assert_close(
                    &format!("K[{}, {}]", COORDS[i], COORDS[j]),
                    k[(i, j)],
                    0.0,
                    1e-9,
                );
            }
        }
    }
}

#[test]
fn frequencies_equal_those_of_the_hand_matrices() {
    let want = hand_eigenvalues(&hand_mass(), &hand_stiffness());
    let sys = Thesis11Dof.linear_system();
    let modes = solve(&sys.mass, &sys.stiffness).unwrap();
    assert_eq!(modes.len(), N);
    for (k, (mode, lambda)) in modes.modes.iter().zip(&want).enumerate() {
        let f = lambda.sqrt() / (2.0 * std::f64::consts::PI);
        assert!(
            (mode.frequency_hz - f).abs() <= 1e-9 * f,
            "mode {k}: {} Hz, hand matrices give {f} Hz",
            mode.frequency_hz
        );
    }
    // The two pendulum modes are far below the trunk's modes (about 1 Hz against > 15 Hz).
    assert!(modes.modes[1].frequency_hz < 5.0 && modes.modes[2].frequency_hz > 10.0);
}

#[test]
fn residuals() {
    let sys = Thesis11Dof.linear_system();
    let modes = solve(&sys.mass, &sys.stiffness).unwrap();
    common::assert_residuals_below_1e_10(&sys, &modes);
}

#[test]
fn operating_point_is_an_equilibrium() {
    // Settled from the declared configuration (zero, springs unstressed) to K dq = -w, w
    // the weights on the vertical coordinates (the arms hang from the upper torso's z4 and
    // add theirs to it; hanging, they exert no torque).
    assert_eq!(Thesis11Dof::DECLARED_POINT, [0.0; N]);
    assert_eq!(Thesis11Dof::EQUILIBRIUM, Thesis11Dof::OPERATING_POINT);
    let dq = nalgebra::SVector::<f64, N>::from(Thesis11Dof::STATIC_DEFLECTION);
    let mut w = nalgebra::SVector::<f64, N>::zeros();
    for (i, m) in [(0, M1), (2, M2), (4, M3), (Z4, M4 + M6 + M7), (8, M5)] {
        w[i] = m * G;
    }
    let r = Thesis11Dof::STIFFNESS * dq + w;
    assert!(r.amax() <= 1e-9 * w.amax(), "K dq + w = {r}");
    assert_eq!((dq[TH1], dq[TH2]), (0.0, 0.0), "the arms still hang");
    let weight = (M1 + M2 + M3 + M4 + M5 + M6 + M7) * G;
    for i in 0..N {
        assert!(
            Thesis11Dof::GRADIENT[i].abs() <= 1e-9 * weight,
            "dV/d{} = {}",
            COORDS[i],
            Thesis11Dof::GRADIENT[i]
        );
    }
}
