//! The thesis's 9-DOF seated model refitted to its own transmissibilities: five springs
//! freed and started 30 % off come back to their printed values to 1e-6.
//!
//! `thesis-9dof` is undamped: its responses are real, with poles on the frequency axis.
//! From 30 % off its resonances lie on the wrong side of the measured ones, and the direct
//! fit stops in front of the first wall of residual between them (relative r.m.s. about
//! 0.5); the frequency continuation (`humanvib::fit`'s module documentation) brings them
//! across from the lowest band up. The damped variant (`seated-lumped-backrest-damped`,
//! c = beta k beside every spring, so that a freed spring moves its damper too) converges
//! directly.

use humanvib::fit::{DataSet, FitOptions, fit_from};
use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};

/// The model's own transmissibility from the seat to `output` (modulus and phase).
fn own(system: &DampedSystem, output: &str) -> DataSet {
    let excitation = Excitation::new(["seat"], Axis::Z);
    let quantity = Quantity::Transmissibility {
        output: output.into(),
    };
    let grid = FrequencyGrid::log(1.0, 60.0, 120).unwrap();
    let input = Input::Support(excitation.clone());
    let t = system
        .frequency_response(&input, &quantity, &grid, Method::Direct)
        .unwrap();
    let points = t
        .frequency_hz
        .iter()
        .zip(t.magnitude().into_iter().zip(t.phase_deg()))
        .map(|(&f, (m, p))| MeasuredPoint {
            frequency_hz: f,
            modulus: m,
            phase_deg: Some(p),
            sd: None,
            weight: None,
            sd_phase_deg: None,
        })
        .collect();
    DataSet {
        measured: MeasuredSet {
            path: format!("{output}.csv").into(),
            quantity: MeasuredQuantity::Transmissibility,
            points,
            comments: vec![],
        },
        input: excitation,
        quantity,
    }
}

/// Fits `free` of `name` from 30 % off (`signs`: up or down each) to the model's own
/// transmissibilities to `outputs`, and returns the largest relative error and how many
/// bands the fit went through.
fn refit(name: &str, free: &[&str], signs: &[f64], outputs: &[&str]) -> (f64, usize) {
    let model = humanvib_models::file_model(name).unwrap();
    let printed: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    let system =
        DampedSystem::new(&model.linear_system_with(&printed).unwrap(), Damping::Model).unwrap();
    let data: Vec<DataSet> = outputs.iter().map(|o| own(&system, o)).collect();
    let mut start = printed.clone();
    for (name, s) in free.iter().zip(signs) {
        start[model.parameter_index(name).unwrap()] *= s;
    }
    let r = fit_from(&model, &start, free, &[], &data, &FitOptions::default()).unwrap();
    let worst = free
        .iter()
        .zip(&r.fitted)
        .map(|(name, v)| {
            let truth = printed[model.parameter_index(name).unwrap()];
            (v - truth).abs() / truth
        })
        .fold(0.0, f64::max);
    (worst, r.bands)
}

const FIVE: [&str; 5] = ["k2v", "k32", "k42", "k54", "k4v"];
const THREE: [&str; 3] = ["head_z", "pelvis_z", "upper_torso_z"];

#[test]
fn five_springs_of_the_undamped_9dof_model_come_back_from_30_percent_off() {
    for signs in [[1.3, 0.7, 1.3, 0.7, 1.3], [0.7, 1.3, 0.7, 1.3, 0.7]] {
        let (worst, bands) = refit("thesis-9dof", &FIVE, &signs, &THREE);
        assert!(worst < 1e-6, "{signs:?}: {worst:e}");
        // The direct fit does not get there: the continuation's bands were used.
        assert!(bands > 1, "{signs:?}");
    }
}

#[test]
fn from_the_head_alone_and_all_stiffer_the_undamped_model_comes_back_too() {
    let (worst, _) = refit("thesis-9dof", &FIVE, &[1.3; 5], &["head_z"]);
    assert!(worst < 1e-6, "{worst:e}");
}

#[test]
fn five_springs_of_the_damped_9dof_model_come_back_directly() {
    let (worst, bands) = refit(
        "seated-lumped-backrest-damped",
        &FIVE,
        &[1.3, 0.7, 1.3, 0.7, 1.3],
        &THREE,
    );
    assert!(worst < 1e-6, "{worst:e}");
    assert_eq!(bands, 1);
}
