//! The thesis's 9-DOF seated model refitted to its own transmissibilities: five springs
//! freed and started 30 % off come back to their printed values to 1e-6.
//!
//! The model is `seated-lumped-backrest-damped`, the thesis's 9-DOF model (`thesis-9dof`)
//! with its stiffness-proportional dampers (c = beta k, so a freed spring moves its damper
//! too). The undamped model's responses are real with poles on the frequency axis: from
//! 30 % off, its resonances cross the measured frequencies and the fit stops in a local
//! minimum (relative r.m.s. 0.45), as any local method would; the damped model's converge
//! in a handful of iterations. Its seat-to-head transmissibility alone does not pin the five
//! springs either (a valley at 1e-5 relative r.m.s. with k2v 12 % off): the pelvis's and
//! the upper torso's, measured with the head's, do.

use humanvib::fit::{DataSet, FitOptions, fit_from};
use humanvib::measured::{MeasuredPoint, MeasuredSet, Quantity as Measured};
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
        })
        .collect();
    DataSet {
        measured: MeasuredSet {
            path: format!("{output}.csv").into(),
            quantity: Measured::Transmissibility,
            points,
            comments: vec![],
        },
        input: excitation,
        quantity,
    }
}

#[test]
fn five_springs_of_the_9dof_model_come_back_from_30_percent_off() {
    let model = humanvib_models::file_model("seated-lumped-backrest-damped").unwrap();
    let printed: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    let system =
        DampedSystem::new(&model.linear_system_with(&printed).unwrap(), Damping::Model).unwrap();
    let data: Vec<DataSet> = ["head_z", "pelvis_z", "upper_torso_z"]
        .iter()
        .map(|o| own(&system, o))
        .collect();
    let free = ["k2v", "k32", "k42", "k54", "k4v"];
    let mut start = printed.clone();
    for (n, name) in free.iter().enumerate() {
        let j = model.parameter_index(name).unwrap();
        start[j] *= if n % 2 == 0 { 1.3 } else { 0.7 };
    }
    let r = fit_from(&model, &start, &free, &[], &data, &FitOptions::default()).unwrap();
    for (i, name) in free.iter().enumerate() {
        let truth = printed[model.parameter_index(name).unwrap()];
        let rel = (r.fitted[i] - truth).abs() / truth;
        assert!(
            rel < 1e-6,
            "{name}: {} vs {truth} ({rel:e}); {:?}",
            r.fitted[i],
            r.stop
        );
    }
}
