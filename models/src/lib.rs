//! # humanvib-models
//!
//! Human-body vibration models, written with `human_model!`: the source thesis's seated
//! models, with their printed parameters, as one family of variants (arms lumped or as a
//! double pendulum, with or without backrest), its 15-segment standing body, and models
//! from the literature.

pub mod anthropometry;
pub mod literature;
pub mod lookup;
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

/// The model files the built-in models are compiled from: (file name, text), the text the
/// macro read.
pub const SOURCES: [(&str, &str); 3] = [
    (
        "thesis-seated.hvm",
        include_str!("../../examples/models/thesis-seated.hvm"),
    ),
    (
        "standing-15seg.hvm",
        include_str!("../../examples/models/standing-15seg.hvm"),
    ),
    (
        "fairley-griffin-1989.hvm",
        include_str!("../../examples/models/fairley-griffin-1989.hvm"),
    ),
];

/// The model file (file name, text) the built-in model `name` is compiled from.
pub fn source(name: &str) -> Option<(&'static str, &'static str)> {
    let named = |models: &[&'static dyn Model]| models.iter().any(|m| m.info().name == name);
    if named(&thesis::Seated::variants()) {
        Some(SOURCES[0])
    } else if named(&standing::Standing::variants()) {
        Some(SOURCES[1])
    } else if named(&[&literature::FairleyGriffin1989]) {
        Some(SOURCES[2])
    } else {
        None
    }
}

/// The built-in model `name` compiled at run time from its model file, by the same engine
/// (identical matrices): a model whose parameters can be changed and differentiated
/// ([`humanvib::sensitivity`]).
///
/// ```
/// use humanvib::Model;
/// let m = humanvib_models::file_model("fairley-griffin-1989").unwrap();
/// assert_eq!(m.info().name, "fairley-griffin-1989");
/// assert!(!m.parameters().is_empty());
/// ```
pub fn file_model(name: &str) -> Option<humanvib::model_file::FileModel> {
    let (file, text) = source(name)?;
    let models = humanvib::model_file::from_str(text, file).ok()?;
    models.into_iter().find(|m| m.info().name == name)
}

/// The names of the built-in models.
pub fn names() -> Vec<&'static str> {
    builtin()
        .into_iter()
        .map(|m| m.info().name.as_ref())
        .collect()
}
