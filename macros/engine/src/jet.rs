//! Symbolic second-order dual numbers (`Jet`): a model's graph evaluated into a new graph
//! whose values, gradients and Hessians are nodes, over the parameters alone (for the mass
//! and stiffness code, `specialize`) or over the parameters and the coordinates (for the
//! sensitivity code, `sensitivity_code`). Folding in the new graph drops what is zero; a
//! jet keeps only its non-zero entries.

use crate::tape::{NodeId, Op, Tape};
use std::collections::BTreeMap;

/// Largest specialized graph (nodes) that is emitted; beyond it the work (and the generated
/// code) would grow as the cube of the model's size. A chain of about 30 links fits.
///
/// ```
/// assert!(humanvib_engine::specialize::BUDGET >= 10_000);
/// ```
pub const BUDGET: usize = 20_000;

/// A value with its gradient and Hessian (upper triangle, `i <= j`), each entry a node of the
/// parameter-only graph; absent entries are zero.
#[derive(Clone, Debug, Default)]
pub(crate) struct Jet {
    /// The value.
    pub(crate) v: NodeId,
    /// Non-zero gradient entries by variable.
    pub(crate) g: BTreeMap<u32, NodeId>,
    /// Non-zero Hessian entries by (i, j), i <= j.
    pub(crate) h: BTreeMap<(u32, u32), NodeId>,
}

/// Which leaves are the differentiation variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Vars {
    /// The coordinates q (rates, supports and their rates zero).
    Positions,
    /// The rates q' (q at the operating point; supports and their rates zero).
    Rates,
}

/// Symbolic evaluation of a model's graph into a parameter-only graph, or, when
/// `symbolic`, into a graph over the parameters and the coordinates (each coordinate a leaf
/// of the new graph, not its number at the operating point) whose variables are the
/// coordinates then the support displacements (or their rates).
pub(crate) struct Specializer<'a> {
    /// The model's graph.
    pub(crate) tape: &'a Tape,
    /// The operating point (unused when `symbolic`).
    pub(crate) q0: &'a [f64],
    /// The number of coordinates.
    pub(crate) dof: usize,
    pub(crate) out: Tape,
    pub(crate) work: usize,
    pub(crate) symbolic: bool,
}

/// Work (map entries touched) after which specialization gives up.
const WORK_BUDGET: usize = 4_000_000;

impl Specializer<'_> {
    pub(crate) fn over(&self) -> bool {
        self.out.len() > BUDGET || self.work > WORK_BUDGET
    }

    fn is_zero(&self, n: NodeId) -> bool {
        self.out.constant(n) == Some(0.0)
    }

    /// Sets entry `k` of a gradient or Hessian to `n`, unless `n` is zero (absent).
    fn put<K: Ord>(&self, m: &mut BTreeMap<K, NodeId>, k: K, n: NodeId) {
        if !self.is_zero(n) {
            m.insert(k, n);
        }
    }

    fn constant(&self, v: NodeId) -> Jet {
        Jet {
            v,
            ..Jet::default()
        }
    }

    /// The entries of a + b (or a - b) of two gradients or Hessians.
    fn merge<K: Ord + Copy>(
        &mut self,
        a: &BTreeMap<K, NodeId>,
        b: &BTreeMap<K, NodeId>,
        sub: bool,
    ) -> BTreeMap<K, NodeId> {
        let mut out = a.clone();
        for (&k, &y) in b {
            let x = out.get(&k).copied();
            let t = &mut self.out;
            let r = match (x, sub) {
                (Some(x), false) => t.add(x, y),
                (Some(x), true) => t.sub(x, y),
                (None, false) => y,
                (None, true) => t.neg(y),
            };
            out.remove(&k);
            self.put(&mut out, k, r);
        }
        out
    }

    pub(crate) fn linear(&mut self, a: &Jet, b: &Jet, sub: bool) -> Jet {
        let t = &mut self.out;
        let v = if sub {
            t.sub(a.v, b.v)
        } else {
            t.add(a.v, b.v)
        };
        let g = self.merge(&a.g, &b.g, sub);
        let h = self.merge(&a.h, &b.h, sub);
        self.work += g.len() + h.len();
        Jet { v, g, h }
    }

    fn neg(&mut self, a: &Jet) -> Jet {
        let t = &mut self.out;
        Jet {
            v: t.neg(a.v),
            g: a.g.iter().map(|(&k, &x)| (k, t.neg(x))).collect(),
            h: a.h.iter().map(|(&k, &x)| (k, t.neg(x))).collect(),
        }
    }

    /// c * a for a parameter-only c.
    pub(crate) fn scale(&mut self, a: &Jet, c: NodeId) -> Jet {
        let v = self.out.mul(a.v, c);
        let mut out = self.constant(v);
        for (&k, &x) in &a.g {
            let r = self.out.mul(x, c);
            self.put(&mut out.g, k, r);
        }
        for (&k, &x) in &a.h {
            let r = self.out.mul(x, c);
            self.put(&mut out.h, k, r);
        }
        self.work += out.g.len() + out.h.len();
        out
    }

    /// The Hessian entries of the outer product x y^T + y x^T, scaled by c.
    fn add_outer(
        &mut self,
        h: &mut BTreeMap<(u32, u32), NodeId>,
        x: &BTreeMap<u32, NodeId>,
        y: &BTreeMap<u32, NodeId>,
        c: Option<NodeId>,
    ) {
        let mut terms: BTreeMap<(u32, u32), NodeId> = BTreeMap::new();
        for (&i, &xi) in x {
            for (&j, &yj) in y {
                let p = self.out.mul(xi, yj);
                let key = (i.min(j), i.max(j));
                // x_i y_j lands on (i, j) and y_j x_i on (j, i): both on the upper entry,
                // and on the diagonal twice.
                let p = if i == j { self.out.add(p, p) } else { p };
                let r = match terms.get(&key) {
                    Some(&s) => self.out.add(s, p),
                    None => p,
                };
                terms.insert(key, r);
            }
        }
        self.work += terms.len();
        for (k, mut p) in terms {
            if let Some(c) = c {
                p = self.out.mul(p, c);
            }
            let r = match h.get(&k) {
                Some(&s) => self.out.add(s, p),
                None => p,
            };
            h.remove(&k);
            self.put(h, k, r);
        }
    }

    pub(crate) fn mul(&mut self, a: &Jet, b: &Jet) -> Jet {
        if a.g.is_empty() && a.h.is_empty() {
            return self.scale(b, a.v);
        }
        if b.g.is_empty() && b.h.is_empty() {
            return self.scale(a, b.v);
        }
        // (ab)' = a b' + b a'; (ab)'' = a b'' + b a'' + a' b'^T + b' a'^T.
        let sa = self.scale(b, a.v);
        let sb = self.scale(a, b.v);
        let mut out = self.linear(&sa, &sb, false);
        out.v = self.out.mul(a.v, b.v);
        self.add_outer(&mut out.h, &a.g, &b.g, None);
        out
    }

    /// f(a) from f(a.v), f'(a.v) and f''(a.v).
    fn chain(&mut self, a: &Jet, f: NodeId, d1: NodeId, d2: NodeId) -> Jet {
        let mut out = self.scale(a, d1);
        out.v = f;
        if !self.is_zero(d2) && !a.g.is_empty() {
            // f'' a' a'^T: half of the symmetric outer product a' a'^T + a' a'^T.
            let half = self.out.num(0.5);
            let c = self.out.mul(d2, half);
            let g = a.g.clone();
            self.add_outer(&mut out.h, &g, &g, Some(c));
        }
        out
    }

    fn unary(&mut self, op: Op, a: &Jet) -> Jet {
        if a.g.is_empty() && a.h.is_empty() {
            let v = self.apply(op, a.v);
            return self.constant(v);
        }
        let x = a.v;
        let t = &mut self.out;
        let (f, d1, d2) = match op {
            Op::Sin(_) => {
                let s = t.sin(x);
                let c = t.cos(x);
                (s, c, t.neg(s))
            }
            Op::Cos(_) => {
                let s = t.sin(x);
                let c = t.cos(x);
                (c, t.neg(s), t.neg(c))
            }
            Op::Tan(_) => {
                // tan' = 1 + tan^2, tan'' = 2 tan (1 + tan^2)
                let tn = t.tan(x);
                let t2 = t.powi(tn, 2);
                let one = t.num(1.0);
                let d1 = t.add(one, t2);
                let two = t.num(2.0);
                let tt = t.mul(two, tn);
                (tn, d1, t.mul(tt, d1))
            }
            Op::Sqrt(_) => {
                // sqrt' = 1 / (2 sqrt x), sqrt'' = -sqrt' / (2 x)
                let s = t.sqrt(x);
                let two = t.num(2.0);
                let den = t.mul(two, s);
                let one = t.num(1.0);
                let d1 = t.div(one, den);
                let den2 = t.mul(two, x);
                let q = t.div(d1, den2);
                (s, d1, t.neg(q))
            }
            Op::Powi(_, k) => {
                let f = t.powi(x, k);
                let p1 = t.powi(x, k - 1);
                let ck = t.num(k as f64);
                let d1 = t.mul(ck, p1);
                let p2 = t.powi(x, k - 2);
                let ck2 = t.num((k as f64) * (k as f64 - 1.0));
                (f, d1, t.mul(ck2, p2))
            }
            _ => unreachable!("not a unary operation"),
        };
        self.chain(a, f, d1, d2)
    }

    fn apply(&mut self, op: Op, x: NodeId) -> NodeId {
        let t = &mut self.out;
        match op {
            Op::Sin(_) => t.sin(x),
            Op::Cos(_) => t.cos(x),
            Op::Tan(_) => t.tan(x),
            Op::Sqrt(_) => t.sqrt(x),
            Op::Powi(_, k) => t.powi(x, k),
            _ => unreachable!("not a unary operation"),
        }
    }

    fn div(&mut self, a: &Jet, b: &Jet) -> Jet {
        if b.g.is_empty() && b.h.is_empty() {
            // a / c, as the interpreter divides (not a multiplication by 1 / c).
            let v = self.out.div(a.v, b.v);
            let mut out = self.constant(v);
            for (&k, &x) in &a.g {
                let r = self.out.div(x, b.v);
                self.put(&mut out.g, k, r);
            }
            for (&k, &x) in &a.h {
                let r = self.out.div(x, b.v);
                self.put(&mut out.h, k, r);
            }
            return out;
        }
        // 1 / b: f' = -1 / b^2, f'' = 2 / b^3.
        let x = b.v;
        let t = &mut self.out;
        let one = t.num(1.0);
        let f = t.div(one, x);
        let f2 = t.powi(f, 2);
        let d1 = t.neg(f2);
        let two = t.num(2.0);
        let f3 = t.powi(f, 3);
        let d2 = t.mul(two, f3);
        let r = self.chain(b, f, d1, d2);
        self.mul(a, &r)
    }

    /// Jets of `roots` with respect to `vars`, or `None` past the budget.
    pub(crate) fn run(&mut self, roots: &[NodeId], vars: Vars) -> Option<Vec<Jet>> {
        let tape = self.tape;
        let need = tape.needed(roots);
        let mut vals: Vec<Option<Jet>> = vec![None; tape.len()];
        for (i, op) in tape.ops().iter().enumerate() {
            if !need[i] {
                continue;
            }
            let get = |vals: &Vec<Option<Jet>>, n: NodeId| {
                vals[n as usize].clone().expect("operand evaluated first")
            };
            let jet = match *op {
                Op::Const(bits) => {
                    let v = self.out.num(f64::from_bits(bits));
                    self.constant(v)
                }
                Op::Param(p) => {
                    let v = self.out.leaf(Op::Param(p));
                    self.constant(v)
                }
                Op::Coord(k) => {
                    let v = if self.symbolic {
                        self.out.leaf(Op::Coord(k))
                    } else {
                        self.out.num(self.q0[k as usize])
                    };
                    let mut j = self.constant(v);
                    if vars == Vars::Positions {
                        j.g.insert(k, self.out.num(1.0));
                    }
                    j
                }
                Op::Rate(k) => {
                    let v = self.out.num(0.0);
                    let mut j = self.constant(v);
                    if vars == Vars::Rates {
                        j.g.insert(k, self.out.num(1.0));
                    }
                    j
                }
                // At rest; variables n + k when symbolic.
                Op::Support(k) | Op::SupportRate(k) => {
                    let v = self.out.num(0.0);
                    let mut j = self.constant(v);
                    let along = matches!(
                        (op, vars),
                        (Op::Support(_), Vars::Positions) | (Op::SupportRate(_), Vars::Rates)
                    );
                    if self.symbolic && along {
                        j.g.insert(self.dof as u32 + k, self.out.num(1.0));
                    }
                    j
                }
                Op::SupportAccel(_) => {
                    let v = self.out.num(0.0);
                    self.constant(v)
                }
                Op::Add(a, b) => {
                    let (a, b) = (get(&vals, a), get(&vals, b));
                    self.linear(&a, &b, false)
                }
                Op::Sub(a, b) => {
                    let (a, b) = (get(&vals, a), get(&vals, b));
                    self.linear(&a, &b, true)
                }
                Op::Mul(a, b) => {
                    let (a, b) = (get(&vals, a), get(&vals, b));
                    self.mul(&a, &b)
                }
                Op::Div(a, b) => {
                    let (a, b) = (get(&vals, a), get(&vals, b));
                    self.div(&a, &b)
                }
                Op::Neg(a) => {
                    let a = get(&vals, a);
                    self.neg(&a)
                }
                Op::Sin(a) | Op::Cos(a) | Op::Tan(a) | Op::Sqrt(a) | Op::Powi(a, _) => {
                    let a = get(&vals, a);
                    self.unary(*op, &a)
                }
            };
            vals[i] = Some(jet);
            if self.over() {
                return None;
            }
        }
        Some(
            roots
                .iter()
                .map(|&r| vals[r as usize].clone().expect("root evaluated"))
                .collect(),
        )
    }
}
