//! Linearization at the operating point with dual numbers: the core's
//! ([`humanvib_core::linearize`](mod@humanvib_core::linearize), the operating point of [`humanvib_core::equilibrium`], the
//! mass-and-stiffness assembly of [`humanvib_core::mass_stiffness`]), re-exported here, and
//! the interpreter's energies ([`TapeEnergies`]) that the compiler linearizes.

use crate::eval::{State, Val, eval_roots};
use crate::model::Model;
use crate::tape::NodeId;
use num_dual::DualNum;

pub use humanvib_core::Energies;
pub use humanvib_core::linalg::inverse_cholesky_factor;
pub use humanvib_core::linearize::{Layout, Linearization, Matrices, linearize};
pub use humanvib_core::mass_stiffness::{
    MassStiffnessLinearization, MassStiffnessParts, assemble_mass_stiffness,
};

/// The interpreter's view of a resolved model: its tape evaluated with given parameters.
pub struct TapeEnergies<'a> {
    /// The model.
    pub model: &'a Model,
    /// Parameter values, SI, in declaration order.
    pub params: Vec<f64>,
}

impl<'a> TapeEnergies<'a> {
    /// With the model's literal parameter values.
    pub fn new(model: &'a Model) -> TapeEnergies<'a> {
        TapeEnergies {
            model,
            params: model.params.iter().map(|p| p.si).collect(),
        }
    }

    fn run<D: DualNum<Primitive = f64>>(&self, roots: &[NodeId], s: &State<'_, D>) -> Vec<D> {
        eval_roots(&self.model.tape, roots, &self.params, s)
            .into_iter()
            .map(|v| v.map_or(D::from(0.0), Val::into_dual))
            .collect()
    }

    /// The model's layout.
    pub fn layout(&self) -> Layout {
        Layout {
            dof: self.model.dof(),
            support_vars: self.model.support_vars(),
            q0: self.model.q0.clone(),
        }
    }
}

impl Energies for TapeEnergies<'_> {
    fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
        self.run(&[self.model.kinetic], s).remove(0)
    }

    fn dissipation<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
        self.run(&[self.model.dissipation], s).remove(0)
    }

    fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> D {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        self.run(&[self.model.gravity_potential], &s).remove(0)
    }

    fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D> {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        let roots: Vec<NodeId> = self.model.springs.iter().map(|e| e.stretch).collect();
        self.run(&roots, &s)
    }

    fn spring_constants(&self) -> Vec<f64> {
        let roots: Vec<NodeId> = self.model.springs.iter().map(|e| e.constant).collect();
        crate::eval::eval_constants(&self.model.tape, &self.params, &roots)
    }

    fn spring_laws(&self) -> Vec<humanvib_core::SpringLaw> {
        self.model.spring_laws(&self.params)
    }

    fn outputs<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D> {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        let roots: Vec<NodeId> = self.model.outputs.iter().map(|o| o.node).collect();
        self.run(&roots, &s)
    }
}
