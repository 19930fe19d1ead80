//! Benchmark of `humanvib::modal::solve` on an 11-coordinate seated-body
//! model shaped like the thesis's (the modal tests' badly scaled system): stiff
//! translations (1e5..4e6 N/m) beside two soft rotations (~10 N·m/rad), so the
//! refinement path runs too.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib::modal::{SolveOptions, solve, solve_with};

#[path = "../tests/common/badly_scaled.rs"]
mod badly_scaled;
use badly_scaled::badly_scaled_system;

fn bench_modal(c: &mut Criterion) {
    let (mass, stiffness) = badly_scaled_system();
    c.bench_function("modal::solve 11x11 thesis-like", |b| {
        b.iter(|| solve(black_box(&mass), black_box(&stiffness)).expect("solvable"))
    });
    let plain = SolveOptions {
        refinement_steps: 0,
        ..SolveOptions::default()
    };
    c.bench_function("modal::solve_with 11x11, no refinement", |b| {
        b.iter(|| solve_with(black_box(&mass), black_box(&stiffness), &plain).expect("solvable"))
    });
}

criterion_group!(benches, bench_modal);
criterion_main!(benches);
