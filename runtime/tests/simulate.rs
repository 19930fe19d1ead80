//! Tests of `humanvib::simulate` against truths derived independently of the program: the
//! exact period of a pendulum at large amplitude (elliptic integral by the
//! arithmetic-geometric mean), a double pendulum's hand-derived equations integrated here by
//! fixed-step RK4, the conservation of energy, and the errors of runs that blow up.

use std::f64::consts::PI;

use humanvib::human_model;
use humanvib::response::{Axis, Excitation, Record};
use humanvib::simulate::{
    Initial, Integrator, SimulateError, SimulateOptions, Simulation, SupportInput, SupportMotion,
    simulate,
};

const G: f64 = 9.81;

#[path = "common/pendulums.rs"]
mod pendulums;
use pendulums::Pendulum;

human_model! {
    /// A double pendulum of point masses, both angles absolute (from hanging down).
    pub model Double {
        parameters { m1 = 1 kg; m2 = 0.5 kg; l1 = 1 m; l2 = 0.7 m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th1: angle, th2: angle }
        supports { pivot }
        bodies { a: point(m1); b: point(m2); }
        joints {
            j1: pin(th1, absolute) from pivot to a, centre (0 m, -l1);
            j2: pin(th2, absolute) from a at (0 m, -l1) to b, centre (0 m, -l2);
        }
    }
}

human_model! {
    /// A mass on a spring, standing on the floor.
    pub model Bouncer {
        parameters { m = 70 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z }
        supports { floor }
        bodies { body: point(m) at (0 m, z); }
        springs { k: body.z - floor.z; }
    }
}

/// The largest departure of the run's total energy from its start value, J.
fn energy_drift(run: &Simulation) -> f64 {
    let e0 = run.energy[0];
    run.energy
        .iter()
        .map(|e| (e - e0).abs())
        .fold(0.0, f64::max)
}

/// The complete elliptic integral of the first kind, `K(k) = π / (2 agm(1, sqrt(1 - k²)))`.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0, (1.0 - k * k).sqrt());
    while (a - b).abs() > 1e-16 * a {
        (a, b) = ((a + b) / 2.0, (a * b).sqrt());
    }
    PI / (2.0 * a)
}

/// The times where coordinate `i` crosses zero, located by bisection on the cubic Hermite
/// interpolant of its values and rates between reported times.
fn zero_crossings(run: &Simulation, i: usize) -> Vec<f64> {
    let (t, q, v) = (&run.time, &run.coordinates[i], &run.rates[i]);
    let mut crossings = Vec::new();
    for k in 1..t.len() {
        if q[k - 1].signum() == q[k].signum() {
            continue;
        }
        let h = t[k] - t[k - 1];
        let at = |s: f64| {
            let (s2, s3) = (s * s, s * s * s);
            (2.0 * s3 - 3.0 * s2 + 1.0) * q[k - 1]
                + (s3 - 2.0 * s2 + s) * h * v[k - 1]
                + (-2.0 * s3 + 3.0 * s2) * q[k]
                + (s3 - s2) * h * v[k]
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = (lo + hi) / 2.0;
            if at(mid).signum() == at(lo).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        crossings.push(t[k - 1] + h * lo);
    }
    crossings
}

fn released(coordinates: &[(&str, f64)], duration: f64) -> SimulateOptions {
    SimulateOptions {
        initial: coordinates
            .iter()
            .map(|(c, v)| Initial::value(c, *v))
            .collect(),
        output_step: Some(1e-2),
        ..SimulateOptions::new(duration)
    }
}

#[test]
fn a_pendulum_released_at_120_degrees_has_the_elliptic_period() {
    let run = simulate(
        &Pendulum,
        &SupportInput::still(),
        &released(&[("th", 2.0 * PI / 3.0)], 3.0),
    )
    .unwrap();
    let period = 4.0 * (1.0 / G).sqrt() * elliptic_k((PI / 3.0).sin());
    // Down through zero at T/4, back up through zero at 3T/4.
    let c = zero_crossings(&run, 0);
    assert_eq!(c.len(), 2, "{c:?}");
    let measured = 2.0 * (c[1] - c[0]);
    assert!(
        (measured - period).abs() < 1e-6 * period,
        "{measured} vs {period}"
    );
    // The output is the bob's x, as written: l sin th.
    for k in 0..run.time.len() {
        assert!((run.outputs[0][k] - run.coordinates[0][k].sin()).abs() < 1e-14);
    }
}

#[test]
fn undamped_energy_drifts_less_than_1e_7_over_100_periods() {
    // The bouncer at 3.5 Hz, released 1 cm above its rest: 100 periods in 28.6 s.
    let period = 2.0 * PI * (70.0f64 / 35_000.0).sqrt();
    let rest = -70.0 * G / 35_000.0;
    let options = SimulateOptions {
        output_step: Some(period / 4.0),
        ..released(&[("z", rest + 0.01)], 100.0 * period)
    };
    let run = simulate(&Bouncer, &SupportInput::still(), &options).unwrap();
    let drift = energy_drift(&run);
    // Relative to the energy of the oscillation, 1/2 k (1 cm)^2 = 1.75 J.
    assert!(drift < 1e-7 * 1.75, "drift {drift:e} J; {:?}", run.stats);
    // And the pendulum at 120 degrees over 100 periods, relative to m g l.
    let t = 4.0 * (1.0 / G).sqrt() * elliptic_k((PI / 3.0).sin());
    let options = SimulateOptions {
        output_step: Some(t / 4.0),
        ..released(&[("th", 2.0 * PI / 3.0)], 100.0 * t)
    };
    let run = simulate(&Pendulum, &SupportInput::still(), &options).unwrap();
    let drift = energy_drift(&run);
    assert!(drift < 1e-7 * G, "drift {drift:e} J; {:?}", run.stats);
}

/// The double pendulum's equations by hand (point masses, absolute angles from hanging
/// down): `(m1 + m2) l1 a1 + m2 l2 cos(d) a2 = -m2 l2 w2² sin(d) - (m1 + m2) g sin th1`,
/// `l1 cos(d) a1 + l2 a2 = l1 w1² sin(d) - g sin th2`, with `d = th1 - th2`.
fn double_rhs(y: [f64; 4]) -> [f64; 4] {
    let (m1, m2, l1, l2) = (1.0, 0.5, 1.0, 0.7);
    let [th1, th2, w1, w2] = y;
    let d = th1 - th2;
    let (a11, a12, b1) = (
        (m1 + m2) * l1,
        m2 * l2 * d.cos(),
        -m2 * l2 * w2 * w2 * d.sin() - (m1 + m2) * G * th1.sin(),
    );
    let (a21, a22, b2) = (l1 * d.cos(), l2, l1 * w1 * w1 * d.sin() - G * th2.sin());
    let det = a11 * a22 - a12 * a21;
    [
        w1,
        w2,
        (b1 * a22 - a12 * b2) / det,
        (a11 * b2 - a21 * b1) / det,
    ]
}

#[test]
fn a_double_pendulum_follows_its_hand_derived_equations() {
    let (th1, th2) = (60f64.to_radians(), -30f64.to_radians());
    let run = simulate(
        &Double,
        &SupportInput::still(),
        &released(&[("th1", th1), ("th2", th2)], 1.0),
    )
    .unwrap();
    // Classical RK4 with 1e-4 s steps: its error is far below 1e-9 here.
    let mut y = [th1, th2, 0.0, 0.0];
    let h = 1e-4;
    for step in 0..=10_000 {
        if step % 100 == 0 {
            let k = step / 100;
            for (i, want) in y.iter().enumerate() {
                let got = if i < 2 {
                    run.coordinates[i][k]
                } else {
                    run.rates[i - 2][k]
                };
                assert!(
                    (got - want).abs() < 1e-6,
                    "t = {}: y[{i}] {got} vs {want}",
                    run.time[k]
                );
            }
        }
        let add = |a: [f64; 4], b: [f64; 4], s: f64| std::array::from_fn(|i| a[i] + s * b[i]);
        let k1 = double_rhs(y);
        let k2 = double_rhs(add(y, k1, h / 2.0));
        let k3 = double_rhs(add(y, k2, h / 2.0));
        let k4 = double_rhs(add(y, k3, h));
        y = std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
}

#[test]
fn the_trapezoidal_method_follows_the_same_pendulum() {
    let options = SimulateOptions {
        method: Integrator::Trapezoid,
        rtol: 1e-6,
        ..released(&[("th1", 1.0), ("th2", -0.5)], 1.0)
    };
    let implicit = simulate(&Double, &SupportInput::still(), &options).unwrap();
    let explicit = simulate(
        &Double,
        &SupportInput::still(),
        &released(&[("th1", 1.0), ("th2", -0.5)], 1.0),
    )
    .unwrap();
    for i in 0..2 {
        let d = implicit.coordinates[i].last().unwrap() - explicit.coordinates[i].last().unwrap();
        assert!(d.abs() < 1e-4, "th{}: {d:e}", i + 1);
    }
}

#[test]
fn a_file_model_simulates_as_its_generated_twin() {
    let file = humanvib::model_file::of_model(&Pendulum).unwrap();
    let options = released(&[("th", 2.0)], 1.0);
    let a = simulate(&file, &SupportInput::still(), &options).unwrap();
    let b = simulate(&Pendulum, &SupportInput::still(), &options).unwrap();
    assert_eq!(a.time, b.time);
    for k in 0..a.time.len() {
        assert!((a.coordinates[0][k] - b.coordinates[0][k]).abs() < 1e-12);
        assert!((a.energy[k] - b.energy[k]).abs() < 1e-12);
    }
}

#[test]
fn a_run_that_overflows_stops_naming_the_time_and_the_culprit() {
    // The floor's acceleration ramps to 1e308 m/s^2 from 0.5 s to 0.6 s: its motion
    // overflows, and the run stops at the last finite state, naming the support.
    let record = Record::new(vec![0.0, 0.5, 0.6], vec![0.0, 0.0, 1e308]).unwrap();
    let input = SupportInput {
        excitation: Excitation::new(["floor"], Axis::Z),
        motion: SupportMotion::Record(record),
    };
    let e = simulate(&Bouncer, &input, &SimulateOptions::new(1.0)).unwrap_err();
    match &e {
        SimulateError::NotFinite {
            time_s,
            component,
            model,
        } => {
            assert!((0.49..0.6).contains(time_s), "{e}");
            assert_eq!(component, "support floor.z", "{e}");
            assert_eq!(*model, "bouncer");
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("at t = 0.5"), "{e}");
    // A coordinate whose spring force overflows at the start is named, with its rate (the
    // acceleration is what is not finite).
    let options = SimulateOptions {
        initial: vec![Initial::value("z", 1e305)],
        ..SimulateOptions::new(1.0)
    };
    let e = simulate(&Bouncer, &SupportInput::still(), &options);
    let e = e.unwrap_err();
    assert!(
        e.to_string()
            .contains("`z'` became non-finite at t = 0.000000 s"),
        "{e}"
    );
}

#[test]
fn given_times_are_reported_and_no_others() {
    let options = SimulateOptions {
        times: Some(vec![0.25, 0.5, 1.0]),
        ..released(&[("th", 0.1)], 1.0)
    };
    let run = simulate(&Pendulum, &SupportInput::still(), &options).unwrap();
    assert_eq!(run.time, [0.25, 0.5, 1.0]);
    assert_eq!(run.coordinate("th").unwrap().len(), 3);
    assert_eq!(run.output("bob_x").unwrap().len(), 3);
}

#[test]
fn bad_options_and_names_are_refused_by_name() {
    let still = SupportInput::still();
    let e = simulate(&Pendulum, &still, &released(&[("phi", 1.0)], 1.0)).unwrap_err();
    assert!(
        e.to_string()
            .contains("no coordinate `phi`; its coordinates are: th"),
        "{e}"
    );
    let refusal = |o: SimulateOptions| simulate(&Pendulum, &still, &o).unwrap_err().to_string();
    let e = refusal(SimulateOptions {
        rtol: 0.0,
        ..SimulateOptions::new(1.0)
    });
    assert!(e.contains("`rtol`"), "{e}");
    let e = refusal(SimulateOptions {
        times: Some(vec![0.5, 0.2]),
        ..SimulateOptions::new(1.0)
    });
    assert!(e.contains("`times[1]`"), "{e}");
    let input = SupportInput {
        excitation: Excitation::new(["seat"], Axis::Z),
        motion: SupportMotion::Sine(humanvib::response::Sine::hz(1.0).amplitude(1.0)),
    };
    let e = simulate(&Pendulum, &input, &SimulateOptions::new(1.0)).unwrap_err();
    assert!(e.to_string().contains("seat"), "{e}");
}
