//! The syntax tree of the model language, as parsed (names unresolved, units converted).

use crate::units::Dim;
use proc_macro2::{Span, TokenStream};
use quote::ToTokens;
use syn::Ident;

/// A source range: the first and last token of a construct. Errors underline all of it.
#[derive(Clone, Copy, Debug)]
pub struct Loc {
    /// First token.
    pub start: Span,
    /// Last token.
    pub end: Span,
}

impl Loc {
    /// A range of one token.
    pub fn at(span: Span) -> Loc {
        Loc {
            start: span,
            end: span,
        }
    }
    /// From the start of `self` to the end of `other`.
    pub fn to(self, other: Loc) -> Loc {
        Loc {
            start: self.start,
            end: other.end,
        }
    }
    /// The range of an identifier.
    pub fn of(ident: &Ident) -> Loc {
        Loc::at(ident.span())
    }
}

impl ToTokens for Loc {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        // Two placeholder tokens carrying the two spans: syn's `Error::new_spanned` reads the
        // first and last span of what it is given.
        tokens.extend([
            proc_macro2::TokenTree::Ident(Ident::new("start", self.start)),
            proc_macro2::TokenTree::Ident(Ident::new("end", self.end)),
        ]);
    }
}

/// A number with its unit, converted to SI.
#[derive(Clone, Debug)]
pub struct Quantity {
    /// The value in SI units.
    pub si: f64,
    /// Its dimension.
    pub dim: Dim,
    /// Where it was written.
    pub loc: Loc,
}

/// Binary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// +
    Add,
    /// -
    Sub,
    /// *
    Mul,
    /// /
    Div,
}

/// An expression as written.
#[derive(Clone, Debug)]
pub enum Expr {
    /// A pure number, such as the 2 of `l1/2`.
    Number(f64, Loc),
    /// A number with a unit, such as `5 cm`.
    Quantity(Quantity),
    /// A name: parameter, coordinate or built-in constant.
    Name(Ident),
    /// `body.x`, `body.z`, `body.angle`, `support.x`, `support.z`.
    Field(Ident, Ident),
    /// -a
    Neg(Box<Expr>, Loc),
    /// a op b
    Binary(BinOp, Box<Expr>, Box<Expr>, Loc),
    /// a^n
    Pow(Box<Expr>, i32, Loc),
    /// f(args)
    Call(Ident, Vec<Expr>, Loc),
}

impl Expr {
    /// The range the expression covers.
    pub fn loc(&self) -> Loc {
        match self {
            Expr::Number(_, l) => *l,
            Expr::Quantity(q) => q.loc,
            Expr::Name(i) => Loc::of(i),
            Expr::Field(a, b) => Loc::of(a).to(Loc::of(b)),
            Expr::Neg(_, l)
            | Expr::Binary(_, _, _, l)
            | Expr::Pow(_, _, l)
            | Expr::Call(_, _, l) => *l,
        }
    }
}

/// `name = 10 kg;`
#[derive(Clone, Debug)]
pub struct Assign {
    /// The name.
    pub name: Ident,
    /// The value.
    pub value: Quantity,
}

/// The kind a coordinate is declared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoordKindAst {
    /// A translation (m).
    Length,
    /// A rotation (rad).
    Angle,
}

/// One coordinate declaration.
#[derive(Clone, Debug)]
pub struct CoordDecl {
    /// Its name.
    pub name: Ident,
    /// Its kind.
    pub kind: CoordKindAst,
}

/// Where a body is placed.
#[derive(Clone, Debug)]
pub struct Placement {
    /// x of the centre of mass.
    pub x: Expr,
    /// z of the centre of mass.
    pub z: Expr,
    /// Orientation, for rigid bodies (zero if absent).
    pub angle: Option<Expr>,
}

/// A body: a point mass or a planar rigid body.
#[derive(Clone, Debug)]
pub struct BodyDecl {
    /// Its name.
    pub name: Ident,
    /// Mass expression.
    pub mass: Expr,
    /// Rotational inertia about the centre of mass (rigid bodies only).
    pub inertia: Option<Expr>,
    /// Its placement, unless a joint places it.
    pub at: Option<Placement>,
    /// The whole declaration.
    pub loc: Loc,
}

/// The kind of a joint.
#[derive(Clone, Debug)]
pub enum JointKind {
    /// A revolute joint on an angle coordinate.
    Pin {
        /// Whether the coordinate is the child's absolute angle (else relative to the parent).
        absolute: bool,
    },
    /// A prismatic joint on a length coordinate, along a direction in the parent's frame.
    Slider {
        /// Direction (pure numbers, normalized by the engine).
        along: (Expr, Expr),
    },
}

/// A joint: places a child body relative to its parent.
#[derive(Clone, Debug)]
pub struct JointDecl {
    /// Joint name.
    pub name: Ident,
    /// Pin or slider.
    pub kind: JointKind,
    /// The joint's coordinate.
    pub coord: Ident,
    /// Parent body (or support).
    pub parent: Ident,
    /// Joint point in the parent's frame (origin if absent).
    pub at: Option<(Expr, Expr)>,
    /// Child body.
    pub child: Ident,
    /// The child's centre of mass in the child's frame (at the joint if absent).
    pub centre: Option<(Expr, Expr)>,
    /// The whole declaration.
    pub loc: Loc,
}

/// A spring or damper on a stretch expression.
#[derive(Clone, Debug)]
pub struct ElementDecl {
    /// Element name (also its constant's parameter name when `constant` is absent).
    pub name: Ident,
    /// The stretch.
    pub stretch: Expr,
    /// The constant, if not the parameter named like the element.
    pub constant: Option<Expr>,
    /// A spring's nonlinear law, as written after the stretch (empty: linear).
    pub law: LawDecl,
}

/// The terms of a spring's law after its stretch: `quadratic EXPR`, `cubic EXPR`,
/// `gap EXPR`, `contact` (`humanvib_core::SpringLaw` states the law).
#[derive(Clone, Debug, Default)]
pub struct LawDecl {
    /// `quadratic EXPR`: k2 (N/m^2, N*m/rad^2).
    pub quadratic: Option<Expr>,
    /// `cubic EXPR`: k3 (N/m^3, N*m/rad^3).
    pub cubic: Option<Expr>,
    /// `gap EXPR`: the clearance (m, rad), non-negative.
    pub gap: Option<Expr>,
    /// `contact`, where it is written: the spring only pushes.
    pub contact: Option<Loc>,
}

/// `name: EXPR;` in `outputs`: a response quantity (a length or an angle).
#[derive(Clone, Debug)]
pub struct OutputDecl {
    /// Its name.
    pub name: Ident,
    /// What it measures.
    pub expr: Expr,
}

/// Gravity: magnitude and direction.
#[derive(Clone, Debug)]
pub struct GravityDecl {
    /// Magnitude.
    pub value: Quantity,
    /// Axis: 'x' or 'z'.
    pub axis: char,
    /// +1 or -1.
    pub sign: f64,
    /// The whole statement.
    pub loc: Loc,
}

/// `if OPTION == VALUE` (or `!=`): a condition on a model option.
#[derive(Clone, Debug)]
pub struct Guard {
    /// The option.
    pub option: Ident,
    /// The value compared with.
    pub value: Ident,
    /// `==` (true) or `!=` (false).
    pub equal: bool,
}

/// An item that is part of the model only in the variants where all its guards hold.
#[derive(Clone, Debug)]
pub struct Guarded<T> {
    /// Conditions, all of which must hold.
    pub when: Vec<Guard>,
    /// The item.
    pub item: T,
}

/// The items of a guarded list that are active (callers pass a selected model, whose
/// guards all hold).
pub fn items<T>(v: &[Guarded<T>]) -> impl Iterator<Item = &T> {
    v.iter().map(|g| &g.item)
}

/// `options { arms: lumped | pendulum; }`
#[derive(Clone, Debug)]
pub struct OptionDecl {
    /// The option's name.
    pub name: Ident,
    /// Its values, the first being listed first in generated names.
    pub values: Vec<Ident>,
}

/// `variants { #[name = "..."] TypeName(arms = lumped, backrest = with); }`
#[derive(Clone, Debug)]
pub struct VariantDecl {
    /// Doc comment text.
    pub doc: String,
    /// `#[name = "..."]`.
    pub public_name: Option<(String, Loc)>,
    /// The variant's type name.
    pub ident: Ident,
    /// Option values it selects.
    pub choices: Vec<(Ident, Ident)>,
}

/// A whole model declaration.
#[derive(Clone, Debug)]
pub struct ModelAst {
    /// Doc comment text (the model's description).
    pub doc: String,
    /// `#[name = "..."]`, the model's public name.
    pub public_name: Option<(String, Loc)>,
    /// Visibility of the generated items.
    pub vis: syn::Visibility,
    /// The type name.
    pub ident: Ident,
    /// `parameters { ... }`
    pub parameters: Vec<Guarded<Assign>>,
    /// `gravity ...;`
    pub gravity: Vec<GravityDecl>,
    /// `coordinates { ... }`
    pub coordinates: Vec<Guarded<CoordDecl>>,
    /// `supports { ... }`
    pub supports: Vec<Guarded<Ident>>,
    /// `bodies { ... }`
    pub bodies: Vec<Guarded<BodyDecl>>,
    /// `joints { ... }`
    pub joints: Vec<Guarded<JointDecl>>,
    /// `springs { ... }`
    pub springs: Vec<Guarded<ElementDecl>>,
    /// `dampers { ... }`
    pub dampers: Vec<Guarded<ElementDecl>>,
    /// `operating_point { ... }`
    pub operating_point: Vec<Guarded<Assign>>,
    /// How the operating point is meant: `None` without an `operating_point` section.
    pub operating_point_mode: Option<PointMode>,
    /// `outputs { ... }`: named response quantities.
    pub outputs: Vec<Guarded<OutputDecl>>,
    /// `allow free_modes;`
    pub allow_free_modes: bool,
    /// `options { ... }`
    pub options: Vec<OptionDecl>,
    /// `variants { ... }`
    pub variants: Vec<VariantDecl>,
}

/// What an `operating_point` section means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointMode {
    /// `operating_point { ... }`: the model is in equilibrium there (checked).
    Claim,
    /// `operating_point settle { ... }`: the search for equilibrium starts there.
    Settle,
}
