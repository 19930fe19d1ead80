//! Calibration: Levenberg-Marquardt fits from 30 % off, with the exact Jacobian and with a
//! forward-difference one (`docs/performance.md`, "Calibration").
//!
//! * two-mass: a two-mass seated model (a mass moving with the seat, two on springs and
//!   dampers to it), its two springs and two dampers fitted to 200 points of apparent mass,
//!   modulus and phase, computed by its closed form;
//! * 9-DOF: the thesis's 9-DOF model with its dampers (`seated-lumped-backrest-damped`),
//!   five springs fitted to its own pelvis, torso and head transmissibilities (120 points
//!   each, modulus and phase);
//! * 9-DOF undamped: the same with `thesis-9dof`, whose direct fit stops in a local minimum
//!   and whose frequency continuation converges.

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib::Model;
use humanvib::fit::{DataSet, FitOptions, Jacobian, fit_from};
use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
use humanvib::model_file::{self, FileModel};
use humanvib::nalgebra::Complex;
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
use std::hint::black_box;

/// The model of `runtime/src/fit/tests.rs`.
const TWO_MASS: &str = include_str!("../tests/data/two-mass.hvm");

fn set(path: &str, quantity: Quantity, points: Vec<MeasuredPoint>) -> DataSet {
    let measured = match quantity {
        Quantity::ApparentMass => MeasuredQuantity::ApparentMass,
        _ => MeasuredQuantity::Transmissibility,
    };
    DataSet {
        measured: MeasuredSet {
            path: path.into(),
            quantity: measured,
            points,
            comments: vec![],
        },
        input: Excitation::new(["seat"], Axis::Z),
        quantity,
    }
}

fn point(f: f64, h: Complex<f64>) -> MeasuredPoint {
    MeasuredPoint {
        frequency_hz: f,
        modulus: h.norm(),
        phase_deg: Some(h.arg().to_degrees()),
        sd: None,
        weight: None,
        sd_phase_deg: None,
    }
}

/// The two-mass model, its data and the start.
fn two_mass() -> (FileModel, Vec<DataSet>, Vec<f64>, [&'static str; 4]) {
    let model = model_file::from_str(TWO_MASS, "two.hvm").unwrap().remove(0);
    let points = (0..200)
        .map(|i| {
            let f = 0.5 * 40f64.powf(i as f64 / 199.0);
            let w = std::f64::consts::TAU * f;
            let branch = |m: f64, k: f64, c: f64| {
                Complex::new(k, w * c) * m / Complex::new(k - w * w * m, w * c)
            };
            point(
                f,
                6.0 + branch(30.0, 35e3, 900.0) + branch(15.0, 120e3, 700.0),
            )
        })
        .collect();
    let mut start: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    for (n, j) in [2, 5, 3, 6].into_iter().enumerate() {
        start[j] *= if n % 2 == 0 { 1.3 } else { 0.7 };
    }
    let data = vec![set("am.csv", Quantity::ApparentMass, points)];
    (model, data, start, ["k1", "k2", "c1", "c2"])
}

/// The 9-DOF model `name`, its own transmissibilities and the start.
fn nine_dof(name: &str) -> (FileModel, Vec<DataSet>, Vec<f64>, [&'static str; 5]) {
    let text = include_str!("../../examples/models/thesis-seated.hvm");
    let model = model_file::from_str(text, "thesis-seated.hvm")
        .unwrap()
        .into_iter()
        .find(|m| m.info().name == name)
        .unwrap();
    let system = DampedSystem::new(&model.linear_system(), Damping::Model).unwrap();
    let grid = FrequencyGrid::log(1.0, 60.0, 120).unwrap();
    let input = Input::Support(Excitation::new(["seat"], Axis::Z));
    let data = ["head_z", "pelvis_z", "upper_torso_z"]
        .iter()
        .map(|o| {
            let q = Quantity::Transmissibility {
                output: (*o).into(),
            };
            let t = system
                .frequency_response(&input, &q, &grid, Method::Direct)
                .unwrap();
            let pts = t
                .frequency_hz
                .iter()
                .zip(&t.values)
                .map(|(&f, &h)| point(f, h))
                .collect();
            set(o, q, pts)
        })
        .collect();
    let free = ["k2v", "k32", "k42", "k54", "k4v"];
    let mut start: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    for (n, name) in free.iter().enumerate() {
        start[model.parameter_index(name).unwrap()] *= if n % 2 == 0 { 1.3 } else { 0.7 };
    }
    (model, data, start, free)
}

/// Seconds per call of `f`, the best of 5 runs of 200 calls: the statistic
/// `fit_scipy.py` reports, for a comparison on equal terms on a machine whose speed varies.
fn best_of_runs(mut f: impl FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let t = std::time::Instant::now();
            for _ in 0..200 {
                f();
            }
            t.elapsed().as_secs_f64() / 200.0
        })
        .fold(f64::INFINITY, f64::min)
}

fn bench_fit(c: &mut Criterion) {
    let mut group = c.benchmark_group("fit");
    let (m2, d2, s2, f2) = two_mass();
    let (m9, d9, s9, f9) = nine_dof("seated-lumped-backrest-damped");
    for (kind, jac) in [
        ("exact", Jacobian::Exact),
        ("fd", Jacobian::ForwardDifference),
    ] {
        let options = FitOptions {
            jacobian: jac,
            ..FitOptions::default()
        };
        let r = fit_from(&m2, &s2, &f2, &[], &d2, &options).unwrap();
        eprintln!(
            "two-mass {kind}: {} iterations, {} evaluations, {:?}; {:.3} ms a fit, the best of \
             5 runs of 200 (what fit_scipy.py reports)",
            r.iterations,
            r.evaluations,
            r.stop,
            best_of_runs(|| {
                black_box(fit_from(black_box(&m2), &s2, &f2, &[], &d2, &options).unwrap());
            }) * 1e3
        );
        group.bench_function(format!("two-mass-4-params/{kind}"), |b| {
            b.iter(|| fit_from(black_box(&m2), &s2, &f2, &[], &d2, &options).unwrap())
        });
        let r = fit_from(&m9, &s9, &f9, &[], &d9, &options).unwrap();
        eprintln!(
            "9-DOF {kind}: {} iterations, {} evaluations, {:?}",
            r.iterations, r.evaluations, r.stop
        );
        group.bench_function(format!("9dof-5-springs/{kind}"), |b| {
            b.iter(|| fit_from(black_box(&m9), &s9, &f9, &[], &d9, &options).unwrap())
        });
    }
    // The undamped model: the direct fit stops in a local minimum, the frequency
    // continuation gets there.
    let (mu, du, su, fu) = nine_dof("thesis-9dof");
    let options = FitOptions::default();
    let r = fit_from(&mu, &su, &fu, &[], &du, &options).unwrap();
    eprintln!(
        "9-DOF undamped: {} iterations, {} evaluations, {} bands, {:?}",
        r.iterations, r.evaluations, r.bands, r.stop
    );
    group.sample_size(10);
    group.bench_function("9dof-undamped-5-springs/exact", |b| {
        b.iter(|| fit_from(black_box(&mu), &su, &fu, &[], &du, &options).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench_fit);
criterion_main!(benches);
