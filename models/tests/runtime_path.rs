//! The run-time path (generated energy code, linearized with dual numbers when the program
//! runs) against the compile-time constants (the engine's interpreter, when it compiles),
//! and how the mass matrix follows a parameter.

mod common;

use common::{assert_matrix_rel, dm};
use humanvib::{LinearSystem, Model};
use humanvib_models::thesis::{Thesis9Dof, Thesis9DofParams, Thesis11Dof, Thesis11DofParams};
use nalgebra::DMatrix;

#[allow(clippy::too_many_arguments)]
fn assert_same_system(
    what: &str,
    rt: &LinearSystem,
    mass: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    damping: DMatrix<f64>,
    smass: DMatrix<f64>,
    sstiff: DMatrix<f64>,
    sdamp: DMatrix<f64>,
) {
    assert_matrix_rel(
        &format!("{what} MASS"),
        &rt.mass,
        &mass,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_matrix_rel(
        &format!("{what} STIFFNESS"),
        &rt.stiffness,
        &stiffness,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_matrix_rel(
        &format!("{what} DAMPING"),
        &rt.damping,
        &damping,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_matrix_rel(
        &format!("{what} SUPPORT_MASS"),
        &rt.support_mass,
        &smass,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_matrix_rel(
        &format!("{what} SUPPORT_STIFFNESS"),
        &rt.support_stiffness,
        &sstiff,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_matrix_rel(
        &format!("{what} SUPPORT_DAMPING"),
        &rt.support_damping,
        &sdamp,
        1e-12,
        1e-12 * 1e-3,
    );
}

#[test]
fn default_9dof_linearize_equals_the_constants() {
    let rt = Thesis9DofParams::default().linearize().unwrap();
    assert_same_system(
        "9-DOF",
        &rt,
        dm(&Thesis9Dof::MASS),
        dm(&Thesis9Dof::STIFFNESS),
        dm(&Thesis9Dof::DAMPING),
        dm(&Thesis9Dof::SUPPORT_MASS),
        dm(&Thesis9Dof::SUPPORT_STIFFNESS),
        dm(&Thesis9Dof::SUPPORT_DAMPING),
    );
    // The trait's two paths agree too.
    let ls = Thesis9Dof.linear_system();
    let ld = Thesis9Dof.linearize_default().unwrap();
    assert_matrix_rel("9-DOF trait MASS", &ld.mass, &ls.mass, 1e-12, 1e-12 * 1e-3);
    assert_matrix_rel(
        "9-DOF trait STIFFNESS",
        &ld.stiffness,
        &ls.stiffness,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_eq!(*rt.info, *Thesis9Dof.info());
}

#[test]
fn default_11dof_linearize_equals_the_constants() {
    let rt = Thesis11DofParams::default().linearize().unwrap();
    assert_same_system(
        "11-DOF",
        &rt,
        dm(&Thesis11Dof::MASS),
        dm(&Thesis11Dof::STIFFNESS),
        dm(&Thesis11Dof::DAMPING),
        dm(&Thesis11Dof::SUPPORT_MASS),
        dm(&Thesis11Dof::SUPPORT_STIFFNESS),
        dm(&Thesis11Dof::SUPPORT_DAMPING),
    );
    let ls = Thesis11Dof.linear_system();
    let ld = Thesis11Dof.linearize_default().unwrap();
    assert_matrix_rel("11-DOF trait MASS", &ld.mass, &ls.mass, 1e-12, 1e-12 * 1e-3);
    assert_matrix_rel(
        "11-DOF trait STIFFNESS",
        &ld.stiffness,
        &ls.stiffness,
        1e-12,
        1e-12 * 1e-3,
    );
    assert_eq!(*rt.info, *Thesis11Dof.info());
}

#[test]
fn defaults_are_the_written_values_in_si() {
    let p = Thesis9DofParams::default();
    assert_eq!((p.m1, p.m4, p.m5), (18.13, 14.76, 2.80));
    assert!((p.k1v - 209_860.0).abs() < 1e-6 && (p.k4h - 2_642_920.0).abs() < 1e-6);
    let p = Thesis11DofParams::default();
    assert_eq!((p.m4, p.m6, p.m7), (10.395, 2.092, 2.276));
    assert!((p.l1 - 0.312).abs() < 1e-15 && (p.l2 - 0.389).abs() < 1e-15);
}

/// Only the x4 and z4 diagonal entries hold m4, each once: doubling m4 moves those two by
/// m4 and leaves every other entry of M (and all of K, whose springs are linear) unchanged.
fn check_doubled_m4(
    what: &str,
    base: &LinearSystem,
    doubled: &LinearSystem,
    m4: f64,
    coords: &[&str],
) {
    let z4 = coords.iter().position(|c| *c == "z4").unwrap();
    let x4 = coords.iter().position(|c| *c == "x4").unwrap();
    let n = coords.len();
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (base.mass[(i, j)], doubled.mass[(i, j)]);
            let moved = i == j && (i == z4 || i == x4);
            let want = if moved { a + m4 } else { a };
            assert!(
                (b - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{what}: M[{}, {}] = {b} with m4 doubled, expected {want} (was {a})",
                coords[i],
                coords[j]
            );
        }
    }
    assert_matrix_rel(
        &format!("{what} K with m4 doubled"),
        &doubled.stiffness,
        &base.stiffness,
        1e-12,
        1e-12 * 1e-3,
    );
}

#[test]
fn doubling_m4_moves_only_the_x4_z4_masses_9dof() {
    let p = Thesis9DofParams::default();
    let q = Thesis9DofParams {
        m4: 2.0 * p.m4,
        ..p
    };
    let base = p.linearize().unwrap();
    let doubled = q.linearize().unwrap();
    check_doubled_m4("9-DOF", &base, &doubled, 14.76, &Thesis9Dof::COORDINATES);
}

#[test]
fn doubling_m4_moves_only_the_x4_z4_masses_11dof() {
    let p = Thesis11DofParams::default();
    let q = Thesis11DofParams {
        m4: 2.0 * p.m4,
        ..p
    };
    let base = p.linearize().unwrap();
    let doubled = q.linearize().unwrap();
    check_doubled_m4("11-DOF", &base, &doubled, 10.395, &Thesis11Dof::COORDINATES);
}

/// Run-time parameter values are checked as the compiler checks the literals.
#[test]
fn runtime_checks_catch_an_unsound_parameter_set() {
    // A negative upper-arm length turns the arms upside down: an inverted pendulum (today
    // reported as an unstable equilibrium in `th1`; a check of the parameter's sign, as the
    // compiler makes for literals, would name `l1`).
    let p = Thesis11DofParams {
        l1: -0.312,
        ..Thesis11DofParams::default()
    };
    let err = p.linearize().unwrap_err();
    assert_eq!(err.model, "thesis-11dof");
    assert!(!err.diagnostics.is_empty());
    let text = err.to_string();
    assert!(text.contains("th1") || text.contains("l1"), "{text}");
}
