//! Tests of `humanvib::iso2631`.
//!
//! The weighting factors are checked against the values of ISO 2631-1:1997 Table 3 at its
//! nominal third-octave frequencies (typed here from the standard, with the tolerance of
//! its rounding), and the transfer functions against an independent evaluation: each
//! weighting written as one rational function of `s`, its polynomial coefficients expanded
//! by hand. The evaluation measures are checked against closed forms for sines and bursts.

use std::f64::consts::{SQRT_2, TAU};

use humanvib::iso2631::{
    ComfortReaction, Weighting, WeightingError, WeightingFilter, comfort_reactions, evaluate, mtvv,
    rms, running_rms, vdv, vibration_total_value, weight_spectrum, weighted_history,
};
use nalgebra::Complex;

/// ISO 2631-1 Table 3 (factors × 1000) at the nominal band frequencies, Hz.
const TABLE_WK: &[(f64, f64)] = &[
    (0.1, 31.2),
    (0.125, 48.6),
    (0.16, 79.0),
    (0.2, 121.0),
    (0.25, 182.0),
    (0.315, 263.0),
    (0.4, 352.0),
    (0.5, 418.0),
    (0.63, 459.0),
    (0.8, 477.0),
    (1.0, 482.0),
    (1.25, 484.0),
    (1.6, 494.0),
    (2.0, 531.0),
    (2.5, 631.0),
    (3.15, 804.0),
    (4.0, 967.0),
    (5.0, 1039.0),
    (6.3, 1054.0),
    (8.0, 1036.0),
    (10.0, 988.0),
    (12.5, 902.0),
    (16.0, 768.0),
    (20.0, 636.0),
    (25.0, 513.0),
    (31.5, 405.0),
    (40.0, 314.0),
    (50.0, 246.0),
    (63.0, 186.0),
    (80.0, 132.0),
    (100.0, 88.7),
];

/// Wd; at 10 Hz the value is our hand evaluation of the definition,
/// |1 + 5i| / |-24 + 7.937i| = 0.2017 (Hh and Hl are 1 to 1e-4 there), between the
/// table's neighbours 0.253 (8 Hz) and 0.161 (12.5 Hz).
const TABLE_WD: &[(f64, f64)] = &[
    (0.1, 62.4),
    (0.125, 97.3),
    (0.16, 158.0),
    (0.2, 243.0),
    (0.25, 365.0),
    (0.315, 530.0),
    (0.4, 713.0),
    (0.5, 853.0),
    (0.63, 944.0),
    (0.8, 992.0),
    (1.0, 1011.0),
    (1.25, 1008.0),
    (1.6, 968.0),
    (2.0, 890.0),
    (2.5, 776.0),
    (3.15, 642.0),
    (4.0, 512.0),
    (5.0, 409.0),
    (6.3, 323.0),
    (8.0, 253.0),
    (10.0, 202.0),
    (12.5, 161.0),
    (16.0, 125.0),
    (20.0, 100.0),
    (25.0, 80.0),
    (31.5, 63.2),
    (40.0, 49.4),
    (50.0, 38.8),
    (63.0, 29.5),
    (80.0, 21.1),
    (100.0, 14.1),
];

const TABLE_WC: &[(f64, f64)] = &[
    (0.5, 843.0),
    (1.0, 991.0),
    (2.0, 1012.0),
    (4.0, 1024.0),
    (5.0, 1013.0),
    (6.3, 974.0),
    (8.0, 891.0),
    (10.0, 776.0),
    (12.5, 647.0),
    (16.0, 512.0),
    (20.0, 409.0),
    (31.5, 256.0),
    (50.0, 156.0),
    (80.0, 84.4),
];

const TABLE_WE: &[(f64, f64)] = &[
    (0.5, 862.0),
    (0.8, 941.0),
    (1.0, 880.0),
    (1.25, 772.0),
    (1.6, 632.0),
    (2.0, 512.0),
    (2.5, 409.0),
    (4.0, 253.0),
    (8.0, 125.0),
    (10.0, 100.0),
];

const TABLE_WJ: &[(f64, f64)] = &[
    (0.5, 417.0),
    (1.0, 484.0),
    (1.6, 483.0),
    (2.0, 482.0),
    (3.15, 524.0),
    (4.0, 628.0),
    (5.0, 793.0),
    (6.3, 946.0),
    (8.0, 1017.0),
    (10.0, 1030.0),
    (12.5, 1026.0),
    (16.0, 1018.0),
    (20.0, 1012.0),
    (31.5, 1001.0),
    (50.0, 972.0),
    (80.0, 843.0),
];

const TABLE_WF: &[(f64, f64)] = &[
    (0.1, 695.0),
    (0.125, 895.0),
    (0.16, 1006.0),
    (0.2, 992.0),
    (0.25, 854.0),
    (0.315, 619.0),
    (0.4, 384.0),
    (0.5, 224.0),
    (0.63, 116.0),
    (0.8, 53.0),
    (1.0, 23.5),
    (1.25, 9.98),
];

#[test]
fn weighting_factors_match_iso_2631_table_3() {
    for (w, table) in [
        (Weighting::Wk, TABLE_WK),
        (Weighting::Wd, TABLE_WD),
        (Weighting::Wc, TABLE_WC),
        (Weighting::We, TABLE_WE),
        (Weighting::Wj, TABLE_WJ),
        (Weighting::Wf, TABLE_WF),
    ] {
        for &(f, printed) in table {
            let value = 1000.0 * w.magnitude(f).unwrap();
            // Three significant digits (four from 1000 up): half a unit of the last digit,
            // with 10 % margin, and 0.05 % for differences in the computation the table was
            // printed from (Wk at 16 Hz, printed 768, is 768.70 by the definition).
            let unit = 10f64.powf((printed.log10().floor() - 2.0).min(0.0));
            assert!(
                (value - printed).abs() <= 0.55 * unit + 5e-4 * printed,
                "{w} at {f} Hz: {value:.4} vs table {printed}"
            );
        }
    }
}

#[test]
fn the_brief_s_landmarks() {
    let wk = |f| Weighting::Wk.magnitude(f).unwrap();
    assert!((wk(1.0) - 0.482).abs() < 0.001);
    // Table 3 prints 1.039 at 5 Hz: "about 1.04".
    assert!((1.035..=1.06).contains(&wk(5.0)));
    assert!((1.0..=1.1).contains(&wk(8.0)));
    assert!((Weighting::Wd.magnitude(1.0).unwrap() - 1.0).abs() < 0.02);
    assert!((Weighting::Wd.magnitude(10.0).unwrap() - 0.2).abs() < 0.005);
    for w in Weighting::ALL {
        assert_eq!(w.gain(0.0).unwrap(), Complex::new(0.0, 0.0), "{w}");
    }
}

/// `c_k = p_{k-2} + a p_{k-1} + b p_k`: the product of a polynomial (coefficients of
/// s⁰, s¹, ...) with `s² + a s + b`, written out.
fn times_quadratic(p: &[f64], a: f64, b: f64) -> Vec<f64> {
    let at = |k: isize| {
        if k < 0 || k as usize >= p.len() {
            0.0
        } else {
            p[k as usize]
        }
    };
    (0..p.len() as isize + 2)
        .map(|k| at(k - 2) + a * at(k - 1) + b * at(k))
        .collect()
}

fn horner(p: &[f64], s: Complex<f64>) -> Complex<f64> {
    p.iter()
        .rev()
        .fold(Complex::new(0.0, 0.0), |acc, &c| acc * s + c)
}

/// `(a, b)` of the quadratic `s² + (ω/Q) s + ω²` with `ω = 2π f`.
fn quadratic(f: f64, q: f64) -> (f64, f64) {
    let w = TAU * f;
    (w / q, w * w)
}

/// The rational functions, derived by hand from the stages:
/// `Hh = s² / (s² + √2 ω1 s + ω1²)`, `Hl = ω2² / (s² + √2 ω2 s + ω2²)`,
/// `Ht = (ω4²/ω3) (s + ω3) / (s² + ω4/Q4 s + ω4²)` (without f3: `ω4² / (...)`),
/// `Hs = (ω5/ω6)² (ω6/ω5)² (s² + ω5/Q5 s + ω5²) / (s² + ω6/Q6 s + ω6²)`, the gains cancelling.
fn rational(w: Weighting) -> (Vec<f64>, Vec<f64>) {
    let q = 1.0 / SQRT_2;
    let (a1, b1) = quadratic(w.parameters().f1, q);
    let (a2, b2) = quadratic(w.parameters().f2, q);
    let w2 = TAU * w.parameters().f2;
    // Hh Hl = ω2² s² / ((s² + a1 s + b1)(s² + a2 s + b2)); the product expanded:
    // s⁴ + (a1 + a2) s³ + (b1 + b2 + a1 a2) s² + (a1 b2 + a2 b1) s + b1 b2.
    let mut den = vec![b1 * b2, a1 * b2 + a2 * b1, b1 + b2 + a1 * a2, a1 + a2, 1.0];
    let mut num = vec![0.0, 0.0, w2 * w2];
    let p = w.parameters();
    if let Some(f4) = p.f4 {
        let (a4, b4) = quadratic(f4, p.q4);
        den = times_quadratic(&den, a4, b4);
        num = match p.f3 {
            // ω4²/ω3 (s + ω3) times the s² numerator: (ω4²/ω3) (s³ + ω3 s²).
            Some(f3) => {
                let w3 = TAU * f3;
                let g = b4 / w3;
                vec![0.0, 0.0, num[2] * g * w3, num[2] * g]
            }
            None => vec![0.0, 0.0, num[2] * b4],
        };
    }
    if let (Some(f5), Some(f6)) = (p.f5, p.f6) {
        let (a5, b5) = quadratic(f5, p.q5);
        let (a6, b6) = quadratic(f6, p.q6);
        num = times_quadratic(&num[2..], a5, b5);
        num.splice(0..0, [0.0, 0.0]);
        den = times_quadratic(&den, a6, b6);
    }
    (num, den)
}

#[test]
fn weightings_equal_their_rational_functions_expanded_by_hand() {
    // Wd's denominator, degree 6, spelled out once more in full from
    // P(s) = (s² + a1 s + b1)(s² + a2 s + b2) = s⁴ + p3 s³ + p2 s² + p1 s + p0 times
    // (s² + a4 s + b4): d5 = p3 + a4, d4 = p2 + p3 a4 + b4, d3 = p1 + p2 a4 + p3 b4,
    // d2 = p0 + p1 a4 + p2 b4, d1 = p0 a4 + p1 b4, d0 = p0 b4.
    let q = 1.0 / SQRT_2;
    let (a1, b1) = quadratic(0.4, q);
    let (a2, b2) = quadratic(100.0, q);
    let (a4, b4) = quadratic(2.0, 0.63);
    let (p0, p1, p2, p3) = (b1 * b2, a1 * b2 + a2 * b1, b1 + b2 + a1 * a2, a1 + a2);
    let wd_den = [
        p0 * b4,
        p0 * a4 + p1 * b4,
        p0 + p1 * a4 + p2 * b4,
        p1 + p2 * a4 + p3 * b4,
        p2 + p3 * a4 + b4,
        p3 + a4,
        1.0,
    ];
    let (_, den) = rational(Weighting::Wd);
    for (x, y) in den.iter().zip(&wd_den) {
        assert!((x - y).abs() <= 1e-12 * y.abs());
    }
    for w in Weighting::ALL {
        let (num, den) = rational(w);
        for k in 0..=200 {
            let f = 0.01 * 10f64.powf(k as f64 / 50.0); // 0.01 Hz to 100 Hz
            let s = Complex::new(0.0, TAU * f);
            let expected = horner(&num, s) / horner(&den, s);
            let got = w.gain(f).unwrap();
            assert!(
                (got - expected).norm() <= 1e-11 * expected.norm(),
                "{w} at {f} Hz: {got} vs {expected}"
            );
        }
    }
}

/// The steady amplitude of `filter` for a unit sine at `f`: r.m.s. over the last whole
/// periods, times √2, after `settle` seconds.
fn steady_gain(w: Weighting, fs: f64, f: f64, settle: f64) -> f64 {
    let periods = (2.0 * f).ceil().max(2.0);
    let n_settle = (settle * fs).round() as usize;
    let n_window = (periods / f * fs).round() as usize;
    let x: Vec<f64> = (0..n_settle + n_window + 1)
        .map(|k| (TAU * f * k as f64 / fs).sin())
        .collect();
    let y = weighted_history(w, &x, 1.0 / fs).unwrap();
    rms(&y[n_settle..], 1.0 / fs).unwrap() * SQRT_2
}

#[test]
fn the_digital_filter_follows_the_analog_weighting() {
    let fs = 4000.0;
    for w in [Weighting::Wk, Weighting::Wd, Weighting::Wc, Weighting::Wj] {
        for f in [0.8, 2.0, 5.0, 6.3, 16.0, 31.5] {
            let analog = w.magnitude(f).unwrap();
            let measured = steady_gain(w, fs, f, 12.0);
            assert!(
                (measured - analog).abs() < 5e-3 * analog,
                "{w} at {f} Hz: {measured} vs {analog}"
            );
            let digital = WeightingFilter::new(w, fs).unwrap().response(f).unwrap();
            assert!((digital.norm() - analog).abs() < 2e-3 * analog);
        }
    }
    // Motion sickness: its band is 0.08-0.63 Hz; 20 Hz sampling suffices.
    for f in [0.1, 0.16, 0.25, 0.4] {
        let analog = Weighting::Wf.magnitude(f).unwrap();
        let measured = steady_gain(Weighting::Wf, 20.0, f, 150.0);
        assert!((measured - analog).abs() < 5e-3 * analog, "Wf at {f} Hz");
    }
}

#[test]
fn rms_and_vdv_of_a_sine_match_their_closed_forms() {
    let (a, f, dt): (f64, f64, f64) = (1.7, 4.0, 1e-3);
    let periods: f64 = 40.0;
    let n = (periods / f / dt).round() as usize;
    let x: Vec<f64> = (0..=n)
        .map(|k| a * (TAU * f * k as f64 * dt).sin())
        .collect();
    let duration = n as f64 * dt;
    assert!((rms(&x, dt).unwrap() - a / SQRT_2).abs() < 1e-12);
    // ∫ A⁴ sin⁴ = A⁴ 3T/8 over whole periods.
    let expected = a * (3.0 * duration / 8.0).powf(0.25);
    assert!((vdv(&x, dt).unwrap() - expected).abs() < 1e-12 * expected);
    // Every 1 s window from 1 s on holds 4 whole periods: the running r.m.s. is A/√2
    // there, and smaller before (the signal is zero before it starts).
    let running = running_rms(&x, dt, 1.0).unwrap();
    for (k, r) in running.iter().enumerate() {
        if k >= 1000 {
            assert!((r - a / SQRT_2).abs() < 1e-12, "{k}");
        } else {
            assert!(*r <= a / SQRT_2 + 1e-12);
        }
    }
    assert!((mtvv(&x, dt).unwrap() - a / SQRT_2).abs() < 1e-12);
}

#[test]
fn a_burst_raises_mtvv_and_vdv_above_the_rms() {
    // 0.5 s of a 10 Hz sine of amplitude A within 20 s of silence, sampled at 1 kHz.
    let (a, dt): (f64, f64) = (2.0, 1e-3);
    let x: Vec<f64> = (0..=20_000)
        .map(|k| {
            let t = k as f64 * dt;
            if (5.0..5.5).contains(&t) {
                a * (TAU * 10.0 * (t - 5.0)).sin()
            } else {
                0.0
            }
        })
        .collect();
    // Mean square A²/2 over 0.5 s of 20 s; a 1 s window holds the whole burst.
    let a_rms = (a * a / 2.0 * 0.5 / 20.0).sqrt();
    let a_mtvv = (a * a / 2.0 * 0.5).sqrt();
    let a_vdv = a * (3.0f64 * 0.5 / 8.0).powf(0.25);
    assert!((rms(&x, dt).unwrap() - a_rms).abs() < 1e-9);
    assert!((mtvv(&x, dt).unwrap() - a_mtvv).abs() < 1e-9);
    assert!((vdv(&x, dt).unwrap() - a_vdv).abs() < 1e-9);
}

#[test]
fn evaluate_weights_then_measures() {
    let (a, f, dt) = (1.0, 6.3, 1e-3);
    let x: Vec<f64> = (0..=30_000)
        .map(|k| a * (TAU * f * k as f64 * dt).sin())
        .collect();
    let e = evaluate(Weighting::Wk, &x, dt).unwrap();
    let expected = Weighting::Wk.magnitude(f).unwrap() * a / SQRT_2;
    assert!((e.a_w - expected).abs() < 1e-2 * expected);
    assert!((e.duration - 30.0).abs() < 1e-9);
    // A steady sine: MTVV ≈ a_w, VDV ≈ (3/8)^{1/4} √2 a_w T^{1/4}.
    assert!((e.mtvv_ratio() - 1.0).abs() < 0.02);
    assert!((e.vdv_ratio() - (3.0f64 / 8.0).powf(0.25) * SQRT_2).abs() < 0.02);
    // The peak: √2 a_w for the steady sine, a few per cent more in the filter's start-up.
    assert!(e.crest_factor > SQRT_2 * 0.99 && e.crest_factor < 1.5);
    // a_w = 1.054 / √2 = 0.745 m/s²: inside 0.5-1 only.
    assert_eq!(e.reactions(), vec![ComfortReaction::FairlyUncomfortable]);
}

#[test]
fn weight_spectrum_multiplies_by_the_gain() {
    let f = [1.0, 4.0, 16.0];
    let v = [
        Complex::new(2.0, 0.0),
        Complex::new(0.0, 1.0),
        Complex::new(-1.0, 1.0),
    ];
    let out = weight_spectrum(Weighting::Wk, &f, &v).unwrap();
    for i in 0..3 {
        assert_eq!(out[i], Weighting::Wk.gain(f[i]).unwrap() * v[i]);
    }
    assert_eq!(
        weight_spectrum(Weighting::Wk, &f, &v[..2]),
        Err(WeightingError::LengthMismatch {
            frequencies: 3,
            values: 2
        })
    );
}

#[test]
fn comfort_reactions_return_every_overlapping_range() {
    use ComfortReaction::*;
    let cases: &[(f64, &[ComfortReaction])] = &[
        (0.0, &[NotUncomfortable]),
        (0.2, &[NotUncomfortable]),
        (0.315, &[ALittleUncomfortable]),
        (0.45, &[ALittleUncomfortable]),
        (0.55, &[ALittleUncomfortable, FairlyUncomfortable]),
        (0.63, &[ALittleUncomfortable, FairlyUncomfortable]),
        (0.7, &[FairlyUncomfortable]),
        (0.9, &[FairlyUncomfortable, Uncomfortable]),
        (1.1, &[Uncomfortable]),
        (1.3, &[Uncomfortable, VeryUncomfortable]),
        (2.0, &[VeryUncomfortable]),
        (2.2, &[VeryUncomfortable, ExtremelyUncomfortable]),
        (4.0, &[ExtremelyUncomfortable]),
    ];
    for (a, expected) in cases {
        assert_eq!(comfort_reactions(*a).unwrap(), expected.to_vec(), "{a}");
    }
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            comfort_reactions(bad),
            Err(WeightingError::InvalidValue { value }) if value.to_bits() == bad.to_bits()
        ));
    }
    assert_eq!(ALittleUncomfortable.to_string(), "a little uncomfortable");
    assert_eq!(VeryUncomfortable.range(), (Some(1.25), Some(2.5)));
}

#[test]
fn inputs_are_validated() {
    assert!(matches!(
        Weighting::Wk.gain(-1.0),
        Err(WeightingError::InvalidFrequency { .. })
    ));
    assert!(matches!(
        Weighting::Wk.gain(f64::NAN),
        Err(WeightingError::InvalidFrequency { value }) if value.is_nan()
    ));
    let e = WeightingFilter::new(Weighting::Wk, 150.0).unwrap_err();
    // Twice Wk's highest corner, f2 = 100 Hz.
    assert_eq!(
        e,
        WeightingError::InvalidSampleRate {
            value: 150.0,
            weighting: Weighting::Wk,
            minimum: 200.0
        }
    );
    assert!(e.to_string().contains("must exceed 200 Hz"), "{e}");
    assert!(WeightingFilter::new(Weighting::Wf, 2.0).is_ok());
    assert_eq!(
        rms(&[1.0], 0.01),
        Err(WeightingError::TooFewSamples {
            found: 1,
            needed: 2
        })
    );
    assert_eq!(
        rms(&[1.0, 2.0], 0.0),
        Err(WeightingError::InvalidTime {
            parameter: "time_step",
            value: 0.0
        })
    );
    assert_eq!(
        vdv(&[1.0, f64::NAN], 0.01),
        Err(WeightingError::NonFiniteSample { index: 1 })
    );
    assert_eq!(
        running_rms(&[1.0, 2.0], 0.01, 0.0),
        Err(WeightingError::InvalidTime {
            parameter: "integration_time",
            value: 0.0
        })
    );
    assert_eq!("wk".parse::<Weighting>().unwrap(), Weighting::Wk);
    assert_eq!("Wf".parse::<Weighting>().unwrap(), Weighting::Wf);
    assert_eq!(
        "Wz".parse::<Weighting>(),
        Err(WeightingError::Unknown {
            name: "Wz".to_string()
        })
    );
    let total = vibration_total_value(&[(0.3, 1.4), (0.4, 1.4), (0.5, 1.0)]);
    assert!((total - (0.42f64.powi(2) + 0.56f64.powi(2) + 0.25).sqrt()).abs() < 1e-15);
}

/// Far above the band (1e100 Hz, where the polynomials' squares overflow, and f64::MAX,
/// where 2 pi f does) every weighting still has a finite gain, no larger than at 1e60 Hz.
#[test]
fn every_weighting_has_a_finite_gain_far_above_its_band() {
    for w in humanvib::iso2631::Weighting::ALL {
        let far = w.gain(1e100).expect("a frequency");
        assert!(far.is_finite(), "{w:?}: {far}");
        let nearer = w.magnitude(1e60).expect("a frequency");
        assert!(
            far.norm() <= nearer,
            "{w:?}: {} against {nearer}",
            far.norm()
        );
        // 2 pi f overflows f64 here: the gain is the limit, still finite.
        let top = w.gain(f64::MAX).expect("a finite frequency");
        assert!(top.is_finite() && top.norm() <= nearer, "{w:?}: {top}");
    }
}
