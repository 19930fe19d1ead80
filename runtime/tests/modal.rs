//! Tests of the generalized eigen-solver `humanvib::modal`.
//!
//! Expected values come from closed forms (single DOF, two-mass chain,
//! diagonal and free systems), from matrix identities (trace of `M⁻¹K`,
//! `ΦᵀMΦ = I`) or from the definition of an eigenpair, never from the
//! solver's own output.

use std::f64::consts::TAU;

use humanvib::modal::{MatrixKind, ModalError, Modes, SolveOptions, solve, solve_with};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

#[path = "common/badly_scaled.rs"]
mod badly_scaled;
use badly_scaled::{badly_scaled_system, spring};

fn matrix(n: usize, rows: &[f64]) -> DMatrix<f64> {
    DMatrix::from_row_slice(n, n, rows)
}

fn relative_error(actual: f64, expected: f64) -> f64 {
    (actual - expected).abs() / expected.abs()
}

/// `max |φᵢᵀ M φⱼ - δᵢⱼ|`.
fn orthonormality_error(mass: &DMatrix<f64>, modes: &Modes) -> f64 {
    let mut worst = 0.0_f64;
    for (i, a) in modes.modes.iter().enumerate() {
        for (j, b) in modes.modes.iter().enumerate() {
            let target = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((a.shape.dot(&(mass * &b.shape)) - target).abs());
        }
    }
    worst
}

/// `‖Kφ - λMφ‖ / max(‖Kφ‖, |λ| ‖Mφ‖)`, recomputed here from the definition.
fn residual(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>, lambda: f64, phi: &DVector<f64>) -> f64 {
    let k_phi = stiffness * phi;
    let m_phi = mass * phi;
    let denominator = k_phi.norm().max(lambda.abs() * m_phi.norm());
    (&k_phi - &m_phi * lambda).norm() / denominator
}

fn check_unit_shapes(modes: &Modes) {
    for mode in &modes.modes {
        let peak = mode.unit_shape.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        assert_eq!(peak, 1.0);
        let first = mode.unit_shape.iter().position(|v| v.abs() == 1.0).unwrap();
        assert_eq!(mode.unit_shape[first], 1.0, "peak entry must be +1");
        // unit_shape is the shape scaled by a positive factor.
        let factor = mode.shape[first];
        assert!(factor > 0.0);
        for (u, s) in mode.unit_shape.iter().zip(mode.shape.iter()) {
            assert!((u * factor - s).abs() <= 1e-14 * factor.abs());
        }
    }
}

#[test]
fn single_dof_frequency_is_sqrt_k_over_m() {
    let (m, k) = (2.5, 1000.0);
    let modes = solve(&matrix(1, &[m]), &matrix(1, &[k])).unwrap();
    assert_eq!(modes.len(), 1);
    assert!(!modes.is_empty());
    let mode = &modes.modes[0];
    let omega = (k / m).sqrt(); // 20 rad/s
    assert!(relative_error(mode.eigenvalue, k / m) < 1e-15);
    assert!(relative_error(mode.omega, omega) < 1e-15);
    assert!(relative_error(mode.frequency_hz, omega / TAU) < 1e-15);
    assert!(relative_error(modes.frequencies_hz()[0], 20.0 / TAU) < 1e-15);
    // φᵀ m φ = 1  →  φ = 1/√m.
    assert!(relative_error(mode.shape[0], 1.0 / m.sqrt()) < 1e-15);
    assert_eq!(mode.unit_shape[0], 1.0);
    assert!(mode.residual < 1e-15);
    assert_eq!(modes.max_residual(), mode.residual);
}

#[test]
fn two_mass_chain_matches_closed_form() {
    // ground -k1- m1 -k2- m2
    let (m1, m2, k1, k2) = (3.0, 0.7, 2.0e4, 5.0e3);
    let mass = matrix(2, &[m1, 0.0, 0.0, m2]);
    let stiffness = matrix(2, &[k1 + k2, -k2, -k2, k2]);
    let modes = solve(&mass, &stiffness).unwrap();

    // det(K - λM) = m1 m2 λ² - (m1 k2 + m2 (k1 + k2)) λ + k1 k2 = 0.
    let a = m1 * m2;
    let b = m1 * k2 + m2 * (k1 + k2);
    let c = k1 * k2;
    let root = (b * b - 4.0 * a * c).sqrt();
    let expected = [(b - root) / (2.0 * a), (b + root) / (2.0 * a)];
    assert_eq!(modes.len(), 2);
    for (mode, lambda) in modes.modes.iter().zip(expected) {
        assert!(relative_error(mode.eigenvalue, lambda) < 1e-12);
        assert!(relative_error(mode.frequency_hz, lambda.sqrt() / TAU) < 1e-12);
        // First row of (K - λM) φ = 0: φ2/φ1 = (k1 + k2 - λ m1) / k2.
        let ratio = (k1 + k2 - lambda * m1) / k2;
        assert!((mode.shape[1] / mode.shape[0] - ratio).abs() < 1e-10 * ratio.abs().max(1.0));
        assert!(mode.residual < 1e-13);
    }
    // In-phase first mode, out-of-phase second mode.
    assert!(modes.modes[0].unit_shape.iter().all(|&v| v > 0.0));
    assert!(modes.modes[1].unit_shape[0] * modes.modes[1].unit_shape[1] < 0.0);
    assert!(orthonormality_error(&mass, &modes) < 1e-13);
    check_unit_shapes(&modes);
}

#[test]
fn diagonal_system_gives_sorted_k_over_m_and_unit_vectors() {
    let masses = [2.0, 1.0, 4.0, 0.5];
    let springs = [800.0, 100.0, 100.0, 50.0];
    // k/m = 400, 100, 25, 100: two equal eigenvalues on purpose.
    let mass = DMatrix::from_diagonal(&DVector::from_row_slice(&masses));
    let stiffness = DMatrix::from_diagonal(&DVector::from_row_slice(&springs));
    let modes = solve(&mass, &stiffness).unwrap();
    let eigenvalues: Vec<f64> = modes.modes.iter().map(|m| m.eigenvalue).collect();
    for (got, want) in eigenvalues.iter().zip([25.0, 100.0, 100.0, 400.0]) {
        assert!(relative_error(*got, want) < 1e-14, "{eigenvalues:?}");
    }
    // Coordinates 2 (25) and 0 (400) are unique: pure unit vectors.
    for (mode, coordinate) in [(0, 2), (3, 0)] {
        let unit = &modes.modes[mode].unit_shape;
        for (i, v) in unit.iter().enumerate() {
            let want = if i == coordinate { 1.0 } else { 0.0 };
            assert!((v - want).abs() < 1e-12, "mode {mode}: {unit}");
        }
        assert!(
            relative_error(
                modes.modes[mode].shape[coordinate],
                1.0 / masses[coordinate].sqrt()
            ) < 1e-14
        );
    }
    // The repeated eigenvalue: two M-orthonormal shapes spanning coordinates 1 and 3.
    for mode in &modes.modes[1..3] {
        assert!(mode.shape[0].abs() < 1e-12 && mode.shape[2].abs() < 1e-12);
    }
    assert!(orthonormality_error(&mass, &modes) < 1e-13);
    check_unit_shapes(&modes);
}

#[test]
fn free_system_has_an_exact_zero_frequency_mode() {
    // m1 -k- m2 with no ground spring: rigid-body mode plus
    // ω² = k (1/m1 + 1/m2).
    let (m1, m2, k) = (3.0, 1.5, 900.0);
    let mass = matrix(2, &[m1, 0.0, 0.0, m2]);
    let stiffness = matrix(2, &[k, -k, -k, k]);
    let modes = solve(&mass, &stiffness).expect("a free mode is not an error");
    let rigid = &modes.modes[0];
    assert_eq!(rigid.eigenvalue, 0.0);
    assert_eq!(rigid.omega, 0.0);
    assert_eq!(rigid.frequency_hz, 0.0);
    assert!((rigid.unit_shape[0] - 1.0).abs() < 1e-12 && (rigid.unit_shape[1] - 1.0).abs() < 1e-12);
    assert!(rigid.residual < 1e-6);
    let lambda = k * (1.0 / m1 + 1.0 / m2);
    assert!(relative_error(modes.modes[1].eigenvalue, lambda) < 1e-12);
    assert!(modes.frequencies_hz().iter().all(|f| !f.is_nan()));
    assert!(orthonormality_error(&mass, &modes) < 1e-12);
}

#[test]
fn free_three_mass_chain_reports_zero_and_no_nan() {
    // Rounding may make the rigid-body eigenvalue slightly negative.
    let (m, k) = (0.3, 7.0e5);
    let mass = matrix(3, &[m, 0.0, 0.0, 0.0, m, 0.0, 0.0, 0.0, m]);
    let stiffness = matrix(3, &[k, -k, 0.0, -k, 2.0 * k, -k, 0.0, -k, k]);
    let modes = solve(&mass, &stiffness).unwrap();
    assert_eq!(modes.modes[0].frequency_hz, 0.0);
    // Closed form of the free chain: ω² = k/m (2 - 2 cos(jπ/3)) = k/m, 3k/m.
    assert!(relative_error(modes.modes[1].eigenvalue, k / m) < 1e-12);
    assert!(relative_error(modes.modes[2].eigenvalue, 3.0 * k / m) < 1e-12);
    for mode in &modes.modes {
        assert!(mode.omega.is_finite() && mode.residual.is_finite());
    }
}

#[test]
fn zero_stiffness_gives_only_free_modes() {
    let mass = matrix(2, &[1.0, 0.2, 0.2, 2.0]);
    let modes = solve(&mass, &DMatrix::zeros(2, 2)).unwrap();
    assert_eq!(modes.frequencies_hz(), vec![0.0, 0.0]);
    assert_eq!(modes.max_residual(), 0.0);
    assert!(orthonormality_error(&mass, &modes) < 1e-14);
}

#[test]
fn negative_stiffness_is_unstable() {
    let mass = matrix(2, &[2.0, 0.0, 0.0, 1.0]);
    let stiffness = matrix(2, &[-10.0, 0.0, 0.0, 40.0]);
    match solve(&mass, &stiffness) {
        Err(ModalError::Unstable { mode, eigenvalue }) => {
            assert_eq!(mode, 0);
            assert!(relative_error(eigenvalue, -5.0) < 1e-14);
        }
        other => panic!("expected Unstable, got {other:?}"),
    }
    // A negative spring inside a chain: K = [[k1 + k2, -k2], [-k2, k2]] with
    // k1 < 0 has det = k1 k2 < 0, so one negative eigenvalue.
    let stiffness = matrix(2, &[-50.0 + 100.0, -100.0, -100.0, 100.0]);
    let error = solve(&mass, &stiffness).unwrap_err();
    assert!(matches!(error, ModalError::Unstable { mode: 0, eigenvalue } if eigenvalue < 0.0));
    assert!(error.to_string().contains("unstable"));
}

#[test]
fn singular_mass_names_the_coordinate() {
    let stiffness = DMatrix::identity(3, 3) * 100.0;
    // Massless coordinate 1.
    let mass = matrix(3, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
    assert_eq!(
        solve(&mass, &stiffness),
        Err(ModalError::MassNotPositiveDefinite {
            index: 1,
            pivot: 0.0
        })
    );
    // Row 2 duplicates row 1: the factorization breaks down at row 2.
    let mass = matrix(3, &[2.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0]);
    let error = solve(&mass, &stiffness).unwrap_err();
    assert!(
        matches!(error, ModalError::MassNotPositiveDefinite { index: 2, pivot } if pivot.abs() < 1e-15),
        "{error:?}"
    );
    assert!(error.to_string().contains("coordinate 2"));
    // Indefinite: det [[1, 2], [2, 1]] < 0, pivot 1 - 4 = -3 at row 1.
    let error = solve(&matrix(2, &[1.0, 2.0, 2.0, 1.0]), &DMatrix::identity(2, 2)).unwrap_err();
    assert_eq!(
        error,
        ModalError::MassNotPositiveDefinite {
            index: 1,
            pivot: -3.0
        }
    );
    // Negative mass on coordinate 0.
    let error = solve(&matrix(1, &[-1.0]), &matrix(1, &[1.0])).unwrap_err();
    assert!(matches!(
        error,
        ModalError::MassNotPositiveDefinite { index: 0, .. }
    ));
}

#[test]
fn asymmetric_matrices_name_matrix_and_worst_entry() {
    let mass = DMatrix::identity(3, 3);
    let mut stiffness = matrix(3, &[10.0, 1.0, 5.0, 1.0, 10.0, 0.0, 4.0, 0.0, 10.0]);
    stiffness[(1, 2)] = 0.01; // a smaller asymmetry than (0, 2) vs (2, 0)
    match solve(&mass, &stiffness) {
        Err(ModalError::NotSymmetric {
            matrix,
            row,
            col,
            value,
            mirror,
            ..
        }) => {
            assert_eq!((matrix, row, col), (MatrixKind::Stiffness, 0, 2));
            assert_eq!((value, mirror), (5.0, 4.0));
        }
        other => panic!("expected NotSymmetric, got {other:?}"),
    }
    let mut mass = DMatrix::identity(3, 3);
    mass[(2, 1)] = 0.3;
    let error = solve(&mass, &DMatrix::identity(3, 3)).unwrap_err();
    assert!(matches!(
        error,
        ModalError::NotSymmetric {
            matrix: MatrixKind::Mass,
            row: 1,
            col: 2,
            ..
        }
    ));
    let message = error.to_string();
    assert!(
        message.contains("mass matrix") && message.contains("(1, 2)"),
        "{message}"
    );
}

#[test]
fn round_off_asymmetry_is_accepted() {
    let mass = DMatrix::identity(2, 2);
    let stiffness = matrix(2, &[2.0e6, -1.0e6, -1.0e6 * (1.0 + 1e-14), 1.0e6]);
    assert!(solve(&mass, &stiffness).is_ok());
    // A stricter tolerance rejects it.
    let strict = SolveOptions {
        symmetry_tolerance: 1e-15,
        ..SolveOptions::default()
    };
    assert!(matches!(
        solve_with(&mass, &stiffness, &strict),
        Err(ModalError::NotSymmetric { .. })
    ));
}

#[test]
fn non_finite_entries_are_errors() {
    let good = DMatrix::identity(2, 2);
    let mut bad = DMatrix::identity(2, 2);
    bad[(1, 0)] = f64::NAN;
    let at_1_0 = |matrix| {
        Err(ModalError::NonFinite {
            matrix,
            row: 1,
            col: 0,
        })
    };
    assert_eq!(solve(&good, &bad), at_1_0(MatrixKind::Stiffness));
    bad[(1, 0)] = f64::INFINITY;
    assert_eq!(solve(&bad, &good), at_1_0(MatrixKind::Mass));
    bad[(1, 0)] = 0.0;
    bad[(0, 0)] = f64::NEG_INFINITY;
    assert!(solve(&good, &bad).is_err());
}

#[test]
fn shape_errors() {
    let two = DMatrix::<f64>::identity(2, 2);
    let three = DMatrix::<f64>::identity(3, 3);
    assert_eq!(
        solve(&two, &three),
        Err(ModalError::SizeMismatch {
            mass: 2,
            stiffness: 3
        })
    );
    assert_eq!(
        solve(&two, &DMatrix::zeros(2, 3)),
        Err(ModalError::NotSquare {
            matrix: MatrixKind::Stiffness,
            rows: 2,
            cols: 3
        })
    );
    assert!(matches!(
        solve(&DMatrix::zeros(0, 2), &two),
        Err(ModalError::NotSquare {
            matrix: MatrixKind::Mass,
            ..
        })
    ));
    assert_eq!(
        solve(&DMatrix::zeros(0, 0), &DMatrix::zeros(0, 0)),
        Err(ModalError::Empty)
    );
    assert!(matches!(
        solve(&DMatrix::zeros(0, 0), &two),
        Err(ModalError::SizeMismatch { .. })
    ));
}

#[test]
fn extreme_magnitudes_give_overflow_or_exact_modes() {
    let huge = matrix(2, &[1e300, 0.0, 0.0, 1e300]);
    let tiny = matrix(2, &[1e-300, 0.0, 0.0, 1e-300]);
    let chain = matrix(2, &[2e300, -1e300, -1e300, 1e300]);
    // ω² = K / M of about 1e600 is beyond double precision.
    assert_eq!(solve(&tiny, &chain), Err(ModalError::Overflow));
    assert_eq!(solve(&tiny, &huge), Err(ModalError::Overflow));
    // ω² = 1e-600 is below the smallest double: both modes at 0, still mass-normalized.
    let modes = solve(&huge, &tiny).unwrap();
    assert_eq!(modes.modes.len(), 2);
    for mode in &modes.modes {
        assert!(
            mode.eigenvalue.abs() < f64::MIN_POSITIVE,
            "{}",
            mode.eigenvalue
        );
        assert!(mode.shape.iter().all(|v| v.is_finite()));
    }
    assert!(orthonormality_error(&huge, &modes) < 1e-12);
    // K = M: every ω² is 1, whatever the scale.
    let modes = solve(&chain, &chain).unwrap();
    assert_eq!(modes.modes.len(), 2);
    for mode in &modes.modes {
        assert!(
            relative_error(mode.eigenvalue, 1.0) < 1e-12,
            "{}",
            mode.eigenvalue
        );
    }
    assert!(orthonormality_error(&chain, &modes) < 1e-12);
}

#[test]
fn iteration_cap_gives_no_convergence() {
    // A 3-DOF chain needs more than one QR iteration.
    let mass = DMatrix::identity(3, 3);
    let stiffness = matrix(3, &[2.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.0, 2.0]);
    let capped = SolveOptions {
        max_iterations: 1,
        ..SolveOptions::default()
    };
    assert_eq!(
        solve_with(&mass, &stiffness, &capped),
        Err(ModalError::NoConvergence { iterations: 1 })
    );
    let unbounded = SolveOptions {
        max_iterations: 0,
        ..SolveOptions::default()
    };
    assert!(matches!(
        solve_with(&mass, &stiffness, &unbounded),
        Err(ModalError::InvalidOption {
            option: "max_iterations",
            ..
        })
    ));
    let negative = SolveOptions {
        symmetry_tolerance: -1.0,
        ..SolveOptions::default()
    };
    assert!(matches!(
        solve_with(&mass, &stiffness, &negative),
        Err(ModalError::InvalidOption {
            option: "symmetry_tolerance",
            ..
        })
    ));
    // Chain of 3: λ = 2 - 2 cos(jπ/4), j = 1, 2, 3.
    let modes = solve(&mass, &stiffness).unwrap();
    for (j, mode) in modes.modes.iter().enumerate() {
        let lambda = 2.0 - 2.0 * (((j + 1) as f64) * std::f64::consts::PI / 4.0).cos();
        assert!(relative_error(mode.eigenvalue, lambda) < 1e-13);
    }
}

#[test]
fn errors_have_user_facing_messages_that_name_the_culprit() {
    let cases = [
        (ModalError::Empty, "empty (0×0)"),
        (
            ModalError::SizeMismatch {
                mass: 2,
                stiffness: 3,
            },
            "mass matrix is 2×2 but the stiffness matrix is 3×3",
        ),
        (
            ModalError::NoConvergence { iterations: 5 },
            "did not converge within 5 iterations",
        ),
        (ModalError::Overflow, "overflowed"),
        (
            ModalError::NonFinite {
                matrix: MatrixKind::Stiffness,
                row: 3,
                col: 4,
            },
            "stiffness matrix has a non-finite entry (NaN or infinity) at row 3, column 4",
        ),
        (
            ModalError::NotSquare {
                matrix: MatrixKind::Mass,
                rows: 2,
                cols: 3,
            },
            "mass matrix is 2×3",
        ),
        (
            ModalError::NotSymmetric {
                matrix: MatrixKind::Stiffness,
                row: 0,
                col: 1,
                value: 1.0,
                mirror: 2.0,
                asymmetry: 0.5,
                tolerance: 1e-10,
            },
            "stiffness matrix is not symmetric: entry (0, 1) is 1 but entry (1, 0) is 2",
        ),
        (
            ModalError::MassNotPositiveDefinite {
                index: 1,
                pivot: -2.0,
            },
            "coordinate 1 has no mass of its own (pivot -2e0 at row 1)",
        ),
        (
            ModalError::Unstable {
                mode: 0,
                eigenvalue: -4.0,
            },
            "mode 0 has eigenvalue ω² = -4e0 rad²/s²",
        ),
        (
            ModalError::InvalidOption {
                option: "max_iterations",
                requirement: "must be at least 1",
            },
            "`max_iterations`: must be at least 1",
        ),
    ];
    for (error, culprit) in cases {
        let boxed: Box<dyn std::error::Error> = Box::new(error.clone());
        let message = boxed.to_string();
        assert!(message.contains(culprit), "{message:?} lacks {culprit:?}");
    }
}

#[test]
fn badly_scaled_system_has_small_residuals_and_orthonormal_modes() {
    let (mass, stiffness) = badly_scaled_system();
    let modes = solve(&mass, &stiffness).unwrap();
    assert_eq!(modes.len(), 11);
    for (j, mode) in modes.modes.iter().enumerate() {
        let independent = residual(&mass, &stiffness, mode.eigenvalue, &mode.shape);
        assert!(independent < 1e-10, "mode {j}: residual {independent:e}");
        assert!(
            mode.residual < 1e-10,
            "mode {j}: reported {:e}",
            mode.residual
        );
        assert!(mode.eigenvalue > 0.0);
    }
    assert!(modes.max_residual() < 1e-10);
    let orthonormality = orthonormality_error(&mass, &modes);
    assert!(orthonormality < 1e-10, "{orthonormality:e}");
    // The spectrum spans the two scales: rotations near 10/0.27 rad²/s²,
    // translations up to ~1e6/0.1.
    assert!(modes.modes[0].eigenvalue < 1e3);
    assert!(modes.modes[10].eigenvalue > 1e6);
    check_unit_shapes(&modes);
    // Σλ = trace(M⁻¹K).
    let trace = mass.clone().lu().solve(&stiffness).unwrap().trace();
    let sum: f64 = modes.modes.iter().map(|m| m.eigenvalue).sum();
    assert!(relative_error(sum, trace) < 1e-12);
}

#[test]
fn repeated_frequencies_in_a_badly_scaled_system_stay_orthonormal() {
    // Two identical, uncoupled copies of a stiff translation levered onto a
    // soft rotation: every eigenvalue is double.
    let mut mass = DMatrix::zeros(4, 4);
    let mut stiffness = DMatrix::zeros(4, 4);
    for base in [0, 2] {
        mass[(base, base)] = 0.2;
        mass[(base + 1, base + 1)] = 0.09;
        spring(&mut stiffness, 2.0e6, base, Some((base + 1, 2.0e-3)));
        spring(&mut stiffness, 12.0, base + 1, None);
    }
    let modes = solve(&mass, &stiffness).unwrap();
    // Closed form of one copy: the 2×2 quadratic, as in the chain test.
    let (low, high) = two_dof_roots(2.0e6, -2.0e6 * 2.0e-3, 2.0e6 * 4.0e-6 + 12.0, 0.2, 0.09);
    for (j, want) in [low, low, high, high].into_iter().enumerate() {
        assert!(
            relative_error(modes.modes[j].eigenvalue, want) < 1e-11,
            "mode {j}"
        );
        assert!(modes.modes[j].residual < 1e-10);
    }
    assert!(orthonormality_error(&mass, &modes) < 1e-10);
}

#[test]
fn refinement_can_be_disabled() {
    let (mass, stiffness) = badly_scaled_system();
    let plain = SolveOptions {
        refinement_steps: 0,
        ..SolveOptions::default()
    };
    let unrefined = solve_with(&mass, &stiffness, &plain).unwrap();
    let refined = solve(&mass, &stiffness).unwrap();
    assert!(refined.max_residual() <= unrefined.max_residual());
    for (a, b) in unrefined.modes.iter().zip(&refined.modes) {
        assert!(relative_error(a.eigenvalue, b.eigenvalue) < 1e-6);
    }
}

/// `n×n` matrices from flat random entries: SPD mass `C Cᵀ + diag(m)` and
/// symmetric positive definite stiffness `B Bᵀ + diag(k)`.
fn random_system(
    n: usize,
    c: &[f64],
    m: &[f64],
    b: &[f64],
    k: &[f64],
) -> (DMatrix<f64>, DMatrix<f64>) {
    let c = DMatrix::from_row_slice(n, n, &c[..n * n]);
    let b = DMatrix::from_row_slice(n, n, &b[..n * n]);
    let mass = &c * c.transpose() + DMatrix::from_diagonal(&DVector::from_row_slice(&m[..n]));
    let stiffness = &b * b.transpose() + DMatrix::from_diagonal(&DVector::from_row_slice(&k[..n]));
    (mass, stiffness)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_spd_systems_are_solved_exactly(
        n in 1usize..=8,
        c in prop::collection::vec(-2.0f64..2.0, 64),
        m in prop::collection::vec(0.1f64..10.0, 8),
        b in prop::collection::vec(-2.0f64..2.0, 64),
        k in prop::collection::vec(0.1f64..10.0, 8),
    ) {
        let (mass, stiffness) = random_system(n, &c, &m, &b, &k);
        let modes = solve(&mass, &stiffness).unwrap();
        prop_assert_eq!(modes.len(), n);
        for mode in &modes.modes {
            let r = residual(&mass, &stiffness, mode.eigenvalue, &mode.shape);
            prop_assert!(r < 1e-10, "residual {:e}", r);
            prop_assert!(mode.eigenvalue > 0.0);
            prop_assert!((mode.omega * mode.omega - mode.eigenvalue).abs() <= 1e-12 * mode.eigenvalue);
        }
        for pair in modes.modes.windows(2) {
            prop_assert!(pair[0].eigenvalue <= pair[1].eigenvalue);
            prop_assert!(pair[0].frequency_hz <= pair[1].frequency_hz);
        }
        let orthonormality = orthonormality_error(&mass, &modes);
        prop_assert!(orthonormality < 1e-10, "ΦᵀMΦ - I: {:e}", orthonormality);
        for mode in &modes.modes {
            let peak = mode.unit_shape.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            prop_assert_eq!(peak, 1.0);
            prop_assert!(mode.unit_shape.iter().any(|&v| v == 1.0));
        }
        // Second method: Σλ = trace(M⁻¹K), with M⁻¹K from an LU solve.
        let trace = mass.clone().lu().solve(&stiffness).unwrap().trace();
        let sum: f64 = modes.modes.iter().map(|m| m.eigenvalue).sum();
        prop_assert!(relative_error(sum, trace) < 1e-9, "Σλ {} vs trace {}", sum, trace);
    }
}

/// Lowest eigenvalue of `[[k11, k12], [k12, k22]] φ = λ diag(m1, m2) φ`
/// as det / (m1 m2 λ_high), which avoids the quadratic formula's
/// cancellation for widely separated roots.
fn two_dof_roots(k11: f64, k12: f64, k22: f64, m1: f64, m2: f64) -> (f64, f64) {
    let b = k11 * m2 + k22 * m1;
    let det = k11 * k22 - k12 * k12;
    let high = (b + (b * b - 4.0 * m1 * m2 * det).sqrt()) / (2.0 * m1 * m2);
    (det / (m1 * m2 * high), high)
}

#[test]
fn very_soft_mode_beside_a_very_stiff_one_is_resolved_not_zeroed() {
    // λ_low / λ_high ≈ 1e-12, far inside the 1e-9 round-off band: the
    // refined eigenvalue is certified by its error bound, so it stays.
    let (k, r, soft, m1, m2) = (1.0e10, 1.0e-3, 0.05, 0.1, 0.1);
    let (k11, k12, k22) = (k, -k * r, k * r * r + soft);
    let mass = matrix(2, &[m1, 0.0, 0.0, m2]);
    let stiffness = matrix(2, &[k11, k12, k12, k22]);
    let modes = solve(&mass, &stiffness).unwrap();
    let (low, high) = two_dof_roots(k11, k12, k22, m1, m2);
    assert!(
        relative_error(modes.modes[0].eigenvalue, low) < 1e-6,
        "{:e} vs {low:e}",
        modes.modes[0].eigenvalue
    );
    assert!(relative_error(modes.modes[1].eigenvalue, high) < 1e-12);
    assert!(modes.modes[0].frequency_hz > 0.0);
}

#[test]
fn badly_scaled_free_system_has_an_exact_zero() {
    // u0 -1e6 N/m- u1 -lever 1e6 N/m, 3 mm- θ2, nothing to ground: the
    // shape u0 = u1 = 3 mm · θ2 costs no energy.
    let mut stiffness = DMatrix::zeros(3, 3);
    spring(&mut stiffness, 1.0e6, 0, Some((1, 1.0)));
    spring(&mut stiffness, 1.0e6, 1, Some((2, 3.0e-3)));
    let mass = DMatrix::from_diagonal(&DVector::from_row_slice(&[0.1, 20.0, 0.09]));
    let modes = solve(&mass, &stiffness).unwrap();
    let rigid = &modes.modes[0];
    assert_eq!(rigid.frequency_hz, 0.0);
    let expected = [1.0, 1.0, 1.0 / 3.0e-3];
    let peak = expected[2];
    for (u, e) in rigid.unit_shape.iter().zip(expected) {
        assert!((u - e / peak).abs() < 1e-9, "{}", rigid.unit_shape);
    }
    assert!(modes.modes[1].eigenvalue > 0.0);
    assert!(orthonormality_error(&mass, &modes) < 1e-10);
}
