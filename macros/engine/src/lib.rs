//! The model compiler behind `human_model!`.
//!
//! An ordinary library, so that every stage is tested on its own and can run at run time too
//! (model files). The stages: [`parse`] (tokens -> syntax tree), [`resolve`] (names, units,
//! kinematics -> [`model::Model`] with its energies as one expression graph, [`tape`]),
//! [`linearize`] (dual-number Hessians at the operating point), [`checks`] (what makes a model
//! wrong), and [`emit`] (the Rust code of the model's type).

pub mod ast;
pub mod checks;
pub mod emit;
pub mod eval;
pub mod linearize;
pub mod model;
pub mod parse;
pub mod resolve;
pub mod tape;
pub mod units;

pub use eval::State;
pub use linearize::{Energies, Layout, Linearization, linearize};
pub use model::CoordinateKind;

use proc_macro2::TokenStream;

/// A model that passed every check: its resolved form and its linearization.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The resolved model.
    pub model: model::Model,
    /// Its matrices at the operating point.
    pub linearization: Linearization,
    /// Visibility of the generated items.
    pub vis: syn::Visibility,
}

/// Parses, resolves, linearizes and checks a model. All errors found are returned at once,
/// each spanning its culprit.
pub fn compile(tokens: TokenStream) -> Result<Compiled, syn::Error> {
    let ast = parse::parse_model(tokens)?;
    let model = resolve::resolve(&ast)?;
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
    let mut err: Option<syn::Error> = None;
    for d in checks::check(&lin, &names) {
        let loc = match d.culprit {
            checks::Culprit::Model => model.loc,
            checks::Culprit::Coordinate(i) => model.coords[i].id.loc,
            checks::Culprit::Kinematics(i) => model.motion_locs[i],
            checks::Culprit::Spring(i) => model.springs[i].id.loc,
        };
        let e = resolve::error(loc, &d.message, d.help.as_deref());
        match &mut err {
            Some(all) => all.combine(e),
            None => err = Some(e),
        }
    }
    match err {
        Some(e) => Err(e),
        None => Ok(Compiled {
            model,
            linearization: lin,
            vis: ast.vis,
        }),
    }
}

/// The whole macro: model tokens in, generated items (or compile errors) out.
pub fn expand(tokens: TokenStream) -> TokenStream {
    match compile(tokens) {
        Ok(c) => emit::emit(&c.model, &c.vis, &c.linearization),
        Err(e) => e.to_compile_error(),
    }
}
