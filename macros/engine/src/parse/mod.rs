//! The parser: tokens -> [`ModelAst`].
//!
//! Each section's body is split into statements at top-level `;` before parsing, so that a
//! mistake in one statement is reported and the others are still read: one build shows every
//! syntax error of a model, not only the first.

mod expressions;
mod items;
mod quantities;
mod recovery;

pub use expressions::{BALANCED_CHAIN, MAX_NESTING, expr};
pub use recovery::MAX_GUARDS;

use crate::ast::*;
use crate::diagnostics::Diagnostics;
use proc_macro2::{TokenStream, TokenTree};
use syn::parse::{ParseStream, Parser};

/// Parses one model declaration; every syntax error found is pushed into `cx` (a statement
/// that fails is skipped to the next, a section to the next section), and the tree is
/// returned only if there was none.
pub fn parse(tokens: TokenStream, cx: &mut Diagnostics) -> Option<ModelAst> {
    if let Err(e) = shallow_enough(&tokens) {
        cx.syntax(e);
        return None;
    }
    let mut found = Diagnostics::new();
    match Parser::parse2(
        |input: ParseStream| items::model_decl(input, &mut found),
        tokens,
    ) {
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
