//! The energy balance of `humanvib::simulate`: `T + V - W + E_d` (the supports' work `W` and
//! the dampers' dissipated energy `E_d`, both integrated along the run) stays at its start
//! value, for a damped pendulum released from 90 degrees on a still pivot, where the
//! dissipated energy when it has come to rest is the height it lost, `m g l` by hand, and on
//! a shaken pivot, where the supports' work enters through the joint (the bob's kinetic
//! energy depends on the pivot's velocity).

use std::f64::consts::FRAC_PI_2;

use humanvib::response::{Axis, Excitation, Sine};
use humanvib::simulate::{
    Initial, Integrator, SimulateOptions, Simulation, SupportInput, SupportMotion, simulate,
};

#[path = "common/pendulums.rs"]
mod pendulums;
use pendulums::DampedPendulum;

/// Released from 90 degrees (horizontal), for `duration` s.
fn from_90_degrees(duration: f64, method: Integrator) -> SimulateOptions {
    SimulateOptions {
        initial: vec![Initial::value("th", FRAC_PI_2)],
        output_step: Some(0.01),
        method,
        ..SimulateOptions::new(duration)
    }
}

/// The largest departure of `T + V - W + E_d` from its start value, J.
fn balance_drift(run: &Simulation) -> f64 {
    let balance: Vec<f64> = (0..run.time.len())
        .map(|k| run.energy[k] - run.work_in[k] + run.dissipated[k])
        .collect();
    balance
        .iter()
        .map(|b| (b - balance[0]).abs())
        .fold(0.0, f64::max)
}

/// Still pivot: no work, and after 30 s (the swing decays as about exp(-t)) the pendulum
/// hangs at rest, `m g l = 9.81 J` below where it started: all of it dissipated (measured:
/// to 1.1e-10 J; the balance to 7.1e-10 J, 7e-11 of m g l, at the default rtol 1e-10).
#[test]
fn a_damped_pendulum_released_at_90_degrees_dissipates_its_height() {
    let run = simulate(
        &DampedPendulum,
        &SupportInput::still(),
        &from_90_degrees(30.0, Integrator::DormandPrince),
    )
    .unwrap();
    let mgl = 9.81;
    assert!(run.work_in.iter().all(|w| *w == 0.0));
    assert!(run.energy[0].abs() < 1e-15 && run.dissipated[0] == 0.0);
    let last = run.time.len() - 1;
    assert!(
        (run.energy[last] + mgl).abs() < 1e-12,
        "{}",
        run.energy[last]
    );
    assert!(
        (run.dissipated[last] - mgl).abs() < 1e-9,
        "{}",
        run.dissipated[last]
    );
    assert!(
        run.dissipated.windows(2).all(|d| d[1] >= d[0]),
        "never negative power"
    );
    let drift = balance_drift(&run);
    assert!(drift < 2e-10 * mgl, "{drift}");
}

/// The pivot shaken sideways at 0.7 Hz, 3 m/s^2, the pendulum released from 90 degrees: the
/// pivot's work is several joules either way, and the balance holds to the integrator's
/// accuracy: 9.3e-11 of the energies moved by Dormand-Prince at rtol 1e-10 (measured), 3.6e-6
/// by the trapezoidal rule at rtol 1e-7.
#[test]
fn a_damped_pendulum_on_a_shaken_pivot_balances_the_pivots_work() {
    let input = SupportInput {
        excitation: Excitation::new(["pivot"], Axis::X),
        motion: SupportMotion::Sine(Sine::hz(0.7).amplitude(3.0)),
    };
    for (method, tolerance) in [
        (Integrator::DormandPrince, 2e-10),
        (Integrator::Trapezoid, 1e-5),
    ] {
        let options = SimulateOptions {
            rtol: if method == Integrator::Trapezoid {
                1e-7
            } else {
                1e-10
            },
            ..from_90_degrees(10.0, method)
        };
        let run = simulate(&DampedPendulum, &input, &options).unwrap();
        let work = run.work_in.iter().map(|w| w.abs()).fold(0.0, f64::max);
        assert!(work > 1.0, "{method:?}: {work}");
        let scale = work.max(run.dissipated[run.time.len() - 1]);
        let drift = balance_drift(&run);
        assert!(drift < tolerance * scale, "{method:?}: {drift} of {scale}");
    }
}

/// The same pendulum compiled at run time from its declaration's text (its energies
/// interpreted, not generated) reports the same work and dissipation on the shaken pivot.
#[test]
fn a_file_model_balances_as_its_generated_twin() {
    let file = humanvib::model_file::of_model(&DampedPendulum).unwrap();
    let input = SupportInput {
        excitation: Excitation::new(["pivot"], Axis::X),
        motion: SupportMotion::Sine(Sine::hz(0.7).amplitude(3.0)),
    };
    let options = from_90_degrees(2.0, Integrator::DormandPrince);
    let a = simulate(&file, &input, &options).unwrap();
    let b = simulate(&DampedPendulum, &input, &options).unwrap();
    assert_eq!(a.time, b.time);
    for k in 0..a.time.len() {
        assert!((a.work_in[k] - b.work_in[k]).abs() < 1e-11, "{k}");
        assert!((a.dissipated[k] - b.dissipated[k]).abs() < 1e-11, "{k}");
    }
    assert!(b.work_in.iter().any(|w| w.abs() > 0.5));
}
