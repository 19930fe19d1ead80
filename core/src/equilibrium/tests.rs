//! The equilibrium of hand-written potentials against closed forms.

use super::*;
use crate::energies::State;
use num_dual::DualNum;

const G: f64 = 9.81;

/// A model given by its gravity potential, its stretches and their constants, `q(i)` the
/// coordinates (no motion terms: the statics do not read them).
macro_rules! statics {
    ($name:ident, |$q:ident| gravity: $g:expr, stretches: $s:expr, k: $k:expr) => {
        struct $name;
        impl Energies for $name {
            fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
                s.qd.iter()
                    .fold(D::zero(), |a, v| a + v.clone() * v.clone())
            }
            fn dissipation<D: DualNum<Primitive = f64>>(&self, _: &State<'_, D>) -> D {
                D::zero()
            }
            fn gravity<D: DualNum<Primitive = f64>>(&self, x: &[D], _: &[D]) -> D {
                let $q = |i: usize| x[i].clone();
                $g
            }
            #[allow(unused_variables)]
            fn stretches<D: DualNum<Primitive = f64>>(&self, x: &[D], _: &[D]) -> Vec<D> {
                let $q = |i: usize| x[i].clone();
                $s
            }
            fn spring_constants(&self) -> Vec<f64> {
                $k.to_vec()
            }
            fn outputs<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> {
                vec![]
            }
        }
    };
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs().max(1e-300),
        "{what}: got {got}, want {want}"
    );
}

// A string: a mass between walls at x = -L and x = +L on two springs of natural length
// L0 < L, no gravity; coordinates (x, z).
const L: f64 = 0.5;
const L0: f64 = 0.3;
const K_STRING: f64 = 1000.0;

statics!(
    String,
    |q| gravity: q(0) * 0.0,
    stretches: vec![
        ((q(0) + L).powi(2) + q(1).powi(2)).sqrt() - L0,
        ((q(0) - L).powi(2) + q(1).powi(2)).sqrt() - L0,
    ],
    k: [K_STRING, K_STRING]
);

/// At the centre each spring carries T = k (L - L0) = 200 N; the written potential's
/// Hessian there is 2k along the string and 2T/L across it (the geometric stiffness of
/// a tensioned string), with no coupling.
#[test]
fn a_pretensioned_string_is_stiff_across_by_two_t_over_l() {
    let t = K_STRING * (L - L0);
    let s = settle(&String, &[0.0, 0.0], 0, SettleOptions::default()).unwrap();
    assert_eq!(s.iterations, 0, "the centre is already balanced");
    let h = &s.potential.hessian;
    close("K_xx", h[(0, 0)], 2.0 * K_STRING, 1e-14);
    close("K_zz", h[(1, 1)], 2.0 * t / L, 1e-14);
    assert!(h[(0, 1)].abs() < 1e-12 * K_STRING);
    close("tension", s.potential.spring_forces[0], t, 1e-14);
    // Pulled aside and along, it comes back to the centre.
    let back = settle(&String, &[0.07, -0.04], 0, SettleOptions::default()).unwrap();
    assert!(back.q.iter().all(|v| v.abs() < 1e-12), "{:?}", back.q);
    assert!(back.iterations > 1);
}

// A 3 kg mass between a ceiling at z = +H and a floor at z = -H on two vertical springs of
// natural length L0 (k1 above, k2 below), under gravity; coordinates (x, z).
const H: f64 = 0.5;
const M: f64 = 3.0;
const K1: f64 = 800.0;
const K2: f64 = 500.0;

statics!(
    Slung,
    |q| gravity: q(1) * (M * G),
    stretches: vec![
        (q(0).powi(2) + (q(1) - H).powi(2)).sqrt() - L0,
        (q(0).powi(2) + (q(1) + H).powi(2)).sqrt() - L0,
    ],
    k: [K1, K2]
);

/// Balance along z: k1 (H - z - L0) - k2 (z + H - L0) = m g, so
/// z = ((k1 - k2)(H - L0) - m g) / (k1 + k2). There the Hessian is k1 + k2 along z and
/// T1/L1 + T2/L2 across, each spring of length L_i carrying T_i = k_i (L_i - L0).
#[test]
fn a_mass_slung_between_pretensioned_springs_settles_where_the_hand_formula_says() {
    let z = ((K1 - K2) * (H - L0) - M * G) / (K1 + K2);
    let s = settle(&Slung, &[0.02, 0.0], 0, SettleOptions::default()).unwrap();
    assert!(s.q[0].abs() < 1e-12, "x = {}", s.q[0]);
    close("z", s.q[1], z, 1e-12);
    let (l1, l2) = (H - z, z + H);
    let (t1, t2) = (K1 * (l1 - L0), K2 * (l2 - L0));
    close("T1", s.potential.spring_forces[0], t1, 1e-12);
    close("T2", s.potential.spring_forces[1], t2, 1e-12);
    let h = &s.potential.hessian;
    close("K_zz", h[(1, 1)], K1 + K2, 1e-12);
    close("K_xx", h[(0, 0)], t1 / l1 + t2 / l2, 1e-12);
}

// Two springs in parallel from a ceiling at z = 0 (natural lengths 0.40 m and 0.45 m) carry
// a 3 kg mass: statically indeterminate for a rule that ignores natural lengths.
const LA: f64 = 0.40;
const LB: f64 = 0.45;

statics!(
    Parallel,
    |q| gravity: q(0) * (M * G),
    stretches: vec![-q(0) - LA, -q(0) - LB],
    k: [K1, K2]
);

/// Balance: k1 (-z - LA) + k2 (-z - LB) = m g, so z = -(m g + k1 LA + k2 LB) / (k1 + k2),
/// and the load splits as the natural lengths dictate: T_a = k1 (-z - LA), T_b = k2 (-z - LB).
#[test]
fn parallel_springs_share_the_load_as_their_natural_lengths_dictate() {
    let z = -(M * G + K1 * LA + K2 * LB) / (K1 + K2);
    let s = settle(&Parallel, &[0.0], 0, SettleOptions::default()).unwrap();
    close("z", s.q[0], z, 1e-13);
    let (ta, tb) = (K1 * (-z - LA), K2 * (-z - LB));
    close("T_a", s.potential.spring_forces[0], ta, 1e-12);
    close("T_b", s.potential.spring_forces[1], tb, 1e-12);
    close("sum", ta + tb, M * G, 1e-13);
    // Not the split by stiffness alone (k1 / (k1 + k2) of the weight).
    assert!((ta - M * G * K1 / (K1 + K2)).abs() > 1.0);
}

// A pendulum (1 kg at 1 m, angle th from hanging straight down) on a torsional spring of
// 20 N*m/rad whose natural angle is 90 degrees.
const KT: f64 = 20.0;

statics!(
    Held,
    |q| gravity: -(q(0).cos()) * (1.0 * G * 1.0),
    stretches: vec![q(0) - std::f64::consts::FRAC_PI_2],
    k: [KT]
);

/// Balance: k_t (th - pi/2) + m g l sin th = 0, solved here by bisection on (0, pi/2),
/// where the left side rises from -k_t pi/2 to m g l; the Hessian is k_t + m g l cos th.
#[test]
fn a_pendulum_held_by_a_torsional_spring_settles_at_the_balance_of_moments() {
    let f = |th: f64| KT * (th - std::f64::consts::FRAC_PI_2) + G * th.sin();
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let th = 0.5 * (lo + hi);
    let s = settle(&Held, &[0.0], 0, SettleOptions::default()).unwrap();
    close("angle", s.q[0], th, 1e-12);
    close(
        "stiffness",
        s.potential.hessian[(0, 0)],
        KT + G * th.cos(),
        1e-12,
    );
}

statics!(Falling, |q| gravity: q(0) * (M * G), stretches: vec![], k: [0.0f64; 0]);

/// A mass that nothing holds has no equilibrium: the error names its coordinate and the
/// unbalanced force, its weight downward.
#[test]
fn a_mass_nothing_holds_has_no_equilibrium() {
    match settle(&Falling, &[0.0], 0, SettleOptions::default()) {
        Err(SettleError::Unbalanced {
            coordinate, force, ..
        }) => {
            assert_eq!(coordinate, 0);
            close("force", force, -M * G, 1e-15);
        }
        other => panic!("{other:?}"),
    }
}

/// Started upright, where gravity exerts no moment, the torsional spring's moment
/// k_t pi/2 is unbalanced: the search goes downhill and settles at the stable angle of the
/// test above, not at the upright balance of gravity alone.
#[test]
fn started_upright_the_held_pendulum_comes_down_to_its_stable_angle() {
    let s = settle(&Held, &[std::f64::consts::PI], 0, SettleOptions::default()).unwrap();
    assert!(
        s.q[0] > 0.0 && s.q[0] < std::f64::consts::FRAC_PI_2,
        "{:?}",
        s.q
    );
}
