//! The model's own description against closed forms: positions and their gradients for a
//! point mass, a compound pendulum and a double pendulum, the pins recovered from them, and
//! what the thesis family's springs read against the model file's own text.

mod support;

use humanvib_engine::compile_text;
use humanvib_engine::description::{
    Anchor, BodyKind, Component, Description, ElementKind, JointKind, Read,
};

const THESIS: &str = include_str!("../../../examples/models/thesis-seated.hvm");

fn describe(text: &str) -> Vec<(String, Description)> {
    compile_text(text)
        .expect("the model compiles")
        .members
        .into_iter()
        .map(|m| (m.model.name, m.description))
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

fn all_close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| close(*x, *y))
}

#[test]
fn a_point_mass_moves_along_its_coordinates() {
    let d = &describe(
        r#"pub model P {
            parameters { m = 2 kg; k = 1 kN/m; }
            coordinates { x, z }
            supports { floor }
            bodies { b: point(m) at (x, z); }
            springs { k: b.z - floor.z - 50 cm; kx: b.x - floor.x - 30 cm, stiffness k; }
            dampers { c: b.z - floor.z - 50 cm, damping 3 N*s/m; }
            operating_point { x = 30 cm; z = 50 cm; }
        }"#,
    )[0]
    .1;
    let b = &d.bodies[0];
    assert_eq!(b.name, "b");
    assert_eq!(b.kind, BodyKind::Point);
    assert!(close(b.mass, 2.0));
    assert!(close(b.x, 0.3) && close(b.z, 0.5) && close(b.angle, 0.0));
    assert!(all_close(&b.dx, &[1.0, 0.0]));
    assert!(all_close(&b.dz, &[0.0, 1.0]));
    assert!(all_close(&b.dangle, &[0.0, 0.0]));
    assert!(b.joint.is_none());
    assert_eq!(d.supports, ["floor"]);
    let k = &d.springs[0];
    assert_eq!(k.kind, ElementKind::Translational);
    // Unstretched at the operating point, which is therefore an equilibrium.
    assert!(close(k.constant, 1000.0) && close(k.stretch, 0.0));
    assert!(all_close(&k.gradient, &[0.0, 1.0]));
    assert_eq!(
        k.reads,
        [Read::Body(0, Component::Z), Read::Support(0, Component::Z)]
    );
    assert_eq!(k.ends(), [Anchor::Body(0), Anchor::Support(0)]);
    let c = &d.dampers[0];
    assert_eq!((c.name.as_str(), c.constant), ("c", 3.0));
    assert_eq!(c.reads, k.reads);
}

#[test]
fn a_compound_pendulum_hangs_half_its_length_below_its_pin() {
    // rigid(m, m l^2/12), centre at -l/2 from a pin on the support at rest at the origin.
    let (m, l) = (3.0, 0.8);
    let d = &describe(
        r#"pub model Rod {
            parameters { m = 3 kg; l = 80 cm; }
            gravity 9.81 m/s^2 along -z;
            coordinates { th: angle }
            supports { frame }
            bodies { rod: rigid(m, m * l^2 / 12); }
            joints { pin_a: pin(th) from frame to rod, centre (0 m, -l / 2); }
        }"#,
    )[0]
    .1;
    let b = &d.bodies[0];
    assert_eq!(
        b.kind,
        BodyKind::Rigid {
            inertia: m * l * l / 12.0
        }
    );
    assert!(close(b.x, 0.0) && close(b.z, -l / 2.0));
    assert!(all_close(&b.dx, &[l / 2.0]));
    assert!(all_close(&b.dz, &[0.0]));
    assert!(all_close(&b.dangle, &[1.0]));
    let j = b.joint.as_ref().expect("a pin places the rod");
    assert_eq!((j.name.as_str(), j.kind), ("pin_a", JointKind::Pin));
    assert_eq!((j.parent, j.coordinate), (Anchor::Support(0), 0));
    let (hx, hz) = j.hinge.expect("a pin has a hinge");
    assert!(hx.abs() < 1e-12 && hz.abs() < 1e-12);
}

#[test]
fn a_pendulum_held_at_30_degrees_moves_across_its_arm() {
    // Centre at l (sin th, -cos th) from the pin: d/dth = l (cos th, sin th). Described as
    // declared, at 30 degrees, although it settles from there towards hanging.
    let (l, th) = (0.35, 30f64.to_radians());
    let d = &describe(&support::HELD.replace("operating_point {", "operating_point settle {"))[0].1;
    let b = &d.bodies[0];
    assert!(close(b.x, l * th.sin()) && close(b.z, -l * th.cos()));
    assert!(all_close(&b.dx, &[l * th.cos()]));
    assert!(all_close(&b.dz, &[l * th.sin()]));
    let (hx, hz) = b.joint.as_ref().and_then(|j| j.hinge).expect("a hinge");
    assert!(hx.abs() < 1e-12 && hz.abs() < 1e-12);
    let k = &d.springs[0];
    assert_eq!(k.kind, ElementKind::Torsional);
    assert!(close(k.stretch, th));
    assert_eq!(k.reads, [Read::Body(0, Component::Angle)]);
}

#[test]
fn the_thesis_arms_are_a_double_pendulum_from_the_upper_torso() {
    let (l1, l2) = (0.312, 0.389);
    let all = describe(THESIS);
    let (_, d) = all
        .iter()
        .find(|(n, _)| n == "thesis-11dof")
        .expect("thesis-11dof");
    let coordinate = |name: &str| {
        [
            "z1", "x1", "z2", "x2", "z3", "x3", "z4", "x4", "z5", "th1", "th2",
        ]
        .iter()
        .position(|c| *c == name)
        .expect("a coordinate")
    };
    let (x4, th1, th2) = (coordinate("x4"), coordinate("th1"), coordinate("th2"));
    let torso = d.body("upper_torso").expect("the upper torso");
    let upper = &d.bodies[d.body("upper_arms").expect("upper arms")];
    let lower = &d.bodies[d.body("lower_arms").expect("lower arms")];
    assert!(close(upper.z, -l1 / 2.0) && close(lower.z, -l1 - l2 / 2.0));
    // Both angles absolute: th1 swings the elbow by l1, th2 the lower arm's centre by l2/2.
    assert!(close(upper.dx[th1], l1 / 2.0) && close(upper.dx[th2], 0.0));
    assert!(close(lower.dx[th1], l1) && close(lower.dx[th2], l2 / 2.0));
    assert!(close(upper.dx[x4], 1.0) && close(lower.dx[x4], 1.0));
    let shoulder = upper.joint.as_ref().expect("the shoulder");
    let elbow = lower.joint.as_ref().expect("the elbow");
    assert_eq!(shoulder.parent, Anchor::Body(torso));
    assert_eq!(elbow.parent, Anchor::Body(d.body("upper_arms").unwrap()));
    let (sx, sz) = shoulder.hinge.unwrap();
    let (ex, ez) = elbow.hinge.unwrap();
    assert!(sx.abs() < 1e-12 && sz.abs() < 1e-12);
    assert!(ex.abs() < 1e-12 && close(ez, -l1));
}

/// `name: a.c - b.c;` lines of the file's `springs` block, read as text.
fn springs_in_text(text: &str) -> Vec<(String, [(String, String); 2])> {
    let block = text.split("springs {").nth(1).expect("a springs block");
    let block = block.split("dampers {").next().unwrap();
    block
        .lines()
        .filter_map(|l| {
            let (name, rest) = l.trim().split_once(": ")?;
            let (a, b) = rest.trim_end_matches(';').split_once(" - ")?;
            let part = |s: &str| {
                let (x, y) = s.split_once('.').unwrap();
                (x.to_string(), y.to_string())
            };
            Some((name.to_string(), [part(a), part(b)]))
        })
        .collect()
}

#[test]
fn the_thesis_springs_read_the_bodies_the_file_names() {
    let written = springs_in_text(THESIS);
    assert_eq!(written.len(), 13);
    for (model, d) in describe(THESIS) {
        assert!(!d.springs.is_empty());
        let mut damper_names = d.dampers.iter().map(|c| c.name.clone());
        for k in d.springs.iter().chain(&d.dampers) {
            // A damper `cNN` sits beside the spring `kNN` and reads what it reads.
            let key = k.name.replacen('c', "k", 1);
            let (_, ends) = written
                .iter()
                .find(|(n, _)| *n == key)
                .unwrap_or_else(|| panic!("{model}: {} is in the file", k.name));
            let named: Vec<(String, String)> = k
                .reads
                .iter()
                .map(|r| match *r {
                    Read::Body(b, c) => (d.bodies[b].name.clone(), component(c)),
                    Read::Support(s, c) => (d.supports[s].clone(), component(c)),
                    Read::Coordinate(_) => panic!("the thesis's springs read bodies"),
                })
                .collect();
            assert_eq!(named, ends.to_vec(), "{model}: {}", k.name);
        }
        assert!(damper_names.all(|n| n.starts_with('c')));
    }
}

fn component(c: Component) -> String {
    match c {
        Component::X => "x".into(),
        Component::Z => "z".into(),
        Component::Angle => "angle".into(),
    }
}

#[test]
fn a_body_placed_on_a_support_rests_on_it() {
    let d = &describe(include_str!(
        "../../../examples/models/fairley-griffin-1989.hvm"
    ))[0]
        .1;
    let seated = &d.bodies[d.body("seated_mass").expect("the seated mass")];
    let upper = &d.bodies[d.body("upper_body").expect("the upper body")];
    assert_eq!((seated.support, upper.support), (Some(0), None));
    assert!(seated.dz.iter().all(|&g| g == 0.0));
    // The spring and the damper both read the upper body (body 0) and the seat, vertically.
    assert_eq!(
        d.springs[0].reads,
        [Read::Body(0, Component::Z), Read::Support(0, Component::Z)]
    );
    assert_eq!(d.dampers[0].reads, d.springs[0].reads);
}
