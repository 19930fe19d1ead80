//! Run-time cost of the nonlinear equations of motion of the thesis's 11-DOF model at one
//! state off equilibrium: the generated straight-line code (`motion_into`), the dual-number
//! path it replaces (`humanvib_core::motion::motion` over the generated energies), and the
//! interpreter of the same derived graph that a model file uses
//! (`humanvib_engine::motion_code`).
//!
//! Run with `cargo bench -p humanvib-models --bench motion`. Results are in
//! `docs/performance.md`, "Equations of motion".

#[path = "../../macros/engine/tests/support/parts.rs"]
mod parts;

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib_engine::compile_text;
use humanvib_engine::motion_code::motion_code;
use humanvib_models::thesis::{Thesis11Dof, Thesis11DofParams};
use nalgebra::{DMatrix, DVector};
use parts::view;
use std::hint::black_box;
use std::time::Duration;

const N: usize = 11;
const S: usize = 6;

/// A state off equilibrium: every coordinate moved, every rate and support variable set.
fn parts() -> [Vec<f64>; 5] {
    let wave = |k: usize, scale: f64, phase: f64| -> Vec<f64> {
        (0..k)
            .map(|i| scale * (1.3 * i as f64 + phase).sin())
            .collect()
    };
    let q = Thesis11Dof::INFO
        .operating_point
        .iter()
        .zip(wave(N, 0.05, 0.2))
        .map(|(a, b)| a + b)
        .collect();
    [
        q,
        wave(N, 0.8, 1.0),
        wave(S, 0.01, 2.0),
        wave(S, 0.3, 3.0),
        wave(S, 2.0, 4.0),
    ]
}

fn motion(c: &mut Criterion) {
    let x = parts();
    let state = view(&x);
    let p = Thesis11DofParams::default();
    let family = compile_text(include_str!("../../examples/models/thesis-seated.hvm"))
        .expect("the model file compiles");
    let model = &family
        .members
        .iter()
        .find(|m| m.model.name == "thesis-11dof")
        .expect("in the file")
        .model;
    let code = motion_code(model).expect("within the budget");
    let values: Vec<f64> = p.values().iter().map(|v| v.1).collect();
    let (mut mass, mut force) = (DMatrix::zeros(N, N), DVector::zeros(N));
    p.motion_into(&state, &mut mass, &mut force)
        .expect("a valid state");
    let dual = humanvib_core::motion::motion(&p, &state);
    assert!((&force - &dual.force).amax() <= 1e-12 * dual.force.amax());

    let mut g = c.benchmark_group("thesis11_motion");
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_millis(1500));
    g.bench_function("generated_motion_into", |b| {
        b.iter(|| black_box(&p).motion_into(black_box(&state), &mut mass, &mut force))
    });
    g.bench_function("interpreted", |b| {
        b.iter(|| code.evaluate(black_box(&values), black_box(&state), &mut mass, &mut force))
    });
    g.bench_function("dual_numbers", |b| {
        b.iter(|| humanvib_core::motion::motion(black_box(&p), black_box(&state)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = motion
}
criterion_main!(benches);
