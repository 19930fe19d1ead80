//! The mass and stiffness parts of a model as expressions of its parameters alone.
//!
//! Frequencies need M = d2T/dq' dq' and the pieces K is assembled from (gravity's gradient and
//! Hessian, each spring's constant and its stretch's gradient and Hessian over q), not the
//! support couplings or the outputs. The operating point is known at compile time, so the
//! model's graph is evaluated there with symbolic second-order dual numbers (`Jet`): every
//! coordinate is its number at the operating point plus a unit derivative, every support
//! displacement and rate is zero, and each value, gradient and Hessian entry is a node of a
//! new graph over the parameters only. Folding does the rest: `sin(q0)` becomes a number,
//! products with a zero derivative vanish, and a spring whose stretch is linear in q has no
//! Hessian at all. The new graph is printed as straight-line `f64` code (see `emit`), which
//! computes the same quantities as [`crate::linearize()`]'s dual numbers, in a different order
//! of rounding, without any allocation per operation.
//!
//! The derivatives are sparse: a jet keeps only its non-zero entries. A model whose
//! specialization grows beyond [`BUDGET`] nodes (large chains, whose Hessians are dense) gets
//! `None`, and its generated code falls back to the full linearization; so does a model
//! with a nonlinear spring (its parts assemble every spring as `1/2 k s^2`).

pub use crate::jet::BUDGET;

use crate::jet::{Specializer, Vars};
use crate::model::Model;
use crate::tape::{NodeId, Tape};
use std::collections::BTreeMap;

/// The specialized graph and where each part of M and K is in it.
///
/// ```
/// use humanvib_engine::{assemble_mass_stiffness, compile_text, specialize::mass_stiffness_code};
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
/// let model = &family.members[0].model;
/// let code = mass_stiffness_code(model).unwrap();
/// assert!(!code.roots().is_empty());
/// let lin = assemble_mass_stiffness(code.evaluate(&[80.0, 40_000.0]));
/// assert_eq!((lin.mass[(0, 0)], lin.stiffness[(0, 0)]), (80.0, 40_000.0));
/// assert!((lin.spring_forces[0] + 80.0 * 9.81).abs() < 1e-9); // compressed by the weight
/// ```
#[derive(Clone, Debug)]
pub struct MassStiffnessCode {
    /// Nodes over the parameters only (no coordinate, rate or support leaf).
    pub tape: Tape,
    /// Number of coordinates.
    pub dof: usize,
    /// Non-zero entries (i, j, node), i <= j, of M = d2T/dq' dq'.
    pub mass: Vec<(usize, usize, NodeId)>,
    /// Non-zero entries (i, j, node), i <= j, of C = d2D/dq' dq'.
    pub damping: Vec<(usize, usize, NodeId)>,
    /// Non-zero entries (i, node) of dV_g/dq.
    pub gravity_gradient: Vec<(usize, NodeId)>,
    /// Non-zero entries (i, j, node), i <= j, of d2V_g/dq dq.
    pub gravity_hessian: Vec<(usize, usize, NodeId)>,
    /// Each spring's constant.
    pub spring_constants: Vec<NodeId>,
    /// Each damper's constant.
    pub damper_constants: Vec<NodeId>,
    /// Non-zero entries (spring, i, node) of ds/dq.
    pub stretch_gradients: Vec<(usize, usize, NodeId)>,
    /// Non-zero entries (spring, i, j, node), i <= j, of d2s/dq dq.
    pub stretch_hessians: Vec<(usize, usize, usize, NodeId)>,
    /// Each stretch's value.
    pub stretch_values: Vec<NodeId>,
    /// Whether the model settles (see [`MassStiffnessParts::settle`](crate::linearize::MassStiffnessParts::settle)).
    pub settle: bool,
    /// The coordinates along which it is quadratic (see
    /// [`linear_coordinates`](crate::degree::linear_coordinates)); empty unless it settles.
    pub linear: Vec<bool>,
}

impl MassStiffnessCode {
    /// Every node the parts are read from (see the example on [`MassStiffnessCode`]).
    pub fn roots(&self) -> Vec<NodeId> {
        let mut r: Vec<NodeId> = Vec::new();
        r.extend(self.mass.iter().map(|e| e.2));
        r.extend(self.damping.iter().map(|e| e.2));
        r.extend(self.gravity_gradient.iter().map(|e| e.1));
        r.extend(self.gravity_hessian.iter().map(|e| e.2));
        r.extend(&self.spring_constants);
        r.extend(&self.damper_constants);
        r.extend(self.stretch_gradients.iter().map(|e| e.2));
        r.extend(self.stretch_hessians.iter().map(|e| e.3));
        r.extend(&self.stretch_values);
        r
    }

    /// Evaluates the parts for parameter values `params` (SI, declaration order), as the
    /// emitted code does (see the example on [`MassStiffnessCode`]).
    pub fn evaluate(&self, params: &[f64]) -> crate::linearize::MassStiffnessParts {
        let roots = self.roots();
        let vals = crate::eval::eval_constants(&self.tape, params, &roots);
        let mut it = vals.into_iter();
        let nk = self.spring_constants.len();
        let nd = self.damper_constants.len();
        let mut p = crate::linearize::MassStiffnessParts::zeros(self.dof, nk, nd);
        for &(i, j, _) in &self.mass {
            let v = it.next().expect("one value per root");
            p.mass[(i, j)] = v;
            p.mass[(j, i)] = v;
        }
        for &(i, j, _) in &self.damping {
            let v = it.next().expect("one value per root");
            p.damping[(i, j)] = v;
            p.damping[(j, i)] = v;
        }
        for &(i, _) in &self.gravity_gradient {
            p.gravity_gradient[i] = it.next().expect("one value per root");
        }
        for &(i, j, _) in &self.gravity_hessian {
            let v = it.next().expect("one value per root");
            p.gravity_hessian[(i, j)] = v;
            p.gravity_hessian[(j, i)] = v;
        }
        for k in 0..nk {
            p.spring_constants[k] = it.next().expect("one value per root");
        }
        for k in 0..nd {
            p.damper_constants[k] = it.next().expect("one value per root");
        }
        for &(s, i, _) in &self.stretch_gradients {
            p.stretch_gradients[(s, i)] = it.next().expect("one value per root");
        }
        for &(s, i, j, _) in &self.stretch_hessians {
            p.stretch_hessians
                .push((s, i, j, it.next().expect("one value per root")));
        }
        for k in 0..nk {
            p.stretch_values[k] = it.next().expect("one value per root");
        }
        p.settle = self.settle;
        p.linear.clone_from(&self.linear);
        p
    }
}

fn upper(h: &BTreeMap<(u32, u32), NodeId>) -> Vec<(usize, usize, NodeId)> {
    h.iter()
        .map(|(&(i, j), &n)| (i as usize, j as usize, n))
        .collect()
}

/// Specializes `model` at its operating point; `None` if the result would exceed [`BUDGET`].
///
/// ```
/// use humanvib_engine::{assemble_mass_stiffness, compile_text, specialize::mass_stiffness_code};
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
/// let model = &family.members[0].model;
/// let code = mass_stiffness_code(model).unwrap();
/// assert!(!code.roots().is_empty());
/// let lin = assemble_mass_stiffness(code.evaluate(&[80.0, 40_000.0]));
/// assert_eq!((lin.mass[(0, 0)], lin.stiffness[(0, 0)]), (80.0, 40_000.0));
/// assert!((lin.spring_forces[0] + 80.0 * 9.81).abs() < 1e-9); // compressed by the weight
/// ```
pub fn mass_stiffness_code(model: &Model) -> Option<MassStiffnessCode> {
    // The parts assemble each spring as `1/2 k s^2`; a nonlinear law goes through `linearize`.
    if model.nonlinear() {
        return None;
    }
    let mut s = Specializer {
        tape: &model.tape,
        q0: &model.q0,
        dof: model.dof(),
        out: Tape::new(),
        work: 0,
        symbolic: false,
    };
    let t = s.run(&[model.kinetic], Vars::Rates)?.remove(0);
    let d = s.run(&[model.dissipation], Vars::Rates)?.remove(0);
    let g = s
        .run(&[model.gravity_potential], Vars::Positions)?
        .remove(0);
    let stretch_roots: Vec<NodeId> = model.springs.iter().map(|e| e.stretch).collect();
    let stretches = s.run(&stretch_roots, Vars::Positions)?;
    let constants =
        |els: &[crate::model::Element], s: &mut Specializer<'_>| -> Option<Vec<NodeId>> {
            let roots: Vec<NodeId> = els.iter().map(|e| e.constant).collect();
            Some(
                s.run(&roots, Vars::Positions)?
                    .into_iter()
                    .map(|j| j.v)
                    .collect(),
            )
        };
    let spring_constants = constants(&model.springs, &mut s)?;
    let damper_constants = constants(&model.dampers, &mut s)?;
    let mut stretch_gradients = Vec::new();
    let mut stretch_hessians = Vec::new();
    for (k, j) in stretches.iter().enumerate() {
        stretch_gradients.extend(j.g.iter().map(|(&i, &n)| (k, i as usize, n)));
        stretch_hessians.extend(upper(&j.h).into_iter().map(|(i, jj, n)| (k, i, jj, n)));
    }
    Some(MassStiffnessCode {
        dof: model.dof(),
        mass: upper(&t.h),
        damping: upper(&d.h),
        gravity_gradient: g.g.iter().map(|(&i, &n)| (i as usize, n)).collect(),
        gravity_hessian: upper(&g.h),
        spring_constants,
        damper_constants,
        stretch_gradients,
        stretch_hessians,
        stretch_values: stretches.iter().map(|j| j.v).collect(),
        settle: model.settle,
        // Code specialized at one equilibrium is exact at another only if the step there
        // moves coordinates along which the potential is quadratic.
        linear: if model.settle {
            crate::degree::linear_coordinates(model)
        } else {
            vec![]
        },
        tape: s.out,
    })
}
