//! The engine never panics: random and mutated model texts give `Ok` or `Err`.
//!
//! Mutations start from valid models (a family with options, a pendulum, a one-mass model),
//! so that most cases get past the tokenizer and the parser and exercise name resolution,
//! units, kinematics, linearization and the checks with broken or extreme input.

#[path = "support/mutate.rs"]
mod mutate;
mod support;

use humanvib_engine::compile_text;
use mutate::{VOCAB, apply, mutation, words};
use proptest::prelude::*;

/// The valid models the mutations start from.
const SEEDS: &[&str] = support::SAMPLE_MODELS;

proptest! {
    #![proptest_config(ProptestConfig { cases: 9_000, ..ProptestConfig::default() })]

    #[test]
    fn mutated_models_never_panic(seed in 0..SEEDS.len(), muts in prop::collection::vec(mutation(), 1..6)) {
        let text = apply(words(SEEDS[seed]), &muts);
        let _ = compile_text(&text);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1_500, ..ProptestConfig::default() })]

    #[test]
    fn random_token_soup_never_panics(toks in prop::collection::vec(0..VOCAB.len(), 0..80)) {
        let text = toks.iter().map(|&i| VOCAB[i]).collect::<Vec<_>>().join(" ");
        let _ = compile_text(&text);
        let wrapped = format!("model M {{ {text} }}");
        let _ = compile_text(&wrapped);
    }
}

#[test]
fn the_seeds_are_valid_models() {
    for s in SEEDS {
        if let Err(e) = compile_text(s) {
            panic!("seed does not compile: {e:?}");
        }
    }
}
