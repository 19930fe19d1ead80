//! How a node depends on the coordinates, as a polynomial: along which coordinates a
//! settling model's potential is quadratic, so that the code specialized at one
//! equilibrium stays exact at the equilibrium of other parameter values when only those
//! coordinates move (one Newton step lands on it, and M, C and K do not change on the way).

use crate::model::Model;
use crate::tape::{NodeId, Op, Tape};

/// A degree this large or larger stands for "not a polynomial of low degree".
const HIGH: u8 = 3;

/// Each node's polynomial degree in the coordinates `k` with `vars[k]` (the other
/// coordinates, rates, supports and parameters count as constants), capped at 3: a
/// function of them that is not a polynomial (a sine, a square root, a quotient by one) is
/// 3.
///
/// ```
/// use humanvib_engine::degree::coordinate_degrees;
/// use humanvib_engine::tape::{Op, Tape};
///
/// let mut t = Tape::new();
/// let q = t.leaf(Op::Coord(0));
/// let k = t.leaf(Op::Param(0));
/// let kq = t.mul(k, q);
/// let kqq = t.mul(kq, q);
/// let s = t.sin(q);
/// let d = coordinate_degrees(&t, &[true]);
/// assert_eq!((d[k as usize], d[kq as usize], d[kqq as usize], d[s as usize]), (0, 1, 2, 3));
/// ```
pub fn coordinate_degrees(tape: &Tape, vars: &[bool]) -> Vec<u8> {
    let mut d: Vec<u8> = Vec::with_capacity(tape.len());
    for op in tape.ops() {
        let of = |n: NodeId| d[n as usize];
        let v = match *op {
            Op::Const(_)
            | Op::Param(_)
            | Op::Rate(_)
            | Op::Support(_)
            | Op::SupportRate(_)
            | Op::SupportAccel(_) => 0,
            Op::Coord(k) => u8::from(vars[k as usize]),
            Op::Add(a, b) | Op::Sub(a, b) => of(a).max(of(b)),
            Op::Mul(a, b) => (of(a) + of(b)).min(HIGH),
            Op::Div(a, b) => {
                if of(b) == 0 {
                    of(a)
                } else {
                    HIGH
                }
            }
            Op::Neg(a) => of(a),
            Op::Sin(a) | Op::Cos(a) | Op::Tan(a) | Op::Sqrt(a) => {
                if of(a) == 0 {
                    0
                } else {
                    HIGH
                }
            }
            Op::Powi(a, n) => match (of(a), n) {
                (0, _) => 0,
                (da, n) if n >= 0 => (u32::from(da) * n as u32).min(u32::from(HIGH)) as u8,
                _ => HIGH,
            },
        };
        d.push(v);
    }
    d
}

/// Whether, along the coordinates `vars`, the model's potential is quadratic (gravity's of
/// degree 2 at most, every stretch linear) and its kinetic energy and dissipation are
/// constant: then a step that moves only those coordinates changes no M, C or K, and one
/// Newton step along them reaches the equilibrium.
fn quadratic_along(model: &Model, vars: &[bool]) -> bool {
    let d = coordinate_degrees(&model.tape, vars);
    let at = |n: NodeId| d[n as usize];
    at(model.gravity_potential) <= 2
        && at(model.kinetic) == 0
        && at(model.dissipation) == 0
        && model.springs.iter().all(|s| at(s.stretch) <= 1)
}

/// The coordinates along which the model is quadratic (see `quadratic_along`): each one
/// that is so on its own, if together they are too; else none. A pendulum's angle is not
/// (its weight's potential is a cosine), a translation carrying it usually is.
///
/// ```
/// use humanvib_engine::{compile_text, degree::linear_coordinates};
///
/// let family = compile_text(
///     "pub model Cart {
///         parameters { m = 2 kg; l = 50 cm; k = 1 kN/m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { z, th: angle }
///         supports { floor }
///         bodies { cart: point(m) at (0 m, z); bob: point(m); }
///         joints { j: pin(th) from cart to bob, centre (0 m, -l); }
///         springs { k: cart.z - floor.z; }
///     }",
/// ).unwrap();
/// assert_eq!(linear_coordinates(&family.members[0].model), [true, false]);
/// ```
pub fn linear_coordinates(model: &Model) -> Vec<bool> {
    let n = model.dof();
    let alone: Vec<bool> = (0..n)
        .map(|k| {
            let mut v = vec![false; n];
            v[k] = true;
            quadratic_along(model, &v)
        })
        .collect();
    if quadratic_along(model, &alone) {
        alone
    } else {
        vec![false; n]
    }
}
