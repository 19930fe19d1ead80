//! Diagnostics: the one home of the compiler's error messages.
//!
//! Every stage pushes what it finds into a [`Diagnostics`] collector (in the manner of
//! serde_derive's `Ctxt`) and goes on, so that one build shows every mistake. A mistake is a
//! [`Problem`]: a source range and the message the compiler shows. A pipeline's problems leave
//! it once, either as one `syn::Error` ([`to_syn_error`]: each problem keeps its own span) or,
//! for a model read from text, as [`TextError`]s with line and column ([`to_text_errors`]).

use crate::ast::Loc;
use crate::checks;
use crate::model::Model;
use proc_macro2::{Span, TokenStream};
use std::collections::HashMap;

/// A mistake in a model: where, and the message (with its help line) the compiler shows.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The culprit's source range.
    pub loc: Loc,
    /// The message, help included.
    pub message: String,
}

impl Problem {
    /// A problem with an optional help line.
    pub fn new(loc: Loc, message: impl AsRef<str>, help: Option<&str>) -> Problem {
        let message = match help {
            Some(h) => format!("{}\n\n= help: {h}", message.as_ref()),
            None => message.as_ref().to_string(),
        };
        Problem { loc, message }
    }

    /// The problems a `syn::Error` holds (a parse error may hold several), each with the
    /// range the error spans.
    pub fn from_syn(error: syn::Error) -> Vec<Problem> {
        error
            .into_iter()
            .map(|e| Problem {
                loc: range_of(&e),
                message: e.to_string(),
            })
            .collect()
    }

    /// A key telling two reports of the same mistake apart from different mistakes.
    pub fn key(&self) -> String {
        format!("{:?}|{:?}|{}", self.loc.start, self.loc.end, self.message)
    }
}

/// The first and last span of a single `syn::Error`. syn keeps them private but prints them:
/// its `compile_error!` invocation carries the first span on its leading tokens and the last
/// on its braces, so that `syn::Error::new_spanned(range_of(&e), ..)` spans what `e` spans.
fn range_of(e: &syn::Error) -> Loc {
    let tokens: Vec<proc_macro2::TokenTree> = e.to_compile_error().into_iter().collect();
    match (tokens.first(), tokens.last()) {
        (Some(first), Some(last)) => Loc {
            start: first.span(),
            end: last.span(),
        },
        _ => Loc::at(e.span()),
    }
}

/// The collector every stage pushes its problems into.
#[derive(Debug, Default)]
#[must_use = "problems collected must be reported"]
pub struct Diagnostics {
    problems: Vec<Problem>,
}

impl Diagnostics {
    /// An empty collector.
    pub fn new() -> Diagnostics {
        Diagnostics::default()
    }

    /// Reports a problem at `loc`, with an optional help line.
    pub fn error(&mut self, loc: Loc, message: impl AsRef<str>, help: Option<&str>) {
        self.problems.push(Problem::new(loc, message, help));
    }

    /// Reports a problem already built.
    pub fn push(&mut self, problem: Problem) {
        self.problems.push(problem);
    }

    /// Reports a syntax error (every message it holds).
    pub fn syntax(&mut self, error: syn::Error) {
        self.problems.extend(Problem::from_syn(error));
    }

    /// The value of a parse, or `None` after reporting its error.
    pub fn take<T>(&mut self, result: syn::Result<T>) -> Option<T> {
        result.map_err(|e| self.syntax(e)).ok()
    }

    /// Reports every problem another collector holds, after this one's.
    pub fn extend(&mut self, other: Diagnostics) {
        self.problems.extend(other.problems);
    }

    /// Whether nothing was reported.
    pub fn is_empty(&self) -> bool {
        self.problems.is_empty()
    }

    /// How many problems were reported (a stage compares it before and after its work).
    pub fn len(&self) -> usize {
        self.problems.len()
    }

    /// `Ok(())` if nothing was reported, else every problem, in the order found.
    pub fn check(self) -> Result<(), Vec<Problem>> {
        if self.problems.is_empty() {
            Ok(())
        } else {
            Err(self.problems)
        }
    }

    /// Every problem reported, in the order found.
    pub fn into_problems(self) -> Vec<Problem> {
        self.problems
    }
}

/// A problem the checks found in a linearized model, spanning its culprit.
pub fn from_check(model: &Model, d: checks::Diagnostic) -> Problem {
    let loc = match d.culprit {
        checks::Culprit::Model => model.loc,
        checks::Culprit::Coordinate(i) => model.coords[i].id.loc,
        checks::Culprit::Kinematics(i) => model.motion_locs[i],
        checks::Culprit::Spring(i) => model.springs[i].id.loc,
        checks::Culprit::Parameter(i) => model.params[i].id.loc,
    };
    Problem::new(loc, &d.message, d.help.as_deref())
}

/// The problems of a family's variants, each mistake once: one found in several variants
/// is reported once, and one found in some variants only says which.
#[derive(Debug, Default)]
pub struct VariantProblems {
    /// Each mistake's key, in the order first found.
    order: Vec<String>,
    /// Each mistake, with the variants (combination indices) it shows in.
    found: HashMap<String, (Problem, Vec<usize>)>,
}

impl VariantProblems {
    /// Records the problems of variant `variant`.
    pub fn record(&mut self, variant: usize, problems: Diagnostics) {
        for p in problems.into_problems() {
            let k = p.key();
            match self.found.get_mut(&k) {
                Some((_, vs)) => {
                    if !vs.contains(&variant) {
                        vs.push(variant);
                    }
                }
                None => {
                    self.order.push(k.clone());
                    self.found.insert(k, (p, vec![variant]));
                }
            }
        }
    }

    /// `Ok(())` if no variant had a problem; else each problem, with a note naming the
    /// variants it shows in (`label` names one) unless it shows in all `variants`.
    pub fn finish(
        mut self,
        variants: usize,
        label: impl Fn(usize) -> String,
    ) -> Result<(), Vec<Problem>> {
        if self.order.is_empty() {
            return Ok(());
        }
        let problems = self
            .order
            .iter()
            .map(|k| {
                let (mut p, vs) = self.found.remove(k).expect("recorded");
                if vs.len() < variants {
                    let which = vs.iter().map(|&v| label(v)).collect::<Vec<_>>().join(", ");
                    p.message = format!("{}\n\n= note: in variant {which}", p.message);
                }
                p
            })
            .collect();
        Err(problems)
    }
}

/// All problems as one compiler error (each keeps its own span).
pub fn to_syn_error(problems: &[Problem]) -> syn::Error {
    let mut errors = problems
        .iter()
        .map(|p| syn::Error::new_spanned(p.loc, &p.message));
    let mut all = errors
        .next()
        .unwrap_or_else(|| syn::Error::new(Span::call_site(), "invalid model"));
    for e in errors {
        all.combine(e);
    }
    all
}

/// The problems' compile errors, all spanning one place (a model file's path, whose own
/// positions are written into each message).
pub fn to_compile_error_at(span: Span, messages: impl IntoIterator<Item = String>) -> TokenStream {
    let problems: Vec<Problem> = messages
        .into_iter()
        .map(|m| Problem::new(Loc::at(span), m, None))
        .collect();
    if problems.is_empty() {
        return TokenStream::new();
    }
    to_syn_error(&problems).to_compile_error()
}

/// A mistake in a model read from text, with its position.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TextError {
    /// Line, counting from 1.
    pub line: usize,
    /// Column, counting from 1.
    pub column: usize,
    /// The message.
    pub message: String,
}

impl TextError {
    /// A mistake at the start of `span`.
    pub fn at(span: Span, message: String) -> TextError {
        let s = span.start();
        TextError {
            line: s.line,
            column: s.column + 1,
            message,
        }
    }
}

/// The problems of a model read from text: each once, in source order, with its line and
/// column (a mistake in a guard is found once per variant that reads it).
pub fn to_text_errors(problems: Vec<Problem>) -> Vec<TextError> {
    let mut seen = std::collections::HashSet::new();
    let mut v: Vec<TextError> = problems
        .into_iter()
        .map(|p| TextError::at(p.loc.start, p.message))
        .filter(|e| seen.insert(e.clone()))
        .collect();
    v.sort_by_key(|e| (e.line, e.column));
    v
}
