//! Quantities: numbers, and numbers with units converted to SI.

use crate::ast::*;
use crate::units::{self, Dim};
use syn::parse::ParseStream;
use syn::{Ident, LitFloat, LitInt, Token};

pub(super) fn signed_quantity(input: ParseStream) -> syn::Result<Quantity> {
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

pub(super) fn number(input: ParseStream) -> syn::Result<(f64, Loc)> {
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
pub(super) fn unit(input: ParseStream, value: f64) -> syn::Result<Option<(f64, Dim, Loc)>> {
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
