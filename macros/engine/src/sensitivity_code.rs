//! The second derivatives a model's matrices are made of, as one graph over its parameters
//! and coordinates: what exact sensitivities evaluate with first-order dual numbers in the
//! parameters' directions, instead of second-order dual numbers over the state nested in
//! them (`humanvib::sensitivity`).
//!
//! The model's graph is evaluated once with symbolic second-order dual numbers (the jets of
//! [`crate::specialize`]), with each coordinate kept a leaf of the new graph and the
//! support displacements (rates for T and D) as further variables at rest. Every entry of
//! the Hessians of `T` and `D` over the rates, of the written potential
//! `V = V_g + sum 1/2 k s^2` over the positions, of `dV/dq`, and of the outputs' gradients
//! is then a node; folding drops what is zero (a lumped model's stretches have no second
//! derivative). Evaluating the graph at the parameters and the operating point gives
//! [`crate::linearize()`]'s matrices; evaluating it with dual numbers gives their
//! derivatives along parameters and along the operating point's motion.

use crate::jet::{Jet, Specializer, Vars};
use crate::model::Model;
use crate::tape::{NodeId, Tape};

/// Entries `(i, j, node)` of a symmetric matrix, `i <= j`.
pub type Upper = Vec<(usize, usize, NodeId)>;

/// A value with its gradient's and Hessian's non-zero entries over the positions.
#[derive(Clone, Debug)]
pub struct Entries {
    /// The value.
    pub value: NodeId,
    /// `(i, node)`.
    pub gradient: Vec<(usize, NodeId)>,
    /// `(i, j, node)`, `i <= j`.
    pub hessian: Upper,
}

impl Entries {
    fn of(j: &Jet, vars: usize) -> Entries {
        Entries {
            value: j.v,
            gradient: gradient(j, vars),
            hessian: upper(j),
        }
    }

    fn nodes(&self) -> impl Iterator<Item = NodeId> + '_ {
        std::iter::once(self.value)
            .chain(self.gradient.iter().map(|e| e.1))
            .chain(self.hessian.iter().map(|e| e.2))
    }
}

/// The graph and where each matrix entry is in it. Variables are the `dof` coordinates then
/// the `vars - dof` support variables.
///
/// ```
/// use humanvib_engine::{compile_text, sensitivity_code::sensitivity_code};
///
/// let family = compile_text(
///     "pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///     }",
/// ).unwrap();
/// let code = sensitivity_code(&family.members[0].model).unwrap();
/// // V = m g z + k (z - floor.z)^2 / 2: d2V/dz2 = k, d2V/dz dfloor.z = -k.
/// let k = code.potential_hessian.iter().find(|e| (e.0, e.1) == (0, 0)).unwrap().2;
/// let values = code.evaluate(&[80.0, 40_000.0], &[-0.02]);
/// assert_eq!(values[k as usize], 40_000.0);
/// ```
#[derive(Clone, Debug)]
pub struct SensitivityCode {
    /// Nodes over the parameters and the coordinates.
    pub tape: Tape,
    /// Number of coordinates.
    pub dof: usize,
    /// Number of variables: coordinates and support variables.
    pub vars: usize,
    /// Non-zero entries of d2T/dx' dx' (the rates of coordinates and supports).
    pub kinetic_hessian: Upper,
    /// Non-zero entries of d2D/dx' dx'.
    pub dissipation_hessian: Upper,
    /// Non-zero entries `(i, node)` of dV/dq over the coordinates.
    pub potential_gradient: Vec<(usize, NodeId)>,
    /// Non-zero entries of d2V/dx dx over coordinates and support displacements.
    pub potential_hessian: Upper,
    /// Per output, its gradient's non-zero entries `(i, node)` over the positions.
    pub outputs: Vec<Vec<(usize, NodeId)>>,
    /// The potential's parts as the model writes them, for its equilibrium and the checks:
    /// gravity's `V_g`,
    pub gravity: Entries,
    /// each spring's stretch,
    pub stretches: Vec<Entries>,
    /// and each spring's constant.
    pub constants: Vec<NodeId>,
}

impl SensitivityCode {
    /// Every node the entries are read from.
    pub fn roots(&self) -> Vec<NodeId> {
        let mut r = self.potential();
        r.extend(self.kinetics());
        r.extend(self.parts());
        r
    }

    /// The nodes of the written potential's gradient and Hessian.
    pub fn potential(&self) -> Vec<NodeId> {
        let mut r: Vec<NodeId> = self.potential_gradient.iter().map(|e| e.1).collect();
        r.extend(self.potential_hessian.iter().map(|e| e.2));
        r
    }

    /// The nodes of T's and D's Hessians and of the outputs' gradients.
    pub fn kinetics(&self) -> Vec<NodeId> {
        let mut r: Vec<NodeId> = Vec::new();
        for h in [&self.kinetic_hessian, &self.dissipation_hessian] {
            r.extend(h.iter().map(|e| e.2));
        }
        for o in &self.outputs {
            r.extend(o.iter().map(|e| e.1));
        }
        r
    }

    /// The nodes of the potential's parts ([`SensitivityCode::gravity`], the stretches and
    /// the constants).
    pub fn parts(&self) -> Vec<NodeId> {
        let mut r: Vec<NodeId> = self.gravity.nodes().collect();
        for s in &self.stretches {
            r.extend(s.nodes());
        }
        r.extend(&self.constants);
        r
    }

    /// The value of every node at parameter values `params` (SI, declaration order) and
    /// coordinates `q` (see the example on [`SensitivityCode`]).
    pub fn evaluate(&self, params: &[f64], q: &[f64]) -> Vec<f64> {
        self.evaluate_needed(&self.tape.needed(&self.roots()), params, q)
    }

    /// [`evaluate`](Self::evaluate), only the nodes `need` marks (see [`Tape::needed`]);
    /// the others are NaN.
    pub fn evaluate_needed(&self, need: &[bool], params: &[f64], q: &[f64]) -> Vec<f64> {
        let mut out = Vec::new();
        self.evaluate_needed_into(need, params, q, &mut Vec::new(), &mut out);
        out
    }

    /// [`evaluate_needed`](Self::evaluate_needed) into `out`, with `work` the evaluation's
    /// own storage; both cleared first and their storage kept, so that a caller evaluating
    /// again and again (a fit) allocates once.
    pub fn evaluate_needed_into(
        &self,
        need: &[bool],
        params: &[f64],
        q: &[f64],
        work: &mut Vec<Option<f64>>,
        out: &mut Vec<f64>,
    ) {
        let none: [f64; 0] = [];
        let s = crate::eval::State {
            q,
            qd: &none,
            u: &none,
            ud: &none,
        };
        crate::eval::eval_all_into::<f64>(&self.tape, need, params, &s, work);
        out.clear();
        out.extend(work.iter().map(|v| v.unwrap_or(f64::NAN)));
    }
}

fn upper(j: &Jet) -> Upper {
    j.h.iter()
        .map(|(&(a, b), &n)| (a as usize, b as usize, n))
        .collect()
}

fn gradient(j: &Jet, below: usize) -> Vec<(usize, NodeId)> {
    j.g.iter()
        .filter(|(i, _)| (**i as usize) < below)
        .map(|(&i, &n)| (i as usize, n))
        .collect()
}

/// Where a model's energies are in its graph: what [`sensitivity_code_of`] reads.
#[derive(Clone, Copy, Debug)]
pub struct EnergyRoots<'a> {
    /// The graph.
    pub tape: &'a Tape,
    /// Number of coordinates.
    pub dof: usize,
    /// Number of support variables.
    pub support_vars: usize,
    /// T.
    pub kinetic: NodeId,
    /// D.
    pub dissipation: NodeId,
    /// V_g.
    pub gravity: NodeId,
    /// The springs' stretches.
    pub stretches: &'a [NodeId],
    /// The springs' constants, one per stretch.
    pub constants: &'a [NodeId],
    /// The outputs.
    pub outputs: &'a [NodeId],
}

/// The model's [`SensitivityCode`]; `None` past [`BUDGET`](crate::specialize::BUDGET) (large chains), where the
/// sensitivities keep the nested dual numbers.
pub fn sensitivity_code(model: &Model) -> Option<SensitivityCode> {
    let stretches: Vec<NodeId> = model.springs.iter().map(|e| e.stretch).collect();
    let constants: Vec<NodeId> = model.springs.iter().map(|e| e.constant).collect();
    let outputs: Vec<NodeId> = model.outputs.iter().map(|o| o.node).collect();
    sensitivity_code_of(EnergyRoots {
        tape: &model.tape,
        dof: model.dof(),
        support_vars: model.support_vars(),
        kinetic: model.kinetic,
        dissipation: model.dissipation,
        gravity: model.gravity_potential,
        stretches: &stretches,
        constants: &constants,
        outputs: &outputs,
    })
}

/// [`sensitivity_code`] from where the energies are in the graph.
pub fn sensitivity_code_of(e: EnergyRoots<'_>) -> Option<SensitivityCode> {
    let mut s = Specializer {
        tape: e.tape,
        q0: &[],
        dof: e.dof,
        out: Tape::new(),
        work: 0,
        symbolic: true,
    };
    let t = s.run(&[e.kinetic], Vars::Rates)?.remove(0);
    let d = s.run(&[e.dissipation], Vars::Rates)?.remove(0);
    let gravity = s.run(&[e.gravity], Vars::Positions)?.remove(0);
    let mut v = gravity.clone();
    let stretches = s.run(e.stretches, Vars::Positions)?;
    let constants = s.run(e.constants, Vars::Positions)?;
    // The written potential, V_g + sum 1/2 k s^2.
    for (st, k) in stretches.iter().zip(&constants) {
        let squared = s.mul(st, st);
        let half = s.out.num(0.5);
        let half_k = s.out.mul(k.v, half);
        let term = s.scale(&squared, half_k);
        v = s.linear(&v, &term, false);
        if s.over() {
            return None;
        }
    }
    let outputs = s.run(e.outputs, Vars::Positions)?;
    let vars = e.dof + e.support_vars;
    Some(SensitivityCode {
        dof: e.dof,
        vars,
        kinetic_hessian: upper(&t),
        dissipation_hessian: upper(&d),
        potential_gradient: gradient(&v, e.dof),
        potential_hessian: upper(&v),
        outputs: outputs.iter().map(|o| gradient(o, vars)).collect(),
        gravity: Entries::of(&gravity, vars),
        stretches: stretches.iter().map(|j| Entries::of(j, vars)).collect(),
        constants: constants.iter().map(|k| k.v).collect(),
        tape: s.out,
    })
}
