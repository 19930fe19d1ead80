//! Names and scopes: declarations, lookups with their messages, gravity, the operating point
//! and the unused-name checks.

use super::{BUILTINS, FUNCTIONS, Resolver, Sections, Sym};
use crate::ast::*;
use crate::model::*;
use crate::units::Dim;

impl Resolver<'_> {
    /// Declares `ident` as `sym`; `false` (after reporting) if the name is taken or reserved.
    pub(super) fn declare(&mut self, ident: &syn::Ident, sym: Sym) -> bool {
        let name = ident.to_string();
        let loc = Loc::of(ident);
        if name.starts_with("r#") {
            self.err(
                loc,
                format!("`{name}`: raw identifiers cannot name {}", sym.what()),
                None,
            );
            return false;
        }
        if BUILTINS.contains(&name.as_str()) || FUNCTIONS.contains(&name.as_str()) {
            self.err(
                loc,
                format!("`{name}` is built into the language and cannot name {}", sym.what()),
                Some("`g` is the gravity declared with `gravity`, `pi` is 3.14159..., sin, cos, tan and sqrt are functions; choose another name"),
            );
            return false;
        }
        if let Some((prev, prev_loc)) = self.names.get(&name).copied() {
            self.err(
                loc,
                format!("duplicate name `{name}`: it is already {}", prev.what()),
                Some("every parameter, coordinate, support and body needs its own name"),
            );
            self.err(prev_loc, format!("`{name}` first declared here"), None);
            return false;
        }
        self.names.insert(name, (sym, loc));
        true
    }

    pub(super) fn lookup(&self, ident: &syn::Ident) -> Option<Sym> {
        self.names.get(&ident.to_string()).map(|(s, _)| *s)
    }

    /// Reports `ident` as an unknown `what` (with the closest declared name, if one is near).
    pub(super) fn unknown(&mut self, ident: &syn::Ident, what: &str) {
        let help = self.suggest(&ident.to_string());
        self.err(
            Loc::of(ident),
            format!("unknown {what} `{ident}`"),
            help.as_deref(),
        );
    }

    /// What `ident` stands for where only some kinds of name are allowed: `None` after
    /// reporting it unknown (as an unknown `what`) or of the wrong kind (`role`, "but `x` is
    /// a ...").
    pub(super) fn find(
        &mut self,
        ident: &syn::Ident,
        allowed: impl Fn(Sym) -> bool,
        role: &str,
        what: &str,
    ) -> Option<Sym> {
        match self.lookup(ident) {
            Some(s) if allowed(s) => Some(s),
            Some(s) => {
                self.err(
                    Loc::of(ident),
                    format!("{role}, but `{ident}` is {}", s.what()),
                    None,
                );
                None
            }
            None => {
                self.unknown(ident, what);
                None
            }
        }
    }

    /// A coordinate's index, for a joint or the operating point.
    pub(super) fn find_coord(&mut self, ident: &syn::Ident, role: &str) -> Option<usize> {
        match self.find(ident, |s| matches!(s, Sym::Coord(_)), role, "coordinate")? {
            Sym::Coord(i) => Some(i),
            _ => None,
        }
    }

    /// The gravity statement (at most one).
    pub(super) fn gravity(&mut self, gravity: &[GravityDecl]) {
        for (i, g) in gravity.iter().enumerate() {
            if i > 0 {
                self.err(g.loc, "gravity is declared twice", None);
                continue;
            }
            if g.value.dim != Dim::ACCELERATION {
                self.err(
                    g.value.loc,
                    format!(
                        "gravity is an acceleration in m/s^2, but this is in {}",
                        g.value.dim
                    ),
                    None,
                );
            } else if !(g.value.si.is_finite() && g.value.si > 0.0) {
                self.err(
                    g.value.loc,
                    "gravity's magnitude must be positive; its direction is given by `along`",
                    Some("write `gravity 9.81 m/s^2 along -z;`"),
                );
            } else {
                let v = g.value.si * g.sign;
                let (gx, gz) = if g.axis == 'x' { (v, 0.0) } else { (0.0, v) };
                self.gravity = Some((g.value.si, gx, gz));
            }
        }
    }

    /// Declares the parameters, coordinates, supports and bodies, in that order.
    pub(super) fn declare_all(&mut self, s: &Sections<'_>, model_loc: Loc) {
        for p in s.parameters.iter().copied() {
            let i = self.params.len();
            let d = p.value.dim;
            if d.must_be_positive() && (p.value.si.is_nan() || p.value.si <= 0.0) {
                self.err(
                    p.value.loc,
                    format!("parameter `{}` is in {d}, which must be positive, but it is {}", p.name, p.value.si),
                    Some("masses, lengths, inertias and spring and damper constants are positive; write a signed offset as `-d` where it is used, and remove an element whose constant would be zero"),
                );
            }
            if self.declare(&p.name, Sym::Param(i)) {
                self.params.push(Param {
                    id: Named {
                        name: p.name.to_string(),
                        loc: Loc::of(&p.name),
                    },
                    si: p.value.si,
                    dim: p.value.dim,
                    unit: p.value.dim.to_string(),
                });
                self.used_params.push(false);
            }
        }
        for c in s.coordinates.iter().copied() {
            let i = self.coords.len();
            if self.declare(&c.name, Sym::Coord(i)) {
                self.coords.push(Coord {
                    id: Named {
                        name: c.name.to_string(),
                        loc: Loc::of(&c.name),
                    },
                    kind: match c.kind {
                        CoordKindAst::Length => CoordinateKind::Length,
                        CoordKindAst::Angle => CoordinateKind::Angle,
                    },
                });
                self.used_coords.push(false);
            }
        }
        if s.coordinates.is_empty() {
            self.err(
                model_loc,
                "the model has no coordinates",
                Some("declare them: `coordinates { z1, x1, th1: angle }`"),
            );
        }
        for id in &s.supports {
            if self.declare(id, Sym::Support(self.supports.len())) {
                self.supports.push(Named {
                    name: id.to_string(),
                    loc: Loc::of(id),
                });
            }
        }
        for (i, b) in s.bodies.iter().enumerate() {
            self.body_declared[i] = self.declare(&b.name, Sym::Body(i));
        }
        if s.bodies.is_empty() {
            self.err(
                model_loc,
                "the model has no bodies",
                Some("declare them: `bodies { head: point(m5) at (0 m, z5); }`"),
            );
        }
    }

    /// The operating point: each coordinate's value (zero unless given).
    pub(super) fn operating_point(&mut self, assigns: &[&Assign]) -> Vec<f64> {
        let mut q0 = vec![0.0; self.coords.len()];
        let mut set = vec![false; self.coords.len()];
        for a in assigns.iter().copied() {
            let Some(i) = self.find_coord(&a.name, "the operating point gives coordinates") else {
                continue;
            };
            let want = self.coords[i].kind.dim();
            if a.value.dim != want {
                self.err(
                    a.value.loc,
                    format!(
                        "`{}` is {} coordinate, so its value is in {want}, not {}",
                        a.name,
                        if want == Dim::ANGLE {
                            "an angle"
                        } else {
                            "a length"
                        },
                        a.value.dim
                    ),
                    None,
                );
            } else if set[i] {
                self.err(
                    Loc::of(&a.name),
                    format!("`{}` is given twice", a.name),
                    None,
                );
            } else {
                q0[i] = a.value.si;
                set[i] = true;
            }
        }
        q0
    }

    /// Reports the parameters and coordinates declared but never used.
    pub(super) fn unused(&mut self) {
        for i in 0..self.params.len() {
            if !self.used_params[i] {
                let p = &self.params[i].id;
                let (loc, msg) = (p.loc, format!("parameter `{}` is never used", p.name));
                self.err(
                    loc,
                    msg,
                    Some("remove it, or use it in a body, joint, spring or damper"),
                );
            }
        }
        for i in 0..self.coords.len() {
            if !self.used_coords[i] {
                let c = &self.coords[i].id;
                let (loc, msg) = (c.loc, format!("coordinate `{}` is never used", c.name));
                self.err(
                    loc,
                    msg,
                    Some("a coordinate must place a body (in `at`) or drive a joint"),
                );
            }
        }
    }

    /// For each coordinate, where its kinematics are written: the joint it drives, else its
    /// declaration.
    pub(super) fn motion_locs(&self, joints: &[&JointDecl]) -> Vec<Loc> {
        let mut locs: Vec<Loc> = self.coords.iter().map(|c| c.id.loc).collect();
        for jd in joints.iter().copied() {
            if let Some(Sym::Coord(i)) = self.lookup(&jd.coord) {
                locs[i] = jd.loc;
            }
        }
        locs
    }
}
