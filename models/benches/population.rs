//! Population throughput: 100,000 subjects sampled around `indian-male-50` through
//! `thesis-11dof` with the population API (rayon, all cores), and the per-subject cost of
//! each stage on one core, to show where the time goes: the population path
//! (`fast_frequencies` = `mass_and_stiffness` + `eigenvalue_frequencies`) beside the full
//! one (`frequencies` = `linearize` + `modes`).
//!
//! Run with `cargo bench -p humanvib-models --bench population`; the whole run takes about
//! two minutes on 2 cores. Subjects per second = 100,000 / the `population/thesis-11dof`
//! time (criterion also prints it as `thrpt`).

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use humanvib::modal::{SolveOptions, solve_with};
use humanvib_models::anthropometry::{
    Anthropometry, Chain, ChainModel, Spread, Truncation, population_frequencies, sample_subjects,
};
use humanvib_models::thesis::Thesis11DofParams;
use std::hint::black_box;
use std::time::Duration;

const SUBJECTS: usize = 100_000;

fn population(c: &mut Criterion) {
    let subjects = sample_subjects(
        &Anthropometry::indian_male_50(),
        SUBJECTS,
        &Spread::default(),
        2013,
    );
    let model = ChainModel::Thesis11Dof;
    let first = population_frequencies(&subjects[..100], model);
    assert!(
        first
            .iter()
            .all(|r| r.as_ref().is_ok_and(|f| f.len() == 11))
    );

    let mut g = c.benchmark_group("population");
    g.throughput(Throughput::Elements(SUBJECTS as u64));
    g.sample_size(10);
    g.warm_up_time(Duration::from_secs(1));
    g.measurement_time(Duration::from_secs(60));
    g.bench_function("thesis-11dof", |b| {
        b.iter(|| population_frequencies(black_box(&subjects), model))
    });
    g.finish();
}

fn stages(c: &mut Criterion) {
    let subject = Anthropometry::indian_male_50();
    let chain = Chain::new(&subject, Truncation::Printed);
    let params = Thesis11DofParams::from(&chain);
    let sys = params.linearize().expect("sound");

    let mut g = c.benchmark_group("subject");
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(3));
    g.bench_function("chain", |b| {
        b.iter(|| Chain::new(black_box(&subject), Truncation::Printed))
    });
    g.bench_function("linearize", |b| b.iter(|| black_box(&params).linearize()));
    g.bench_function("mass_and_stiffness", |b| {
        b.iter(|| black_box(&params).mass_and_stiffness())
    });
    let ms = params.mass_and_stiffness().expect("sound");
    g.bench_function("eigenvalue_frequencies", |b| {
        b.iter(|| black_box(&ms).frequencies_hz())
    });
    g.bench_function("fast_frequencies", |b| {
        b.iter(|| {
            Thesis11DofParams::from(black_box(&chain))
                .mass_and_stiffness()
                .map(|m| m.frequencies_hz())
        })
    });
    g.bench_function("modes", |b| b.iter(|| black_box(&sys).modes()));
    let plain = SolveOptions {
        refinement_steps: 0,
        ..SolveOptions::default()
    };
    g.bench_function("modes_no_refinement", |b| {
        b.iter(|| solve_with(black_box(&sys.mass), black_box(&sys.stiffness), &plain))
    });
    g.bench_function("frequencies", |b| {
        b.iter(|| ChainModel::Thesis11Dof.frequencies_hz(black_box(&chain)))
    });
    g.bench_function("sample_one", |b| {
        b.iter_batched(
            || (),
            |_| sample_subjects(black_box(&subject), 1, &Spread::default(), 1),
            BatchSize::SmallInput,
        )
    });
    g.finish();
}

criterion_group!(benches, population, stages);
criterion_main!(benches);
