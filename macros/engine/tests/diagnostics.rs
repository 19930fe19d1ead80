//! The diagnostics' conversions: a syntax error becomes problems spanning what it spanned,
//! problems become one `syn::Error` and back unchanged, and text errors come once each, in
//! source order, with 1-based columns.

use humanvib_engine::ast::Loc;
use humanvib_engine::diagnostics::{Problem, to_syn_error, to_text_errors};
use proc_macro2::{Span, TokenStream};

/// (line, column) of the start and of the end of a range.
fn ends(loc: Loc) -> ((usize, usize), (usize, usize)) {
    let (s, e) = (loc.start.start(), loc.end.end());
    ((s.line, s.column), (e.line, e.column))
}

#[test]
fn a_syntax_error_keeps_its_range_and_message() {
    let tokens: TokenStream = "first second\nthird fourth fifth".parse().expect("tokens");
    let tts: Vec<_> = tokens.clone().into_iter().collect();
    let mut e = syn::Error::new_spanned(tts[..2].iter().cloned().collect::<TokenStream>(), "one");
    e.combine(syn::Error::new(tts[3].span(), "two"));
    let ps = Problem::from_syn(e);
    assert_eq!(ps.len(), 2);
    assert_eq!(ps[0].message, "one");
    assert_eq!(ends(ps[0].loc), ((1, 0), (1, 12)));
    assert_eq!(ps[1].message, "two");
    assert_eq!(ends(ps[1].loc), ((2, 6), (2, 12)));
    // Through one `syn::Error` and back: the same ranges and messages.
    let again = Problem::from_syn(to_syn_error(&ps));
    let key = |p: &Problem| (ends(p.loc), p.message.clone());
    assert_eq!(
        again.iter().map(key).collect::<Vec<_>>(),
        ps.iter().map(key).collect::<Vec<_>>()
    );
}

#[test]
fn text_errors_come_once_each_in_source_order() {
    let tokens: Vec<_> = "a b\nc"
        .parse::<TokenStream>()
        .expect("tokens")
        .into_iter()
        .collect();
    let at = |i: usize, m: &str| Problem::new(Loc::at(tokens[i].span()), m, None);
    let errors = to_text_errors(vec![at(2, "late"), at(1, "b"), at(2, "late"), at(0, "a")]);
    let got: Vec<(usize, usize, &str)> = errors
        .iter()
        .map(|e| (e.line, e.column, e.message.as_str()))
        .collect();
    assert_eq!(got, [(1, 1, "a"), (1, 3, "b"), (2, 1, "late")]);
}

#[test]
fn a_help_line_follows_the_message() {
    let p = Problem::new(Loc::at(Span::call_site()), "what", Some("how"));
    assert_eq!(p.message, "what\n\n= help: how");
}
