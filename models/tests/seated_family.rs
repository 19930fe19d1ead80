//! The seated family of `examples/models/thesis-seated.hvm`, variant by variant, against
//! matrices assembled here by hand from the thesis's parameters.
//!
//! Masses: Table 3.7 (m4 = 14.76 kg with the arms lumped into the upper torso, the upper
//! torso alone m4 = 10.395 kg with the arms as a double pendulum). Springs: Table 3.6, the
//! back springs K4v, K4h to the fixed backrest; without a backrest, no K4v, K4h and instead
//! Table 3.4's K8h = 996.42 kN/m between x3 and x2. The pendulum arms' entries are the
//! Lagrangian's of a double pendulum hanging from the upper torso, both angles measured
//! from the vertical. Every spring's stretch is a difference of coordinates (the supports are
//! still), so its stiffness is k g g^T with g the stretch's gradient: the matrices are built
//! from that, and the natural frequencies are solved here (Cholesky of M, then a symmetric
//! eigen-solution of L^-1 K L^-T), not with humanvib's solver.

mod common;

use common::table_3_7::{G, L1, L2, M1, M2, M3, M4_ALONE, M4_LUMPED, M5, M6, M7};
use common::{COORDS_9, COORDS_11, assert_matrix_rel, dm};
use humanvib::Model;
use humanvib_models::thesis::{
    SeatedLumpedBackrest, SeatedLumpedBackrestDamped, SeatedLumpedBackrestParams, SeatedLumpedFree,
    SeatedLumpedFreeDamped, SeatedLumpedFreeParams, SeatedPendulumBackrest,
    SeatedPendulumBackrestDamped, SeatedPendulumFree, SeatedPendulumFreeDamped,
    SeatedPendulumFreeParams, Thesis9Dof, Thesis11Dof,
};
use nalgebra::{Cholesky, DMatrix, SymmetricEigen};

// Coordinates, in matrix order (th1, th2 with pendulum arms only).
const Z1: usize = 0;
const X1: usize = 1;
const Z2: usize = 2;
const X2: usize = 3;
const Z3: usize = 4;
const X3: usize = 5;
const Z4: usize = 6;
const X4: usize = 7;
const Z5: usize = 8;
const TH1: usize = 9;
const TH2: usize = 10;

// Table 3.6 (and Table 3.4's K8h), N/m.
const K1V: f64 = 209_860.0;
const K1H: f64 = 146_910.0;
const K2V: f64 = 2_140_370.0;
const K2H: f64 = 1_599_420.0;
const K21: f64 = 327_280.0;
const K32: f64 = 578_660.0;
const K42: f64 = 714_770.0;
const K43: f64 = 456_040.0;
const K34: f64 = 1_306_990.0;
const K54: f64 = 261_900.0;
const K4V: f64 = 793_070.0;
const K4H: f64 = 2_642_920.0;
const K8H: f64 = 996_420.0;

/// Stiffness-proportional damping of the damped variants, s: c = beta k.
const BETA: f64 = 3.7186e-3;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Arms {
    Lumped,
    Pendulum,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Backrest {
    With,
    Without,
}

fn dof(arms: Arms) -> usize {
    match arms {
        Arms::Lumped => 9,
        Arms::Pendulum => 11,
    }
}

/// The springs of a variant: constant and the stretch's gradient (coordinate, coefficient).
fn springs(backrest: Backrest) -> Vec<(f64, Vec<(usize, f64)>)> {
    let mut s = vec![
        (K1V, vec![(Z1, 1.0)]),             // legs.z - floor.z
        (K1H, vec![(X1, 1.0)]),             // legs.x - floor.x
        (K2V, vec![(Z2, 1.0)]),             // pelvis.z - seat.z
        (K2H, vec![(X2, 1.0)]),             // pelvis.x - seat.x
        (K21, vec![(X2, 1.0), (X1, -1.0)]), // pelvis.x - legs.x
        (K32, vec![(Z3, 1.0), (Z2, -1.0)]), // central_torso.z - pelvis.z
        (K42, vec![(Z4, 1.0), (Z2, -1.0)]), // upper_torso.z - pelvis.z
        (K43, vec![(Z4, 1.0), (Z3, -1.0)]), // upper_torso.z - central_torso.z
        (K34, vec![(X3, 1.0), (X4, -1.0)]), // central_torso.x - upper_torso.x
        (K54, vec![(Z5, 1.0), (Z4, -1.0)]), // head.z - upper_torso.z
    ];
    match backrest {
        Backrest::With => {
            s.push((K4V, vec![(Z4, 1.0)])); // upper_torso.z - backrest.z
            s.push((K4H, vec![(X4, 1.0)])); // upper_torso.x - backrest.x
        }
        Backrest::Without => {
            s.push((K8H, vec![(X3, 1.0), (X2, -1.0)])); // central_torso.x - pelvis.x
        }
    }
    s
}

/// The springs' stiffness matrix: sum of k g g^T.
fn spring_stiffness(arms: Arms, backrest: Backrest) -> DMatrix<f64> {
    let n = dof(arms);
    let mut k = DMatrix::zeros(n, n);
    for (c, grad) in springs(backrest) {
        for &(i, a) in &grad {
            for &(j, b) in &grad {
                k[(i, j)] += c * a * b;
            }
        }
    }
    k
}

/// The mass matrix at the operating point (arms hanging straight down).
fn mass(arms: Arms) -> DMatrix<f64> {
    let n = dof(arms);
    let mut m = DMatrix::zeros(n, n);
    let m4 = match arms {
        Arms::Lumped => M4_LUMPED,
        Arms::Pendulum => M4_ALONE,
    };
    for (i, v) in [
        (Z1, M1),
        (X1, M1),
        (Z2, M2),
        (X2, M2),
        (Z3, M3),
        (X3, M3),
        (Z4, m4),
        (X4, m4),
        (Z5, M5),
    ] {
        m[(i, i)] = v;
    }
    if arms == Arms::Pendulum {
        // Both arms move with the upper torso.
        m[(Z4, Z4)] += M6 + M7;
        m[(X4, X4)] += M6 + M7;
        let x4_th1 = M6 * L1 / 2.0 + M7 * L1;
        let x4_th2 = M7 * L2 / 2.0;
        let th1_th2 = M7 * L1 * L2 / 2.0;
        m[(X4, TH1)] = x4_th1;
        m[(TH1, X4)] = x4_th1;
        m[(X4, TH2)] = x4_th2;
        m[(TH2, X4)] = x4_th2;
        m[(TH1, TH1)] = M6 * L1 * L1 / 4.0 + M7 * L1 * L1;
        m[(TH1, TH2)] = th1_th2;
        m[(TH2, TH1)] = th1_th2;
        m[(TH2, TH2)] = M7 * L2 * L2 / 4.0;
    }
    m
}

/// The stiffness matrix: the springs', and gravity's on the arms' angles.
fn stiffness(arms: Arms, backrest: Backrest) -> DMatrix<f64> {
    let mut k = spring_stiffness(arms, backrest);
    if arms == Arms::Pendulum {
        k[(TH1, TH1)] += (M6 * L1 / 2.0 + M7 * L1) * G;
        k[(TH2, TH2)] += M7 * G * L2 / 2.0;
    }
    k
}

/// Natural frequencies in Hz, ascending: Cholesky M = L L^T, then the eigenvalues of the
/// symmetric L^-1 K L^-T.
fn frequencies_hz(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let l = Cholesky::new(m.clone())
        .expect("the hand-assembled mass matrix is positive definite")
        .l();
    let linv = l
        .clone()
        .try_inverse()
        .expect("a Cholesky factor is invertible");
    let a = &linv * k * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut f: Vec<f64> = SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        .map(|&lambda| {
            assert!(lambda > 0.0, "omega^2 = {lambda} is not positive");
            lambda.sqrt() / (2.0 * std::f64::consts::PI)
        })
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

/// A variant's matrices and frequencies against the hand-assembled ones.
fn check_variant(what: &str, model: &dyn Model, arms: Arms, backrest: Backrest) {
    let sys = model.linear_system();
    let coords: &[&str] = match arms {
        Arms::Lumped => &COORDS_9,
        Arms::Pendulum => &COORDS_11,
    };
    assert_eq!(sys.info.coordinates, coords, "{what}: coordinates");
    let m = mass(arms);
    let k = stiffness(arms, backrest);
    assert_matrix_rel(&format!("{what} MASS"), &sys.mass, &m, 1e-12, 1e-12);
    assert_matrix_rel(
        &format!("{what} STIFFNESS"),
        &sys.stiffness,
        &k,
        1e-12,
        1e-12,
    );

    let want = frequencies_hz(&m, &k);
    let got = sys.modes().expect("the variant's modes").frequencies_hz();
    assert_eq!(got.len(), want.len(), "{what}: number of modes");
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert!(
            (g - w).abs() <= 1e-9 * w,
            "{what}: mode {i}: {g} Hz vs {w} Hz by hand"
        );
    }
}

#[test]
fn seated_lumped_backrest_is_the_hand_assembled_system() {
    check_variant(
        "seated-lumped-backrest",
        &SeatedLumpedBackrest,
        Arms::Lumped,
        Backrest::With,
    );
}

#[test]
fn seated_pendulum_backrest_is_the_hand_assembled_system() {
    check_variant(
        "seated-pendulum-backrest",
        &SeatedPendulumBackrest,
        Arms::Pendulum,
        Backrest::With,
    );
}

#[test]
fn seated_lumped_free_is_the_hand_assembled_system() {
    check_variant(
        "seated-lumped-free",
        &SeatedLumpedFree,
        Arms::Lumped,
        Backrest::Without,
    );
}

#[test]
fn seated_pendulum_free_is_the_hand_assembled_system() {
    check_variant(
        "seated-pendulum-free",
        &SeatedPendulumFree,
        Arms::Pendulum,
        Backrest::Without,
    );
}

#[test]
fn names_and_sizes() {
    assert_eq!(SeatedLumpedBackrest::NAME, "seated-lumped-backrest");
    assert_eq!(SeatedPendulumBackrest::NAME, "seated-pendulum-backrest");
    assert_eq!(SeatedLumpedFree::NAME, "seated-lumped-free");
    assert_eq!(SeatedPendulumFree::NAME, "seated-pendulum-free");
    assert_eq!(SeatedLumpedBackrest::DOF, 9);
    assert_eq!(SeatedLumpedFree::DOF, 9);
    assert_eq!(SeatedPendulumBackrest::DOF, 11);
    assert_eq!(SeatedPendulumFree::DOF, 11);
    // Without a backrest there is no backrest support and K8h replaces K4v, K4h.
    assert_eq!(
        SeatedLumpedBackrest::SUPPORTS,
        ["seat", "backrest", "floor"]
    );
    assert_eq!(SeatedLumpedFree::SUPPORTS, ["seat", "floor"]);
    assert!(SeatedLumpedBackrest::SPRINGS.contains(&"k4v"));
    assert!(SeatedLumpedBackrest::SPRINGS.contains(&"k4h"));
    assert!(!SeatedLumpedBackrest::SPRINGS.contains(&"k8h"));
    assert!(SeatedLumpedFree::SPRINGS.contains(&"k8h"));
    assert!(!SeatedLumpedFree::SPRINGS.contains(&"k4v"));
    assert!(!SeatedLumpedFree::SPRINGS.contains(&"k4h"));
    assert_eq!(SeatedPendulumFree::SPRINGS, SeatedLumpedFree::SPRINGS);
}

#[test]
fn thesis_9dof_is_seated_lumped_backrest() {
    assert_eq!(Thesis9Dof::MASS, SeatedLumpedBackrest::MASS);
    assert_eq!(Thesis9Dof::STIFFNESS, SeatedLumpedBackrest::STIFFNESS);
    assert_eq!(Thesis9Dof::DAMPING, SeatedLumpedBackrest::DAMPING);
    assert_eq!(Thesis9Dof::SUPPORT_MASS, SeatedLumpedBackrest::SUPPORT_MASS);
    assert_eq!(
        Thesis9Dof::SUPPORT_STIFFNESS,
        SeatedLumpedBackrest::SUPPORT_STIFFNESS
    );
    assert_eq!(
        Thesis9Dof::SUPPORT_DAMPING,
        SeatedLumpedBackrest::SUPPORT_DAMPING
    );
    assert_eq!(Thesis9Dof::COORDINATES, SeatedLumpedBackrest::COORDINATES);
    assert_eq!(Thesis9Dof::SUPPORTS, SeatedLumpedBackrest::SUPPORTS);
    assert_eq!(Thesis9Dof::SPRINGS, SeatedLumpedBackrest::SPRINGS);
}

#[test]
fn thesis_11dof_is_seated_pendulum_backrest() {
    assert_eq!(Thesis11Dof::MASS, SeatedPendulumBackrest::MASS);
    assert_eq!(Thesis11Dof::STIFFNESS, SeatedPendulumBackrest::STIFFNESS);
    assert_eq!(Thesis11Dof::DAMPING, SeatedPendulumBackrest::DAMPING);
    assert_eq!(
        Thesis11Dof::SUPPORT_MASS,
        SeatedPendulumBackrest::SUPPORT_MASS
    );
    assert_eq!(
        Thesis11Dof::SUPPORT_STIFFNESS,
        SeatedPendulumBackrest::SUPPORT_STIFFNESS
    );
    assert_eq!(
        Thesis11Dof::SUPPORT_DAMPING,
        SeatedPendulumBackrest::SUPPORT_DAMPING
    );
    assert_eq!(
        Thesis11Dof::COORDINATES,
        SeatedPendulumBackrest::COORDINATES
    );
    assert_eq!(Thesis11Dof::SUPPORTS, SeatedPendulumBackrest::SUPPORTS);
    assert_eq!(Thesis11Dof::SPRINGS, SeatedPendulumBackrest::SPRINGS);
}

#[test]
fn undamped_variants_have_no_damping() {
    for (what, c) in [
        ("seated-lumped-backrest", dm(&SeatedLumpedBackrest::DAMPING)),
        ("seated-lumped-free", dm(&SeatedLumpedFree::DAMPING)),
        (
            "seated-pendulum-backrest",
            dm(&SeatedPendulumBackrest::DAMPING),
        ),
        ("seated-pendulum-free", dm(&SeatedPendulumFree::DAMPING)),
    ] {
        assert!(c.iter().all(|v| *v == 0.0), "{what}: DAMPING is not zero");
    }
}

/// A damped variant: M and K of its undamped twin, C = beta K_springs (gravity's stiffness
/// on the arms' angles is no spring and has no damper: C has no th1, th2 entries).
fn check_damped(what: &str, damped: &dyn Model, twin: &dyn Model, arms: Arms, backrest: Backrest) {
    let d = damped.linear_system();
    let t = twin.linear_system();
    assert_eq!(
        d.mass, t.mass,
        "{what}: MASS differs from the undamped twin"
    );
    assert_eq!(
        d.stiffness, t.stiffness,
        "{what}: STIFFNESS differs from the undamped twin"
    );
    let c = spring_stiffness(arms, backrest) * BETA;
    assert_matrix_rel(&format!("{what} DAMPING"), &d.damping, &c, 1e-12, 1e-12);
    if arms == Arms::Pendulum {
        for i in 0..d.dof() {
            for th in [TH1, TH2] {
                assert_eq!(d.damping[(th, i)], 0.0, "{what}: C[{th}, {i}]");
                assert_eq!(d.damping[(i, th)], 0.0, "{what}: C[{i}, {th}]");
            }
        }
    }
    // Damping does not enter the natural modes.
    assert_eq!(
        d.modes().unwrap().frequencies_hz(),
        t.modes().unwrap().frequencies_hz(),
        "{what}: frequencies"
    );
}

#[test]
fn damped_variants_are_their_twins_with_stiffness_proportional_damping() {
    check_damped(
        "seated-lumped-backrest-damped",
        &SeatedLumpedBackrestDamped,
        &SeatedLumpedBackrest,
        Arms::Lumped,
        Backrest::With,
    );
    check_damped(
        "seated-pendulum-backrest-damped",
        &SeatedPendulumBackrestDamped,
        &SeatedPendulumBackrest,
        Arms::Pendulum,
        Backrest::With,
    );
    check_damped(
        "seated-lumped-free-damped",
        &SeatedLumpedFreeDamped,
        &SeatedLumpedFree,
        Arms::Lumped,
        Backrest::Without,
    );
    check_damped(
        "seated-pendulum-free-damped",
        &SeatedPendulumFreeDamped,
        &SeatedPendulumFree,
        Arms::Pendulum,
        Backrest::Without,
    );
}

/// The run-time side of the checks (docs/diagnostics.md): other parameter values are
/// checked again, and a `ModelError` lists what is wrong.
#[test]
fn run_time_linearize_rechecks_values_and_matrices() {
    // The default values linearize to the compile-time constants.
    let sys = SeatedLumpedFreeParams::default().linearize().unwrap();
    assert_matrix_rel(
        "seated-lumped-free run-time MASS",
        &sys.mass,
        &dm(&SeatedLumpedFree::MASS),
        1e-12,
        1e-12,
    );

    // A spring constant of zero is refused before anything is linearized.
    let zero = SeatedLumpedFreeParams {
        k8h: 0.0,
        ..Default::default()
    };
    let e = zero.linearize().unwrap_err();
    assert_eq!(e.model, "seated-lumped-free");
    assert_eq!(e.diagnostics.len(), 1);
    assert_eq!(
        e.diagnostics[0].message,
        "parameter `k8h` must be finite and positive, but it is 0"
    );

    // A K8h too weak to matter leaves the torso's fore-and-aft free mode of
    // runtime/tests/ui/free_mode_seated_without_k8h.rs: the matrix checks find it at run time.
    let weak = SeatedPendulumFreeParams {
        k8h: 1e-9,
        ..Default::default()
    };
    let e = weak.linearize().unwrap_err();
    assert_eq!(e.model, "seated-pendulum-free");
    assert_eq!(e.diagnostics.len(), 1, "{e}");
    assert_eq!(
        e.diagnostics[0].message,
        "the model has a free (zero-stiffness) mode: `x4`, `x3` can move without any spring resisting"
    );
    assert_eq!(
        e.to_string(),
        "model `seated-pendulum-free` is not sound:\n  - the model has a free (zero-stiffness) mode: \
         `x4`, `x3` can move without any spring resisting (help: add a spring that holds them, \
         or write `allow free_modes;` if the model is meant to float)"
    );

    // A negative mass is refused too.
    let e = SeatedLumpedBackrestParams {
        m2: -8.06,
        ..Default::default()
    }
    .linearize()
    .unwrap_err();
    assert_eq!(
        e.diagnostics[0].message,
        "parameter `m2` must be finite and positive, but it is -8.06"
    );
}
