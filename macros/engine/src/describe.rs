//! Computes a model's [`Description`] from its resolved form: values and first derivatives
//! of the bodies' placements and the elements' stretches at the operating point, through the
//! tape's interpreter with first-order dual numbers; joints and what each stretch reads from
//! the (selected) declaration, whose names the resolved model has bound.

use crate::ast::{self, Expr, JointKind as AstJointKind, ModelAst};
use crate::description::{
    Anchor, BodyDescription, BodyKind, Component, Description, ElementDescription, ElementKind,
    JointDescription, JointKind, Read,
};
use crate::eval::{State, Val, eval, eval_constants};
use crate::model::{Element, Model};
use crate::tape::NodeId;
use crate::units::Dim;
use nalgebra::{Dyn, U1};
use num_dual::{Derivative, DualDVec64};

/// A root's value at the operating point (every support at rest) and its gradients with
/// respect to the coordinates and to the support displacements.
struct Derivatives {
    value: f64,
    q: Vec<f64>,
    u: Vec<f64>,
}

/// The [`Derivatives`] of `roots`, by one pass of first-order duals seeded on every
/// coordinate and support displacement.
fn derivatives(model: &Model, roots: &[NodeId]) -> Vec<Derivatives> {
    let (n, s) = (model.dof(), model.support_vars());
    let seeded = |i: usize, v: f64| {
        let mut d = DualDVec64::from_re(v);
        d.eps = Derivative::derivative_generic(Dyn(n + s), U1, i);
        d
    };
    let q: Vec<DualDVec64> = model
        .q0
        .iter()
        .enumerate()
        .map(|(i, &v)| seeded(i, v))
        .collect();
    let u: Vec<DualDVec64> = (0..s).map(|k| seeded(n + k, 0.0)).collect();
    let zeros = |k: usize| vec![DualDVec64::from_re(0.0); k];
    let (qd, ud) = (zeros(n), zeros(s));
    let state = State {
        q: &q,
        qd: &qd,
        u: &u,
        ud: &ud,
    };
    let params: Vec<f64> = model.params.iter().map(|p| p.si).collect();
    let vals = eval(&model.tape, &model.tape.needed(roots), &params, &state);
    roots
        .iter()
        .map(|&r| {
            let (value, g) = match &vals[r as usize] {
                Some(Val::V(d)) => (d.re, d.eps.clone().unwrap_generic(Dyn(n + s), U1)),
                Some(Val::C(c)) => (*c, nalgebra::DVector::zeros(n + s)),
                None => (f64::NAN, nalgebra::DVector::zeros(n + s)),
            };
            Derivatives {
                value,
                q: g.as_slice()[..n].to_vec(),
                u: g.as_slice()[n..].to_vec(),
            }
        })
        .collect()
}

/// The description of `model`; `ast` is the declaration it was resolved from, with the
/// variant's choices made (its joints and stretches name what the model holds).
pub fn describe(ast: &ModelAst, model: &Model) -> Description {
    let supports: Vec<String> = model.supports.iter().map(|s| s.name.clone()).collect();
    let mut bodies = bodies(model);
    for j in ast::items(&ast.joints) {
        let child = model.bodies.iter().position(|b| j.child == b.id.name);
        let coordinate = model.coords.iter().position(|c| j.coord == c.id.name);
        let parent = anchor(model, &j.parent.to_string());
        let (Some(child), Some(coordinate), Some(parent)) = (child, coordinate, parent) else {
            continue;
        };
        let b = &bodies[child];
        let kind = match j.kind {
            AstJointKind::Pin { .. } => JointKind::Pin,
            AstJointKind::Slider { .. } => JointKind::Slider,
        };
        // Turning about the pin by d(angle) moves the centre by d(angle) (-r_z, r_x), r the
        // centre less the pin; the parent does not move with the joint's own coordinate.
        let w = b.dangle[coordinate];
        let hinge = (kind == JointKind::Pin && w != 0.0).then(|| {
            let (rx, rz) = (b.dz[coordinate] / w, -b.dx[coordinate] / w);
            (b.x - rx, b.z - rz)
        });
        bodies[child].joint = Some(JointDescription {
            name: j.name.to_string(),
            kind,
            parent,
            coordinate,
            hinge,
        });
    }
    Description {
        bodies,
        springs: elements(model, &model.springs, ast::items(&ast.springs).collect()),
        dampers: elements(model, &model.dampers, ast::items(&ast.dampers).collect()),
        supports,
    }
}

/// The bodies' masses, kinds and placements; joints are filled in by the caller.
fn bodies(model: &Model) -> Vec<BodyDescription> {
    let roots: Vec<NodeId> = model
        .bodies
        .iter()
        .flat_map(|b| [b.x, b.z, b.angle])
        .collect();
    let placed = derivatives(model, &roots);
    let params: Vec<f64> = model.params.iter().map(|p| p.si).collect();
    model
        .bodies
        .iter()
        .zip(placed.chunks(3))
        .map(|(b, p)| {
            let mut constants = eval_constants(&model.tape, &params, &[b.mass]);
            let kind = match b.inertia {
                Some(i) => BodyKind::Rigid {
                    inertia: eval_constants(&model.tape, &params, &[i])[0],
                },
                None => BodyKind::Point,
            };
            // Moved by no coordinate but by a support's displacement: resting on it.
            let still = p.iter().all(|d| d.q.iter().all(|&g| g == 0.0));
            let support = p
                .iter()
                .find_map(|d| d.u.iter().position(|&g| g != 0.0))
                .filter(|_| still)
                .map(|k| k / 2);
            BodyDescription {
                name: b.id.name.clone(),
                mass: constants.remove(0),
                kind,
                x: p[0].value,
                z: p[1].value,
                angle: p[2].value,
                dx: p[0].q.clone(),
                dz: p[1].q.clone(),
                dangle: p[2].q.clone(),
                joint: None,
                support,
            }
        })
        .collect()
}

/// A body or support by name.
fn anchor(model: &Model, name: &str) -> Option<Anchor> {
    let support = model.supports.iter().position(|s| s.name == name);
    let body = model.bodies.iter().position(|b| b.id.name == name);
    support.map(Anchor::Support).or(body.map(Anchor::Body))
}

/// The springs or dampers of the model, with what their stretches (as declared) read.
fn elements(
    model: &Model,
    resolved: &[Element],
    decls: Vec<&ast::ElementDecl>,
) -> Vec<ElementDescription> {
    let roots: Vec<NodeId> = resolved.iter().map(|e| e.stretch).collect();
    let stretches = derivatives(model, &roots);
    let params: Vec<f64> = model.params.iter().map(|p| p.si).collect();
    let constants: Vec<NodeId> = resolved.iter().map(|e| e.constant).collect();
    let constants = eval_constants(&model.tape, &params, &constants);
    resolved
        .iter()
        .zip(stretches)
        .zip(constants)
        .map(|((e, d), constant)| {
            let mut reads = Vec::new();
            if let Some(d) = decls.iter().find(|d| d.name == e.id.name) {
                collect_reads(model, &d.stretch, &mut reads);
            }
            ElementDescription {
                name: e.id.name.clone(),
                kind: if e.dim == Dim::ANGLE {
                    ElementKind::Torsional
                } else {
                    ElementKind::Translational
                },
                constant,
                stretch: d.value,
                gradient: d.q,
                reads,
            }
        })
        .collect()
}

/// The bodies', supports' and coordinates' quantities `e` reads, in the order written.
fn collect_reads(model: &Model, e: &Expr, out: &mut Vec<Read>) {
    match e {
        Expr::Field(base, field) => {
            let component = match field.to_string().as_str() {
                "x" => Component::X,
                "z" => Component::Z,
                _ => Component::Angle,
            };
            let read = match anchor(model, &base.to_string()) {
                Some(Anchor::Body(b)) => Read::Body(b, component),
                Some(Anchor::Support(s)) => Read::Support(s, component),
                None => return,
            };
            if !out.contains(&read) {
                out.push(read);
            }
        }
        Expr::Name(name) => {
            if let Some(k) = model.coords.iter().position(|c| *name == c.id.name) {
                let read = Read::Coordinate(k);
                if !out.contains(&read) {
                    out.push(read);
                }
            }
        }
        Expr::Neg(a, _) | Expr::Pow(a, _, _) => collect_reads(model, a, out),
        Expr::Binary(_, a, b, _) => {
            collect_reads(model, a, out);
            collect_reads(model, b, out);
        }
        Expr::Call(_, args, _) => args.iter().for_each(|a| collect_reads(model, a, out)),
        Expr::Number(..) | Expr::Quantity(_) => {}
    }
}
