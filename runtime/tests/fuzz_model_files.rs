//! The no-panic property at the command line's layer: mutated model files go through what
//! `humanvib modes FILE` runs (`model_file::from_str`, the error's display, each model's
//! linear system and modes) and what the other commands reach from a loaded model (its
//! description, its equations of motion and energy at the operating point). Every case
//! ends in `Ok` or `Err`; every frequency and every number of the equations of motion that
//! comes back is finite. 10 000 cases by default; `cargo test -p humanvib --test
//! fuzz_model_files -- --ignored` runs 200 000.

#[path = "../../macros/engine/tests/support/mutate.rs"]
mod mutate;
#[path = "../../macros/engine/tests/support/mod.rs"]
mod support;

use humanvib::Model;
use humanvib::model_file;
use humanvib::motion::MotionState;
use mutate::{apply, mutation, words};
use proptest::prelude::*;

fn run(text: &str) {
    let models = match model_file::from_str(text, "fuzz.hvm") {
        Ok(models) => models,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return;
        }
    };
    for m in &models {
        let info = m.info();
        if let Ok(modes) = m.linear_system().modes() {
            assert!(
                modes.frequencies_hz().iter().all(|f| f.is_finite()),
                "{text}"
            );
        }
        let _ = m.describe();
        let (zeros, rest) = (vec![0.0; info.dof()], vec![0.0; info.support_vars()]);
        let state = MotionState {
            q: &info.operating_point,
            qd: &zeros,
            u: &rest,
            ud: &rest,
            udd: &rest,
        };
        if let Ok(motion) = m.motion(&state) {
            let finite = motion
                .mass
                .iter()
                .chain(motion.force.iter())
                .all(|v| v.is_finite());
            assert!(finite, "{text}");
        }
        let _ = m.energy(&state);
    }
}

fn seeds() -> Vec<String> {
    let mut s: Vec<String> = support::SAMPLE_MODELS
        .iter()
        .map(|t| t.to_string())
        .collect();
    s.push(include_str!("../../examples/models/fairley-griffin-1989.hvm").to_string());
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, ..ProptestConfig::default() })]
    #[test]
    fn mutated_model_files_never_panic(seed in 0..4usize, muts in prop::collection::vec(mutation(), 1..6)) {
        let all = seeds();
        run(&apply(words(&all[seed % all.len()]), &muts));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200_000, ..ProptestConfig::default() })]
    #[test]
    #[ignore = "long: 200 000 cases"]
    fn mutated_model_files_never_panic_long(seed in 0..4usize, muts in prop::collection::vec(mutation(), 1..6)) {
        let all = seeds();
        run(&apply(words(&all[seed % all.len()]), &muts));
    }
}
