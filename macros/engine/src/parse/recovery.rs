//! Recovery: a section's body split into statements (and `if` blocks) before each is
//! parsed on its own, so that a mistake in one is reported and the others are still read.

use crate::ast::*;
use crate::diagnostics::Diagnostics;
use proc_macro2::{Delimiter, TokenStream, TokenTree};
use syn::parse::{ParseStream, Parser};
use syn::{Ident, Token};

/// A braced section body: its statements (or list items), each parsed by `f`, with the
/// guards of the `if` blocks they stand in.
pub(super) fn stmts<T>(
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
