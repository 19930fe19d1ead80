//! Name resolution, unit checking and kinematics: [`ModelAst`] -> [`Model`].
//!
//! Every expression is lowered into the model's [`Tape`] together with its dimension, so a
//! unit mistake anywhere is found here, with the span of the offending expression. Joints are
//! turned into body placements (a pendulum's kinematics are generated, never written by
//! hand), and the energies are assembled from the bodies: T = sum 1/2 m |r'|^2 + 1/2 I phi'^2
//! and V_g = - sum m g . r.

use crate::ast::*;
use crate::model::*;
use crate::tape::{NodeId, Op, Tape};
use crate::units::Dim;
use std::collections::HashMap;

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

/// Built-in names of expressions.
pub const BUILTINS: &[&str] = &["g", "pi"];
/// Functions of expressions.
pub const FUNCTIONS: &[&str] = &["sin", "cos", "tan", "sqrt"];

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

struct Resolver {
    tape: Tape,
    errors: Vec<Problem>,
    names: HashMap<String, (Sym, Loc)>,
    params: Vec<Param>,
    coords: Vec<Coord>,
    frames: Vec<Option<Frame>>,
    used_params: Vec<bool>,
    used_coords: Vec<bool>,
    gravity: Option<(f64, f64, f64)>,
}

/// A mistake in a model: where, and the message (with its help line) the compiler shows.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The culprit's source range.
    pub loc: Loc,
    /// The message, help included.
    pub message: String,
}

impl Problem {
    /// A problem with an optional help line.
    pub fn new(loc: Loc, message: impl AsRef<str>, help: Option<&str>) -> Problem {
        let message = match help {
            Some(h) => format!("{}\n\n= help: {h}", message.as_ref()),
            None => message.as_ref().to_string(),
        };
        Problem { loc, message }
    }

    /// A key telling two reports of the same mistake apart from different mistakes.
    pub fn key(&self) -> String {
        format!("{:?}|{:?}|{}", self.loc.start, self.loc.end, self.message)
    }
}

/// All problems as one compiler error (each keeps its own span).
pub fn to_syn(problems: &[Problem]) -> syn::Error {
    let mut all: Option<syn::Error> = None;
    for p in problems {
        let e = syn::Error::new_spanned(p.loc, &p.message);
        match &mut all {
            Some(a) => a.combine(e),
            None => all = Some(e),
        }
    }
    all.unwrap_or_else(|| syn::Error::new(proc_macro2::Span::call_site(), "invalid model"))
}

impl Resolver {
    fn err(&mut self, loc: Loc, message: impl AsRef<str>, help: Option<&str>) {
        self.errors.push(Problem::new(loc, message, help));
    }

    fn declare(&mut self, ident: &syn::Ident, sym: Sym) -> bool {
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

    fn lookup(&mut self, ident: &syn::Ident) -> Option<Sym> {
        self.names.get(&ident.to_string()).map(|(s, _)| *s)
    }

    /// Lowers an expression; `None` after reporting an error.
    fn lower(&mut self, e: &Expr, scope: Scope) -> Option<(NodeId, Dim, bool)> {
        // The bool marks a literal zero, which is allowed in a sum of any dimension.
        match e {
            Expr::Number(v, _) => Some((self.tape.num(*v), Dim::NONE, *v == 0.0)),
            Expr::Quantity(q) => Some((self.tape.num(q.si), q.dim, q.si == 0.0)),
            Expr::Name(id) => {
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
                    None if name == "pi" => {
                        Some((self.tape.num(std::f64::consts::PI), Dim::NONE, false))
                    }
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
                        let help = self.suggest(&name);
                        self.err(
                            Loc::of(id),
                            format!("unknown name `{name}`"),
                            help.as_deref(),
                        );
                        None
                    }
                }
            }
            Expr::Field(base, field) => self.field(base, field, scope),
            Expr::Neg(a, _) => {
                let (n, d, z) = self.lower(a, scope)?;
                Some((self.tape.neg(n), d, z))
            }
            Expr::Binary(op, a, b, loc) => {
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
                            let sign = if *op == BinOp::Add { "+" } else { "-" };
                            self.err(
                                *loc,
                                format!("unit mismatch: `{sign}` joins a value in {ld} and a value in {rd}"),
                                Some("both sides of a sum must have the same dimension"),
                            );
                            return None;
                        };
                        let n = if *op == BinOp::Add {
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
            Expr::Pow(a, n, _) => {
                let (an, ad, az) = self.lower(a, scope)?;
                Some((self.tape.powi(an, *n), ad.powi(*n), az && *n > 0))
            }
            Expr::Call(f, args, loc) => {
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
                        *loc,
                        format!("`{fname}` takes one argument, not {}", args.len()),
                        None,
                    );
                    return None;
                }
                let (an, ad, _) = self.lower(&args[0], scope)?;
                match fname.as_str() {
                    "sqrt" => match ad.sqrt() {
                        Some(d) => Some((self.tape.sqrt(an), d, false)),
                        None => {
                            self.err(
                                args[0].loc(),
                                format!("the square root of a value in {ad} has no unit"),
                                None,
                            );
                            None
                        }
                    },
                    _ => {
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
                }
            }
        }
    }

    fn field(
        &mut self,
        base: &syn::Ident,
        field: &syn::Ident,
        scope: Scope,
    ) -> Option<(NodeId, Dim, bool)> {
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
                let help = self.suggest(&base.to_string());
                self.err(
                    Loc::of(base),
                    format!("unknown name `{base}`"),
                    help.as_deref(),
                );
                None
            }
        }
    }

    fn suggest(&self, name: &str) -> Option<String> {
        let best = self
            .names
            .keys()
            .map(|k| (edit_distance(k, name), k))
            .filter(|(d, k)| *d <= 1.max(k.len().min(name.len()) / 3) && *d < name.len())
            .min();
        best.map(|(_, k)| format!("did you mean `{k}`?"))
    }

    /// Lowers and requires a dimension.
    fn expect(&mut self, e: &Expr, scope: Scope, want: Dim, what: &str) -> Option<NodeId> {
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

    fn constant_value(&self, n: NodeId) -> f64 {
        let vals: Vec<f64> = self.params.iter().map(|p| p.si).collect();
        crate::eval::eval_constants(&self.tape, &vals, &[n])[0]
    }

    /// A mass, inertia or spring constant: parameters only, finite and positive.
    fn positive(&mut self, e: &Expr, want: Dim, what: &str) -> Option<NodeId> {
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

    fn pair(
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

/// Whether a parameter of this dimension must be positive: masses, lengths, inertias and
/// spring and damper constants.
pub fn must_be_positive(d: Dim) -> bool {
    [
        Dim::MASS,
        Dim::LENGTH,
        Dim::INERTIA,
        Dim::STIFFNESS,
        Dim::TORSIONAL_STIFFNESS,
        Dim::DAMPING,
        Dim::TORSIONAL_DAMPING,
    ]
    .contains(&d)
}

/// Resolves a parsed model. All errors found are returned together.
pub fn resolve(ast: &ModelAst) -> Result<Model, Vec<Problem>> {
    let mut r = Resolver {
        tape: Tape::new(),
        errors: Vec::new(),
        names: HashMap::new(),
        params: vec![],
        coords: vec![],
        frames: vec![],
        used_params: vec![],
        used_coords: vec![],
        gravity: None,
    };
    let model_loc = Loc::of(&ast.ident);
    let parameters: Vec<&Assign> = items(&ast.parameters).collect();
    let coordinates: Vec<&CoordDecl> = items(&ast.coordinates).collect();
    let supports_decl: Vec<&syn::Ident> = items(&ast.supports).collect();
    let bodies: Vec<&BodyDecl> = items(&ast.bodies).collect();
    let joints: Vec<&JointDecl> = items(&ast.joints).collect();
    let springs_decl: Vec<&ElementDecl> = items(&ast.springs).collect();
    let dampers_decl: Vec<&ElementDecl> = items(&ast.dampers).collect();
    let operating_point: Vec<&Assign> = items(&ast.operating_point).collect();
    let output_decls: Vec<&OutputDecl> = items(&ast.outputs).collect();

    r.frames = vec![None; bodies.len()];
    // Gravity first: `g` may appear in expressions.
    for (i, g) in ast.gravity.iter().enumerate() {
        if i > 0 {
            r.err(g.loc, "gravity is declared twice", None);
            continue;
        }
        if g.value.dim != Dim::ACCELERATION {
            r.err(
                g.value.loc,
                format!(
                    "gravity is an acceleration in m/s^2, but this is in {}",
                    g.value.dim
                ),
                None,
            );
        } else if !(g.value.si.is_finite() && g.value.si > 0.0) {
            r.err(
                g.value.loc,
                "gravity's magnitude must be positive; its direction is given by `along`",
                Some("write `gravity 9.81 m/s^2 along -z;`"),
            );
        } else {
            let v = g.value.si * g.sign;
            let (gx, gz) = if g.axis == 'x' { (v, 0.0) } else { (0.0, v) };
            r.gravity = Some((g.value.si, gx, gz));
        }
    }

    for p in parameters.iter().copied() {
        let i = r.params.len();
        let d = p.value.dim;
        if must_be_positive(d) && (p.value.si.is_nan() || p.value.si <= 0.0) {
            r.err(
                p.value.loc,
                format!("parameter `{}` is in {d}, which must be positive, but it is {}", p.name, p.value.si),
                Some("masses, lengths, inertias and spring and damper constants are positive; write a signed offset as `-d` where it is used, and remove an element whose constant would be zero"),
            );
        }
        if r.declare(&p.name, Sym::Param(i)) {
            r.params.push(Param {
                id: Named {
                    name: p.name.to_string(),
                    loc: Loc::of(&p.name),
                },
                si: p.value.si,
                dim: p.value.dim,
                unit: p.value.dim.to_string(),
            });
            r.used_params.push(false);
        }
    }
    for c in coordinates.iter().copied() {
        let i = r.coords.len();
        if r.declare(&c.name, Sym::Coord(i)) {
            r.coords.push(Coord {
                id: Named {
                    name: c.name.to_string(),
                    loc: Loc::of(&c.name),
                },
                kind: match c.kind {
                    CoordKindAst::Length => CoordinateKind::Length,
                    CoordKindAst::Angle => CoordinateKind::Angle,
                },
            });
            r.used_coords.push(false);
        }
    }
    if coordinates.is_empty() {
        r.err(
            model_loc,
            "the model has no coordinates",
            Some("declare them: `coordinates { z1, x1, th1: angle }`"),
        );
    }
    let mut supports = Vec::new();
    for s in &supports_decl {
        if r.declare(s, Sym::Support(supports.len())) {
            supports.push(Named {
                name: s.to_string(),
                loc: Loc::of(s),
            });
        }
    }
    let mut body_index = vec![usize::MAX; bodies.len()];
    for (i, b) in bodies.iter().enumerate() {
        if r.declare(&b.name, Sym::Body(i)) {
            body_index[i] = i;
        }
    }
    if bodies.is_empty() {
        r.err(
            model_loc,
            "the model has no bodies",
            Some("declare them: `bodies { head: point(m5) at (0 m, z5); }`"),
        );
    }

    // Masses and placements of the bodies placed directly.
    let mut masses: Vec<Option<(NodeId, Option<NodeId>)>> = vec![None; bodies.len()];
    for (i, b) in bodies.iter().enumerate() {
        let m = r.positive(&b.mass, Dim::MASS, &format!("the mass of `{}`", b.name));
        let inertia = match &b.inertia {
            Some(e) => r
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
            let x = r.expect(&at.x, Scope::Placement, Dim::LENGTH, "a position");
            let z = r.expect(&at.z, Scope::Placement, Dim::LENGTH, "a position");
            let phi = match &at.angle {
                Some(a) => {
                    if b.inertia.is_none() {
                        r.err(
                            a.loc(),
                            format!("`{}` is a point body, which has no orientation", b.name),
                            Some("declare it `rigid(mass, inertia)` to give it an angle"),
                        );
                    }
                    r.expect(a, Scope::Placement, Dim::ANGLE, "an angle")
                }
                None => Some(r.tape.num(0.0)),
            };
            if let (Some(x), Some(z), Some(phi)) = (x, z, phi) {
                r.frames[i] = Some(Frame {
                    ox: x,
                    oz: z,
                    phi,
                    cx: x,
                    cz: z,
                });
            }
        }
    }

    // Joints place their children, parents first.
    let mut joint_names: HashMap<String, Loc> = HashMap::new();
    for jd in joints.iter().copied() {
        let n = jd.name.to_string();
        if let Some(prev) = joint_names.get(&n).copied() {
            r.err(Loc::of(&jd.name), format!("duplicate joint `{n}`"), None);
            r.err(prev, format!("`{n}` first declared here"), None);
        } else {
            joint_names.insert(n, Loc::of(&jd.name));
        }
    }
    let mut child_of: Vec<Option<usize>> = vec![None; bodies.len()];
    // Children of joints that had an error: their placement failed, reported already.
    let mut joint_failed: Vec<bool> = vec![false; bodies.len()];
    for (j, jd) in joints.iter().enumerate() {
        let child = match r.lookup(&jd.child) {
            Some(Sym::Body(c)) => c,
            Some(s) => {
                r.err(
                    Loc::of(&jd.child),
                    format!(
                        "a joint's child is a body, but `{}` is {}",
                        jd.child,
                        s.what()
                    ),
                    None,
                );
                continue;
            }
            None => {
                let help = r.suggest(&jd.child.to_string());
                r.err(
                    Loc::of(&jd.child),
                    format!("unknown body `{}`", jd.child),
                    help.as_deref(),
                );
                continue;
            }
        };
        joint_failed[child] = true;
        match r.lookup(&jd.parent) {
            Some(Sym::Body(_) | Sym::Support(_)) => {}
            Some(s) => {
                r.err(
                    Loc::of(&jd.parent),
                    format!(
                        "a joint's parent is a body or a support, but `{}` is {}",
                        jd.parent,
                        s.what()
                    ),
                    None,
                );
                continue;
            }
            None => {
                let help = r.suggest(&jd.parent.to_string());
                r.err(
                    Loc::of(&jd.parent),
                    format!("unknown parent `{}`", jd.parent),
                    help.as_deref(),
                );
                continue;
            }
        }
        if jd.parent == jd.child {
            r.err(
                Loc::of(&jd.child),
                format!("`{}` cannot hang from itself", jd.child),
                None,
            );
            continue;
        }
        if bodies[child].at.is_some() {
            r.err(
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
            r.err(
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
    // Place in dependency order; anything left unplaced is a cycle or an orphan.
    let mut placed: Vec<bool> = r.frames.iter().map(Option::is_some).collect();
    let mut progress = true;
    while progress {
        progress = false;
        for c in 0..bodies.len() {
            let Some(j) = child_of[c] else { continue };
            if placed[c] {
                continue;
            }
            let jd = &joints[j];
            let parent_frame = match r.lookup(&jd.parent) {
                Some(Sym::Support(s)) => {
                    let x = r.tape.leaf(Op::Support((2 * s) as u32));
                    let z = r.tape.leaf(Op::Support((2 * s + 1) as u32));
                    let zero = r.tape.num(0.0);
                    Some(Frame {
                        ox: x,
                        oz: z,
                        phi: zero,
                        cx: x,
                        cz: z,
                    })
                }
                Some(Sym::Body(p)) => {
                    if !placed[p] {
                        continue;
                    }
                    r.frames[p]
                }
                _ => None,
            };
            placed[c] = true;
            progress = true;
            let Some(pf) = parent_frame else { continue };
            if let Some(f) = place(&mut r, jd, pf) {
                r.frames[c] = Some(f);
            }
        }
    }
    for (c, b) in bodies.iter().enumerate() {
        if placed[c] || body_index[c] == usize::MAX {
            continue;
        }
        match child_of[c] {
            Some(j) => r.err(
                Loc::of(&joints[j].child),
                format!(
                    "joint `{}` is part of a cycle: `{}` hangs, through its parents, from itself",
                    joints[j].name, b.name
                ),
                Some("joints form a tree rooted at bodies placed with `at` or at supports"),
            ),
            None if b.at.is_some() || joint_failed[c] => {} // its error is reported already
            None => r.err(
                Loc::of(&b.name),
                format!("body `{}` has no placement", b.name),
                Some("give it `at (x, z)` or make it the child of a joint"),
            ),
        }
    }

    // The energies.
    let mut out_bodies = Vec::new();
    let mut kinetic = r.tape.num(0.0);
    let mut vg = r.tape.num(0.0);
    for (i, b) in bodies.iter().enumerate() {
        let (Some(f), Some((m, inertia))) = (r.frames[i], masses[i]) else {
            continue;
        };
        let vx = r.tape.rate(f.cx);
        let vz = r.tape.rate(f.cz);
        let v2 = {
            let a = r.tape.powi(vx, 2);
            let b = r.tape.powi(vz, 2);
            r.tape.add(a, b)
        };
        let half = r.tape.num(0.5);
        let hm = r.tape.mul(half, m);
        let t = r.tape.mul(hm, v2);
        kinetic = r.tape.add(kinetic, t);
        if let Some(inertia) = inertia {
            let w = r.tape.rate(f.phi);
            let w2 = r.tape.powi(w, 2);
            let hi = r.tape.mul(half, inertia);
            let t = r.tape.mul(hi, w2);
            kinetic = r.tape.add(kinetic, t);
        }
        if let Some((_, gx, gz)) = r.gravity {
            // V = -m g . r
            let gxn = r.tape.num(-gx);
            let gzn = r.tape.num(-gz);
            let a = r.tape.mul(gxn, f.cx);
            let c = r.tape.mul(gzn, f.cz);
            let s = r.tape.add(a, c);
            let e = r.tape.mul(m, s);
            vg = r.tape.add(vg, e);
        }
        out_bodies.push(Body {
            id: Named {
                name: b.name.to_string(),
                loc: b.loc,
            },
            mass: m,
            inertia,
            x: f.cx,
            z: f.cz,
            angle: f.phi,
        });
    }

    let springs = elements(&mut r, &springs_decl, true);
    let dampers = elements(&mut r, &dampers_decl, false);
    let mut dissipation = r.tape.num(0.0);
    for d in &dampers {
        let rate = r.tape.rate(d.stretch);
        let r2 = r.tape.powi(rate, 2);
        let half = r.tape.num(0.5);
        let hc = r.tape.mul(half, d.constant);
        let term = r.tape.mul(hc, r2);
        dissipation = r.tape.add(dissipation, term);
    }

    let mut outputs: Vec<Output> = Vec::new();
    for o in output_decls.iter().copied() {
        let name = o.name.to_string();
        if outputs.iter().any(|x| x.id.name == name) {
            r.err(Loc::of(&o.name), format!("duplicate output `{name}`"), None);
            continue;
        }
        let Some((node, d, _)) = r.lower(&o.expr, Scope::Element) else {
            continue;
        };
        let kind = if d == Dim::LENGTH {
            CoordinateKind::Length
        } else if d == Dim::ANGLE {
            CoordinateKind::Angle
        } else {
            r.err(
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

    // The operating point.
    let mut q0 = vec![0.0; r.coords.len()];
    let mut set = vec![false; r.coords.len()];
    for a in operating_point.iter().copied() {
        match r.lookup(&a.name) {
            Some(Sym::Coord(i)) => {
                let want = r.coords[i].kind.dim();
                if a.value.dim != want {
                    r.err(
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
                    r.err(
                        Loc::of(&a.name),
                        format!("`{}` is given twice", a.name),
                        None,
                    );
                } else {
                    q0[i] = a.value.si;
                    set[i] = true;
                }
            }
            Some(s) => r.err(
                Loc::of(&a.name),
                format!(
                    "the operating point gives coordinates, but `{}` is {}",
                    a.name,
                    s.what()
                ),
                None,
            ),
            None => {
                let help = r.suggest(&a.name.to_string());
                r.err(
                    Loc::of(&a.name),
                    format!("unknown coordinate `{}`", a.name),
                    help.as_deref(),
                );
            }
        }
    }

    // Declared but never used: a sign of a typo or of a forgotten element (reported only
    // when all else resolved, since an earlier error can hide a use).
    let clean = r.errors.is_empty();
    for (i, p) in r.params.clone().iter().enumerate() {
        if clean && !r.used_params[i] {
            r.err(
                p.id.loc,
                format!("parameter `{}` is never used", p.id.name),
                Some("remove it, or use it in a body, joint, spring or damper"),
            );
        }
    }
    for (i, c) in r.coords.clone().iter().enumerate() {
        if clean && !r.used_coords[i] {
            r.err(
                c.id.loc,
                format!("coordinate `{}` is never used", c.id.name),
                Some("a coordinate must place a body (in `at`) or drive a joint"),
            );
        }
    }

    if !r.errors.is_empty() {
        return Err(r.errors);
    }
    let mut motion_locs: Vec<Loc> = r.coords.iter().map(|c| c.id.loc).collect();
    for jd in joints.iter().copied() {
        if let Some((Sym::Coord(i), _)) = r.names.get(&jd.coord.to_string()) {
            motion_locs[*i] = jd.loc;
        }
    }
    let name = match &ast.public_name {
        Some((n, _)) => n.clone(),
        None => kebab(&ast.ident.to_string()),
    };
    Ok(Model {
        name,
        type_name: ast.ident.to_string(),
        description: ast.doc.clone(),
        params: r.params,
        coords: r.coords,
        supports,
        bodies: out_bodies,
        springs,
        dampers,
        outputs,
        gravity: r.gravity.map(|(_, gx, gz)| (gx, gz)),
        q0,
        allow_free_modes: ast.allow_free_modes,
        tape: r.tape,
        kinetic,
        gravity_potential: vg,
        dissipation,
        motion_locs,
        loc: model_loc,
    })
}

fn place(r: &mut Resolver, jd: &JointDecl, pf: Frame) -> Option<Frame> {
    let (ax, az) = r.pair(&jd.at, Scope::Constant, "a joint's point")?;
    let (cxl, czl) = r.pair(&jd.centre, Scope::Constant, "a centre of mass")?;
    let coord = match r.lookup(&jd.coord) {
        Some(Sym::Coord(i)) => i,
        Some(s) => {
            r.err(
                Loc::of(&jd.coord),
                format!(
                    "a joint moves along a coordinate, but `{}` is {}",
                    jd.coord,
                    s.what()
                ),
                None,
            );
            return None;
        }
        None => {
            let help = r.suggest(&jd.coord.to_string());
            r.err(
                Loc::of(&jd.coord),
                format!("unknown coordinate `{}`", jd.coord),
                help.as_deref(),
            );
            return None;
        }
    };
    r.used_coords[coord] = true;
    let q = r.tape.leaf(Op::Coord(coord as u32));
    let kind = r.coords[coord].kind;
    let (ox, oz, phi) = match &jd.kind {
        JointKind::Pin { absolute } => {
            if kind != CoordinateKind::Angle {
                r.err(
                    Loc::of(&jd.coord),
                    format!(
                        "a pin turns through an angle, but `{}` is a length coordinate",
                        jd.coord
                    ),
                    Some("declare it `name: angle` in `coordinates`"),
                );
                return None;
            }
            let (rx, rz) = r.rotate(pf.phi, ax, az);
            let ox = r.tape.add(pf.ox, rx);
            let oz = r.tape.add(pf.oz, rz);
            let phi = if *absolute { q } else { r.tape.add(pf.phi, q) };
            (ox, oz, phi)
        }
        JointKind::Slider { along } => {
            if kind != CoordinateKind::Length {
                r.err(
                    Loc::of(&jd.coord),
                    format!(
                        "a slider moves through a length, but `{}` is an angle coordinate",
                        jd.coord
                    ),
                    None,
                );
                return None;
            }
            let dx = r.expect(&along.0, Scope::Constant, Dim::NONE, "a direction");
            let dz = r.expect(&along.1, Scope::Constant, Dim::NONE, "a direction");
            let (dx, dz) = (dx?, dz?);
            let n = {
                let a = r.tape.powi(dx, 2);
                let b = r.tape.powi(dz, 2);
                let s = r.tape.add(a, b);
                r.tape.sqrt(s)
            };
            if r.constant_value(n).is_nan() || r.constant_value(n) <= 0.0 {
                r.err(
                    along.0.loc().to(along.1.loc()),
                    "a slider's direction cannot be (0, 0)",
                    None,
                );
                return None;
            }
            let ux = r.tape.div(dx, n);
            let uz = r.tape.div(dz, n);
            let sx = r.tape.mul(q, ux);
            let sz = r.tape.mul(q, uz);
            let px = r.tape.add(ax, sx);
            let pz = r.tape.add(az, sz);
            let (rx, rz) = r.rotate(pf.phi, px, pz);
            (r.tape.add(pf.ox, rx), r.tape.add(pf.oz, rz), pf.phi)
        }
    };
    let (rx, rz) = r.rotate(phi, cxl, czl);
    let cx = r.tape.add(ox, rx);
    let cz = r.tape.add(oz, rz);
    Some(Frame {
        ox,
        oz,
        phi,
        cx,
        cz,
    })
}

fn elements(r: &mut Resolver, decls: &[&ElementDecl], spring: bool) -> Vec<Element> {
    let kind = if spring { "spring" } else { "damper" };
    let mut out = Vec::new();
    let mut seen: HashMap<String, Loc> = HashMap::new();
    for e in decls {
        let name = e.name.to_string();
        if let Some(prev) = seen.get(&name).copied() {
            r.err(Loc::of(&e.name), format!("duplicate {kind} `{name}`"), None);
            r.err(prev, format!("`{name}` first declared here"), None);
            continue;
        }
        seen.insert(name.clone(), Loc::of(&e.name));
        let Some((s, sd, _)) = r.lower(&e.stretch, Scope::Element) else {
            continue;
        };
        if sd != Dim::LENGTH && sd != Dim::ANGLE {
            r.err(
                e.stretch.loc(),
                format!("a {kind}'s stretch is a length or an angle, but this is in {sd}"),
                None,
            );
            continue;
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
                let Some((n, d, _)) = r.lower(c, Scope::Constant) else {
                    continue;
                };
                if d != want {
                    r.err(
                        c.loc(),
                        format!("{kind} `{name}` acts on {on}, so its constant is in {want}, but this is in {d}"),
                        None,
                    );
                    continue;
                }
                n
            }
            None => match r.lookup(&e.name) {
                Some(Sym::Param(i)) => {
                    r.used_params[i] = true;
                    let d = r.params[i].dim;
                    if d != want {
                        r.err(
                            Loc::of(&e.name),
                            format!("{kind} `{name}` acts on {on}, so its constant is in {want}, but parameter `{name}` is in {d}"),
                            Some(&format!("give `{name}` a value in {want}")),
                        );
                        continue;
                    }
                    r.tape.leaf(Op::Param(i as u32))
                }
                _ => {
                    let word = if spring { "stiffness" } else { "damping" };
                    r.err(
                        Loc::of(&e.name),
                        format!("{kind} `{name}` has no constant: no parameter is named `{name}`"),
                        Some(&format!("declare `{name} = ... {want};` in `parameters`, or write `{name}: STRETCH, {word} EXPR;`")),
                    );
                    continue;
                }
            },
        };
        let v = r.constant_value(constant);
        // A bare parameter's value was checked where it was declared.
        if e.constant.is_some() && !(v.is_finite() && v > 0.0) {
            r.err(
                Loc::of(&e.name),
                format!("the constant of {kind} `{name}` must be finite and positive, but it is {v} {want}"),
                Some("an element with a zero constant does nothing: remove it instead"),
            );
            continue;
        }
        out.push(Element {
            id: Named {
                name,
                loc: Loc::of(&e.name).to(e.stretch.loc()),
            },
            constant,
            stretch: s,
            dim: sd,
        });
    }
    out
}

/// `Seated11Dof` -> `seated11-dof`.
pub fn kebab(s: &str) -> String {
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if ch.is_uppercase() {
            if i > 0 {
                out.push('-');
            }
            out.extend(ch.to_lowercase());
        } else {
            out.push(ch);
        }
    }
    out
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}
