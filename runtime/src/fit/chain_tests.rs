//! The four-mass seated chain (`runtime/tests/data/seated-4dof.hvm`): its apparent mass and
//! head transmissibility by a closed form written here, its eight springs and dampers
//! fitted to both under 3 % noise, and the coverage of the reported intervals.

use super::random::Xorshift;
use super::*;
use crate::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
use crate::model_file::{self, FileModel};
use crate::response::{Axis, Excitation, Quantity};
use nalgebra::Complex;

const CHAIN: &str = include_str!("../../tests/data/seated-4dof.hvm");

/// The model's written values: m1, k1, c1, m2, k2, c2, m3, k3, c3, m4, k4, c4.
const TRUE: [f64; 12] = [
    36.0, 49e3, 2.5e3, 5.5, 20e3, 330.0, 15.0, 10e3, 200.0, 4.2, 134e3, 250.0,
];

/// The free parameters and their places in [`TRUE`].
const FREE: [&str; 8] = ["k1", "c1", "k2", "c2", "k3", "c3", "k4", "c4"];
const FREE_IDX: [usize; 8] = [1, 2, 4, 5, 7, 8, 10, 11];

/// The apparent mass at the seat and the head's transmissibility of the chain, from the
/// top down: a load of apparent mass `A` on a spring and damper `s = k + iωc` moves as
/// `s / (s - ω² A)` of the node below and weighs on it as `A s / (s - ω² A)`.
pub(super) fn chain(p: &[f64; 12], f: f64) -> (Complex<f64>, Complex<f64>) {
    let w = std::f64::consts::TAU * f;
    let (mut load, mut ratio) = (Complex::new(0.0, 0.0), Complex::new(1.0, 0.0));
    for i in (0..4).rev() {
        let (m, k, c) = (p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        let a = load + m;
        let s = Complex::new(k, w * c);
        let t = s / (s - w * w * a);
        ratio *= t;
        load = a * t;
    }
    (load, ratio)
}

fn model() -> FileModel {
    model_file::from_str(CHAIN, "chain.hvm").unwrap().remove(0)
}

/// The apparent mass and the head's transmissibility at 60 frequencies from 0.5 to 20 Hz,
/// each modulus times `1 + noise` and each phase plus `noise` radians.
fn data(noise: &mut dyn FnMut() -> f64) -> Vec<DataSet> {
    let mut sets = Vec::new();
    for head in [false, true] {
        let points = (0..60)
            .map(|i| {
                let f = 0.5 * (40.0f64).powf(i as f64 / 59.0);
                let (am, t) = chain(&TRUE, f);
                let h = if head { t } else { am };
                MeasuredPoint {
                    frequency_hz: f,
                    modulus: h.norm() * (1.0 + noise()),
                    phase_deg: Some((h.arg() + noise()).to_degrees()),
                    sd: None,
                    weight: None,
                    sd_phase_deg: None,
                }
            })
            .collect();
        let (quantity, measured) = if head {
            let output = "head_z".into();
            (
                Quantity::Transmissibility { output },
                MeasuredQuantity::Transmissibility,
            )
        } else {
            (Quantity::ApparentMass, MeasuredQuantity::ApparentMass)
        };
        sets.push(DataSet {
            measured: MeasuredSet {
                path: if head { "head.csv" } else { "am.csv" }.into(),
                quantity: measured,
                points,
                comments: vec![],
            },
            input: Excitation::new(["seat"], Axis::Z),
            quantity,
        });
    }
    sets
}

/// The model's response is the closed form's.
#[test]
fn the_chain_is_its_closed_form() {
    let exact = data(&mut || 0.0);
    let r = fit(&model(), &FREE, &[], &exact, &FitOptions::default()).unwrap();
    assert!(
        r.sets.iter().all(|s| s.relative_rms < 1e-12),
        "{:?}",
        r.sets[0].relative_rms
    );
    for (i, &j) in FREE_IDX.iter().enumerate() {
        assert!((r.fitted[i] / TRUE[j] - 1.0).abs() < 1e-9, "{}", FREE[i]);
    }
}

/// How many of `seeds` fits' 95 % intervals hold each true value, the eight started 20 %
/// off alternately up and down, under 3 % noise on each modulus and 0.03 rad on each phase.
fn chain_coverage(seeds: u64) -> [usize; 8] {
    let m = model();
    let mut from = TRUE.to_vec();
    for (n, &j) in FREE_IDX.iter().enumerate() {
        from[j] *= if n % 2 == 0 { 1.2 } else { 0.8 };
    }
    let mut inside = [0usize; 8];
    for seed in 0..seeds {
        let mut rng =
            Xorshift(0x9e37_79b9_7f4a_7c15 ^ (seed + 1).wrapping_mul(0xbf58_476d_1ce4_e5b9));
        let sets = data(&mut || 0.03 * rng.normal());
        let r = fit_from(&m, &from, &FREE, &[], &sets, &FitOptions::default()).unwrap();
        assert!(r.converged, "seed {seed}: {:?}", r.warnings);
        for (i, &j) in FREE_IDX.iter().enumerate() {
            let (lo, hi) = r.intervals[i];
            inside[i] += usize::from(lo <= TRUE[j] && TRUE[j] <= hi);
        }
    }
    inside
}

/// 1,000 seeds, every parameter within 900 to 990 (about 12 s of processor time in the
/// test profile).
#[test]
fn the_chains_intervals_hold_the_true_values_900_to_990_times_in_1000() {
    let inside = chain_coverage(1000);
    eprintln!("chain coverage of 1000: {inside:?}");
    for (i, n) in inside.iter().enumerate() {
        assert!((900..=990).contains(n), "{}: {n} of 1000", FREE[i]);
    }
}
