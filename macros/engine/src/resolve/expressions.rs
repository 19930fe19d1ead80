//! Expressions: lowering into the tape, each value with its dimension, so that a unit
//! mistake is reported where it is written.

use super::{FUNCTIONS, Resolver, Scope, Sym};
use crate::ast::*;
use crate::model::CoordinateDim;
use crate::tape::{NodeId, Op};
use crate::units::Dim;

/// A lowered expression: its node, its dimension, and whether it is a literal zero (which
/// is allowed in a sum of any dimension).
type Lowered = (NodeId, Dim, bool);

impl Resolver<'_> {
    /// Lowers an expression; `None` after reporting an error.
    pub(super) fn lower(&mut self, e: &Expr, scope: Scope) -> Option<Lowered> {
        match e {
            Expr::Number(v, _) => Some((self.tape.num(*v), Dim::NONE, *v == 0.0)),
            Expr::Quantity(q) => Some((self.tape.num(q.si), q.dim, q.si == 0.0)),
            Expr::Name(id) => self.name(id, scope),
            Expr::Field(base, field) => self.field(base, field, scope),
            Expr::Neg(a, _) => {
                let (n, d, z) = self.lower(a, scope)?;
                Some((self.tape.neg(n), d, z))
            }
            Expr::Binary(op, a, b, loc) => self.binary(*op, a, b, *loc, scope),
            Expr::Pow(a, n, _) => {
                let (an, ad, az) = self.lower(a, scope)?;
                Some((self.tape.powi(an, *n), ad.powi(*n), az && *n > 0))
            }
            Expr::Call(f, args, loc) => self.call(f, args, *loc, scope),
        }
    }

    /// A bare name: a parameter, a coordinate (outside constants), `pi` or `g`.
    fn name(&mut self, id: &syn::Ident, scope: Scope) -> Option<Lowered> {
        let name = id.to_string();
        match self.lookup(id) {
            Some(Sym::Param(i)) => {
                self.used_params[i] = true;
                Some((
                    self.tape.leaf(Op::Param(i as u32)),
                    self.params[i].dim,
                    false,
                ))
            }
            Some(Sym::Coord(i)) => {
                if scope == Scope::Constant {
                    self.err(
                        Loc::of(id),
                        format!("`{name}` is a coordinate; this value may use parameters and numbers only"),
                        Some("masses, inertias, spring and damper constants and directions are constants of the model"),
                    );
                    return None;
                }
                self.used_coords[i] = true;
                Some((
                    self.tape.leaf(Op::Coord(i as u32)),
                    self.coords[i].kind.dim(),
                    false,
                ))
            }
            Some(s @ (Sym::Support(_) | Sym::Body(_))) => {
                self.err(
                    Loc::of(id),
                    format!(
                        "`{name}` is {}; use its position: `{name}.x` or `{name}.z`",
                        s.what()
                    ),
                    None,
                );
                None
            }
            None if name == "pi" => Some((self.tape.num(std::f64::consts::PI), Dim::NONE, false)),
            None if name == "g" => match self.gravity {
                Some((g, _, _)) => Some((self.tape.num(g), Dim::ACCELERATION, false)),
                None => {
                    self.err(
                        Loc::of(id),
                        "`g` is the magnitude of gravity, but this model declares no gravity",
                        Some("declare it: `gravity 9.81 m/s^2 along -z;`"),
                    );
                    None
                }
            },
            None => {
                self.unknown(id, "name");
                None
            }
        }
    }

    /// `a + b`, `a - b`, `a * b`, `a / b`.
    fn binary(&mut self, op: BinOp, a: &Expr, b: &Expr, loc: Loc, scope: Scope) -> Option<Lowered> {
        let l = self.lower(a, scope);
        let r = self.lower(b, scope);
        let ((ln, ld, lz), (rn, rd, rz)) = (l?, r?);
        match op {
            BinOp::Add | BinOp::Sub => {
                let d = if ld == rd || rz {
                    ld
                } else if lz {
                    rd
                } else {
                    let sign = if op == BinOp::Add { "+" } else { "-" };
                    self.err(
                        loc,
                        format!(
                            "unit mismatch: `{sign}` joins a value in {ld} and a value in {rd}"
                        ),
                        Some("both sides of a sum must have the same dimension"),
                    );
                    return None;
                };
                let n = if op == BinOp::Add {
                    self.tape.add(ln, rn)
                } else {
                    self.tape.sub(ln, rn)
                };
                Some((n, d, lz && rz))
            }
            BinOp::Mul => Some((self.tape.mul(ln, rn), ld.times(rd), lz || rz)),
            BinOp::Div => {
                if self.tape.constant(rn) == Some(0.0) {
                    self.err(b.loc(), "division by zero", None);
                    return None;
                }
                Some((self.tape.div(ln, rn), ld.per(rd), lz))
            }
        }
    }

    /// `sin`, `cos`, `tan` (of an angle or a number) and `sqrt` (of a dimension with a root).
    fn call(&mut self, f: &syn::Ident, args: &[Expr], loc: Loc, scope: Scope) -> Option<Lowered> {
        let fname = f.to_string();
        if !FUNCTIONS.contains(&fname.as_str()) {
            self.err(
                Loc::of(f),
                format!("unknown function `{fname}`"),
                Some("the functions are sin, cos, tan and sqrt"),
            );
            return None;
        }
        if args.len() != 1 {
            self.err(
                loc,
                format!("`{fname}` takes one argument, not {}", args.len()),
                None,
            );
            return None;
        }
        let (an, ad, _) = self.lower(&args[0], scope)?;
        if fname == "sqrt" {
            let Some(d) = ad.sqrt() else {
                self.err(
                    args[0].loc(),
                    format!("the square root of a value in {ad} has no unit"),
                    None,
                );
                return None;
            };
            return Some((self.tape.sqrt(an), d, false));
        }
        if ad != Dim::ANGLE && ad != Dim::NONE {
            self.err(
                args[0].loc(),
                format!("`{fname}` takes an angle, but its argument is in {ad}"),
                Some("the argument of sin, cos and tan is an angle (rad, deg) or a pure number"),
            );
            return None;
        }
        let n = match fname.as_str() {
            "sin" => self.tape.sin(an),
            "cos" => self.tape.cos(an),
            _ => self.tape.tan(an),
        };
        Some((n, Dim::NONE, false))
    }

    /// `support.x`, `body.angle`, ...: positions, where the scope allows them.
    fn field(&mut self, base: &syn::Ident, field: &syn::Ident, scope: Scope) -> Option<Lowered> {
        let f = field.to_string();
        let loc = Loc::of(base).to(Loc::of(field));
        match self.lookup(base) {
            Some(Sym::Support(s)) => {
                if scope == Scope::Constant {
                    self.err(loc, "a support's position is not a constant", None);
                    return None;
                }
                let k = match f.as_str() {
                    "x" => 0,
                    "z" => 1,
                    _ => {
                        self.err(
                            Loc::of(field),
                            format!("a support has `.x` and `.z`, not `.{f}`"),
                            None,
                        );
                        return None;
                    }
                };
                Some((
                    self.tape.leaf(Op::Support((2 * s + k) as u32)),
                    Dim::LENGTH,
                    false,
                ))
            }
            Some(Sym::Body(b)) => {
                if scope == Scope::Constant {
                    self.err(loc, "a body's position is not a constant", Some("masses, inertias, constants, joint points and centres use parameters and numbers only"));
                    return None;
                }
                if scope != Scope::Element {
                    self.err(
                        loc,
                        "a body's placement may not refer to another body",
                        Some("place a body relative to another with a joint (`pin` or `slider`)"),
                    );
                    return None;
                }
                let frame = self.frames[b]?;
                match f.as_str() {
                    "x" => Some((frame.cx, Dim::LENGTH, false)),
                    "z" => Some((frame.cz, Dim::LENGTH, false)),
                    "angle" => Some((frame.phi, Dim::ANGLE, false)),
                    _ => {
                        self.err(
                            Loc::of(field),
                            format!("a body has `.x`, `.z` and `.angle`, not `.{f}`"),
                            None,
                        );
                        None
                    }
                }
            }
            Some(s) => {
                self.err(
                    Loc::of(base),
                    format!("`{base}` is {}, which has no fields", s.what()),
                    None,
                );
                None
            }
            None => {
                self.unknown(base, "name");
                None
            }
        }
    }

    /// Lowers and requires a dimension.
    pub(super) fn expect(
        &mut self,
        e: &Expr,
        scope: Scope,
        want: Dim,
        what: &str,
    ) -> Option<NodeId> {
        let (n, d, z) = self.lower(e, scope)?;
        if d != want && !z {
            self.err(
                e.loc(),
                format!("{what} must be in {want}, but this is in {d}"),
                None,
            );
            return None;
        }
        Some(n)
    }

    /// The value of a parameter-only node at the parameters' declared values.
    pub(super) fn constant_value(&self, n: NodeId) -> f64 {
        let vals: Vec<f64> = self.params.iter().map(|p| p.si).collect();
        crate::eval::eval_constants(&self.tape, &vals, &[n])[0]
    }

    /// A mass, inertia or spring constant: parameters only, finite and positive.
    pub(super) fn positive(&mut self, e: &Expr, want: Dim, what: &str) -> Option<NodeId> {
        let n = self.expect(e, Scope::Constant, want, what)?;
        if let Expr::Name(id) = e
            && matches!(self.lookup(id), Some(Sym::Param(_)))
        {
            return Some(n); // its value was checked where it was declared
        }
        let v = self.constant_value(n);
        if !(v.is_finite() && v > 0.0) {
            self.err(
                e.loc(),
                format!("{what} must be finite and positive, but it is {v} {want}"),
                None,
            );
            return None;
        }
        Some(n)
    }

    /// A point `(x, z)` of lengths, `(0, 0)` if absent.
    pub(super) fn pair(
        &mut self,
        p: &Option<(Expr, Expr)>,
        scope: Scope,
        what: &str,
    ) -> Option<(NodeId, NodeId)> {
        match p {
            None => {
                let z = self.tape.num(0.0);
                Some((z, z))
            }
            Some((a, b)) => {
                let x = self.expect(a, scope, Dim::LENGTH, what);
                let z = self.expect(b, scope, Dim::LENGTH, what);
                Some((x?, z?))
            }
        }
    }
}
