//! The nonlinear equations of motion `M(q) q'' = f(q, q', u, u', u'')` as new nodes of the
//! model's graph, for straight-line code (generated, `emit`) and for a tight interpreter
//! (a model read at run time, [`MotionCode::evaluate`]).
//!
//! Lagrange's equations, as `humanvib_core::motion` states them, with the potential exactly
//! as written, `V = V_g + sum 1/2 k s^2`, and `L = T - V`:
//!
//! - one reverse sweep of `L` gives `dL/dq` and `p = dT/dq'`; one of `D` gives `dD/dq'`;
//! - `d/dt p` without its `q''` terms, `T_{q'q} q' + T_{q'u} u' + T_{q'u'} u''`, is one
//!   directional derivative of `p` along `(q', u', u'')` (the support accelerations are the
//!   leaf `Op::SupportAccel`), so `f = dL/dq - d/dt p - dD/dq'`;
//! - `M = dp/dq'`, column `j` the derivative of `p` along `q'_j` (n forward sweeps; `p` is
//!   linear in the rates, so `M` depends on `q` and `u` only).
//!
//! Folding on the tape prunes what vanishes: a point mass at `(x, z)` gives the number `m` in
//! `M` and no velocity-product term. A model whose derived graph needs more than [`BUDGET`]
//! nodes gets `None`, and its generated code falls back to the dual-number path.

mod derive;
mod interpret;

use crate::model::Model;
use crate::tape::{NodeId, Op, Tape};
use derive::{gradient, tangent};
use humanvib_core::motion::MotionState;
use interpret::Program;
use nalgebra::{DMatrix, DVector};

/// Largest derived graph (nodes needed by `M` and `f`) that is emitted as code; beyond it
/// the dual-number path is used. A planar chain of 30 links fits, one of 40 does not (`docs/performance.md`).
///
/// ```
/// assert!(humanvib_engine::motion_code::BUDGET >= 10_000);
/// ```
pub const BUDGET: usize = 20_000;

/// `M(q)` and `f(q, q', u, u', u'')` of a model as nodes of one graph over its parameters and
/// state, and a compact program that evaluates them.
///
/// ```
/// use humanvib_core::motion::MotionState;
/// use humanvib_engine::{compile_text, motion_code::motion_code};
/// use nalgebra::{DMatrix, DVector};
///
/// // A 2 kg pendulum of 0.5 m on a pivot that moves.
/// let family = compile_text(
///     "pub model Pendulum {
///         parameters { m = 2 kg; l = 0.5 m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { th: angle }
///         supports { pivot }
///         bodies { bob: point(m); }
///         joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
///     }",
/// ).unwrap();
/// let code = motion_code(&family.members[0].model).unwrap();
/// let (th, udd_x) = (0.4, 3.0);
/// let state = MotionState { q: &[th], qd: &[1.5], u: &[0.0; 2], ud: &[0.0; 2], udd: &[udd_x, 0.0] };
/// let (mut mass, mut force) = (DMatrix::zeros(1, 1), DVector::zeros(1));
/// code.evaluate(&[2.0, 0.5], &state, &mut mass, &mut force).unwrap();
/// // m l^2 th'' = -m g l sin th - m l u_x'' cos th.
/// assert!((mass[(0, 0)] - 0.5).abs() < 1e-15);
/// let f = -2.0 * 0.5 * (9.81 * th.sin() + udd_x * th.cos());
/// assert!((force[0] - f).abs() < 1e-12);
/// assert_eq!((code.dof(), code.support_vars()), (1, 2));
/// assert!(code.nodes() < 100);
/// // A state of the wrong size is an error, not a panic.
/// let short = MotionState { udd: &[], ..state };
/// let e = code.evaluate(&[2.0, 0.5], &short, &mut mass, &mut force).unwrap_err();
/// assert_eq!(e.to_string(), "`udd` has 0 entries; the model has 2");
/// ```
#[derive(Clone, Debug)]
pub struct MotionCode {
    /// The model's graph with the derived nodes appended.
    tape: Tape,
    dof: usize,
    support_vars: usize,
    params: usize,
    /// Non-zero entries (i, j, node), i <= j, of M.
    mass: Vec<(usize, usize, NodeId)>,
    /// f, one node per coordinate.
    force: Vec<NodeId>,
    program: Program,
    /// Each root's step in the program: the mass entries', then the forces'.
    slots: Vec<usize>,
}

/// A part of the arguments of [`MotionCode::evaluate`] has the wrong number of entries
/// (see the example on [`MotionCode`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LengthError {
    /// `params`, `q`, `qd`, `u`, `ud` or `udd`.
    pub part: &'static str,
    /// What the model has.
    pub expected: usize,
    /// What was given.
    pub found: usize,
}

impl std::fmt::Display for LengthError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "`{}` has {} entries; the model has {}",
            self.part, self.found, self.expected
        )
    }
}

impl std::error::Error for LengthError {}

impl MotionCode {
    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Number of support displacement variables (two per support).
    pub fn support_vars(&self) -> usize {
        self.support_vars
    }

    /// Number of nodes `M` and `f` need: the length of the generated code and of the
    /// interpreter's program.
    pub fn nodes(&self) -> usize {
        self.program.len()
    }

    /// The derived graph (the model's nodes and the derivatives').
    pub(crate) fn tape(&self) -> &Tape {
        &self.tape
    }

    /// The non-zero entries (i, j, node), i <= j, of `M`.
    pub(crate) fn mass_entries(&self) -> &[(usize, usize, NodeId)] {
        &self.mass
    }

    /// `f`, one node per coordinate.
    pub(crate) fn force_nodes(&self) -> &[NodeId] {
        &self.force
    }

    /// `M` and `f` at `state` for parameter values `params` (SI, declaration order), into
    /// `mass` and `force` (resized if their shapes are not n x n and n). One buffer of
    /// [`nodes`](Self::nodes) numbers is allocated per call. Non-finite entries give
    /// non-finite results; wrong lengths are an error (see the example on [`MotionCode`]).
    pub fn evaluate(
        &self,
        params: &[f64],
        state: &MotionState<'_>,
        mass: &mut DMatrix<f64>,
        force: &mut DVector<f64>,
    ) -> Result<(), LengthError> {
        let (n, s) = (self.dof, self.support_vars);
        for (part, found, expected) in [
            ("params", params.len(), self.params),
            ("q", state.q.len(), n),
            ("qd", state.qd.len(), n),
            ("u", state.u.len(), s),
            ("ud", state.ud.len(), s),
            ("udd", state.udd.len(), s),
        ] {
            if found != expected {
                return Err(LengthError {
                    part,
                    expected,
                    found,
                });
            }
        }
        let mut v = Vec::new();
        self.program.run(params, state, &mut v);
        if mass.shape() != (n, n) {
            *mass = DMatrix::zeros(n, n);
        } else {
            mass.fill(0.0);
        }
        if force.len() != n {
            *force = DVector::zeros(n);
        }
        let (m_slots, f_slots) = self.slots.split_at(self.mass.len());
        for (&(i, j, _), &k) in self.mass.iter().zip(m_slots) {
            mass[(i, j)] = v[k];
            mass[(j, i)] = v[k];
        }
        for (i, &k) in f_slots.iter().enumerate() {
            force[i] = v[k];
        }
        Ok(())
    }
}

/// The equations of motion of `model` as a derived graph, or `None` if it would need more
/// than [`BUDGET`] nodes or some spring has a nonlinear law (see the example on
/// [`MotionCode`]).
pub fn motion_code(model: &Model) -> Option<MotionCode> {
    // The graph weighs each stretch by `k s`; a nonlinear law goes through the dual numbers
    // (`humanvib_core::motion`), which evaluate the law itself.
    if model.nonlinear() {
        return None;
    }
    let n = model.dof();
    let mut t = model.tape.clone();
    // Intermediate nodes the sweeps may leave unused: far beyond the budget means give up.
    let limit = t.len() + 4 * BUDGET;
    let one = t.num(1.0);
    let minus_one = t.num(-1.0);
    let mut seeds = vec![(model.kinetic, one), (model.gravity_potential, minus_one)];
    for spring in &model.springs {
        // d(1/2 k s^2) = k s ds
        let ks = t.mul(spring.constant, spring.stretch);
        let w = t.neg(ks);
        seeds.push((spring.stretch, w));
    }
    let lagrangian = gradient(&mut t, &seeds, n);
    let dissipation = gradient(&mut t, &[(model.dissipation, one)], n);
    let p = lagrangian.rates;
    // d/dt p, its q'' terms left out: along q -> q', u -> u', u' -> u''.
    let dp = tangent(&mut t, &p, |t, op| match op {
        Op::Coord(k) => Some(t.leaf(Op::Rate(k))),
        Op::Support(k) => Some(t.leaf(Op::SupportRate(k))),
        Op::SupportRate(k) => Some(t.leaf(Op::SupportAccel(k))),
        _ => None,
    });
    let mut force = Vec::with_capacity(n);
    for i in 0..n {
        let a = t.sub(lagrangian.coords[i], dp[i]);
        force.push(t.sub(a, dissipation.rates[i]));
    }
    let mut mass = Vec::new();
    for j in 0..n {
        if t.len() > limit {
            return None;
        }
        let column = tangent(&mut t, &p[..=j], |t, op| {
            (op == Op::Rate(j as u32)).then(|| t.num(1.0))
        });
        for (i, &m) in column.iter().enumerate() {
            if t.constant(m) != Some(0.0) {
                mass.push((i, j, m));
            }
        }
    }
    let mut roots: Vec<NodeId> = mass.iter().map(|e| e.2).collect();
    roots.extend(&force);
    let (program, slots) = Program::new(&t, &roots);
    (program.len() <= BUDGET).then(|| MotionCode {
        tape: t,
        dof: n,
        support_vars: model.support_vars(),
        params: model.params.len(),
        mass,
        force,
        program,
        slots,
    })
}
