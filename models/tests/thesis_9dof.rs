//! The generated 9-DOF lumped model against the thesis's printed matrices (section 3.8).
//!
//! Every expected value is typed from the thesis's text (the printed mass and stiffness
//! matrices of section 3.8, the springs of Table 3.6) or from the re-computed natural
//! frequencies of the reading notes, never copied from the program's output.

mod common;

use common::{COORDS_9, PRINTED_K9};
use humanvib::Model;
use humanvib::modal::solve;
use humanvib_models::thesis::Thesis9Dof;
use nalgebra::{DMatrix, SymmetricEigen};

const N: usize = 9;

/// Coordinate order of the printed matrices.
const COORDS: [&str; N] = COORDS_9;

/// The diagonal of the mass matrix printed in section 3.8 (`m=[...]`), kg.
const PRINTED_M_DIAGONAL: [f64; N] = [18.13, 18.13, 8.06, 8.06, 9.70, 9.70, 14.76, 14.76, 2.80];

/// Natural frequencies of the printed matrices, Hz (re-computed, see the reading notes).
const FREQUENCIES_HZ: [f64; N] = [
    17.123, 24.014, 35.260, 43.098, 48.701, 68.294, 78.364, 91.292, 106.786,
];

/// Table 3.6, kN/m.
mod table_3_6 {
    pub const K34: f64 = 1306.99;
    pub const K2H: f64 = 1599.42;
    pub const K21: f64 = 327.28;
    pub const K1H: f64 = 146.91;
    pub const K54: f64 = 261.90;
    pub const K43: f64 = 456.04;
    pub const K32: f64 = 578.66;
    pub const K42: f64 = 714.77;
    pub const K2V: f64 = 2140.37;
    pub const K1V: f64 = 209.86;
    pub const K4H: f64 = 2642.92;
    pub const K4V: f64 = 793.07;
}

fn idx(name: &str) -> usize {
    COORDS.iter().position(|c| *c == name).unwrap()
}

fn printed_k() -> DMatrix<f64> {
    DMatrix::from_fn(N, N, |i, j| PRINTED_K9[i][j])
}

fn printed_m() -> DMatrix<f64> {
    DMatrix::from_fn(
        N,
        N,
        |i, j| if i == j { PRINTED_M_DIAGONAL[i] } else { 0.0 },
    )
}

#[test]
fn coordinates_are_in_the_printed_order() {
    assert_eq!(Thesis9Dof::COORDINATES, COORDS);
}

#[test]
fn stiffness_equals_the_printed_matrix() {
    let k = Thesis9Dof::STIFFNESS;
    for i in 0..N {
        for j in 0..N {
            let (got, want) = (k[(i, j)], PRINTED_K9[i][j]);
            assert!(
                (got - want).abs() <= 1.0,
                "K[{}, {}] = {got} N/m, printed {want} N/m",
                COORDS[i],
                COORDS[j]
            );
        }
    }
}

#[test]
fn mass_equals_the_printed_diagonal() {
    let m = Thesis9Dof::MASS;
    for i in 0..N {
        for j in 0..N {
            if i == j {
                let want = PRINTED_M_DIAGONAL[i];
                assert!(
                    (m[(i, i)] - want).abs() <= 1e-12 * want,
                    "M[{0}, {0}] = {1} kg, printed {want} kg",
                    COORDS[i],
                    m[(i, i)]
                );
            } else {
                assert_eq!(
                    m[(i, j)],
                    0.0,
                    "M[{}, {}] must be zero",
                    COORDS[i],
                    COORDS[j]
                );
            }
        }
    }
}

#[test]
fn natural_frequencies_and_residuals() {
    let sys = Thesis9Dof.linear_system();
    let modes = solve(&sys.mass, &sys.stiffness).unwrap();
    let f = modes.frequencies_hz();
    assert_eq!(f.len(), N);
    for (k, (got, want)) in f.iter().zip(FREQUENCIES_HZ).enumerate() {
        assert!(
            (got - want).abs() <= 1e-4 * want,
            "mode {k}: {got} Hz, expected {want} Hz (0.01 %)"
        );
    }
    common::assert_residuals_below_1e_10(&sys, &modes);
    for mode in &modes.modes {
        let omega = 2.0 * std::f64::consts::PI * mode.frequency_hz;
        assert!((omega * omega - mode.eigenvalue).abs() <= 1e-12 * mode.eigenvalue);
    }
}

/// The frequency list itself, from the printed (typed-in) matrices and a solver written here
/// (Cholesky, then a symmetric eigen-solution): the list is that of the thesis's matrices.
#[test]
fn frequency_list_belongs_to_the_printed_matrices() {
    let l = printed_m().cholesky().unwrap().l();
    let linv = l.clone().try_inverse().unwrap();
    let a = &linv * printed_k() * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::try_new(a, 1e-15, 10_000).unwrap();
    let mut f: Vec<f64> = eig
        .eigenvalues
        .iter()
        .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    for (got, want) in f.iter().zip(FREQUENCIES_HZ) {
        assert!((got - want).abs() <= 1e-4 * want, "{got} Hz vs {want} Hz");
    }
}

/// Every diagonal entry is the sum of the Table 3.6 springs touching that coordinate, and
/// every off-diagonal entry is minus the spring joining the two coordinates.
#[test]
fn entries_are_the_table_3_6_springs() {
    use table_3_6::*;
    let kn = 1000.0;
    let touching: [(&str, &[f64]); N] = [
        ("z1", &[K1V]),
        ("x1", &[K1H, K21]),
        ("z2", &[K2V, K32, K42]),
        ("x2", &[K2H, K21]),
        ("z3", &[K32, K43]),
        ("x3", &[K34]),
        ("z4", &[K42, K43, K4V, K54]),
        ("x4", &[K34, K4H]),
        ("z5", &[K54]),
    ];
    let k = Thesis9Dof::STIFFNESS;
    for (name, springs) in touching {
        let i = idx(name);
        let want: f64 = springs.iter().sum::<f64>() * kn;
        assert!(
            (k[(i, i)] - want).abs() <= 1e-9 * want,
            "K[{name}, {name}] = {}, springs sum to {want}",
            k[(i, i)]
        );
    }
    // e.g. the thesis-notes example: K[z4, z4] = k42 + k43 + k4v + k54 = 2 225 780 N/m.
    assert!((k[(idx("z4"), idx("z4"))] - 2_225_780.0).abs() <= 1e-6);
    let couplings = [
        ("x1", "x2", K21),
        ("z2", "z3", K32),
        ("z2", "z4", K42),
        ("z3", "z4", K43),
        ("x3", "x4", K34),
        ("z4", "z5", K54),
    ];
    for i in 0..N {
        for j in 0..N {
            if i == j {
                continue;
            }
            let want = couplings
                .iter()
                .find(|(a, b, _)| (idx(a), idx(b)) == (i, j) || (idx(a), idx(b)) == (j, i))
                .map_or(0.0, |c| -c.2 * kn);
            assert!(
                (k[(i, j)] - want).abs() <= 1e-9 * want.abs().max(1.0),
                "K[{}, {}] = {}, expected {want}",
                COORDS[i],
                COORDS[j],
                k[(i, j)]
            );
        }
    }
}

/// The model settles from its declared configuration (every coordinate zero, every spring
/// unstressed) to where its springs carry gravity: K dq = -w, w the weights m_i g on the
/// vertical coordinates (K is constant: every stretch is linear), and the generated
/// gradient is zero there.
#[test]
fn operating_point_is_an_equilibrium() {
    assert_eq!(Thesis9Dof::DECLARED_POINT, [0.0; N]);
    assert_eq!(Thesis9Dof::EQUILIBRIUM, Thesis9Dof::OPERATING_POINT);
    let dq = nalgebra::SVector::<f64, N>::from(Thesis9Dof::STATIC_DEFLECTION);
    for i in 0..N {
        let q = Thesis9Dof::DECLARED_POINT[i] + dq[i];
        assert!(
            (Thesis9Dof::EQUILIBRIUM[i] - q).abs() <= 1e-15,
            "{}",
            COORDS[i]
        );
    }
    let w = nalgebra::SVector::<f64, N>::from_fn(|i, _| {
        if i % 2 == 0 {
            PRINTED_M_DIAGONAL[i] * 9.81
        } else {
            0.0
        }
    });
    let r = Thesis9Dof::STIFFNESS * dq + w;
    assert!(r.amax() <= 1e-9 * w.amax(), "K dq + w = {r}");
    assert!(dq[0] < 0.0 && dq[1] == 0.0, "it sinks, straight down");
    let scale = 54.0 * 9.81;
    for i in 0..N {
        assert!(
            Thesis9Dof::GRADIENT[i].abs() <= 1e-9 * scale,
            "dV/d{} = {}",
            COORDS[i],
            Thesis9Dof::GRADIENT[i]
        );
    }
}

/// The springs to the floor, the seat and the backrest carry the whole weight, in compression;
/// the horizontal springs carry nothing.
#[test]
fn static_spring_forces_carry_the_weight() {
    let weight = (18.13 + 8.06 + 9.70 + 14.76 + 2.80) * 9.81;
    let force = |name: &str| {
        let i = Thesis9Dof::SPRINGS.iter().position(|s| *s == name).unwrap();
        Thesis9Dof::SPRING_FORCES[i]
    };
    let supported = force("k1v") + force("k2v") + force("k4v");
    assert!(
        (supported + weight).abs() <= 1e-9 * weight,
        "support springs carry {supported} N, weight {weight} N"
    );
    for name in ["k1h", "k2h", "k21", "k34", "k4h"] {
        assert!(
            force(name).abs() <= 1e-9 * weight,
            "{name}: {} N",
            force(name)
        );
    }
    // The head hangs on k54 alone: it carries the head's weight.
    assert!((force("k54") + 2.80 * 9.81).abs() <= 1e-9 * weight);
}
