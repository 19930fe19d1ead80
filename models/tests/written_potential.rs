//! The built-in models' matrices and spring forces from the potential exactly as written,
//! against the same quantities built in the test from the energies' values alone (central
//! differences, no dual numbers): M, C and their support blocks as the Hessians of T and D
//! in the rates (both quadratic in them, so the differences are exact), and
//! K = G^T diag(k) G + Hess(V_g) with G the springs' stretch gradients, at the operating
//! point the model settles to. Every built-in's stretches are linear in the coordinates
//! (asserted), so the springs add no geometric stiffness. The spring forces are checked
//! against the rule the linearization followed before it took the written potential: the
//! derivatives at the declared configuration, where every built-in's springs are
//! unstressed, a settling in the linear sense (`K_s dq = -dV_g/dq`, `K_s = G^T diag(k) G`,
//! smallest-norm least squares), each spring's force `k G dq`.

use humanvib_core::{Energies, State};
use humanvib_engine::degree::coordinate_degrees;
use humanvib_engine::linearize::TapeEnergies;
use nalgebra::{DMatrix, DVector};

fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>, rel: f64) {
    assert_eq!(got.shape(), want.shape(), "{what}: shape");
    let d = (got - want).amax();
    assert!(d <= rel * want.amax(), "{what}: differs by {d:e}");
}

/// `x` with `h` added to entry `i`.
fn moved(x: &[f64], i: usize, h: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    y[i] += h;
    y
}

/// The central difference of `f` in entry `i` of `x`, step `h`.
fn partial(f: &dyn Fn(&[f64]) -> f64, x: &[f64], i: usize, h: f64) -> f64 {
    (f(&moved(x, i, h)) - f(&moved(x, i, -h))) / (2.0 * h)
}

/// The Hessian of `f` at `x` by central differences of central differences, step `h`
/// (exact for a quadratic `f` up to rounding).
fn hessian(f: &dyn Fn(&[f64]) -> f64, x: &[f64], h: f64) -> DMatrix<f64> {
    DMatrix::from_fn(x.len(), x.len(), |i, j| {
        partial(&|y: &[f64]| partial(f, y, j, h), x, i, h)
    })
}

/// The blocks (coordinates, coordinates), (coordinates, supports), (supports, supports)
/// of a matrix over the coordinates and then the support variables.
fn blocks(a: &DMatrix<f64>, n: usize) -> [DMatrix<f64>; 3] {
    let s = a.nrows() - n;
    [
        a.view((0, 0), (n, n)).into_owned(),
        a.view((0, n), (n, s)).into_owned(),
        a.view((n, n), (s, s)).into_owned(),
    ]
}

/// What the test builds from the energies of one model at its operating point.
struct Built {
    /// M, C and K over the coordinates and support variables.
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    /// The springs' forces k s there.
    forces: Vec<f64>,
    /// The potential's gradient in the coordinates there (zero at an equilibrium), and the
    /// largest single term of it.
    gradient: DVector<f64>,
    scale: f64,
}

/// M, C, K = G^T diag(k) G + Hess(V_g), the spring forces and the potential's gradient of
/// `e` at the coordinates `q0`, the supports at rest.
fn build(e: &TapeEnergies, q0: &[f64], supports: usize) -> Built {
    let n = q0.len();
    let split = |x: &[f64]| (x[..n].to_vec(), x[n..].to_vec());
    let rest = vec![0.0; n + supports];
    // At `q0`, the supports at rest, with the rates `r` (the coordinates', then the
    // supports').
    let at_rates = |r: &[f64], f: &dyn Fn(&State<'_, f64>) -> f64| {
        let (qd, ud) = split(r);
        f(&State {
            q: q0,
            qd: &qd,
            u: &vec![0.0; supports],
            ud: &ud,
        })
    };
    let kinetic = |r: &[f64]| at_rates(r, &|s| e.kinetic(s));
    let dissipation = |r: &[f64]| at_rates(r, &|s| e.dissipation(s));
    let gravity = |x: &[f64]| {
        let (q, u) = split(x);
        e.gravity(&q, &u)
    };
    let at: Vec<f64> = q0.iter().copied().chain(vec![0.0; supports]).collect();
    let k = e.spring_constants();
    let stretches = |x: &[f64]| {
        let (q, u) = split(x);
        e.stretches(&q, &u)
    };
    // The stretches are linear: a step of 1 cm (or 0.01 rad) is exact up to rounding.
    let g = DMatrix::from_fn(k.len(), n + supports, |r, c| {
        partial(&|x: &[f64]| stretches(x)[r], &at, c, 1e-2)
    });
    let ks = g.transpose() * DMatrix::from_diagonal(&DVector::from_vec(k.clone())) * &g;
    let s = stretches(&at);
    let forces: Vec<f64> = k.iter().zip(&s).map(|(k, s)| k * s).collect();
    let gravity_gradient = DVector::from_fn(n, |i, _| partial(&gravity, &at, i, 1e-4));
    let spring_gradient = g.columns(0, n).transpose() * DVector::from_vec(forces.clone());
    let scale = gravity_gradient
        .iter()
        .chain(spring_gradient.iter())
        .fold(0.0f64, |a, f| a.max(f.abs()));
    Built {
        mass: hessian(&kinetic, &rest, 1.0),
        damping: hessian(&dissipation, &rest, 1.0),
        stiffness: ks + hessian(&gravity, &at, 1e-4),
        forces,
        gradient: gravity_gradient + spring_gradient,
        scale,
    }
}

/// The old rule's spring forces: the linear settling from the declared configuration.
fn old_rule_forces(e: &TapeEnergies, declared: &[f64], supports: usize) -> Vec<f64> {
    let n = declared.len();
    let u = vec![0.0; supports];
    let stretches = |q: &[f64]| e.stretches(q, &u);
    assert!(
        stretches(declared).iter().all(|s| s.abs() <= 1e-15),
        "unstressed at the declared configuration"
    );
    let k = e.spring_constants();
    let g = DMatrix::from_fn(k.len(), n, |r, c| {
        partial(&|q: &[f64]| stretches(q)[r], declared, c, 1e-2)
    });
    let ks = g.transpose() * DMatrix::from_diagonal(&DVector::from_vec(k.clone())) * &g;
    let gravity_force = DVector::from_fn(n, |i, _| {
        -partial(&|q: &[f64]| e.gravity(q, &u), declared, i, 1e-4)
    });
    let dq = ks
        .clone()
        .pseudo_inverse(1e-12 * ks.amax())
        .expect("a pseudo-inverse")
        * gravity_force;
    (&g * dq).iter().zip(&k).map(|(s, k)| k * s).collect()
}

#[test]
fn every_builtin_has_the_written_potentials_matrices_and_spring_forces() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/models");
    let mut seen = 0;
    for f in [
        "thesis-seated.hvm",
        "standing-15seg.hvm",
        "fairley-griffin-1989.hvm",
    ] {
        let text = std::fs::read_to_string(format!("{dir}/{f}")).expect("the model file");
        let family = humanvib_engine::compile_text(&text).expect("it compiles");
        for c in &family.members {
            let (m, name) = (&c.model, c.model.name.as_str());
            let builtin = humanvib_models::find(name).expect("a built-in");
            let info = builtin.info();
            let e = TapeEnergies::new(m);
            let degrees = coordinate_degrees(&m.tape, &vec![true; m.dof()]);
            assert!(m.springs.iter().all(|s| degrees[s.stretch as usize] <= 1));
            let built = build(&e, &info.operating_point, m.support_vars());
            let sys = builtin.linear_system();
            let n = m.dof();
            let [mq, mu, muu] = blocks(&built.mass, n);
            let [cq, cu, cuu] = blocks(&built.damping, n);
            let [kq, ku, kuu] = blocks(&built.stiffness, n);
            // Measured: M and C to 1.2e-16 of their largest entry; K to 5.5e-14 (the
            // pendulums' Hess(V_g) by differences), the lumped models' exactly.
            for (what, got, want, rel) in [
                ("M", &sys.mass, &mq, 1e-15),
                ("Mu", &sys.support_mass, &mu, 1e-15),
                ("Muu", &sys.support_mass_uu, &muu, 1e-15),
                ("C", &sys.damping, &cq, 1e-15),
                ("Cu", &sys.support_damping, &cu, 1e-15),
                ("Cuu", &sys.support_damping_uu, &cuu, 1e-15),
                ("K", &sys.stiffness, &kq, 3e-13),
                ("Ku", &sys.support_stiffness, &ku, 3e-13),
                ("Kuu", &sys.support_stiffness_uu, &kuu, 3e-13),
            ] {
                close(&format!("{name} {what}"), got, want, rel);
            }
            assert!(
                built.gradient.amax() <= 1e-9 * built.scale,
                "{name}: the operating point is no equilibrium: {:e} of {:e}",
                built.gradient.amax(),
                built.scale
            );
            let old = old_rule_forces(&e, &info.declared_point, m.support_vars());
            // Measured: k s exactly, the old rule to 3.5e-14 of the largest force.
            let largest = old.iter().fold(0.0f64, |a, f| a.max(f.abs()));
            for (i, ((got, now), was)) in (info.spring_forces.iter())
                .zip(&built.forces)
                .zip(&old)
                .enumerate()
            {
                let spring = &info.springs[i];
                assert!(
                    (got - now).abs() <= 1e-14 * largest,
                    "{name}: spring {spring}: {got} against k s = {now}"
                );
                assert!(
                    (got - was).abs() <= 2e-13 * largest,
                    "{name}: spring {spring}: {got} against the old rule's {was}"
                );
            }
            seen += 1;
        }
    }
    assert_eq!(seen, humanvib_models::builtin().len());
}
