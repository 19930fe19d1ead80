//! Tests of `humanvib::response` (frequency responses, damping) and
//! `humanvib::state_space`.
//!
//! Expected values come from closed forms derived here (one mass on a base, a two-mass
//! chain solved by Cramer's rule, a pendulum hanging from a moving frame), from physical
//! identities (momentum: the apparent mass is `Σ m_i T_i`; `Z = iω M`), or from a second
//! method (direct against modal, state space against both); never from the code's output.
//! The systems are assembled here from energies written term by term over the full vector
//! `[q; u]`, independently of the model language.

use std::borrow::Cow;
use std::f64::consts::TAU;
use std::sync::Arc;

use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, ItemKind, Method, Quantity,
    ResponseError, Selector,
};
use humanvib::state_space::{StateInput, StateOutput, StateSpace};
use humanvib::{CoordinateKind, LinearSystem, Matrices, Model, ModelInfo, human_model};
use nalgebra::{Complex, DMatrix, DVector};

mod common;
#[path = "../../macros/engine/tests/support/random.rs"]
mod random;
use common::{CHAIN2, ONE_DOF};
use random::Xorshift;

type C64 = Complex<f64>;

fn c(re: f64, im: f64) -> C64 {
    Complex::new(re, im)
}

/// Energies over the full vector `z = [q; u]` (u: x, z of each support), each element a
/// linear stretch `a·z`: a mass adds `m a aᵀ` to the full mass matrix, a spring `k a aᵀ`
/// to the full stiffness, a damper `c a aᵀ` to the full damping.
struct Builder {
    n: usize,
    mass: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    damping: DMatrix<f64>,
    outputs: Vec<DVector<f64>>,
}

impl Builder {
    fn new(n: usize, supports: usize) -> Self {
        let size = n + 2 * supports;
        Builder {
            n,
            mass: DMatrix::zeros(size, size),
            stiffness: DMatrix::zeros(size, size),
            damping: DMatrix::zeros(size, size),
            outputs: Vec::new(),
        }
    }

    fn vector(&self, terms: &[(usize, f64)]) -> DVector<f64> {
        let mut a = DVector::zeros(self.mass.nrows());
        for &(i, v) in terms {
            a[i] += v;
        }
        a
    }

    fn mass(&mut self, m: f64, terms: &[(usize, f64)]) -> &mut Self {
        let a = self.vector(terms);
        self.mass += &a * a.transpose() * m;
        self
    }

    fn spring(&mut self, k: f64, terms: &[(usize, f64)]) -> &mut Self {
        let a = self.vector(terms);
        self.stiffness += &a * a.transpose() * k;
        self
    }

    fn damper(&mut self, cv: f64, terms: &[(usize, f64)]) -> &mut Self {
        let a = self.vector(terms);
        self.damping += &a * a.transpose() * cv;
        self
    }

    fn output(&mut self, terms: &[(usize, f64)]) -> &mut Self {
        let a = self.vector(terms);
        self.outputs.push(a);
        self
    }

    fn build(&self, info: &ModelInfo) -> LinearSystem {
        let n = self.n;
        let v = self.mass.nrows() - n;
        let qq = |m: &DMatrix<f64>| m.view((0, 0), (n, n)).into_owned();
        let qu = |m: &DMatrix<f64>| m.view((0, n), (n, v)).into_owned();
        let uu = |m: &DMatrix<f64>| m.view((n, n), (v, v)).into_owned();
        let no = self.outputs.len();
        LinearSystem {
            info: Arc::new(info.clone()),
            matrices: Matrices {
                mass: qq(&self.mass),
                stiffness: qq(&self.stiffness),
                damping: qq(&self.damping),
                support_mass: qu(&self.mass),
                support_stiffness: qu(&self.stiffness),
                support_damping: qu(&self.damping),
                support_mass_uu: uu(&self.mass),
                support_stiffness_uu: uu(&self.stiffness),
                support_damping_uu: uu(&self.damping),
                output_coordinates: DMatrix::from_fn(no, n, |r, c| self.outputs[r][c]),
                output_supports: DMatrix::from_fn(no, v, |r, c| self.outputs[r][n + c]),
            },
        }
    }
}

/// Rayleigh damping `C = alpha M + beta K`.
fn rayleigh(alpha: f64, beta: f64) -> Damping {
    Damping::Rayleigh { alpha, beta }
}

static LENGTHS: [CoordinateKind; 8] = [CoordinateKind::Length; 8];
static NAMES: [Cow<str>; 8] = [
    Cow::Borrowed("q0"),
    Cow::Borrowed("q1"),
    Cow::Borrowed("q2"),
    Cow::Borrowed("q3"),
    Cow::Borrowed("q4"),
    Cow::Borrowed("q5"),
    Cow::Borrowed("q6"),
    Cow::Borrowed("q7"),
];
static ZEROS: [f64; 8] = [0.0; 8];

const M1: f64 = 10.0;
const K1: f64 = 4000.0; // ω_n = 20 rad/s
const ZETA1: f64 = 0.1;

/// One mass `m` on `k` and `c` to the base's z (variables: q = 0, base.x = 1, base.z = 2).
fn one_dof(cv: f64) -> LinearSystem {
    let mut b = Builder::new(1, 1);
    b.mass(M1, &[(0, 1.0)])
        .spring(K1, &[(0, 1.0), (2, -1.0)])
        .damper(cv, &[(0, 1.0), (2, -1.0)])
        .output(&[(0, 1.0)]);
    b.build(&ONE_DOF)
}

fn base_z() -> Input {
    Input::Support(Excitation::new(["base"], Axis::Z))
}

fn transmissibility(output: &str) -> Quantity {
    Quantity::Transmissibility {
        output: output.into(),
    }
}

fn relative(a: C64, b: C64) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn one_dof_transmissibility_matches_the_closed_form() {
    let omega_n = (K1 / M1).sqrt();
    let cv = 2.0 * ZETA1 * (K1 * M1).sqrt();
    let grid = FrequencyGrid::log(0.1, 100.0, 400).unwrap();
    // The model's damper, the same c as Rayleigh (α m + β k = 20 + 20) and as modal ζ:
    // all three are one damper between the mass and the base.
    let cases = [
        (one_dof(cv), Damping::Model),
        (one_dof(0.0), rayleigh(2.0, 0.005)),
        (one_dof(0.0), Damping::Modal(ZETA1)),
    ];
    for (system, damping) in cases {
        let damped = DampedSystem::new(&system, damping.clone()).unwrap();
        for method in [Method::Direct, Method::Modal] {
            let t = damped
                .frequency_response(&base_z(), &transmissibility("mass_z"), &grid, method)
                .unwrap();
            assert_eq!(t.method, method);
            let magnitude = t.magnitude();
            for (i, &f) in grid.frequencies_hz().iter().enumerate() {
                let r = TAU * f / omega_n;
                let two_zeta_r = 2.0 * ZETA1 * r;
                let expected = ((1.0 + two_zeta_r.powi(2))
                    / ((1.0 - r * r).powi(2) + two_zeta_r.powi(2)))
                .sqrt();
                let err = (magnitude[i] - expected).abs() / expected;
                assert!(err < 1e-10, "{damping:?} {method}: {f} Hz: {err:e}");
                // The complex value: (k + iωc) / (k - ω² m + iωc).
                let w = TAU * f;
                let exact = c(K1, w * cv) / c(K1 - w * w * M1, w * cv);
                assert!(relative(t.values[i], exact) < 1e-10);
            }
        }
    }
}

#[test]
fn one_dof_phase_is_reported_in_degrees() {
    let cv = 2.0 * ZETA1 * (K1 * M1).sqrt();
    let damped = DampedSystem::new(&one_dof(cv), Damping::Model).unwrap();
    let f_n = (K1 / M1).sqrt() / TAU;
    let grid = FrequencyGrid::from_frequencies(vec![f_n]).unwrap();
    let t = damped
        .frequency_response(
            &base_z(),
            &transmissibility("mass_z"),
            &grid,
            Method::Direct,
        )
        .unwrap();
    // At r = 1: T = (1 + 2iζ) / (2iζ), phase atan2(-1, 2ζ) = -78.69°.
    let expected = (-1.0f64).atan2(2.0 * ZETA1).to_degrees();
    assert!((t.phase_deg()[0] - expected).abs() < 1e-9);
    assert_eq!(t.unit, "1");
    assert_eq!(t.label, "transmissibility mass_z / base.z");
}

const CH: (f64, f64, f64, f64, f64, f64) = (8.0, 3.0, 6.0e4, 2.0e4, 300.0, 80.0);

fn chain2() -> LinearSystem {
    let (m1, m2, k1, k2, c1, c2) = CH;
    // Variables: z1 = 0, z2 = 1, base.x = 2, base.z = 3.
    let mut b = Builder::new(2, 1);
    b.mass(m1, &[(0, 1.0)])
        .mass(m2, &[(1, 1.0)])
        .spring(k1, &[(0, 1.0), (3, -1.0)])
        .spring(k2, &[(1, 1.0), (0, -1.0)])
        .damper(c1, &[(0, 1.0), (3, -1.0)])
        .damper(c2, &[(1, 1.0), (0, -1.0)])
        .output(&[(0, 1.0)])
        .output(&[(1, 1.0)]);
    b.build(&CHAIN2)
}

/// The chain per unit base displacement, by Cramer's rule on
/// `[[z1 + z2 - ω² m1, -z2], [-z2, z2 - ω² m2]] Q = [z1, 0]` with `z_i = k_i + iω c_i`.
fn chain2_closed_form(f: f64) -> (C64, C64, C64) {
    let (m1, m2, k1, k2, c1, c2) = CH;
    let w = TAU * f;
    let z1 = c(k1, w * c1);
    let z2 = c(k2, w * c2);
    let a11 = z1 + z2 - w * w * m1;
    let a12 = -z2;
    let a22 = z2 - w * w * m2;
    let det = a11 * a22 - a12 * a12;
    let q1 = z1 * a22 / det;
    let q2 = -(a12 * z1) / det;
    // The base pushes the chain through k1, c1: F = z1 (U - Q1); over U'' = -ω² U.
    let apparent = z1 * (c(1.0, 0.0) - q1) / (-w * w);
    (q1, q2, apparent)
}

#[test]
fn two_mass_chain_matches_cramers_rule() {
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    // Dampers in the ratio of the springs' would be classical; these are not.
    assert!(!damped.is_classical());
    let grid = FrequencyGrid::log(0.2, 200.0, 300).unwrap();
    let get = |q: Quantity| {
        damped
            .frequency_response(&base_z(), &q, &grid, Method::Auto)
            .unwrap()
    };
    let t1 = get(transmissibility("m1_z"));
    let t2 = get(transmissibility("m2_z"));
    let am = get(Quantity::ApparentMass);
    assert_eq!(t1.method, Method::Direct);
    for (i, &f) in grid.frequencies_hz().iter().enumerate() {
        let (q1, q2, apparent) = chain2_closed_form(f);
        assert!(relative(t1.values[i], q1) < 1e-10, "{f} Hz");
        assert!(relative(t2.values[i], q2) < 1e-10, "{f} Hz");
        assert!(relative(am.values[i], apparent) < 1e-9, "{f} Hz");
        // Momentum: the base force accelerates both masses, so M = m1 T1 + m2 T2.
        let momentum = t1.values[i] * CH.0 + t2.values[i] * CH.1;
        assert!(relative(am.values[i], momentum) < 1e-8, "{f} Hz");
    }
}

const TWO_SUPPORTS: ModelInfo = ModelInfo {
    name: Cow::Borrowed("two-supports"),
    description: Cow::Borrowed(
        "bodies between a floor and a seat, one placed relative to the seat",
    ),
    coordinates: Cow::Borrowed(&[
        Cow::Borrowed("za"),
        Cow::Borrowed("zb"),
        Cow::Borrowed("rc"),
        Cow::Borrowed("xb"),
    ]),
    kinds: Cow::Borrowed(&[CoordinateKind::Length; 4]),
    supports: Cow::Borrowed(&[Cow::Borrowed("seat"), Cow::Borrowed("floor")]),
    springs: Cow::Borrowed(&[
        Cow::Borrowed("ka"),
        Cow::Borrowed("kab"),
        Cow::Borrowed("kb"),
        Cow::Borrowed("kc"),
        Cow::Borrowed("kbc"),
        Cow::Borrowed("kbx"),
        Cow::Borrowed("kfx"),
    ]),
    outputs: Cow::Borrowed(&[
        Cow::Borrowed("a_z"),
        Cow::Borrowed("b_z"),
        Cow::Borrowed("c_z"),
        Cow::Borrowed("b_x"),
    ]),
    operating_point: Cow::Borrowed(&[0.0; 4]),
    declared_point: Cow::Borrowed(&[0.0; 4]),
    settle: false,
    spring_kinds: Cow::Borrowed(&[CoordinateKind::Length; 7]),
    spring_forces: Cow::Borrowed(&[0.0; 7]),
    allow_free_modes: false,
};

const MASSES: [f64; 4] = [12.0, 20.0, 4.0, 6.0]; // m_a, m_b, m_c, m_r (rigid on the seat)

/// Four coordinates and two supports. Variables: za 0, zb 1, rc 2, xb 3, seat.x 4,
/// seat.z 5, floor.x 6, floor.z 7. Body c sits at (seat.x, seat.z + rc): its kinetic
/// energy couples rc with the seat (`Mu`, `Muu`); a rigid mass m_r rides on the seat.
fn two_supports(dampers: bool) -> LinearSystem {
    let [ma, mb, mc, mr] = MASSES;
    let mut b = Builder::new(4, 2);
    b.mass(ma, &[(0, 1.0)])
        .mass(mb, &[(1, 1.0)])
        .mass(mb, &[(3, 1.0)])
        .mass(mc, &[(5, 1.0), (2, 1.0)])
        .mass(mc, &[(4, 1.0)])
        .mass(mr, &[(4, 1.0)])
        .mass(mr, &[(5, 1.0)])
        .spring(5.0e4, &[(0, 1.0), (7, -1.0)])
        .spring(3.0e4, &[(1, 1.0), (0, -1.0)])
        .spring(8.0e4, &[(1, 1.0), (5, -1.0)])
        .spring(1.5e4, &[(2, 1.0)])
        .spring(1.0e4, &[(5, 1.0), (2, 1.0), (1, -1.0)])
        .spring(4.0e4, &[(3, 1.0), (4, -1.0)])
        .spring(2.0e4, &[(3, 1.0), (6, -1.0)])
        .output(&[(0, 1.0)])
        .output(&[(1, 1.0)])
        .output(&[(5, 1.0), (2, 1.0)])
        .output(&[(3, 1.0)]);
    if dampers {
        b.damper(400.0, &[(0, 1.0), (7, -1.0)])
            .damper(150.0, &[(1, 1.0), (5, -1.0)])
            .damper(30.0, &[(2, 1.0)])
            .damper(90.0, &[(3, 1.0), (6, -1.0)]);
    }
    b.build(&TWO_SUPPORTS)
}

#[test]
fn apparent_mass_tends_to_the_moving_mass_and_impedance_is_i_omega_times_it() {
    let [ma, mb, mc, mr] = MASSES;
    let both = |axis| Input::Support(Excitation::new(["seat", "floor"], axis));
    for damping in [Damping::Model, rayleigh(1.0, 2e-3)] {
        let damped = DampedSystem::new(&two_supports(true), damping).unwrap();
        let grid = FrequencyGrid::log(1e-3, 100.0, 200).unwrap();
        for (axis, total) in [(Axis::Z, ma + mb + mc + mr), (Axis::X, mb + mc + mr)] {
            let m = damped
                .frequency_response(&both(axis), &Quantity::ApparentMass, &grid, Method::Direct)
                .unwrap();
            let z = damped
                .frequency_response(&both(axis), &Quantity::Impedance, &grid, Method::Direct)
                .unwrap();
            assert_eq!((m.unit, z.unit), ("kg", "N*s/m"));
            // At 1 mHz the body moves rigidly with the supports to (ω/ω_1)² ~ 1e-7.
            assert!(
                relative(m.values[0], c(total, 0.0)) < 1e-5,
                "{axis}: {}",
                m.values[0]
            );
            for i in 0..grid.len() {
                let w = TAU * grid.frequencies_hz()[i];
                let expected = m.values[i] * c(0.0, w);
                assert!(relative(z.values[i], expected) < 1e-12);
            }
        }
    }
}

human_model! {
    /// A pendulum hanging from a moving frame, and a body on a spring and a damper to it.
    pub model Hanging {
        parameters { m_p = 3 kg; l = 40 cm; m_b = 20 kg; k_b = 20 kN/m; c_b = 200 N*s/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle, x1 }
        supports { frame }
        bodies {
            bob: point(m_p);
            body: point(m_b) at (x1, 0 m);
        }
        joints { hinge: pin(th) from frame to bob, centre (0 m, -l); }
        springs { k_b: body.x - frame.x; }
        dampers {
            c_b: body.x - frame.x;
            c_th: th, damping 0.5 N*m*s/rad;
        }
        outputs { bob_x: bob.x; body_x: body.x; }
    }
}

#[test]
fn a_generated_pendulum_on_a_moving_frame_matches_its_closed_form() {
    let (mp, l, mb, kb, cb, cth, g) = (3.0, 0.4, 20.0, 2.0e4, 200.0, 0.5, 9.81);
    let damped = DampedSystem::new(&Hanging.linear_system(), Damping::Model).unwrap();
    let grid = FrequencyGrid::log(1e-3, 50.0, 150).unwrap();
    let response = |axis, quantity: &Quantity| {
        let frame = Input::Support(Excitation::new(["frame"], axis));
        damped
            .frequency_response(&frame, quantity, &grid, Method::Direct)
            .unwrap()
    };
    let am_x = response(Axis::X, &Quantity::ApparentMass);
    let am_z = response(Axis::Z, &Quantity::ApparentMass);
    let bob = response(Axis::X, &transmissibility("bob_x"));
    assert!(relative(am_x.values[0], c(mp + mb, 0.0)) < 1e-5);
    for (i, &f) in grid.frequencies_hz().iter().enumerate() {
        let w = TAU * f;
        // m l² θ'' + c θ' + m g l θ = -m l x'': Θ/X = m l ω² / (m g l - m l² ω² + iω c).
        let theta = c(mp * l * w * w, 0.0) / c(mp * g * l - mp * l * l * w * w, w * cth);
        // The bob: x = frame.x + l θ; the frame pushes it with m (x'' + l θ'').
        let body = c(kb, w * cb) / c(kb - w * w * mb, w * cb);
        let expected = (c(1.0, 0.0) + theta * l) * mp + body * mb;
        // The support force sums static terms of size k U that cancel to m ω² U, so it
        // keeps about ε k / (m ω²) of relative precision at low frequency.
        let tol = 1e-10 + 1e-14 * kb / ((mp + mb) * w * w);
        assert!(relative(am_x.values[i], expected) < tol, "{f} Hz");
        assert!(relative(bob.values[i], c(1.0, 0.0) + theta * l) < 1e-9);
        // Vertically the bob moves rigidly with the frame, the body not at all.
        assert!(relative(am_z.values[i], c(mp, 0.0)) < 1e-12);
    }
}

/// An `r` x `c` matrix of numbers uniform in [-1, 1), from a seeded generator, so that the
/// random systems are reproducible.
fn random_matrix(rng: &mut Xorshift, r: usize, c: usize) -> DMatrix<f64> {
    DMatrix::from_fn(r, c, |_, _| 2.0 * rng.unit() - 1.0)
}

const RANDOM6: ModelInfo = ModelInfo {
    name: Cow::Borrowed("random-6"),
    description: Cow::Borrowed("a random symmetric positive definite system"),
    coordinates: Cow::Borrowed(NAMES.as_slice().split_at(6).0),
    kinds: Cow::Borrowed(LENGTHS.as_slice().split_at(6).0),
    supports: Cow::Borrowed(&[Cow::Borrowed("s0"), Cow::Borrowed("s1")]),
    springs: Cow::Borrowed(&[]),
    outputs: Cow::Borrowed(&[
        Cow::Borrowed("y0"),
        Cow::Borrowed("y1"),
        Cow::Borrowed("y2"),
    ]),
    operating_point: Cow::Borrowed(&[0.0; 6]),
    declared_point: Cow::Borrowed(&[0.0; 6]),
    settle: false,
    spring_kinds: Cow::Borrowed(&[]),
    spring_forces: Cow::Borrowed(&[]),
    allow_free_modes: false,
};

/// A random system: full `[q; u]` mass and stiffness matrices `A Aᵀ + d I`, so every block
/// is consistent with positive energies.
fn random_system(seed: u64) -> LinearSystem {
    let mut rng = Xorshift(seed);
    let size = 6 + 4;
    let spd = |rng: &mut Xorshift, scale: f64, shift: f64| {
        let a = random_matrix(rng, size, size);
        (&a * a.transpose() + DMatrix::identity(size, size) * shift) * scale
    };
    let mass = spd(&mut rng, 5.0, 0.5);
    let stiffness = spd(&mut rng, 1e5, 0.2);
    let damping = spd(&mut rng, 50.0, 0.1);
    let yq = random_matrix(&mut rng, 3, 6);
    let yu = random_matrix(&mut rng, 3, 4);
    let (n, v) = (6, 4);
    LinearSystem {
        info: Arc::new(RANDOM6),
        matrices: Matrices {
            mass: mass.view((0, 0), (n, n)).into_owned(),
            stiffness: stiffness.view((0, 0), (n, n)).into_owned(),
            damping: damping.view((0, 0), (n, n)).into_owned(),
            support_mass: mass.view((0, n), (n, v)).into_owned(),
            support_stiffness: stiffness.view((0, n), (n, v)).into_owned(),
            support_damping: damping.view((0, n), (n, v)).into_owned(),
            support_mass_uu: mass.view((n, n), (v, v)).into_owned(),
            support_stiffness_uu: stiffness.view((n, n), (v, v)).into_owned(),
            support_damping_uu: damping.view((n, n), (v, v)).into_owned(),
            output_coordinates: yq,
            output_supports: yu,
        },
    }
}

/// A chain of `n` masses: ground support - k - m0 - k - m1 ... , a second support (a
/// "backrest") tied to the middle mass; outputs every mass.
fn chain(n: usize) -> LinearSystem {
    static INFOS: std::sync::OnceLock<Vec<ModelInfo>> = std::sync::OnceLock::new();
    let infos = INFOS.get_or_init(|| {
        (0..=8)
            .map(|n| ModelInfo {
                name: Cow::Borrowed("chain"),
                description: Cow::Borrowed("a chain of masses between two supports"),
                coordinates: Cow::Borrowed(&NAMES[..n]),
                kinds: Cow::Borrowed(&LENGTHS[..n]),
                supports: Cow::Borrowed(&[Cow::Borrowed("floor"), Cow::Borrowed("backrest")]),
                springs: Cow::Borrowed(&[]),
                outputs: Cow::Borrowed(&NAMES[..n]),
                operating_point: Cow::Borrowed(&ZEROS[..n]),
                declared_point: Cow::Borrowed(&ZEROS[..n]),
                settle: false,
                spring_kinds: Cow::Borrowed(&[]),
                spring_forces: Cow::Borrowed(&[]),
                allow_free_modes: false,
            })
            .collect()
    });
    let mut b = Builder::new(n, 2);
    let (floor_z, back_x) = (n + 1, n + 2);
    for i in 0..n {
        b.mass(10.0 + 3.0 * i as f64, &[(i, 1.0)]);
        let k = 4.0e4 / (1.0 + i as f64);
        if i == 0 {
            b.spring(k, &[(0, 1.0), (floor_z, -1.0)]);
        } else {
            b.spring(k, &[(i, 1.0), (i - 1, -1.0)]);
        }
        b.output(&[(i, 1.0)]);
    }
    b.spring(1.0e4, &[(n / 2, 1.0), (back_x, -1.0)]);
    b.build(&infos[n])
}

/// `|a - b| <= 1e-8 |b| + 1e-12 max|b|`: relative agreement, with a floor at
/// anti-resonances where the value passes near zero.
fn assert_agree(a: &[C64], b: &[C64], what: &str) {
    let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.norm()));
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        let err = (x - y).norm();
        assert!(
            err <= 1e-8 * y.norm() + 1e-12 * scale,
            "{what} #{i}: {x} vs {y} ({:e})",
            err / y.norm()
        );
    }
}

fn all_quantities(system: &LinearSystem) -> Vec<(Input, Quantity)> {
    let mut cases = Vec::new();
    for s in 0..system.info.supports.len() {
        for axis in [Axis::X, Axis::Z] {
            let input = Input::Support(Excitation::new([s], axis));
            for o in 0..system.info.outputs.len() {
                cases.push((
                    input.clone(),
                    Quantity::Transmissibility { output: o.into() },
                ));
            }
            cases.push((input.clone(), Quantity::ApparentMass));
            cases.push((input.clone(), Quantity::Impedance));
        }
    }
    let all: Vec<usize> = (0..system.info.supports.len()).collect();
    cases.push((
        Input::Support(Excitation::new(all, Axis::Z)),
        Quantity::ApparentMass,
    ));
    for j in [0, system.dof() - 1] {
        let input = Input::Force {
            coordinate: j.into(),
        };
        cases.push((input.clone(), Quantity::Receptance { output: 0.into() }));
        cases.push((input, Quantity::Accelerance { output: 0.into() }));
    }
    cases
}

#[test]
fn direct_and_modal_agree_under_rayleigh_and_modal_damping() {
    let mut systems: Vec<LinearSystem> = (4..=6).map(chain).collect();
    systems.extend([1u64, 7, 42].map(random_system));
    let grid = FrequencyGrid::log(0.1, 300.0, 250).unwrap();
    for system in &systems {
        let n = system.dof();
        for damping in [
            rayleigh(0.8, 4e-4),
            Damping::Modal(0.05),
            Damping::ModalPerMode((0..n).map(|i| 0.02 + 0.03 * i as f64).collect()),
        ] {
            let damped = DampedSystem::new(system, damping.clone()).unwrap();
            assert!(damped.is_classical());
            for (input, quantity) in all_quantities(system) {
                let run = |method| {
                    damped
                        .frequency_response(&input, &quantity, &grid, method)
                        .unwrap()
                };
                let (direct, modal) = (run(Method::Direct), run(Method::Modal));
                assert_eq!(direct.label, modal.label);
                let what = format!("{} {damping:?} {}", system.info.name, direct.label);
                assert_agree(&modal.values, &direct.values, &what);
            }
        }
    }
}

#[test]
fn a_classical_model_damping_is_detected_and_solved_modally() {
    // Dampers proportional to the springs (c = 2e-3 k) are classical: C = 2e-3 K.
    let system = chain(5);
    let mut damped_system = system.clone();
    damped_system.damping = &system.stiffness * 2e-3;
    damped_system.support_damping = &system.support_stiffness * 2e-3;
    damped_system.support_damping_uu = &system.support_stiffness_uu * 2e-3;
    let damped = DampedSystem::new(&damped_system, Damping::Model).unwrap();
    assert!(damped.is_classical());
    // The same as Rayleigh with β = 2e-3 (its quasi-static construction gives Cu = β Ku).
    let rayleigh = DampedSystem::new(&system, rayleigh(0.0, 2e-3)).unwrap();
    let ratios = damped.modal_damping_ratios().unwrap();
    let modes = damped.modes();
    for (z, m) in ratios.iter().zip(&modes.modes) {
        assert!((z - 2e-3 * m.omega / 2.0).abs() < 1e-10 * z);
    }
    let grid = FrequencyGrid::linear(0.5, 60.0, 120).unwrap();
    let input = Input::Support(Excitation::new(["floor"], Axis::Z));
    for q in [transmissibility("q4"), Quantity::ApparentMass] {
        let a = damped
            .frequency_response(&input, &q, &grid, Method::Modal)
            .unwrap();
        let b = damped
            .frequency_response(&input, &q, &grid, Method::Direct)
            .unwrap();
        let r = rayleigh
            .frequency_response(&input, &q, &grid, Method::Direct)
            .unwrap();
        assert_agree(&a.values, &b.values, "model C modal vs direct");
        assert_agree(&r.values, &b.values, "Rayleigh vs model C");
    }
}

#[test]
fn repeated_frequencies_with_classical_damping_are_handled() {
    // Two identical, uncoupled oscillators: one repeated eigenvalue, any basis of it is
    // a set of modes. C = 0.01 K is classical whatever basis the eigen-solver returns.
    const TWIN: ModelInfo = ModelInfo {
        name: Cow::Borrowed("twins"),
        description: Cow::Borrowed("two identical oscillators"),
        coordinates: Cow::Borrowed(&[Cow::Borrowed("a"), Cow::Borrowed("b")]),
        kinds: Cow::Borrowed(&[CoordinateKind::Length; 2]),
        supports: Cow::Borrowed(&[Cow::Borrowed("base")]),
        springs: Cow::Borrowed(&[]),
        outputs: Cow::Borrowed(&[Cow::Borrowed("a"), Cow::Borrowed("b")]),
        operating_point: Cow::Borrowed(&[0.0; 2]),
        declared_point: Cow::Borrowed(&[0.0; 2]),
        settle: false,
        spring_kinds: Cow::Borrowed(&[]),
        spring_forces: Cow::Borrowed(&[]),
        allow_free_modes: false,
    };
    let mut b = Builder::new(2, 1);
    b.mass(5.0, &[(0, 1.0)])
        .mass(5.0, &[(1, 1.0)])
        .spring(2e4, &[(0, 1.0), (3, -1.0)])
        .spring(2e4, &[(1, 1.0), (3, -1.0)])
        .damper(200.0, &[(0, 1.0), (3, -1.0)])
        .damper(200.0, &[(1, 1.0), (3, -1.0)])
        .output(&[(0, 1.0)])
        .output(&[(1, 0.5), (0, 0.5)]);
    let damped = DampedSystem::new(&b.build(&TWIN), Damping::Model).unwrap();
    assert!(damped.is_classical());
    let grid = FrequencyGrid::log(1.0, 30.0, 60).unwrap();
    for q in [transmissibility("a"), transmissibility("b")] {
        let a = damped
            .frequency_response(&base_z(), &q, &grid, Method::Modal)
            .unwrap();
        let d = damped
            .frequency_response(&base_z(), &q, &grid, Method::Direct)
            .unwrap();
        assert_agree(&a.values, &d.values, "twins");
    }
}

#[test]
fn force_response_matches_the_chain_closed_form() {
    // A unit force on m2 of the chain: [[a11, a12], [a12, a22]] Q = [0, 1].
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    let grid = FrequencyGrid::log(0.5, 50.0, 80).unwrap();
    let input = Input::Force {
        coordinate: "z2".into(),
    };
    let rec = damped
        .frequency_response(
            &input,
            &Quantity::Receptance {
                output: "m1_z".into(),
            },
            &grid,
            Method::Direct,
        )
        .unwrap();
    let acc = damped
        .frequency_response(
            &input,
            &Quantity::Accelerance {
                output: "m2_z".into(),
            },
            &grid,
            Method::Direct,
        )
        .unwrap();
    let (m1, m2, k1, k2, c1, c2) = CH;
    for (i, &f) in grid.frequencies_hz().iter().enumerate() {
        let w = TAU * f;
        let (z1, z2) = (c(k1, w * c1), c(k2, w * c2));
        let (a11, a12, a22) = (z1 + z2 - w * w * m1, -z2, z2 - w * w * m2);
        let det = a11 * a22 - a12 * a12;
        assert!(relative(rec.values[i], -a12 / det) < 1e-10);
        assert!(relative(acc.values[i], a11 / det * (-w * w)) < 1e-10);
    }
    assert_eq!(rec.unit, "m/N");
}

#[test]
fn rayleigh_damping_acts_on_motion_relative_to_the_supports() {
    // The chain on its base follows the base rigidly when it moves slowly: S = [1, 1].
    // Mass-proportional damping α M then acts on q' - S u', so Cu = -α M S = -α [m1, m2]
    // (column base.z), and rigid motion of the base is not damped at all.
    let damped = DampedSystem::new(&chain2(), rayleigh(5.0, 0.0)).unwrap();
    let (s, cu, cuu) = (
        damped.quasi_static_influence(),
        damped.support_damping(),
        damped.support_damping_uu(),
    );
    for (i, m) in [CH.0, CH.1].into_iter().enumerate() {
        assert!(
            (s[(i, 1)] - 1.0).abs() < 1e-12,
            "S[{i}, base.z] = {}",
            s[(i, 1)]
        );
        assert!(s[(i, 0)].abs() < 1e-12);
        assert!((cu[(i, 1)] + 5.0 * m).abs() < 1e-9 * m);
    }
    // Cuu = Sᵀ C S = α (m1 + m2).
    assert!((cuu[(1, 1)] - 5.0 * (CH.0 + CH.1)).abs() < 1e-9);
    // Hence the apparent mass at low frequency is the total mass, undamped.
    let grid = FrequencyGrid::from_frequencies(vec![1e-3]).unwrap();
    let m = damped
        .frequency_response(&base_z(), &Quantity::ApparentMass, &grid, Method::Modal)
        .unwrap();
    assert!(relative(m.values[0], c(CH.0 + CH.1, 0.0)) < 1e-5);
}

#[test]
fn non_classical_damping_is_refused_by_the_modal_method_only() {
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    let grid = FrequencyGrid::linear(1.0, 10.0, 10).unwrap();
    let q = transmissibility("m2_z");
    let err = damped
        .frequency_response(&base_z(), &q, &grid, Method::Modal)
        .unwrap_err();
    match &err {
        ResponseError::NonClassicalDamping {
            mode_a,
            mode_b,
            coupling,
            tolerance,
        } => {
            assert_eq!((*mode_a, *mode_b), (0, 1));
            assert!(coupling > tolerance);
        }
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("not classical"), "{err}");
    assert!(
        damped
            .frequency_response(&base_z(), &q, &grid, Method::Direct)
            .is_ok()
    );
    assert!(damped.modal_damping_ratios().is_none());
}

#[test]
fn bad_grids_are_errors() {
    let bad = [
        FrequencyGrid::log(0.0, 10.0, 10),
        FrequencyGrid::log(-1.0, 10.0, 10),
        FrequencyGrid::log(1.0, 10.0, 1),
        FrequencyGrid::log(10.0, 1.0, 10),
        FrequencyGrid::log(1.0, 1.0, 10),
        FrequencyGrid::log(f64::NAN, 10.0, 10),
        FrequencyGrid::log(1.0, f64::INFINITY, 10),
        FrequencyGrid::linear(-1.0, 10.0, 10),
        FrequencyGrid::linear(0.0, 10.0, 0),
        FrequencyGrid::linear(0.0, f64::NAN, 10),
        FrequencyGrid::linear(0.0, 10.0, 100_000_000),
        FrequencyGrid::from_frequencies(vec![]),
        FrequencyGrid::from_frequencies(vec![1.0, 1.0]),
        FrequencyGrid::from_frequencies(vec![1.0, f64::NAN]),
        FrequencyGrid::from_frequencies(vec![-1.0]),
    ];
    for (i, g) in bad.into_iter().enumerate() {
        match g {
            Err(ResponseError::InvalidGrid { reason }) => assert!(!reason.is_empty()),
            other => panic!("case {i}: {other:?}"),
        }
    }
    let e = FrequencyGrid::log(0.0, 10.0, 10).unwrap_err().to_string();
    assert!(e.contains("above 0 Hz"), "{e}");
    let g = FrequencyGrid::linear(0.0, 10.0, 2).unwrap();
    assert_eq!(g.frequencies_hz(), &[0.0, 10.0]);
}

#[test]
fn unknown_names_and_wrong_combinations_are_errors() {
    let damped = DampedSystem::new(&two_supports(true), Damping::Model).unwrap();
    let grid = FrequencyGrid::log(1.0, 10.0, 5).unwrap();
    let run = |input: Input, q: Quantity| {
        damped
            .frequency_response(&input, &q, &grid, Method::Direct)
            .unwrap_err()
    };
    let seat = || Input::Support(Excitation::new(["seat"], Axis::Z));

    let e = run(
        Input::Support(Excitation::new(["sofa"], Axis::Z)),
        Quantity::ApparentMass,
    );
    assert_eq!(
        e,
        ResponseError::Unknown {
            kind: ItemKind::Support,
            name: "`sofa`".to_string(),
            known: vec!["seat".to_string(), "floor".to_string()],
        }
    );
    assert_eq!(
        e.to_string(),
        "the model has no support `sofa`; its supports are: seat, floor"
    );
    let e = run(
        Input::Support(Excitation::new([5usize], Axis::Z)),
        Quantity::ApparentMass,
    );
    assert!(e.to_string().contains("no support #5"), "{e}");
    let e = run(seat(), transmissibility("head_z"));
    assert!(
        e.to_string()
            .contains("no output `head_z`; its outputs are: a_z, b_z, c_z, b_x"),
        "{e}"
    );
    let e = run(
        Input::Support(Excitation::new(Vec::<Selector>::new(), Axis::Z)),
        Quantity::ApparentMass,
    );
    assert!(matches!(e, ResponseError::NoSupportSelected { .. }));
    let e = run(
        Input::Support(Excitation::new(["seat", "seat"], Axis::Z)),
        Quantity::ApparentMass,
    );
    assert_eq!(
        e,
        ResponseError::DuplicateSupport {
            name: "seat".to_string()
        }
    );
    let e = run(
        Input::Force {
            coordinate: "zz".into(),
        },
        Quantity::Receptance {
            output: "a_z".into(),
        },
    );
    assert!(matches!(
        e,
        ResponseError::Unknown {
            kind: ItemKind::Coordinate,
            ..
        }
    ));
    let e = run(
        Input::Force {
            coordinate: "za".into(),
        },
        Quantity::ApparentMass,
    );
    assert!(matches!(e, ResponseError::QuantityInput { .. }), "{e:?}");
    let e = run(
        seat(),
        Quantity::Receptance {
            output: "a_z".into(),
        },
    );
    assert!(matches!(e, ResponseError::QuantityInput { .. }), "{e:?}");

    let with_zero = FrequencyGrid::linear(0.0, 10.0, 11).unwrap();
    let e = damped
        .frequency_response(&seat(), &Quantity::Impedance, &with_zero, Method::Direct)
        .unwrap_err();
    assert_eq!(
        e,
        ResponseError::ZeroFrequency {
            quantity: "mechanical impedance"
        }
    );
    // Transmissibility at 0 Hz is the static ratio, and defined.
    assert!(
        damped
            .frequency_response(
                &seat(),
                &transmissibility("b_z"),
                &with_zero,
                Method::Direct
            )
            .is_ok()
    );
}

#[test]
fn bad_damping_is_an_error() {
    let system = chain(4);
    let cases = [
        rayleigh(-1.0, 0.0),
        rayleigh(0.0, f64::NAN),
        Damping::Modal(-0.1),
        Damping::Modal(f64::INFINITY),
        Damping::ModalPerMode(vec![0.1, 0.1, -0.1, 0.1]),
    ];
    for d in cases {
        let e = DampedSystem::new(&system, d.clone()).unwrap_err();
        assert!(matches!(e, ResponseError::InvalidDamping { .. }), "{d:?}");
    }
    let e = DampedSystem::new(&system, Damping::ModalPerMode(vec![0.1; 3])).unwrap_err();
    assert_eq!(
        e,
        ResponseError::DampingRatioCount {
            expected: 4,
            found: 3
        }
    );
    for text in [
        "rayleigh:1",
        "modal:",
        "modal:x",
        "viscous",
        "rayleigh:1,2,3",
    ] {
        assert!(text.parse::<Damping>().is_err(), "{text}");
    }
    // `none` is the model's own dampers, as on the command line; `zero` removes them.
    assert_eq!("None".parse::<Damping>().unwrap(), Damping::Model);
    assert_eq!(" Zero ".parse::<Damping>().unwrap(), Damping::Zero);
    assert!("y".parse::<Axis>().is_err());
}

#[test]
fn malformed_systems_are_errors_not_panics() {
    let mut system = chain2();
    system.support_stiffness = DMatrix::zeros(2, 3);
    let e = DampedSystem::new(&system, Damping::Model).unwrap_err();
    assert_eq!(
        e,
        ResponseError::Shape {
            matrix: "support_stiffness",
            expected: (2, 2),
            found: (2, 3)
        }
    );
    let mut system = chain2();
    system.damping[(1, 0)] = f64::NAN;
    let e = DampedSystem::new(&system, Damping::Model).unwrap_err();
    assert_eq!(
        e,
        ResponseError::NonFinite {
            matrix: "damping",
            row: 1,
            col: 0
        }
    );
    let mut system = chain2();
    system.mass[(1, 1)] = 0.0;
    assert!(matches!(
        DampedSystem::new(&system, Damping::Model),
        Err(ResponseError::Modal(_))
    ));
}

#[test]
fn an_undamped_resonance_hit_exactly_is_reported() {
    // m = 1, k = (2π · 1 Hz)²: K - ω² M is exactly zero at 1 Hz.
    let mut b = Builder::new(1, 1);
    b.mass(1.0, &[(0, 1.0)])
        .spring(TAU * TAU, &[(0, 1.0), (2, -1.0)])
        .output(&[(0, 1.0)]);
    let damped = DampedSystem::new(&b.build(&ONE_DOF), Damping::Zero).unwrap();
    let grid = FrequencyGrid::from_frequencies(vec![0.5, 1.0, 2.0]).unwrap();
    let e = damped
        .frequency_response(
            &base_z(),
            &transmissibility("mass_z"),
            &grid,
            Method::Direct,
        )
        .unwrap_err();
    assert_eq!(e, ResponseError::Singular { frequency_hz: 1.0 });
}

#[test]
fn state_space_reproduces_the_frequency_responses() {
    for damping in [Damping::Model, rayleigh(1.0, 1e-3)] {
        let damped = DampedSystem::new(&two_supports(true), damping).unwrap();
        let seat = Excitation::new(["seat"], Axis::Z);
        let both_x = Excitation::new(["seat", "floor"], Axis::X);
        let inputs = [
            StateInput::SupportAcceleration(seat.clone()),
            StateInput::SupportAcceleration(both_x.clone()),
            StateInput::Force("zb".into()),
        ];
        let outputs = [
            StateOutput::Acceleration("c_z".into()),
            StateOutput::Displacement("a_z".into()),
            StateOutput::SupportForce(seat.clone()),
            StateOutput::SupportForce(both_x.clone()),
            StateOutput::Coordinate("za".into()),
            StateOutput::Velocity("b_x".into()),
        ];
        let ss = StateSpace::new(&damped, &inputs, &outputs).unwrap();
        assert_eq!(ss.a.shape(), (12, 12));
        assert_eq!(ss.b.shape(), (12, 3));
        assert_eq!(ss.c.shape(), (6, 12));
        assert_eq!(ss.inputs, ["a[seat.z]", "a[seat.x+floor.x]", "F[zb]"]);
        assert_eq!(ss.outputs[2], "F[seat.z]");
        assert_eq!(ss.states[8], "u[seat.z]");
        let grid = FrequencyGrid::log(0.3, 80.0, 40).unwrap();
        let frf = |input: Input, q: Quantity| {
            damped
                .frequency_response(&input, &q, &grid, Method::Direct)
                .unwrap()
        };
        let seat_in = Input::Support(seat.clone());
        let both_in = Input::Support(both_x.clone());
        let force = Input::Force {
            coordinate: "zb".into(),
        };
        let t_c = frf(seat_in.clone(), transmissibility("c_z"));
        let t_a = frf(seat_in.clone(), transmissibility("a_z"));
        let am_seat = frf(seat_in, Quantity::ApparentMass);
        let am_x = frf(both_in.clone(), Quantity::ApparentMass);
        let t_bx = frf(both_in, transmissibility("b_x"));
        let rec = frf(
            force.clone(),
            Quantity::Receptance {
                output: "a_z".into(),
            },
        );
        let acc = frf(
            force,
            Quantity::Accelerance {
                output: "c_z".into(),
            },
        );
        for (i, &f) in grid.frequencies_hz().iter().enumerate() {
            let h = ss.transfer(f).unwrap();
            let w = TAU * f;
            let tol = 1e-9;
            // Acceleration over acceleration: the transmissibility.
            assert!(relative(h[(0, 0)], t_c.values[i]) < tol, "{f}");
            // Displacement over acceleration: T / (-ω²).
            assert!(relative(h[(1, 0)], t_a.values[i] / (-w * w)) < tol);
            // Force over acceleration: the apparent mass.
            assert!(relative(h[(2, 0)], am_seat.values[i]) < tol);
            assert!(relative(h[(3, 1)], am_x.values[i]) < tol);
            // Velocity over acceleration: T / (iω).
            assert!(relative(h[(5, 1)], t_bx.values[i] / c(0.0, w)) < tol);
            // Under the force: receptance and accelerance.
            assert!(relative(h[(1, 2)], rec.values[i]) < tol);
            assert!(relative(h[(0, 2)], acc.values[i]) < tol);
        }
    }
}

#[test]
fn state_space_poles_are_the_natural_frequencies_when_undamped() {
    let damped = DampedSystem::new(&chain(5), Damping::Zero).unwrap();
    let ss = StateSpace::new(
        &damped,
        &[StateInput::Force("q0".into())],
        &[StateOutput::Coordinate("q4".into())],
    )
    .unwrap();
    let poles = ss.a.complex_eigenvalues();
    let mut imag: Vec<f64> = poles.iter().map(|p| p.im).filter(|v| *v > 0.0).collect();
    imag.sort_by(f64::total_cmp);
    let omegas: Vec<f64> = damped.modes().modes.iter().map(|m| m.omega).collect();
    assert_eq!(imag.len(), omegas.len());
    for (a, b) in imag.iter().zip(&omegas) {
        assert!((a - b).abs() < 1e-8 * b, "{a} vs {b}");
    }
    for p in poles.iter() {
        assert!(p.re.abs() < 1e-8 * p.norm());
    }
    let e = StateSpace::new(&damped, &[], &[StateOutput::Coordinate("q4".into())]).unwrap_err();
    assert_eq!(e, ResponseError::NoInputSelected);
}
