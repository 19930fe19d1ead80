//! Each kernel of `humanvib_core::linalg` against nalgebra's own, at the sizes of human
//! models (2 to 30 coordinates), on matrices shaped like theirs: a banded, diagonally
//! dominant mass matrix and a chain's tridiagonal stiffness.
//!
//! `cargo bench -p humanvib-core --bench linalg -- --warm-up-time 1 --measurement-time 2`

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use humanvib_core::linalg::{
    Factor, cholesky, lower_inverse_transposed, matmul, solve_complex_in_place, symmetric_part,
    symmetrized,
};
use nalgebra::{Complex, DMatrix, DVector};
use std::hint::black_box;

const SIZES: [usize; 5] = [2, 9, 11, 15, 30];

/// A mass matrix: masses 1..10 kg on the diagonal, small couplings to the next coordinate.
fn mass(n: usize) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => 1.0 + (i % 10) as f64,
        1 => 0.1,
        _ => 0.0,
    })
}

/// A chain's stiffness: springs of 1e4..1e5 N/m between neighbours and to the ground.
fn stiffness(n: usize) -> DMatrix<f64> {
    let k = |i: usize| 1e4 * (1.0 + (i % 10) as f64);
    DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => k(i) + if i + 1 < n { k(i + 1) } else { 0.0 },
        1 => -k(i.max(j)),
        _ => 0.0,
    })
}

/// A dense symmetric matrix (every entry non-zero).
fn dense(n: usize) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| 1.0 / (1.0 + i.abs_diff(j) as f64))
}

fn bench_cholesky(c: &mut Criterion) {
    let mut g = c.benchmark_group("cholesky");
    for n in SIZES {
        let m = mass(n);
        g.bench_with_input(BenchmarkId::new("ours", n), &m, |b, m| {
            b.iter(|| cholesky(black_box(m), 0.0).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("nalgebra", n), &m, |b, m| {
            b.iter(|| nalgebra::Cholesky::new(black_box(m).clone()).unwrap())
        });
    }
    g.finish();
}

fn bench_lower_inverse(c: &mut Criterion) {
    let mut g = c.benchmark_group("lower_inverse");
    for n in SIZES {
        let l = cholesky(&mass(n), 0.0).unwrap();
        g.bench_with_input(BenchmarkId::new("ours", n), &l, |b, l| {
            b.iter(|| lower_inverse_transposed(black_box(l)).unwrap())
        });
        let identity = DMatrix::<f64>::identity(n, n);
        g.bench_with_input(BenchmarkId::new("nalgebra", n), &l, |b, l| {
            b.iter(|| black_box(l).solve_lower_triangular(&identity).unwrap())
        });
    }
    g.finish();
}

fn bench_lu(c: &mut Criterion) {
    let mut g = c.benchmark_group("complex_lu_solve");
    let omega = 30.0;
    for n in SIZES {
        // K - w^2 M + i w C with C = 1e-3 K: what a frequency sweep solves.
        let (m, k) = (mass(n), stiffness(n));
        let a = DMatrix::from_fn(n, n, |i, j| {
            Complex::new(
                k[(i, j)] - omega * omega * m[(i, j)],
                omega * 1e-3 * k[(i, j)],
            )
        });
        let rhs = DVector::from_fn(n, |i, _| Complex::new(1.0 + i as f64, 0.0));
        let rows: Vec<Complex<f64>> = (0..n * n).map(|p| a[(p / n, p % n)]).collect();
        let mut work = rows.clone();
        let mut x = vec![Complex::new(0.0, 0.0); n];
        g.bench_with_input(BenchmarkId::new("ours", n), &n, |b, &n| {
            b.iter(|| {
                work.copy_from_slice(&rows);
                x.copy_from_slice(rhs.as_slice());
                assert!(solve_complex_in_place(&mut work, &mut x, black_box(n)));
                black_box(x[0])
            })
        });
        g.bench_with_input(BenchmarkId::new("nalgebra", n), &a, |b, a| {
            b.iter(|| black_box(a).clone().lu().solve(&rhs).unwrap())
        });
    }
    g.finish();
}

fn bench_matmul(c: &mut Criterion) {
    let mut g = c.benchmark_group("matmul");
    for n in SIZES {
        for (shape, a, b) in [
            ("sparse", stiffness(n), mass(n)),
            ("dense", dense(n), dense(n)),
        ] {
            g.bench_with_input(
                BenchmarkId::new(format!("ours/{shape}"), n),
                &(&a, &b),
                |bch, (a, b)| bch.iter(|| matmul(black_box(a), black_box(b))),
            );
            g.bench_with_input(
                BenchmarkId::new(format!("nalgebra/{shape}"), n),
                &(&a, &b),
                |bch, (a, b)| bch.iter(|| black_box(*a) * black_box(*b)),
            );
        }
    }
    g.finish();
}

fn bench_congruence(c: &mut Criterion) {
    let mut g = c.benchmark_group("congruence");
    for n in SIZES {
        // L^-1 K L^-T with L^-1 from a banded M: what the modal solver forms.
        let l_inv = lower_inverse_transposed(&cholesky(&mass(n), 0.0).unwrap())
            .unwrap()
            .transpose();
        let k = stiffness(n);
        g.bench_with_input(BenchmarkId::new("ours", n), &(&l_inv, &k), |b, (l, k)| {
            b.iter(|| Factor::new(black_box(l)).congruence(black_box(k)))
        });
        g.bench_with_input(
            BenchmarkId::new("nalgebra", n),
            &(&l_inv, &k),
            |b, (l, k)| b.iter(|| symmetric_part(&(black_box(*l) * black_box(*k) * l.transpose()))),
        );
    }
    g.finish();
}

fn bench_symmetrized(c: &mut Criterion) {
    let mut g = c.benchmark_group("symmetrized");
    for n in SIZES {
        let k = stiffness(n);
        g.bench_with_input(BenchmarkId::new("ours", n), &k, |b, k| {
            b.iter(|| symmetrized(black_box(k)).nrows())
        });
        g.bench_with_input(BenchmarkId::new("nalgebra", n), &k, |b, k| {
            b.iter(|| symmetric_part(black_box(k)).nrows())
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    bench_cholesky,
    bench_lower_inverse,
    bench_lu,
    bench_matmul,
    bench_congruence,
    bench_symmetrized
);
criterion_main!(benches);
