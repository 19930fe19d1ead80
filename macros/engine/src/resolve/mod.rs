//! Name resolution, unit checking and kinematics: [`ModelAst`] -> [`Model`].
//!
//! Every expression is lowered into the model's [`Tape`] together with its dimension, so a
//! unit mistake anywhere is found here, with the span of the offending expression. Joints are
//! turned into body placements (a pendulum's kinematics are generated, never written by
//! hand), and the energies are assembled from the bodies: T = sum 1/2 m |r'|^2 + 1/2 I phi'^2
//! and V_g = - sum m g . r.
//!
//! One file per concept: `names` (declarations, scopes, lookups), `expressions`
//! (lowering with dimension checks), `kinematics` (joints -> frames), `energies` (bodies,
//! springs, dampers, outputs) and `messages` (suggestions and public names).

mod energies;
mod expressions;
mod kinematics;
mod messages;
mod names;

pub use messages::kebab;

use crate::ast::*;
use crate::diagnostics::Diagnostics;
use crate::model::*;
use crate::tape::{NodeId, Tape};
use std::collections::HashMap;

/// Built-in names of expressions.
pub const BUILTINS: &[&str] = &["g", "pi"];
/// Functions of expressions.
pub const FUNCTIONS: &[&str] = &["sin", "cos", "tan", "sqrt"];

/// What a name stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sym {
    Param(usize),
    Coord(usize),
    Support(usize),
    Body(usize),
}

impl Sym {
    fn what(self) -> &'static str {
        match self {
            Sym::Param(_) => "a parameter",
            Sym::Coord(_) => "a coordinate",
            Sym::Support(_) => "a support",
            Sym::Body(_) => "a body",
        }
    }
}

/// A frame attached to a body: origin, orientation, centre of mass.
#[derive(Clone, Copy, Debug)]
struct Frame {
    ox: NodeId,
    oz: NodeId,
    phi: NodeId,
    cx: NodeId,
    cz: NodeId,
}

/// Where expressions may look.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Scope {
    /// Parameters and numbers only (masses, constants, directions).
    Constant,
    /// Also coordinates and supports (body placements).
    Placement,
    /// Also bodies' x, z and angle (stretches).
    Element,
}

/// The state of one resolution: the graph being built, the names declared so far, and what
/// has been used.
struct Resolver<'a> {
    cx: &'a mut Diagnostics,
    tape: Tape,
    names: HashMap<String, (Sym, Loc)>,
    params: Vec<Param>,
    coords: Vec<Coord>,
    supports: Vec<Named>,
    /// Whether each body's name was declared (a duplicate's was not).
    body_declared: Vec<bool>,
    frames: Vec<Option<Frame>>,
    used_params: Vec<bool>,
    used_coords: Vec<bool>,
    gravity: Option<(f64, f64, f64)>,
}

impl Resolver<'_> {
    fn err(&mut self, loc: Loc, message: impl AsRef<str>, help: Option<&str>) {
        self.cx.error(loc, message, help);
    }
}

/// The statements of every section, with their guards dropped (a selected model's guards
/// all hold).
struct Sections<'a> {
    parameters: Vec<&'a Assign>,
    coordinates: Vec<&'a CoordDecl>,
    supports: Vec<&'a syn::Ident>,
    bodies: Vec<&'a BodyDecl>,
    joints: Vec<&'a JointDecl>,
    springs: Vec<&'a ElementDecl>,
    dampers: Vec<&'a ElementDecl>,
    operating_point: Vec<&'a Assign>,
    outputs: Vec<&'a OutputDecl>,
}

impl<'a> Sections<'a> {
    fn of(ast: &'a ModelAst) -> Sections<'a> {
        Sections {
            parameters: items(&ast.parameters).collect(),
            coordinates: items(&ast.coordinates).collect(),
            supports: items(&ast.supports).collect(),
            bodies: items(&ast.bodies).collect(),
            joints: items(&ast.joints).collect(),
            springs: items(&ast.springs).collect(),
            dampers: items(&ast.dampers).collect(),
            operating_point: items(&ast.operating_point).collect(),
            outputs: items(&ast.outputs).collect(),
        }
    }
}

/// Resolves a parsed model (a selected variant: its guards hold). Every problem found is
/// pushed into `cx`; the model is returned only if there was none.
pub fn resolve(ast: &ModelAst, cx: &mut Diagnostics) -> Option<Model> {
    let before = cx.len();
    let s = Sections::of(ast);
    let mut r = Resolver {
        cx,
        tape: Tape::new(),
        names: HashMap::new(),
        params: vec![],
        coords: vec![],
        supports: vec![],
        body_declared: vec![false; s.bodies.len()],
        frames: vec![None; s.bodies.len()],
        used_params: vec![],
        used_coords: vec![],
        gravity: None,
    };
    let model_loc = Loc::of(&ast.ident);
    // Gravity first: `g` may appear in expressions.
    r.gravity(&ast.gravity);
    r.declare_all(&s, model_loc);
    let masses = r.masses_and_placements(&s.bodies);
    r.joints(&s.bodies, &s.joints);
    let bodies = r.bodies(&s.bodies, &masses);
    let (kinetic, gravity_potential) = r.body_energies(&bodies);
    let springs = r.elements(&s.springs, true);
    let dampers = r.elements(&s.dampers, false);
    let dissipation = r.dissipation(&dampers);
    let outputs = r.outputs(&s.outputs);
    let q0 = r.operating_point(&s.operating_point);
    // Declared but never used: a sign of a typo or of a forgotten element (reported only
    // when all else resolved, since an earlier error can hide a use).
    if r.cx.len() == before {
        r.unused();
    }
    if r.cx.len() > before {
        return None;
    }
    let motion_locs = r.motion_locs(&s.joints);
    let name = match &ast.public_name {
        Some((n, _)) => n.clone(),
        None => kebab(&ast.ident.to_string()),
    };
    Some(Model {
        name,
        type_name: ast.ident.to_string(),
        description: ast.doc.clone(),
        params: r.params,
        coords: r.coords,
        supports: r.supports,
        bodies,
        springs,
        dampers,
        outputs,
        gravity: r.gravity.map(|(_, gx, gz)| (gx, gz)),
        declared: q0.clone(),
        q0,
        settle: ast.operating_point_mode != Some(crate::ast::PointMode::Claim),
        allow_free_modes: ast.allow_free_modes,
        tape: r.tape,
        kinetic,
        gravity_potential,
        dissipation,
        motion_locs,
        loc: model_loc,
    })
}
