//! Springs with nonlinear laws (`quadratic`, `cubic`, `gap`, `contact`) against truths
//! derived here: a polynomial spring's tangent stiffness at its equilibrium by central
//! differences of the force law written out in the test, a mass dropped onto a contact
//! spring (contact time and rebound height from the closed form of a harmonic arc under
//! gravity, which is half a period pi sqrt(m/k) without it), a kink refused by name, and the terms' compile-time checks.

use std::f64::consts::PI;

use humanvib::human_model;
use humanvib::simulate::{Initial, SimulateOptions, SupportInput, Switch, simulate};
use humanvib::{Model, model_file};

const G: f64 = 9.81;

// A mass on a progressive spring, standing on the floor.
human_model!(file = "tests/data/progressive.hvm");

human_model! {
    /// A mass resting on a contact spring (it only pushes): dropped, it bounces.
    pub model Drop {
        parameters { m = 2 kg; k = 2 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z }
        supports { floor }
        bodies { body: point(m) at (0 m, z); }
        springs { k: body.z - floor.z, contact; }
    }
}

/// The force law as the language reference states it, written out here.
fn force(s: f64) -> f64 {
    let (k, k2, k3) = (40e3, 100e3, 50e6);
    k * s + k2 * s * s + k3 * s * s * s
}

#[test]
fn polynomial_tangent_stiffness_is_the_force_laws_slope_at_equilibrium() {
    // The equilibrium: F(s) = -m g, by bisection on the monotonic law.
    let (mut lo, mut hi) = (-1.0, 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if force(mid) + 80.0 * G > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let s0 = 0.5 * (lo + hi);
    let h = 1e-6;
    let slope = (force(s0 + h) - force(s0 - h)) / (2.0 * h);
    let sys = ProgressiveParams::default().linearize().unwrap();
    assert!((Progressive::EQUILIBRIUM[0] - s0).abs() < 1e-12, "{s0}");
    let k = sys.stiffness[(0, 0)];
    assert!((k - slope).abs() < 1e-8 * slope, "{k} against {slope}");
    // Stiffer than the linear term alone: the law is progressive in compression here.
    assert!(k > 40e3 * 1.05);
    assert_eq!(Progressive::STIFFNESS[(0, 0)], k);
}

/// The contact time of a mass meeting a spring at speed v0 under gravity: on the spring it
/// moves harmonically (omega^2 = k/m) about its static deflection g/omega^2, from and back
/// to zero compression, which takes (pi + 2 atan(g / (omega v0))) / omega; without gravity
/// half a period, pi sqrt(m/k).
fn contact_time(m: f64, k: f64, v0: f64) -> f64 {
    let w = (k / m).sqrt();
    (PI + 2.0 * (G / (w * v0)).atan()) / w
}

#[test]
fn a_dropped_mass_leaves_the_contact_and_returns_to_its_height() {
    let (m, k, h) = (2.0, 2000.0, 0.05);
    let fall = (2.0 * h / G).sqrt();
    let v0 = (2.0 * G * h).sqrt();
    let leaves = fall + contact_time(m, k, v0);
    let back = leaves + fall;
    let mut options = SimulateOptions::new(back);
    options.initial = vec![Initial::value("z", h)];
    options.times = Some(vec![0.0, fall, leaves, back]);
    let run = simulate(&Drop, &SupportInput::still(), &options).unwrap();
    let z = &run.coordinates[0];
    let v = &run.rates[0];
    // Free fall to the spring: exactly the parabola.
    assert!(z[1].abs() < 1e-12, "{}", z[1]);
    // It leaves the spring at the closed form's time, moving up at v0 ...
    assert!(z[2].abs() < 1e-10, "at {leaves}: z = {}", z[2]);
    assert!((v[2] - v0).abs() < 1e-9 * v0, "{} against {v0}", v[2]);
    // The run reports the impact and the separation, located in their steps.
    let events: Vec<_> = run
        .events
        .iter()
        .map(|e| (e.spring.as_str(), e.switch, e.time))
        .collect();
    assert_eq!(events.len(), 2, "{events:?}");
    assert_eq!((events[0].0, events[0].1), ("k", Switch::Impact));
    assert_eq!((events[1].0, events[1].1), ("k", Switch::Separation));
    assert!(
        (events[0].2 - fall).abs() < 1e-9,
        "{events:?} against {fall}"
    );
    assert!(
        (events[1].2 - leaves).abs() < 1e-9,
        "{events:?} against {leaves}"
    );
    // ... and is back at its drop height, at rest, energy conserved.
    assert!((z[3] - h).abs() < 1e-8 * h, "{}", z[3]);
    let e0 = run.energy[0];
    for e in &run.energy {
        assert!((e - e0).abs() < 1e-8 * m * G * h, "{e} against {e0}");
    }
}

#[test]
fn an_operating_point_on_a_kink_is_refused_by_name() {
    let text = "model Resting {
        parameters { m = 2 kg; k = 2 kN/m; k_soft = 5 kN/m; }
        coordinates { z }
        supports { floor }
        bodies { body: point(m) at (0 m, z); }
        springs {
            k_soft: body.z - floor.z;
            stop: body.z - floor.z, stiffness k, gap 0 m, contact;
        }
    }";
    let err = model_file::from_str(text, "resting.hvm")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("spring `stop` is on a kink of its law at the operating point"),
        "{err}"
    );
    assert!(err.contains("resting.hvm:8:13"), "{err}");
}

#[test]
fn the_terms_are_checked_where_they_are_written() {
    let model = |springs: &str| {
        format!(
            "model M {{
        parameters {{ m = 2 kg; k = 2 kN/m; }}
        gravity 9.81 m/s^2 along -z;
        coordinates {{ z }}
        supports {{ floor }}
        bodies {{ body: point(m) at (0 m, z); }}
        springs {{ {springs} }}
    }}"
        )
    };
    let err = |springs: &str| {
        model_file::from_str(&model(springs), "m.hvm")
            .unwrap_err()
            .to_string()
    };
    let springs = "k: body.z - floor.z, cubic 3 N/m;";
    let e = err(springs);
    let line = model(springs).lines().nth(6).unwrap().to_string();
    let column = line.find("3 N/m").unwrap() + 1;
    assert!(e.contains(&format!("m.hvm:7:{column}")), "{e}");
    assert!(
        e.contains("the cubic coefficient of spring `k` acts on a length, so it is in"),
        "{e}"
    );
    let e = err("k: body.z - floor.z, gap -1 mm;");
    assert!(
        e.contains("the gap of spring `k` must be finite and not negative, but it is -0.001 m"),
        "{e}"
    );
    let e = err("k: body.z - floor.z, gap 1 mm, gap 2 mm;");
    assert!(e.contains("`gap` is written twice"), "{e}");
    let e = err("k: body.z - floor.z, hard;");
    assert!(
        e.contains("expected `stiffness EXPR`, `quadratic EXPR`, `cubic EXPR`, `gap EXPR` or `contact` after the stretch"),
        "{e}"
    );
}

#[test]
fn generated_and_file_models_agree() {
    let file = &model_file::from_path("tests/data/progressive.hvm").unwrap()[0];
    let a = file.linear_system().stiffness[(0, 0)];
    assert_eq!(a, Progressive::STIFFNESS[(0, 0)]);
    let mut options = SimulateOptions::new(0.5);
    options.initial = vec![Initial::value("z", 0.02)];
    let x = simulate(file, &SupportInput::still(), &options).unwrap();
    let y = simulate(&Progressive, &SupportInput::still(), &options).unwrap();
    let last = x.time.len() - 1;
    assert!((x.coordinates[0][last] - y.coordinates[0][last]).abs() < 1e-12);
}
