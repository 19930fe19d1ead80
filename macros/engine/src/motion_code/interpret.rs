//! A tight `f64` interpreter of the derived equations of motion: the nodes the roots need,
//! renumbered densely, evaluated in one pass with the operations in the order the generated
//! code performs them (so both give the same bits).

use crate::tape::{NodeId, Op, Tape};
use humanvib_core::motion::MotionState;

/// The needed part of a tape as a dense program, and where each root is in it.
#[derive(Clone, Debug)]
pub(super) struct Program {
    /// Operations over earlier steps' indices.
    steps: Vec<Op>,
}

impl Program {
    /// The steps `roots` need, and each root's step.
    pub(super) fn new(tape: &Tape, roots: &[NodeId]) -> (Program, Vec<usize>) {
        let need = tape.needed(roots);
        let mut at: Vec<NodeId> = vec![0; tape.len()];
        let mut steps = Vec::new();
        for (i, op) in tape.ops().iter().enumerate() {
            if !need[i] {
                continue;
            }
            let r = |n: NodeId| at[n as usize];
            let op = match *op {
                Op::Add(a, b) => Op::Add(r(a), r(b)),
                Op::Sub(a, b) => Op::Sub(r(a), r(b)),
                Op::Mul(a, b) => Op::Mul(r(a), r(b)),
                Op::Div(a, b) => Op::Div(r(a), r(b)),
                Op::Neg(a) => Op::Neg(r(a)),
                Op::Sin(a) => Op::Sin(r(a)),
                Op::Cos(a) => Op::Cos(r(a)),
                Op::Tan(a) => Op::Tan(r(a)),
                Op::Sqrt(a) => Op::Sqrt(r(a)),
                Op::Powi(a, k) => Op::Powi(r(a), k),
                leaf => leaf,
            };
            at[i] = steps.len() as NodeId;
            steps.push(op);
        }
        let slots = roots.iter().map(|&n| at[n as usize] as usize).collect();
        (Program { steps }, slots)
    }

    /// Number of steps.
    pub(super) fn len(&self) -> usize {
        self.steps.len()
    }

    /// Every step's value, into `v` (cleared first). The state's and the parameters'
    /// lengths are the caller's to check.
    pub(super) fn run(&self, params: &[f64], x: &MotionState<'_>, v: &mut Vec<f64>) {
        v.clear();
        v.reserve(self.steps.len());
        for op in &self.steps {
            let y = match *op {
                Op::Const(bits) => f64::from_bits(bits),
                Op::Param(i) => params[i as usize],
                Op::Coord(i) => x.q[i as usize],
                Op::Rate(i) => x.qd[i as usize],
                Op::Support(i) => x.u[i as usize],
                Op::SupportRate(i) => x.ud[i as usize],
                Op::SupportAccel(i) => x.udd[i as usize],
                arith => arith.compute(v).expect("an arithmetic operation"),
            };
            v.push(y);
        }
    }
}
