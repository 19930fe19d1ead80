//! A small seeded population pinned against a checked-in file, so that a change of the
//! generator, of the order of the draws or of the parallel collection shows as a failure, not
//! only as a population that differs between two runs of one build.
//!
//! `tests/data/population-seed1.json` holds 20 subjects drawn from `indian-male-50` with the
//! default spread (cv = 5 % on every dimension) and seed 1, their dimensions, body masses and
//! `thesis-9dof` frequencies. It was written once by `write_the_pinned_file` (ignored; run it
//! with `cargo test -p humanvib-models --test population_pinned -- --ignored` only when the
//! sampling is meant to change, and say why in the commit), and its frequencies are checked
//! here against a second path: each subject rebuilt from the file's dimensions alone and
//! solved one by one through `ChainModel::frequencies_hz` (the full `linearize()` and
//! `modes()`, not the population's specialized mass and stiffness and eigenvalue-only solve).

use humanvib_models::anthropometry::{
    Anthropometry, Chain, ChainModel, Dimension, Spread, Truncation, population_frequencies,
    sample_subjects,
};
use serde_json::{Value, json};

const FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/population-seed1.json"
);
const SEED: u64 = 1;
const N: usize = 20;
const MODEL: ChainModel = ChainModel::Thesis9Dof;

fn base() -> Anthropometry {
    Anthropometry::indian_male_50()
}

fn drawn(n: usize) -> Vec<Anthropometry> {
    sample_subjects(&base(), n, &Spread::default(), SEED)
}

/// The population's frequencies computed on a pool of `threads` worker threads.
fn frequencies_on(threads: usize, subjects: &[Anthropometry]) -> Vec<Vec<f64>> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
        .install(|| population_frequencies(subjects, MODEL))
        .into_iter()
        .map(|r| r.expect("every subject of the pinned population is sound"))
        .collect()
}

/// One subject of the pinned file.
struct Pinned {
    name: String,
    body_mass_kg: f64,
    dimensions_m: [f64; 33],
    frequencies_hz: Vec<f64>,
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

fn pinned() -> Vec<Pinned> {
    let text = std::fs::read_to_string(FILE).expect("the pinned population file");
    let v: Value = serde_json::from_str(&text).expect("JSON");
    assert_eq!(v["base"], "indian-male-50");
    assert_eq!(v["seed"], SEED);
    assert_eq!(v["cv"], 0.05);
    assert_eq!(v["model"], MODEL.name());
    v["subjects"]
        .as_array()
        .expect("subjects")
        .iter()
        .map(|s| Pinned {
            name: s["name"].as_str().expect("a name").to_owned(),
            body_mass_kg: s["body_mass_kg"].as_f64().expect("a mass"),
            dimensions_m: numbers(&s["dimensions_m"])
                .try_into()
                .expect("33 dimensions"),
            frequencies_hz: numbers(&s["frequencies_hz"]),
        })
        .collect()
}

#[track_caller]
fn assert_relative(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * want.abs(),
        "{what}: {got} against {want} (relative {:e}, tolerance {tol:e})",
        (got - want) / want
    );
}

/// The draws equal the file: names, dimensions and body masses, to the last bit or two
/// (serde_json reads a decimal back to within an ulp of the f64 it printed).
#[test]
fn seeded_sample_equals_the_pinned_file() {
    let file = pinned();
    let subjects = drawn(N);
    assert_eq!(file.len(), N);
    assert_eq!(Spread::default().cv(Dimension::L1), 0.05);
    for (i, (s, p)) in subjects.iter().zip(&file).enumerate() {
        assert_eq!(s.name(), p.name);
        assert_eq!(p.name, format!("indian-male-50#{i}"));
        assert_relative(&p.name, s.body_mass_kg(), p.body_mass_kg, 1e-15);
        for (d, (a, b)) in Dimension::ALL
            .iter()
            .zip(s.dimensions_m().iter().zip(&p.dimensions_m))
        {
            assert_relative(&format!("{} {d:?}", p.name), *a, *b, 1e-15);
        }
    }
}

/// The file's frequencies are those of each subject solved on its own, through the full
/// linearization and modal solution, from the file's dimensions only.
#[test]
fn pinned_frequencies_equal_each_subject_solved_on_its_own() {
    for p in pinned() {
        let subject = Anthropometry::new(p.name.clone(), p.body_mass_kg, p.dimensions_m)
            .expect("valid dimensions");
        let single = MODEL
            .frequencies_hz(&Chain::new(&subject, Truncation::Printed))
            .expect("sound");
        assert_eq!(single.len(), 9);
        assert_eq!(p.frequencies_hz.len(), 9);
        for (k, (a, b)) in single.iter().zip(&p.frequencies_hz).enumerate() {
            // Two solvers of one matrix pair: they agree to rounding, far below the 1e-6 that
            // a change of one dimension's last printed digit would make.
            assert_relative(&format!("{} mode {}", p.name, k + 1), *a, *b, 1e-10);
        }
        // The sample spreads: no subject is the base.
        assert_ne!(subject.dimensions_m(), base().dimensions_m());
    }
}

/// One thread or two, the population API gives the file's frequencies, and the same bits.
#[test]
fn one_and_two_threads_give_the_pinned_frequencies() {
    let file = pinned();
    let subjects = drawn(N);
    let one = frequencies_on(1, &subjects);
    let two = frequencies_on(2, &subjects);
    assert_eq!(one, two, "the thread count changed a result");
    for (p, f) in file.iter().zip(&one) {
        for (k, (a, b)) in f.iter().zip(&p.frequencies_hz).enumerate() {
            assert_relative(&format!("{} mode {}", p.name, k + 1), *a, *b, 1e-12);
        }
    }
}

/// docs/anthropometry.md: "the first k of a larger sample are those of a smaller one", and so
/// are their frequencies, whatever the pool.
#[test]
fn the_first_subjects_of_a_larger_population_are_the_smaller_population() {
    let large = drawn(N);
    for k in [1, 7, 13] {
        let small = drawn(k);
        assert_eq!(&large[..k], &small[..], "first {k}");
        assert_eq!(frequencies_on(2, &small), frequencies_on(1, &large)[..k]);
    }
    // Another seed draws another population.
    let other = sample_subjects(&base(), 3, &Spread::default(), SEED + 1);
    assert_ne!(other[0].dimensions_m(), large[0].dimensions_m());
}

/// Writes the pinned file from the program (run once; see the module's comment).
#[test]
#[ignore = "rewrites the pinned file"]
fn write_the_pinned_file() {
    let subjects = drawn(N);
    let freqs = frequencies_on(1, &subjects);
    let out = json!({
        "base": "indian-male-50",
        "seed": SEED,
        "cv": 0.05,
        "model": MODEL.name(),
        "subjects": subjects.iter().zip(&freqs).map(|(s, f)| json!({
            "name": s.name(),
            "body_mass_kg": s.body_mass_kg(),
            "dimensions_m": s.dimensions_m().to_vec(),
            "frequencies_hz": f,
        })).collect::<Vec<_>>(),
    });
    assert_eq!(Dimension::ALL.len(), 33);
    let text = serde_json::to_string_pretty(&out).expect("JSON") + "\n";
    std::fs::write(FILE, text).expect("write the pinned file");
}
