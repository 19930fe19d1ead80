//! # humanvib-models
//!
//! Human-body vibration models, written with `human_model!`: the source thesis's seated
//! models, with their printed parameters, as one family of variants (arms lumped or as a
//! double pendulum, with or without backrest), its 15-segment standing body, and models
//! from the literature.

pub mod anthropometry;
pub mod literature;
pub mod standing;
pub mod thesis;

use humanvib::Model;

/// Every built-in model, by its public name.
pub fn builtin() -> Vec<&'static dyn Model> {
    let mut all = thesis::Seated::variants().to_vec();
    all.extend_from_slice(&standing::Standing::variants());
    all.push(&literature::FairleyGriffin1989);
    all
}

/// A built-in model by name.
pub fn find(name: &str) -> Option<&'static dyn Model> {
    builtin().into_iter().find(|m| m.info().name == name)
}

/// The names of the built-in models.
pub fn names() -> Vec<&'static str> {
    builtin().into_iter().map(|m| m.info().name).collect()
}
