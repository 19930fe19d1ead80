//! A caller's mistake in a request (not one value per parameter, a parameter index past
//! the model's parameters) is refused with an error naming the model and the counts, never
//! a panic.

use humanvib::fit::{FitError, FitOptions, fit_from};
use humanvib::model_file::{self, FileModel};
use humanvib::sensitivity::{Linearized, Parametric, SensitivityError};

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
        matches!(&e, SensitivityError::ValueCount { model, given: 1, known } if model == "b" && known == &["m", "k"]),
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
            &e,
            SensitivityError::ParameterIndex {
                model,
                index: 2,
                ..
            } if model == "b"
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

/// One point of an apparent mass: enough data for a fit that gets that far.
fn some_data() -> humanvib::fit::DataSet {
    use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
    use humanvib::response::{Axis, Excitation};
    let points = (1..=10)
        .map(|i| MeasuredPoint::new(i as f64, 70.0))
        .collect();
    let set = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, points).unwrap();
    humanvib::fit::DataSet::new(set, Excitation::new(["floor"], Axis::Z)).unwrap()
}

/// Each mistake in a [`Fit`](humanvib::fit::Fit) request is its own error, in words that
/// name the culprit; none panics.
#[test]
fn a_fit_builders_mistakes_are_errors_naming_the_culprit() {
    use humanvib::fit::{Bounds, Fit};
    let m = model();
    let base = || Fit::new(&m).data(some_data());
    let message = |f: Fit| f.run().unwrap_err().to_string();
    assert_eq!(message(base()), "no parameter to fit");
    assert_eq!(
        message(Fit::new(&m).free(["k"])),
        "no data to fit: give at least one data set"
    );
    assert!(message(base().free(["kk"])).contains("`kk`"));
    assert_eq!(
        message(base().free(["k", "k"])),
        "parameter `k` is named twice"
    );
    assert!(message(base().free(["k"]).start("q", 1.0)).contains("`q`"));
    assert_eq!(
        message(base().free(["k"]).start("k", 1.0).start("k", 2.0)),
        "parameter `k` is given starting values twice"
    );
    assert_eq!(
        message(base().free(["k"]).start("m", f64::NAN)),
        "parameter `m` cannot start at NaN: a starting value is finite"
    );
    let b = |lo: f64, hi: f64| Bounds {
        lo: Some(lo),
        hi: Some(hi),
    };
    assert_eq!(
        message(base().free(["k"]).bounds("m", b(1.0, 2.0))),
        "bounds are given for `m`, which is not among the free parameters (k)"
    );
    assert_eq!(
        message(
            base()
                .free(["k"])
                .bounds("k", b(1.0, 2.0))
                .bounds("k", b(1.0, 3.0))
        ),
        "parameter `k` is given bounds twice"
    );
    assert_eq!(
        message(base().free(["k"]).bounds("k", b(5e4, 1e4))),
        "the bounds of `k` hold no value: 50000..10000 (the lower must be below the upper, each finite)"
    );
    let up = Bounds {
        lo: None,
        hi: Some(f64::INFINITY),
    };
    assert!(message(base().free(["k"]).bounds("k", up)).contains("hold no value: ..inf"));
    assert!(message(base().free(["k"]).bounds("k", b(1.0, 2.0))).contains("starts at 35000"));
}

#[test]
fn data_sets_say_their_quantity_once() {
    use humanvib::fit::DataSet;
    use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
    use humanvib::response::{Axis, Excitation, Quantity};
    let ratio = |p| MeasuredSet::from_points(MeasuredQuantity::Transmissibility, p).unwrap();
    let points = || vec![MeasuredPoint::new(1.0, 1.0), MeasuredPoint::new(2.0, 1.5)];
    let input = || Excitation::new(["floor"], Axis::Z);
    let e = DataSet::new(ratio(points()), input()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "`points` holds a transmissibility: name the output it is of (DataSet::transmissibility)"
    );
    let t = DataSet::transmissibility(ratio(points()), input(), "body_z").unwrap();
    assert_eq!(
        t.quantity,
        Quantity::Transmissibility {
            output: "body_z".into()
        }
    );
    let kg = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, points()).unwrap();
    let e = DataSet::transmissibility(kg, input(), "body_z").unwrap_err();
    assert_eq!(
        e.to_string(),
        "`points` holds apparent mass (its modulus column's unit), but it is fitted as transmissibility"
    );
    let e = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, vec![]).unwrap_err();
    assert_eq!(e.to_string(), "no points: a measured set has at least one");
}

#[test]
fn parametric_linearized_refuses_too_many_values() {
    let e = model().linearized(&[70.0, 35e3, 1.0], &["k"]).unwrap_err();
    assert!(
        matches!(e, SensitivityError::ValueCount { given: 3, .. }),
        "{e:?}"
    );
}

#[test]
fn parametric_linearized_refuses_an_unknown_parameter_naming_the_one_meant() {
    let e = model().linearized(&[70.0, 35e3], &["kk"]).unwrap_err();
    assert!(
        matches!(e, SensitivityError::UnknownParameter { ref name, .. } if name == "kk"),
        "{e:?}"
    );
    assert!(e.to_string().contains("did you mean `k`?"), "{e}");
}
