//! Cost of `humanvib::simulate`: a cart carrying a double pendulum (large motion, 3
//! coordinates), the right-hand side of `thesis-11dof` per evaluation, 10 s of
//! `thesis-11dof` under a seat sine, and chains of 10, 30 and 100 links (how the cost grows
//! with the coordinates; model files, so through the interpreter).
//!
//! Run with `cargo bench -p humanvib-models --bench simulate`. Results and targets are in
//! `docs/performance.md`, "Simulation".

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib::motion::MotionState;
use humanvib::response::{Axis, Excitation, Sine};
use humanvib::simulate::{Initial, SimulateOptions, SupportInput, SupportMotion, simulate};
use humanvib::{Model, human_model};
use humanvib_models::thesis::Thesis11Dof;
use nalgebra::{DMatrix, DVector};
use std::hint::black_box;
use std::time::Duration;

human_model!(file = "../examples/simulation/cart-pendulum.hvm");

/// A chain of `n` equal links (1 kg point masses on 0.1 m links, absolute angles) hanging
/// from a pivot, as model text.
fn chain_text(n: usize) -> String {
    let coords: Vec<String> = (1..=n).map(|i| format!("th{i}: angle")).collect();
    let bodies: Vec<String> = (1..=n).map(|i| format!("b{i}: point(m);")).collect();
    let joints: Vec<String> = (1..=n)
        .map(|i| {
            let parent = if i == 1 {
                "pivot".to_string()
            } else {
                format!("b{} at (0 m, -l)", i - 1)
            };
            format!("j{i}: pin(th{i}, absolute) from {parent} to b{i}, centre (0 m, -l);")
        })
        .collect();
    format!(
        "pub model Chain{n} {{ parameters {{ m = 1 kg; l = 0.1 m; }} gravity 9.81 m/s^2 along -z; \
         coordinates {{ {} }} supports {{ pivot }} bodies {{ {} }} joints {{ {} }} }}",
        coords.join(", "),
        bodies.join(" "),
        joints.join(" ")
    )
}

/// Runs `f` once and prints its wall time: for runs too long for criterion's repetitions.
fn timed(what: &str, f: impl FnOnce() -> humanvib::simulate::Stats) {
    let start = std::time::Instant::now();
    let stats = f();
    println!(
        "{what}: {:.3} s once; {stats:?}",
        start.elapsed().as_secs_f64()
    );
}

fn cart(c: &mut Criterion) {
    let options = SimulateOptions {
        initial: vec![
            Initial::value("th1", 60f64.to_radians()),
            Initial::value("th2", -30f64.to_radians()),
        ],
        rtol: 1e-8,
        atol: 1e-10,
        output_step: Some(0.01),
        ..SimulateOptions::new(10.0)
    };
    let still = SupportInput::still();
    let run = simulate(&CartPendulum, &still, &options).unwrap();
    println!("cart-pendulum 10 s at rtol 1e-8: {:?}", run.stats);
    let mut g = c.benchmark_group("simulate");
    g.sample_size(10);
    g.bench_function("cart_double_pendulum_10s_rtol_1e-8", |b| {
        b.iter(|| simulate(black_box(&CartPendulum), &still, &options).unwrap())
    });
    g.finish();
}

fn thesis(c: &mut Criterion) {
    let info = Thesis11Dof.info();
    let (n, s) = (info.dof(), info.support_vars());
    let (q, qd) = (vec![1e-3; n], vec![1e-2; n]);
    let (u, ud, udd) = (vec![1e-3; s], vec![1e-2; s], vec![0.1; s]);
    let state = MotionState {
        q: &q,
        qd: &qd,
        u: &u,
        ud: &ud,
        udd: &udd,
    };
    let (mut mass, mut force) = (DMatrix::zeros(n, n), DVector::zeros(n));
    let mut g = c.benchmark_group("simulate");
    g.bench_function("thesis11_rhs_motion_into", |b| {
        b.iter(|| {
            Thesis11Dof
                .motion_into(black_box(&state), &mut mass, &mut force)
                .unwrap()
        })
    });
    // The power flows a run with moving supports or dampers evaluates beside each
    // right-hand side, for the energy balance.
    g.bench_function("thesis11_power", |b| {
        b.iter(|| Thesis11Dof.power(black_box(&state), &qd).unwrap())
    });
    let input = SupportInput {
        excitation: Excitation::new(["seat"], Axis::Z),
        motion: SupportMotion::Sine(Sine::hz(4.0).amplitude(1.0)),
    };
    let options = SimulateOptions {
        rtol: 1e-8,
        atol: 1e-10,
        ..SimulateOptions::new(10.0)
    };
    // Criterion's repetitions of this run (about 0.3 s each) are left out by default;
    // `THESIS_CRITERION=1` runs them.
    timed("thesis-11dof 10 s seat sine at rtol 1e-8", || {
        simulate(&Thesis11Dof, &input, &options).unwrap().stats
    });
    if std::env::var("THESIS_CRITERION").is_ok() {
        g.sample_size(10);
        g.bench_function("thesis11_seat_sine_10s_rtol_1e-8", |b| {
            b.iter(|| simulate(black_box(&Thesis11Dof), &input, &options).unwrap())
        });
    }
    g.finish();
}

fn chains(c: &mut Criterion) {
    let mut g = c.benchmark_group("simulate_chain");
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(100));
    for n in [10, 30, 100] {
        let model = humanvib::model_file::from_str(&chain_text(n), "chain.hvm")
            .unwrap()
            .remove(0);
        let (q, zeros, rest) = (vec![0.3; n], vec![0.0; n], [0.0; 2]);
        let state = MotionState {
            q: &q,
            qd: &zeros,
            u: &rest,
            ud: &rest,
            udd: &rest,
        };
        g.bench_function(format!("rhs_{n}_links"), |b| {
            b.iter(|| model.motion(black_box(&state)).unwrap())
        });
        let options = SimulateOptions {
            initial: vec![Initial::value("th1", 30f64.to_radians())],
            rtol: 1e-8,
            atol: 1e-10,
            ..SimulateOptions::new(
                std::env::var("CHAIN_SECONDS")
                    .ok()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(5.0),
            )
        };
        if n <= 10 || std::env::var("CHAIN_ALL").is_ok() {
            timed(
                &format!("chain of {n} links, {} s", options.duration),
                || {
                    simulate(&model, &SupportInput::still(), &options)
                        .unwrap()
                        .stats
                },
            );
        }
    }
    g.finish();
}

criterion_group!(benches, cart, thesis, chains);
criterion_main!(benches);
