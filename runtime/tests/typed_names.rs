//! A user's crate with an inline model and a model file, both through `human_model!`, naming
//! supports, outputs and coordinates by the typed names the macro generates: a frequency
//! response and a simulation against closed forms written here. (A misspelt typed name is a
//! compile error: `tests/ui/misspelt_typed_name.rs`.)

use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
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
