//! The nonlinear equations of motion of the generated models (`Params::motion`) against
//! their linearization (the compile-time constants): a second method for both. At the
//! static equilibrium of the written potential the generalized forces vanish, and the
//! derivatives of `f`, by central differences, are the linearization's:
//! df/dq = -K, df/dq' = -C, df/du = -Ku, df/du' = -Cu, df/du'' = -Mu, and M(q) = M.

#[path = "../../macros/engine/tests/support/parts.rs"]
mod parts;

use humanvib::motion::{MotionState, StateError};
use humanvib_core::equilibrium::{SettleOptions, settle};
use humanvib_models::thesis::{SeatedPendulumBackrestDamped, SeatedPendulumBackrestDampedParams};
use nalgebra::{DMatrix, SMatrix};
use parts::{Parts, view};

type Model = SeatedPendulumBackrestDamped;
const N: usize = 11;
const S: usize = 6;

fn dm<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

/// The equations of motion at the state `x`.
fn motion_at(p: &SeatedPendulumBackrestDampedParams, x: &Parts) -> humanvib::motion::Motion {
    p.motion(&view(x)).expect("a valid state")
}

fn force(p: &SeatedPendulumBackrestDampedParams, x: &Parts) -> nalgebra::DVector<f64> {
    motion_at(p, x).force
}

/// df/d(part) by central differences with step `h` (relative to 1).
fn jacobian(p: &SeatedPendulumBackrestDampedParams, at: &Parts, part: usize) -> DMatrix<f64> {
    let cols = at[part].len();
    let mut j = DMatrix::zeros(N, cols);
    for c in 0..cols {
        let h = 1e-6;
        let (mut plus, mut minus) = (at.clone(), at.clone());
        plus[part][c] += h;
        minus[part][c] -= h;
        let d = (force(p, &plus) - force(p, &minus)) / (2.0 * h);
        j.set_column(c, &d);
    }
    j
}

fn assert_close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>, rel: f64) {
    let d = (got - want).amax();
    assert!(
        d <= rel * want.amax().max(1.0),
        "{what}: differs by {d:e} (largest entry {:e})\n{got:.4}\n{want:.4}",
        want.amax()
    );
}

#[test]
fn the_equations_of_motion_linearize_to_the_models_matrices() {
    let p = SeatedPendulumBackrestDampedParams::default();
    let q0 = Model::INFO.operating_point.to_vec();
    let eq = settle(&p, &q0, S, SettleOptions::default()).expect("an equilibrium");
    let zeros = |k: usize| vec![0.0; k];
    let at: Parts = [eq.q.clone(), zeros(N), zeros(S), zeros(S), zeros(S)];
    let m = motion_at(&p, &at);
    // Balanced: no generalized force beyond rounding of the largest static load.
    let weight = (18.13 + 8.06 + 9.70 + 10.395 + 2.80 + 2.092 + 2.276) * 9.81; // Table 3.7
    assert!(m.force.amax() < 1e-9 * weight, "{}", m.force);
    assert_close("M(q)", &m.mass, &dm(&Model::MASS), 1e-13);
    assert_close(
        "df/dq",
        &-jacobian(&p, &at, 0),
        &dm(&Model::STIFFNESS),
        1e-6,
    );
    assert_close("df/dq'", &-jacobian(&p, &at, 1), &dm(&Model::DAMPING), 1e-6);
    assert_close(
        "df/du",
        &-jacobian(&p, &at, 2),
        &dm(&Model::SUPPORT_STIFFNESS),
        1e-6,
    );
    assert_close(
        "df/du'",
        &-jacobian(&p, &at, 3),
        &dm(&Model::SUPPORT_DAMPING),
        1e-6,
    );
    assert_close(
        "df/du''",
        &-jacobian(&p, &at, 4),
        &dm(&Model::SUPPORT_MASS),
        1e-6,
    );
}

#[test]
fn a_state_of_the_wrong_size_or_not_finite_is_refused_by_name() {
    let p = SeatedPendulumBackrestDampedParams::default();
    let (q, u) = (vec![0.0; N], vec![0.0; S]);
    let short = MotionState {
        q: &q[..3],
        qd: &q,
        u: &u,
        ud: &u,
        udd: &u,
    };
    match p.motion(&short) {
        Err(StateError::Length {
            part,
            expected,
            found,
            ..
        }) => assert_eq!((part, expected, found), ("q", N, 3)),
        other => panic!("{other:?}"),
    }
    let mut bad = u.clone();
    bad[4] = f64::NAN;
    let nan = MotionState {
        q: &q,
        qd: &q,
        u: &u,
        ud: &bad,
        udd: &u,
    };
    let e = p.motion(&nan).unwrap_err();
    assert!(
        matches!(
            e,
            StateError::NotFinite {
                part: "ud",
                index: 4,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("`ud[4]` is not finite"), "{e}");
}
