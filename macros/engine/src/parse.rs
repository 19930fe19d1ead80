//! The parser: tokens -> [`ModelAst`].
//!
//! Each section's body is split into statements at top-level `;` before parsing, so that a
//! mistake in one statement is reported and the others are still read: one build shows every
//! syntax error of a model, not only the first.

use crate::ast::*;
use crate::diagnostics::Diagnostics;
use crate::units::{self, Dim};
use proc_macro2::{Delimiter, TokenStream, TokenTree};
use syn::parse::{ParseStream, Parser};
use syn::{Ident, LitFloat, LitInt, Token};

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
    syn::custom_keyword!(options);
    syn::custom_keyword!(outputs);
    syn::custom_keyword!(variants);
}

/// Parses one model declaration; every syntax error found is pushed into `cx` (a statement
/// that fails is skipped to the next, a section to the next section), and the tree is
/// returned only if there was none.
pub fn parse(tokens: TokenStream, cx: &mut Diagnostics) -> Option<ModelAst> {
    if let Err(e) = shallow_enough(&tokens) {
        cx.syntax(e);
        return None;
    }
    let mut found = Diagnostics::new();
    match Parser::parse2(|input: ParseStream| model_decl(input, &mut found), tokens) {
        Ok(m) if found.is_empty() => Some(m),
        Ok(_) => {
            cx.extend(found);
            None
        }
        // A declaration that cannot be read at all: its first error alone.
        Err(e) => {
            cx.syntax(e);
            None
        }
    }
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

fn model_decl(input: ParseStream, errs: &mut Diagnostics) -> syn::Result<ModelAst> {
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

/// A braced section body: its statements (or list items), each parsed by `f`, with the
/// guards of the `if` blocks they stand in.
fn stmts<T>(
    input: ParseStream,
    sep: char,
    errs: &mut Diagnostics,
    out: &mut Vec<Guarded<T>>,
    f: impl Fn(ParseStream) -> syn::Result<T> + Copy,
) -> syn::Result<()> {
    let group: proc_macro2::Group = input
        .parse()
        .map_err(|e| syn::Error::new(e.span(), "expected `{ ... }` after the section's name"))?;
    if group.delimiter() != Delimiter::Brace {
        return Err(syn::Error::new(
            group.span(),
            "a section's body is written in braces `{ ... }`",
        ));
    }
    guarded_stmts(group.stream(), sep, &[], errs, out, f);
    Ok(())
}

enum Else {
    Block(TokenStream),
    If(TokenStream),
}

struct IfStmt {
    guard: Guard,
    then: TokenStream,
    els: Option<Else>,
}

fn if_stmt(input: ParseStream) -> syn::Result<IfStmt> {
    input.parse::<Token![if]>()?;
    let option: Ident = input
        .parse()
        .map_err(|e| syn::Error::new(e.span(), "expected `if OPTION == VALUE { ... }`"))?;
    let equal = if input.peek(Token![==]) {
        input.parse::<Token![==]>()?;
        true
    } else if input.peek(Token![!=]) {
        input.parse::<Token![!=]>()?;
        false
    } else {
        return Err(input.error("expected `==` or `!=`: a condition is `if OPTION == VALUE`"));
    };
    let value: Ident = input.parse()?;
    let body: proc_macro2::Group = input.parse()?;
    if body.delimiter() != Delimiter::Brace {
        return Err(syn::Error::new(
            body.span(),
            "expected `{ ... }` after the condition",
        ));
    }
    let els = if input.peek(Token![else]) {
        input.parse::<Token![else]>()?;
        if input.peek(Token![if]) {
            Some(Else::If(input.parse()?))
        } else {
            let g: proc_macro2::Group = input.parse()?;
            if g.delimiter() != Delimiter::Brace {
                return Err(syn::Error::new(g.span(), "expected `{ ... }` after `else`"));
            }
            Some(Else::Block(g.stream()))
        }
    } else {
        None
    };
    if !input.is_empty() {
        return Err(input.error("unexpected tokens after the `if` block"));
    }
    Ok(IfStmt {
        guard: Guard {
            option,
            value,
            equal,
        },
        then: body.stream(),
        els,
    })
}

/// How many conditions an item may stand under: `if` blocks nested in one another, each
/// `else if` of a chain counting one more.
pub const MAX_GUARDS: usize = 32;

fn guarded_stmts<T>(
    ts: TokenStream,
    sep: char,
    when: &[Guard],
    errs: &mut Diagnostics,
    out: &mut Vec<Guarded<T>>,
    f: impl Fn(ParseStream) -> syn::Result<T> + Copy,
) {
    for s in split(ts, sep, errs) {
        let starts_with_if =
            matches!(s.clone().into_iter().next(), Some(TokenTree::Ident(i)) if i == "if");
        if starts_with_if {
            if when.len() >= MAX_GUARDS {
                let span = s.into_iter().next().map(|t| t.span());
                errs.syntax(syn::Error::new(
                    span.unwrap_or_else(proc_macro2::Span::call_site),
                    format!(
                        "`if` blocks nest more than {MAX_GUARDS} conditions deep (each \
                         `else if` adds one): write fewer, or split the model into variants"
                    ),
                ));
                continue;
            }
            let Some(st) = errs.take(Parser::parse2(if_stmt, s)) else {
                continue;
            };
            let mut w = when.to_vec();
            w.push(st.guard.clone());
            guarded_stmts(st.then, sep, &w, errs, out, f);
            if let Some(e) = st.els {
                let mut w = when.to_vec();
                w.push(Guard {
                    equal: !st.guard.equal,
                    ..st.guard
                });
                match e {
                    Else::Block(ts) | Else::If(ts) => guarded_stmts(ts, sep, &w, errs, out, f),
                }
            }
        } else if let Some(item) = errs.take(Parser::parse2(f, s)) {
            out.push(Guarded {
                when: when.to_vec(),
                item,
            });
        }
    }
}

/// Splits tokens into statements at top-level `sep` (and `;`). An `if` block ends its
/// statement at its closing brace, unless `else` follows.
fn split(ts: TokenStream, sep: char, errs: &mut Diagnostics) -> Vec<TokenStream> {
    let tts: Vec<TokenTree> = ts.into_iter().collect();
    let mut out = Vec::new();
    let mut cur: Vec<TokenTree> = Vec::new();
    for (i, tt) in tts.iter().enumerate() {
        let is_sep = matches!(tt, TokenTree::Punct(p) if p.as_char() == sep || p.as_char() == ';');
        if is_sep {
            if !cur.is_empty() {
                out.push(cur.drain(..).collect());
            }
            continue;
        }
        cur.push(tt.clone());
        let in_if = matches!(cur.first(), Some(TokenTree::Ident(id)) if id == "if");
        let is_block = matches!(tt, TokenTree::Group(g) if g.delimiter() == Delimiter::Brace);
        let else_follows = matches!(tts.get(i + 1), Some(TokenTree::Ident(id)) if id == "else");
        if in_if && is_block && !else_follows {
            out.push(cur.drain(..).collect());
        }
    }
    if !cur.is_empty() {
        if sep == ';' {
            let span = cur.last().map(|t| t.span());
            errs.syntax(syn::Error::new(
                span.unwrap_or_else(proc_macro2::Span::call_site),
                "expected `;` at the end of this statement",
            ));
        }
        out.push(cur.into_iter().collect());
    }
    out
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

fn signed_quantity(input: ParseStream) -> syn::Result<Quantity> {
    let neg = input.peek(Token![-]);
    let start = input.span();
    if neg {
        input.parse::<Token![-]>()?;
    }
    let (v, loc) = number(input)?;
    let Some((factor, dim, uloc)) = unit(input, if neg { -v } else { v })? else {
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
            return Err(syn::Error::new(
                l.span(),
                "write the number without a type suffix",
            ));
        }
        let v: f64 = l.base10_parse()?;
        if !v.is_finite() {
            return Err(syn::Error::new(
                l.span(),
                "this number is too large to be finite",
            ));
        }
        Ok((v, Loc::at(l.span())))
    } else if input.peek(LitInt) {
        let l: LitInt = input.parse()?;
        if !l.suffix().is_empty() {
            return Err(syn::Error::new(
                l.span(),
                "write the number without a type suffix",
            ));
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

/// A unit after the number `value`: `kN/m`, `kg*m^2`, `m/s^2`. `None` if no unit symbol
/// follows.
fn unit(input: ParseStream, value: f64) -> syn::Result<Option<(f64, Dim, Loc)>> {
    if input.peek(Token![%]) {
        let p: Token![%] = input.parse()?;
        return Ok(Some((
            units::PERCENT.factor,
            units::PERCENT.dim,
            Loc::at(p.span),
        )));
    }
    // A name right after a number is never valid (there is no implicit product): it is a
    // misspelt unit, or a missing `*`.
    if let Ok(id) = input.fork().parse::<Ident>()
        && !units::is_unit_symbol(&id.to_string())
    {
        if id == "g" {
            return Err(syn::Error::new(
                id.span(),
                format!(
                    "there is no gram unit: write {} kg",
                    units::grams_in_kg(value)
                ),
            ));
        }
        return Err(syn::Error::new(
            id.span(),
            format!(
                "unknown unit `{id}` (known units: {}); to multiply a number by `{id}`, write `* {id}`",
                units::symbol_list()
            ),
        ));
    }
    let first_is_unit = input
        .fork()
        .parse::<Ident>()
        .is_ok_and(|i| units::is_unit_symbol(&i.to_string()));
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
                format!(
                    "unknown unit `{id}` (known units: {})",
                    units::symbol_list()
                ),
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
        dim = dim.times(sym.dim.powi(pow));
        loc = Some(match loc {
            Some(l) => l.to(end),
            None => Loc::of(&id).to(end),
        });
        let next_is_unit = |f: ParseStream| {
            let f = f.fork();
            (f.parse::<Token![*]>().is_ok() || f.parse::<Token![/]>().is_ok())
                && f.parse::<Ident>()
                    .is_ok_and(|i| units::is_unit_symbol(&i.to_string()))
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

/// How deep brackets of any kind may nest in a model's text. syn reads groups recursively,
/// so deeper text is refused before it is handed to syn (by a walk with its own stack).
pub const MAX_BRACKETS: usize = 128;

/// Refuses tokens whose brackets nest deeper than [`MAX_BRACKETS`], at the first group
/// past the limit.
fn shallow_enough(tokens: &TokenStream) -> syn::Result<()> {
    let mut stack = vec![tokens.clone().into_iter()];
    while let Some(top) = stack.last_mut() {
        match top.next() {
            Some(TokenTree::Group(g)) => {
                if stack.len() > MAX_BRACKETS {
                    return Err(syn::Error::new(
                        g.span_open(),
                        format!(
                            "brackets nest more than {MAX_BRACKETS} deep here (parentheses, \
                             braces and square brackets together)"
                        ),
                    ));
                }
                stack.push(g.stream().into_iter());
            }
            Some(_) => {}
            None => {
                stack.pop();
            }
        }
    }
    Ok(())
}

/// How deep an expression may nest: parentheses, function calls and unary minus signs,
/// each one level. Deeper text is refused at the token where it passes the limit (the
/// parser recurses once per level, and so does everything that walks the expression).
pub const MAX_NESTING: usize = 64;

/// A chain of more than this many `+`/`-` (or `*`/`/`) operators is built as a balanced
/// tree, so that a long flat sum nests only logarithmically deep.
pub const BALANCED_CHAIN: usize = 16;

thread_local! {
    static NESTING: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// One level of nesting, given back when dropped.
struct Nested;

impl Nested {
    fn enter(input: ParseStream) -> syn::Result<Nested> {
        let depth = NESTING.with(|d| {
            d.set(d.get() + 1);
            d.get()
        });
        let level = Nested;
        if depth > MAX_NESTING {
            return Err(input.error(format!(
                "this expression nests more than {MAX_NESTING} levels deep (parentheses, \
                 function calls and minus signs): write it in steps, e.g. through parameters"
            )));
        }
        Ok(level)
    }
}

impl Drop for Nested {
    fn drop(&mut self) {
        NESTING.with(|d| d.set(d.get() - 1));
    }
}

/// Parses an expression (used by the model statements and by tests).
pub fn expr(input: ParseStream) -> syn::Result<Expr> {
    let _level = Nested::enter(input)?;
    chain(input, term, |i| {
        if i.peek(Token![+]) {
            i.parse::<Token![+]>()?;
            Ok(Some(BinOp::Add))
        } else if i.peek(Token![-]) {
            i.parse::<Token![-]>()?;
            Ok(Some(BinOp::Sub))
        } else {
            Ok(None)
        }
    })
}

fn term(input: ParseStream) -> syn::Result<Expr> {
    chain(input, unary, |i| {
        if i.peek(Token![*]) {
            i.parse::<Token![*]>()?;
            Ok(Some(BinOp::Mul))
        } else if i.peek(Token![/]) {
            i.parse::<Token![/]>()?;
            Ok(Some(BinOp::Div))
        } else {
            Ok(None)
        }
    })
}

/// `operand (op operand)*`, left to right; a long chain as a balanced tree.
fn chain(
    input: ParseStream,
    operand: fn(ParseStream) -> syn::Result<Expr>,
    op: fn(ParseStream) -> syn::Result<Option<BinOp>>,
) -> syn::Result<Expr> {
    let first = operand(input)?;
    let mut rest: Vec<(BinOp, Expr)> = Vec::new();
    while let Some(o) = op(input)? {
        rest.push((o, operand(input)?));
    }
    if rest.len() <= BALANCED_CHAIN {
        let mut lhs = first;
        for (o, rhs) in rest {
            let loc = lhs.loc().to(rhs.loc());
            lhs = Expr::Binary(o, Box::new(lhs), Box::new(rhs), loc);
        }
        return Ok(lhs);
    }
    let mut items = vec![(None, first)];
    items.extend(rest.into_iter().map(|(o, e)| (Some(o), e)));
    Ok(balanced(items))
}

/// `x0 op1 x1 op2 x2 ...` (left to right, `items[0]` without an operator) as a balanced
/// tree: `A op B`, with B's operators flipped where its first is a subtraction or a
/// division, since `a - (b + c) = a - b - c` and `a / (b * c) = a / b / c`.
fn balanced(mut items: Vec<(Option<BinOp>, Expr)>) -> Expr {
    if items.len() == 1 {
        return items.pop().expect("one item").1;
    }
    let right = items.split_off(items.len() / 2);
    let left = balanced(items);
    let mut right = right;
    let op = right[0].0.take().expect("an operator");
    let flip = matches!(op, BinOp::Sub | BinOp::Div);
    if flip {
        for (o, _) in right.iter_mut().skip(1) {
            *o = o.map(|o| match o {
                BinOp::Add => BinOp::Sub,
                BinOp::Sub => BinOp::Add,
                BinOp::Mul => BinOp::Div,
                BinOp::Div => BinOp::Mul,
            });
        }
    }
    let right = balanced(right);
    let loc = left.loc().to(right.loc());
    Expr::Binary(op, Box::new(left), Box::new(right), loc)
}

fn unary(input: ParseStream) -> syn::Result<Expr> {
    if input.peek(Token![-]) {
        let _level = Nested::enter(input)?;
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
        return Ok(match unit(input, v)? {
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
