//! Kinematics: where each body is. A body is placed directly (`at (x, z)`) or by the joint
//! it hangs from (`pin`, `slider`), in the frame of its parent; joints are placed parents
//! first, and a body left unplaced is part of a cycle or an orphan.

use super::{Frame, Resolver, Scope, Sym};
use crate::ast::*;
use crate::model::CoordinateKind;
use crate::tape::{NodeId, Op};
use crate::units::Dim;
use std::collections::HashMap;

/// A body's mass and, if rigid, its rotational inertia (parameter-only nodes).
pub(super) type Mass = Option<(NodeId, Option<NodeId>)>;

impl Resolver<'_> {
    /// Each body's mass properties, and the frames of the bodies placed with `at`.
    pub(super) fn masses_and_placements(&mut self, bodies: &[&BodyDecl]) -> Vec<Mass> {
        let mut masses: Vec<Mass> = vec![None; bodies.len()];
        for (i, b) in bodies.iter().enumerate() {
            let m = self.positive(&b.mass, Dim::MASS, &format!("the mass of `{}`", b.name));
            let inertia = match &b.inertia {
                Some(e) => self
                    .positive(
                        e,
                        Dim::INERTIA,
                        &format!("the rotational inertia of `{}`", b.name),
                    )
                    .map(Some),
                None => Some(None),
            };
            if let (Some(m), Some(inertia)) = (m, inertia) {
                masses[i] = Some((m, inertia));
            }
            if let Some(at) = &b.at {
                self.frames[i] = self.placed_at(b, at);
            }
        }
        masses
    }

    /// The frame of a body placed with `at (x, z)` (and `angle`, for a rigid body).
    fn placed_at(&mut self, b: &BodyDecl, at: &Placement) -> Option<Frame> {
        let x = self.expect(&at.x, Scope::Placement, Dim::LENGTH, "a position");
        let z = self.expect(&at.z, Scope::Placement, Dim::LENGTH, "a position");
        let phi = match &at.angle {
            Some(a) => {
                if b.inertia.is_none() {
                    self.err(
                        a.loc(),
                        format!("`{}` is a point body, which has no orientation", b.name),
                        Some("declare it `rigid(mass, inertia)` to give it an angle"),
                    );
                }
                self.expect(a, Scope::Placement, Dim::ANGLE, "an angle")
            }
            None => Some(self.tape.num(0.0)),
        };
        let (x, z, phi) = (x?, z?, phi?);
        Some(Frame {
            ox: x,
            oz: z,
            phi,
            cx: x,
            cz: z,
        })
    }

    /// Places the bodies that hang from joints, parents first, and reports the joints that
    /// are duplicates, malformed, or part of a cycle, and the bodies left unplaced.
    pub(super) fn joints(&mut self, bodies: &[&BodyDecl], joints: &[&JointDecl]) {
        let mut joint_names: HashMap<String, Loc> = HashMap::new();
        for jd in joints.iter().copied() {
            let n = jd.name.to_string();
            if let Some(prev) = joint_names.get(&n).copied() {
                self.err(Loc::of(&jd.name), format!("duplicate joint `{n}`"), None);
                self.err(prev, format!("`{n}` first declared here"), None);
            } else {
                joint_names.insert(n, Loc::of(&jd.name));
            }
        }
        let (child_of, joint_failed) = self.tree(bodies, joints);
        let placed = self.place_all(joints, &child_of);
        for (c, b) in bodies.iter().enumerate() {
            if placed[c] || !self.body_declared[c] {
                continue;
            }
            match child_of[c] {
                Some(j) => self.err(
                    Loc::of(&joints[j].child),
                    format!(
                        "joint `{}` is part of a cycle: `{}` hangs, through its parents, from itself",
                        joints[j].name, b.name
                    ),
                    Some("joints form a tree rooted at bodies placed with `at` or at supports"),
                ),
                None if b.at.is_some() || joint_failed[c] => {} // its error is reported already
                None => self.err(
                    Loc::of(&b.name),
                    format!("body `{}` has no placement", b.name),
                    Some("give it `at (x, z)` or make it the child of a joint"),
                ),
            }
        }
    }

    /// For each body, the joint it hangs from; and whether a joint naming it as its child
    /// failed (its placement error is reported already).
    fn tree(
        &mut self,
        bodies: &[&BodyDecl],
        joints: &[&JointDecl],
    ) -> (Vec<Option<usize>>, Vec<bool>) {
        let mut child_of: Vec<Option<usize>> = vec![None; bodies.len()];
        let mut joint_failed: Vec<bool> = vec![false; bodies.len()];
        for (j, jd) in joints.iter().enumerate() {
            let is_body = |s: Sym| matches!(s, Sym::Body(_));
            let Some(Sym::Body(child)) =
                self.find(&jd.child, is_body, "a joint's child is a body", "body")
            else {
                continue;
            };
            joint_failed[child] = true;
            let is_parent = |s: Sym| matches!(s, Sym::Body(_) | Sym::Support(_));
            let role = "a joint's parent is a body or a support";
            if self.find(&jd.parent, is_parent, role, "parent").is_none() {
                continue;
            }
            if jd.parent == jd.child {
                self.err(
                    Loc::of(&jd.child),
                    format!("`{}` cannot hang from itself", jd.child),
                    None,
                );
                continue;
            }
            if bodies[child].at.is_some() {
                self.err(
                    Loc::of(&jd.child),
                    format!(
                        "`{}` is placed twice: by `at` in `bodies` and by joint `{}`",
                        jd.child, jd.name
                    ),
                    Some("a body is placed either by `at (x, z)` or by one joint"),
                );
                continue;
            }
            joint_failed[child] = false;
            if let Some(prev) = child_of[child] {
                self.err(
                    Loc::of(&jd.child),
                    format!(
                        "`{}` already hangs from joint `{}`: a body has one parent",
                        jd.child, joints[prev].name
                    ),
                    None,
                );
                continue;
            }
            child_of[child] = Some(j);
        }
        (child_of, joint_failed)
    }

    /// Places the children of joints in dependency order; returns which bodies are placed
    /// (anything left is a cycle or an orphan).
    fn place_all(&mut self, joints: &[&JointDecl], child_of: &[Option<usize>]) -> Vec<bool> {
        let mut placed: Vec<bool> = self.frames.iter().map(Option::is_some).collect();
        let mut progress = true;
        while progress {
            progress = false;
            for c in 0..child_of.len() {
                let Some(j) = child_of[c] else { continue };
                if placed[c] {
                    continue;
                }
                let jd = joints[j];
                let parent_frame = match self.lookup(&jd.parent) {
                    Some(Sym::Support(s)) => Some(self.support_frame(s)),
                    Some(Sym::Body(p)) => {
                        if !placed[p] {
                            continue;
                        }
                        self.frames[p]
                    }
                    _ => None,
                };
                placed[c] = true;
                progress = true;
                let Some(pf) = parent_frame else { continue };
                if let Some(f) = self.place(jd, pf) {
                    self.frames[c] = Some(f);
                }
            }
        }
        placed
    }

    /// A support's frame: at its displacement, not turned.
    fn support_frame(&mut self, s: usize) -> Frame {
        let x = self.tape.leaf(Op::Support((2 * s) as u32));
        let z = self.tape.leaf(Op::Support((2 * s + 1) as u32));
        let zero = self.tape.num(0.0);
        Frame {
            ox: x,
            oz: z,
            phi: zero,
            cx: x,
            cz: z,
        }
    }

    /// The frame of a joint's child, in its parent's frame `pf`.
    fn place(&mut self, jd: &JointDecl, pf: Frame) -> Option<Frame> {
        let (ax, az) = self.pair(&jd.at, Scope::Constant, "a joint's point")?;
        let (cxl, czl) = self.pair(&jd.centre, Scope::Constant, "a centre of mass")?;
        let coord = self.find_coord(&jd.coord, "a joint moves along a coordinate")?;
        self.used_coords[coord] = true;
        let q = self.tape.leaf(Op::Coord(coord as u32));
        let kind = self.coords[coord].kind;
        let (ox, oz, phi) = match &jd.kind {
            JointKind::Pin { absolute } => {
                if kind != CoordinateKind::Angle {
                    self.err(
                        Loc::of(&jd.coord),
                        format!(
                            "a pin turns through an angle, but `{}` is a length coordinate",
                            jd.coord
                        ),
                        Some("declare it `name: angle` in `coordinates`"),
                    );
                    return None;
                }
                let (rx, rz) = self.rotate(pf.phi, ax, az);
                let ox = self.tape.add(pf.ox, rx);
                let oz = self.tape.add(pf.oz, rz);
                let phi = if *absolute {
                    q
                } else {
                    self.tape.add(pf.phi, q)
                };
                (ox, oz, phi)
            }
            JointKind::Slider { along } => {
                if kind != CoordinateKind::Length {
                    self.err(
                        Loc::of(&jd.coord),
                        format!(
                            "a slider moves through a length, but `{}` is an angle coordinate",
                            jd.coord
                        ),
                        None,
                    );
                    return None;
                }
                let (px, pz) = self.slide(along, q, ax, az)?;
                let (rx, rz) = self.rotate(pf.phi, px, pz);
                (self.tape.add(pf.ox, rx), self.tape.add(pf.oz, rz), pf.phi)
            }
        };
        let (rx, rz) = self.rotate(phi, cxl, czl);
        let cx = self.tape.add(ox, rx);
        let cz = self.tape.add(oz, rz);
        Some(Frame {
            ox,
            oz,
            phi,
            cx,
            cz,
        })
    }

    /// A slider's point `(ax, az) + q u` in its parent's frame, u the unit direction.
    fn slide(
        &mut self,
        along: &(Expr, Expr),
        q: NodeId,
        ax: NodeId,
        az: NodeId,
    ) -> Option<(NodeId, NodeId)> {
        let dx = self.expect(&along.0, Scope::Constant, Dim::NONE, "a direction");
        let dz = self.expect(&along.1, Scope::Constant, Dim::NONE, "a direction");
        let (dx, dz) = (dx?, dz?);
        let n = {
            let a = self.tape.powi(dx, 2);
            let b = self.tape.powi(dz, 2);
            let s = self.tape.add(a, b);
            self.tape.sqrt(s)
        };
        if self.constant_value(n).is_nan() || self.constant_value(n) <= 0.0 {
            self.err(
                along.0.loc().to(along.1.loc()),
                "a slider's direction cannot be (0, 0)",
                None,
            );
            return None;
        }
        let ux = self.tape.div(dx, n);
        let uz = self.tape.div(dz, n);
        let sx = self.tape.mul(q, ux);
        let sz = self.tape.mul(q, uz);
        Some((self.tape.add(ax, sx), self.tape.add(az, sz)))
    }

    /// (px, pz) rotated by phi.
    fn rotate(&mut self, phi: NodeId, px: NodeId, pz: NodeId) -> (NodeId, NodeId) {
        let c = self.tape.cos(phi);
        let s = self.tape.sin(phi);
        let a = self.tape.mul(px, c);
        let b = self.tape.mul(pz, s);
        let x = self.tape.sub(a, b);
        let a = self.tape.mul(px, s);
        let b = self.tape.mul(pz, c);
        let z = self.tape.add(a, b);
        (x, z)
    }
}
