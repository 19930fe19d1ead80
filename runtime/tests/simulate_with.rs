//! `humanvib::simulate::simulate_with`, the run as a sequence of states handed to an
//! observer: the states it hands over are `simulate`'s bit for bit (every series, both
//! methods, an even grid and given times), and an observer that breaks at an event ends the
//! integration there: no call after the break, and the steps of the part run.

use std::ops::ControlFlow;

use humanvib::response::{Axis, Excitation, Sine};
use humanvib::simulate::{
    Initial, Integrator, SimulateOptions, Simulation, Stats, SupportInput, SupportMotion, simulate,
    simulate_with,
};

#[path = "common/pendulums.rs"]
mod pendulums;
use pendulums::DampedPendulum;

/// The pivot shaken sideways at 0.7 Hz, 3 m/s^2.
fn shaken() -> SupportInput {
    SupportInput {
        excitation: Excitation::new(["pivot"], Axis::X),
        motion: SupportMotion::Sine(Sine::hz(0.7).amplitude(3.0)),
    }
}

/// Every series of `simulate_with`'s samples, collected as `simulate` does.
fn collected(input: &SupportInput, options: &SimulateOptions) -> Simulation {
    let mut run = simulate(&DampedPendulum, input, options).unwrap();
    for series in [
        &mut run.time,
        &mut run.support_displacement,
        &mut run.support_acceleration,
    ] {
        series.clear();
    }
    for series in [&mut run.energy, &mut run.work_in, &mut run.dissipated] {
        series.clear();
    }
    let every = run
        .coordinates
        .iter_mut()
        .chain(&mut run.rates)
        .chain(&mut run.outputs);
    every.for_each(Vec::clear);
    run.stats = simulate_with(&DampedPendulum, input, options, |t, sample| {
        run.time.push(t);
        run.coordinates[0].push(sample.coordinates()[0]);
        run.rates[0].push(sample.rates()[0]);
        for (series, y) in run.outputs.iter_mut().zip(sample.outputs().unwrap()) {
            series.push(y);
        }
        run.support_displacement.push(sample.support_displacement());
        run.support_acceleration.push(sample.support_acceleration());
        run.energy.push(sample.energy().unwrap());
        run.work_in.push(sample.work_in());
        run.dissipated.push(sample.dissipated());
        ControlFlow::Continue(())
    })
    .unwrap();
    run
}

/// The bits of every number of `run`, series by series.
fn bits(run: &Simulation) -> Vec<Vec<u64>> {
    let series = [
        &run.time,
        &run.support_displacement,
        &run.support_acceleration,
    ]
    .into_iter()
    .chain([&run.energy, &run.work_in, &run.dissipated])
    .chain(&run.coordinates)
    .chain(&run.rates)
    .chain(&run.outputs);
    series
        .map(|s| s.iter().map(|v| v.to_bits()).collect())
        .collect()
}

#[test]
fn the_observed_states_are_those_of_simulate_bit_for_bit() {
    let grids = [
        (None, Some(0.01)),
        (Some(vec![0.013, 0.5, 0.77, 1.9, 2.0]), None),
    ];
    for method in [Integrator::DormandPrince, Integrator::Trapezoid] {
        for (times, output_step) in grids.clone() {
            let options = SimulateOptions {
                initial: vec![Initial::value("th", 1.0), Initial::rate("th", -0.5)],
                times,
                output_step,
                method,
                rtol: 1e-8,
                ..SimulateOptions::new(2.0)
            };
            let whole = simulate(&DampedPendulum, &shaken(), &options).unwrap();
            let observed = collected(&shaken(), &options);
            assert!(whole.time.len() > 4, "{method:?}");
            // The shaken pivot does work and the damper takes some: every series is exercised.
            assert!(whole.work_in.iter().any(|w| w.abs() > 0.1), "{method:?}");
            assert!(whole.dissipated.last().unwrap() > &0.1, "{method:?}");
            assert_eq!(bits(&observed), bits(&whole), "{method:?}");
            assert_eq!(observed.stats, whole.stats, "{method:?}");
        }
    }
}

/// Released at 0.01 rad, the damped pendulum (`w = sqrt(g / l)`, damping ratio
/// `z = c / (2 m l^2 w)` = 0.32) first reaches the bottom where its linear motion
/// `exp(-z w t) cos(w_d t - asin z)` (`w_d = w sqrt(1 - z^2)`) does, at
/// `(pi/2 + asin z) / w_d` = 0.6387 s (the swing's nonlinearity moves it by less than
/// 1e-5 of that); the observer stops the run at the first reported time from there, and the
/// integration stops with it: not one call after the break, and the steps of a run that
/// ends there instead of at 20 s.
#[test]
fn an_observer_that_breaks_at_an_event_stops_the_integration_there() {
    for method in [Integrator::DormandPrince, Integrator::Trapezoid] {
        let options = SimulateOptions {
            initial: vec![Initial::value("th", 0.01)],
            output_step: Some(1e-3),
            method,
            ..SimulateOptions::new(20.0)
        };
        let still = SupportInput::still();
        let (mut calls, mut bottom) = (0, None);
        let stats = simulate_with(&DampedPendulum, &still, &options, |t, sample| {
            assert!(
                bottom.is_none(),
                "{method:?}: called at {t} s after the break"
            );
            calls += 1;
            if sample.coordinates()[0] <= 0.0 {
                bottom = Some(t);
                return ControlFlow::Break(());
            }
            ControlFlow::Continue(())
        })
        .unwrap();
        let bottom = bottom.expect("the bottom is reached");
        let w = 9.81f64.sqrt();
        let z = 2.0 / (2.0 * w);
        let expected = (std::f64::consts::FRAC_PI_2 + z.asin()) / (w * (1.0 - z * z).sqrt());
        let late = bottom - expected;
        assert!(late > -1e-5 && late < 1e-3 + 1e-5, "{method:?}: {bottom} s");
        assert_eq!(calls, (bottom / 1e-3).round() as usize + 1, "{method:?}");
        // The steps are those of a run that ends there (to one: the trapezoidal rule's
        // first step is a fraction of the duration).
        let options = SimulateOptions {
            duration: bottom,
            ..options
        };
        let upto = simulate_with(&DampedPendulum, &still, &options, |_, _| {
            ControlFlow::Continue(())
        })
        .unwrap();
        let steps = |s: Stats| s.accepted + s.rejected;
        assert!(
            steps(stats).abs_diff(steps(upto)) <= 1,
            "{method:?}: {stats:?} {upto:?}"
        );
        assert!(stats.evaluations.abs_diff(upto.evaluations) * 100 < upto.evaluations);
    }
}
