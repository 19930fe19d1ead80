//! The dual-number Hessians against central finite differences of the same generated
//! energy functions, evaluated with plain `f64`.
//!
//! K = d2/dq2 [V_g(q) + 1/2 sum k_i s_i(q)^2] and M = d2T/dq'2 at the operating point q0
//! (for these models every stretch is linear in the coordinates, so K is the same at any
//! q, and an offset in a stretch would change it by nothing).
//! Both the compile-time constants (the interpreter's dual numbers) and the run-time
//! `Params::linearize()` (the generated code's dual numbers) are checked, the latter also
//! for random parameter values.

use humanvib::__private::{Energies, State};
use humanvib::LinearSystem;
use humanvib_models::thesis::{Thesis9Dof, Thesis9DofParams, Thesis11Dof, Thesis11DofParams};
use nalgebra::DMatrix;
use proptest::prelude::*;

/// Finite-difference step for a length coordinate (m): V is quadratic in the lengths, so
/// only round-off matters, and a millimetre keeps it far below the tolerance.
const STEP_LENGTH: f64 = 1e-3;
/// Finite-difference step for an angle (rad): the truncation error of the central second
/// difference of cos is h^2/12, about 1e-7 relative.
const STEP_ANGLE: f64 = 1e-3;
/// Step for the rates (m/s, rad/s): T is quadratic in them.
const STEP_RATE: f64 = 0.1;

/// Central second differences of `f` at `x0` with per-variable steps `h`.
fn fd_hessian(f: &dyn Fn(&[f64]) -> f64, x0: &[f64], h: &[f64]) -> DMatrix<f64> {
    let w = x0.len();
    let at = |d: &[(usize, f64)]| {
        let mut x = x0.to_vec();
        for &(i, s) in d {
            x[i] += s;
        }
        f(&x)
    };
    let f0 = f(x0);
    let mut hess = DMatrix::zeros(w, w);
    for i in 0..w {
        let hi = h[i];
        hess[(i, i)] = (at(&[(i, hi)]) - 2.0 * f0 + at(&[(i, -hi)])) / (hi * hi);
        for j in 0..i {
            let hj = h[j];
            let v = (at(&[(i, hi), (j, hj)]) - at(&[(i, hi), (j, -hj)]) - at(&[(i, -hi), (j, hj)])
                + at(&[(i, -hi), (j, -hj)]))
                / (4.0 * hi * hj);
            hess[(i, j)] = v;
            hess[(j, i)] = v;
        }
    }
    hess
}

/// Finite-difference linearization of generated energies: (stiffness over (q, u), mass
/// over (q', u')), both (n + s) x (n + s).
struct Fd {
    potential: DMatrix<f64>,
    kinetic: DMatrix<f64>,
}

fn fd<E: Energies>(e: &E, q0: &[f64], angle: &[bool], support_vars: usize) -> Fd {
    let n = q0.len();
    let u0 = vec![0.0; support_vars];
    let k = e.spring_constants();
    let v = |x: &[f64]| {
        let (q, u) = x.split_at(n);
        let s = e.stretches(q, u);
        let springs: f64 = (0..k.len()).map(|i| 0.5 * k[i] * s[i].powi(2)).sum();
        e.gravity(q, u) + springs
    };
    let mut x0 = q0.to_vec();
    x0.extend(&u0);
    let mut h: Vec<f64> = angle
        .iter()
        .map(|&a| if a { STEP_ANGLE } else { STEP_LENGTH })
        .collect();
    h.extend(std::iter::repeat_n(STEP_LENGTH, support_vars));
    let potential = fd_hessian(&v, &x0, &h);

    let t = |x: &[f64]| {
        let (qd, ud) = x.split_at(n);
        e.kinetic(&State {
            q: q0,
            qd,
            u: &u0,
            ud,
        })
    };
    let zeros = vec![0.0; n + support_vars];
    let kinetic = fd_hessian(&t, &zeros, &vec![STEP_RATE; n + support_vars]);
    Fd { potential, kinetic }
}

/// `got` (r x c, placed at (r0, c0) of the symmetric `full`) equals that block of `full`:
/// each entry within `rel` of max(|a|, |b|, sqrt(|full_ii| |full_jj|)), the last being the
/// natural scale of an off-diagonal entry of a symmetric matrix.
fn assert_block(
    what: &str,
    got: &DMatrix<f64>,
    full: &DMatrix<f64>,
    r0: usize,
    c0: usize,
    rel: f64,
) {
    let floor = 1e-12 * full.amax();
    for i in 0..got.nrows() {
        for j in 0..got.ncols() {
            let (a, b) = (got[(i, j)], full[(r0 + i, c0 + j)]);
            let scale = a.abs().max(b.abs()).max(
                (full[(r0 + i, r0 + i)] * full[(c0 + j, c0 + j)])
                    .abs()
                    .sqrt(),
            );
            assert!(
                (a - b).abs() <= rel * scale + floor,
                "{what}[{i}, {j}]: dual numbers {a}, finite differences {b}"
            );
        }
    }
}

fn check_system(
    what: &str,
    sys_mass: &DMatrix<f64>,
    sys_k: &DMatrix<f64>,
    sys_mu: &DMatrix<f64>,
    sys_ku: &DMatrix<f64>,
    f: &Fd,
) {
    let n = sys_mass.nrows();
    assert_block(&format!("{what} K"), sys_k, &f.potential, 0, 0, 1e-6);
    assert_block(&format!("{what} Ku"), sys_ku, &f.potential, 0, n, 1e-6);
    assert_block(&format!("{what} M"), sys_mass, &f.kinetic, 0, 0, 1e-6);
    assert_block(&format!("{what} Mu"), sys_mu, &f.kinetic, 0, n, 1e-6);
}

fn check_linear_system(what: &str, sys: &LinearSystem, f: &Fd) {
    check_system(
        what,
        &sys.mass,
        &sys.stiffness,
        &sys.support_mass,
        &sys.support_stiffness,
        f,
    );
}

fn dm<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

fn angles9() -> Vec<bool> {
    vec![false; 9]
}

fn angles11() -> Vec<bool> {
    let mut a = vec![false; 11];
    a[9] = true;
    a[10] = true;
    a
}

#[test]
fn constants_9dof_equal_finite_differences() {
    let p = Thesis9DofParams::default();
    let f = fd(
        &p,
        &Thesis9Dof::OPERATING_POINT,
        &angles9(),
        2 * Thesis9Dof::SUPPORTS.len(),
    );
    check_system(
        "9-DOF constants",
        &dm(&Thesis9Dof::MASS),
        &dm(&Thesis9Dof::STIFFNESS),
        &dm(&Thesis9Dof::SUPPORT_MASS),
        &dm(&Thesis9Dof::SUPPORT_STIFFNESS),
        &f,
    );
    check_linear_system("9-DOF linearize()", &p.linearize().unwrap(), &f);
}

#[test]
fn constants_11dof_equal_finite_differences() {
    let p = Thesis11DofParams::default();
    let f = fd(
        &p,
        &Thesis11Dof::OPERATING_POINT,
        &angles11(),
        2 * Thesis11Dof::SUPPORTS.len(),
    );
    check_system(
        "11-DOF constants",
        &dm(&Thesis11Dof::MASS),
        &dm(&Thesis11Dof::STIFFNESS),
        &dm(&Thesis11Dof::SUPPORT_MASS),
        &dm(&Thesis11Dof::SUPPORT_STIFFNESS),
        &f,
    );
    check_linear_system("11-DOF linearize()", &p.linearize().unwrap(), &f);
}

/// The finite differences are not blind: a wrong matrix fails the comparison.
#[test]
#[should_panic(expected = "finite differences")]
fn a_perturbed_stiffness_fails() {
    let p = Thesis11DofParams::default();
    let f = fd(&p, &Thesis11Dof::OPERATING_POINT, &angles11(), 6);
    let mut k = dm(&Thesis11Dof::STIFFNESS);
    k[(9, 9)] *= 1.0 + 1e-5;
    assert_block("K", &k, &f.potential, 0, 0, 1e-6);
}

fn scaled_9dof(f: &[f64]) -> Thesis9DofParams {
    let d = Thesis9DofParams::default();
    Thesis9DofParams {
        m1: d.m1 * f[0],
        m2: d.m2 * f[1],
        m3: d.m3 * f[2],
        m4: d.m4 * f[3],
        m5: d.m5 * f[4],
        k1v: d.k1v * f[5],
        k1h: d.k1h * f[6],
        k2v: d.k2v * f[7],
        k2h: d.k2h * f[8],
        k21: d.k21 * f[9],
        k32: d.k32 * f[10],
        k42: d.k42 * f[11],
        k43: d.k43 * f[12],
        k34: d.k34 * f[13],
        k54: d.k54 * f[14],
        k4v: d.k4v * f[15],
        k4h: d.k4h * f[16],
    }
}

fn scaled_11dof(f: &[f64]) -> Thesis11DofParams {
    let d = Thesis11DofParams::default();
    Thesis11DofParams {
        m1: d.m1 * f[0],
        m2: d.m2 * f[1],
        m3: d.m3 * f[2],
        m4: d.m4 * f[3],
        m5: d.m5 * f[4],
        m6: d.m6 * f[5],
        m7: d.m7 * f[6],
        l1: d.l1 * f[7],
        l2: d.l2 * f[8],
        k1v: d.k1v * f[9],
        k1h: d.k1h * f[10],
        k2v: d.k2v * f[11],
        k2h: d.k2h * f[12],
        k21: d.k21 * f[13],
        k32: d.k32 * f[14],
        k42: d.k42 * f[15],
        k43: d.k43 * f[16],
        k34: d.k34 * f[17],
        k54: d.k54 * f[18],
        k4v: d.k4v * f[19],
        k4h: d.k4h * f[20],
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_9dof_linearize_equals_finite_differences(
        factors in prop::collection::vec(0.5f64..2.0, 17)
    ) {
        let p = scaled_9dof(&factors);
        let sys = p.linearize().expect("a scaled thesis model is sound");
        let f = fd(&p, &Thesis9Dof::OPERATING_POINT, &angles9(), 6);
        check_linear_system("9-DOF", &sys, &f);
        // And a hand formula: K[z4, z4] = k42 + k43 + k4v + k54, M diagonal = masses.
        let want = p.k42 + p.k43 + p.k4v + p.k54;
        prop_assert!((sys.stiffness[(6, 6)] - want).abs() <= 1e-12 * want);
        prop_assert!((sys.mass[(6, 6)] - p.m4).abs() <= 1e-12 * p.m4);
    }

    #[test]
    fn random_11dof_linearize_equals_finite_differences(
        factors in prop::collection::vec(0.5f64..2.0, 21)
    ) {
        let p = scaled_11dof(&factors);
        let sys = p.linearize().expect("a scaled thesis model is sound");
        let f = fd(&p, &Thesis11Dof::OPERATING_POINT, &angles11(), 6);
        check_linear_system("11-DOF", &sys, &f);
        // And the pendulum's hand formulas.
        let g = 9.81;
        let k11 = (p.m6 * p.l1 / 2.0 + p.m7 * p.l1) * g;
        let k22 = p.m7 * g * p.l2 / 2.0;
        let m12 = p.m7 * p.l1 * p.l2 / 2.0;
        prop_assert!((sys.stiffness[(9, 9)] - k11).abs() <= 1e-12 * k11);
        prop_assert!((sys.stiffness[(10, 10)] - k22).abs() <= 1e-12 * k22);
        prop_assert!((sys.mass[(9, 10)] - m12).abs() <= 1e-12 * m12);
        prop_assert!((sys.mass[(6, 6)] - (p.m4 + p.m6 + p.m7)).abs() <= 1e-12 * sys.mass[(6, 6)]);
    }
}
