//! The energies of a model file, for its nonlinear methods: the compiled model's expression
//! graph and roots without its source positions (the compiler's spans are not `Send`, a
//! `FileModel` is), with the nodes each energy needs found once.

use humanvib_core::{Energies, SpringLaw, State};
use humanvib_engine::eval::{Val, eval, eval_all, eval_constants};
use humanvib_engine::model::{Law, Model, spring_laws};
use humanvib_engine::sensitivity_code::{EnergyRoots, SensitivityCode, sensitivity_code_of};
use humanvib_engine::tape::{NodeId, Op, Tape};
use num_dual::DualNum;
use std::sync::{Arc, OnceLock};

/// Roots and the nodes they need.
#[derive(Clone, Debug)]
struct Roots {
    nodes: Vec<NodeId>,
    need: Vec<bool>,
}

impl Roots {
    fn new(tape: &Tape, nodes: Vec<NodeId>) -> Roots {
        let need = tape.needed(&nodes);
        Roots { nodes, need }
    }
}

/// A compiled model's energies with its written parameter values.
#[derive(Clone, Debug)]
pub(crate) struct FileEnergies {
    params: Vec<f64>,
    /// Shared: the same energies at other parameter values copy nothing else.
    graph: Arc<Graph>,
}

/// What [`FileEnergies`] at any parameter values share: the graph, its roots and the
/// nodes they need.
#[derive(Debug)]
struct Graph {
    tape: Tape,
    kinetic: Roots,
    dissipation: Roots,
    gravity: Roots,
    stretches: Roots,
    constants: Vec<NodeId>,
    /// The springs' laws, when some spring has a nonlinear one.
    nonlinear: Option<Vec<Law>>,
    constant_roots: Roots,
    outputs: Roots,
    /// Per parameter, whether the potential reads it ([`FileEnergies::potential_uses`]).
    potential_reads: Vec<bool>,
    /// The second derivatives as a graph over parameters and coordinates, with the nodes
    /// all its entries need and those the potential's need; `None` for a model too large.
    /// Made when first asked for (sensitivities).
    code: OnceLock<Option<Code>>,
    /// The number of coordinates and of support variables.
    sizes: (usize, usize),
}

/// A model's [`SensitivityCode`] and the nodes each of its uses needs.
#[derive(Debug)]
pub(crate) struct Code {
    pub(crate) code: SensitivityCode,
    /// The matrices' derivatives: the potential's gradient and Hessian, T's and D's
    /// Hessians, the outputs' gradients.
    pub(crate) derivatives: Vec<bool>,
    /// The equilibrium's motion: the potential's gradient and Hessian.
    pub(crate) potential: Vec<bool>,
    /// Newton's equilibrium: the potential's parts (gravity's, the stretches', the
    /// constants').
    pub(crate) parts: Vec<bool>,
    /// The linear system: the parts, T's and D's Hessians, the outputs' gradients.
    pub(crate) linear: Vec<bool>,
    /// Whether no entry of the matrices (V's, T's and D's Hessians, the outputs'
    /// gradients) reads a coordinate, as in a lumped model: then they do not move with
    /// the equilibrium, and their derivatives at a fixed operating point are the total ones.
    pub(crate) fixed_matrices: bool,
}

/// The roots of one energy function, for [`FileEnergies::all_dual`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Part {
    /// T.
    Kinetic,
    /// D.
    Dissipation,
    /// V_g.
    Gravity,
    /// The springs' stretches.
    Stretches,
    /// The springs' constants.
    Constants,
    /// The outputs.
    Outputs,
}

impl FileEnergies {
    pub(crate) fn new(m: &Model) -> FileEnergies {
        let tape = &m.tape;
        let gravity = Roots::new(tape, vec![m.gravity_potential]);
        let stretches = Roots::new(tape, m.springs.iter().map(|e| e.stretch).collect());
        let constant_roots = Roots::new(tape, m.springs.iter().map(|e| e.constant).collect());
        let mut potential_reads = vec![false; m.params.len()];
        for (i, op) in tape.ops().iter().enumerate() {
            if let Op::Param(k) = op
                && [&gravity, &stretches, &constant_roots]
                    .iter()
                    .any(|r| r.need[i])
            {
                potential_reads[*k as usize] = true;
            }
        }
        FileEnergies {
            params: m.params.iter().map(|p| p.si).collect(),
            graph: Arc::new(Graph {
                kinetic: Roots::new(tape, vec![m.kinetic]),
                dissipation: Roots::new(tape, vec![m.dissipation]),
                gravity,
                stretches,
                constants: m.springs.iter().map(|e| e.constant).collect(),
                nonlinear: m
                    .nonlinear()
                    .then(|| m.springs.iter().map(|e| e.law.clone()).collect()),
                constant_roots,
                outputs: Roots::new(tape, m.outputs.iter().map(|o| o.node).collect()),
                potential_reads,
                code: OnceLock::new(),
                sizes: (m.dof(), m.support_vars()),
                tape: m.tape.clone(),
            }),
        }
    }

    fn run<D: DualNum<Primitive = f64>>(&self, roots: &Roots, s: &State<'_, D>) -> Vec<D> {
        let vals = eval(&self.graph.tape, &roots.need, &self.params, s);
        roots
            .nodes
            .iter()
            .map(|&r| {
                vals[r as usize]
                    .clone()
                    .map_or(D::from(0.0), Val::into_dual)
            })
            .collect()
    }

    /// The first spring with a nonlinear law, if any.
    pub(crate) fn nonlinear_spring(&self) -> Option<usize> {
        self.graph
            .nonlinear
            .as_ref()
            .and_then(|laws| laws.iter().position(|l| !l.is_linear()))
    }

    /// Whether the potential (gravity's and the springs') reads parameter `j`: where it
    /// does not, the equilibrium does not move with it.
    pub(crate) fn potential_uses(&self, j: usize) -> bool {
        self.graph.potential_reads[j]
    }

    /// The model's [`SensitivityCode`], unless it is too large to have one.
    pub(crate) fn code(&self) -> Option<&Code> {
        if self.graph.nonlinear.is_some() {
            // The code assembles every spring as `1/2 k s^2`.
            return None;
        }
        self.graph
            .code
            .get_or_init(|| {
                let code = sensitivity_code_of(EnergyRoots {
                    tape: &self.graph.tape,
                    dof: self.graph.sizes.0,
                    support_vars: self.graph.sizes.1,
                    kinetic: self.graph.kinetic.nodes[0],
                    dissipation: self.graph.dissipation.nodes[0],
                    gravity: self.graph.gravity.nodes[0],
                    stretches: &self.graph.stretches.nodes,
                    constants: &self.graph.constant_roots.nodes,
                    outputs: &self.graph.outputs.nodes,
                })?;
                let (potential, kinetics, parts) =
                    (code.potential(), code.kinetics(), code.parts());
                let needed = |a: &[NodeId], b: &[NodeId]| code.tape.needed(&[a, b].concat());
                let hessian: Vec<NodeId> = code.potential_hessian.iter().map(|e| e.2).collect();
                let matrices = needed(&hessian, &kinetics);
                let fixed_matrices = code
                    .tape
                    .ops()
                    .iter()
                    .zip(&matrices)
                    .all(|(op, &need)| !(need && matches!(op, Op::Coord(_))));
                Some(Code {
                    fixed_matrices,
                    derivatives: needed(&potential, &kinetics),
                    potential: code.tape.needed(&potential),
                    parts: code.tape.needed(&parts),
                    linear: needed(&parts, &kinetics),
                    code,
                })
            })
            .as_ref()
    }

    /// The written parameter values, SI.
    pub(crate) fn params(&self) -> &[f64] {
        &self.params
    }

    /// The same energies with other parameter values (SI, in declaration order).
    pub(crate) fn with_params(&self, params: Vec<f64>) -> FileEnergies {
        FileEnergies {
            params,
            graph: Arc::clone(&self.graph),
        }
    }

    /// The roots of each of `parts` with every node of type `D`, the parameters `params`
    /// too, in one walk of the tape: for derivatives with respect to parameters
    /// (`crate::sensitivity`).
    pub(crate) fn all_dual<D: DualNum<Primitive = f64>>(
        &self,
        parts: &[Part],
        params: &[D],
        s: &State<'_, D>,
    ) -> Vec<Vec<D>> {
        let roots: Vec<&Roots> = parts
            .iter()
            .map(|part| match part {
                Part::Kinetic => &self.graph.kinetic,
                Part::Dissipation => &self.graph.dissipation,
                Part::Gravity => &self.graph.gravity,
                Part::Stretches => &self.graph.stretches,
                Part::Constants => &self.graph.constant_roots,
                Part::Outputs => &self.graph.outputs,
            })
            .collect();
        let need: Vec<bool> = (0..self.graph.tape.len())
            .map(|i| roots.iter().any(|r| r.need[i]))
            .collect();
        let vals = eval_all(&self.graph.tape, &need, params, s);
        roots
            .iter()
            .map(|r| {
                r.nodes
                    .iter()
                    .map(|&n| vals[n as usize].clone().unwrap_or_else(|| D::from(0.0)))
                    .collect()
            })
            .collect()
    }

    fn positions<D: DualNum<Primitive = f64>>(&self, roots: &Roots, q: &[D], u: &[D]) -> Vec<D> {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        self.run(roots, &s)
    }
}

impl Energies for FileEnergies {
    fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
        self.run(&self.graph.kinetic, s).remove(0)
    }
    fn dissipation<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
        self.run(&self.graph.dissipation, s).remove(0)
    }
    fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> D {
        self.positions(&self.graph.gravity, q, u).remove(0)
    }
    fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D> {
        self.positions(&self.graph.stretches, q, u)
    }
    fn spring_constants(&self) -> Vec<f64> {
        eval_constants(&self.graph.tape, &self.params, &self.graph.constants)
    }
    fn spring_laws(&self) -> Vec<SpringLaw> {
        match &self.graph.nonlinear {
            Some(laws) => spring_laws(&self.graph.tape, &self.params, &self.graph.constants, laws),
            None => self
                .spring_constants()
                .into_iter()
                .map(SpringLaw::linear)
                .collect(),
        }
    }
    fn outputs<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D> {
        self.positions(&self.graph.outputs, q, u)
    }
}
