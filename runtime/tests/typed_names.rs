//! A user's crate with an inline model and a model file, both through `human_model!`, naming
//! parameters, supports, outputs and coordinates by the typed names the macro generates: a
//! frequency response, a simulation, sensitivities and a fit on the generated models
//! themselves, against closed forms written here. (A misspelt typed name is a
//! compile error: `tests/ui/misspelt_typed_name.rs`.)

use humanvib::fit::{DataSet, FitOptions, fit_from};
use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
use humanvib::sensitivity::{self, Parametric};
use humanvib::simulate::{Initial, SimulateOptions, SupportInput, simulate};
use humanvib::{Model, human_model};
use nalgebra::Complex;
use std::f64::consts::TAU;

human_model! {
    /// A seated mass on a cushion: a spring and a damper to the seat.
    model Cushion {
        parameters {
            m_body = 50 kg;
            k_seat = 45 kN/m;
            c_seat = 600 N*s/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z } supports { seat }
        bodies { body: point(m_body) at (0 m, z); }
        springs { k_seat: body.z - seat.z; } dampers { c_seat: body.z - seat.z; }
        outputs { body_z: body.z; }
    }
}

// Two masses each on its own spring and damper to the seat, and a pelvis on it.
human_model!(file = "tests/data/two-mass.hvm");

#[test]
fn the_typed_names_are_the_models_names_in_their_order() {
    let p = TwoMass::PARAMETER;
    let written = [p.m0, p.m1, p.k1, p.c1, p.m2, p.k2, p.c2].map(|n| n.as_str());
    assert_eq!(written, ["m0", "m1", "k1", "c1", "m2", "k2", "c2"]);
    assert_eq!(TwoMass::COORDINATE.z2.as_str(), TwoMass::COORDINATES[1]);
    assert_eq!(TwoMass::SUPPORT.seat.as_str(), TwoMass::SUPPORTS[0]);
    assert_eq!(TwoMass::OUTPUT.viscera_z.as_str(), TwoMass::OUTPUTS[1]);
    assert_eq!(Cushion::OUTPUT.body_z.to_string(), "body_z");
}

/// The file model's viscera transmissibility, named by type, is the closed form of one mass
/// on a spring and a damper: `(k2 + iωc2) / (k2 - ω²m2 + iωc2)`.
#[test]
fn a_file_models_transmissibility_by_typed_names() {
    let system = DampedSystem::new(&TwoMass.linear_system(), Damping::Model).unwrap();
    let input = Input::Support(Excitation::new([TwoMass::SUPPORT.seat], Axis::Z));
    let quantity = Quantity::Transmissibility {
        output: TwoMass::OUTPUT.viscera_z.into(),
    };
    let grid = FrequencyGrid::log(1.0, 30.0, 7).unwrap();
    let t = system
        .frequency_response(&input, &quantity, &grid, Method::Direct)
        .unwrap();
    let (m2, k2, c2) = (15.0, 120e3, 700.0);
    for (f, h) in grid.frequencies_hz().iter().zip(&t.values) {
        let w = TAU * f;
        let exact = Complex::new(k2, w * c2) / Complex::new(k2 - w * w * m2, w * c2);
        assert!(
            (h - exact).norm() < 1e-12 * exact.norm(),
            "{f} Hz: {h} against {exact}"
        );
    }
    let index = TwoMass.linear_system().output(TwoMass::OUTPUT.viscera_z);
    assert_eq!(index, Some(1));
}

/// The inline model let go 1 cm above its equilibrium moves as
/// `z0 + 0.01 e^(-ζωt) (cos ω_d t + ζ/√(1-ζ²) sin ω_d t)`, `ω = √(k/m)`, `ζ = c / 2√(km)`,
/// `ω_d = ω √(1-ζ²)`: its start and its series named by type.
#[test]
fn an_inline_models_simulation_by_typed_names() {
    let z0 = Cushion::EQUILIBRIUM[0];
    let options = SimulateOptions {
        initial: vec![Initial::value(Cushion::COORDINATE.z, z0 + 0.01)],
        ..SimulateOptions::new(0.5)
    };
    let run = simulate(&Cushion, &SupportInput::still(), &options).unwrap();
    let (m, k, c) = (50.0, 45e3, 600.0);
    let w = f64::sqrt(k / m);
    let zeta = c / (2.0 * f64::sqrt(k * m));
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let z = run.coordinate(Cushion::COORDINATE.z).unwrap();
    assert_eq!(run.output(Cushion::OUTPUT.body_z), Some(z));
    for (t, z) in run.time.iter().zip(z) {
        let decay = 0.01 * (-zeta * w * t).exp();
        let exact =
            z0 + decay * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
        assert!((z - exact).abs() < 1e-9, "t = {t}: {z} against {exact}");
    }
}

/// The derivatives of the file model's viscera transmissibility `T = N / D`, `N = k2 + iωc2`,
/// `D = N - ω²m2`, by hand: `dT/dk2 = -ω²m2 / D²`, `dT/dm2 = ω²N / D²`, at other values
/// given by name.
#[test]
fn a_file_models_response_sensitivity_by_typed_names() {
    let p = TwoMass::PARAMETER;
    let values = TwoMassParams {
        k2: 100e3,
        ..Default::default()
    };
    let lin = TwoMass.linearized(&values, &[p.m2, p.k2]).unwrap();
    let seat = Excitation::new([TwoMass::SUPPORT.seat], Axis::Z);
    let viscera = Quantity::Transmissibility {
        output: TwoMass::OUTPUT.viscera_z.into(),
    };
    let frequencies = [2.0, 6.5, 13.0];
    let s = sensitivity::response(&lin, &seat, &viscera, &frequencies).unwrap();
    let (m2, k2, c2) = (15.0, 100e3, 700.0);
    let (dm, dk) = (lin.column(p.m2).unwrap(), lin.column(p.k2).unwrap());
    for (i, f) in frequencies.iter().enumerate() {
        let w = TAU * f;
        let n = Complex::new(k2, w * c2);
        let d = n - w * w * m2;
        let exact_dk = -w * w * m2 / (d * d);
        let exact_dm = w * w * n / (d * d);
        let (got_dk, got_dm) = (s.derivatives[(i, dk)], s.derivatives[(i, dm)]);
        assert!(
            (got_dk - exact_dk).norm() < 1e-10 * exact_dk.norm(),
            "{f} Hz: {got_dk} against {exact_dk}"
        );
        assert!(
            (got_dm - exact_dm).norm() < 1e-10 * exact_dm.norm(),
            "{f} Hz: {got_dm} against {exact_dm}"
        );
    }
}

/// The inline model's frequency `f = √(k/m) / 2π` moves as `df/dm = -f / 2m`,
/// `df/dk = f / 2k`.
#[test]
fn an_inline_models_frequency_sensitivity_by_typed_names() {
    let p = Cushion::PARAMETER;
    let lin = Cushion
        .linearized(&CushionParams::default(), &[p.k_seat, p.m_body])
        .unwrap();
    let s = sensitivity::frequencies(&lin).unwrap();
    let f = (45e3f64 / 50.0).sqrt() / TAU;
    assert!((s.frequencies_hz[0] - f).abs() < 1e-12 * f);
    let dk = s.derivatives[(0, lin.column(p.k_seat).unwrap())];
    let dm = s.derivatives[(0, lin.column(p.m_body).unwrap())];
    assert!((dk - f / 90e3).abs() < 1e-10 * f / 90e3, "{dk}");
    assert!((dm + f / 100.0).abs() < 1e-10 * f / 100.0, "{dm}");
}

/// The apparent mass of the file model, by hand: `m0 + Σ m_i (k_i + iωc_i) / (k_i - ω²m_i +
/// iωc_i)`.
fn two_mass_apparent_mass(p: &TwoMassParams, f: f64) -> Complex<f64> {
    let w = TAU * f;
    let branch =
        |m: f64, k: f64, c: f64| m * Complex::new(k, w * c) / Complex::new(k - w * w * m, w * c);
    p.m0 + branch(p.m1, p.k1, p.c1) + branch(p.m2, p.k2, p.c2)
}

/// The file model fitted by its typed parameter names from a start 30 % off given by name,
/// to its apparent mass by hand: the fitted values, read back by name, are the truth.
#[test]
fn a_file_model_fitted_by_typed_names_from_30_percent_off() {
    let truth = TwoMassParams::default();
    let frequencies = (0..80).map(|i| 0.5 * 40f64.powf(i as f64 / 79.0));
    let point = |f: f64| {
        let h = two_mass_apparent_mass(&truth, f);
        let phase = h.arg().to_degrees();
        MeasuredPoint {
            frequency_hz: f,
            modulus: h.norm(),
            phase_deg: Some(phase),
            weight: None,
            sd: None,
            sd_phase_deg: None,
        }
    };
    let data = DataSet {
        input: Excitation::new([TwoMass::SUPPORT.seat], Axis::Z),
        quantity: Quantity::ApparentMass,
        measured: MeasuredSet {
            points: frequencies.map(point).collect(),
            quantity: MeasuredQuantity::ApparentMass,
            comments: vec![],
            path: "apparent-mass.csv".into(),
        },
    };
    let p = TwoMass::PARAMETER;
    let start = TwoMassParams {
        k1: truth.k1 * 0.7,
        c1: truth.c1 * 1.3,
        k2: truth.k2 * 1.3,
        c2: truth.c2 * 0.7,
        ..truth
    };
    let free = [p.k1, p.c1, p.k2, p.c2];
    let r = fit_from(
        &TwoMass,
        &start,
        &free,
        &[],
        &[data],
        &FitOptions::default(),
    )
    .unwrap();
    let fitted = TwoMassParams::from_values(&r.values).unwrap();
    for (name, got, want) in [
        (p.k1, fitted.k1, truth.k1),
        (p.c1, fitted.c1, truth.c1),
        (p.k2, fitted.k2, truth.k2),
        (p.c2, fitted.c2, truth.c2),
    ] {
        assert!(
            (got - want).abs() < 1e-8 * want,
            "{name}: {got} against {want}"
        );
    }
    assert_eq!(fitted.m1, truth.m1, "a parameter not freed keeps its start");
}

/// Values that are not one per parameter make no parameter struct.
#[test]
fn from_values_refuses_a_wrong_count() {
    assert_eq!(CushionParams::from_values(&[50.0, 45e3]), None);
    let p = CushionParams::from_values(&[55.0, 45e3, 600.0]).unwrap();
    assert_eq!(
        p,
        CushionParams {
            m_body: 55.0,
            ..Default::default()
        }
    );
}
