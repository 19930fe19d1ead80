//! Scaling, populations, statistics and the report's JSON.

mod common;

use humanvib_models::anthropometry::{
    Anthropometry, Chain, ChainModel, ChainSettings, Dimension, GirthRadii, InvalidValue,
    PopulationConfig, Report, Spread, Truncation, frequency_statistics, population_frequencies,
    population_frequencies_with, run_population, sample_subjects,
};
use std::sync::atomic::{AtomicUsize, Ordering};

use common::CHAIN_MODEL_NAMES;

/// The 15 ellipsoids' mass, unrounded (the geometry the scaling rule is exact for).
fn segment_mass(s: &Anthropometry) -> f64 {
    Chain::with(s, Truncation::Printed, GirthRadii::Exact).segment_mass_kg()
}

// ---- Scaling ----

#[test]
fn scaling_with_ratio_one_reproduces_the_preset() {
    let p = Anthropometry::indian_male_50();
    let s = p.scaled(p.stature_m(), p.body_mass_kg()).unwrap();
    assert_eq!(s.name(), p.name());
    assert_eq!(s.body_mass_kg(), p.body_mass_kg());
    for d in Dimension::ALL {
        assert!((s.get(d) / p.get(d) - 1.0).abs() < 1e-14, "{d}");
    }
    let f = p.scale_factors(1.648, 54.0).unwrap();
    assert!((f.length - 1.0).abs() < 1e-15 && (f.cross_section - 1.0).abs() < 1e-14);
}

#[test]
fn lengths_scale_with_stature_and_cross_sections_set_the_mass() {
    let p = Anthropometry::indian_male_50();
    let s = p.scaled(1.80, 75.0).unwrap();
    let f = p.scale_factors(1.80, 75.0).unwrap();
    assert!((f.length - 1.80 / 1.648).abs() < 1e-15);
    for d in Dimension::ALL {
        let k = if d.kind().scales_with_stature() {
            f.length
        } else {
            f.cross_section
        };
        assert!((s.get(d) / p.get(d) - k).abs() < 1e-13, "{d}");
    }
    assert_eq!((s.stature_m(), s.body_mass_kg()), (1.80, 75.0));
    // The 15 ellipsoids' mass scales exactly as the body mass.
    assert!((segment_mass(&s) / segment_mass(&p) - 75.0 / 54.0).abs() < 1e-12);
    // Taller at the same mass: thinner.
    let thin = p.scaled(1.80, 54.0).unwrap();
    assert!(thin.get(Dimension::L9) < p.get(Dimension::L9));
    assert!((segment_mass(&thin) / segment_mass(&p) - 1.0).abs() < 1e-12);
    // 13 segments scale as s w^2 and the feet as s^2 w, so w is a little off sqrt(mu / s).
    let plain = ((75.0 / 54.0) / f.length).sqrt();
    assert!((f.cross_section / plain - 1.0).abs() < 2e-3);
    assert_ne!(f.cross_section, plain);
}

#[test]
fn scaling_refuses_bad_targets() {
    let p = Anthropometry::indian_male_50();
    for (h, m) in [
        (0.0, 70.0),
        (-1.7, 70.0),
        (1.7, 0.0),
        (f64::NAN, 70.0),
        (1.7, f64::INFINITY),
    ] {
        assert!(
            matches!(p.scaled(h, m), Err(InvalidValue::ScalingTarget { .. })),
            "{h} {m}"
        );
    }
}

// ---- Populations ----

#[test]
fn identical_subjects_have_zero_spread() {
    let subjects = vec![Anthropometry::indian_male_50(); 40];
    let f: Vec<Vec<f64>> = population_frequencies(&subjects, ChainModel::Thesis11Dof)
        .into_iter()
        .map(Result::unwrap)
        .collect();
    let stats = frequency_statistics(&f);
    assert_eq!(stats.len(), 11);
    for s in &stats {
        assert_eq!(s.count, 40);
        assert_eq!(s.std_dev_hz, 0.0, "mode {}", s.mode);
        assert_eq!(
            (s.p5_hz, s.p95_hz, s.min_hz, s.max_hz),
            (s.mean_hz, s.mean_hz, s.mean_hz, s.mean_hz)
        );
    }
}

#[test]
fn statistics_match_a_hand_computation() {
    // Mode 1: 10, 12, 15, 11, 17 -> mean 13; squared deviations 9 + 1 + 4 + 4 + 16 = 34,
    // s.d. sqrt(34 / 4) = 2.915476; sorted 10 11 12 15 17: p5 at h = 0.2 -> 10.2,
    // p95 at h = 3.8 -> 15 + 0.8 * 2 = 16.6.
    // Mode 2: 20, 20, 20, 20, 25 -> mean 21, s.d. sqrt(20 / 4) = 2.236068, p5 20,
    // p95 at h = 3.8 -> 20 + 0.8 * 5 = 24.
    let f = vec![
        vec![10.0, 20.0],
        vec![12.0, 20.0],
        vec![15.0, 20.0],
        vec![11.0, 20.0],
        vec![17.0, 25.0],
    ];
    let s = frequency_statistics(&f);
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert_eq!(s.len(), 2);
    assert_eq!((s[0].mode, s[0].count), (1, 5));
    assert!(close(s[0].mean_hz, 13.0));
    assert!(close(s[0].std_dev_hz, (34.0f64 / 4.0).sqrt()));
    assert!(close(s[0].p5_hz, 10.2) && close(s[0].p95_hz, 16.6));
    assert_eq!((s[0].min_hz, s[0].max_hz), (10.0, 17.0));
    assert!(close(s[1].mean_hz, 21.0));
    assert!(close(s[1].std_dev_hz, (20.0f64 / 4.0).sqrt()));
    assert!(close(s[1].p5_hz, 20.0) && close(s[1].p95_hz, 24.0));
    // One subject: no spread.
    let one = frequency_statistics(&f[..1]);
    assert_eq!((one[0].std_dev_hz, one[0].p5_hz), (0.0, 10.0));
    assert!(frequency_statistics(&[]).is_empty());
}

#[test]
fn results_keep_the_subjects_order_and_match_the_single_computation() {
    let base = Anthropometry::indian_male_50();
    let subjects = sample_subjects(&base, 300, &Spread::default(), 11);
    let done = AtomicUsize::new(0);
    let calls = AtomicUsize::new(0);
    let model = ChainModel::SeatedPendulumFree;
    let all = population_frequencies_with(&subjects, model, Truncation::Printed, |k| {
        assert!((1..=64).contains(&k));
        done.fetch_add(k, Ordering::Relaxed);
        calls.fetch_add(1, Ordering::Relaxed);
    });
    assert_eq!(done.into_inner(), 300);
    assert!(calls.into_inner() >= 5);
    for (s, r) in subjects.iter().zip(&all) {
        let one = model
            .frequencies_hz(&Chain::new(s, Truncation::Printed))
            .unwrap();
        // The population path computes M and K by specialized code and the frequencies
        // from eigenvalues alone: the same numbers to rounding, not to the bit.
        let r = r.as_ref().unwrap();
        assert_eq!(r.len(), one.len());
        for (a, b) in r.iter().zip(&one) {
            assert!((a - b).abs() <= 1e-10 * b, "{a} vs {b}");
        }
    }
}

#[test]
fn sampling_is_reproducible_and_has_the_stated_spread() {
    let base = Anthropometry::indian_male_50();
    let spread = Spread::by_kind(0.04, 0.08).unwrap();
    let a = sample_subjects(&base, 4000, &spread, 42);
    assert_eq!(a, sample_subjects(&base, 4000, &spread, 42));
    assert_ne!(a[..10], sample_subjects(&base, 10, &spread, 43)[..]);
    for d in [Dimension::L1, Dimension::L9, Dimension::L17, Dimension::L25] {
        let v: Vec<f64> = a.iter().map(|s| s.get(d) / base.get(d)).collect();
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
        // Standard errors: mean cv / sqrt(n) = 0.0013, s.d. cv / sqrt(2 n) = 0.0009 at most.
        assert!((mean - 1.0).abs() < 0.006, "{d}: mean {mean}");
        assert!((sd - spread.cv(d)).abs() < 0.005, "{d}: s.d. {sd}");
    }
    // Body mass follows the ellipsoids (as the chain computes them).
    let s = &a[3];
    let chain_mass = |s: &Anthropometry| Chain::new(s, Truncation::Printed).segment_mass_kg();
    let want = base.body_mass_kg() * chain_mass(s) / chain_mass(&base);
    assert!((s.body_mass_kg() - want).abs() < 1e-12);
    // No spread: the base subject again.
    let same = sample_subjects(&base, 3, &Spread::uniform(0.0).unwrap(), 1);
    assert!(same.iter().all(|s| s.dimensions_m() == base.dimensions_m()));
}

#[test]
fn run_population_summarizes_every_mode() {
    let config = PopulationConfig {
        subjects: 200,
        seed: 5,
        model: ChainModel::Thesis9Dof,
        ..PopulationConfig::default()
    };
    let done = AtomicUsize::new(0);
    let s = run_population(&config, |k| {
        done.fetch_add(k, Ordering::Relaxed);
    });
    assert_eq!(done.into_inner(), 200);
    assert_eq!(
        (s.model, s.subjects, s.succeeded, s.failed),
        ("thesis-9dof", 200, 200, 0)
    );
    assert_eq!(s.modes.len(), 9);
    for m in &s.modes {
        assert!(m.min_hz <= m.p5_hz && m.p5_hz < m.mean_hz && m.mean_hz < m.p95_hz);
        assert!(m.p95_hz <= m.max_hz && m.std_dev_hz > 0.0);
    }
    // 5 % on every dimension moves the lowest mode by a few per cent.
    let cv = s.modes[0].std_dev_hz / s.modes[0].mean_hz;
    assert!((0.01..0.1).contains(&cv), "{cv}");
    let json = serde_json::to_value(&s).unwrap();
    for key in [
        "model",
        "subjects",
        "seed",
        "spread_cv",
        "succeeded",
        "failed",
        "modes",
    ] {
        assert!(json.get(key).is_some(), "{key}");
    }
    for key in ["mode", "mean_hz", "std_dev_hz", "p5_hz", "p95_hz"] {
        assert!(json["modes"][0].get(key).is_some(), "{key}");
    }
    let text = s.to_string();
    assert!(text.contains("thesis-9dof") && text.contains("p95 Hz"));
}

// ---- The report ----

#[test]
fn report_json_has_the_issue_keys() {
    let r = Report::new(&Anthropometry::indian_male_50(), Truncation::Printed).unwrap();
    let j = serde_json::to_value(&r).unwrap();

    let segments = j["segments"].as_array().unwrap();
    let names: Vec<&str> = segments
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "head",
            "neck",
            "upper_torso",
            "central_torso",
            "lower_torso",
            "right_upper_arm",
            "left_upper_arm",
            "right_lower_arm",
            "left_lower_arm",
            "right_upper_leg",
            "left_upper_leg",
            "right_lower_leg",
            "left_lower_leg",
            "right_foot",
            "left_foot"
        ]
    );
    for key in ["a_m", "b_m", "c_m", "mass_kg", "sv_n_per_m", "sh_n_per_m"] {
        assert!(segments.iter().all(|s| s[key].is_f64()), "{key}");
    }
    // SI: the head's a is 7.35 cm, its S_v 645.93 kN/m (Table 3.3).
    assert!((segments[0]["a_m"].as_f64().unwrap() - 0.0735).abs() < 1e-12);
    assert!((segments[0]["sv_n_per_m"].as_f64().unwrap() / 645.93e3 - 1.0).abs() < 2e-3);

    let joints = j["joint_springs"].as_array().unwrap();
    assert_eq!(joints.len(), 14);
    assert_eq!(joints[1]["name"], "K2");
    assert_eq!(
        joints[1]["segments"],
        serde_json::json!(["neck", "upper_torso"])
    );
    assert!((joints[1]["vertical_n_per_m"].as_f64().unwrap() / 440.50e3 - 1.0).abs() < 2e-3);
    assert!((joints[1]["horizontal_n_per_m"].as_f64().unwrap() / 405.36e3 - 1.0).abs() < 2e-3);

    let springs = j["model_springs"].as_object().unwrap();
    for key in [
        "k1v", "k1h", "k2v", "k2h", "k21", "k32", "k42", "k43", "k34", "k54", "k4v", "k4h", "k8h",
    ] {
        assert!(springs[key].is_f64(), "{key}");
    }
    assert!((springs["k1v"].as_f64().unwrap() / 209.86e3 - 1.0).abs() < 2e-3);

    let masses = j["model_masses"].as_object().unwrap();
    let keys: Vec<&str> = masses.keys().map(String::as_str).collect();
    assert_eq!(keys.len(), 7);
    for key in ["m1", "m2", "m3", "m4", "m5", "m6", "m7"] {
        assert!(masses[key].is_f64(), "{key}");
    }
    // m4: the upper torso alone (M3 = 10.395 kg).
    assert!((masses["m4"].as_f64().unwrap() / 10.395 - 1.0).abs() < 2e-3);

    let models = j["models"].as_object().unwrap();
    for v in ChainModel::ALL {
        let f = models[v.name()]["frequencies_hz"].as_array().unwrap();
        assert_eq!(f.len(), v.dof(), "{v}");
    }
    assert_eq!(models.len(), ChainModel::ALL.len());
    // The six undamped seated models, by name.
    for &name in &CHAIN_MODEL_NAMES[..6] {
        assert!(models[name]["frequencies_hz"].is_array(), "{name}");
    }
}

#[test]
fn report_text_has_every_table() {
    let text = Report::new(&Anthropometry::indian_male_50(), Truncation::Exact)
        .unwrap()
        .to_text();
    for t in [
        "Table 3.1",
        "Table 3.2",
        "Table 3.3",
        "Table 3.4",
        "Table 3.6",
        "Table 3.7",
    ] {
        assert!(text.contains(t), "{t}");
    }
    assert!(text.contains("I = 3.66356"));
    for v in ChainModel::ALL {
        assert!(text.contains(v.name()));
    }
}

/// Throughput of the population API: 100,000 subjects through `thesis-11dof`. Ignored by
/// default (about 10 s on 2 cores); run with
/// `cargo test --release -p humanvib-models --test anthropometry_population -- --ignored --nocapture`.
#[test]
#[ignore]
fn throughput_100k_subjects() {
    let n = 100_000;
    let subjects = sample_subjects(
        &Anthropometry::indian_male_50(),
        n,
        &Spread::default(),
        2013,
    );
    for model in [ChainModel::Thesis11Dof, ChainModel::Standing15Seg] {
        let start = std::time::Instant::now();
        let f = population_frequencies(&subjects, model);
        let secs = start.elapsed().as_secs_f64();
        assert!(f.iter().all(Result::is_ok));
        println!(
            "{n} subjects through {model} on {} threads: {secs:.2} s, {:.0} subjects/s",
            rayon::current_num_threads(),
            n as f64 / secs
        );
    }
}

#[test]
fn population_takes_the_chain_settings() {
    let subjects = sample_subjects(&Anthropometry::indian_male_50(), 20, &Spread::default(), 5);
    let settings = ChainSettings {
        truncation: Truncation::Exact,
        girth_radii: GirthRadii::Exact,
    };
    let f = population_frequencies_with(&subjects, ChainModel::Thesis9Dof, settings, |_| {});
    for (s, got) in subjects.iter().zip(&f) {
        let chain = Chain::with(s, Truncation::Exact, GirthRadii::Exact);
        let want = ChainModel::Thesis9Dof.frequencies_hz(&chain).unwrap();
        for (g, w) in got.as_ref().unwrap().iter().zip(&want) {
            assert!((g / w - 1.0).abs() < 1e-10, "{g} vs {w}");
        }
    }
    // And the summary says which.
    let config = PopulationConfig {
        subjects: 5,
        girth_radii: GirthRadii::Exact,
        ..Default::default()
    };
    assert_eq!(run_population(&config, |_| {}).girth_radii, "exact");
}
