//! The generated `mass_and_stiffness()` (straight-line code specialized to the operating
//! point) against the full `linearize()`: the same M and K to 1e-12 of their largest entry,
//! the same frequencies as `modes()` to 1e-10, and the same errors; and the population API,
//! which uses it, against `ChainModel::frequencies_hz`.

use humanvib::{LinearSystem, MassStiffness, ModelError};
use humanvib_models::anthropometry::{
    Anthropometry, Chain, ChainModel, Spread, Truncation, population_frequencies, sample_subjects,
};
use humanvib_models::literature::FairleyGriffin1989Params;
use humanvib_models::standing::{Standing15SegParams, Standing15SegPlanarParams};
use humanvib_models::thesis::*;
use nalgebra::DMatrix;
use proptest::prelude::*;

fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>) {
    assert_eq!(got.shape(), want.shape(), "{what}: shape");
    let d = (got - want).amax();
    assert!(d <= 1e-12 * want.amax(), "{what}: differs by {d:e}");
}

fn close_frequencies(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: number of modes");
    for (i, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            (a - b).abs() <= 1e-10 * b.abs(),
            "{what}: mode {i}: {a} Hz vs {b} Hz"
        );
    }
}

fn compare(
    what: &str,
    fast: Result<MassStiffness, ModelError>,
    full: Result<LinearSystem, ModelError>,
) {
    match (fast, full) {
        (Ok(f), Ok(s)) => {
            close(&format!("{what} M"), &f.mass, &s.mass);
            close(&format!("{what} K"), &f.stiffness, &s.stiffness);
            assert_eq!(f.info, s.info);
            let want = s.modes().map(|m| m.frequencies_hz());
            match (f.frequencies_hz(), want) {
                (Ok(a), Ok(b)) => close_frequencies(what, &a, &b),
                (a, b) => assert_eq!(a.map(|_| ()), b.map(|_| ()), "{what}: modal result"),
            }
        }
        (Err(a), Err(b)) => assert_eq!(a, b, "{what}: errors"),
        (a, b) => panic!("{what}: {:?} vs {:?}", a.map(|_| ()), b.map(|_| ())),
    }
}

/// Both paths of every variant for the parameters of `chain`.
fn compare_variants(what: &str, chain: &Chain) {
    for v in ChainModel::ALL {
        compare(
            &format!("{what} {v}"),
            v.mass_and_stiffness(chain),
            v.linearize(chain),
        );
    }
}

#[test]
fn every_built_in_model_at_its_printed_parameters() {
    macro_rules! each {
        ($($p:ident),*) => {$(
            let p = $p::default();
            compare(stringify!($p), p.mass_and_stiffness(), p.linearize());
        )*};
    }
    each!(
        Thesis9DofParams,
        Thesis11DofParams,
        SeatedLumpedBackrestParams,
        SeatedPendulumBackrestParams,
        SeatedLumpedFreeParams,
        SeatedPendulumFreeParams,
        SeatedLumpedBackrestDampedParams,
        SeatedPendulumBackrestDampedParams,
        SeatedLumpedFreeDampedParams,
        SeatedPendulumFreeDampedParams,
        Standing15SegParams,
        Standing15SegPlanarParams,
        FairleyGriffin1989Params
    );
}

#[test]
fn every_variant_from_the_anthropometric_chain() {
    for t in [Truncation::Printed, Truncation::Exact] {
        compare_variants(
            &format!("{t:?}"),
            &Chain::new(&Anthropometry::indian_male_50(), t),
        );
    }
}

#[test]
fn unsound_parameters_give_the_full_paths_errors() {
    // Refused before any arithmetic.
    let p = Thesis11DofParams {
        m1: -1.0,
        ..Default::default()
    };
    compare("negative mass", p.mass_and_stiffness(), p.linearize());
    let p = Thesis11DofParams {
        k4h: f64::NAN,
        ..Default::default()
    };
    compare("NaN spring", p.mass_and_stiffness(), p.linearize());
    // Sound parameters, unsound model: a head held by almost nothing has a free mode; the
    // cheap checks cannot prove it sound, and the full checks name it.
    let p = Thesis11DofParams {
        k54: 1e-250,
        ..Default::default()
    };
    let full = p.linearize();
    assert!(full.is_err());
    compare("free head", p.mass_and_stiffness(), full);
    // Masses a billion times apart: M is positive definite, but its spread is left to the
    // full checks and its frequencies to the modal solver.
    let p = Thesis9DofParams {
        m5: 1e-9,
        ..Default::default()
    };
    compare("light head", p.mass_and_stiffness(), p.linearize());
}

#[test]
fn population_api_equals_the_full_path_per_subject() {
    let subjects = sample_subjects(&Anthropometry::indian_male_50(), 64, &Spread::default(), 5);
    for model in [ChainModel::Thesis11Dof, ChainModel::SeatedLumpedFreeDamped] {
        let fast = population_frequencies(&subjects, model);
        for (s, f) in subjects.iter().zip(&fast) {
            let want = model.frequencies_hz(&Chain::new(s, Truncation::Printed));
            match (f, want) {
                (Ok(a), Ok(b)) => close_frequencies(s.name(), a, &b),
                (a, b) => assert_eq!(a.clone().map(|_| ()), b.map(|_| ()), "{}", s.name()),
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Sampled subjects, wide spread: every variant, both paths.
    #[test]
    fn every_variant_for_random_subjects(seed in 0u64..1_000_000, cv in 0.0f64..0.3) {
        let spread = Spread::uniform(cv).unwrap();
        let s = &sample_subjects(&Anthropometry::indian_male_50(), 1, &spread, seed)[0];
        compare_variants(s.name(), &Chain::new(s, Truncation::Printed));
    }

    /// Every parameter of the 11-DOF model scaled at random, by up to 10 either way.
    #[test]
    fn thesis_11dof_for_random_parameters(f in proptest::collection::vec(-1.0f64..1.0, 21)) {
        let d = Thesis11DofParams::default();
        let s = |i: usize, v: f64| v * 10f64.powf(f[i]);
        let p = Thesis11DofParams {
            m1: s(0, d.m1), m2: s(1, d.m2), m3: s(2, d.m3), m4: s(3, d.m4), m5: s(4, d.m5),
            m6: s(5, d.m6), m7: s(6, d.m7), l1: s(7, d.l1), l2: s(8, d.l2),
            k1v: s(9, d.k1v), k1h: s(10, d.k1h), k2v: s(11, d.k2v), k2h: s(12, d.k2h),
            k21: s(13, d.k21), k32: s(14, d.k32), k42: s(15, d.k42), k43: s(16, d.k43),
            k34: s(17, d.k34), k54: s(18, d.k54), k4v: s(19, d.k4v), k4h: s(20, d.k4h),
        };
        compare("random 11-DOF", p.mass_and_stiffness(), p.linearize());
    }
}
