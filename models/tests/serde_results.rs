//! The result types under the runtime's `serde` feature (enabled for these tests): the modes,
//! the damped modes, an ISO 2631-1 evaluation and a simulation of a built-in model read back
//! from their JSON as they were written (every number to the last bits serde_json's reader
//! keeps, the model's names whole), and a frequency response, which is written only, holds
//! in its JSON the names and numbers of the result.

use humanvib::Model;
use humanvib::damped_modes::{DampedMode, damped_modes};
use humanvib::iso2631::{Evaluation, Weighting, evaluate};
use humanvib::modal::Modes;
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity, Sine,
};
use humanvib::simulate::{SimulateOptions, Simulation, SupportInput, SupportMotion, simulate};
use humanvib_models::thesis::SeatedPendulumBackrestDamped;
use serde_json::Value;

/// Whether `a` and `b` are the same JSON, their numbers equal to 2 ulp (serde_json reads a
/// float to within one unit of the last place unless its `float_roundtrip` feature is on).
fn same(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            (x - y).abs() <= 2.0 * f64::EPSILON * x.abs().max(y.abs())
        }
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(x, y)| same(x, y))
        }
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| same(v, w)))
        }
        _ => a == b,
    }
}

/// `value` written as JSON and read back, checked to be the same.
fn round_trip<T: serde::Serialize + serde::de::DeserializeOwned>(value: &T) -> T {
    let text = serde_json::to_string(value).unwrap();
    let back: T = serde_json::from_str(&text).unwrap();
    let (written, read) = (serde_json::to_value(value), serde_json::to_value(&back));
    assert!(same(&written.unwrap(), &read.unwrap()), "{text}");
    back
}

#[test]
fn modes_damped_modes_and_evaluations_read_back_as_written() {
    let system = SeatedPendulumBackrestDamped.linear_system();
    let modes = system.modes().unwrap();
    let back: Modes = round_trip(&modes);
    assert_eq!(back.modes.len(), modes.modes.len());
    for (a, b) in back.modes.iter().zip(&modes.modes) {
        assert!((a.frequency_hz - b.frequency_hz).abs() <= 2.0 * f64::EPSILON * b.frequency_hz);
        assert_eq!(a.shape.len(), system.mass.nrows());
    }
    let damped = damped_modes(&system).unwrap();
    let back: Vec<DampedMode> = round_trip(&damped);
    assert_eq!(back.len(), damped.len());
    let dt = 1e-3;
    let a: Vec<f64> = (0..=2_000)
        .map(|k| (std::f64::consts::TAU * 4.0 * k as f64 * dt).sin())
        .collect();
    let evaluation = evaluate(Weighting::Wk, &a, dt).unwrap();
    let back: Evaluation = round_trip(&evaluation);
    assert_eq!(back.weighting, Weighting::Wk);
}

#[test]
fn results_write_the_models_names_with_their_numbers() {
    let model = SeatedPendulumBackrestDamped;
    let system = DampedSystem::new(&model.linear_system(), Damping::Model).unwrap();
    let output = &model.info().outputs[0];
    let input = Input::Support(Excitation::new(["seat"], Axis::Z));
    let quantity = Quantity::Transmissibility {
        output: output.into(),
    };
    let grid = FrequencyGrid::log(1.0, 20.0, 5).unwrap();
    let response = system
        .frequency_response(&input, &quantity, &grid, Method::Direct)
        .unwrap();
    let json = serde_json::to_value(&response).unwrap();
    assert_eq!(json["quantity"], response.quantity);
    let value = &json["values"][2];
    assert_eq!(value[0].as_f64(), Some(response.values[2].re));
    assert_eq!(value[1].as_f64(), Some(response.values[2].im));

    let shaken = SupportInput {
        excitation: Excitation::new(["seat"], Axis::Z),
        motion: SupportMotion::Sine(Sine::hz(4.0).amplitude(1.0)),
    };
    let options = SimulateOptions {
        output_step: Some(0.01),
        ..SimulateOptions::new(0.1)
    };
    let run = simulate(&model, &shaken, &options).unwrap();
    let json = serde_json::to_value(&run).unwrap();
    assert_eq!(json["model"], *model.info().name);
    assert_eq!(json["coordinate_names"][1], run.coordinate_names[1]);
    let back: Simulation = round_trip(&run);
    assert_eq!(
        (back.model, back.coordinate_names, back.output_names),
        (
            run.model.clone(),
            run.coordinate_names.clone(),
            run.output_names.clone()
        )
    );
    assert_eq!(
        json["coordinates"][1][7].as_f64(),
        Some(run.coordinates[1][7])
    );
    assert_eq!(json["stats"]["accepted"], run.stats.accepted);
}
