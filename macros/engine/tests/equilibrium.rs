//! The potential exactly as written, against closed forms and hand calculations: a
//! pretensioned string's lateral stiffness, masses slung and strung between pretensioned
//! springs under gravity, a statically indeterminate beam sharing its load by its springs'
//! natural lengths, and the errors for an operating point that is not an equilibrium and
//! for a model that has none; a tower of 500 masses, and a model too large to linearize.

mod support;

use humanvib_engine::{Compiled, compile_text};
use support::HELD;

fn compiled(text: &str) -> Compiled {
    let mut f = compile_text(text).unwrap_or_else(|e| panic!("compiles: {e:?}"));
    f.members.remove(0)
}

fn errors(text: &str) -> Vec<String> {
    match compile_text(text) {
        Ok(_) => panic!("the model should be refused"),
        Err(e) => e.into_iter().map(|e| e.message).collect(),
    }
}

fn near(what: &str, got: f64, want: f64, scale: f64) {
    assert!(
        (got - want).abs() <= 1e-10 * scale,
        "{what}: {got} against {want}"
    );
}

/// Root of an increasing function on [lo, hi] by bisection.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// A mass between two anchors 30 cm to either side, each spring 20 cm long unstressed and
/// so stretched 10 cm: T = k 0.1 m = 200 N. Sideways the tension stiffens it by T/L per
/// spring, 2T/L in all; along the string 2k.
const STRING: &str = r#"pub model Strung {
    parameters { m = 1 kg; k = 2 kN/m; }
    coordinates { x, z }
    supports { left, right }
    bodies { b: point(m) at (x, z); }
    springs {
        kl: sqrt((b.x - left.x + 30 cm)^2 + (b.z - left.z)^2) - 20 cm, stiffness k;
        kr: sqrt((b.x - right.x - 30 cm)^2 + (b.z - right.z)^2) - 20 cm, stiffness k;
    }
    CLAIM
}"#;

#[test]
fn a_pretensioned_string_has_the_lateral_stiffness_2t_over_l() {
    let (k, l, t) = (2000.0, 0.3, 200.0);
    for claim in ["", "operating_point { x = 0 m; z = 0 m; }"] {
        let c = compiled(&STRING.replace("CLAIM", claim));
        let kk = &c.linearization.stiffness;
        near("K_zz", kk[(1, 1)], 2.0 * t / l, k);
        near("K_xx", kk[(0, 0)], 2.0 * k, k);
        near("K_xz", kk[(0, 1)], 0.0, k);
        for f in &c.linearization.spring_forces {
            near("tension", *f, t, t);
        }
        assert_eq!(c.model.q0, [0.0, 0.0], "symmetric: it rests where declared");
        // Each anchor's z pulls the mass sideways by T/L: Ku = -T/L on left.z, right.z.
        let ku = &c.linearization.support_stiffness;
        near("Ku left.z", ku[(1, 1)], -t / l, k);
        near("Ku right.z", ku[(1, 3)], -t / l, k);
    }
}

/// The same mass slung between anchors 30 cm to either side, springs of natural length
/// 20 cm and k = 2 kN/m, under its weight m g: it sinks to z* < 0 where the springs'
/// vertical pulls balance it, 2 k (r - L0) |z*| / r = m g with r = sqrt(a^2 + z*^2). The
/// Hessian of V = sum 1/2 k (r_i - L0)^2 there: K_zz = 2k (z^2/r^2 + (r - L0) a^2/r^3),
/// K_xx = 2k (a^2/r^2 + (r - L0) z^2/r^3), K_xz = 0 by symmetry.
#[test]
fn a_mass_slung_between_pretensioned_springs_settles_where_the_hand_formula_says() {
    let (m, g, k, a, l0) = (5.0, 9.81, 2000.0, 0.3, 0.2);
    let text = r#"pub model Slung {
        parameters { m = 5 kg; k = 2 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { x, z }
        supports { left, right }
        bodies { b: point(m) at (x, z); }
        springs {
            kl: sqrt((b.x - left.x + 30 cm)^2 + (b.z - left.z)^2) - 20 cm, stiffness k;
            kr: sqrt((b.x - right.x - 30 cm)^2 + (b.z - right.z)^2) - 20 cm, stiffness k;
        }
    }"#;
    let r = |z: f64| (a * a + z * z).sqrt();
    let z = -bisect(|d: f64| 2.0 * k * (r(d) - l0) * d / r(d) - m * g, 0.0, 1.0);
    let c = compiled(text);
    near("x*", c.model.q0[0], 0.0, a);
    near("z*", c.model.q0[1], z, a);
    assert_eq!(c.model.declared, [0.0, 0.0]);
    let kk = &c.linearization.stiffness;
    let rr = r(z);
    near(
        "K_zz",
        kk[(1, 1)],
        2.0 * k * (z * z / (rr * rr) + (rr - l0) * a * a / rr.powi(3)),
        k,
    );
    near(
        "K_xx",
        kk[(0, 0)],
        2.0 * k * (a * a / (rr * rr) + (rr - l0) * z * z / rr.powi(3)),
        k,
    );
    near("K_xz", kk[(0, 1)], 0.0, k);
    for f in &c.linearization.spring_forces {
        near("tension", *f, k * (rr - l0), m * g);
    }
}

/// A vertical pair: the mass between an anchor 30 cm above and one 30 cm below, both
/// springs 20 cm long unstressed, under gravity. Balance k (l_t - L0) - k (l_b - L0) = m g
/// with l_t = 0.3 - z, l_b = 0.3 + z gives z* = -m g / (2k); sideways each tension T
/// stiffens it by T / l: K_xx = T_t / l_t + T_b / l_b, stable (the preload rule refused it
/// as unstable: it saw no tension).
#[test]
fn a_pretensioned_vertical_pair_is_stable_sideways() {
    let (m, g, k, h, l0) = (2.0, 9.81, 1000.0, 0.3, 0.2);
    let text = r#"pub model Pair {
        parameters { m = 2 kg; k = 1 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { x, z }
        supports { top, bottom }
        bodies { b: point(m) at (x, z); }
        springs {
            kt: sqrt((b.x - top.x)^2 + (b.z - top.z - 30 cm)^2) - 20 cm, stiffness k;
            kb: sqrt((b.x - bottom.x)^2 + (b.z - bottom.z + 30 cm)^2) - 20 cm, stiffness k;
        }
    }"#;
    let z = -m * g / (2.0 * k);
    let (lt, lb) = (h - z, h + z);
    let (tt, tb) = (k * (lt - l0), k * (lb - l0));
    let c = compiled(text);
    near("z*", c.model.q0[1], z, h);
    near(
        "K_xx",
        c.linearization.stiffness[(0, 0)],
        tt / lt + tb / lb,
        k,
    );
    near("K_zz", c.linearization.stiffness[(1, 1)], 2.0 * k, k);
    near("T top", c.linearization.spring_forces[0], tt, m * g);
    near("T bottom", c.linearization.spring_forces[1], tb, m * g);
}

/// A rigid beam (mass m) on three springs at x = -a, 0, a with natural lengths 30, 32 and
/// 31 cm: two coordinates, three springs, statically indeterminate. Its stretches are
/// s_i = z + x_i sin th - L_i, so the balance of forces and of moments is linear in
/// (z, S = sin th): [sum k, sum k x; sum k x, sum k x^2] (z, S) = (sum k L - m g,
/// sum k x L), solved here by Cramer's rule; each spring carries k_i s_i.
#[test]
fn an_indeterminate_beam_shares_its_load_as_its_natural_lengths_dictate() {
    let (m, g, a) = (40.0, 9.81, 0.5);
    let ks = [10_000.0, 20_000.0, 15_000.0];
    let xs = [-a, 0.0, a];
    let ls = [0.30, 0.32, 0.31];
    let text = r#"pub model Beam {
        parameters { m = 40 kg; j = 2 kg*m^2; a = 50 cm; k1 = 10 kN/m; k2 = 20 kN/m; k3 = 15 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z, th: angle }
        supports { floor }
        bodies { beam: rigid(m, j) at (0 m, z), angle th; }
        springs {
            k1: beam.z - a * sin(beam.angle) - floor.z - 30 cm;
            k2: beam.z - floor.z - 32 cm;
            k3: beam.z + a * sin(beam.angle) - floor.z - 31 cm;
        }
    }"#;
    let sum = |f: &dyn Fn(usize) -> f64| (0..3).map(f).sum::<f64>();
    let (a11, a12, a22) = (
        sum(&|i| ks[i]),
        sum(&|i| ks[i] * xs[i]),
        sum(&|i| ks[i] * xs[i] * xs[i]),
    );
    let (b1, b2) = (
        sum(&|i| ks[i] * ls[i]) - m * g,
        sum(&|i| ks[i] * xs[i] * ls[i]),
    );
    let det = a11 * a22 - a12 * a12;
    let z = (b1 * a22 - a12 * b2) / det;
    let s = (a11 * b2 - a12 * b1) / det;
    let c = compiled(text);
    near("z*", c.model.q0[0], z, 1.0);
    near("th*", c.model.q0[1], s.asin(), 1.0);
    let weight = m * g;
    let mut total = 0.0;
    for i in 0..3 {
        let f = ks[i] * (z + xs[i] * s - ls[i]);
        near("spring force", c.linearization.spring_forces[i], f, weight);
        total += f;
    }
    near("the springs carry the weight", total, -weight, weight);
    // K_th,th = sum k (x cos th)^2 + k s (-x sin th): the compressed springs' geometric term.
    let cth = s.asin().cos();
    let kthth = sum(&|i| {
        let si = z + xs[i] * s - ls[i];
        ks[i] * ((xs[i] * cth).powi(2) - si * xs[i] * s)
    });
    near("K_th,th", c.linearization.stiffness[(1, 1)], kthth, a22);
}

/// At th = 30 deg the spring (unstressed at 0) and the weight both turn the arm back:
/// -dV/dth = -(k th + m g l sin th) = -(10.47 + 6.867) = -17.34 N*m, left unbalanced.
#[test]
fn a_declared_operating_point_that_is_not_an_equilibrium_is_refused_naming_the_force() {
    let e = errors(HELD);
    let f = -(20.0 * 30f64.to_radians() + 4.0 * 9.81 * 0.35 * 0.5);
    assert!((f + 17.339).abs() < 1e-3);
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(
        e[0].starts_with(
            "the operating point is not an equilibrium of the potential as written: an \
             unbalanced generalized force of -17.34 N*m acts on `th`"
        ),
        "{}",
        e[0]
    );
    assert!(e[0].contains("operating_point settle"), "{}", e[0]);
    // Asked to settle from there instead, it finds k th + m g l sin th = 0: hanging.
    let c = compiled(&HELD.replace("operating_point {", "operating_point settle {"));
    assert!(c.model.q0[0].abs() < 1e-12, "{:?}", c.model.q0);
    assert_eq!(c.model.declared, [30f64.to_radians()]);
}

/// A body that only a horizontal spring holds falls: no equilibrium, and the coordinate and
/// its force (its weight, -m g) are named.
#[test]
fn a_model_without_an_equilibrium_is_refused_naming_the_coordinate() {
    let e = errors(
        r#"pub model Falls {
            parameters { m = 3 kg; k = 1 kN/m; }
            gravity 9.81 m/s^2 along -z;
            coordinates { x, z }
            supports { wall }
            bodies { b: point(m) at (x, z); }
            springs { k: b.x - wall.x; }
            allow free_modes;
        }"#,
    );
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(
        e[0].starts_with("no static equilibrium found from the declared configuration")
            && e[0].contains("unbalanced generalized force of -29.43 N still acts on `z`"),
        "{}",
        e[0]
    );
}

/// A vertical chain of 150 masses on springs under gravity settles and is sound: balance is
/// judged against each coordinate's own force scale, so the rounding left on a coordinate
/// that carries 150 weights is no unbalanced force. The bottom spring carries them all,
/// the top one its own mass's: -n m g and -m g, and the chain sinks by the sum over the
/// springs of what each carries over k.
#[test]
fn a_long_chain_under_gravity_settles_and_is_sound() {
    let n = 150;
    let (m, k, g) = (1.0, 1e5, 9.81);
    let text = tower(n);
    let c = compiled(&text);
    let f = &c.linearization.spring_forces;
    near("bottom spring", f[0], -(n as f64) * m * g, m * g);
    near("top spring", f[n - 1], -m * g, m * g);
    let sink: f64 = (1..=n).map(|j| (n - j + 1) as f64 * m * g / k).sum();
    near("the top sinks", c.model.q0[n - 1], -sink, sink);
}

/// A tower of `n` masses `m = 1 kg` on springs `k = 100 kN/m`, the first on the floor.
fn tower(n: usize) -> String {
    let coords: Vec<String> = (1..=n).map(|i| format!("z{i}")).collect();
    let bodies: Vec<String> = (1..=n)
        .map(|i| format!("b{i}: point(m) at (0 m, z{i});"))
        .collect();
    let springs: Vec<String> = (1..=n)
        .map(|i| {
            let below = if i == 1 {
                "floor.z".to_string()
            } else {
                format!("b{}.z", i - 1)
            };
            format!("k{i}: b{i}.z - {below}, stiffness k;")
        })
        .collect();
    format!(
        "pub model Tower {{ parameters {{ m = 1 kg; k = 100 kN/m; }} gravity 9.81 m/s^2 along -z; \
         coordinates {{ {} }} supports {{ floor }} bodies {{ {} }} springs {{ {} }} }}",
        coords.join(", "),
        bodies.join(" "),
        springs.join(" ")
    )
}

/// A tower of 500 masses (issue: once refused by rounding, and 3 GB of memory): it settles
/// where each spring carries the weights above it, z_i = -sum_{j<=i} (n - j + 1) m g / k,
/// and its matrices are the chain's: M = m I, K = k tridiag(-1, 2, -1) with k at the top.
#[test]
fn a_tower_of_500_masses_settles_and_has_the_chains_matrices() {
    let n = 500;
    let (m, k, g) = (1.0, 1e5, 9.81);
    let c = compiled(&tower(n));
    let mut z = 0.0;
    for i in 1..=n {
        z -= (n - i + 1) as f64 * m * g / k;
        near(&format!("z{i}"), c.model.q0[i - 1], z, 1.0);
    }
    let (mass, stiffness) = (&c.linearization.mass, &c.linearization.stiffness);
    for i in 0..n {
        for j in 0..n {
            let want_m = if i == j { m } else { 0.0 };
            let want_k = match (i, j) {
                _ if i == j && i == n - 1 => k,
                _ if i == j => 2.0 * k,
                _ if i.abs_diff(j) == 1 => -k,
                _ => 0.0,
            };
            near(&format!("M[{i},{j}]"), mass[(i, j)], want_m, m);
            near(&format!("K[{i},{j}]"), stiffness[(i, j)], want_k, k);
        }
    }
}

/// A model with more coordinates and support variables than the linearization holds is
/// refused, naming the limit, before any dense matrix over them is made.
#[test]
fn a_model_too_large_is_refused_before_it_is_linearized() {
    let n = humanvib_engine::MAX_VARIABLES;
    let e = errors(&tower(n));
    assert!(
        e.iter().any(|m| m.contains("the model is too large")
            && m.contains(&format!("{n} coordinates and 2 support variables"))
            && m.contains(&format!("more than the {n}"))),
        "{e:?}"
    );
}
