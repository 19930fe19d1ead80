//! A caller's mistake in a request (not one value per parameter, a parameter index past
//! the model's parameters) is refused with an error naming the model and the counts, never
//! a panic.

use humanvib::fit::{FitError, FitOptions, fit_from};
use humanvib::model_file::{self, FileModel};
use humanvib::sensitivity::{Linearized, SensitivityError};

/// One mass on one spring: parameters `m` and `k`.
fn model() -> FileModel {
    let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } coordinates { z } \
        supports { floor } bodies { body: point(m) at (0 m, z); } springs { k: body.z - floor.z; } }";
    model_file::from_str(text, "b.hvm").unwrap().remove(0)
}

#[test]
fn linearized_refuses_too_few_values() {
    let e = Linearized::new(&model(), &[70.0], &[0]).unwrap_err();
    assert!(
        matches!(e, SensitivityError::ValueCount { model: "b", given: 1, ref known } if known == &["m", "k"]),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "the model b takes one value per parameter, SI, in declaration order: 2 (m, k), but 1 were given"
    );
}

#[test]
fn linearized_refuses_an_index_past_the_parameters() {
    let e = Linearized::new(&model(), &[70.0, 35e3], &[0, 2]).unwrap_err();
    assert!(
        matches!(
            e,
            SensitivityError::ParameterIndex {
                model: "b",
                index: 2,
                ..
            }
        ),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "the model b has no parameter number 2: its 2 parameters (m, k) are numbered 0 to 1"
    );
}

#[test]
fn linear_system_with_refuses_too_many_values() {
    let e = model().linear_system_with(&[70.0, 35e3, 1.0]).unwrap_err();
    assert_eq!(e.model, "b");
    assert_eq!(
        e.to_string(),
        "model `b` is not sound:\n  - 3 values given for its 2 parameters (m, k) \
         (help: give one value per parameter, SI, in declaration order)"
    );
}

#[test]
fn with_parameters_refuses_too_few_values() {
    let e = model().with_parameters(&[70.0]).unwrap_err();
    assert!(
        e.to_string()
            .contains("1 values given for its 2 parameters (m, k)"),
        "{e}"
    );
}

#[test]
fn a_fit_refuses_a_start_without_one_value_per_parameter() {
    let e = fit_from(&model(), &[70.0], &["k"], &[], &[], &FitOptions::default()).unwrap_err();
    assert!(
        matches!(
            e,
            FitError::Sensitivity(SensitivityError::ValueCount { given: 1, .. })
        ),
        "{e:?}"
    );
}
