//! The resolver's contract, stage by stage: unknown names are reported with the closest
//! declared one, dimensions are checked where they are written, joints are placed in
//! dependency order whatever the order they are declared in, and the energies on the tape
//! are the closed forms of a point mass and a pendulum.

use humanvib_engine::diagnostics::{Diagnostics, Problem};
use humanvib_engine::eval::{State, eval};
use humanvib_engine::model::Model;
use humanvib_engine::tape::NodeId;
use humanvib_engine::{parse, resolve};

/// Parses and resolves a model without options: the model, or the problems.
fn resolve_text(text: &str) -> Result<Model, Vec<Problem>> {
    let mut cx = Diagnostics::new();
    let ast = parse::parse(text.parse().expect("tokens"), &mut cx).expect("the model parses");
    let model = resolve::resolve(&ast, &mut cx);
    cx.check()?;
    Ok(model.expect("no problem, so a model"))
}

fn messages(text: &str) -> Vec<String> {
    match resolve_text(text) {
        Ok(_) => panic!("expected problems"),
        Err(ps) => ps.into_iter().map(|p| p.message).collect(),
    }
}

/// The value of `node` at a state, parameters at their declared values.
fn value(m: &Model, node: NodeId, q: &[f64], qd: &[f64]) -> f64 {
    let u = vec![0.0; m.support_vars()];
    let params: Vec<f64> = m.params.iter().map(|p| p.si).collect();
    let need = m.tape.needed(&[node]);
    let s = State {
        q,
        qd,
        u: &u,
        ud: &u,
    };
    eval::<f64>(&m.tape, &need, &params, &s)[node as usize]
        .as_ref()
        .expect("evaluated")
        .re()
}

fn close(a: f64, b: f64) {
    assert!(
        (a - b).abs() <= 1e-12 * b.abs().max(1.0),
        "{a} differs from {b}"
    );
}

const MASS: &str = r#"
    pub model Mass {
        parameters { m = 70 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { x, z }
        supports { floor }
        bodies { body: point(m) at (x, z); }
        springs { k: body.z - floor.z; kx: body.x - floor.x, stiffness k; }
    }"#;

#[test]
fn an_unknown_name_is_reported_with_the_closest_declared_one() {
    let text = MASS.replace("k: body.z - floor.z", "k: boddy.z - floor.z");
    assert_eq!(
        messages(&text),
        ["unknown name `boddy`\n\n= help: did you mean `body`?"]
    );
    // Nothing near: no suggestion.
    let text = MASS.replace("k: body.z - floor.z", "k: pelvis.z - floor.z");
    assert_eq!(messages(&text), ["unknown name `pelvis`"]);
}

#[test]
fn a_spring_without_a_constant_is_pointed_at_the_parameter_its_name_misspells() {
    // Spring `k4`, parameter `k3`: one character apart.
    let text = MASS.replace("k = 35 kN/m;", "k3 = 35 kN/m;").replace(
        "k: body.z - floor.z; kx: body.x - floor.x, stiffness k;",
        "k4: body.z - floor.z; kx: body.x - floor.x, stiffness k3;",
    );
    assert_eq!(
        messages(&text),
        [
            "spring `k4` has no constant: no parameter is named `k4`\n\n= help: did you mean \
          `k3`? Else declare `k4 = ... N/m;` in `parameters`, or write `k4: STRETCH, \
          stiffness EXPR;`"
        ]
    );
    // No parameter near: the help declares it.
    let text = MASS.replace("k: body.z - floor.z;", "k_seat: body.z - floor.z;");
    assert_eq!(
        messages(&text),
        [
            "spring `k_seat` has no constant: no parameter is named `k_seat`\n\n= help: \
          declare `k_seat = ... N/m;` in `parameters`, or write `k_seat: STRETCH, stiffness \
          EXPR;`"
        ]
    );
}

#[test]
fn a_sum_of_two_dimensions_is_a_unit_mismatch() {
    let text = MASS.replace("k: body.z - floor.z", "k: body.z - m");
    assert_eq!(
        messages(&text),
        [
            "unit mismatch: `-` joins a value in m and a value in kg\n\n= help: both sides of a sum must have the same dimension"
        ]
    );
    // A literal zero joins any dimension.
    let text = MASS.replace("k: body.z - floor.z", "k: body.z - floor.z + 0");
    assert!(resolve_text(&text).is_ok());
}

#[test]
fn a_point_mass_has_the_closed_form_energies() {
    let m = resolve_text(MASS).expect("resolves");
    let (mass, g) = (70.0, 9.81);
    for (q, qd) in [([0.1, -0.2], [1.5, -0.5]), ([-0.3, 0.7], [0.0, 2.0])] {
        let t = 0.5 * mass * (qd[0] * qd[0] + qd[1] * qd[1]);
        close(value(&m, m.kinetic, &q, &qd), t);
        // Gravity along -z: V = -m g . r = m g z.
        close(value(&m, m.gravity_potential, &q, &qd), mass * g * q[1]);
        // Stretches: z - floor.z and x - floor.x, floor at rest.
        close(value(&m, m.springs[0].stretch, &q, &qd), q[1]);
        close(value(&m, m.springs[1].stretch, &q, &qd), q[0]);
    }
}

const PENDULUM: &str = r#"
    pub model Pendulum {
        parameters { m = 2 kg; l = 50 cm; kt = 10 N*m/rad; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle }
        supports { pivot }
        bodies { bob: point(m); }
        joints { hinge: pin(th) from pivot to bob, centre (0 m, -l); }
        springs { kt: th; }
    }"#;

#[test]
fn a_pendulum_has_the_closed_form_energies() {
    let m = resolve_text(PENDULUM).expect("resolves");
    let (mass, l, g) = (2.0, 0.5, 9.81);
    for (th, w) in [(0.0, 1.0), (0.4, -2.0), (-1.2, 0.3)] {
        // The bob at (l sin th, -l cos th).
        close(value(&m, m.bodies[0].x, &[th], &[w]), l * f64::sin(th));
        close(value(&m, m.bodies[0].z, &[th], &[w]), -l * f64::cos(th));
        close(
            value(&m, m.kinetic, &[th], &[w]),
            0.5 * mass * l * l * w * w,
        );
        close(
            value(&m, m.gravity_potential, &[th], &[w]),
            -mass * g * l * f64::cos(th),
        );
    }
}

/// A double pendulum whose joints are written `first` then `second`.
fn double_pendulum(first: &str, second: &str) -> String {
    format!(
        r#"
    pub model Double {{
        parameters {{ m1 = 2 kg; m2 = 1 kg; l1 = 40 cm; l2 = 30 cm; }}
        gravity 9.81 m/s^2 along -z;
        coordinates {{ a: angle, b: angle }}
        supports {{ pivot }}
        bodies {{ upper: point(m1); lower: point(m2); }}
        joints {{ {first} {second} }}
    }}"#
    )
}

#[test]
fn joints_are_placed_parents_first_whatever_their_order() {
    let shoulder = "shoulder: pin(a) from pivot to upper, centre (0 m, -l1);";
    let elbow = "elbow: pin(b) from upper at (0 m, -l1) to lower, centre (0 m, -l2);";
    let parent_first = resolve_text(&double_pendulum(shoulder, elbow)).expect("resolves");
    let child_first = resolve_text(&double_pendulum(elbow, shoulder)).expect("resolves");
    let (m1, m2, l1, l2, g): (f64, f64, f64, f64, f64) = (2.0, 1.0, 0.4, 0.3, 9.81);
    for (q, qd) in [([0.3f64, -0.5], [1.0f64, 2.0]), ([-1.0, 0.2], [-0.5, 0.7])] {
        let (a, b) = (q[0], q[1]);
        // The elbow's pin is relative: the lower link's angle is a + b.
        let (x1, z1) = (l1 * a.sin(), -l1 * a.cos());
        let (x2, z2) = (x1 + l2 * (a + b).sin(), z1 - l2 * (a + b).cos());
        let (w1, w2) = (qd[0], qd[0] + qd[1]);
        let v1 = l1 * l1 * w1 * w1;
        let v2 = l1 * l1 * w1 * w1 + l2 * l2 * w2 * w2 + 2.0 * l1 * l2 * w1 * w2 * b.cos();
        let t = 0.5 * m1 * v1 + 0.5 * m2 * v2;
        let v = m1 * g * z1 + m2 * g * z2;
        for m in [&parent_first, &child_first] {
            let lower = m
                .bodies
                .iter()
                .find(|b| b.id.name == "lower")
                .expect("lower");
            close(value(m, lower.x, &q, &qd), x2);
            close(value(m, lower.z, &q, &qd), z2);
            close(value(m, m.kinetic, &q, &qd), t);
            close(value(m, m.gravity_potential, &q, &qd), v);
        }
    }
}
