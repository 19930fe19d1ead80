//! A model's equations as expressions in its parameters, for printing (`humanvib
//! equations`): the kinetic energy T, the potential V (each spring's `1/2 k s^2` with its
//! stretch kept whole, and gravity's), the dissipation function D, and either the
//! linearized M, K and C at the operating point or the nonlinear M(q) and f of
//! `M(q) q'' = f(q, q', u, u', u'')`.
//!
//! The expressions are read off the graphs the compiler already builds: T, V and D off the
//! model's tape, M, K and C off the [sensitivity code](crate::sensitivity_code) (every
//! entry a graph over the parameters and coordinates), M(q) and f off the
//! [equations of motion](crate::motion_code). Each node becomes an [`Expr`] (a sum of
//! numbers times products of powers, like terms collected as they are made), the
//! identities of sines and cosines are applied ([`simplify()`]), and the printer takes out
//! each sum's common factor ([`print`](mod@print)). In the linearized matrices the coordinates take
//! their values at the operating point, so `cos(th1)` of a settled angle is a number.
//!
//! ```
//! use humanvib_engine::{compile_text, symbolic::{equations, Form, Style}};
//!
//! let family = compile_text(
//!     "pub model Two {
//!         parameters { m1 = 8 kg; m2 = 3 kg; k1 = 60 kN/m; k2 = 20 kN/m; }
//!         coordinates { z1, z2 }
//!         supports { base }
//!         bodies { b1: point(m1) at (0 m, z1); b2: point(m2) at (0 m, z2); }
//!         springs { k1: b1.z - base.z; k2: b2.z - b1.z; }
//!     }",
//! ).unwrap();
//! let eq = equations(&family.members[0].model, Form::Linear).unwrap();
//! let text = eq.render(Style::Text);
//! assert!(text.contains("K[z1,z1] = k1 + k2\n"), "{text}");
//! assert!(text.contains("K[z1,z2] = -k2\n"), "{text}");
//! assert!(text.contains("T = 1/2*(m1*z1'^2 + m2*z2'^2)\n"), "{text}");
//! ```

pub mod expr;
pub mod from_tape;
pub mod print;
mod render;
pub mod simplify;

pub use expr::{Atom, Expr};
pub use print::{Names, Style};
pub use simplify::simplify;

use crate::model::{CoordinateKind, Model};
use crate::tape::NodeId;
use from_tape::{TooLarge, expressions};
use std::collections::BTreeSet;

/// The most coordinates a model may have for its nonlinear equations to be printed.
pub const NONLINEAR_COORDINATES: usize = 12;

/// Which equations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// M, K and C at the operating point.
    Linear,
    /// M(q) and f(q, q', u, u', u'').
    Nonlinear,
}

/// A symmetric matrix's non-zero entries on and above the diagonal.
#[derive(Clone, Debug)]
pub struct Matrix {
    /// `M`, `K` or `C`.
    pub name: &'static str,
    /// `(row, column, entry)`, row <= column, in row order.
    pub entries: Vec<(usize, usize, Expr)>,
}

/// A model's equations as expressions (see the module's documentation).
#[derive(Clone, Debug)]
pub struct Equations {
    /// The model's public name.
    pub model: String,
    /// The names expressions print with.
    pub names: Names,
    /// Each parameter's SI unit.
    pub param_units: Vec<String>,
    /// Each coordinate's SI unit (`m` or `rad`).
    pub coord_units: Vec<&'static str>,
    /// Which equations the matrices are.
    pub form: Form,
    /// T.
    pub kinetic: Expr,
    /// V as parts that print side by side: the springs' `1/2 k s^2` (each stretch kept
    /// whole), then gravity's potential.
    pub potential: Vec<Expr>,
    /// D, each damper's `1/2 c s'^2` (its stretch's rate kept whole).
    pub dissipation: Expr,
    /// M, K, C ([`Form::Linear`]) or M(q) ([`Form::Nonlinear`]).
    pub matrices: Vec<Matrix>,
    /// f, one per coordinate ([`Form::Nonlinear`]; empty otherwise).
    pub forces: Vec<Expr>,
    /// The coordinates whose values at the operating point are numbers in the linearized
    /// matrices, with those values (SI).
    pub operating_point: Vec<(usize, f64)>,
    /// Whether the operating point is an equilibrium found numerically (the model settles).
    pub settled: bool,
}

/// Why a model's equations cannot be printed.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum EquationsError {
    /// An expression grew past [`from_tape::TERM_LIMIT`] terms (`what` names it).
    TooLarge {
        /// `T`, `V`, `D`, `M`, `K`, `C` or `f`.
        what: &'static str,
    },
    /// More coordinates than [`NONLINEAR_COORDINATES`] for [`Form::Nonlinear`].
    TooManyCoordinates {
        /// The model's.
        dof: usize,
    },
    /// A spring with a nonlinear law (named): its potential is piecewise or of higher
    /// degree than the printer's `1/2 k s^2`.
    NonlinearSpring {
        /// The first such spring.
        spring: String,
    },
}

impl std::fmt::Display for EquationsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EquationsError::TooLarge { what } => write!(
                f,
                "the model is too large to print: {what} has more than {} terms",
                from_tape::TERM_LIMIT
            ),
            EquationsError::TooManyCoordinates { dof } => write!(
                f,
                "the model has {dof} coordinates: its nonlinear equations are printed for \
                 models of at most {NONLINEAR_COORDINATES} (its linearized ones with --linear)"
            ),
            EquationsError::NonlinearSpring { spring } => write!(
                f,
                "spring `{spring}` has a nonlinear law (quadratic, cubic, gap or contact), which \
                 the equations are not printed for: the printer writes each spring as 1/2 k s^2"
            ),
        }
    }
}

impl std::error::Error for EquationsError {}

fn large(what: &'static str) -> impl Fn(TooLarge) -> EquationsError {
    move |_| EquationsError::TooLarge { what }
}

/// The equations of `model` (see the example in the module's documentation).
pub fn equations(model: &Model, form: Form) -> Result<Equations, EquationsError> {
    if let Some(s) = model.springs.iter().find(|s| !s.law.is_linear()) {
        return Err(EquationsError::NonlinearSpring {
            spring: s.id.name.clone(),
        });
    }
    if form == Form::Nonlinear && model.dof() > NONLINEAR_COORDINATES {
        return Err(EquationsError::TooManyCoordinates { dof: model.dof() });
    }
    let names = Names {
        params: model.params.iter().map(|p| p.id.name.clone()).collect(),
        coords: model.coords.iter().map(|c| c.id.name.clone()).collect(),
        supports: model.supports.iter().map(|s| s.name.clone()).collect(),
    };
    let kinetic = one(model, model.kinetic, "T")?;
    let mut potential = Vec::new();
    let springs = halves(model, &model.springs, false).map_err(large("V"))?;
    let gravity = one(model, model.gravity_potential, "V")?;
    potential.extend([springs, gravity].into_iter().filter(|e| !e.is_zero()));
    let dissipation = halves(model, &model.dampers, true).map_err(large("D"))?;
    let mut eq = Equations {
        model: model.name.clone(),
        names,
        param_units: model.params.iter().map(|p| p.unit.clone()).collect(),
        coord_units: model
            .coords
            .iter()
            .map(|c| match c.kind {
                CoordinateKind::Length => "m",
                CoordinateKind::Angle => "rad",
            })
            .collect(),
        form,
        kinetic,
        potential,
        dissipation,
        matrices: Vec::new(),
        forces: Vec::new(),
        operating_point: Vec::new(),
        settled: model.settle,
    };
    match form {
        Form::Linear => linear(model, &mut eq)?,
        Form::Nonlinear => nonlinear(model, &mut eq)?,
    }
    Ok(eq)
}

/// One node of the model's tape, simplified.
fn one(model: &Model, node: NodeId, what: &'static str) -> Result<Expr, EquationsError> {
    let e = expressions(&model.tape, &[node], None).map_err(large(what))?;
    Ok(simplify(&e[0]))
}

/// `sum 1/2 c s^2` over springs or dampers (`rates`: of each stretch's rate), each stretch
/// kept whole.
fn halves(
    model: &Model,
    elements: &[crate::model::Element],
    rates: bool,
) -> Result<Expr, TooLarge> {
    let mut tape = model.tape.clone();
    let mut roots = Vec::new();
    for e in elements {
        let s = if rates {
            tape.rate(e.stretch)
        } else {
            e.stretch
        };
        roots.extend([e.constant, s]);
    }
    let values = expressions(&tape, &roots, None)?;
    let mut sum = Expr::zero();
    for pair in values.chunks(2) {
        let s = simplify(&pair[1]).power_whole(2);
        sum = sum.add(&pair[0].mul(&s).scale(0.5));
    }
    Ok(sum)
}

/// M, K and C from the sensitivity code, the coordinates at the operating point.
fn linear(model: &Model, eq: &mut Equations) -> Result<(), EquationsError> {
    let code = crate::sensitivity_code::sensitivity_code(model)
        .ok_or(EquationsError::TooLarge { what: "K" })?;
    let n = model.dof();
    let mut used = BTreeSet::new();
    for (name, upper) in [
        ("M", &code.kinetic_hessian),
        ("K", &code.potential_hessian),
        ("C", &code.dissipation_hessian),
    ] {
        let entries: Vec<_> = upper.iter().filter(|e| e.0 < n && e.1 < n).collect();
        let nodes: Vec<NodeId> = entries.iter().map(|e| e.2).collect();
        let values = expressions(&code.tape, &nodes, None).map_err(large(name))?;
        let mut matrix = Matrix {
            name,
            entries: Vec::new(),
        };
        let at = |a: &Atom| match a {
            Atom::Coord(k) => Some(Expr::num(model.q0[*k as usize])),
            _ => None,
        };
        for (e, v) in entries.iter().zip(values) {
            let v = simplify(&v);
            for k in 0..n {
                if v.any_atom(&|a| *a == Atom::Coord(k as u32)) {
                    used.insert(k);
                }
            }
            let v = simplify(&v.substitute(&at));
            if !v.is_zero() {
                matrix.entries.push((e.0, e.1, v));
            }
        }
        matrix.entries.sort_by_key(|e| (e.0, e.1));
        eq.matrices.push(matrix);
    }
    eq.operating_point = used.into_iter().map(|k| (k, model.q0[k])).collect();
    Ok(())
}

/// M(q) and f from the equations of motion.
fn nonlinear(model: &Model, eq: &mut Equations) -> Result<(), EquationsError> {
    let code =
        crate::motion_code::motion_code(model).ok_or(EquationsError::TooLarge { what: "f" })?;
    let mass = code.mass_entries();
    let nodes: Vec<NodeId> = mass.iter().map(|e| e.2).collect();
    let values = expressions(code.tape(), &nodes, None).map_err(large("M"))?;
    let mut matrix = Matrix {
        name: "M",
        entries: Vec::new(),
    };
    for (e, v) in mass.iter().zip(values) {
        let v = simplify(&v);
        if !v.is_zero() {
            matrix.entries.push((e.0, e.1, v));
        }
    }
    matrix.entries.sort_by_key(|e| (e.0, e.1));
    eq.matrices.push(matrix);
    let forces = expressions(code.tape(), code.force_nodes(), None).map_err(large("f"))?;
    eq.forces = forces.iter().map(simplify).collect();
    Ok(())
}

#[cfg(test)]
mod tests;
