//! Items: the model's declaration, its attributes, its sections and each section's
//! statements (parameters, coordinates, bodies, joints, springs, dampers, outputs,
//! options, variants, gravity).

use super::expressions::expr;
use super::quantities::signed_quantity;
use super::recovery::stmts;
use crate::ast::*;
use crate::diagnostics::Diagnostics;
use crate::units;
use proc_macro2::{TokenStream, TokenTree};
use syn::parse::ParseStream;
use syn::{Ident, Token};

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
    syn::custom_keyword!(settle);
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
    syn::custom_keyword!(quadratic);
    syn::custom_keyword!(cubic);
    syn::custom_keyword!(gap);
    syn::custom_keyword!(contact);
    syn::custom_keyword!(options);
    syn::custom_keyword!(outputs);
    syn::custom_keyword!(variants);
}

/// Refuses `text` if it holds a control character other than a tab: a name or a
/// description reaches exports (a MATLAB script, CSV, a model file written back) where a
/// newline or an escape would break them or smuggle a line in.
fn refuse_control(text: &str, span: proc_macro2::Span, what: &str) -> syn::Result<()> {
    match text.chars().find(|c| c.is_control() && *c != '\t') {
        Some(c) => Err(syn::Error::new(
            span,
            format!(
                "{what} may not contain control characters (found U+{:04X})",
                c as u32
            ),
        )),
        None => Ok(()),
    }
}

/// The doc text and `#[name = "..."]` of a model or variant.
fn doc_and_name(attrs: &[syn::Attribute]) -> syn::Result<(String, Option<(String, Loc)>)> {
    let mut doc = Vec::new();
    let mut public_name = None;
    for a in attrs {
        if a.path().is_ident("doc") {
            if let syn::Meta::NameValue(nv) = &a.meta
                && let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) = &nv.value
            {
                let line = s.value().trim().to_string();
                refuse_control(&line, s.span(), "a doc comment")?;
                doc.push(line);
            }
        } else if a.path().is_ident("name") {
            let nv = a.meta.require_name_value()?;
            match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => {
                    refuse_control(&s.value(), s.span(), "a model's name")?;
                    public_name = Some((s.value(), Loc::at(s.span())));
                }
                other => {
                    return Err(syn::Error::new_spanned(
                        other,
                        "the name is a string, e.g. #[name = \"seated-9dof\"]",
                    ));
                }
            }
        } else {
            return Err(syn::Error::new_spanned(
                a,
                "unknown attribute: a model or variant takes doc comments and #[name = \"...\"]",
            ));
        }
    }
    Ok((doc.join("\n"), public_name))
}

pub(super) fn model_decl(input: ParseStream, errs: &mut Diagnostics) -> syn::Result<ModelAst> {
    let attrs = input.call(syn::Attribute::parse_outer)?;
    let (doc, public_name) = errs.take(doc_and_name(&attrs)).unwrap_or_default();
    let vis: syn::Visibility = input.parse()?;
    input
        .parse::<kw::model>()
        .map_err(|e| syn::Error::new(e.span(), "expected `model Name { ... }`"))?;
    let ident: Ident = input.parse()?;
    let body;
    syn::braced!(body in input);
    if !input.is_empty() {
        errs.syntax(input.error("one model per `human_model!`; nothing may follow its `}`"));
        // Consumed, so that the parser's own "unexpected token" does not repeat the error.
        let _rest: TokenStream = input.parse()?;
    }
    let mut m = ModelAst {
        doc,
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
        operating_point_mode: None,
        allow_free_modes: false,
        options: vec![],
        variants: vec![],
        outputs: vec![],
    };
    sections(&body, &mut m, errs);
    Ok(m)
}

const SECTIONS: &str = "options, variants, parameters, gravity, coordinates, supports, bodies, joints, springs, dampers, outputs, operating_point, allow";

fn sections(input: ParseStream, m: &mut ModelAst, errs: &mut Diagnostics) {
    while !input.is_empty() {
        let r = (|| -> syn::Result<()> {
            let la = input.lookahead1();
            if la.peek(kw::parameters) {
                input.parse::<kw::parameters>()?;
                stmts(input, ';', errs, &mut m.parameters, assign)?;
            } else if la.peek(kw::operating_point) {
                input.parse::<kw::operating_point>()?;
                let settle = input.parse::<Option<kw::settle>>()?.is_some();
                m.operating_point_mode = Some(match (m.operating_point_mode, settle) {
                    (Some(PointMode::Settle), _) | (_, true) => PointMode::Settle,
                    _ => PointMode::Claim,
                });
                stmts(input, ';', errs, &mut m.operating_point, assign)?;
            } else if la.peek(kw::gravity) {
                let g = gravity(input)?;
                m.gravity.push(g);
            } else if la.peek(kw::allow) {
                input.parse::<kw::allow>()?;
                input
                    .parse::<kw::free_modes>()
                    .map_err(|e| syn::Error::new(e.span(), "expected `allow free_modes;`"))?;
                input.parse::<Token![;]>()?;
                m.allow_free_modes = true;
            } else if la.peek(kw::coordinates) {
                input.parse::<kw::coordinates>()?;
                stmts(input, ',', errs, &mut m.coordinates, coord_decl)?;
            } else if la.peek(kw::supports) {
                input.parse::<kw::supports>()?;
                stmts(input, ',', errs, &mut m.supports, lone_ident)?;
            } else if la.peek(kw::bodies) {
                input.parse::<kw::bodies>()?;
                stmts(input, ';', errs, &mut m.bodies, body_decl)?;
            } else if la.peek(kw::joints) {
                input.parse::<kw::joints>()?;
                stmts(input, ';', errs, &mut m.joints, joint_decl)?;
            } else if la.peek(kw::springs) {
                input.parse::<kw::springs>()?;
                stmts(input, ';', errs, &mut m.springs, |i: ParseStream| {
                    element(i, true)
                })?;
            } else if la.peek(kw::dampers) {
                input.parse::<kw::dampers>()?;
                stmts(input, ';', errs, &mut m.dampers, |i: ParseStream| {
                    element(i, false)
                })?;
            } else if la.peek(kw::outputs) {
                input.parse::<kw::outputs>()?;
                stmts(input, ';', errs, &mut m.outputs, output_decl)?;
            } else if la.peek(kw::options) {
                input.parse::<kw::options>()?;
                let mut v = Vec::new();
                stmts(input, ';', errs, &mut v, option_decl)?;
                for g in v {
                    m.options.push(g.item);
                }
            } else if la.peek(kw::variants) {
                input.parse::<kw::variants>()?;
                let mut v = Vec::new();
                stmts(input, ';', errs, &mut v, variant_decl)?;
                for g in v {
                    m.variants.push(g.item);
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
            errs.syntax(e);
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

fn output_decl(input: ParseStream) -> syn::Result<OutputDecl> {
    let name: Ident = input.parse()?;
    input.parse::<Token![:]>().map_err(|e| {
        syn::Error::new(
            e.span(),
            "an output is `name: EXPR;`, e.g. `head_z: head.z;`",
        )
    })?;
    let expr = expr(input)?;
    if !input.is_empty() {
        return Err(input.error("unexpected tokens after the output's expression"));
    }
    Ok(OutputDecl { name, expr })
}

fn option_decl(input: ParseStream) -> syn::Result<OptionDecl> {
    let name: Ident = input.parse()?;
    input
        .parse::<Token![:]>()
        .map_err(|e| syn::Error::new(e.span(), "an option is `name: value1 | value2`"))?;
    let mut values = vec![input.parse::<Ident>()?];
    while input.peek(Token![|]) {
        input.parse::<Token![|]>()?;
        values.push(input.parse()?);
    }
    if !input.is_empty() {
        return Err(input.error("an option is `name: value1 | value2 | ...`"));
    }
    Ok(OptionDecl { name, values })
}

fn variant_decl(input: ParseStream) -> syn::Result<VariantDecl> {
    let attrs = input.call(syn::Attribute::parse_outer)?;
    let (doc, public_name) = doc_and_name(&attrs)?;
    let ident: Ident = input.parse()?;
    let c;
    syn::parenthesized!(c in input);
    let mut choices = Vec::new();
    while !c.is_empty() {
        let o: Ident = c.parse()?;
        c.parse::<Token![=]>()
            .map_err(|e| syn::Error::new(e.span(), "a variant selects `option = value`"))?;
        let v: Ident = c.parse()?;
        choices.push((o, v));
        if c.is_empty() {
            break;
        }
        c.parse::<Token![,]>()?;
    }
    if !input.is_empty() {
        return Err(input.error("a variant is `Name(option = value, ...)`"));
    }
    Ok(VariantDecl {
        doc,
        public_name,
        ident,
        choices,
    })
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
    // `10 kN/meter`: the unit stops before a name that is not a unit; in a value nothing
    // else may follow, so that name is a misspelt part of the unit.
    let f = input.fork();
    if (f.parse::<Token![*]>().is_ok() || f.parse::<Token![/]>().is_ok())
        && let Ok(id) = f.parse::<Ident>()
    {
        return Err(syn::Error::new(
            id.span(),
            format!(
                "unknown unit `{id}` in this value's unit (known units: {})",
                units::symbol_list()
            ),
        ));
    }
    if !input.is_empty() {
        return Err(input.error(
            "a value is a number with a unit, e.g. `m4 = 10.395 kg`; nothing may follow it",
        ));
    }
    Ok(Assign { name, value })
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
    let end = match &at {
        Some(p) => p.angle.as_ref().unwrap_or(&p.z).loc(),
        None => inertia.as_ref().unwrap_or(&mass).loc(),
    };
    Ok(BodyDecl {
        name,
        mass,
        inertia,
        at,
        loc: start.to(end),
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
                syn::Error::new(
                    e.span(),
                    "expected `centre (x, z)` (the child's centre of mass)",
                )
            })?;
        }
        Some(paren_pair(input)?)
    } else {
        None
    };
    if !input.is_empty() {
        return Err(input.error("unexpected tokens after the joint"));
    }
    let end = centre.as_ref().map_or(Loc::of(&child), |(_, z)| z.loc());
    Ok(JointDecl {
        loc: Loc::of(&name).to(end),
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
    let mut constant = None;
    let mut law = LawDecl::default();
    while input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        if spring {
            spring_term(input, &mut constant, &mut law)?;
        } else {
            input.parse::<kw::damping>().map_err(|e| {
                syn::Error::new(e.span(), "expected `damping EXPR` after the stretch")
            })?;
            once(input, &mut constant, "damping")?;
        }
    }
    if !input.is_empty() {
        return Err(input.error("unexpected tokens after the stretch"));
    }
    Ok(ElementDecl {
        name,
        stretch,
        constant,
        law,
    })
}

/// One term of a spring after its stretch: `stiffness EXPR`, `quadratic EXPR`,
/// `cubic EXPR`, `gap EXPR` or `contact`, each at most once.
fn spring_term(
    input: ParseStream,
    constant: &mut Option<Expr>,
    law: &mut LawDecl,
) -> syn::Result<()> {
    if input.peek(kw::stiffness) {
        input.parse::<kw::stiffness>()?;
        once(input, constant, "stiffness")
    } else if input.peek(kw::quadratic) {
        input.parse::<kw::quadratic>()?;
        once(input, &mut law.quadratic, "quadratic")
    } else if input.peek(kw::cubic) {
        input.parse::<kw::cubic>()?;
        once(input, &mut law.cubic, "cubic")
    } else if input.peek(kw::gap) {
        input.parse::<kw::gap>()?;
        once(input, &mut law.gap, "gap")
    } else if input.peek(kw::contact) {
        let k = input.parse::<kw::contact>()?;
        if law.contact.is_some() {
            return Err(syn::Error::new(k.span, "`contact` is written twice"));
        }
        law.contact = Some(Loc::at(k.span));
        Ok(())
    } else {
        Err(input.error(
            "expected `stiffness EXPR`, `quadratic EXPR`, `cubic EXPR`, `gap EXPR` or `contact` after the stretch",
        ))
    }
}

/// The expression after a term's word, which may be written once.
fn once(input: ParseStream, slot: &mut Option<Expr>, word: &str) -> syn::Result<()> {
    let span = input.span();
    let e = expr(input)?;
    if slot.is_some() {
        return Err(syn::Error::new(span, format!("`{word}` is written twice")));
    }
    *slot = Some(e);
    Ok(())
}
