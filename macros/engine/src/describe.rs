//! Computes a model's [`Description`] from its resolved form: values and first derivatives
//! of the bodies' placements and the elements' stretches in the declared configuration (the
//! model as written, before it settles under its own weight), through the
//! tape's interpreter with first-order dual numbers; joints and what each stretch reads from
//! the (selected) declaration, whose names the resolved model has bound.

use crate::ast::{self, Expr, JointKind as AstJointKind, ModelAst};
use crate::description::{
    Anchor, BodyDescription, BodyKind, Component, Description, ElementDescription, ElementKind,
    JointDescription, JointKind, Read,
};
use crate::eval::{State, Val, eval};
use crate::model::{Element, Model};
use crate::tape::NodeId;
use crate::units::Dim;
use nalgebra::{Dyn, U1};
use num_dual::{Derivative, DualDVec64};

/// A root's value in the declared configuration (every support at rest) and its gradients with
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
        .declared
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
    // Every root the description reads, in one pass over the tape: per body its placement,
    // mass and inertia (a point body repeats its mass there, to keep five roots a body);
    // per element its stretch and constant.
    let body_roots = model
        .bodies
        .iter()
        .flat_map(|b| [b.x, b.z, b.angle, b.mass, b.inertia.unwrap_or(b.mass)]);
    let element_roots = |es: &[Element]| {
        es.iter()
            .flat_map(|e| [e.stretch, e.constant])
            .collect::<Vec<_>>()
    };
    let roots: Vec<NodeId> = body_roots
        .chain(element_roots(&model.springs))
        .chain(element_roots(&model.dampers))
        .collect();
    let mut values = derivatives(model, &roots).into_iter();
    let mut take = |k: usize| values.by_ref().take(k).collect::<Vec<_>>();
    let placed = take(5 * model.bodies.len());
    let springs = take(2 * model.springs.len());
    let dampers = take(2 * model.dampers.len());
    let mut bodies = bodies(model, &placed);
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
        springs: elements(model, &model.springs, springs, &ast.springs),
        dampers: elements(model, &model.dampers, dampers, &ast.dampers),
        supports,
    }
}

/// The bodies' masses, kinds and placements, from their five roots each (x, z, angle,
/// mass, inertia); joints are filled in by the caller.
fn bodies(model: &Model, placed: &[Derivatives]) -> Vec<BodyDescription> {
    model
        .bodies
        .iter()
        .zip(placed.chunks(5))
        .map(|(b, p)| {
            let kind = match b.inertia {
                Some(_) => BodyKind::Rigid {
                    inertia: p[4].value,
                },
                None => BodyKind::Point,
            };
            // Moved by no coordinate but by a support's displacement: resting on it.
            let placement = &p[..3];
            let still = placement.iter().all(|d| d.q.iter().all(|&g| g == 0.0));
            let support = placement
                .iter()
                .find_map(|d| d.u.iter().position(|&g| g != 0.0))
                .filter(|_| still)
                .map(|k| k / 2);
            BodyDescription {
                name: b.id.name.clone(),
                mass: p[3].value,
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

/// The springs or dampers of the model, from their two roots each (stretch, constant), with
/// what their stretches (as declared) read.
fn elements(
    model: &Model,
    resolved: &[Element],
    values: Vec<Derivatives>,
    decls: &[ast::Guarded<ast::ElementDecl>],
) -> Vec<ElementDescription> {
    let decls: Vec<&ast::ElementDecl> = ast::items(decls).collect();
    let mut values = values.into_iter();
    resolved
        .iter()
        .map(|e| {
            let (stretch, constant) = (values.next(), values.next());
            let (stretch, constant) = (stretch.expect("a stretch"), constant.expect("a constant"));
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
                constant: constant.value,
                stretch: stretch.value,
                gradient: stretch.q,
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
