//! The nonlinear simulation of `thesis-11dof` at a small seat sine against its linear
//! steady state, solved here from the compile-time matrices: at small amplitude the two
//! must agree, and what separates them is the nonlinearity (of order the amplitude).

use std::f64::consts::TAU;

use humanvib::Model;
use humanvib::response::{Axis, Excitation, Sine};
use humanvib::simulate::{Initial, SimulateOptions, SupportInput, SupportMotion, simulate};
use humanvib_core::equilibrium::{SettleOptions, settle};
use humanvib_models::thesis::{Thesis11Dof, Thesis11DofParams};
use nalgebra::{DMatrix, DVector};

/// The written potential's static equilibrium, found by Newton's method from the operating
/// point (a second method: the operating point should already be it).
fn equilibrium() -> Vec<f64> {
    let info = Thesis11Dof.info();
    settle(
        &Thesis11DofParams::default(),
        info.operating_point,
        info.support_vars(),
        SettleOptions::default(),
    )
    .expect("an equilibrium")
    .q
}

#[test]
fn thesis_11dof_under_a_small_seat_sine_moves_as_its_linearization() {
    let (amplitude, f) = (1e-4, 4.0);
    let w = TAU * f;
    let info = Thesis11Dof.info();
    let n = info.dof();
    let sys = Thesis11Dof.linear_system();
    let eq = equilibrium();
    // Seat z displacement u = U sin(wt), U = -A / w^2; undamped steady state q = Q sin(wt)
    // with (K - w^2 M) Q = -(Ku - w^2 Mu) e U.
    let seat = sys.support("seat").unwrap();
    let mut e = DVector::zeros(info.support_vars());
    e[2 * seat + 1] = 1.0;
    let u_amp = -amplitude / (w * w);
    let dynamic: DMatrix<f64> = &sys.stiffness - &sys.mass * (w * w);
    let load = -(&sys.support_stiffness - &sys.support_mass * (w * w)) * &e * u_amp;
    let q_amp = dynamic.lu().solve(&load).unwrap();
    let y_amp = &sys.output_coordinates * &q_amp + &sys.output_supports * &e * u_amp;
    // Start on the steady orbit: q = q_eq, q' = w Q.
    let mut initial = Vec::new();
    for i in 0..n {
        initial.push(Initial::value(info.coordinates[i], eq[i]));
        initial.push(Initial::rate(info.coordinates[i], w * q_amp[i]));
    }
    let options = SimulateOptions {
        initial,
        output_step: Some(1e-3),
        ..SimulateOptions::new(0.25)
    };
    let input = SupportInput {
        excitation: Excitation::new(["seat"], Axis::Z),
        motion: SupportMotion::Sine(Sine::new(f, amplitude)),
    };
    let run = simulate(&Thesis11Dof, &input, &options).unwrap();
    let rest = Thesis11Dof
        .outputs_at(&eq, &vec![0.0; info.support_vars()])
        .unwrap();
    for (o, name) in info.outputs.iter().enumerate() {
        // An output the sine does not move is held to the largest one's amplitude.
        let scale = y_amp[o].abs().max(1e-3 * y_amp.amax());
        let worst = run
            .time
            .iter()
            .enumerate()
            .map(|(k, t)| (run.outputs[o][k] - rest[o] - y_amp[o] * (w * t).sin()).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-3 * scale,
            "{name}: differs by {worst:e} from the linear {scale:e}; {:?}",
            run.stats
        );
    }
}

#[test]
fn thesis_11dof_starts_at_its_equilibrium_and_stays_there() {
    let info = Thesis11Dof.info();
    let eq = equilibrium();
    let run = simulate(
        &Thesis11Dof,
        &SupportInput::still(),
        &SimulateOptions::new(0.05),
    )
    .unwrap();
    // The written potential sags the body by up to 0.85 mm from its operating point; the
    // run starts there and nothing moves.
    for i in 0..info.dof() {
        for k in 0..run.time.len() {
            let d = run.coordinates[i][k] - eq[i];
            assert!(
                d.abs() < 1e-12,
                "{}: {d:e} at {}",
                info.coordinates[i],
                run.time[k]
            );
        }
    }
}
