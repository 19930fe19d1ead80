//! The 15-segment standing body (`standing-15seg`, `standing-15seg-planar`) against the
//! thesis's printed Tables 3.2 and 3.4, assembled here by hand, and against closed forms.

use humanvib::Model;
use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Segment, Truncation};
use humanvib_models::standing::{Standing15Seg, Standing15SegPlanar};
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Table 3.2's printed masses, kg, by segment number M1 ... M15.
const MASSES: [f64; 15] = [
    2.247, 0.549, 10.395, 1.046, 1.046, 1.138, 1.138, 9.695, 8.058, 5.648, 5.648, 2.624, 2.624,
    0.791, 0.791,
];

/// Table 3.4: (joint, upper segment number, lower segment number, kv kN/m, kh kN/m); segment
/// 0 is the floor (the feet, segments 14 and 15, stand on it).
const JOINTS: [(&str, usize, usize, f64, f64); 14] = [
    ("K1", 1, 2, 645.93, 1045.29),
    ("K2", 2, 3, 440.50, 405.36),
    ("K3", 3, 8, 456.04, 1306.99),
    ("K4", 3, 4, 98.11, 1041.52),
    ("K5", 3, 5, 98.11, 1041.52),
    ("K6", 4, 6, 75.61, 2174.44),
    ("K7", 5, 7, 75.61, 2174.44),
    ("K8", 8, 9, 578.66, 996.42),
    ("K9", 9, 10, 1269.34, 163.65),
    ("K10", 9, 11, 1269.34, 163.65),
    ("K11", 10, 12, 120.86, 170.18),
    ("K12", 11, 13, 120.86, 170.18),
    ("K13", 12, 0, 2136.23, 129.24),
    ("K14", 13, 0, 2136.23, 129.24),
];

/// The segment number of each vertical coordinate, in the model's order.
const ORDER: [usize; 13] = [1, 2, 3, 8, 9, 4, 5, 6, 7, 10, 11, 12, 13];

fn index(segment: usize) -> Option<usize> {
    ORDER.iter().position(|&s| s == segment)
}

/// Mass and stiffness of one direction, assembled from the tables: every joint spring adds
/// k to both ends' diagonal and -k between them.
fn assembled(vertical: bool) -> (DMatrix<f64>, DMatrix<f64>) {
    let m = DMatrix::from_diagonal(&DVector::from_iterator(
        13,
        ORDER.iter().map(|&s| MASSES[s - 1]),
    ));
    let mut k = DMatrix::zeros(13, 13);
    for (_, a, b, kv, kh) in JOINTS {
        let kk = 1e3 * if vertical { kv } else { kh };
        let (i, j) = (index(a), index(b));
        for p in [i, j].into_iter().flatten() {
            k[(p, p)] += kk;
        }
        if let (Some(i), Some(j)) = (i, j) {
            k[(i, j)] -= kk;
            k[(j, i)] -= kk;
        }
    }
    (m, k)
}

/// Natural frequencies (Hz, ascending) of a diagonal-mass system.
fn frequencies(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let s = DMatrix::from_diagonal(&m.diagonal().map(|v| 1.0 / v.sqrt()));
    let mut f: Vec<f64> = SymmetricEigen::new(&s * k * &s)
        .eigenvalues
        .iter()
        .map(|l| l.sqrt() / std::f64::consts::TAU)
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

/// The two frequencies (Hz) of a chain fixed at both ends: m_a between k_a (to the fixed
/// end) and k_b (to m_b), m_b between k_b and k_c (to the other fixed end).
fn two_mass(ma: f64, mb: f64, ka: f64, kb: f64, kc: f64) -> [f64; 2] {
    // det(K - w^2 M) = 0: ma mb w^4 - (ma (kb + kc) + mb (ka + kb)) w^2 + (ka kb + kb kc + kc ka).
    let a = ma * mb;
    let b = ma * (kb + kc) + mb * (ka + kb);
    let c = ka * kb + kb * kc + kc * ka;
    let d = (b * b - 4.0 * a * c).sqrt();
    [(b - d) / (2.0 * a), (b + d) / (2.0 * a)].map(|w2| w2.sqrt() / std::f64::consts::TAU)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[test]
fn matrices_are_the_tables_assembled_by_hand() {
    let (m, k) = assembled(true);
    assert_eq!(Standing15Seg::COORDINATES.len(), 13);
    for i in 0..13 {
        for j in 0..13 {
            assert!(
                close(Standing15Seg::MASS[(i, j)], m[(i, j)], 1e-12),
                "M {i} {j}"
            );
            assert!(
                close(Standing15Seg::STIFFNESS[(i, j)], k[(i, j)], 1e-9),
                "K {i} {j}: {} vs {}",
                Standing15Seg::STIFFNESS[(i, j)],
                k[(i, j)]
            );
        }
    }
    // The neck carries K1 above and K2 below.
    assert!(close(Standing15Seg::STIFFNESS[(1, 1)], 1086.43e3, 1e-12));
}

/// The model's `n` natural frequencies, each within 1e-9 of `want`'s.
fn assert_frequencies(model: &dyn Model, n: usize, want: &[f64]) {
    let got = model.linear_system().modes().unwrap().frequencies_hz();
    assert_eq!(got.len(), n);
    for (g, w) in got.iter().zip(want) {
        assert!(close(*g, *w, 1e-9), "{g} vs {w}");
    }
}

#[test]
fn frequencies_equal_the_hand_assembled_eigenvalues() {
    let (m, k) = assembled(true);
    let want = frequencies(&m, &k);
    assert_frequencies(&Standing15Seg, 13, &want);
}

#[test]
fn antisymmetric_limb_modes_have_their_closed_forms() {
    // Left and right moving opposite: the torso stays still, each limb is a two-mass chain.
    let got = Standing15Seg
        .linear_system()
        .modes()
        .unwrap()
        .frequencies_hz();
    let has = |f: f64| got.iter().any(|g| close(*g, f, 1e-9));
    // Arm: upper arm on K4 to the (still) upper torso, lower arm on K6 below it, free end.
    let arm = two_mass(1.046, 1.138, 98.11e3, 75.61e3, 0.0);
    // Leg: upper leg on K9 to the (still) pelvis, lower leg on K11, ankle K13 to the floor.
    let leg = two_mass(5.648, 2.624, 1269.34e3, 120.86e3, 2136.23e3);
    for f in arm.into_iter().chain(leg) {
        assert!(has(f), "{f} Hz not among {got:?}");
    }
}

#[test]
fn the_feet_ride_on_the_floor_and_the_ankles_carry_the_body() {
    let floor_z = 1; // floor.x, floor.z
    // The feet move rigidly with the floor: their mass is the floor's, not the modes'.
    assert!(close(
        Standing15Seg::SUPPORT_MASS_UU[(floor_z, floor_z)],
        2.0 * 0.791,
        1e-12
    ));
    // The lower legs stand on the floor through the ankles.
    let (rll, lll) = (index(12).unwrap(), index(13).unwrap());
    assert!(close(
        Standing15Seg::SUPPORT_STIFFNESS[(rll, floor_z)],
        -2136.23e3,
        1e-12
    ));
    assert!(close(
        Standing15Seg::SUPPORT_STIFFNESS[(lll, floor_z)],
        -2136.23e3,
        1e-12
    ));
    // Statics: each ankle carries half the weight of everything above the feet
    // (compression, negative in tension-positive convention); the shoulders the arms'.
    let above_feet: f64 = MASSES[..13].iter().sum();
    let force = |name: &str| {
        let i = Standing15Seg::SPRINGS
            .iter()
            .position(|s| *s == name)
            .unwrap();
        Standing15Seg::SPRING_FORCES[i]
    };
    assert!(close(force("k13v"), -above_feet * 9.81 / 2.0, 1e-9));
    assert!(close(force("k14v"), -above_feet * 9.81 / 2.0, 1e-9));
    // K4 holds the right arm up: it hangs in tension.
    assert!(close(force("k4v"), (1.046 + 1.138) * 9.81, 1e-9));
    assert!(close(force("k1v"), -2.247 * 9.81, 1e-9));
}

#[test]
fn planar_variant_adds_the_fore_and_aft_chain_uncoupled() {
    let (mv, kv) = assembled(true);
    let (mh, kh) = assembled(false);
    let mut want = frequencies(&mv, &kv);
    want.extend(frequencies(&mh, &kh));
    want.sort_by(f64::total_cmp);
    assert_frequencies(&Standing15SegPlanar, 26, &want);
    // No coupling between the directions.
    for i in 0..13 {
        for j in 13..26 {
            assert_eq!(Standing15SegPlanar::STIFFNESS[(i, j)], 0.0);
            assert_eq!(Standing15SegPlanar::MASS[(i, j)], 0.0);
        }
    }
}

#[test]
fn from_the_chain_within_0_3_percent_of_the_printed_parameters() {
    let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
    for (model, sys) in [
        (ChainModel::Standing15Seg, Standing15Seg.linear_system()),
        (
            ChainModel::Standing15SegPlanar,
            Standing15SegPlanar.linear_system(),
        ),
    ] {
        let printed = sys.modes().unwrap().frequencies_hz();
        let computed = model.frequencies_hz(&chain).unwrap();
        assert_eq!(computed.len(), printed.len());
        for (c, p) in computed.iter().zip(&printed) {
            assert!((c / p - 1.0).abs() < 3e-3, "{model}: {c} vs {p} Hz");
        }
    }
    // And the chain's parameters are its own Table 3.2 and 3.4 values.
    let p = ChainModel::Standing15Seg.parameters(&chain);
    let get = |n: &str| p.iter().find(|(k, _)| *k == n).unwrap().1;
    assert_eq!(get("m9"), chain.segment(Segment::LowerTorso).mass_kg);
    assert_eq!(
        get("k2v"),
        chain.joint_spring("K2").unwrap().vertical_n_per_m
    );
}
