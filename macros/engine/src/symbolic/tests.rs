//! The equations' expressions, evaluated at the model's parameter values, against the
//! compiler's own dual-number matrices and its equations of motion.

use super::*;
use crate::compile_text;
use humanvib_core::motion::MotionState;
use nalgebra::{DMatrix, DVector};

/// The value of `e` with every parameter at `params` and the state's variables bound.
fn value(e: &Expr, params: &[f64], state: &MotionState<'_>) -> f64 {
    let at = |a: &Atom| {
        Some(Expr::num(match a {
            Atom::Param(i) => params[*i as usize],
            Atom::Coord(i) => state.q[*i as usize],
            Atom::Rate(i) => state.qd[*i as usize],
            Atom::Support(i) => state.u[*i as usize],
            Atom::SupportRate(i) => state.ud[*i as usize],
            Atom::SupportAccel(i) => state.udd[*i as usize],
            _ => return None,
        }))
    };
    e.substitute(&at).as_number().expect("a number")
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-12 * scale.max(1.0)
}

/// A pendulum on a torsional spring whose natural angle is 0.3 rad: it settles where
/// kt (th - 0.3) + m g l sin(th) = 0, so K = kt + m g l cos(th) holds a number from the
/// equilibrium.
const SETTLING: &str = "pub model Leaning {
    parameters { m = 2 kg; l = 0.5 m; kt = 20 N*m/rad; ct = 1.5 N*m*s/rad; }
    gravity 9.81 m/s^2 along -z;
    coordinates { th: angle }
    supports { pivot }
    bodies { bob: point(m); }
    joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
    springs { tilt: th - 0.3 rad, stiffness kt; }
    dampers { slow: th, damping ct; }
}";

#[test]
fn the_linearized_matrices_are_the_compilers_at_the_settled_point() {
    let family = compile_text(SETTLING).unwrap();
    let c = &family.members[0];
    let eq = equations(&c.model, Form::Linear).unwrap();
    let params: Vec<f64> = c.model.params.iter().map(|p| p.si).collect();
    let th = c.model.q0[0];
    // The equilibrium, solved here by bisection: kt (th - 0.3) + m g l sin th = 0.
    let f = |x: f64| 20.0 * (x - 0.3) + 2.0 * 9.81 * 0.5 * x.sin();
    let (mut lo, mut hi) = (0.0, 0.3);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 { hi = mid } else { lo = mid }
    }
    assert!((th - lo).abs() < 1e-9, "{th} vs {lo}");
    assert_eq!(eq.operating_point, vec![(0, th)]);
    let none: [f64; 0] = [];
    let rest = MotionState {
        q: &none,
        qd: &none,
        u: &none,
        ud: &none,
        udd: &none,
    };
    let m = &c.linearization.matrices;
    for (matrix, want) in eq.matrices.iter().zip([&m.mass, &m.stiffness, &m.damping]) {
        assert_eq!(matrix.entries.len(), 1, "{}", matrix.name);
        let (i, j, e) = &matrix.entries[0];
        assert_eq!((*i, *j), (0, 0));
        let got = value(e, &params, &rest);
        assert!(
            close(got, want[(0, 0)], want[(0, 0)]),
            "{}: {got} vs {}",
            matrix.name,
            want[(0, 0)]
        );
    }
    // K = kt + m g l cos(th*): kt's own term, then a number times m l.
    let k = &eq.matrices[1].entries[0].2;
    assert_eq!(k.len(), 2);
    let text = eq.render(Style::Text);
    assert!(
        text.contains("# the matrices contain the operating point's values as numbers: th = 0.2"),
        "{text}"
    );
    // M = m l^2 (sin^2 + cos^2 simplified away): one term.
    assert_eq!(eq.matrices[0].entries[0].2.len(), 1);
}

#[test]
fn the_nonlinear_equations_are_the_motion_code_at_a_state() {
    let family = compile_text(SETTLING).unwrap();
    let model = &family.members[0].model;
    let eq = equations(model, Form::Nonlinear).unwrap();
    let code = crate::motion_code::motion_code(model).unwrap();
    let params = [2.5, 0.7, 25.0, 1.1];
    let state = MotionState {
        q: &[0.8],
        qd: &[-1.3],
        u: &[0.01, -0.02],
        ud: &[0.3, 0.2],
        udd: &[4.0, -2.0],
    };
    let (mut mass, mut force) = (DMatrix::zeros(1, 1), DVector::zeros(1));
    code.evaluate(&params, &state, &mut mass, &mut force)
        .unwrap();
    let m = value(&eq.matrices[0].entries[0].2, &params, &state);
    let f = value(&eq.forces[0], &params, &state);
    assert!(
        close(m, mass[(0, 0)], mass[(0, 0)]),
        "{m} vs {}",
        mass[(0, 0)]
    );
    assert!(close(f, force[0], force[0].abs()), "{f} vs {}", force[0]);
    // V: the spring's 1/2 kt (th - 0.3)^2 whole, and gravity's 9.81 m (pivot.z - l cos(th)).
    let text = eq.render(Style::Text);
    assert!(
        text.contains("V = 1/2*kt*(th - 0.3)^2 + 9.81*m*(-l*cos(th) + pivot.z)\n"),
        "{text}"
    );
    assert!(text.contains("D = 1/2*ct*th'^2\n"), "{text}");
}

#[test]
fn too_many_coordinates_for_the_nonlinear_equations_is_an_error() {
    let coords: Vec<String> = (0..=NONLINEAR_COORDINATES)
        .map(|i| format!("z{i}"))
        .collect();
    let bodies: Vec<String> = coords
        .iter()
        .map(|c| format!("b{c}: point(m) at (0 m, {c});"))
        .collect();
    let springs: Vec<String> = coords
        .iter()
        .map(|c| format!("k{c}: b{c}.z - s.z, stiffness k;"))
        .collect();
    let text = format!(
        "pub model Many {{ parameters {{ m = 1 kg; k = 1 kN/m; }} coordinates {{ {} }} supports {{ s }} \
         bodies {{ {} }} springs {{ {} }} }}",
        coords.join(", "),
        bodies.join(" "),
        springs.join(" ")
    );
    let family = compile_text(&text).unwrap();
    let e = equations(&family.members[0].model, Form::Nonlinear).unwrap_err();
    assert_eq!(
        e,
        EquationsError::TooManyCoordinates {
            dof: NONLINEAR_COORDINATES + 1
        }
    );
    assert!(e.to_string().contains("at most 12"));
    assert!(equations(&family.members[0].model, Form::Linear).is_ok());
}
