//! Model texts shared by the engine's tests and benches: small valid models that exercise
//! options, rigid bodies, pins, sliders, nonlinear stretches and free modes, and the
//! N-link pendulum chain. Each includer uses what it needs.

#![allow(dead_code)]

use std::fmt::Write as _;

use humanvib_engine::compile_text;
use humanvib_engine::model::Model;

/// Valid models: one mass with a damper; an arm family (options, rigid body, relative and
/// absolute pins, a nonlinear stretch, free modes allowed); a slider with a rotating body.
pub const SAMPLE_MODELS: &[&str] = &[
    r#"
    /// One mass.
    pub model One {
        parameters { m = 70 kg; k = 35 kN/m; c = 1 kN*s/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z }
        supports { seat }
        bodies { body: point(m) at (0 m, z); }
        springs { k: body.z - seat.z; }
        dampers { c: body.z - seat.z; }
    }"#,
    r#"
    pub model Arm {
        options { arms: down | up; }
        parameters { m = 2 kg; l = 30 cm; M = 10 kg; k = 1 kN/m; kt = 5 N*m/rad; I = 0.01 kg*m^2; }
        gravity 9.81 m/s^2 along -z;
        coordinates { x, z, th: angle, ph: angle }
        supports { seat }
        bodies {
            torso: point(M) at (x, z);
            arm: rigid(m, I);
            hand: point(m);
        }
        joints {
            if arms == down {
                shoulder: pin(th) from torso at (0 m, 0.1 m) to arm, centre (0 m, -l / 2);
            } else {
                shoulder: pin(th) from torso to arm, centre (0 m, l / 2);
            }
            wrist: pin(ph, absolute) from arm at (0 m, -l) to hand, centre (0 m, -l / 4);
        }
        springs {
            k: torso.z - seat.z;
            kx: torso.x - seat.x, stiffness k * 2;
            kt: th - ph;
            kth: th, stiffness 500 N*m/rad;
            // Nonlinear, unstressed with the hand straight above the seat.
            ks: sqrt((hand.x - seat.x - 1 m)^2 + (hand.x - seat.x)^2) - 1 m, stiffness k;
        }
        operating_point settle { th = 0 deg; }
        allow free_modes;
    }"#,
    r#"
    pub model Slide {
        parameters { m = 1 kg; k = 100 N/m; d = 5 cm; }
        coordinates { s, a: angle }
        supports { floor }
        bodies { cart: rigid(m, m * d^2) at (s * cos(a), s * sin(a)), angle a; bob: point(m); }
        joints { rail: slider(s) from floor at (d, 0 m) along (1, 1) to bob, centre (0 m, -d); }
        springs { k: cart.x - floor.x; kb: bob.z - floor.z, stiffness k; ka: cart.angle, stiffness k * d^2 / 1 rad; }
    }"#,
];

/// An arm of 4 kg at 35 cm on a pin with a torsional spring (unstressed at 0), declared
/// held at 30 degrees: not an equilibrium, as it is written (`held.hvm`).
pub const HELD: &str = include_str!("held.hvm");

/// Every member model of each of `texts`, which must compile.
pub fn members(texts: impl IntoIterator<Item = String>) -> Vec<Model> {
    let mut out = Vec::new();
    for t in texts {
        let family = compile_text(&t).unwrap_or_else(|e| panic!("compiles: {e:?}"));
        out.extend(family.members.into_iter().map(|m| m.model));
    }
    out
}

/// A planar chain of `n` rigid links hanging from the support `pivot` by pins with relative
/// angles, a torsional spring on each joint angle, and gravity along -z.
pub fn chain_model(n: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "/// A planar chain of {n} links hanging from a pivot.");
    let _ = writeln!(s, "pub model Chain{n} {{");
    s.push_str("    parameters {\n        l = 0.5 m;\n");
    for i in 1..=n {
        let _ = writeln!(s, "        m{i} = 1.5 kg;  k{i} = 40 N*m/rad;");
    }
    s.push_str("    }\n    gravity 9.81 m/s^2 along -z;\n    coordinates { ");
    let coords: Vec<String> = (1..=n).map(|i| format!("th{i}: angle")).collect();
    s.push_str(&coords.join(", "));
    s.push_str(" }\n    supports { pivot }\n    bodies {\n");
    for i in 1..=n {
        let _ = writeln!(s, "        link{i}: rigid(m{i}, m{i} * l^2 / 12);");
    }
    s.push_str("    }\n    joints {\n");
    for i in 1..=n {
        if i == 1 {
            let _ = writeln!(
                s,
                "        j1: pin(th1) from pivot to link1, centre (0 m, -l / 2);"
            );
        } else {
            let _ = writeln!(
                s,
                "        j{i}: pin(th{i}) from link{} at (0 m, -l) to link{i}, centre (0 m, -l / 2);",
                i - 1
            );
        }
    }
    s.push_str("    }\n    springs {\n");
    for i in 1..=n {
        let _ = writeln!(s, "        k{i}: th{i};");
    }
    s.push_str("    }\n}\n");
    s
}
