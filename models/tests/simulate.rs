//! The nonlinear simulation of `thesis-11dof` at a small seat sine against its linear
//! steady state, solved here from the compile-time matrices: at small amplitude the two
//! must agree, and what separates them is the nonlinearity (of order the amplitude). And the
//! energy balance of its damped variant under a seat sine.

use std::f64::consts::TAU;

use humanvib::Model;
use humanvib::response::{Axis, Excitation, Sine};
use humanvib::simulate::{Initial, SimulateOptions, SupportInput, SupportMotion, simulate};
use humanvib_core::equilibrium::{SettleOptions, settle};
use humanvib_models::thesis::{SeatedPendulumBackrestDamped, Thesis11Dof, Thesis11DofParams};
use nalgebra::{DMatrix, DVector};

/// The written potential's static equilibrium, found by Newton's method from the operating
/// point (a second method: the operating point should already be it).
fn equilibrium() -> Vec<f64> {
    let info = Thesis11Dof.info();
    settle(
        &Thesis11DofParams::default(),
        &info.operating_point,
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
        initial.push(Initial::value(&info.coordinates[i], eq[i]));
        initial.push(Initial::rate(&info.coordinates[i], w * q_amp[i]));
    }
    let options = SimulateOptions {
        initial,
        output_step: Some(1e-3),
        ..SimulateOptions::new(0.25)
    };
    let input = SupportInput {
        excitation: Excitation::new(["seat"], Axis::Z),
        motion: SupportMotion::Sine(Sine::hz(f).amplitude(amplitude)),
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
        // Measured: 2.4e-8 (head_z) to 9.7e-8 (pelvis_z) of the amplitude.
        assert!(
            worst <= 3e-7 * scale,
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
    // The written potential's equilibrium is up to 0.85 mm below the declared
    // configuration (the next test); the run starts there and nothing moves.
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

/// docs/validation.md's "up to 0.85 mm below its declared configuration": the written
/// potential's equilibrium (Newton's method from the declared configuration) lowers every
/// vertical coordinate, the legs most. They hang on k1v alone (k21 is horizontal), so
/// they sink by m1 g / k1v = 18.13 kg 9.81 m/s^2 / 209.86 kN/m = 0.8475 mm; the others
/// share their weight with stiffer springs and the backrest.
#[test]
fn thesis_11dof_sinks_by_up_to_0_85_mm_below_its_declared_configuration() {
    let info = Thesis11Dof.info();
    let p = Thesis11DofParams::default();
    let settled = settle(
        &p,
        &info.declared_point,
        info.support_vars(),
        SettleOptions::default(),
    )
    .expect("an equilibrium")
    .q;
    let sinks: Vec<(&str, f64)> = (info.coordinates.iter())
        .zip(info.declared_point.iter().zip(&settled))
        .filter(|(name, _)| name.starts_with('z'))
        .map(|(name, (declared, q))| (name.as_ref(), declared - q))
        .collect();
    assert_eq!(sinks.len(), 5, "{sinks:?}");
    let legs = p.m1 * 9.81 / p.k1v;
    assert!(
        (sinks[0].1 / legs - 1.0).abs() < 1e-9,
        "{sinks:?} vs {legs:e}"
    );
    assert!(
        sinks[1..].iter().all(|(_, s)| *s > 0.0 && *s < legs),
        "{sinks:?}"
    );
    assert_eq!(format!("{:.2} mm", 1e3 * legs), "0.85 mm");
}

/// `seated-pendulum-backrest-damped` (thesis-11dof with a damper beside every spring) on a
/// seat moving at 2 m/s^2, 5 Hz for 2 s: the seat's work and the dampers' dissipation are
/// joules, and `T + V - W + E_d` stays at its start value to 1.2e-11 of them (measured 5.5e-12
/// at the default rtol 1e-10).
#[test]
fn the_damped_11dof_model_under_a_seat_sine_keeps_its_energy_balance() {
    let input = SupportInput {
        excitation: Excitation::new(["seat"], Axis::Z),
        motion: SupportMotion::Sine(Sine::hz(5.0).amplitude(2.0)),
    };
    let run = simulate(
        &SeatedPendulumBackrestDamped,
        &input,
        &SimulateOptions::new(2.0),
    )
    .unwrap();
    let last = run.time.len() - 1;
    let work = run.work_in.iter().map(|w| w.abs()).fold(0.0, f64::max);
    assert!(
        work > 1.0 && run.dissipated[last] > 1.0,
        "{work} {}",
        run.dissipated[last]
    );
    let balance: Vec<f64> = (0..=last)
        .map(|k| run.energy[k] - run.work_in[k] + run.dissipated[k])
        .collect();
    let drift = balance
        .iter()
        .map(|b| (b - balance[0]).abs())
        .fold(0.0, f64::max);
    let scale = work.max(run.dissipated[last]);
    assert!(drift < 1.2e-11 * scale, "{drift} of {scale}");
}
