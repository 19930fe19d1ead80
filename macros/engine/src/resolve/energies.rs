//! Energies: the bodies' kinetic energy and gravity potential, the springs and dampers (each
//! a constant and a stretch), the dampers' dissipation function, and the outputs.

use super::kinematics::Mass;
use super::{Resolver, Scope, Sym};
use crate::ast::*;
use crate::model::*;
use crate::tape::{NodeId, Op};
use crate::units::Dim;
use std::collections::HashMap;

impl Resolver<'_> {
    /// The bodies that have both a placement and valid mass properties.
    pub(super) fn bodies(&self, decls: &[&BodyDecl], masses: &[Mass]) -> Vec<Body> {
        let mut out = Vec::new();
        for (i, b) in decls.iter().enumerate() {
            let (Some(f), Some((mass, inertia))) = (self.frames[i], masses[i]) else {
                continue;
            };
            out.push(Body {
                id: Named {
                    name: b.name.to_string(),
                    loc: b.loc,
                },
                mass,
                inertia,
                x: f.cx,
                z: f.cz,
                angle: f.phi,
            });
        }
        out
    }

    /// T = sum 1/2 m |r'|^2 + 1/2 I phi'^2 and V_g = - sum m g . r over the bodies.
    pub(super) fn body_energies(&mut self, bodies: &[Body]) -> (NodeId, NodeId) {
        let t = &mut self.tape;
        let mut kinetic = t.num(0.0);
        let mut vg = t.num(0.0);
        for b in bodies {
            let vx = t.rate(b.x);
            let vz = t.rate(b.z);
            let v2 = {
                let x2 = t.powi(vx, 2);
                let z2 = t.powi(vz, 2);
                t.add(x2, z2)
            };
            let half = t.num(0.5);
            let hm = t.mul(half, b.mass);
            let e = t.mul(hm, v2);
            kinetic = t.add(kinetic, e);
            if let Some(inertia) = b.inertia {
                let w = t.rate(b.angle);
                let w2 = t.powi(w, 2);
                let hi = t.mul(half, inertia);
                let e = t.mul(hi, w2);
                kinetic = t.add(kinetic, e);
            }
            if let Some((_, gx, gz)) = self.gravity {
                // V = -m g . r
                let gxn = t.num(-gx);
                let gzn = t.num(-gz);
                let a = t.mul(gxn, b.x);
                let c = t.mul(gzn, b.z);
                let s = t.add(a, c);
                let e = t.mul(b.mass, s);
                vg = t.add(vg, e);
            }
        }
        (kinetic, vg)
    }

    /// D = sum 1/2 c s'^2 over the dampers.
    pub(super) fn dissipation(&mut self, dampers: &[Element]) -> NodeId {
        let t = &mut self.tape;
        let mut dissipation = t.num(0.0);
        for d in dampers {
            let rate = t.rate(d.stretch);
            let r2 = t.powi(rate, 2);
            let half = t.num(0.5);
            let hc = t.mul(half, d.constant);
            let term = t.mul(hc, r2);
            dissipation = t.add(dissipation, term);
        }
        dissipation
    }

    /// The springs (`spring`) or dampers: each stretch a length or an angle, each constant
    /// finite, positive and in the unit the stretch calls for.
    pub(super) fn elements(&mut self, decls: &[&ElementDecl], spring: bool) -> Vec<Element> {
        let kind = if spring { "spring" } else { "damper" };
        let mut out = Vec::new();
        let mut seen: HashMap<String, Loc> = HashMap::new();
        for e in decls {
            let name = e.name.to_string();
            if let Some(prev) = seen.get(&name).copied() {
                self.err(Loc::of(&e.name), format!("duplicate {kind} `{name}`"), None);
                self.err(prev, format!("`{name}` first declared here"), None);
                continue;
            }
            seen.insert(name.clone(), Loc::of(&e.name));
            if let Some(el) = self.element(e, spring) {
                out.push(el);
            }
        }
        out
    }

    /// One spring or damper; `None` after reporting its mistake.
    fn element(&mut self, e: &ElementDecl, spring: bool) -> Option<Element> {
        let kind = if spring { "spring" } else { "damper" };
        let name = e.name.to_string();
        let (s, sd, _) = self.lower(&e.stretch, Scope::Element)?;
        if sd != Dim::LENGTH && sd != Dim::ANGLE {
            self.err(
                e.stretch.loc(),
                format!("a {kind}'s stretch is a length or an angle, but this is in {sd}"),
                None,
            );
            return None;
        }
        let want = if spring {
            sd.spring_constant()
        } else {
            sd.damper_constant()
        };
        let on = if sd == Dim::ANGLE {
            "an angle"
        } else {
            "a length"
        };
        let constant = match &e.constant {
            Some(c) => {
                let (n, d, _) = self.lower(c, Scope::Constant)?;
                if d != want {
                    self.err(
                        c.loc(),
                        format!("{kind} `{name}` acts on {on}, so its constant is in {want}, but this is in {d}"),
                        None,
                    );
                    return None;
                }
                n
            }
            None => match self.lookup(&e.name) {
                Some(Sym::Param(i)) => {
                    self.used_params[i] = true;
                    let d = self.params[i].dim;
                    if d != want {
                        self.err(
                            Loc::of(&e.name),
                            format!("{kind} `{name}` acts on {on}, so its constant is in {want}, but parameter `{name}` is in {d}"),
                            Some(&format!("give `{name}` a value in {want}")),
                        );
                        return None;
                    }
                    self.tape.leaf(Op::Param(i as u32))
                }
                _ => {
                    let word = if spring { "stiffness" } else { "damping" };
                    let declare = format!(
                        "declare `{name} = ... {want};` in `parameters`, or write `{name}: STRETCH, {word} EXPR;`"
                    );
                    let help = match self.suggest_parameter(&name) {
                        Some(near) => format!("{near} Else {declare}"),
                        None => declare,
                    };
                    self.err(
                        Loc::of(&e.name),
                        format!("{kind} `{name}` has no constant: no parameter is named `{name}`"),
                        Some(&help),
                    );
                    return None;
                }
            },
        };
        let v = self.constant_value(constant);
        // A bare parameter's value was checked where it was declared.
        if e.constant.is_some() && !(v.is_finite() && v > 0.0) {
            self.err(
                Loc::of(&e.name),
                format!("the constant of {kind} `{name}` must be finite and positive, but it is {v} {want}"),
                Some("an element with a zero constant does nothing: remove it instead"),
            );
            return None;
        }
        let law = self.law(&e.law, &name, sd, on)?;
        Some(Element {
            id: Named {
                name,
                loc: Loc::of(&e.name).to(e.stretch.loc()),
            },
            constant,
            law,
            stretch: s,
            dim: sd,
        })
    }

    /// A spring's law: `quadratic` in N/m^2 (N*m/rad^2), `cubic` in N/m^3 (N*m/rad^3), both
    /// finite; `gap` in the stretch's unit, finite and not negative; `None` after reporting
    /// a mistake on the offending term.
    fn law(&mut self, l: &LawDecl, name: &str, sd: Dim, on: &str) -> Option<Law> {
        let k = sd.spring_constant();
        let term = |r: &mut Self, e: &Option<Expr>, word: &str, want: Dim, non_negative: bool| {
            let Some(e) = e else {
                return Some(None);
            };
            let (n, d, _) = r.lower(e, Scope::Constant)?;
            if d != want {
                r.err(
                    e.loc(),
                    format!("the {word} of spring `{name}` acts on {on}, so it is in {want}, but this is in {d}"),
                    None,
                );
                return None;
            }
            let v = r.constant_value(n);
            if !v.is_finite() || (non_negative && v < 0.0) {
                let what = if non_negative {
                    "finite and not negative"
                } else {
                    "finite"
                };
                r.err(
                    e.loc(),
                    format!("the {word} of spring `{name}` must be {what}, but it is {v} {want}"),
                    non_negative.then_some("a clearance is a distance (or an angle) from the spring's unstressed stretch to where it engages; write 0 m for none, or leave `gap` out"),
                );
                return None;
            }
            Some(Some(n))
        };
        let quadratic = term(
            self,
            &l.quadratic,
            "quadratic coefficient",
            k.per(sd),
            false,
        );
        let cubic = term(
            self,
            &l.cubic,
            "cubic coefficient",
            k.per(sd.powi(2)),
            false,
        );
        let gap = term(self, &l.gap, "gap", sd, true);
        Some(Law {
            quadratic: quadratic?,
            cubic: cubic?,
            gap: gap?,
            contact: l.contact.is_some(),
        })
    }

    /// The outputs: named lengths or angles.
    pub(super) fn outputs(&mut self, decls: &[&OutputDecl]) -> Vec<Output> {
        let mut outputs: Vec<Output> = Vec::new();
        for o in decls.iter().copied() {
            let name = o.name.to_string();
            if outputs.iter().any(|x| x.id.name == name) {
                self.err(Loc::of(&o.name), format!("duplicate output `{name}`"), None);
                continue;
            }
            let Some((node, d, _)) = self.lower(&o.expr, Scope::Element) else {
                continue;
            };
            let kind = if d == Dim::LENGTH {
                CoordinateKind::Length
            } else if d == Dim::ANGLE {
                CoordinateKind::Angle
            } else {
                self.err(
                    o.expr.loc(),
                    format!("an output is a length or an angle, but this is in {d}"),
                    None,
                );
                continue;
            };
            outputs.push(Output {
                id: Named {
                    name,
                    loc: Loc::of(&o.name),
                },
                node,
                kind,
            });
        }
        outputs
    }
}
