//! Benchmark of the frequency responses: a 10,000-frequency sweep of a damped 11-DOF
//! seated-body system shaped like the thesis's (masses of its Table 3.7, springs of its
//! Table 3.6, both arms a double pendulum hanging from the upper torso), with Rayleigh
//! damping. Targets: modal superposition below 1 ms, direct solution below 20 ms.
//!
//! The matrices are assembled here from the energies: `humanvib-models` depends on this
//! crate, so the bench cannot use it.

use std::borrow::Cow;
use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity, Signal, Sine,
    TimeInput, TimeOptions,
};
use humanvib::{CoordinateKind, LinearSystem, Matrices, ModelInfo};
use nalgebra::{DMatrix, DVector};

const INFO: ModelInfo = ModelInfo {
    name: Cow::Borrowed("thesis-like-11dof"),
    description: Cow::Borrowed("an 11-DOF seated body on a seat, a backrest and the floor"),
    coordinates: Cow::Borrowed(&[
        Cow::Borrowed("z1"),
        Cow::Borrowed("x1"),
        Cow::Borrowed("z2"),
        Cow::Borrowed("x2"),
        Cow::Borrowed("z3"),
        Cow::Borrowed("x3"),
        Cow::Borrowed("z4"),
        Cow::Borrowed("x4"),
        Cow::Borrowed("z5"),
        Cow::Borrowed("th1"),
        Cow::Borrowed("th2"),
    ]),
    kinds: Cow::Borrowed(&[
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Length,
        CoordinateKind::Angle,
        CoordinateKind::Angle,
    ]),
    supports: Cow::Borrowed(&[
        Cow::Borrowed("seat"),
        Cow::Borrowed("backrest"),
        Cow::Borrowed("floor"),
    ]),
    springs: Cow::Borrowed(&[]),
    outputs: Cow::Borrowed(&[
        Cow::Borrowed("head_z"),
        Cow::Borrowed("pelvis_z"),
        Cow::Borrowed("upper_torso_x"),
    ]),
    operating_point: Cow::Borrowed(&[0.0; 11]),
    declared_point: Cow::Borrowed(&[0.0; 11]),
    settle: false,
    spring_kinds: Cow::Borrowed(&[]),
    spring_forces: Cow::Borrowed(&[]),
    allow_free_modes: false,
};

/// The 11-DOF system: full `[q; u]` matrices from `T` and `V`, then split into blocks.
fn thesis_like_system() -> LinearSystem {
    let (n, v) = (11, 6);
    let size = n + v;
    // Support columns: seat (x, z), backrest (x, z), floor (x, z).
    let (seat_x, seat_z, back_x, back_z, floor_x, floor_z) = (11, 12, 13, 14, 15, 16);
    let (z1, x1, z2, x2, z3, x3, z4, x4, z5, th1, th2) = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10);
    let (m1, m2, m3, m4, m5, m6, m7) = (18.13, 8.06, 9.70, 10.395, 2.80, 2.092, 2.276);
    let (l1, l2, g) = (0.312, 0.389, 9.81);

    let mut mass = DMatrix::<f64>::zeros(size, size);
    let mut add_mass = |m: f64, terms: &[(usize, f64)]| {
        let mut a = DVector::<f64>::zeros(size);
        for &(i, c) in terms {
            a[i] += c;
        }
        mass += &a * a.transpose() * m;
    };
    add_mass(m1, &[(z1, 1.0)]);
    add_mass(m1, &[(x1, 1.0)]);
    add_mass(m2, &[(z2, 1.0)]);
    add_mass(m2, &[(x2, 1.0)]);
    add_mass(m3, &[(z3, 1.0)]);
    add_mass(m3, &[(x3, 1.0)]);
    add_mass(m4, &[(z4, 1.0)]);
    add_mass(m4, &[(x4, 1.0)]);
    add_mass(m5, &[(z5, 1.0)]);
    // Hanging arms, linearized: x6 = x4 + l1/2 th1, x7 = x4 + l1 th1 + l2/2 th2, z6 = z7 = z4.
    add_mass(m6, &[(x4, 1.0), (th1, l1 / 2.0)]);
    add_mass(m6, &[(z4, 1.0)]);
    add_mass(m7, &[(x4, 1.0), (th1, l1), (th2, l2 / 2.0)]);
    add_mass(m7, &[(z4, 1.0)]);

    let mut stiffness = DMatrix::<f64>::zeros(size, size);
    let mut spring = |k: f64, i: usize, j: usize| {
        let mut a = DVector::<f64>::zeros(size);
        a[i] += 1.0;
        a[j] -= 1.0;
        stiffness += &a * a.transpose() * (k * 1e3);
    };
    spring(209.86, z1, floor_z);
    spring(146.91, x1, floor_x);
    spring(2140.37, z2, seat_z);
    spring(1599.42, x2, seat_x);
    spring(327.28, x2, x1);
    spring(578.66, z3, z2);
    spring(714.77, z4, z2);
    spring(456.04, z4, z3);
    spring(1306.99, x3, x4);
    spring(261.90, z5, z4);
    spring(793.07, z4, back_z);
    spring(2642.92, x4, back_x);
    // Gravity on the hanging arms: V = (m6 l1/2 + m7 l1) g th1²/2 + m7 l2/2 g th2²/2.
    stiffness[(th1, th1)] += (m6 * l1 / 2.0 + m7 * l1) * g;
    stiffness[(th2, th2)] += m7 * l2 / 2.0 * g;

    let qq = |m: &DMatrix<f64>| m.view((0, 0), (n, n)).into_owned();
    let qu = |m: &DMatrix<f64>| m.view((0, n), (n, v)).into_owned();
    let uu = |m: &DMatrix<f64>| m.view((n, n), (v, v)).into_owned();
    let mut yq = DMatrix::zeros(3, n);
    yq[(0, z5)] = 1.0;
    yq[(1, z2)] = 1.0;
    yq[(2, x4)] = 1.0;
    LinearSystem {
        info: Arc::new(INFO),
        matrices: Matrices {
            mass: qq(&mass),
            stiffness: qq(&stiffness),
            damping: DMatrix::zeros(n, n),
            support_mass: qu(&mass),
            support_stiffness: qu(&stiffness),
            support_damping: DMatrix::zeros(n, v),
            support_mass_uu: uu(&mass),
            support_stiffness_uu: uu(&stiffness),
            support_damping_uu: DMatrix::zeros(v, v),
            output_coordinates: yq,
            output_supports: DMatrix::zeros(3, v),
        },
    }
}

fn bench_response(c: &mut Criterion) {
    let system = thesis_like_system();
    let damping = Damping::Rayleigh {
        alpha: 2.0,
        beta: 1e-3,
    };
    let damped = DampedSystem::new(&system, damping.clone()).expect("a sound system");
    let grid = FrequencyGrid::log(0.5, 80.0, 10_000).expect("a valid grid");
    let seat = Input::Support(Excitation::new(["seat"], Axis::Z));
    let head = Quantity::Transmissibility {
        output: "head_z".into(),
    };

    c.bench_function("DampedSystem::new 11-DOF, Rayleigh", |b| {
        b.iter(|| DampedSystem::new(black_box(&system), damping.clone()).expect("sound"))
    });
    c.bench_function("sweep 10k, 11-DOF, seat-to-head, modal", |b| {
        b.iter(|| {
            damped
                .frequency_response(&seat, &head, black_box(&grid), Method::Modal)
                .expect("finite")
        })
    });
    c.bench_function("sweep 10k, 11-DOF, seat-to-head, direct", |b| {
        b.iter(|| {
            damped
                .frequency_response(&seat, &head, black_box(&grid), Method::Direct)
                .expect("finite")
        })
    });
    c.bench_function("sweep 10k, 11-DOF, apparent mass, modal", |b| {
        b.iter(|| {
            damped
                .frequency_response(
                    &seat,
                    &Quantity::ApparentMass,
                    black_box(&grid),
                    Method::Modal,
                )
                .expect("finite")
        })
    });

    let sine = TimeInput::Support {
        excitation: Excitation::new(["seat"], Axis::Z),
        acceleration: Signal::Sine(Sine::hz(5.0).amplitude(0.8)),
    };
    let options = TimeOptions {
        time_step: Some(1.0 / 2000.0),
        settle: 5.0,
        ..TimeOptions::new(10.0)
    };
    c.bench_function("newmark 11-DOF, 10 s at 2 kHz, one output", |b| {
        b.iter(|| {
            damped
                .time_response(&sine, &["head_z".into()], black_box(&options))
                .expect("finite")
        })
    });
}

criterion_group!(benches, bench_response);
criterion_main!(benches);
