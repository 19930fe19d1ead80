//! A tape's nodes as [`Expr`]essions: each operation applied to its operands' expressions,
//! in tape order, each node once.

use super::expr::{Atom, Expr};
use crate::tape::{NodeId, Op, Tape};

/// The most terms one expression may have while it is built: past it the model is too
/// large to print.
pub const TERM_LIMIT: usize = 4_000;

/// A node's expression grew past [`TERM_LIMIT`] terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooLarge;

/// The expressions of `roots` on `tape`, with every leaf an atom except the coordinates
/// `q` gives numbers for.
pub fn expressions(
    tape: &Tape,
    roots: &[NodeId],
    q: Option<&[f64]>,
) -> Result<Vec<Expr>, TooLarge> {
    let need = tape.needed(roots);
    let mut vals: Vec<Option<Expr>> = vec![None; tape.len()];
    for (i, op) in tape.ops().iter().enumerate() {
        if !need[i] {
            continue;
        }
        let get = |n: NodeId| vals[n as usize].as_ref().expect("operand first");
        let e = match *op {
            Op::Const(bits) => Expr::num(f64::from_bits(bits)),
            Op::Param(p) => Expr::atom(Atom::Param(p)),
            Op::Coord(k) => match q {
                Some(q) => Expr::num(q[k as usize]),
                None => Expr::atom(Atom::Coord(k)),
            },
            Op::Rate(k) => Expr::atom(Atom::Rate(k)),
            Op::Support(k) => Expr::atom(Atom::Support(k)),
            Op::SupportRate(k) => Expr::atom(Atom::SupportRate(k)),
            Op::SupportAccel(k) => Expr::atom(Atom::SupportAccel(k)),
            Op::Add(a, b) => get(a).add(get(b)),
            Op::Sub(a, b) => get(a).sub(get(b)),
            Op::Mul(a, b) => get(a).mul(get(b)),
            Op::Div(a, b) => get(a).div(get(b)),
            Op::Neg(a) => get(a).neg(),
            Op::Sin(a) => get(a).sin(),
            Op::Cos(a) => get(a).cos(),
            Op::Tan(a) => get(a).tan(),
            Op::Sqrt(a) => get(a).sqrt(),
            Op::Powi(a, n) => get(a).powi(n),
        };
        if e.len() > TERM_LIMIT {
            return Err(TooLarge);
        }
        vals[i] = Some(e);
    }
    Ok(roots
        .iter()
        .map(|&r| vals[r as usize].clone().expect("root evaluated"))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pendulums_height_and_a_springs_energy() {
        // z = -l cos(q); 1/2 k (q - q0)^2 with numbers folded.
        let mut t = Tape::new();
        let (l, k, q) = (
            t.leaf(Op::Param(0)),
            t.leaf(Op::Param(1)),
            t.leaf(Op::Coord(0)),
        );
        let c = t.cos(q);
        let lc = t.mul(l, c);
        let z = t.neg(lc);
        let half = t.num(0.5);
        let q0 = t.num(0.1);
        let s = t.sub(q, q0);
        let s2 = t.powi(s, 2);
        let hk = t.mul(half, k);
        let v = t.mul(hk, s2);
        let e = expressions(&t, &[z, v], None).unwrap();
        let (pl, pk, pq) = (
            Expr::atom(Atom::Param(0)),
            Expr::atom(Atom::Param(1)),
            Expr::atom(Atom::Coord(0)),
        );
        assert_eq!(e[0], pl.mul(&pq.cos()).neg());
        // 1/2 k (q^2 - 0.2 q + 0.01), multiplied out.
        let want = pk
            .mul(&pq.powi(2).sub(&pq.scale(0.2)).add(&Expr::num(0.1 * 0.1)))
            .scale(0.5);
        assert_eq!(e[1].len(), 3);
        let diff = e[1].sub(&want);
        assert!(diff.is_zero(), "{diff:?}");
        // At q = 0.1 the spring's energy is zero and z is -l cos(0.1).
        let at = expressions(&t, &[z, v], Some(&[0.1])).unwrap();
        assert_eq!(at[0], pl.scale(-(0.1f64.cos())));
        assert!(at[1].is_zero());
    }
}
