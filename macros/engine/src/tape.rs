//! The expression graph the energies are built on.
//!
//! Every expression of a model (positions, angles, stretches, masses, the energies themselves)
//! is a node of one append-only graph. Operands always precede the node that uses them, so the
//! node order is an evaluation order; equal sub-expressions are stored once, so the position of
//! the tenth link of a chain reuses the ninth's instead of repeating it. The same graph is
//! evaluated by the interpreter at compile time and printed as straight-line Rust code for run
//! time, so both paths compute the same numbers in the same order.

#![allow(clippy::redundant_guards)] // float guards read better than float patterns

use std::collections::HashMap;

/// Index of a node in a [`Tape`].
pub type NodeId = u32;

/// One operation of the graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Op {
    /// A number (stored as its bits so that nodes can be hashed).
    Const(u64),
    /// A model parameter, by index.
    Param(u32),
    /// A generalized coordinate, by index.
    Coord(u32),
    /// The rate of a generalized coordinate.
    Rate(u32),
    /// A support displacement, by support-variable index (2 per support: x, z).
    Support(u32),
    /// The rate of a support displacement.
    SupportRate(u32),
    /// The acceleration of a support displacement: never in an energy, only in the derived
    /// equations of motion (`motion_code`), where it multiplies `d2T/dq' du'`.
    SupportAccel(u32),
    /// a + b
    Add(NodeId, NodeId),
    /// a - b
    Sub(NodeId, NodeId),
    /// a * b
    Mul(NodeId, NodeId),
    /// a / b
    Div(NodeId, NodeId),
    /// -a
    Neg(NodeId),
    /// sin a
    Sin(NodeId),
    /// cos a
    Cos(NodeId),
    /// tan a
    Tan(NodeId),
    /// sqrt a
    Sqrt(NodeId),
    /// a^n
    Powi(NodeId, i32),
}

impl Op {
    /// The value of an arithmetic operation in `f64` from its operands' values `v` (indexed
    /// by node), or `None` for a leaf, whose value the caller knows: the one place the
    /// interpreters of the graph compute an operation.
    pub fn compute(&self, v: &[f64]) -> Option<f64> {
        let at = |n: NodeId| v[n as usize];
        Some(match *self {
            Op::Add(a, b) => at(a) + at(b),
            Op::Sub(a, b) => at(a) - at(b),
            Op::Mul(a, b) => at(a) * at(b),
            Op::Div(a, b) => at(a) / at(b),
            Op::Neg(a) => -at(a),
            Op::Sin(a) => at(a).sin(),
            Op::Cos(a) => at(a).cos(),
            Op::Tan(a) => at(a).tan(),
            Op::Sqrt(a) => at(a).sqrt(),
            Op::Powi(a, n) => at(a).powi(n),
            _ => return None,
        })
    }

    /// The operands of this operation.
    pub fn operands(&self) -> impl Iterator<Item = NodeId> {
        let (a, b) = match *self {
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => (Some(a), Some(b)),
            Op::Neg(a) | Op::Sin(a) | Op::Cos(a) | Op::Tan(a) | Op::Sqrt(a) | Op::Powi(a, _) => {
                (Some(a), None)
            }
            _ => (None, None),
        };
        a.into_iter().chain(b)
    }
}

/// What a node's value depends on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Deps {
    /// Depends on a generalized coordinate or a support displacement.
    pub position: bool,
    /// Depends on a rate.
    pub rate: bool,
}

impl Deps {
    /// Whether the node varies with the state (else it is a function of parameters only).
    pub fn varying(self) -> bool {
        self.position || self.rate
    }
    fn or(self, o: Deps) -> Deps {
        Deps {
            position: self.position || o.position,
            rate: self.rate || o.rate,
        }
    }
}

/// The append-only, deduplicated expression graph.
#[derive(Clone, Debug, Default)]
pub struct Tape {
    ops: Vec<Op>,
    deps: Vec<Deps>,
    index: HashMap<Op, NodeId>,
    rates: HashMap<NodeId, NodeId>,
}

impl Tape {
    /// An empty graph.
    pub fn new() -> Tape {
        Tape::default()
    }

    /// The operations, in evaluation order.
    pub fn ops(&self) -> &[Op] {
        &self.ops
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    /// Whether the graph is empty.
    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// What node `n` depends on.
    pub fn deps(&self, n: NodeId) -> Deps {
        self.deps[n as usize]
    }

    /// The value of a node if it is a number.
    pub fn constant(&self, n: NodeId) -> Option<f64> {
        match self.ops[n as usize] {
            Op::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn push(&mut self, op: Op) -> NodeId {
        if let Some(&id) = self.index.get(&op) {
            return id;
        }
        let d = match op {
            Op::Const(_) | Op::Param(_) => Deps::default(),
            Op::Coord(_) | Op::Support(_) => Deps {
                position: true,
                rate: false,
            },
            Op::Rate(_) | Op::SupportRate(_) | Op::SupportAccel(_) => Deps {
                position: false,
                rate: true,
            },
            _ => op
                .operands()
                .fold(Deps::default(), |acc, o| acc.or(self.deps[o as usize])),
        };
        let id = self.ops.len() as NodeId;
        self.ops.push(op);
        self.deps.push(d);
        self.index.insert(op, id);
        id
    }

    /// A number.
    pub fn num(&mut self, v: f64) -> NodeId {
        // One zero: -0.0 and 0.0 are the same node.
        let v = if v == 0.0 { 0.0 } else { v };
        self.push(Op::Const(v.to_bits()))
    }

    /// A leaf: parameter, coordinate, rate, support displacement or support rate.
    pub fn leaf(&mut self, op: Op) -> NodeId {
        self.push(op)
    }

    /// a + b, folding numbers and zeros.
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => self.num(x + y),
            (Some(x), _) if x == 0.0 => b,
            (_, Some(y)) if y == 0.0 => a,
            _ => self.push(Op::Add(a, b)),
        }
    }

    /// a - b, folding numbers and zeros.
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => self.num(x - y),
            (_, Some(y)) if y == 0.0 => a,
            (Some(x), _) if x == 0.0 => self.neg(b),
            _ if a == b => self.num(0.0),
            _ => self.push(Op::Sub(a, b)),
        }
    }

    /// a * b, folding numbers, zeros and ones.
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => self.num(x * y),
            (Some(x), _) | (_, Some(x)) if x == 0.0 => self.num(0.0),
            (Some(x), _) if x == 1.0 => b,
            (_, Some(y)) if y == 1.0 => a,
            (Some(x), _) if x == -1.0 => self.neg(b),
            (_, Some(y)) if y == -1.0 => self.neg(a),
            _ => self.push(Op::Mul(a, b)),
        }
    }

    /// a / b, folding numbers and ones. A division by a literal zero stays in the graph
    /// (the checks report its non-finite result).
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) if y != 0.0 => self.num(x / y),
            (Some(x), _) if x == 0.0 => self.num(0.0),
            (_, Some(y)) if y == 1.0 => a,
            _ => self.push(Op::Div(a, b)),
        }
    }

    /// -a
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(x) = self.constant(a) {
            return self.num(-x);
        }
        if let Op::Neg(inner) = self.ops[a as usize] {
            return inner;
        }
        self.push(Op::Neg(a))
    }

    /// sin a
    pub fn sin(&mut self, a: NodeId) -> NodeId {
        match self.constant(a) {
            Some(x) => self.num(x.sin()),
            None => self.push(Op::Sin(a)),
        }
    }

    /// cos a
    pub fn cos(&mut self, a: NodeId) -> NodeId {
        match self.constant(a) {
            Some(x) => self.num(x.cos()),
            None => self.push(Op::Cos(a)),
        }
    }

    /// tan a
    pub fn tan(&mut self, a: NodeId) -> NodeId {
        match self.constant(a) {
            Some(x) => self.num(x.tan()),
            None => self.push(Op::Tan(a)),
        }
    }

    /// sqrt a
    pub fn sqrt(&mut self, a: NodeId) -> NodeId {
        match self.constant(a) {
            Some(x) if x >= 0.0 => self.num(x.sqrt()),
            _ => self.push(Op::Sqrt(a)),
        }
    }

    /// a^n
    pub fn powi(&mut self, a: NodeId, n: i32) -> NodeId {
        match (n, self.constant(a)) {
            (0, _) => self.num(1.0),
            (1, _) => a,
            (_, Some(x)) => self.num(x.powi(n)),
            _ => self.push(Op::Powi(a, n)),
        }
    }

    /// The time derivative of node `n`: every coordinate `q` becomes its rate `q'` by the
    /// chain rule. Parameters and numbers are constant in time.
    pub fn rate(&mut self, n: NodeId) -> NodeId {
        if let Some(&r) = self.rates.get(&n) {
            return r;
        }
        let op = self.ops[n as usize];
        let r = match op {
            Op::Const(_) | Op::Param(_) => self.num(0.0),
            Op::Coord(i) => self.leaf(Op::Rate(i)),
            Op::Support(i) => self.leaf(Op::SupportRate(i)),
            Op::Rate(_) | Op::SupportRate(_) | Op::SupportAccel(_) => {
                // Accelerations never enter an energy; a rate of a rate is a model error caught
                // before (rates are not written by users), so this is unreachable in practice.
                self.num(0.0)
            }
            _ => {
                let mut d = op.operands().map(|o| self.rate(o));
                let (da, db) = (d.next(), d.next());
                drop(d);
                let da = da.expect("an operation has an operand");
                self.differential(n, da, db.unwrap_or(da))
            }
        };
        self.rates.insert(n, r);
        r
    }

    /// The derivative of operation node `n` along some direction, from its operands'
    /// derivatives `da` and `db` along it (`db` is ignored for a unary operation): the chain
    /// rule of one operation, which [`Tape::rate`] and the equations of motion's directional
    /// derivatives share. Returns zero for a leaf.
    pub fn differential(&mut self, n: NodeId, da: NodeId, db: NodeId) -> NodeId {
        match self.ops[n as usize] {
            Op::Add(_, _) => self.add(da, db),
            Op::Sub(_, _) => self.sub(da, db),
            Op::Mul(a, b) => {
                let x = self.mul(da, b);
                let y = self.mul(a, db);
                self.add(x, y)
            }
            Op::Div(_, b) => {
                // (a/b)' = a'/b - (a/b) b'/b
                let x = self.div(da, b);
                let y = self.mul(n, db);
                let y = self.div(y, b);
                self.sub(x, y)
            }
            Op::Neg(_) => self.neg(da),
            Op::Sin(a) => {
                let c = self.cos(a);
                self.mul(c, da)
            }
            Op::Cos(a) => {
                let s = self.sin(a);
                let s = self.neg(s);
                self.mul(s, da)
            }
            Op::Tan(_) => {
                // tan' = 1 + tan^2
                let t2 = self.powi(n, 2);
                let one = self.num(1.0);
                let f = self.add(one, t2);
                self.mul(f, da)
            }
            Op::Sqrt(_) => {
                let two = self.num(2.0);
                let den = self.mul(two, n);
                self.div(da, den)
            }
            Op::Powi(a, k) => {
                let p = self.powi(a, k - 1);
                let c = self.num(k as f64);
                let f = self.mul(c, p);
                self.mul(f, da)
            }
            _ => self.num(0.0),
        }
    }

    /// Marks every node that `roots` need, in evaluation order.
    pub fn needed(&self, roots: &[NodeId]) -> Vec<bool> {
        let mut need = vec![false; self.ops.len()];
        for &r in roots {
            need[r as usize] = true;
        }
        for i in (0..self.ops.len()).rev() {
            if need[i] {
                for o in self.ops[i].operands() {
                    need[o as usize] = true;
                }
            }
        }
        need
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_equal_subexpressions_and_folds() {
        let mut t = Tape::new();
        let q = t.leaf(Op::Coord(0));
        let a = t.sin(q);
        let b = t.sin(q);
        assert_eq!(a, b);
        let two = t.num(2.0);
        let three = t.num(3.0);
        let six = t.mul(two, three);
        assert_eq!(t.constant(six), Some(6.0));
        let zero = t.num(0.0);
        assert_eq!(t.add(a, zero), a);
        assert_eq!(t.constant(t.clone().sub(a, a)), Some(0.0));
    }

    /// Evaluates every node of `t`, with parameters `p`, coordinates `q`, rates `qd`,
    /// support displacements `u` and their rates `ud`: an evaluator of the test's own, so that
    /// the derivatives are checked by value whatever shape `rate` gives them.
    fn eval(t: &Tape, p: &[f64], q: &[f64], qd: &[f64], u: &[f64], ud: &[f64]) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::with_capacity(t.len());
        for op in t.ops() {
            let x = match *op {
                Op::Const(bits) => f64::from_bits(bits),
                Op::Param(i) => p[i as usize],
                Op::Coord(i) => q[i as usize],
                Op::Rate(i) => qd[i as usize],
                Op::Support(i) => u[i as usize],
                Op::SupportRate(i) => ud[i as usize],
                Op::SupportAccel(_) => unreachable!("not in an energy"),
                arith => arith.compute(&v).expect("an arithmetic operation"),
            };
            v.push(x);
        }
        v
    }

    #[test]
    fn rate_of_a_pendulum_position() {
        // x = l sin(q) -> x' = l cos(q) q'
        let mut t = Tape::new();
        let l = t.leaf(Op::Param(0));
        let q = t.leaf(Op::Coord(0));
        let s = t.sin(q);
        let x = t.mul(l, s);
        let dx = t.rate(x);
        let qd = t.leaf(Op::Rate(0));
        let c = t.cos(q);
        let e1 = t.mul(l, c);
        let expected = t.mul(e1, qd);
        // l*(cos q * q') and (l cos q) q' differ in shape; compare by value instead, at
        // points where no factor is 0 or 1 (so that a lost term cannot hide).
        for (lv, qv, qdv) in [(0.35, 0.3, 1.7), (1.2, -2.1, -0.4), (0.8, 4.0, 2.5)] {
            let v = eval(&t, &[lv], &[qv], &[qdv], &[], &[]);
            let hand = lv * qv.cos() * qdv;
            // The same product in another order: equal to the last bits.
            for got in [v[dx as usize], v[expected as usize]] {
                assert!(
                    (got - hand).abs() <= 1e-15 * hand.abs().max(1.0),
                    "{got} vs {hand}"
                );
            }
        }
        assert!(t.deps(dx).rate && t.deps(dx).position);
        assert!(!t.deps(l).varying());
    }

    #[test]
    fn rates_of_every_operation_match_their_hand_derivatives() {
        // y = (a q0 + u0) / sqrt(q1) - cos(q0) tan(q1) + (q0 - q1)^3, with
        // y' = (a q0' + u0') / sqrt(q1) - (a q0 + u0) q1' / (2 q1^(3/2))
        //      + sin(q0) q0' tan(q1) - cos(q0) (1 + tan^2 q1) q1' + 3 (q0 - q1)^2 (q0' - q1').
        let mut t = Tape::new();
        let a = t.leaf(Op::Param(0));
        let q0 = t.leaf(Op::Coord(0));
        let q1 = t.leaf(Op::Coord(1));
        let u0 = t.leaf(Op::Support(0));
        let aq = t.mul(a, q0);
        let num = t.add(aq, u0);
        let root = t.sqrt(q1);
        let first = t.div(num, root);
        let c = t.cos(q0);
        let tn = t.tan(q1);
        let second = t.mul(c, tn);
        let diff = t.sub(q0, q1);
        let cube = t.powi(diff, 3);
        let y = t.sub(first, second);
        let y = t.add(y, cube);
        let neg = t.neg(y);
        let dy = t.rate(y);
        let dneg = t.rate(neg);
        for (av, q, qd, u, ud) in [
            (2.0, [0.4, 1.3], [0.7, -1.1], 0.05, 0.3),
            (-0.6, [-1.2, 0.2], [-0.3, 2.0], -0.2, -1.5),
        ] {
            let v = eval(&t, &[av], &q, &qd, &[u], &[ud]);
            let (s0, c0, t1) = (q[0].sin(), q[0].cos(), q[1].tan());
            let hand = (av * qd[0] + ud) / q[1].sqrt()
                - (av * q[0] + u) * qd[1] / (2.0 * q[1].powf(1.5))
                + s0 * qd[0] * t1
                - c0 * (1.0 + t1 * t1) * qd[1]
                + 3.0 * (q[0] - q[1]).powi(2) * (qd[0] - qd[1]);
            assert!(
                (v[dy as usize] - hand).abs() <= 1e-13 * hand.abs().max(1.0),
                "y' = {} by the tape, {hand} by hand",
                v[dy as usize]
            );
            assert_eq!(v[dneg as usize], -v[dy as usize]);
        }
        // A parameter and a number are constant in time.
        let da = t.rate(a);
        assert_eq!(t.constant(da), Some(0.0));
    }
}
