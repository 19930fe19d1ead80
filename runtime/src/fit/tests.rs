//! Recovery of known parameters from data computed by closed forms written here, the
//! coverage of the reported intervals under noise, and the refusals.

use super::random::Xorshift;
use super::*;
use crate::measured::MeasuredPoint;
use crate::measured::{MeasuredQuantity, MeasuredSet};
use crate::model_file::{self, FileModel};
use crate::response::Axis;
use crate::response::{Excitation, Quantity};
use nalgebra::Complex;

/// A mass m0 moving with the seat and two masses each on its own spring and damper to the
/// seat (a two-degree-of-freedom seated model); its apparent mass is, in closed form,
/// `m0 + Σ m_i (k_i + iω c_i) / (k_i - ω² m_i + iω c_i)`.
const TWO_MASS: &str = include_str!("../../tests/data/two-mass.hvm");

/// The closed form.
fn apparent_mass(p: &[f64; 7], f: f64) -> Complex<f64> {
    let [m0, m1, k1, c1, m2, k2, c2] = *p;
    let w = std::f64::consts::TAU * f;
    let branch =
        |m: f64, k: f64, c: f64| Complex::new(k, w * c) * m / Complex::new(k - w * w * m, w * c);
    m0 + branch(m1, k1, c1) + branch(m2, k2, c2)
}

const TRUE: [f64; 7] = [6.0, 30.0, 35e3, 900.0, 15.0, 120e3, 700.0];

fn data(points: Vec<MeasuredPoint>) -> DataSet {
    DataSet {
        measured: MeasuredSet {
            path: "am.csv".into(),
            quantity: MeasuredQuantity::ApparentMass,
            points,
            comments: vec![],
        },
        input: Excitation::new(["seat"], Axis::Z),
        quantity: Quantity::ApparentMass,
    }
}

/// 200 points from 0.5 to 20 Hz, with relative noise `noise(i)` on the modulus and
/// `phase_noise(i)` radians on the phase.
fn synthetic(noise: &mut dyn FnMut() -> (f64, f64)) -> DataSet {
    synthetic_of(&TRUE, noise)
}

/// [`synthetic`] of the parameters `truth`.
fn synthetic_of(truth: &[f64; 7], noise: &mut dyn FnMut() -> (f64, f64)) -> DataSet {
    let points = (0..200)
        .map(|i| {
            let f = 0.5 * (40.0f64).powf(i as f64 / 199.0);
            let h = apparent_mass(truth, f);
            let (dm, dp) = noise();
            MeasuredPoint {
                frequency_hz: f,
                modulus: h.norm() * (1.0 + dm),
                phase_deg: Some((h.arg() + dp).to_degrees()),
                sd: None,
                weight: None,
                sd_phase_deg: None,
            }
        })
        .collect();
    data(points)
}

fn model() -> FileModel {
    model_file::from_str(TWO_MASS, "two.hvm").unwrap().remove(0)
}

/// Every parameter at its true value except the free ones, 30 % off alternately up and
/// down.
/// The fit of `FREE` from 30 % off to `set`, by the default options.
fn fit_free(m: &FileModel, set: DataSet) -> FitReport {
    fit_from(
        m,
        &start(&FREE_IDX),
        &FREE,
        &[],
        &[set],
        &FitOptions::default(),
    )
    .unwrap()
}

fn start(free: &[usize]) -> Vec<f64> {
    let mut v = TRUE.to_vec();
    for (n, &j) in free.iter().enumerate() {
        v[j] *= if n % 2 == 0 { 1.3 } else { 0.7 };
    }
    v
}

const FREE: [&str; 4] = ["k1", "k2", "c1", "c2"];
const FREE_IDX: [usize; 4] = [2, 5, 3, 6];

#[test]
fn exact_data_give_back_the_parameters_from_30_percent_off() {
    let m = model();
    let set = synthetic(&mut || (0.0, 0.0));
    let r = fit_free(&m, set);
    for (i, &j) in FREE_IDX.iter().enumerate() {
        let rel = (r.fitted[i] - TRUE[j]).abs() / TRUE[j];
        assert!(
            rel < 1e-8,
            "{}: {} vs {} ({rel:e}), {:?}",
            r.names[i],
            r.fitted[i],
            TRUE[j],
            r.stop
        );
    }
    assert!(r.sets[0].relative_rms < 1e-9);
    // The masses too, all seven from 30 % off.
    let all = ["m0", "m1", "k1", "c1", "m2", "k2", "c2"];
    let idx: Vec<usize> = (0..7).collect();
    let set = synthetic(&mut || (0.0, 0.0));
    let r = fit_from(&m, &start(&idx), &all, &[], &[set], &FitOptions::default()).unwrap();
    for j in 0..7 {
        assert!(
            (r.fitted[j] - TRUE[j]).abs() < 1e-8 * TRUE[j],
            "{}: {}",
            all[j],
            r.fitted[j]
        );
    }
}

#[test]
fn a_finite_difference_jacobian_reaches_the_same_optimum() {
    let m = model();
    let set = synthetic(&mut || (0.0, 0.0));
    let options = FitOptions {
        jacobian: Jacobian::ForwardDifference,
        ..FitOptions::default()
    };
    let r = fit_from(&m, &start(&FREE_IDX), &FREE, &[], &[set], &options).unwrap();
    for (i, &j) in FREE_IDX.iter().enumerate() {
        assert!(
            (r.fitted[i] - TRUE[j]).abs() < 1e-5 * TRUE[j],
            "{}",
            r.names[i]
        );
    }
}

/// Over 1,000 seeds the 95 % intervals hold the true values 930 to 970 times for every
/// parameter (the binomial's 95 % range about 950 is 936 to 964).
#[test]
fn the_95_percent_intervals_hold_the_true_values_about_950_times_in_1000() {
    let m = model();
    let mut inside = [0usize; 4];
    let mut systematic = 0;
    for seed in 0..1000u64 {
        let mut rng =
            Xorshift(0x9e37_79b9_7f4a_7c15 ^ (seed + 1).wrapping_mul(0xbf58_476d_1ce4_e5b9));
        let set = synthetic(&mut || (0.02 * rng.normal(), 0.02 * rng.normal()));
        let r = fit_free(&m, set);
        systematic += r.warnings.len();
        for (i, &j) in FREE_IDX.iter().enumerate() {
            let (lo, hi) = r.intervals[i];
            // Symmetric in ln p: p is the interval's geometric mean.
            assert!(lo > 0.0 && ((lo * hi).sqrt() / r.fitted[i] - 1.0).abs() < 1e-12);
            if lo <= TRUE[j] && TRUE[j] <= hi {
                inside[i] += 1;
            }
        }
    }
    eprintln!("two-mass coverage of 1000: {inside:?}");
    // Noise alone runs in about as many runs of one sign as chance gives: about one set in
    // 30 000 is called systematic, so none of these 1000 fits (2000 counts).
    assert_eq!(systematic, 0, "warnings on fits to noise");
    for (i, n) in inside.iter().enumerate() {
        assert!(
            (930..=970).contains(n),
            "{}: {n} of 1000 intervals hold the true value",
            FREE[i]
        );
    }
}

#[test]
fn a_parameter_the_data_do_not_see_is_named() {
    let m = model();
    // The torso's transmissibility does not depend on the viscera's spring.
    let points = (1..=50)
        .map(|i| {
            let f = 0.4 * i as f64;
            let w = std::f64::consts::TAU * f;
            let (k, c, mm) = (35e3, 900.0, 30.0);
            let h = Complex::new(k, w * c) / Complex::new(k - w * w * mm, w * c);
            MeasuredPoint {
                frequency_hz: f,
                modulus: h.norm(),
                phase_deg: None,
                sd: None,
                weight: None,
                sd_phase_deg: None,
            }
        })
        .collect();
    let set = DataSet {
        measured: MeasuredSet {
            path: "t.csv".into(),
            quantity: MeasuredQuantity::Transmissibility,
            points,
            comments: vec![],
        },
        input: Excitation::new(["seat"], Axis::Z),
        quantity: Quantity::Transmissibility {
            output: "torso_z".into(),
        },
    };
    let e = fit(&m, &["k1", "k2"], &[], &[set], &FitOptions::default()).unwrap_err();
    match &e {
        FitError::NotIdentifiable { unused, groups } => {
            assert_eq!(unused, &["k2"]);
            assert!(groups.is_empty());
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("`k2`"), "{e}");
}

#[test]
fn two_parameters_acting_as_a_product_are_named() {
    let text = TWO_MASS
        .replace(
            "k1: torso.z - seat.z;",
            "ka: torso.z - seat.z, stiffness k1 * kb;",
        )
        .replace("m0 = 6 kg;", "m0 = 6 kg; kb = 100 %;");
    let m = model_file::from_str(&text, "p.hvm").unwrap().remove(0);
    let set = synthetic(&mut || (0.0, 0.0));
    let e = fit(&m, &["k1", "kb", "c1"], &[], &[set], &FitOptions::default()).unwrap_err();
    match e {
        FitError::NotIdentifiable { unused, groups } => {
            assert!(unused.is_empty());
            assert_eq!(groups, [vec!["k1", "kb"]]);
        }
        other => panic!("{other}"),
    }
}

#[test]
fn unknown_parameters_mismatched_data_and_bad_starts_are_refused() {
    let m = model();
    let set = synthetic(&mut || (0.0, 0.0));
    let e = fit(
        &m,
        &["k9"],
        &[],
        std::slice::from_ref(&set),
        &FitOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("no parameter `k9`"), "{e}");
    let mut t = set.clone();
    t.quantity = Quantity::Transmissibility {
        output: "torso_z".into(),
    };
    let e = fit(&m, &["k1"], &[], &[t], &FitOptions::default()).unwrap_err();
    assert!(matches!(e, FitError::QuantityMismatch { .. }), "{e}");
    let b = [(
        "k1",
        Bounds {
            lo: Some(40e3),
            hi: Some(50e3),
        },
    )];
    let e = fit(
        &m,
        &["k1"],
        &b,
        std::slice::from_ref(&set),
        &FitOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(&e, FitError::OutsideBounds { name, .. } if name == "k1"),
        "{e}"
    );
}

/// Each refusal of the parameter list and of the data is its own variant, carrying the
/// name the user wrote: an unknown name, an empty list, a name given twice, and fewer
/// residuals than parameters.
#[test]
fn each_mistake_in_the_parameters_or_the_data_has_its_own_error() {
    let m = model();
    let set = synthetic(&mut || (0.0, 0.0));
    let one = std::slice::from_ref(&set);
    let options = FitOptions::default();
    match fit(&m, &["k1", "k9"], &[], one, &options).unwrap_err() {
        FitError::Sensitivity(SensitivityError::UnknownParameter { name, known, .. }) => {
            assert_eq!(name, "k9");
            assert_eq!(known, ["m0", "m1", "k1", "c1", "m2", "k2", "c2"]);
        }
        other => panic!("{other}"),
    }
    let none: [&str; 0] = [];
    let e = fit(&m, &none, &[], one, &options).unwrap_err();
    assert!(matches!(e, FitError::NoParameters), "{e:?}");
    assert_eq!(e.to_string(), "no parameter to fit");
    let e = fit(&m, &["k1", "c1", "k1"], &[], one, &options).unwrap_err();
    assert!(
        matches!(&e, FitError::NamedTwice { name } if name == "k1"),
        "{e:?}"
    );
    assert_eq!(e.to_string(), "parameter `k1` is named twice");
    // One point with a phase: two residuals, not more than the two parameters.
    let mut few = set.clone();
    few.measured.points.truncate(1);
    let e = fit(&m, &["k1", "c1"], &[], &[few], &options).unwrap_err();
    assert!(
        matches!(
            e,
            FitError::TooFewData {
                residuals: 2,
                params: 2
            }
        ),
        "{e:?}"
    );
}

#[test]
fn bounds_hold_the_fit_inside_them() {
    let m = model();
    let set = synthetic(&mut || (0.0, 0.0));
    // The true k1 is 35 kN/m; bounded to 20..30 kN/m the fit ends inside, near 30.
    let b = [(
        "k1",
        Bounds {
            lo: Some(20e3),
            hi: Some(30e3),
        },
    )];
    let mut from = TRUE.to_vec();
    from[2] = 25e3;
    let r = fit_from(&m, &from, &["k1"], &b, &[set], &FitOptions::default()).unwrap();
    assert!(r.fitted[0] > 20e3 && r.fitted[0] < 30e3, "{}", r.fitted[0]);
    assert!(r.fitted[0] > 29e3, "{}", r.fitted[0]);
}

/// Exact data of a subject without the viscera's damper (c2 = 0): fitted from 700 N*s/m,
/// c2 runs to zero, where the data no longer depend on it. The result is reported, with
/// c2 named as run off and not identifiable, its standard error unbounded, and the others'
/// intervals as with c2 held at its value.
#[test]
fn a_parameter_that_runs_to_zero_is_reported_with_warnings_not_refused() {
    let m = model();
    let mut truth = TRUE;
    truth[6] = 0.0;
    let set = synthetic_of(&truth, &mut || (0.0, 0.0));
    let r = fit(&m, &["k1", "c1", "c2"], &[], &[set], &FitOptions::default()).unwrap();
    assert!(r.fitted[2] < 700e-6, "{}", r.fitted[2]);
    assert!((r.fitted[0] / 35e3 - 1.0).abs() < 1e-6 && (r.fitted[1] / 900.0 - 1.0).abs() < 1e-6);
    assert!(!r.converged);
    let kinds: Vec<(Finding, Vec<&str>)> = r
        .warnings
        .iter()
        .map(|w| (w.finding, w.parameters.iter().map(String::as_str).collect()))
        .collect();
    assert!(
        kinds.contains(&(Finding::RanOff, vec!["c2"])),
        "{:?}",
        r.warnings
    );
    assert!(
        kinds.contains(&(Finding::NotIdentifiable, vec!["c2"])),
        "{:?}",
        r.warnings
    );
    assert_eq!(r.standard_errors[2], f64::INFINITY);
    assert_eq!(r.intervals[2], (0.0, f64::INFINITY));
    assert!(
        r.standard_errors[..2]
            .iter()
            .all(|s| s.is_finite() && *s > 0.0)
    );
    assert_eq!((r.correlation[(0, 2)], r.correlation[(2, 2)]), (0.0, 1.0));
}

/// The modulus noise is 2 % and the phase noise 0.02 rad. Without standard deviations the
/// residuals are the relative modulus and the phase in radians, `s²` their mean square;
/// with `sd` = 2 % of each modulus and `sd_phase_deg` = 0.02 rad every residual is the
/// same divided by 0.02: the same fit, `s² = 1`, and standard errors in the ratio
/// `0.02 / s`. With the modulus's `sd` alone the phase residuals stay in radians, so `s²`
/// is estimated, not taken as 1.
#[test]
fn with_a_phase_standard_deviation_every_residual_is_in_standard_deviations() {
    let m = model();
    let mut rng = Xorshift(0x5851_f42d_4c95_7f2d);
    let plain = synthetic(&mut || (0.02 * rng.normal(), 0.02 * rng.normal()));
    let with = |phase: bool| {
        let mut set = plain.clone();
        for p in &mut set.measured.points {
            p.sd = Some(0.02 * p.modulus);
            p.sd_phase_deg = phase.then(|| 0.02f64.to_degrees());
        }
        set
    };
    let run = |set: DataSet| fit_free(&m, set);
    let (a, b, c) = (run(plain.clone()), run(with(true)), run(with(false)));
    assert_eq!(b.residual_variance, 1.0);
    let s = a.residual_variance.sqrt();
    assert!((s / 0.02 - 1.0).abs() < 0.15, "{s}");
    for i in 0..4 {
        assert!(
            (b.fitted[i] / a.fitted[i] - 1.0).abs() < 1e-9,
            "{}",
            FREE[i]
        );
        let ratio = b.standard_errors[i] / a.standard_errors[i];
        assert!(
            (ratio * s / 0.02 - 1.0).abs() < 1e-6,
            "{}: {ratio}",
            FREE[i]
        );
    }
    // The modulus in standard deviations (about 1), the phase in radians (about 0.02).
    assert!(
        c.residual_variance > 0.4 && c.residual_variance < 0.6,
        "{}",
        c.residual_variance
    );
}

/// A model that cannot follow its data (the second branch held at twice its stiffness)
/// converges, and is not a plain success: its residuals run in long runs of one sign.
#[test]
fn a_fit_that_cannot_follow_its_data_is_called_systematic() {
    let mut held = TRUE.to_vec();
    held[5] *= 2.0;
    let set = synthetic(&mut || (0.0, 0.0));
    let free = ["m1", "k1", "c1"];
    let r = fit_from(&model(), &held, &free, &[], &[set], &FitOptions::default()).unwrap();
    assert!(r.converged, "{:?}", r.warnings);
    let kinds: Vec<_> = r.warnings.iter().map(|w| w.finding).collect();
    assert_eq!(
        kinds,
        [Finding::Systematic, Finding::Systematic],
        "{:?}",
        r.warnings
    );
    assert!(
        r.warnings[0]
            .message
            .starts_with("the modulus residuals of `am.csv` are systematic ("),
        "{}",
        r.warnings[0].message
    );
    assert!(r.sets[0].relative_rms > 1e-3);
}

/// The runs and their count under noise, by hand.
#[test]
fn runs_of_one_sign_are_counted_against_what_chance_gives() {
    // 20 alternating signs: 20 runs; n+ = n- = 10, so 1 + 2·10·10/20 = 11 expected.
    let alternating = (0..20).map(|i| if i % 2 == 0 { 1.0 } else { -1.0 });
    let (count, mean, few) = verdict::runs(alternating).unwrap();
    assert_eq!((count, mean, few), (20, 11.0, false));
    // Two blocks of 10: 2 runs; σ² = 10·9/19, 11 - 4σ = 2.28 > 2.
    let blocks = (0..20).map(|i| if i < 10 { 1.0 } else { -1.0 });
    assert_eq!(verdict::runs(blocks).unwrap(), (2, 11.0, true));
    // Four blocks of 5: 4 runs, above 2.28.
    let four = (0..20).map(|i| if (i / 5) % 2 == 0 { 1.0 } else { -1.0 });
    assert_eq!(verdict::runs(four).unwrap(), (4, 11.0, false));
    // One sign only is systematic; zeros are left out; 19 are too few.
    let same = (0..25).map(|i| if i % 5 == 0 { 0.0 } else { 2.0 });
    assert!(verdict::runs(same).unwrap().2);
    assert!(verdict::runs((0..19).map(|i| i as f64 - 9.5)).is_none());
}
