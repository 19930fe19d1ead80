//! Run-time cost of the thesis's 11-DOF model: its modal solution from the compile-time
//! matrices, its re-linearization through the generated energy code, and the specialized
//! mass-and-stiffness path (`mass_and_stiffness()`, frequencies from eigenvalues alone);
//! and the damped variant's 10,000-frequency sweep as the Python package's `Model.frf`
//! makes it (`python/benches/bench.py` times the same from Python).
//!
//! Run with `cargo bench -p humanvib-models --bench runtime`. Results and targets are in
//! `docs/performance.md`.

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib::Model;
use humanvib::modal::{SolveOptions, solve, solve_with};
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
use humanvib_models::thesis::{Thesis11Dof, Thesis11DofParams};
use nalgebra::{DMatrix, SymmetricEigen};
use std::hint::black_box;
use std::time::Duration;

fn matrices() -> (DMatrix<f64>, DMatrix<f64>) {
    let m = DMatrix::from_column_slice(11, 11, Thesis11Dof::MASS.as_slice());
    let k = DMatrix::from_column_slice(11, 11, Thesis11Dof::STIFFNESS.as_slice());
    (m, k)
}

fn modal(c: &mut Criterion) {
    let (mass, stiffness) = matrices();
    let sys = Thesis11Dof.linear_system();
    assert_eq!(sys.mass, mass);
    assert_eq!(solve(&mass, &stiffness).expect("solvable").len(), 11);

    // The symmetric eigenproblem alone (A = L^-1 K L^-T), the floor under `solve`.
    let l = mass.clone().cholesky().expect("M is positive definite").l();
    let lk = l.solve_lower_triangular(&stiffness).expect("L is regular");
    let a = l
        .solve_lower_triangular(&lk.transpose())
        .expect("L is regular");
    let a = (&a + a.transpose()) * 0.5;

    let mut g = c.benchmark_group("thesis11");
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_millis(1500));
    g.bench_function("modal_solve", |b| {
        b.iter(|| solve(black_box(&mass), black_box(&stiffness)))
    });
    let plain = SolveOptions {
        refinement_steps: 0,
        ..SolveOptions::default()
    };
    g.bench_function("modal_solve_no_refinement", |b| {
        b.iter(|| solve_with(black_box(&mass), black_box(&stiffness), &plain))
    });
    g.bench_function("symmetric_eigen_only", |b| {
        b.iter(|| SymmetricEigen::new(black_box(&a).clone()))
    });
    g.bench_function("linear_system_modes", |b| {
        b.iter(|| black_box(&Thesis11Dof).linear_system().modes())
    });
    g.finish();
}

fn relinearize(c: &mut Criterion) {
    let params = Thesis11DofParams::default();
    let sys = params
        .linearize()
        .expect("the default parameters are sound");
    let built = Thesis11Dof.linear_system();
    assert!((&sys.mass - &built.mass).amax() <= 1e-9 * built.mass.amax());
    assert!((&sys.stiffness - &built.stiffness).amax() <= 1e-9 * built.stiffness.amax());

    let mut g = c.benchmark_group("thesis11");
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_millis(1500));
    g.bench_function("relinearize", |b| {
        b.iter(|| black_box(Thesis11DofParams::default()).linearize())
    });
    g.bench_function("mass_and_stiffness", |b| {
        b.iter(|| black_box(Thesis11DofParams::default()).mass_and_stiffness())
    });
    g.bench_function("mass_and_stiffness_frequencies", |b| {
        b.iter(|| {
            black_box(Thesis11DofParams::default())
                .mass_and_stiffness()
                .map(|m| m.frequencies_hz())
        })
    });
    g.bench_function("relinearize_and_modes", |b| {
        b.iter(|| {
            black_box(Thesis11DofParams::default())
                .linearize()
                .map(|s| s.modes())
        })
    });
    g.finish();
}

/// `seated-pendulum-backrest-damped` (`thesis-11dof` with its dampers) compiled from its
/// model file, seat to head at 10,000 frequencies from 0.5 to 80 Hz, as `Model.frf` does it
/// for each call: the damped system from the model's own dampers, the grid from the
/// frequencies given, the sweep by the method the runtime chooses.
fn damped_sweep(c: &mut Criterion) {
    let model = humanvib_models::file_model("seated-pendulum-backrest-damped").expect("built in");
    let system = model.linear_system();
    let f: Vec<f64> = (0..10_000)
        .map(|i| 0.5 + 79.5 * i as f64 / 9_999.0)
        .collect();
    let seat = Input::Support(Excitation::new(["seat"], Axis::Z));
    let head = Quantity::Transmissibility {
        output: "head_z".into(),
    };
    let mut g = c.benchmark_group("thesis11");
    g.bench_function("damped_frf_10k_seat_head", |b| {
        b.iter(|| {
            let damped = DampedSystem::new(black_box(&system), Damping::Model).expect("damped");
            let grid = FrequencyGrid::from_frequencies(f.clone()).expect("a valid grid");
            damped
                .frequency_response(&seat, &head, &grid, Method::Auto)
                .expect("a response")
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = modal, relinearize, damped_sweep
}
criterion_main!(benches);
