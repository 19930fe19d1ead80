//! Damped modes against independent solutions: classical (Rayleigh) damping against the
//! closed form `zeta = a / (2 w) + b w / 2`, an overdamped mode included, and a
//! non-classical 2-DOF model against the roots of its characteristic polynomial, each root
//! given to an undamped mode here by trying every valid assignment.

use humanvib::damped_modes::{DampedMode, damped_modes};
use humanvib::{Model, human_model};
use nalgebra::{Complex, DMatrix};
use std::f64::consts::TAU;

human_model! {
    /// Three masses in a chain on the floor.
    pub model Chain {
        parameters {
            m1 = 2 kg; m2 = 1.5 kg; m3 = 1 kg; k1 = 4000 N/m; k2 = 3000 N/m; k3 = 2000 N/m;
        }
        coordinates { z1, z2, z3 }
        supports { floor }
        bodies {
            b1: point(m1) at (0 m, z1);
            b2: point(m2) at (0 m, z2);
            b3: point(m3) at (0 m, z3);
        }
        springs { k1: b1.z - floor.z; k2: b2.z - b1.z; k3: b3.z - b2.z; }
    }
}

human_model! {
    /// Two equal oscillators beside a third: a repeated frequency.
    pub model Twins {
        parameters { m = 1 kg; k = 900 N/m; m3 = 2 kg; k3 = 200 N/m; }
        coordinates { z1, z2, z3 }
        supports { floor }
        bodies {
            b1: point(m) at (0 m, z1);
            b2: point(m) at (0 m, z2);
            b3: point(m3) at (0 m, z3);
        }
        springs {
            k1: b1.z - floor.z, stiffness k;
            k2: b2.z - floor.z, stiffness k;
            k3: b3.z - floor.z;
        }
    }
}

human_model! {
    /// Two masses in a chain (2 kg, 1 kg; 300 N/m, 100 N/m).
    pub model TwoMass {
        parameters { m1 = 2 kg; m2 = 1 kg; k1 = 300 N/m; k2 = 100 N/m; }
        coordinates { z1, z2 }
        supports { floor }
        bodies { b1: point(m1) at (0 m, z1); b2: point(m2) at (0 m, z2); }
        springs { k1: b1.z - floor.z; k2: b2.z - b1.z; }
    }
}

/// Asserts that `mode` is the classical mode of circular frequency `w` and ratio `zeta`:
/// its decay rates are the roots' `zeta w -+ w sqrt(zeta^2 - 1)` when overdamped.
fn assert_classical(mode: &DampedMode, w: f64, zeta: f64, what: &str) {
    assert!(
        (mode.damping_ratio - zeta).abs() < 1e-9,
        "{what}: {mode:?}, zeta {zeta}"
    );
    assert!(
        (mode.natural_frequency_hz * TAU - w).abs() < 1e-9 * w,
        "{what}: {mode:?}"
    );
    if zeta < 1.0 {
        let damped = w * (1.0 - zeta * zeta).sqrt() / TAU;
        assert!(
            (mode.damped_frequency_hz - damped).abs() < 1e-9 * w,
            "{what}: {mode:?}"
        );
        assert_eq!(mode.decay_rates_per_s.len(), 1, "{what}");
        assert!(
            (mode.decay_rates_per_s[0] - zeta * w).abs() < 1e-9 * w,
            "{what}"
        );
    } else {
        assert_eq!(mode.damped_frequency_hz, 0.0, "{what}: {mode:?}");
        let s = w * (zeta * zeta - 1.0).sqrt();
        let expected = [zeta * w - s, zeta * w + s];
        for (r, e) in mode.decay_rates_per_s.iter().zip(expected) {
            assert!(
                (r - e).abs() < 1e-9 * e,
                "{what}: {mode:?}, rates {expected:?}"
            );
        }
        assert_eq!(mode.decay_rates_per_s.len(), 2, "{what}");
    }
}

/// Rayleigh damping `C = a M + b K`: every mode's ratio is `a / (2 w) + b w / 2`, in the
/// order of the undamped modes; here the top two modes are overdamped (ratios 1.2 and 1.7),
/// so that their four real eigenvalues paired by size would give two wrong modes.
#[test]
fn rayleigh_damping_gives_every_mode_its_closed_form_ratio_overdamped_ones_too() {
    let (a, b) = (3.0, 0.045);
    let mut system = Chain.linear_system();
    system.damping = &system.mass * a + &system.stiffness * b;
    let modes = system.modes().unwrap();
    let damped = damped_modes(&system).unwrap();
    assert_eq!(damped.len(), 3);
    let mut overdamped = 0;
    for (i, (mode, undamped)) in damped.iter().zip(&modes.modes).enumerate() {
        let w = undamped.omega;
        let zeta = a / (2.0 * w) + b * w / 2.0;
        overdamped += usize::from(zeta > 1.0);
        assert_classical(mode, w, zeta, &format!("mode {i}"));
    }
    assert_eq!(overdamped, 2, "{damped:?}");
}

/// Two equal frequencies (any pair of shapes in their plane is a pair of modes): Rayleigh
/// damping still gives each mode its closed form, a repeated one twice.
#[test]
fn a_repeated_frequency_keeps_its_closed_form_ratios() {
    let (a, b) = (40.0, 0.002);
    let mut system = Twins.linear_system();
    system.damping = &system.mass * a + &system.stiffness * b;
    let modes = system.modes().unwrap();
    assert!((modes.modes[1].omega - modes.modes[2].omega).abs() < 1e-9);
    for (i, (mode, undamped)) in damped_modes(&system)
        .unwrap()
        .iter()
        .zip(&modes.modes)
        .enumerate()
    {
        let w = undamped.omega;
        assert_classical(mode, w, a / (2.0 * w) + b * w / 2.0, &format!("mode {i}"));
    }
}

/// The roots of `p(x) = sum coefficients[k] x^k` by the Durand-Kerner iteration.
fn roots(coefficients: &[f64]) -> Vec<Complex<f64>> {
    let degree = coefficients.len() - 1;
    let lead = coefficients[degree];
    let p = |x: Complex<f64>| {
        coefficients
            .iter()
            .rev()
            .fold(Complex::new(0.0, 0.0), |acc, &c| acc * x + c / lead)
    };
    let seed = Complex::new(0.4, 0.9) * 20.0;
    let mut z: Vec<Complex<f64>> = (0..degree)
        .map(|k| seed.powu(k as u32 + 1) / 20f64.powi(k as i32))
        .collect();
    for _ in 0..500 {
        for i in 0..degree {
            let denominator = (0..degree)
                .filter(|&j| j != i)
                .fold(Complex::new(1.0, 0.0), |acc, j| acc * (z[i] - z[j]));
            let step = p(z[i]) / denominator;
            z[i] -= step;
        }
    }
    z
}

/// The non-classical model: `TwoMass` with a damper `c` from mass 1 to the floor. Its
/// characteristic polynomial `det(l^2 M + l C + K)` is
/// `(2 l^2 + c l + 400)(l^2 + 100) - 100^2 = 2 l^4 + c l^3 + 600 l^2 + 100 c l + 30000`.
/// An eigenvector is `x = (l^2 + 100, 100)` (the second row); its participation in undamped
/// mode i is `|phi_i^T M x|^2` normalized, `phi_i` the 2x2 problem's shapes
/// (`w^2 = 150 -+ 50 sqrt 3`, `phi ~ (1, (400 - 2 w^2) / 100)`). Each assignment of the four
/// roots to the two modes, two to a mode, a conjugate pair or two real roots together, is
/// tried: the one of largest participation is the expected one.
fn expected_non_classical(c: f64) -> Vec<(f64, f64, Vec<f64>)> {
    let lambdas = roots(&[30000.0, 100.0 * c, 600.0, c, 2.0]);
    let mass = [2.0, 1.0];
    let shapes: Vec<[f64; 2]> = [150.0 - 50.0 * 3f64.sqrt(), 150.0 + 50.0 * 3f64.sqrt()]
        .iter()
        .map(|w2| {
            let v = [1.0, (400.0 - 2.0 * w2) / 100.0];
            let norm = (mass[0] * v[0] * v[0] + mass[1] * v[1] * v[1]).sqrt();
            [v[0] / norm, v[1] / norm]
        })
        .collect();
    let weight = |l: Complex<f64>, i: usize| {
        let x = [l * l + 100.0, Complex::new(100.0, 0.0)];
        let p: Vec<f64> = shapes
            .iter()
            .map(|s| (x[0] * s[0] * mass[0] + x[1] * s[1] * mass[1]).norm_sqr())
            .collect();
        p[i] / (p[0] + p[1])
    };
    let real = |l: &Complex<f64>| l.im.abs() < 1e-9 * l.norm();
    let together = |a: Complex<f64>, b: Complex<f64>| {
        (real(&a) && real(&b)) || ((a - b.conj()).norm() < 1e-9 * a.norm() && !real(&a))
    };
    // The two roots that go with mode 0; the others go with mode 1.
    let mut best: Option<(f64, [usize; 2])> = None;
    for (i, j) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
        let rest: Vec<usize> = (0..4).filter(|&k| k != i && k != j).collect();
        if !together(lambdas[i], lambdas[j]) || !together(lambdas[rest[0]], lambdas[rest[1]]) {
            continue;
        }
        let sum = weight(lambdas[i], 0)
            + weight(lambdas[j], 0)
            + weight(lambdas[rest[0]], 1)
            + weight(lambdas[rest[1]], 1);
        if best.is_none_or(|(b, _)| sum > b) {
            best = Some((sum, [i, j]));
        }
    }
    let [i, j] = best.expect("a valid assignment").1;
    let rest: Vec<usize> = (0..4).filter(|&k| k != i && k != j).collect();
    [[i, j], [rest[0], rest[1]]]
        .iter()
        .map(|&[a, b]| {
            let (la, lb) = (lambdas[a], lambdas[b]);
            if real(&la) {
                let (ra, rb) = (-la.re, -lb.re);
                let w = (ra * rb).sqrt();
                (
                    -(la.re + lb.re) / (2.0 * w),
                    0.0,
                    vec![ra.min(rb), ra.max(rb)],
                )
            } else {
                (-la.re / la.norm(), la.im.abs() / TAU, vec![-la.re])
            }
        })
        .collect()
}

/// A damper on one mass only (not a combination of M and K): each mode's ratio, damped
/// frequency and decay rates are those of the characteristic polynomial's roots given to it
/// as `expected_non_classical` does; light (both underdamped), heavy (an overdamped mode
/// and one nearly undamped, mass 1 held by the damper) and between.
#[test]
fn non_classical_damping_matches_the_characteristic_polynomial_mode_by_mode() {
    for c in [20.0, 60.0, 150.0, 2000.0] {
        let mut system = TwoMass.linear_system();
        system.damping = DMatrix::from_row_slice(2, 2, &[c, 0.0, 0.0, 0.0]);
        let damped = damped_modes(&system).unwrap();
        let expected = expected_non_classical(c);
        for (i, (mode, (zeta, fd, rates))) in damped.iter().zip(&expected).enumerate() {
            let what = format!("c = {c}, mode {i}: {mode:?}, expected {expected:?}");
            assert!((mode.damping_ratio - zeta).abs() < 1e-9, "{what}");
            assert!((mode.damped_frequency_hz - fd).abs() < 1e-9, "{what}");
            assert_eq!(mode.decay_rates_per_s.len(), rates.len(), "{what}");
            for (r, e) in mode.decay_rates_per_s.iter().zip(rates) {
                assert!((r - e).abs() < 1e-9 * e.max(1.0), "{what}");
            }
        }
    }
}
