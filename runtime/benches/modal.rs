//! Benchmark of `humanvib::modal::solve` on an 11-coordinate seated-body
//! model shaped like the thesis's: stiff translations (1e5..4e6 N/m) beside
//! two soft rotations (~10 N·m/rad), so the refinement path runs too.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib::modal::{SolveOptions, solve, solve_with};
use nalgebra::{DMatrix, DVector};

/// Adds a spring of stiffness `k` on `u_i - r u_j` (`None`: to ground).
fn spring(stiffness: &mut DMatrix<f64>, k: f64, i: usize, j: Option<(usize, f64)>) {
    stiffness[(i, i)] += k;
    if let Some((j, r)) = j {
        stiffness[(j, j)] += k * r * r;
        stiffness[(i, j)] -= k * r;
        stiffness[(j, i)] -= k * r;
    }
}

fn thesis_like_system() -> (DMatrix<f64>, DMatrix<f64>) {
    let masses = [
        18.13, 18.13, 8.06, 8.06, 9.70, 9.70, 14.76, 14.76, 2.80, 0.27, 0.09,
    ];
    let mut mass = DMatrix::from_diagonal(&DVector::from_row_slice(&masses));
    for (i, j, c) in [
        (0, 2, 0.35),
        (1, 3, 0.35),
        (4, 6, 0.2),
        (8, 9, 0.05),
        (9, 10, 0.01),
    ] {
        mass[(i, j)] = c;
        mass[(j, i)] = c;
    }
    let mut stiffness = DMatrix::zeros(11, 11);
    spring(&mut stiffness, 4.0e6, 0, None);
    spring(&mut stiffness, 3.5e6, 1, None);
    spring(&mut stiffness, 1.2e6, 2, Some((0, 1.0)));
    spring(&mut stiffness, 1.1e6, 3, Some((1, 1.0)));
    spring(&mut stiffness, 8.0e5, 4, Some((2, 1.0)));
    spring(&mut stiffness, 7.5e5, 5, Some((3, 1.0)));
    spring(&mut stiffness, 3.0e5, 6, Some((4, 1.0)));
    spring(&mut stiffness, 2.5e5, 7, Some((5, 1.0)));
    spring(&mut stiffness, 1.0e5, 8, Some((6, 1.0)));
    spring(&mut stiffness, 1.0e5, 8, Some((7, 1.0)));
    spring(&mut stiffness, 2.0e6, 8, Some((9, 2.0e-3)));
    spring(&mut stiffness, 10.0, 9, None);
    spring(&mut stiffness, 12.0, 10, Some((9, 1.0)));
    (mass, stiffness)
}

fn bench_modal(c: &mut Criterion) {
    let (mass, stiffness) = thesis_like_system();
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
