//! `docs/reliability.md`'s "response functions refuse non-finite input and results": every
//! number a response function of `humanvib::response` (and the state space's transfer
//! matrix, and the responses' sensitivities) takes is given NaN, +inf and -inf in turn,
//! and each is refused with an error naming it; a response that overflows is refused, not
//! returned.

use humanvib::nalgebra::DMatrix;
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity, Record,
    RecordError, ResponseError, Signal, Sine, TimeInput, TimeOptions,
};
use humanvib::sensitivity::{Linearized, SensitivityError, response};
use humanvib::state_space::{StateInput, StateOutput, StateSpace};
use humanvib::{LinearSystem, Model, human_model};

human_model! {
    /// A seated mass on a cushion (spring and damper), shaken by the seat.
    pub model Cushion {
        parameters { m = 60 kg; k = 60 kN/m; c = 1.2 kN*s/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z }
        supports { seat }
        bodies { body: point(m) at (0 m, z); }
        springs { k: body.z - seat.z; }
        dampers { c: body.z - seat.z; }
        outputs { body_z: body.z; }
    }
}

const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

fn seat() -> Excitation {
    Excitation::new(["seat"], Axis::Z)
}

fn transmissibility() -> Quantity {
    Quantity::Transmissibility {
        output: "body_z".into(),
    }
}

/// The matrix of `s` called `name` in [`ResponseError::NonFinite`].
fn matrix<'a>(s: &'a mut LinearSystem, name: &str) -> &'a mut DMatrix<f64> {
    match name {
        "mass" => &mut s.mass,
        "stiffness" => &mut s.stiffness,
        "damping" => &mut s.damping,
        "support_mass" => &mut s.support_mass,
        "support_stiffness" => &mut s.support_stiffness,
        "support_damping" => &mut s.support_damping,
        "support_mass_uu" => &mut s.support_mass_uu,
        "support_stiffness_uu" => &mut s.support_stiffness_uu,
        "support_damping_uu" => &mut s.support_damping_uu,
        "output_coordinates" => &mut s.output_coordinates,
        "output_supports" => &mut s.output_supports,
        _ => unreachable!("{name}"),
    }
}

/// Each matrix of the linear system, one entry made `bad` (the seat's z column of the
/// support blocks): refused, naming the matrix and the entry.
#[test]
fn a_non_finite_matrix_entry_is_refused_by_name() {
    let entries = [
        ("mass", 0, 0),
        ("stiffness", 0, 0),
        ("damping", 0, 0),
        ("support_mass", 0, 1),
        ("support_stiffness", 0, 1),
        ("support_damping", 0, 1),
        ("support_mass_uu", 1, 1),
        ("support_stiffness_uu", 1, 1),
        ("support_damping_uu", 1, 1),
        ("output_coordinates", 0, 0),
        ("output_supports", 0, 1),
    ];
    for (name, row, col) in entries {
        for bad in BAD {
            let mut system = Cushion.linear_system();
            matrix(&mut system, name)[(row, col)] = bad;
            let e = DampedSystem::new(&system, Damping::Model).unwrap_err();
            assert_eq!(
                e,
                ResponseError::NonFinite {
                    matrix: name,
                    row,
                    col
                },
                "{name} = {bad}"
            );
        }
    }
}

#[test]
fn non_finite_damping_parameters_are_refused_by_name() {
    let system = Cushion.linear_system();
    for bad in BAD {
        for (damping, parameter) in [
            (
                Damping::Rayleigh {
                    alpha: bad,
                    beta: 0.0,
                },
                "alpha",
            ),
            (
                Damping::Rayleigh {
                    alpha: 0.0,
                    beta: bad,
                },
                "beta",
            ),
            (Damping::Modal(bad), "zeta"),
            (Damping::ModalPerMode(vec![bad]), "zeta[0]"),
        ] {
            match DampedSystem::new(&system, damping.clone()) {
                Err(ResponseError::InvalidDamping { parameter: p, .. }) => {
                    assert_eq!(p, parameter, "{damping:?}");
                }
                other => panic!("{damping:?}: {other:?}"),
            }
        }
    }
}

#[test]
fn a_non_finite_frequency_is_refused_by_every_grid_and_the_transfer_matrix() {
    let system = DampedSystem::new(&Cushion.linear_system(), Damping::Model).unwrap();
    let state_space = StateSpace::new(
        &system,
        &[StateInput::SupportAcceleration(seat())],
        &[StateOutput::Acceleration("body_z".into())],
    )
    .unwrap();
    for bad in BAD {
        for grid in [
            FrequencyGrid::linear(bad, 10.0, 5),
            FrequencyGrid::linear(1.0, bad, 5),
            FrequencyGrid::log(bad, 10.0, 5),
            FrequencyGrid::log(1.0, bad, 5),
            FrequencyGrid::from_frequencies(vec![1.0, bad, 3.0]),
        ] {
            assert!(
                matches!(grid, Err(ResponseError::InvalidGrid { .. })),
                "{bad}: {grid:?}"
            );
        }
        assert!(
            matches!(
                state_space.transfer(bad),
                Err(ResponseError::InvalidGrid { .. })
            ),
            "{bad}"
        );
    }
}

/// A response that overflows (the dynamic stiffness at 1e300 Hz) is refused at that
/// frequency, by the direct and the modal method alike.
#[test]
fn a_response_that_overflows_is_refused_at_its_frequency() {
    let system = DampedSystem::new(&Cushion.linear_system(), Damping::Model).unwrap();
    let grid = FrequencyGrid::from_frequencies(vec![1.0, 1e300]).unwrap();
    for method in [Method::Direct, Method::Modal] {
        for quantity in [transmissibility(), Quantity::ApparentMass] {
            let e = system
                .frequency_response(&Input::Support(seat()), &quantity, &grid, method)
                .unwrap_err();
            assert_eq!(
                e,
                ResponseError::Singular {
                    frequency_hz: 1e300
                },
                "{method:?} {quantity:?}"
            );
        }
    }
}

/// The time response refuses a non-finite duration, settling time, time step, and sine
/// frequency, amplitude or phase, naming each; a record refuses a non-finite time or
/// value; an input that overflows the response is refused.
#[test]
fn a_time_response_refuses_non_finite_settings_signals_and_results() {
    let system = DampedSystem::new(&Cushion.linear_system(), Damping::Model).unwrap();
    let outputs = ["body_z".into()];
    let sine = |s: Sine| TimeInput::Support {
        excitation: seat(),
        acceleration: Signal::Sine(s),
    };
    let good = TimeOptions::new(1.0);
    let refused = |input: &TimeInput, options: &TimeOptions| -> String {
        match system.time_response(input, &outputs, options) {
            Err(ResponseError::InvalidTime { parameter, .. }) => parameter,
            other => panic!("{options:?}: {other:?}"),
        }
    };
    for bad in BAD {
        let four = sine(Sine::hz(4.0).amplitude(1.0));
        for (options, parameter) in [
            (TimeOptions::new(bad), "duration"),
            (
                TimeOptions {
                    settle: bad,
                    ..good
                },
                "settle",
            ),
            (
                TimeOptions {
                    time_step: Some(bad),
                    ..good
                },
                "time_step",
            ),
        ] {
            assert_eq!(refused(&four, &options), parameter, "{bad}");
        }
        for (s, parameter) in [
            (Sine::hz(bad).amplitude(1.0), "sine[0].frequency_hz"),
            (Sine::hz(4.0).amplitude(bad), "sine[0].amplitude"),
            (
                Sine {
                    phase_deg: bad,
                    ..Sine::hz(4.0).amplitude(1.0)
                },
                "sine[0].phase_deg",
            ),
        ] {
            assert_eq!(refused(&sine(s), &good), parameter, "{bad}");
        }
        let two = TimeInput::Force {
            coordinate: "z".into(),
            force: Signal::Sines(vec![
                Sine::hz(4.0).amplitude(1.0),
                Sine::hz(4.0).amplitude(bad),
            ]),
        };
        assert_eq!(refused(&two, &good), "sine[1].amplitude", "{bad}");
        for (time, values, index) in [
            (vec![0.0, bad, 1.0], vec![0.0; 3], 1),
            (vec![0.0, 0.5, 1.0], vec![0.0, 0.0, bad], 2),
        ] {
            match Record::new(time, values) {
                Err(RecordError::SampleNotFinite { index: i, .. }) => assert_eq!(i, index, "{bad}"),
                other => panic!("{bad}: {other:?}"),
            }
        }
    }
    for text in ["0,0\nnan,1\n", "0,0\n1,inf\n", "0,0\n1,-inf\n"] {
        match text.parse::<Record>() {
            Err(e @ RecordError::NotFinite { line: 2, .. }) => {
                assert!(e.to_string().contains("is not finite"), "{e}");
            }
            other => panic!("{text:?}: {other:?}"),
        }
    }
    assert_eq!(
        refused(&sine(Sine::hz(4.0).amplitude(1e300)), &good),
        "response",
        "an overflow"
    );
}

/// The sensitivities of a response refuse a non-finite frequency.
#[test]
fn a_responses_sensitivity_refuses_a_non_finite_frequency() {
    let text = "pub model Cushion { parameters { m = 60 kg; k = 60 kN/m; c = 1.2 kN*s/m; } \
        coordinates { z } supports { seat } bodies { body: point(m) at (0 m, z); } \
        springs { k: body.z - seat.z; } dampers { c: body.z - seat.z; } \
        outputs { body_z: body.z; } }";
    let model = &humanvib::model_file::from_str(text, "cushion.hvm").unwrap()[0];
    let values: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
    let lin = Linearized::new(model, &values, &[0, 1, 2]).unwrap();
    for bad in BAD {
        for quantity in [transmissibility(), Quantity::ApparentMass] {
            match response(&lin, &seat(), &quantity, &[1.0, bad]) {
                Err(SensitivityError::Response(ResponseError::InvalidGrid { reason })) => {
                    assert!(reason.contains(&format!("{bad}")), "{reason}");
                }
                other => panic!("{bad} {quantity:?}: {other:?}"),
            }
        }
    }
}
