//! The resolved model: names bound, units in SI, every expression a node of one [`Tape`].

use crate::ast::Loc;
use crate::tape::{NodeId, Tape};
use crate::units::Dim;
use humanvib_core::SpringLaw;

pub use humanvib_core::CoordinateKind;

/// The dimension of a coordinate of a kind: the core, which knows no units, cannot say it.
pub trait CoordinateDim {
    /// Its dimension.
    fn dim(self) -> Dim;
}

impl CoordinateDim for CoordinateKind {
    fn dim(self) -> Dim {
        match self {
            CoordinateKind::Length => Dim::LENGTH,
            CoordinateKind::Angle => Dim::ANGLE,
        }
    }
}

/// A named value with its location.
#[derive(Clone, Debug)]
pub struct Named {
    /// Its name.
    pub name: String,
    /// Where it was declared.
    pub loc: Loc,
}

/// A parameter.
#[derive(Clone, Debug)]
pub struct Param {
    /// Name and place.
    pub id: Named,
    /// Value in SI.
    pub si: f64,
    /// Dimension.
    pub dim: Dim,
    /// The SI unit written for reports (`kg`, `N/m`, ...).
    pub unit: String,
}

/// A generalized coordinate.
#[derive(Clone, Debug)]
pub struct Coord {
    /// Name and place.
    pub id: Named,
    /// Length or angle.
    pub kind: CoordinateKind,
}

/// A body's mass properties and placement.
#[derive(Clone, Debug)]
pub struct Body {
    /// Name and place.
    pub id: Named,
    /// Mass (parameters only).
    pub mass: NodeId,
    /// Rotational inertia about the centre of mass, if rigid.
    pub inertia: Option<NodeId>,
    /// x of the centre of mass.
    pub x: NodeId,
    /// z of the centre of mass.
    pub z: NodeId,
    /// Orientation.
    pub angle: NodeId,
}

/// A spring or damper.
#[derive(Clone, Debug)]
pub struct Element {
    /// Name and place.
    pub id: Named,
    /// Its constant (parameters only), SI.
    pub constant: NodeId,
    /// A spring's nonlinear terms (none: linear; always none for a damper).
    pub law: Law,
    /// The stretch, a length or an angle.
    pub stretch: NodeId,
    /// The stretch's dimension.
    pub dim: Dim,
}

/// A spring's terms beyond its constant, each a parameter-only node, SI
/// (`humanvib_core::SpringLaw` states the law).
#[derive(Clone, Debug, Default)]
pub struct Law {
    /// k2.
    pub quadratic: Option<NodeId>,
    /// k3.
    pub cubic: Option<NodeId>,
    /// The clearance.
    pub gap: Option<NodeId>,
    /// Whether it only pushes.
    pub contact: bool,
}

impl Law {
    /// Whether the spring is linear.
    pub fn is_linear(&self) -> bool {
        self.quadratic.is_none() && self.cubic.is_none() && self.gap.is_none() && !self.contact
    }
}

impl Element {
    /// Whether the stretch is a length or an angle.
    pub fn kind(&self) -> CoordinateKind {
        if self.dim == Dim::ANGLE {
            CoordinateKind::Angle
        } else {
            CoordinateKind::Length
        }
    }
}

/// The springs' laws at the parameter values `params` (SI), from their constants' and
/// terms' nodes on `tape`.
pub fn spring_laws(
    tape: &Tape,
    params: &[f64],
    constants: &[NodeId],
    laws: &[Law],
) -> Vec<SpringLaw> {
    let k = crate::eval::eval_constants(tape, params, constants);
    let term =
        |n: Option<NodeId>| n.map_or(0.0, |n| crate::eval::eval_constants(tape, params, &[n])[0]);
    laws.iter()
        .zip(k)
        .map(|(l, k)| SpringLaw {
            k,
            quadratic: term(l.quadratic),
            cubic: term(l.cubic),
            gap: term(l.gap),
            contact: l.contact,
        })
        .collect()
}

/// A named response quantity.
#[derive(Clone, Debug)]
pub struct Output {
    /// Name and place.
    pub id: Named,
    /// Its expression.
    pub node: NodeId,
    /// Length or angle.
    pub kind: CoordinateKind,
}

/// A resolved model, ready to linearize.
#[derive(Clone, Debug)]
pub struct Model {
    /// Public name (`thesis-9dof`).
    pub name: String,
    /// Rust type name.
    pub type_name: String,
    /// Description (the doc comment).
    pub description: String,
    /// Parameters in declaration order.
    pub params: Vec<Param>,
    /// Generalized coordinates in matrix order.
    pub coords: Vec<Coord>,
    /// Supports; each has two displacement variables, x then z.
    pub supports: Vec<Named>,
    /// Bodies.
    pub bodies: Vec<Body>,
    /// Springs.
    pub springs: Vec<Element>,
    /// Dampers.
    pub dampers: Vec<Element>,
    /// Outputs: named response quantities (lengths or angles).
    pub outputs: Vec<Output>,
    /// Gravity vector (x, z) in m/s^2, if declared.
    pub gravity: Option<(f64, f64)>,
    /// The operating point, SI: where the model is linearized. The declared configuration
    /// until the pipeline has settled the model; then its equilibrium.
    pub q0: Vec<f64>,
    /// The declared configuration, SI: the `operating_point` as written (unlisted
    /// coordinates zero).
    pub declared: Vec<f64>,
    /// Whether the operating point is the equilibrium reached from `declared` (no
    /// `operating_point` section, or `operating_point settle`), not `declared` itself.
    pub settle: bool,
    /// Whether zero-stiffness modes are accepted.
    pub allow_free_modes: bool,
    /// The expression graph.
    pub tape: Tape,
    /// Kinetic energy T(q, q', u, u').
    pub kinetic: NodeId,
    /// Potential energy of gravity V_g(q, u).
    pub gravity_potential: NodeId,
    /// Dissipation function D = sum 1/2 c s'^2 of the dampers.
    pub dissipation: NodeId,
    /// For each coordinate, where its kinematics are written: the joint it drives, else its
    /// declaration.
    pub motion_locs: Vec<Loc>,
    /// The whole model declaration's location.
    pub loc: Loc,
}

impl Model {
    /// Whether some spring has a nonlinear law.
    pub fn nonlinear(&self) -> bool {
        self.springs.iter().any(|s| !s.law.is_linear())
    }

    /// The springs' laws at the parameter values `params` (SI).
    pub fn spring_laws(&self, params: &[f64]) -> Vec<SpringLaw> {
        let constants: Vec<NodeId> = self.springs.iter().map(|e| e.constant).collect();
        let laws: Vec<Law> = self.springs.iter().map(|e| e.law.clone()).collect();
        spring_laws(&self.tape, params, &constants, &laws)
    }

    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.coords.len()
    }
    /// Number of support displacement variables (two per support).
    pub fn support_vars(&self) -> usize {
        2 * self.supports.len()
    }
}
