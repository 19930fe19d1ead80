//! Symbolic derivatives on a tape, as new nodes of the same tape: the gradient of a weighted
//! sum of roots by one reverse sweep (adjoints), and directional derivatives by one forward
//! sweep (tangents, through the tape's own chain rule, [`Tape::differential`]).
//!
//! Both sweep only the nodes that existed when they started: the nodes they append have
//! higher indices, so operands still precede their uses and nothing is visited twice.

use crate::tape::{NodeId, Op, Tape};

/// The derivatives of a scalar with respect to the coordinates and their rates.
pub(super) struct Gradient {
    /// d/dq_i, one node per coordinate (zero nodes where it does not depend on q_i).
    pub coords: Vec<NodeId>,
    /// d/dq'_i.
    pub rates: Vec<NodeId>,
}

/// The gradient of `sum w r` over `seeds` = [(r, w)] (`w` a node, often the number 1) with
/// respect to the `n` coordinates and rates, by one reverse sweep.
pub(super) fn gradient(t: &mut Tape, seeds: &[(NodeId, NodeId)], n: usize) -> Gradient {
    let len = t.len();
    let mut adj: Vec<Option<NodeId>> = vec![None; len];
    for &(r, w) in seeds {
        accumulate(t, &mut adj, r, w);
    }
    let zero = t.num(0.0);
    let mut g = Gradient {
        coords: vec![zero; n],
        rates: vec![zero; n],
    };
    for i in (0..len).rev() {
        let Some(w) = adj[i] else { continue };
        if t.constant(w) == Some(0.0) {
            continue;
        }
        let node = i as NodeId;
        match t.ops()[i] {
            Op::Coord(k) => g.coords[k as usize] = w,
            Op::Rate(k) => g.rates[k as usize] = w,
            op => {
                for (o, d) in partials(t, node, op, w) {
                    accumulate(t, &mut adj, o, d);
                }
            }
        }
    }
    g
}

/// adj[n] += w.
fn accumulate(t: &mut Tape, adj: &mut [Option<NodeId>], n: NodeId, w: NodeId) {
    let slot = &mut adj[n as usize];
    *slot = Some(match *slot {
        Some(a) => t.add(a, w),
        None => w,
    });
}

/// What node `n` = op(a, b) passes back to its operands when its adjoint is `w`:
/// (operand, w dn/d operand). Leaves and numbers pass nothing.
fn partials(t: &mut Tape, n: NodeId, op: Op, w: NodeId) -> Vec<(NodeId, NodeId)> {
    match op {
        Op::Add(a, b) => vec![(a, w), (b, w)],
        Op::Sub(a, b) => vec![(a, w), (b, t.neg(w))],
        Op::Mul(a, b) => {
            let wa = t.mul(w, b);
            let wb = t.mul(w, a);
            vec![(a, wa), (b, wb)]
        }
        Op::Div(a, b) => {
            // d(a/b) = da / b - (a/b) db / b
            let wa = t.div(w, b);
            let wn = t.mul(wa, n);
            vec![(a, wa), (b, t.neg(wn))]
        }
        Op::Neg(a) => vec![(a, t.neg(w))],
        Op::Sin(_) | Op::Cos(_) | Op::Tan(_) | Op::Sqrt(_) | Op::Powi(_, _) => {
            // A unary operation's derivative is its chain rule along a unit direction.
            let a = op
                .operands()
                .next()
                .expect("a unary operation has an operand");
            let one = t.num(1.0);
            let d = t.differential(n, one, one);
            vec![(a, t.mul(w, d))]
        }
        _ => Vec::new(),
    }
}

/// The derivatives of `roots` along the direction `seed` gives each leaf (`None`: zero), by
/// one forward sweep over the nodes the roots need.
pub(super) fn tangent(
    t: &mut Tape,
    roots: &[NodeId],
    seed: impl Fn(&mut Tape, Op) -> Option<NodeId>,
) -> Vec<NodeId> {
    let len = t.len();
    let need = t.needed(roots);
    let zero = t.num(0.0);
    let mut d: Vec<NodeId> = vec![zero; len];
    for i in 0..len {
        if !need[i] {
            continue;
        }
        let op = t.ops()[i];
        d[i] = match op {
            Op::Const(_) | Op::Param(_) => zero,
            Op::Coord(_)
            | Op::Rate(_)
            | Op::Support(_)
            | Op::SupportRate(_)
            | Op::SupportAccel(_) => seed(t, op).unwrap_or(zero),
            _ => {
                let mut ds = op.operands().map(|o| d[o as usize]);
                let da = ds.next().expect("an operation has an operand");
                let db = ds.next().unwrap_or(da);
                if t.constant(da) == Some(0.0) && t.constant(db) == Some(0.0) {
                    zero
                } else {
                    t.differential(i as NodeId, da, db)
                }
            }
        };
    }
    roots.iter().map(|&r| d[r as usize]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value of node `n` at q = `q`, q' = `qd` (no parameters, no supports): the test's
    /// own evaluator, so that the derivatives are checked by value.
    fn value(t: &Tape, n: NodeId, q: &[f64], qd: &[f64]) -> f64 {
        let mut v: Vec<f64> = Vec::with_capacity(t.len());
        for op in t.ops() {
            let x = match *op {
                Op::Const(bits) => f64::from_bits(bits),
                Op::Coord(i) => q[i as usize],
                Op::Rate(i) => qd[i as usize],
                other => other.compute(&v).unwrap_or(f64::NAN),
            };
            v.push(x);
        }
        v[n as usize]
    }

    /// y = q1' sin(q0) / sqrt(q1) + tan(q0 q1) - (q0 - q1')^3, and its derivatives by hand.
    fn function() -> (Tape, NodeId) {
        let mut t = Tape::new();
        let (q0, q1) = (t.leaf(Op::Coord(0)), t.leaf(Op::Coord(1)));
        let r1 = t.leaf(Op::Rate(1));
        let s = t.sin(q0);
        let a = t.mul(r1, s);
        let root = t.sqrt(q1);
        let first = t.div(a, root);
        let p = t.mul(q0, q1);
        let tn = t.tan(p);
        let diff = t.sub(q0, r1);
        let cube = t.powi(diff, 3);
        let y = t.add(first, tn);
        let y = t.sub(y, cube);
        (t, y)
    }

    fn by_hand(q: [f64; 2], r1: f64) -> [f64; 3] {
        let sec2 = 1.0 + (q[0] * q[1]).tan().powi(2);
        let cube = 3.0 * (q[0] - r1).powi(2);
        [
            r1 * q[0].cos() / q[1].sqrt() + sec2 * q[1] - cube,
            -0.5 * r1 * q[0].sin() / q[1].powf(1.5) + sec2 * q[0],
            q[0].sin() / q[1].sqrt() + cube,
        ]
    }

    #[test]
    fn reverse_and_forward_sweeps_give_the_hand_derivatives() {
        let (q, qd) = ([0.7, 1.3], [0.0, -0.4]);
        let want = by_hand(q, qd[1]);
        let close = |got: f64, want: f64| {
            assert!(
                (got - want).abs() <= 1e-14 * want.abs().max(1.0),
                "{got} vs {want}"
            )
        };
        let (mut t, y) = function();
        let two = t.num(2.0);
        let g = gradient(&mut t, &[(y, two)], 2);
        close(value(&t, g.coords[0], &q, &qd), 2.0 * want[0]);
        close(value(&t, g.coords[1], &q, &qd), 2.0 * want[1]);
        close(value(&t, g.rates[1], &q, &qd), 2.0 * want[2]);
        assert_eq!(t.constant(g.rates[0]), Some(0.0));
        for (k, leaf) in [Op::Coord(0), Op::Coord(1), Op::Rate(1)]
            .into_iter()
            .enumerate()
        {
            let d = tangent(&mut t, &[y], |t, op| (op == leaf).then(|| t.num(1.0)));
            close(value(&t, d[0], &q, &qd), want[k]);
        }
    }
}
