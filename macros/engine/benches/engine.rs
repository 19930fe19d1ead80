//! Compile-time cost of the model compiler: the thesis's 11-DOF model and a planar N-link
//! pendulum chain, whole (`compile`) and stage by stage.
//!
//! Run with `cargo bench -p humanvib-engine --bench engine`. Results and targets are in
//! `docs/performance.md`.

#[path = "../tests/support/mod.rs"]
mod support;

use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, BenchmarkId, Criterion, SamplingMode, criterion_group,
    criterion_main,
};
use humanvib_engine::diagnostics::Diagnostics;
use humanvib_engine::linearize::TapeEnergies;
use humanvib_engine::{compile, describe, linearize, parse, resolve, run_checks};
use proc_macro2::TokenStream;
use std::hint::black_box;
use std::time::Duration;

/// The thesis's 11-DOF multibody seated model with backrest (models/src/thesis.rs, as one
/// flat model: what `human_model!` hands to `compile`).
const THESIS_11DOF: &str = r#"
    /// The thesis's 11-DOF multibody seated model with backrest (chapter 4).
    #[name = "thesis-11dof"]
    pub model Thesis11Dof {
        parameters {
            m1 = 18.13 kg;  m2 = 8.06 kg;  m3 = 9.70 kg;  m4 = 10.395 kg;  m5 = 2.80 kg;
            m6 = 2.092 kg;  m7 = 2.276 kg;
            l1 = 31.2 cm;   l2 = 38.9 cm;
            k1v = 209.86 kN/m;   k1h = 146.91 kN/m;
            k2v = 2140.37 kN/m;  k2h = 1599.42 kN/m;
            k21 = 327.28 kN/m;   k32 = 578.66 kN/m;   k42 = 714.77 kN/m;
            k43 = 456.04 kN/m;   k34 = 1306.99 kN/m;  k54 = 261.90 kN/m;
            k4v = 793.07 kN/m;   k4h = 2642.92 kN/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, x1, z2, x2, z3, x3, z4, x4, z5, th1: angle, th2: angle }
        supports { seat, backrest, floor }
        bodies {
            legs: point(m1) at (x1, z1);
            pelvis: point(m2) at (x2, z2);
            central_torso: point(m3) at (x3, z3);
            upper_torso: point(m4) at (x4, z4);
            head: point(m5) at (0 m, z5);
            upper_arms: point(m6);
            lower_arms: point(m7);
        }
        joints {
            shoulder: pin(th1, absolute) from upper_torso to upper_arms, centre (0 m, -l1 / 2);
            elbow: pin(th2, absolute) from upper_arms at (0 m, -l1) to lower_arms, centre (0 m, -l2 / 2);
        }
        springs {
            k1v: legs.z - floor.z;
            k1h: legs.x - floor.x;
            k2v: pelvis.z - seat.z;
            k2h: pelvis.x - seat.x;
            k21: pelvis.x - legs.x;
            k32: central_torso.z - pelvis.z;
            k42: upper_torso.z - pelvis.z;
            k43: upper_torso.z - central_torso.z;
            k34: central_torso.x - upper_torso.x;
            k54: head.z - upper_torso.z;
            k4v: upper_torso.z - backrest.z;
            k4h: upper_torso.x - backrest.x;
        }
    }
"#;

fn tokens(text: &str) -> TokenStream {
    text.parse().expect("the model text tokenizes")
}

/// Short runs, so that the whole bench takes a few minutes; `slow` (tens of ms per
/// iteration) samples flat, with fewer samples.
fn configure(g: &mut BenchmarkGroup<'_, WallTime>, slow: bool) {
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_millis(1500));
    if slow {
        g.sample_size(10);
        g.sampling_mode(SamplingMode::Flat);
    } else {
        g.sample_size(30);
    }
}

/// `compile` and each of its stages on one model.
fn stages(c: &mut Criterion, group: &str, id: &str, toks: &TokenStream, slow: bool) {
    let mut cx = Diagnostics::new();
    let ast = parse::parse(toks.clone(), &mut cx).expect("the model parses");
    let mut model = resolve::resolve(&ast, &mut cx).expect("the model resolves");
    cx.check().expect("no problem");
    // Linearized where the pipeline linearizes it: at its equilibrium.
    humanvib_engine::settle(&mut model).expect("the model settles");
    let energies = TapeEnergies::new(&model);
    let layout = energies.layout();
    let lin = linearize(&energies, &layout);
    assert!(
        run_checks(&model, &lin).is_empty(),
        "the model passes the checks"
    );
    compile(toks.clone()).expect("the model compiles");

    let mut g = c.benchmark_group(group);
    configure(&mut g, slow);
    g.bench_function(BenchmarkId::new("compile", id), |b| {
        b.iter_batched(
            || toks.clone(),
            |t| compile(black_box(t)),
            BatchSize::SmallInput,
        )
    });
    // What `human_model!` costs in all: compile, then emit (with the specialized
    // mass-and-stiffness code).
    g.bench_function(BenchmarkId::new("expand", id), |b| {
        b.iter_batched(
            || toks.clone(),
            |t| humanvib_engine::expand(black_box(t)),
            BatchSize::SmallInput,
        )
    });
    g.bench_function(BenchmarkId::new("parse", id), |b| {
        b.iter_batched(
            || toks.clone(),
            |t| parse::parse(black_box(t), &mut Diagnostics::new()),
            BatchSize::SmallInput,
        )
    });
    g.bench_function(BenchmarkId::new("resolve", id), |b| {
        b.iter(|| resolve::resolve(black_box(&ast), &mut Diagnostics::new()))
    });
    g.bench_function(BenchmarkId::new("linearize", id), |b| {
        b.iter(|| {
            let e = TapeEnergies::new(black_box(&model));
            linearize(&e, &e.layout())
        })
    });
    g.bench_function(BenchmarkId::new("check", id), |b| {
        b.iter(|| run_checks(black_box(&model), black_box(&lin)))
    });
    // The equations of motion as a derived graph (what `expand` adds for `motion_into`).
    g.bench_function(BenchmarkId::new("motion_code", id), |b| {
        b.iter(|| humanvib_engine::motion_code::motion_code(black_box(&model)))
    });
    g.bench_function(BenchmarkId::new("describe", id), |b| {
        b.iter(|| describe::describe(black_box(&ast), black_box(&model)))
    });
    g.finish();
}

fn thesis(c: &mut Criterion) {
    let text = THESIS_11DOF;
    let toks = tokens(text);
    stages(c, "thesis11", "11dof", &toks, false);
    let mut g = c.benchmark_group("thesis11");
    configure(&mut g, false);
    g.bench_function("tokenize/11dof", |b| {
        b.iter(|| black_box(text).parse::<TokenStream>())
    });
    g.finish();
}

fn chain(c: &mut Criterion) {
    for n in [10, 12, 50, 100] {
        let toks = tokens(&support::chain_model(n));
        let model = compile(toks.clone()).expect("the chain compiles");
        assert_eq!(model.model.dof(), n);
        stages(c, "chain", &n.to_string(), &toks, n >= 50);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = thesis, chain
}
criterion_main!(benches);
