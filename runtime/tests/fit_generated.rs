//! A `human_model!` model in a user's crate fitted by its parameters: compiled again from
//! its own declaration's text (`model_file::of_model`), against data from an independent
//! closed form written here.

use humanvib::fit::{DataSet, FitOptions, fit_from};
use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
use humanvib::response::{Axis, Excitation};
use humanvib::{Model, human_model};
use nalgebra::Complex;

human_model! {
    /// A rigid pelvis on the seat and a torso on its own spring and damper to the seat.
    model Sitter {
        parameters { m0 = 8 kg; m1 = 40 kg; k1 = 50 kN/m; c1 = 1.2 kN*s/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { seat }
        bodies { pelvis: point(m0) at (0 m, seat.z); torso: point(m1) at (0 m, z1); }
        springs { k1: torso.z - seat.z; }
        dampers { c1: torso.z - seat.z; }
    }
}

/// The apparent mass, by hand: `m0 + m1 (k1 + iωc1) / (k1 - ω² m1 + iωc1)`.
fn apparent_mass([m0, m1, k1, c1]: [f64; 4], f: f64) -> Complex<f64> {
    let w = std::f64::consts::TAU * f;
    m0 + Complex::new(k1, w * c1) * m1 / Complex::new(k1 - w * w * m1, w * c1)
}

#[test]
fn a_generated_model_is_fitted_by_its_parameters_from_30_percent_off() {
    let truth = [8.0, 40.0, 50e3, 1.2e3];
    let points = (0..120)
        .map(|i| {
            let f = 0.5 * 40f64.powf(i as f64 / 119.0);
            let h = apparent_mass(truth, f);
            MeasuredPoint::new(f, h.norm()).with_phase(h.arg().to_degrees())
        })
        .collect();
    let measured = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, points)
        .expect("the points are increasing and finite");
    let data = DataSet::new(measured, Excitation::new(["seat"], Axis::Z))
        .expect("an apparent mass needs no output");
    let model = humanvib::model_file::of_model(&Sitter).expect("its source compiles");
    // The same model: its matrices are the generated constants.
    assert_eq!(model.linear_system().mass, Sitter.linear_system().mass);
    assert_eq!(
        model.linear_system().stiffness,
        Sitter.linear_system().stiffness
    );
    let start = [
        truth[0] * 0.7,
        truth[1] * 1.3,
        truth[2] * 0.7,
        truth[3] * 1.3,
    ];
    let free = ["m0", "m1", "k1", "c1"];
    let r = fit_from(&model, &start, &free, &[], &[data], &FitOptions::default()).expect("fits");
    for (j, name) in free.iter().enumerate() {
        let rel = (r.fitted[j] - truth[j]).abs() / truth[j];
        assert!(
            rel < 1e-8,
            "{name}: {} against {} ({rel:e})",
            r.fitted[j],
            truth[j]
        );
    }
}

/// A model that `human_model!` did not make has no source to compile, and says so.
#[test]
fn a_model_without_source_is_refused() {
    let file = humanvib::model_file::of_model(&Sitter).expect("compiles");
    let e = humanvib::model_file::of_model(&file).expect_err("no source");
    assert!(e.to_string().contains("no source text"), "{e}");
}
