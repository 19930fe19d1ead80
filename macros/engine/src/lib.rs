//! The model compiler behind `human_model!`.
//!
//! An ordinary library, so that every stage is tested on its own and can run at run time too
//! (model files). [`pipeline`] runs the stages in order, each pushing what it finds into one
//! [`diagnostics::Diagnostics`] collector:
//!
//! 1. [`parse`]: tokens -> syntax tree ([`ast`], units in SI by [`units`]);
//! 2. [`family`]: the options, and for each combination of their values the variant's items;
//! 3. [`resolve`]: names, units, kinematics -> [`model::Model`], its energies one expression
//!    graph ([`tape`]);
//! 4. [`linearize`](mod@linearize): dual-number Hessians at the operating point;
//! 5. [`checks`]: what makes a model wrong (mass not positive definite, no equilibrium, ...);
//! 6. [`specialize`]: the mass and stiffness as straight-line code over the parameters;
//!    [`motion_code`]: the nonlinear equations of motion as a derived graph;
//!    [`sensitivity_code`]: every second derivative the matrices are made of, as a graph
//!    over the parameters and coordinates (for exact sensitivities at run time);
//! 7. [`emit`]: the Rust items, printed from what the stages above computed.
//!
//! [`symbolic`] reads the same graphs back as formulas (T, V, D, M, K, C, or M(q) and f) for
//! `humanvib equations`.
//!
//! [`expand`] is the macro (the pipeline, then emit); [`compile_text`] reads a model file
//! (the pipeline up to the checks, errors with line and column).

pub mod ast;
pub mod degree;
pub use humanvib_core::checks;
pub mod describe;
pub use humanvib_core::description;
pub mod diagnostics;
pub mod emit;
pub mod eval;
pub mod family;
mod jet;
pub mod linearize;
pub mod model;
pub mod motion_code;
pub mod parse;
pub mod resolve;
pub mod sensitivity_code;
pub mod specialize;
pub mod symbolic;
pub mod tape;
pub mod units;

pub use diagnostics::TextError;
pub use eval::State;
pub use linearize::{
    Energies, Layout, Linearization, MassStiffnessLinearization, MassStiffnessParts,
    assemble_mass_stiffness, linearize,
};
pub use model::CoordinateKind;

extern crate proc_macro;

use diagnostics::{Diagnostics, Problem, VariantProblems};
use motion_code::MotionCode;
use proc_macro2::TokenStream;
use specialize::MassStiffnessCode;

/// A model that passed every check: its resolved form, its linearization, and (when the
/// pipeline was asked for code) its specialized mass-and-stiffness code.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The resolved model.
    pub model: model::Model,
    /// Its matrices at the operating point.
    pub linearization: Linearization,
    /// Visibility of the generated items.
    pub vis: syn::Visibility,
    /// M and K over the parameters alone ([`specialize`]): `None` for a model too large to
    /// specialize, or when the pipeline stopped at the checks ([`Goal::Check`]). Emitted
    /// code without it falls back to the full linearization.
    pub mass_stiffness: Option<MassStiffnessCode>,
    /// The equations of motion as a derived graph ([`motion_code`]): `None` for a model too
    /// large, or when the pipeline stopped at the checks. Emitted code without it evaluates
    /// them with dual numbers.
    pub motion: Option<MotionCode>,
    /// Its bodies, springs, dampers and supports, for drawing it.
    pub description: description::Description,
}

/// Every variant of a declaration (one, for a declaration without options).
#[derive(Clone, Debug)]
pub struct Family {
    /// The declaration's type name.
    pub ident: syn::Ident,
    /// Its doc text.
    pub doc: String,
    /// Visibility.
    pub vis: syn::Visibility,
    /// Whether it declares options (then it is a family of variant types).
    pub has_options: bool,
    /// The variants, each its own type.
    pub members: Vec<Compiled>,
    /// The declaration as text (its tokens printed), which compiles at run time to the same
    /// models: what `humanvib::model_file::of_model` reads back to fit or differentiate a
    /// `human_model!` model by its parameters. Empty unless the pipeline ran for
    /// [`Goal::Emit`].
    pub source: String,
}

/// How far the pipeline goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Goal {
    /// Up to the checks: what a model read at run time needs.
    Check,
    /// Also specialize: what the macro emits.
    Emit,
}

/// The stages, in order, for one declaration: parse, options, then for every combination of
/// the options resolve, linearize, check (and specialize, for [`Goal::Emit`]). Every problem
/// of every variant is returned at once, each spanning its culprit; one that shows in some
/// variants only says which.
pub fn pipeline(tokens: TokenStream, goal: Goal) -> Result<Family, Vec<Problem>> {
    // Printed only once parsed (printing recurses into groups, which the parser first checks
    // are not nested too deep), and only for the macro, whose output keeps it.
    let tokens_kept = (goal == Goal::Emit).then(|| tokens.clone());
    let mut cx = Diagnostics::new();
    let ast = parse::parse(tokens, &mut cx);
    let combos = ast
        .as_ref()
        .and_then(|ast| family::combinations(ast, &mut cx));
    cx.check()?;
    let source = tokens_kept.map(|t| t.to_string()).unwrap_or_default();
    let (ast, combos) = (ast.expect("parsed"), combos.expect("options checked"));
    let mut members: Vec<(usize, Compiled)> = Vec::new();
    let mut found = VariantProblems::default();
    for (ci, c) in combos.iter().enumerate() {
        let mut cx = Diagnostics::new();
        let selected = family::select(&ast, &c.choices);
        let Some(mut model) = resolve::resolve(&selected, &mut cx) else {
            found.record(ci, cx);
            continue;
        };
        if let Some(p) = too_large(&model) {
            cx.push(p);
            found.record(ci, cx);
            continue;
        }
        if let Err(d) = settle(&mut model) {
            cx.push(diagnostics::from_check(&model, d));
            found.record(ci, cx);
            continue;
        }
        let energies = linearize::TapeEnergies::new(&model);
        let lin = linearize(&energies, &energies.layout());
        check(&model, &lin, &mut cx);
        if !cx.is_empty() {
            found.record(ci, cx);
            continue;
        }
        let (mass_stiffness, motion) = match goal {
            Goal::Check => (None, None),
            Goal::Emit => (
                specialize::mass_stiffness_code(&model),
                motion_code::motion_code(&model),
            ),
        };
        let description = describe::describe(&selected, &model);
        for (ty, public, desc, rank) in &c.names {
            let mut m = model.clone();
            m.type_name = ty.to_string();
            m.name = public.clone();
            m.description = desc.clone();
            let compiled = Compiled {
                model: m,
                linearization: lin.clone(),
                vis: ast.vis.clone(),
                mass_stiffness: mass_stiffness.clone(),
                motion: motion.clone(),
                description: description.clone(),
            };
            members.push((*rank, compiled));
        }
    }
    found.finish(combos.len(), |ci| combos[ci].label())?;
    members.sort_by_key(|(rank, _)| *rank);
    Ok(Family {
        ident: ast.ident.clone(),
        doc: ast.doc.clone(),
        vis: ast.vis.clone(),
        has_options: !ast.options.is_empty(),
        members: members.into_iter().map(|(_, m)| m).collect(),
        source,
    })
}

/// Coordinates and support variables (two per support) at most. The linearization's dual
/// numbers and matrices are dense over them: memory grows as their square (about 65 MB for
/// 500 coordinates) and time as their cube (about 9 s for 500 on a 2-core machine, so
/// minutes near this limit); beyond it a model is refused before anything is allocated.
pub const MAX_VARIABLES: usize = 2000;

/// The refusal of a model with more than [`MAX_VARIABLES`], on the first coordinate past
/// the limit (or the last one, when the supports take it past).
fn too_large(model: &model::Model) -> Option<Problem> {
    let (n, s) = (model.dof(), model.support_vars());
    if n + s <= MAX_VARIABLES {
        return None;
    }
    let culprit = &model.coords[MAX_VARIABLES.min(n - 1)].id;
    let gb = ((n + s) as f64).powi(2) * 8.0 * 1e-9;
    Some(Problem::new(
        culprit.loc,
        format!(
            "the model is too large: {n} coordinates and {s} support variables, more than \
             the {MAX_VARIABLES} one model may have (each dense matrix over them would take \
             {gb:.2} GB, and the time grows as their cube)"
        ),
        Some("split the model, or model the chain with fewer, heavier segments"),
    ))
}

/// Moves a settling model's operating point to the equilibrium of its potential as
/// written, reached from its declared configuration ([`humanvib_core::equilibrium`]); a
/// declared operating point stays, for the checks to test.
pub fn settle(model: &mut model::Model) -> Result<(), checks::Diagnostic> {
    let energies = linearize::TapeEnergies::new(model);
    let found = humanvib_core::equilibrium::operating_point(
        &energies,
        &model.declared,
        model.support_vars(),
        model.settle,
    );
    match found {
        Ok(q) => {
            model.q0 = q;
            Ok(())
        }
        Err(e) => Err(with_names(model, |names| checks::settle_failure(&e, names))),
    }
}

/// `f` with the checks' view of the model's names.
fn with_names<R>(model: &model::Model, f: impl FnOnce(&checks::Names<'_>) -> R) -> R {
    let coords: Vec<&str> = model.coords.iter().map(|c| c.id.name.as_str()).collect();
    let kinds: Vec<CoordinateKind> = model.coords.iter().map(|c| c.kind).collect();
    let springs: Vec<&str> = model.springs.iter().map(|s| s.id.name.as_str()).collect();
    f(&checks::Names {
        coordinates: &coords,
        kinds: &kinds,
        springs: &springs,
        allow_free_modes: model.allow_free_modes,
    })
}

/// The checks of one linearized model ([`checks::check`]), with the model's names.
pub fn run_checks(model: &model::Model, lin: &Linearization) -> Vec<checks::Diagnostic> {
    with_names(model, |names| checks::check(lin, names))
}

/// The checks of one linearized model, each problem spanning its culprit.
fn check(model: &model::Model, lin: &Linearization, cx: &mut Diagnostics) {
    for d in run_checks(model, lin) {
        cx.push(diagnostics::from_check(model, d));
    }
}

/// Parses a declaration and compiles every variant, up to the checks ([`pipeline`]).
pub fn compile_family(tokens: TokenStream) -> Result<Family, syn::Error> {
    pipeline(tokens, Goal::Check).map_err(|p| diagnostics::to_syn_error(&p))
}

/// Compiles a model (or family) written as text, as in a model file. Every error is returned
/// once, in source order, with its line and column.
///
/// Outside a procedural macro, proc-macro2 keeps the text of every stream it parses, for
/// its spans' positions, until the thread ends: once the errors hold their lines and
/// columns, the current thread's are forgotten, so that reading models in a loop keeps no
/// memory. Spans that proc-macro2 made earlier on this thread no longer give positions.
pub fn compile_text(text: &str) -> Result<Family, Vec<TextError>> {
    let compiled = compile_text_for(text, Goal::Check);
    if !proc_macro::is_available() {
        proc_macro2::extra::invalidate_current_thread_spans();
    }
    compiled
}

fn compile_text_for(text: &str, goal: Goal) -> Result<Family, Vec<TextError>> {
    let tokens: TokenStream = text.parse().map_err(|e: proc_macro2::LexError| {
        vec![TextError::at(
            e.span(),
            format!("cannot read the model's tokens: {e}"),
        )]
    })?;
    pipeline(tokens, goal).map_err(diagnostics::to_text_errors)
}

/// Parses, resolves, linearizes and checks a declaration without options.
pub fn compile(tokens: TokenStream) -> Result<Compiled, syn::Error> {
    let mut f = compile_family(tokens)?;
    if f.members.len() == 1 && !f.has_options {
        Ok(f.members.remove(0))
    } else {
        Err(syn::Error::new(
            f.ident.span(),
            "this declaration has options: compile it with `compile_family`",
        ))
    }
}

/// The whole macro: model tokens in, generated items (or compile errors) out. The input is
/// either a model declaration or `file = "path"`, a model file relative to the invoking
/// crate's manifest directory.
pub fn expand(tokens: TokenStream) -> TokenStream {
    if let Ok(path) = syn::parse2::<FileArg>(tokens.clone()) {
        return expand_file(&path.0);
    }
    match pipeline(tokens, Goal::Emit) {
        Ok(f) => emit::emit_family(&f),
        Err(p) => diagnostics::to_syn_error(&p).to_compile_error(),
    }
}

/// `file = "path"`
struct FileArg(syn::LitStr);

impl syn::parse::Parse for FileArg {
    fn parse(input: syn::parse::ParseStream) -> syn::Result<Self> {
        let kw: syn::Ident = input.parse()?;
        if kw != "file" {
            return Err(syn::Error::new(kw.span(), "expected `file`"));
        }
        input.parse::<syn::Token![=]>()?;
        let lit: syn::LitStr = input.parse()?;
        if !input.is_empty() {
            return Err(input.error("expected only `file = \"path\"`"));
        }
        Ok(FileArg(lit))
    }
}

/// A model read from a file at compile time: the same text a model file holds at run time.
fn expand_file(lit: &syn::LitStr) -> TokenStream {
    let rel = lit.value();
    let base = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let path = std::path::Path::new(&base).join(&rel);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            return syn::Error::new(lit.span(), format!("cannot read model file `{rel}`: {e}"))
                .to_compile_error();
        }
    };
    // Compile with proc-macro2's own tokenizer, whose spans know lines and columns, so that
    // a mistake in the file is reported as file:line:column. The items it emits are its own
    // tokens too: they reach the compiler as text (`to_string`, then parsed again once the
    // compiler's tokens are back), every span the call site's, as tokens parsed from a
    // string in a macro are.
    proc_macro2::fallback::force();
    let compiled = compile_text_for(&text, Goal::Emit).map(|f| emit::emit_family(&f).to_string());
    proc_macro2::fallback::unforce();
    let items: TokenStream = match compiled {
        Ok(items) => items.parse().expect("emitted items tokenize"),
        Err(errors) => {
            let messages = errors
                .into_iter()
                .map(|e| format!("{rel}:{}:{}: {}", e.line, e.column, e.message));
            return diagnostics::to_compile_error_at(lit.span(), messages);
        }
    };
    // Rebuild when the file changes.
    let abs = path.canonicalize().unwrap_or(path).display().to_string();
    quote::quote! {
        const _: &[u8] = include_bytes!(#abs);
        #items
    }
}
