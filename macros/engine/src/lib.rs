//! The model compiler behind `human_model!`.
//!
//! An ordinary library, so that every stage is tested on its own and can run at run time too
//! (model files). The stages: [`parse`] (tokens -> syntax tree), [`resolve`] (names, units,
//! kinematics -> [`model::Model`] with its energies as one expression graph, [`tape`]),
//! [`linearize`](mod@linearize) (dual-number Hessians at the operating point), [`checks`] (what makes a model
//! wrong), and [`emit`] (the Rust code of the model's type).

pub mod ast;
pub mod checks;
pub mod describe;
pub mod description;
pub mod emit;
mod emit_description;
pub mod eval;
pub mod family;
pub mod linearize;
pub mod model;
pub mod parse;
pub mod resolve;
pub mod specialize;
pub mod tape;
pub mod units;

pub use eval::State;
pub use linearize::{
    Energies, Layout, Linearization, MassStiffnessLinearization, MassStiffnessParts,
    assemble_mass_stiffness, linearize,
};
pub use model::CoordinateKind;

use proc_macro2::TokenStream;
use resolve::{Problem, to_syn};
use std::collections::HashMap;

/// A model that passed every check: its resolved form and its linearization.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The resolved model.
    pub model: model::Model,
    /// Its matrices at the operating point.
    pub linearization: Linearization,
    /// Visibility of the generated items.
    pub vis: syn::Visibility,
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
}

/// Resolves, linearizes and checks one selected model.
pub fn compile_model(ast: &ast::ModelAst) -> Result<(model::Model, Linearization), Vec<Problem>> {
    let model = resolve::resolve(ast)?;
    let energies = linearize::TapeEnergies::new(&model);
    let lin = linearize(&energies, &energies.layout());
    let coords: Vec<&str> = model.coords.iter().map(|c| c.id.name.as_str()).collect();
    let kinds: Vec<CoordinateKind> = model.coords.iter().map(|c| c.kind).collect();
    let springs: Vec<&str> = model.springs.iter().map(|s| s.id.name.as_str()).collect();
    let names = checks::Names {
        coordinates: &coords,
        kinds: &kinds,
        springs: &springs,
        allow_free_modes: model.allow_free_modes,
    };
    let problems: Vec<Problem> = checks::check(&lin, &names)
        .into_iter()
        .map(|d| {
            let loc = match d.culprit {
                checks::Culprit::Model => model.loc,
                checks::Culprit::Coordinate(i) => model.coords[i].id.loc,
                checks::Culprit::Kinematics(i) => model.motion_locs[i],
                checks::Culprit::Spring(i) => model.springs[i].id.loc,
                checks::Culprit::Parameter(i) => model.params[i].id.loc,
            };
            Problem::new(loc, &d.message, d.help.as_deref())
        })
        .collect();
    if problems.is_empty() {
        Ok((model, lin))
    } else {
        Err(problems)
    }
}

/// Parses a declaration and compiles every variant. All errors of all variants are returned
/// at once, each spanning its culprit; one that shows in some variants only says which.
pub fn compile_family(tokens: TokenStream) -> Result<Family, syn::Error> {
    let ast = parse::parse_model(tokens)?;
    let combos = family::combinations(&ast).map_err(|p| to_syn(&p))?;
    let mut members: Vec<(usize, Compiled)> = Vec::new();
    let mut order: Vec<String> = Vec::new();
    let mut found: HashMap<String, (Problem, Vec<usize>)> = HashMap::new();
    for (ci, c) in combos.iter().enumerate() {
        let selected = family::select(&ast, &c.choices);
        match compile_model(&selected) {
            Ok((model, lin)) => {
                for (ty, public, desc, rank) in &c.names {
                    let mut m = model.clone();
                    m.type_name = ty.to_string();
                    m.name = public.clone();
                    m.description = desc.clone();
                    members.push((
                        *rank,
                        Compiled {
                            model: m,
                            linearization: lin.clone(),
                            vis: ast.vis.clone(),
                            description: describe::describe(&selected, &model),
                        },
                    ));
                }
            }
            Err(ps) => {
                for p in ps {
                    let k = p.key();
                    match found.get_mut(&k) {
                        Some((_, cs)) => {
                            if !cs.contains(&ci) {
                                cs.push(ci);
                            }
                        }
                        None => {
                            order.push(k.clone());
                            found.insert(k, (p, vec![ci]));
                        }
                    }
                }
            }
        }
    }
    if !order.is_empty() {
        let problems: Vec<Problem> = order
            .iter()
            .map(|k| {
                let (p, cs) = &found[k];
                let mut p = p.clone();
                if cs.len() < combos.len() {
                    let which = cs
                        .iter()
                        .map(|&ci| {
                            let c = &combos[ci];
                            let sel = c
                                .choices
                                .iter()
                                .map(|(o, v)| format!("{o} = {v}"))
                                .collect::<Vec<_>>()
                                .join(", ");
                            format!("`{}` ({sel})", c.names[0].0)
                        })
                        .collect::<Vec<_>>()
                        .join(", ");
                    p.message = format!("{}\n\n= note: in variant {which}", p.message);
                }
                p
            })
            .collect();
        return Err(to_syn(&problems));
    }
    Ok(Family {
        ident: ast.ident.clone(),
        doc: ast.doc.clone(),
        vis: ast.vis.clone(),
        has_options: !ast.options.is_empty(),
        members: {
            members.sort_by_key(|(rank, _)| *rank);
            members.into_iter().map(|(_, m)| m).collect()
        },
    })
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

/// Compiles a model (or family) written as text, as in a model file. Every error is returned
/// once, in source order, with its line and column.
pub fn compile_text(text: &str) -> Result<Family, Vec<TextError>> {
    let tokens: TokenStream = text.parse().map_err(|e: proc_macro2::LexError| {
        let s = e.span().start();
        vec![TextError {
            line: s.line,
            column: s.column + 1,
            message: format!("cannot read the model's tokens: {e}"),
        }]
    })?;
    compile_family(tokens).map_err(|e| {
        let mut v: Vec<TextError> = e
            .into_iter()
            .map(|e| {
                let s = e.span().start();
                TextError {
                    line: s.line,
                    column: s.column + 1,
                    message: e.to_string(),
                }
            })
            .collect();
        // A mistake in a guard is found once per variant that reads it: report it once.
        let mut seen = std::collections::HashSet::new();
        v.retain(|e| seen.insert(e.clone()));
        v.sort_by_key(|e| (e.line, e.column));
        v
    })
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
    match compile_family(tokens) {
        Ok(f) => emit::emit_family(&f),
        Err(e) => e.to_compile_error(),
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
    // Check with proc-macro2's own tokenizer, whose spans know lines and columns, so that a
    // mistake in the file is reported as file:line:column.
    proc_macro2::fallback::force();
    let checked = compile_text(&text).map(|_| ());
    proc_macro2::fallback::unforce();
    if let Err(errors) = checked {
        let mut all: Option<syn::Error> = None;
        for e in errors {
            let err = syn::Error::new(
                lit.span(),
                format!("{rel}:{}:{}: {}", e.line, e.column, e.message),
            );
            match &mut all {
                Some(a) => a.combine(err),
                None => all = Some(err),
            }
        }
        return all.map(|e| e.to_compile_error()).unwrap_or_default();
    }
    let tokens: TokenStream = match text.parse() {
        Ok(t) => t,
        Err(e) => {
            return syn::Error::new(lit.span(), format!("{rel}: {e}")).to_compile_error();
        }
    };
    let items = match compile_family(tokens) {
        Ok(f) => emit::emit_family(&f),
        Err(e) => return e.to_compile_error(),
    };
    // Rebuild when the file changes.
    let abs = path.canonicalize().unwrap_or(path).display().to_string();
    quote::quote! {
        const _: &[u8] = include_bytes!(#abs);
        #items
    }
}
