//! Expressions: sums, products, powers, calls, names and fields, with their nesting
//! bounded.

use super::quantities::{number, unit};
use crate::ast::*;
use syn::parse::ParseStream;
use syn::{Ident, LitFloat, LitInt, Token};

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
