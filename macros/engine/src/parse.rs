//! The parser: tokens -> [`ModelAst`].
//!
//! Each section's body is split into statements at top-level `;` before parsing, so that a
//! mistake in one statement is reported and the others are still read: one build shows every
//! syntax error of a model, not only the first.

use crate::ast::*;
use crate::units::{self, Dim};
use proc_macro2::{Delimiter, TokenStream, TokenTree};
use syn::parse::{ParseStream, Parser};
use syn::{Ident, LitFloat, LitInt, LitStr, Token};

mod kw {
    syn::custom_keyword!(model);
    syn::custom_keyword!(parameters);
    syn::custom_keyword!(gravity);
    syn::custom_keyword!(along);
    syn::custom_keyword!(coordinates);
    syn::custom_keyword!(supports);
    syn::custom_keyword!(bodies);
    syn::custom_keyword!(joints);
    syn::custom_keyword!(springs);
    syn::custom_keyword!(dampers);
    syn::custom_keyword!(operating_point);
    syn::custom_keyword!(allow);
    syn::custom_keyword!(free_modes);
    syn::custom_keyword!(point);
    syn::custom_keyword!(rigid);
    syn::custom_keyword!(at);
    syn::custom_keyword!(angle);
    syn::custom_keyword!(length);
    syn::custom_keyword!(pin);
    syn::custom_keyword!(slider);
    syn::custom_keyword!(from);
    syn::custom_keyword!(to);
    syn::custom_keyword!(centre);
    syn::custom_keyword!(center);
    syn::custom_keyword!(absolute);
    syn::custom_keyword!(relative);
    syn::custom_keyword!(stiffness);
    syn::custom_keyword!(damping);
}

/// Collects errors; combines them into one `syn::Error` at the end.
#[derive(Default)]
struct Errors(Option<syn::Error>);

impl Errors {
    fn push(&mut self, e: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
    }
    fn take<T>(&mut self, r: syn::Result<T>) -> Option<T> {
        r.map_err(|e| self.push(e)).ok()
    }
}

/// Parses one model declaration.
pub fn parse_model(tokens: TokenStream) -> syn::Result<ModelAst> {
    Parser::parse2(model_decl, tokens)
}

fn model_decl(input: ParseStream) -> syn::Result<ModelAst> {
    let attrs = input.call(syn::Attribute::parse_outer)?;
    let mut doc = Vec::new();
    let mut public_name = None;
    let mut errs = Errors::default();
    for a in &attrs {
        if a.path().is_ident("doc") {
            if let syn::Meta::NameValue(nv) = &a.meta
                && let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) = &nv.value
            {
                doc.push(s.value().trim().to_string());
            }
        } else if a.path().is_ident("name") {
            let r = (|| -> syn::Result<(String, Loc)> {
                let nv = a.meta.require_name_value()?;
                let lit: LitStr = match &nv.value {
                    syn::Expr::Lit(syn::ExprLit {
                        lit: syn::Lit::Str(s),
                        ..
                    }) => s.clone(),
                    other => {
                        return Err(syn::Error::new_spanned(
                            other,
                            "the model's name is a string, e.g. #[name = \"seated-9dof\"]",
                        ));
                    }
                };
                Ok((lit.value(), Loc::at(lit.span())))
            })();
            if let Some(n) = errs.take(r) {
                public_name = Some(n);
            }
        } else {
            errs.push(syn::Error::new_spanned(
                a,
                "unknown attribute: a model takes doc comments and #[name = \"...\"]",
            ));
        }
    }
    let vis: syn::Visibility = input.parse()?;
    input
        .parse::<kw::model>()
        .map_err(|e| syn::Error::new(e.span(), "expected `model Name { ... }`"))?;
    let ident: Ident = input.parse()?;
    let body;
    syn::braced!(body in input);
    if !input.is_empty() {
        errs.push(input.error("one model per `human_model!`; nothing may follow its `}`"));
    }
    let mut m = ModelAst {
        doc: doc.join("\n"),
        public_name,
        vis,
        ident,
        parameters: vec![],
        gravity: vec![],
        coordinates: vec![],
        supports: vec![],
        bodies: vec![],
        joints: vec![],
        springs: vec![],
        dampers: vec![],
        operating_point: vec![],
        allow_free_modes: false,
    };
    sections(&body, &mut m, &mut errs);
    match errs.0 {
        Some(e) => Err(e),
        None => Ok(m),
    }
}

const SECTIONS: &str = "parameters, gravity, coordinates, supports, bodies, joints, springs, dampers, operating_point, allow";

fn sections(input: ParseStream, m: &mut ModelAst, errs: &mut Errors) {
    while !input.is_empty() {
        let r = (|| -> syn::Result<()> {
            let la = input.lookahead1();
            if la.peek(kw::parameters) {
                input.parse::<kw::parameters>()?;
                for s in block(input, errs)? {
                    if let Some(a) = errs.take(Parser::parse2(assign, s)) {
                        m.parameters.push(a);
                    }
                }
            } else if la.peek(kw::operating_point) {
                input.parse::<kw::operating_point>()?;
                for s in block(input, errs)? {
                    if let Some(a) = errs.take(Parser::parse2(assign, s)) {
                        m.operating_point.push(a);
                    }
                }
            } else if la.peek(kw::gravity) {
                let g = gravity(input)?;
                m.gravity.push(g);
            } else if la.peek(kw::allow) {
                input.parse::<kw::allow>()?;
                input.parse::<kw::free_modes>().map_err(|e| {
                    syn::Error::new(e.span(), "expected `allow free_modes;`")
                })?;
                input.parse::<Token![;]>()?;
                m.allow_free_modes = true;
            } else if la.peek(kw::coordinates) {
                input.parse::<kw::coordinates>()?;
                for s in list(input, errs)? {
                    if let Some(c) = errs.take(Parser::parse2(coord_decl, s)) {
                        m.coordinates.push(c);
                    }
                }
            } else if la.peek(kw::supports) {
                input.parse::<kw::supports>()?;
                for s in list(input, errs)? {
                    if let Some(c) = errs.take(Parser::parse2(lone_ident, s)) {
                        m.supports.push(c);
                    }
                }
            } else if la.peek(kw::bodies) {
                input.parse::<kw::bodies>()?;
                for s in block(input, errs)? {
                    if let Some(b) = errs.take(Parser::parse2(body_decl, s)) {
                        m.bodies.push(b);
                    }
                }
            } else if la.peek(kw::joints) {
                input.parse::<kw::joints>()?;
                for s in block(input, errs)? {
                    if let Some(j) = errs.take(Parser::parse2(joint_decl, s)) {
                        m.joints.push(j);
                    }
                }
            } else if la.peek(kw::springs) {
                input.parse::<kw::springs>()?;
                for s in block(input, errs)? {
                    if let Some(e) = errs.take(Parser::parse2(|i: ParseStream| element(i, true), s))
                    {
                        m.springs.push(e);
                    }
                }
            } else if la.peek(kw::dampers) {
                input.parse::<kw::dampers>()?;
                for s in block(input, errs)? {
                    if let Some(e) =
                        errs.take(Parser::parse2(|i: ParseStream| element(i, false), s))
                    {
                        m.dampers.push(e);
                    }
                }
            } else {
                let e = la.error();
                return Err(syn::Error::new(
                    e.span(),
                    format!("expected a section of the model: one of {SECTIONS}"),
                ));
            }
            Ok(())
        })();
        if let Err(e) = r {
            errs.push(e);
            // Skip to the next section: past one token tree, then on to a section keyword.
            let _ = input.step(|c| {
                let mut rest = *c;
                if let Some((_, next)) = rest.token_tree() {
                    rest = next;
                }
                while let Some((tt, next)) = rest.token_tree() {
                    if let TokenTree::Ident(i) = &tt
                        && SECTIONS.split(", ").any(|s| i == s)
                    {
                        break;
                    }
                    rest = next;
                }
                Ok(((), rest))
            });
        }
    }
}

/// A braced block split into statements at top-level `;`.
fn block(input: ParseStream, errs: &mut Errors) -> syn::Result<Vec<TokenStream>> {
    split(input, ';', errs)
}

/// A braced block split into items at top-level `,` (or `;`).
fn list(input: ParseStream, errs: &mut Errors) -> syn::Result<Vec<TokenStream>> {
    split(input, ',', errs)
}

fn split(input: ParseStream, sep: char, errs: &mut Errors) -> syn::Result<Vec<TokenStream>> {
    let group: proc_macro2::Group = input.parse().map_err(|e| {
        syn::Error::new(e.span(), "expected `{ ... }` after the section's name")
    })?;
    if group.delimiter() != Delimiter::Brace {
        return Err(syn::Error::new(
            group.span(),
            "a section's body is written in braces `{ ... }`",
        ));
    }
    let mut out = Vec::new();
    let mut cur = TokenStream::new();
    let mut last_sep = None;
    for tt in group.stream() {
        let is_sep = matches!(&tt, TokenTree::Punct(p) if p.as_char() == sep || p.as_char() == ';');
        if is_sep {
            if cur.is_empty() {
                if sep == ';' {
                    errs.push(syn::Error::new(tt.span(), "empty statement: stray `;`"));
                }
            } else {
                out.push(std::mem::take(&mut cur));
            }
            last_sep = Some(tt.span());
        } else {
            cur.extend([tt]);
        }
    }
    if !cur.is_empty() {
        if sep == ';' {
            let span = cur.clone().into_iter().last().map(|t| t.span());
            errs.push(syn::Error::new(
                span.unwrap_or(group.span_close()),
                "expected `;` at the end of this statement",
            ));
        }
        out.push(cur);
    }
    let _ = last_sep;
    Ok(out)
}

fn lone_ident(input: ParseStream) -> syn::Result<Ident> {
    let i: Ident = input.parse()?;
    if !input.is_empty() {
        return Err(input.error("expected `,` between names"));
    }
    Ok(i)
}

fn coord_decl(input: ParseStream) -> syn::Result<CoordDecl> {
    let name: Ident = input.parse()?;
    let kind = if input.peek(Token![:]) {
        input.parse::<Token![:]>()?;
        if input.peek(kw::angle) {
            input.parse::<kw::angle>()?;
            CoordKindAst::Angle
        } else if input.peek(kw::length) {
            input.parse::<kw::length>()?;
            CoordKindAst::Length
        } else {
            return Err(input.error("a coordinate is a `length` or an `angle`"));
        }
    } else {
        CoordKindAst::Length
    };
    if !input.is_empty() {
        return Err(input.error("expected `,` between coordinates"));
    }
    Ok(CoordDecl { name, kind })
}

fn assign(input: ParseStream) -> syn::Result<Assign> {
    let name: Ident = input.parse()?;
    input.parse::<Token![=]>()?;
    let value = signed_quantity(input)?;
    if !input.is_empty() {
        return Err(input.error(
            "a value is a number with a unit, e.g. `m4 = 10.395 kg`; nothing may follow it",
        ));
    }
    Ok(Assign { name, value })
}

fn signed_quantity(input: ParseStream) -> syn::Result<Quantity> {
    let neg = input.peek(Token![-]);
    let start = input.span();
    if neg {
        input.parse::<Token![-]>()?;
    }
    let (v, loc) = number(input)?;
    let Some((factor, dim, uloc)) = unit(input)? else {
        return Err(syn::Error::new(
            loc.start,
            format!(
                "this number has no unit: every value carries one (known units: {})",
                units::symbol_list()
            ),
        ));
    };
    let si = if neg { -v } else { v } * factor;
    Ok(Quantity {
        si,
        dim,
        loc: Loc::at(start).to(uloc),
    })
}

fn number(input: ParseStream) -> syn::Result<(f64, Loc)> {
    if input.peek(LitFloat) {
        let l: LitFloat = input.parse()?;
        if !l.suffix().is_empty() {
            return Err(syn::Error::new(l.span(), "write the number without a type suffix"));
        }
        let v: f64 = l.base10_parse()?;
        if !v.is_finite() {
            return Err(syn::Error::new(l.span(), "this number is too large to be finite"));
        }
        Ok((v, Loc::at(l.span())))
    } else if input.peek(LitInt) {
        let l: LitInt = input.parse()?;
        if !l.suffix().is_empty() {
            return Err(syn::Error::new(l.span(), "write the number without a type suffix"));
        }
        let v: f64 = l
            .base10_digits()
            .parse()
            .map_err(|_| syn::Error::new(l.span(), "not a number"))?;
        Ok((v, Loc::at(l.span())))
    } else {
        Err(input.error("expected a number"))
    }
}

/// A unit after a number: `kN/m`, `kg*m^2`, `m/s^2`. `None` if no unit symbol follows.
fn unit(input: ParseStream) -> syn::Result<Option<(f64, Dim, Loc)>> {
    let first_is_unit = input.fork().parse::<Ident>().is_ok_and(|i| units::is_unit_symbol(&i.to_string()));
    if !first_is_unit {
        return Ok(None);
    }
    let mut factor = 1.0;
    let mut dim = Dim::NONE;
    let mut divide = false;
    let mut loc: Option<Loc> = None;
    loop {
        let id: Ident = input.parse()?;
        let sym = units::lookup(&id.to_string()).ok_or_else(|| {
            syn::Error::new(
                id.span(),
                format!("unknown unit `{id}` (known units: {})", units::symbol_list()),
            )
        })?;
        let mut end = Loc::of(&id);
        let mut pow = 1i32;
        if input.peek(Token![^]) {
            input.parse::<Token![^]>()?;
            let neg = input.peek(Token![-]);
            if neg {
                input.parse::<Token![-]>()?;
            }
            let e: LitInt = input.parse()?;
            pow = e.base10_parse::<i32>()? * if neg { -1 } else { 1 };
            end = Loc::at(e.span());
        }
        if divide {
            pow = -pow;
        }
        factor *= sym.factor.powi(pow);
        dim = dim.mul(sym.dim.powi(pow));
        loc = Some(match loc {
            Some(l) => l.to(end),
            None => Loc::of(&id).to(end),
        });
        let next_is_unit = |f: ParseStream| {
            let f = f.fork();
            (f.parse::<Token![*]>().is_ok() || f.parse::<Token![/]>().is_ok())
                && f.parse::<Ident>().is_ok_and(|i| units::is_unit_symbol(&i.to_string()))
        };
        if !next_is_unit(input) {
            break;
        }
        if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            divide = false;
        } else {
            input.parse::<Token![/]>()?;
            divide = true;
        }
    }
    Ok(Some((factor, dim, loc.expect("at least one unit"))))
}

fn gravity(input: ParseStream) -> syn::Result<GravityDecl> {
    let kwd = input.parse::<kw::gravity>()?;
    let value = signed_quantity(input)?;
    input
        .parse::<kw::along>()
        .map_err(|e| syn::Error::new(e.span(), "expected `along -z` (the direction of gravity)"))?;
    let sign = if input.peek(Token![-]) {
        input.parse::<Token![-]>()?;
        -1.0
    } else {
        if input.peek(Token![+]) {
            input.parse::<Token![+]>()?;
        }
        1.0
    };
    let axis: Ident = input.parse()?;
    let a = match axis.to_string().as_str() {
        "x" => 'x',
        "z" => 'z',
        _ => {
            return Err(syn::Error::new(
                axis.span(),
                "gravity acts along the x or the z axis of the model's plane, e.g. `along -z`",
            ));
        }
    };
    let semi: Token![;] = input
        .parse()
        .map_err(|e| syn::Error::new(e.span(), "expected `;` after the gravity statement"))?;
    Ok(GravityDecl {
        value,
        axis: a,
        sign,
        loc: Loc::at(kwd.span).to(Loc::at(semi.span)),
    })
}

fn paren_pair(input: ParseStream) -> syn::Result<(Expr, Expr)> {
    let content;
    syn::parenthesized!(content in input);
    let a = expr(&content)?;
    content.parse::<Token![,]>()?;
    let b = expr(&content)?;
    if !content.is_empty() {
        return Err(content.error("expected two components `(x, z)`"));
    }
    Ok((a, b))
}

fn body_decl(input: ParseStream) -> syn::Result<BodyDecl> {
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>()?;
    let start = Loc::of(&name);
    let (mass, inertia) = if input.peek(kw::point) {
        input.parse::<kw::point>()?;
        let c;
        syn::parenthesized!(c in input);
        let m = expr(&c)?;
        if !c.is_empty() {
            return Err(c.error("a point body takes one value: `point(mass)`"));
        }
        (m, None)
    } else if input.peek(kw::rigid) {
        input.parse::<kw::rigid>()?;
        let c;
        syn::parenthesized!(c in input);
        let m = expr(&c)?;
        c.parse::<Token![,]>()
            .map_err(|e| syn::Error::new(e.span(), "a rigid body takes `rigid(mass, inertia)`"))?;
        let i = expr(&c)?;
        if !c.is_empty() {
            return Err(c.error("a rigid body takes two values: `rigid(mass, inertia)`"));
        }
        (m, Some(i))
    } else {
        return Err(input.error("a body is `point(mass)` or `rigid(mass, inertia)`"));
    };
    let at = if input.peek(kw::at) {
        input.parse::<kw::at>()?;
        let (x, z) = paren_pair(input)?;
        let angle = if input.peek(Token![,]) || input.peek(kw::angle) {
            if input.peek(Token![,]) {
                input.parse::<Token![,]>()?;
            }
            input
                .parse::<kw::angle>()
                .map_err(|e| syn::Error::new(e.span(), "expected `angle EXPR`"))?;
            Some(expr(input)?)
        } else {
            None
        };
        Some(Placement { x, z, angle })
    } else {
        None
    };
    if !input.is_empty() {
        return Err(input.error(
            "unexpected tokens: a body is `name: point(m) at (x, z);` or `name: rigid(m, I) at (x, z), angle a;`",
        ));
    }
    let end = input.span();
    Ok(BodyDecl {
        name,
        mass,
        inertia,
        at,
        loc: start.to(Loc::at(end)),
    })
}

fn joint_decl(input: ParseStream) -> syn::Result<JointDecl> {
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>()?;
    let is_pin = if input.peek(kw::pin) {
        input.parse::<kw::pin>()?;
        true
    } else if input.peek(kw::slider) {
        input.parse::<kw::slider>()?;
        false
    } else {
        return Err(input.error("a joint is a `pin(angle)` or a `slider(length)`"));
    };
    let c;
    syn::parenthesized!(c in input);
    let coord: Ident = c.parse()?;
    let mut absolute = false;
    if c.peek(Token![,]) {
        c.parse::<Token![,]>()?;
        if !is_pin {
            return Err(c.error("a slider takes one coordinate: `slider(s)`"));
        }
        if c.peek(kw::absolute) {
            c.parse::<kw::absolute>()?;
            absolute = true;
        } else if c.peek(kw::relative) {
            c.parse::<kw::relative>()?;
        } else {
            return Err(c.error("expected `absolute` or `relative`"));
        }
    }
    if !c.is_empty() {
        return Err(c.error("expected `)`"));
    }
    input
        .parse::<kw::from>()
        .map_err(|e| syn::Error::new(e.span(), "expected `from PARENT`"))?;
    let parent: Ident = input.parse()?;
    let at = if input.peek(kw::at) {
        input.parse::<kw::at>()?;
        Some(paren_pair(input)?)
    } else {
        None
    };
    let kind = if is_pin {
        JointKind::Pin { absolute }
    } else {
        input.parse::<kw::along>().map_err(|e| {
            syn::Error::new(e.span(), "a slider needs its direction: `along (dx, dz)`")
        })?;
        JointKind::Slider {
            along: paren_pair(input)?,
        }
    };
    input
        .parse::<kw::to>()
        .map_err(|e| syn::Error::new(e.span(), "expected `to CHILD`"))?;
    let child: Ident = input.parse()?;
    let centre = if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        if input.peek(kw::centre) {
            input.parse::<kw::centre>()?;
        } else {
            input.parse::<kw::center>().map_err(|e| {
                syn::Error::new(e.span(), "expected `centre (x, z)` (the child's centre of mass)")
            })?;
        }
        Some(paren_pair(input)?)
    } else {
        None
    };
    if !input.is_empty() {
        return Err(input.error("unexpected tokens after the joint"));
    }
    let end = input.span();
    Ok(JointDecl {
        loc: Loc::of(&name).to(Loc::at(end)),
        name,
        kind,
        coord,
        parent,
        at,
        child,
        centre,
    })
}

fn element(input: ParseStream, spring: bool) -> syn::Result<ElementDecl> {
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>()?;
    let stretch = expr(input)?;
    let constant = if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        if spring {
            input.parse::<kw::stiffness>().map_err(|e| {
                syn::Error::new(e.span(), "expected `stiffness EXPR` after the stretch")
            })?;
        } else {
            input.parse::<kw::damping>().map_err(|e| {
                syn::Error::new(e.span(), "expected `damping EXPR` after the stretch")
            })?;
        }
        Some(expr(input)?)
    } else {
        None
    };
    if !input.is_empty() {
        return Err(input.error("unexpected tokens after the stretch"));
    }
    Ok(ElementDecl {
        name,
        stretch,
        constant,
    })
}

/// Parses an expression (used by the model statements and by tests).
pub fn expr(input: ParseStream) -> syn::Result<Expr> {
    let mut lhs = term(input)?;
    loop {
        let op = if input.peek(Token![+]) {
            BinOp::Add
        } else if input.peek(Token![-]) {
            BinOp::Sub
        } else {
            break;
        };
        let sp = input.span();
        if op == BinOp::Add {
            input.parse::<Token![+]>()?;
        } else {
            input.parse::<Token![-]>()?;
        }
        let rhs = term(input)?;
        let _ = sp;
        let loc = lhs.loc().to(rhs.loc());
        lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs), loc);
    }
    Ok(lhs)
}

fn term(input: ParseStream) -> syn::Result<Expr> {
    let mut lhs = unary(input)?;
    loop {
        let op = if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            BinOp::Mul
        } else if input.peek(Token![/]) {
            input.parse::<Token![/]>()?;
            BinOp::Div
        } else {
            break;
        };
        let rhs = unary(input)?;
        let loc = lhs.loc().to(rhs.loc());
        lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs), loc);
    }
    Ok(lhs)
}

fn unary(input: ParseStream) -> syn::Result<Expr> {
    if input.peek(Token![-]) {
        let m: Token![-] = input.parse()?;
        let e = unary(input)?;
        let loc = Loc::at(m.span).to(e.loc());
        return Ok(Expr::Neg(Box::new(e), loc));
    }
    power(input)
}

fn power(input: ParseStream) -> syn::Result<Expr> {
    let base = atom(input)?;
    if input.peek(Token![^]) {
        input.parse::<Token![^]>()?;
        let neg = input.peek(Token![-]);
        if neg {
            input.parse::<Token![-]>()?;
        }
        let e: LitInt = input
            .parse()
            .map_err(|e| syn::Error::new(e.span(), "an exponent is a whole number, e.g. `x^2`"))?;
        let n: i32 = e.base10_parse()?;
        let n = if neg { -n } else { n };
        let loc = base.loc().to(Loc::at(e.span()));
        return Ok(Expr::Pow(Box::new(base), n, loc));
    }
    Ok(base)
}

fn atom(input: ParseStream) -> syn::Result<Expr> {
    if input.peek(LitFloat) || input.peek(LitInt) {
        let (v, loc) = number(input)?;
        return Ok(match unit(input)? {
            Some((factor, dim, uloc)) => Expr::Quantity(Quantity {
                si: v * factor,
                dim,
                loc: loc.to(uloc),
            }),
            None => Expr::Number(v, loc),
        });
    }
    if input.peek(syn::token::Paren) {
        let c;
        syn::parenthesized!(c in input);
        let e = expr(&c)?;
        if !c.is_empty() {
            return Err(c.error("expected `)`"));
        }
        return Ok(e);
    }
    if input.peek(Ident) {
        let id: Ident = input.parse()?;
        if input.peek(syn::token::Paren) {
            let c;
            let paren = syn::parenthesized!(c in input);
            let mut args = Vec::new();
            while !c.is_empty() {
                args.push(expr(&c)?);
                if c.is_empty() {
                    break;
                }
                c.parse::<Token![,]>()?;
            }
            let loc = Loc::of(&id).to(Loc::at(paren.span.close()));
            return Ok(Expr::Call(id, args, loc));
        }
        if input.peek(Token![.]) {
            input.parse::<Token![.]>()?;
            let field: Ident = input
                .parse()
                .map_err(|e| syn::Error::new(e.span(), "expected `x`, `z` or `angle` after `.`"))?;
            return Ok(Expr::Field(id, field));
        }
        return Ok(Expr::Name(id));
    }
    Err(input.error("expected an expression: a number, a name, `body.z`, `sin(...)` or `( ... )`"))
}
