//! The `human_model!` procedural macro: a thin shim over `humanvib-engine`, which does all
//! the work and is tested on its own. Use it through the `humanvib` crate.

/// Declares a vibration model; the language reference is the `humanvib` crate's module
/// `humanvib::language`.
///
/// The macro parses the model, checks names and units, derives its energies, linearizes them
/// at the operating point, checks the matrices (mass positive definite, operating point an
/// equilibrium, equilibrium stable) and emits the model's type with its matrices as constants.
#[proc_macro]
pub fn human_model(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    humanvib_engine::expand(input.into()).into()
}
