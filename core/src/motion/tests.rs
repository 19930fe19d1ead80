//! The equations of motion of hand-written energies against Lagrange's equations derived
//! by hand.

use super::*;
use num_dual::DualNum;

const G: f64 = 9.81;
// The bodies: masses (kg) and lengths (m); the spring's constant (N/m), damper's (N*s/m)
// and natural length (m).
const M1: f64 = 2.0;
const L1: f64 = 0.7;
const M2: f64 = 1.3;
const L2: f64 = 0.45;
const K: f64 = 400.0;
const C: f64 = 12.0;
const LN: f64 = 0.25;

/// A model given by expressions in `q(i)`, `qd(i)`, `u(i)`, `ud(i)` (the state's entries, by
/// the names given after the model's name):
/// its kinetic energy, dissipation, gravity potential, stretches and spring constants.
macro_rules! energies {
    (
        $name:ident,
        |$q:ident, $qd:ident, $u:ident, $ud:ident|
        kinetic: $t:expr,
        dissipation: $d:expr,
        gravity: $g:expr,
        stretches: $s:expr,
        k: $k:expr
    ) => {
        struct $name;
        #[allow(unused_variables)]
        impl Energies for $name {
            fn kinetic<D: DualNum<Primitive = f64>>(&self, x: &State<'_, D>) -> D {
                let ($q, $qd, $u, $ud) = access(x);
                $t
            }
            fn dissipation<D: DualNum<Primitive = f64>>(&self, x: &State<'_, D>) -> D {
                let ($q, $qd, $u, $ud) = access(x);
                $d
            }
            fn gravity<D: DualNum<Primitive = f64>>(&self, qs: &[D], us: &[D]) -> D {
                let ($q, $u) = (|i: usize| qs[i].clone(), |i: usize| us[i].clone());
                $g
            }
            fn stretches<D: DualNum<Primitive = f64>>(&self, qs: &[D], us: &[D]) -> Vec<D> {
                let ($q, $u) = (|i: usize| qs[i].clone(), |i: usize| us[i].clone());
                $s
            }
            fn spring_constants(&self) -> Vec<f64> {
                $k.to_vec()
            }
            fn outputs<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> {
                vec![]
            }
        }
    };
}

/// The state's entries as functions of their index.
#[allow(clippy::type_complexity)]
fn access<'a, D: Clone>(
    x: &'a State<'a, D>,
) -> (
    impl Fn(usize) -> D + 'a,
    impl Fn(usize) -> D + 'a,
    impl Fn(usize) -> D + 'a,
    impl Fn(usize) -> D + 'a,
) {
    (
        |i| x.q[i].clone(),
        |i| x.qd[i].clone(),
        |i| x.u[i].clone(),
        |i| x.ud[i].clone(),
    )
}

fn close(what: &str, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-12 * want.abs().max(1.0),
        "{what}: got {got}, want {want}"
    );
}

// A pendulum (M1 at L1, angle from hanging down) whose pivot moves sideways by u(0):
// bob at (u + L1 sin th, -L1 cos th).
energies!(
    Swung,
    |q, qd, u, ud|
    kinetic: {
        let (vx, vz) = (ud(0) + qd(0) * q(0).cos() * L1, qd(0) * q(0).sin() * L1);
        (vx.powi(2) + vz.powi(2)) * (0.5 * M1)
    },
    dissipation: D::zero(),
    gravity: -(q(0).cos()) * (M1 * G * L1),
    stretches: vec![],
    k: [0.0f64; 0]
);

/// T = 1/2 m (u'^2 + 2 u' l cos th th' + l^2 th'^2): dT/dth' = m l cos th u' + m l^2 th',
/// whose rate is m l^2 th'' + m l cos th u'' - m l sin th th' u', and dT/dth =
/// -m l sin th th' u'. The th' u' terms cancel: m l^2 th'' = -m l cos th u'' - m g l sin th.
/// The pivot has its two support variables, x (which moves) and z (which does not).
#[test]
fn a_pendulum_on_a_moving_pivot() {
    let (th, thd, ud, udd) = (0.8, -1.7, 0.9, 3.0);
    let x = MotionState {
        q: &[th],
        qd: &[thd],
        u: &[0.1, 0.0],
        ud: &[ud, 0.0],
        udd: &[udd, 0.0],
    };
    let m = motion(&Swung, &x);
    close("M", m.mass[(0, 0)], M1 * L1 * L1);
    close(
        "f",
        m.force[0],
        -M1 * L1 * th.cos() * udd - M1 * G * L1 * th.sin(),
    );
}

// A double pendulum in absolute angles: bob 1 at L1 (th1), bob 2 at L2 beyond it (th2).
energies!(
    Double,
    |q, qd, u, ud|
    kinetic: {
        let (x1d, z1d) = (qd(0) * q(0).cos() * L1, qd(0) * q(0).sin() * L1);
        let (x2d, z2d) = (
            x1d.clone() + qd(1) * q(1).cos() * L2,
            z1d.clone() + qd(1) * q(1).sin() * L2,
        );
        (x1d.powi(2) + z1d.powi(2)) * (0.5 * M1) + (x2d.powi(2) + z2d.powi(2)) * (0.5 * M2)
    },
    dissipation: D::zero(),
    gravity: -(q(0).cos()) * ((M1 + M2) * G * L1) - q(1).cos() * (M2 * G * L2),
    stretches: vec![],
    k: [0.0f64; 0]
);

/// The textbook equations, d = th1 - th2:
/// M = [[(m1 + m2) l1^2, m2 l1 l2 cos d], [m2 l1 l2 cos d, m2 l2^2]],
/// f = [-m2 l1 l2 th2'^2 sin d - (m1 + m2) g l1 sin th1, m2 l1 l2 th1'^2 sin d - m2 g l2 sin th2].
#[test]
fn a_double_pendulum_has_the_textbook_equations() {
    let (t1, t2, w1, w2) = (1.1, -0.4, 2.3, -0.7);
    let x = MotionState {
        q: &[t1, t2],
        qd: &[w1, w2],
        u: &[],
        ud: &[],
        udd: &[],
    };
    let m = motion(&Double, &x);
    let d = t1 - t2;
    close("M11", m.mass[(0, 0)], (M1 + M2) * L1 * L1);
    close("M12", m.mass[(0, 1)], M2 * L1 * L2 * d.cos());
    close("M21", m.mass[(1, 0)], M2 * L1 * L2 * d.cos());
    close("M22", m.mass[(1, 1)], M2 * L2 * L2);
    close(
        "f1",
        m.force[0],
        -M2 * L1 * L2 * w2 * w2 * d.sin() - (M1 + M2) * G * L1 * t1.sin(),
    );
    close(
        "f2",
        m.force[1],
        M2 * L1 * L2 * w1 * w1 * d.sin() - M2 * G * L2 * t2.sin(),
    );
}

// A mass on a spring of natural length LN and a damper, both from a floor that moves by
// u(1) (its z; u(0) is its x); the mass's height z, gravity down.
energies!(
    Bouncer,
    |q, qd, u, ud|
    kinetic: qd(0).powi(2) * (0.5 * M1),
    dissipation: (qd(0) - ud(1)).powi(2) * (0.5 * C),
    gravity: q(0) * (M1 * G),
    stretches: vec![q(0) - u(1) - LN],
    k: [K]
);

/// m z'' = -k (z - u - l0) - c (z' - u') - m g: the written natural length counts.
#[test]
fn a_mass_on_a_spring_and_damper_over_a_moving_floor() {
    let (z, zd, u, ud) = (0.21, 0.5, 0.03, -0.2);
    let x = MotionState {
        q: &[z],
        qd: &[zd],
        u: &[0.0, u],
        ud: &[0.0, ud],
        udd: &[0.0, 7.0],
    };
    let m = motion(&Bouncer, &x);
    close("M", m.mass[(0, 0)], M1);
    close("f", m.force[0], -K * (z - u - LN) - C * (zd - ud) - M1 * G);
}
