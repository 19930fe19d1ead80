//! The interpreter of a [`Tape`], generic over the number type.
//!
//! Nodes that depend only on parameters are computed as plain `f64`; only the nodes that vary
//! with the state carry dual numbers. That keeps the dual arithmetic (whose cost grows with
//! the square of the number of variables) to the part of the graph that needs it.

use crate::tape::{NodeId, Op, Tape};
use num_dual::DualNum;

/// A node's value: a plain number or a dual number.
#[derive(Clone, Debug)]
pub enum Val<D> {
    /// Depends on parameters only.
    C(f64),
    /// Varies with the state.
    V(D),
}

impl<D: DualNum<Primitive = f64>> Val<D> {
    /// The value as the dual type.
    pub fn into_dual(self) -> D {
        match self {
            Val::C(c) => D::from(c),
            Val::V(d) => d,
        }
    }

    /// The real part.
    pub fn re(&self) -> f64 {
        match self {
            Val::C(c) => *c,
            Val::V(d) => d.re(),
        }
    }
}

pub use humanvib_core::State;

/// Evaluates the nodes marked in `need` (see [`Tape::needed`]); the others are `None`.
pub fn eval<D: DualNum<Primitive = f64>>(
    tape: &Tape,
    need: &[bool],
    params: &[f64],
    s: &State<'_, D>,
) -> Vec<Option<Val<D>>> {
    let order: Vec<NodeId> = (0..tape.len() as NodeId)
        .filter(|&i| need[i as usize])
        .collect();
    eval_in(tape, &order, None, params, s)
}

/// The values of `roots` alone, keeping few dual numbers alive at once: a dual number over
/// w variables holds a w x w Hessian, and a model with many coordinates has many nodes.
/// The nodes are evaluated depth first from the roots (so a chain's link is used up by its
/// energy terms before the next link is made, where the tape's order would make every
/// link's position first), and each value is dropped after its last use.
pub fn eval_roots<D: DualNum<Primitive = f64>>(
    tape: &Tape,
    roots: &[NodeId],
    params: &[f64],
    s: &State<'_, D>,
) -> Vec<Option<Val<D>>> {
    let order = depth_first(tape, roots);
    let mut last_use = vec![usize::MAX; tape.len()];
    for (step, &i) in order.iter().enumerate() {
        for o in tape.ops()[i as usize].operands() {
            last_use[o as usize] = step;
        }
    }
    for &r in roots {
        last_use[r as usize] = usize::MAX;
    }
    let vals = eval_in(tape, &order, Some(&last_use), params, s);
    // Cloned, not taken: two roots can be one node (the tape shares equal expressions).
    roots.iter().map(|&r| vals[r as usize].clone()).collect()
}

/// The nodes `roots` need, each after its operands, depth first (without recursion: a
/// long chain is deep).
fn depth_first(tape: &Tape, roots: &[NodeId]) -> Vec<NodeId> {
    let mut seen = vec![false; tape.len()];
    let mut order = Vec::new();
    let mut stack: Vec<(NodeId, usize)> = Vec::new();
    for &r in roots {
        if std::mem::replace(&mut seen[r as usize], true) {
            continue;
        }
        stack.push((r, 0));
        while let Some(&mut (n, ref mut next)) = stack.last_mut() {
            match tape.ops()[n as usize].operands().nth(*next) {
                Some(o) => {
                    *next += 1;
                    if !std::mem::replace(&mut seen[o as usize], true) {
                        stack.push((o, 0));
                    }
                }
                None => {
                    order.push(n);
                    stack.pop();
                }
            }
        }
    }
    order
}

/// Evaluates the nodes of `order` (each after its operands), dropping a value once
/// `last_use` (a step of `order`, per node) says no later node reads it.
fn eval_in<D: DualNum<Primitive = f64>>(
    tape: &Tape,
    order: &[NodeId],
    last_use: Option<&[usize]>,
    params: &[f64],
    s: &State<'_, D>,
) -> Vec<Option<Val<D>>> {
    let mut vals: Vec<Option<Val<D>>> = (0..tape.len()).map(|_| None).collect();
    for (step, &i) in order.iter().enumerate() {
        let op = &tape.ops()[i as usize];
        let v = |n: NodeId| vals[n as usize].as_ref().expect("operand evaluated first");
        let out = match *op {
            Op::Const(bits) => Val::C(f64::from_bits(bits)),
            Op::Param(p) => Val::C(params[p as usize]),
            Op::Coord(k) => Val::V(s.q[k as usize].clone()),
            Op::Rate(k) => Val::V(s.qd[k as usize].clone()),
            Op::Support(k) => Val::V(s.u[k as usize].clone()),
            Op::SupportRate(k) => Val::V(s.ud[k as usize].clone()),
            // A model's tape never holds one (only the derived equations of motion do, which
            // `motion_code` interprets).
            Op::SupportAccel(_) => unreachable!("a support acceleration in an energy"),
            Op::Add(a, b) => match (v(a), v(b)) {
                (Val::C(x), Val::C(y)) => Val::C(x + y),
                (Val::V(x), Val::C(y)) | (Val::C(y), Val::V(x)) => Val::V(x.clone() + *y),
                (Val::V(x), Val::V(y)) => Val::V(x.clone() + y),
            },
            Op::Sub(a, b) => match (v(a), v(b)) {
                (Val::C(x), Val::C(y)) => Val::C(x - y),
                (Val::V(x), Val::C(y)) => Val::V(x.clone() - *y),
                (Val::C(x), Val::V(y)) => Val::V(D::from(*x) - y),
                (Val::V(x), Val::V(y)) => Val::V(x.clone() - y),
            },
            Op::Mul(a, b) => match (v(a), v(b)) {
                (Val::C(x), Val::C(y)) => Val::C(x * y),
                (Val::V(x), Val::C(y)) | (Val::C(y), Val::V(x)) => Val::V(x.clone() * *y),
                (Val::V(x), Val::V(y)) => Val::V(x.clone() * y),
            },
            Op::Div(a, b) => match (v(a), v(b)) {
                (Val::C(x), Val::C(y)) => Val::C(x / y),
                (Val::V(x), Val::C(y)) => Val::V(x.clone() / *y),
                (Val::C(x), Val::V(y)) => Val::V(D::from(*x) / y),
                (Val::V(x), Val::V(y)) => Val::V(x.clone() / y),
            },
            Op::Neg(a) => match v(a) {
                Val::C(x) => Val::C(-x),
                Val::V(x) => Val::V(-x.clone()),
            },
            Op::Sin(a) => unary(v(a), f64::sin, |d| d.sin()),
            Op::Cos(a) => unary(v(a), f64::cos, |d| d.cos()),
            Op::Tan(a) => unary(v(a), f64::tan, |d| d.tan()),
            Op::Sqrt(a) => unary(v(a), f64::sqrt, |d| d.sqrt()),
            Op::Powi(a, n) => unary(v(a), |x| x.powi(n), |d| d.powi(n)),
        };
        vals[i as usize] = Some(out);
        if let Some(last) = last_use {
            for o in op.operands() {
                if last[o as usize] == step {
                    vals[o as usize] = None;
                }
            }
        }
    }
    vals
}

fn unary<D: DualNum<Primitive = f64>>(
    v: &Val<D>,
    f: impl Fn(f64) -> f64,
    g: impl Fn(&D) -> D,
) -> Val<D> {
    match v {
        Val::C(x) => Val::C(f(*x)),
        Val::V(d) => Val::V(g(d)),
    }
}

/// Evaluates nodes that depend on parameters only (masses, spring constants) as numbers.
pub fn eval_constants(tape: &Tape, params: &[f64], roots: &[NodeId]) -> Vec<f64> {
    let need = tape.needed(roots);
    let empty: [f64; 0] = [];
    let s = State {
        q: &empty,
        qd: &empty,
        u: &empty,
        ud: &empty,
    };
    let vals = eval::<f64>(tape, &need, params, &s);
    roots
        .iter()
        .map(|&r| vals[r as usize].as_ref().map_or(f64::NAN, Val::re))
        .collect()
}

/// Evaluates the nodes marked in `need` with every node of the number type `D`, the
/// parameters included (`params` as `D`): what derivatives with respect to parameters need
/// (`humanvib::sensitivity`, which nests a dual number in a parameter's direction inside
/// the second-order dual numbers over the state). No node is kept as a plain `f64`.
pub fn eval_all<D: DualNum<Primitive = f64>>(
    tape: &Tape,
    need: &[bool],
    params: &[D],
    s: &State<'_, D>,
) -> Vec<Option<D>> {
    let mut vals = Vec::with_capacity(tape.len());
    eval_all_into(tape, need, params, s, &mut vals);
    vals
}

/// [`eval_all`] into `vals`, cleared first and its storage kept: a caller that evaluates
/// again and again (a fit) allocates once.
pub fn eval_all_into<D: DualNum<Primitive = f64>>(
    tape: &Tape,
    need: &[bool],
    params: &[D],
    s: &State<'_, D>,
    vals: &mut Vec<Option<D>>,
) {
    vals.clear();
    vals.reserve(tape.len());
    for (i, op) in tape.ops().iter().enumerate() {
        if !need[i] {
            vals.push(None);
            continue;
        }
        let v = |n: NodeId| vals[n as usize].as_ref().expect("operand evaluated first");
        let out = match *op {
            Op::Const(bits) => D::from(f64::from_bits(bits)),
            Op::Param(p) => params[p as usize].clone(),
            Op::Coord(k) => s.q[k as usize].clone(),
            Op::Rate(k) => s.qd[k as usize].clone(),
            Op::Support(k) => s.u[k as usize].clone(),
            Op::SupportRate(k) => s.ud[k as usize].clone(),
            Op::SupportAccel(_) => unreachable!("a support acceleration in an energy"),
            Op::Add(a, b) => v(a).clone() + v(b),
            Op::Sub(a, b) => v(a).clone() - v(b),
            Op::Mul(a, b) => v(a).clone() * v(b),
            Op::Div(a, b) => v(a).clone() / v(b),
            Op::Neg(a) => -v(a).clone(),
            Op::Sin(a) => v(a).sin(),
            Op::Cos(a) => v(a).cos(),
            Op::Tan(a) => v(a).tan(),
            Op::Sqrt(a) => v(a).sqrt(),
            Op::Powi(a, n) => v(a).powi(n),
        };
        vals.push(Some(out));
    }
}
