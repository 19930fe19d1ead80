//! Tests of the Newmark time responses and the record reader of `humanvib::response`.
//!
//! Steady-state amplitudes are checked against closed forms (one mass on a base) and
//! against the frequency response (a second method); the record reader against the text
//! it was given.

use std::f64::consts::TAU;
use std::sync::Arc;

use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity, Record,
    RecordError, ResponseError, Signal, Sine, TimeInput, TimeOptions,
};
use humanvib::{LinearSystem, Matrices};
use nalgebra::{Complex, DMatrix};

mod common;
use common::{CHAIN2, ONE_DOF};

fn m(r: usize, c: usize, rows: &[f64]) -> DMatrix<f64> {
    DMatrix::from_row_slice(r, c, rows)
}

/// `m q'' + c (q' - u') + k (q - u) = 0`: support columns base.x, base.z.
fn one_dof(mass: f64, k: f64, cv: f64) -> LinearSystem {
    LinearSystem {
        info: Arc::new(ONE_DOF),
        matrices: Matrices {
            mass: m(1, 1, &[mass]),
            stiffness: m(1, 1, &[k]),
            damping: m(1, 1, &[cv]),
            support_mass: m(1, 2, &[0.0, 0.0]),
            support_stiffness: m(1, 2, &[0.0, -k]),
            support_damping: m(1, 2, &[0.0, -cv]),
            support_mass_uu: DMatrix::zeros(2, 2),
            support_stiffness_uu: m(2, 2, &[0.0, 0.0, 0.0, k]),
            support_damping_uu: m(2, 2, &[0.0, 0.0, 0.0, cv]),
            output_coordinates: m(1, 1, &[1.0]),
            output_supports: m(1, 2, &[0.0, 0.0]),
        },
    }
}

/// base - k1, c1 - m1 - k2, c2 - m2, written out from V = ½ k1 (z1 - u)² + ½ k2 (z2 - z1)².
fn chain2() -> LinearSystem {
    let (m1, m2, k1, k2, c1, c2) = (8.0, 3.0, 6.0e4, 2.0e4, 300.0, 80.0);
    LinearSystem {
        info: Arc::new(CHAIN2),
        matrices: Matrices {
            mass: m(2, 2, &[m1, 0.0, 0.0, m2]),
            stiffness: m(2, 2, &[k1 + k2, -k2, -k2, k2]),
            damping: m(2, 2, &[c1 + c2, -c2, -c2, c2]),
            support_mass: DMatrix::zeros(2, 2),
            support_stiffness: m(2, 2, &[0.0, -k1, 0.0, 0.0]),
            support_damping: m(2, 2, &[0.0, -c1, 0.0, 0.0]),
            support_mass_uu: DMatrix::zeros(2, 2),
            support_stiffness_uu: m(2, 2, &[0.0, 0.0, 0.0, k1]),
            support_damping_uu: m(2, 2, &[0.0, 0.0, 0.0, c1]),
            output_coordinates: m(2, 2, &[1.0, 0.0, 0.0, 1.0]),
            output_supports: DMatrix::zeros(2, 2),
        },
    }
}

fn base_z() -> Excitation {
    Excitation::new(["base"], Axis::Z)
}

fn support_sine(f: f64, a: f64) -> TimeInput {
    TimeInput::Support {
        excitation: base_z(),
        acceleration: Signal::Sine(Sine::hz(f).amplitude(a)),
    }
}

/// Options for `periods` whole periods of `f` after `settle` seconds, 200 steps a period.
fn options(f: f64, settle: f64, periods: f64) -> TimeOptions {
    TimeOptions {
        duration: settle + periods / f,
        time_step: Some(1.0 / (200.0 * f)),
        settle,
    }
}

#[test]
fn one_dof_steady_sine_matches_the_closed_form_at_resonance() {
    let (mass, k, zeta): (f64, f64, f64) = (10.0, 4000.0, 0.1);
    let cv = 2.0 * zeta * (k * mass).sqrt();
    let damped = DampedSystem::new(&one_dof(mass, k, cv), Damping::Model).unwrap();
    let f_n = (k / mass).sqrt() / TAU;
    // The transient decays as exp(-ζ ω_n t) = exp(-2 t): 1e-9 after 10 s.
    for (r, amplitude) in [(1.0, 0.8), (0.5, 1.0), (2.5, 2.0)] {
        let f = r * f_n;
        let out = damped
            .time_response(
                &support_sine(f, amplitude),
                &["mass_z".into()],
                &options(f, 10.0, 10.0),
            )
            .unwrap();
        let expected = ((1.0 + (2.0 * zeta * r).powi(2))
            / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)))
        .sqrt();
        let h = &out.outputs[0];
        let measured = h.rms_acceleration * 2f64.sqrt() / amplitude;
        assert!(
            (measured - expected).abs() < 5e-3 * expected,
            "r = {r}: {measured} vs {expected}"
        );
        // Displacements: the same ratio, over ω².
        let w = TAU * f;
        let displacement = h.rms_displacement * 2f64.sqrt() * w * w / amplitude;
        assert!((displacement - expected).abs() < 5e-3 * expected);
        // The window starts at the first step after `settle`, a fraction of a step off a
        // whole number of periods: about dt / T_window = 1/2000 of r.m.s. error.
        let rms_in = amplitude / 2f64.sqrt();
        assert!((out.rms_input - rms_in).abs() < 1e-3 * rms_in);
    }
}

/// The frequency response at `f` by the direct method.
fn frf(damped: &DampedSystem, input: &Input, q: Quantity, f: f64) -> Complex<f64> {
    let grid = FrequencyGrid::from_frequencies(vec![f]).unwrap();
    damped
        .frequency_response(input, &q, &grid, Method::Direct)
        .unwrap()
        .values[0]
}

#[test]
fn chain_steady_sine_matches_the_frequency_response_sample_by_sample() {
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    let input = Input::Support(base_z());
    for f in [4.0, 11.0, 17.0, 40.0] {
        let a = 1.5;
        let t = frf(
            &damped,
            &input,
            Quantity::Transmissibility {
                output: "m2_z".into(),
            },
            f,
        );
        let out = damped
            .time_response(
                &support_sine(f, a),
                &["m1_z".into(), "m2_z".into()],
                &options(f, 4.0, 8.0),
            )
            .unwrap();
        let h = &out.outputs[1];
        assert_eq!(h.name, "m2_z");
        // y'' = Im(T A e^{iωt}) = A |T| sin(ωt + arg T) once the transient has gone.
        let w = TAU * f;
        let amplitude = a * t.norm();
        for (k, &time) in out.time.iter().enumerate() {
            if time < out.settle {
                continue;
            }
            let expected = amplitude * (w * time + t.arg()).sin();
            assert!(
                (h.acceleration[k] - expected).abs() < 5e-3 * amplitude,
                "{f} Hz at {time} s: {} vs {expected}",
                h.acceleration[k]
            );
        }
        let measured = h.rms_acceleration * 2f64.sqrt();
        assert!((measured - amplitude).abs() < 5e-3 * amplitude, "{f} Hz");
    }
}

#[test]
fn rayleigh_damped_chain_matches_under_modal_and_direct_frequency_responses() {
    let damped = DampedSystem::new(
        &chain2(),
        Damping::Rayleigh {
            alpha: 3.0,
            beta: 1e-3,
        },
    )
    .unwrap();
    let f = 9.0;
    let t = frf(
        &damped,
        &Input::Support(base_z()),
        Quantity::Transmissibility {
            output: "m1_z".into(),
        },
        f,
    );
    let out = damped
        .time_response(
            &support_sine(f, 1.0),
            &["m1_z".into()],
            &options(f, 5.0, 9.0),
        )
        .unwrap();
    let measured = out.outputs[0].rms_acceleration * 2f64.sqrt();
    assert!((measured - t.norm()).abs() < 5e-3 * t.norm());
}

#[test]
fn a_sum_of_sines_superposes() {
    let damped = DampedSystem::new(&chain2(), Damping::Modal(0.15)).unwrap();
    let (f1, f2) = (5.0, 15.0);
    let sines = vec![
        Sine::hz(f1).amplitude(1.0),
        Sine {
            frequency_hz: f2,
            amplitude: 0.5,
            phase_deg: 30.0,
        },
    ];
    let input = TimeInput::Support {
        excitation: base_z(),
        acceleration: Signal::Sines(sines),
    };
    // 3 s hold whole periods of both sines (15 and 45).
    let options = TimeOptions {
        duration: 6.0,
        time_step: Some(1.0 / 3000.0),
        settle: 3.0,
    };
    let out = damped
        .time_response(&input, &["m2_z".into()], &options)
        .unwrap();
    let q = || Quantity::Transmissibility {
        output: "m2_z".into(),
    };
    let t1 = frf(&damped, &Input::Support(base_z()), q(), f1);
    let t2 = frf(&damped, &Input::Support(base_z()), q(), f2);
    // Two sines of different frequencies over whole periods: mean squares add.
    let expected = ((t1.norm().powi(2) + (0.5 * t2.norm()).powi(2)) / 2.0).sqrt();
    let measured = out.outputs[0].rms_acceleration;
    assert!((measured - expected).abs() < 5e-3 * expected);
}

#[test]
fn a_record_of_the_sine_gives_the_same_steady_accelerations() {
    // From rest, the integrated support velocity carries a constant A/ω on top of the sine's:
    // a rigid drift that no damper resists, so the accelerations settle to the same.
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    let (f, a): (f64, f64) = (11.0, 1.0);
    let dt = 1.0 / (200.0 * f);
    let duration = 4.0 + 8.0 / f;
    let n = (duration / dt).round() as usize;
    let time: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
    let values: Vec<f64> = time.iter().map(|t| a * (TAU * f * t).sin()).collect();
    let record = Record::new(time, values).unwrap();
    let options = TimeOptions {
        duration,
        time_step: None,
        settle: 4.0,
    };
    let from_record = damped
        .time_response(
            &TimeInput::Support {
                excitation: base_z(),
                acceleration: Signal::Record(record),
            },
            &["m2_z".into()],
            &options,
        )
        .unwrap();
    let from_sine = damped
        .time_response(
            &support_sine(f, a),
            &["m2_z".into()],
            &TimeOptions {
                time_step: Some(dt),
                ..options
            },
        )
        .unwrap();
    // The automatic step is the record's (finer than 1/20 of the shortest period).
    assert!(
        (from_record.time_step - dt).abs() < 1e-12,
        "{} vs {dt}",
        from_record.time_step
    );
    let (r, s) = (&from_record.outputs[0], &from_sine.outputs[0]);
    assert_eq!(r.acceleration.len(), s.acceleration.len());
    let amplitude = s.rms_acceleration * 2f64.sqrt();
    for k in 0..r.acceleration.len() {
        if from_record.time[k] >= 4.0 {
            assert!((r.acceleration[k] - s.acceleration[k]).abs() < 5e-3 * amplitude);
        }
    }
    // The displacement drifts by A/ω per second with the record, not with the sine.
    let last = r.displacement.len() - 1;
    let drift = r.displacement[last] - r.displacement[last - 200];
    let period = 200.0 * dt;
    assert!((drift / period - a / (TAU * f)).abs() < 1e-3 * a / (TAU * f));
}

#[test]
fn a_force_sine_matches_the_receptance() {
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    let f = 12.0;
    let force = 100.0;
    let input = TimeInput::Force {
        coordinate: "z2".into(),
        force: Signal::Sine(Sine::hz(f).amplitude(force)),
    };
    let out = damped
        .time_response(&input, &["m1_z".into()], &options(f, 4.0, 10.0))
        .unwrap();
    let r = frf(
        &damped,
        &Input::Force {
            coordinate: "z2".into(),
        },
        Quantity::Receptance {
            output: "m1_z".into(),
        },
        f,
    );
    let measured = out.outputs[0].rms_displacement * 2f64.sqrt();
    assert!((measured - force * r.norm()).abs() < 5e-3 * force * r.norm());
}

#[test]
fn the_body_starts_quasi_statically_with_the_support() {
    // A sine's support starts with velocity -A/ω; the body starts with it (S = 1), so at
    // t = 0 the mass's acceleration is the support's, 0, not a jolt.
    let damped = DampedSystem::new(&one_dof(10.0, 4000.0, 40.0), Damping::Model).unwrap();
    let out = damped
        .time_response(
            &support_sine(2.0, 1.0),
            &["mass_z".into()],
            &options(2.0, 1.0, 1.0),
        )
        .unwrap();
    assert_eq!(out.time[0], 0.0);
    assert!(out.outputs[0].acceleration[0].abs() < 1e-12);
    assert!((out.time.last().unwrap() - 1.5).abs() < 1e-12);
}

#[test]
fn time_settings_are_validated() {
    let damped = DampedSystem::new(&chain2(), Damping::Model).unwrap();
    let sine = support_sine(5.0, 1.0);
    let out = ["m1_z".into()];
    let run = |input: &TimeInput, o: &[humanvib::response::Selector], opt: TimeOptions| {
        damped.time_response(input, o, &opt).unwrap_err()
    };
    let base = TimeOptions::new(1.0);
    for (opt, parameter) in [
        (TimeOptions::new(0.0), "duration"),
        (TimeOptions::new(f64::NAN), "duration"),
        (
            TimeOptions {
                settle: 1.0,
                ..base
            },
            "settle",
        ),
        (
            TimeOptions {
                settle: -1.0,
                ..base
            },
            "settle",
        ),
        (
            TimeOptions {
                time_step: Some(0.0),
                ..base
            },
            "time_step",
        ),
    ] {
        match run(&sine, &out, opt) {
            ResponseError::InvalidTime { parameter: p, .. } => assert_eq!(p, parameter),
            other => panic!("{other:?}"),
        }
    }
    let e = run(
        &sine,
        &out,
        TimeOptions {
            time_step: Some(1e-9),
            ..TimeOptions::new(100.0)
        },
    );
    assert!(matches!(e, ResponseError::TooManySteps { .. }), "{e:?}");
    let e = run(&sine, &[], base);
    assert!(matches!(e, ResponseError::NoOutputSelected { .. }));
    let e = run(&sine, &["head_z".into()], base);
    assert!(e.to_string().contains("no output `head_z`"), "{e}");
    let e = run(&support_sine(0.0, 1.0), &out, base);
    assert!(e.to_string().contains("sine[0].frequency_hz"), "{e}");
    let e = run(&support_sine(2.0, f64::INFINITY), &out, base);
    assert!(e.to_string().contains("sine[0].amplitude"), "{e}");
    let empty = TimeInput::Support {
        excitation: base_z(),
        acceleration: Signal::Sines(vec![]),
    };
    assert!(matches!(
        run(&empty, &out, base),
        ResponseError::InvalidTime { .. }
    ));
    let unknown = TimeInput::Support {
        excitation: Excitation::new(["seat"], Axis::Z),
        acceleration: Signal::Sine(Sine::hz(1.0).amplitude(1.0)),
    };
    assert!(
        run(&unknown, &out, base)
            .to_string()
            .contains("no support `seat`")
    );
}

#[test]
fn csv_records_tolerate_headers_comments_and_separators() {
    let text = "\u{feff}# seat acceleration\ntime (s); acceleration (m/s^2)\n\n0; 0\n0.01;0.5\n# a comment\n0.02 ; -0.25\n";
    let r = text.parse::<Record>().unwrap();
    assert_eq!(r.time(), &[0.0, 0.01, 0.02]);
    assert_eq!(r.values(), &[0.0, 0.5, -0.25]);
    for text in [
        "0,1\n1,2\n",
        "t,a\n0,1\n1,2,\n",
        "0\t1\n1\t2\n",
        "0 1\n1   2\n",
    ] {
        let r = text.parse::<Record>().unwrap();
        assert_eq!(r.values(), &[1.0, 2.0], "{text:?}");
    }
    assert!((r.min_time_step() - 0.01).abs() < 1e-15);
    assert!((r.value_at(0.015) - 0.125).abs() < 1e-15);
    assert_eq!(r.value_at(-1.0), 0.0);
    assert_eq!(r.value_at(0.02), -0.25);
}

#[test]
fn csv_errors_name_the_line() {
    let refused = |text: &str| text.parse::<Record>().unwrap_err();
    let e = refused("t,a\n0,0\n0.1,x\n");
    assert!(
        matches!(&e, RecordError::NotANumber { line: 3, field: "value", text } if text == "x"),
        "{e:?}"
    );
    assert_eq!(e.to_string(), "line 3: the value `x` is not a number");
    let e = refused("0,0\n0.1,1,2\n");
    assert!(
        matches!(&e, RecordError::Columns { line: 2, found: 3, content } if content == "0.1,1,2"),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "line 2: expected 2 columns (time, value), found 3: `0.1,1,2`"
    );
    let e = refused("t,a\n0,0\n0.2,1\n0.1,2\n");
    assert!(
        matches!(e, RecordError::NotIncreasing { line: 4, time, previous }
            if time == 0.1 && previous == 0.2),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "line 4: time 0.1 s does not exceed the previous time 0.2 s; times must be strictly \
         increasing"
    );
    let e = refused("0,0\n0.1,0\n0.1,1\n");
    assert!(
        matches!(e, RecordError::NotIncreasing { line: 3, .. }),
        "{e:?}"
    );
    let e = refused("0,0\nNaN,1\n");
    assert!(
        matches!(&e, RecordError::NotFinite { line: 2, field: "time", text } if text == "NaN"),
        "{e:?}"
    );
    assert_eq!(e.to_string(), "line 2: the time `NaN` is not finite");
    let e = refused("t,a\nunits,here\n0,1\n");
    assert!(
        matches!(&e, RecordError::NotANumber { line: 2, field: "time", text } if text == "units"),
        "{e:?}"
    );
    assert!(matches!(
        "t,a\n0,1\n".parse::<Record>(),
        Err(RecordError::TooFewSamples { found: 1 })
    ));
    let e = Record::from_path("/nonexistent/record.csv").unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cannot read record `/nonexistent/record.csv`")
    );
    // The system's error is kept as the source, with its kind.
    let io = std::error::Error::source(&e)
        .and_then(|s| s.downcast_ref::<std::io::Error>())
        .expect("an io::Error as the source");
    assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
    assert!(matches!(
        Record::new(vec![0.0, 1.0], vec![0.0]),
        Err(RecordError::LengthMismatch { .. })
    ));
    assert!(matches!(
        Record::new(vec![0.0, 0.0], vec![0.0, 1.0]),
        Err(RecordError::SampleNotIncreasing { index: 1, .. })
    ));
}

/// `x'' + 2 ζ ω x' + ω² x = f sin(Ω t)` from rest, in closed form: the steady sine
/// `X sin(Ω t - φ)` plus the free decay that cancels its initial displacement and velocity.
fn forced_from_rest(omega: f64, zeta: f64, f: f64, big_omega: f64, t: f64) -> f64 {
    let (re, im) = (
        omega * omega - big_omega * big_omega,
        2.0 * zeta * omega * big_omega,
    );
    let x = f / re.hypot(im);
    let phi = im.atan2(re);
    let omega_d = omega * (1.0 - zeta * zeta).sqrt();
    let a = x * phi.sin();
    let b = (zeta * omega * a - x * big_omega * phi.cos()) / omega_d;
    x * (big_omega * t - phi).sin()
        + (-zeta * omega * t).exp() * (a * (omega_d * t).cos() + b * (omega_d * t).sin())
}

/// The largest error of the time response's displacements against `exact`, on the
/// samples of the coarsest step (every `stride`-th sample).
fn max_error(
    damped: &DampedSystem,
    input: &TimeInput,
    output: &str,
    duration: f64,
    dt: f64,
    stride: usize,
    exact: &dyn Fn(f64) -> f64,
) -> f64 {
    let options = TimeOptions {
        duration,
        time_step: Some(dt),
        settle: 0.0,
    };
    let out = damped
        .time_response(input, &[output.into()], &options)
        .unwrap();
    assert!((out.time_step - dt).abs() < 1e-15 * dt);
    out.time
        .iter()
        .zip(&out.outputs[0].displacement)
        .step_by(stride)
        .map(|(&t, &x)| (x - exact(t)).abs())
        .fold(0.0, f64::max)
}

/// The observed orders `log2(e(dt) / e(dt/2))` from four halvings of the step.
fn observed_orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect()
}

#[test]
fn newmark_is_second_order_on_a_forced_oscillator() {
    // Average-acceleration Newmark is the trapezoidal rule: its global error is
    // O(dt²), so halving the step divides the error by 4. A force sine on the
    // 1-DOF oscillator (ω_n = 20 rad/s, ζ = 0.1) from rest, over 2 s, with ω dt from
    // 0.08 down to 0.01: far from round-off, deep in the asymptotic range.
    let (mass, k, zeta): (f64, f64, f64) = (10.0, 4000.0, 0.1);
    let omega = (k / mass).sqrt();
    let damped = DampedSystem::new(
        &one_dof(mass, k, 2.0 * zeta * (k * mass).sqrt()),
        Damping::Model,
    )
    .unwrap();
    let (f, force) = (2.0, 100.0);
    let input = TimeInput::Force {
        coordinate: "z".into(),
        force: Signal::Sine(Sine::hz(f).amplitude(force)),
    };
    let exact = |t: f64| forced_from_rest(omega, zeta, force / mass, TAU * f, t);
    let errors: Vec<f64> = (0..4)
        .map(|h| {
            let dt = 4e-3 / f64::from(1 << h);
            max_error(&damped, &input, "mass_z", 2.0, dt, 1 << h, &exact)
        })
        .collect();
    // Against the right closed form the error is a small part of the response (whose
    // static part is F / k).
    assert!(errors[0] < 1e-2 * force / k, "{errors:?}");
    for p in observed_orders(&errors) {
        assert!((p - 2.0).abs() < 0.1, "order {p}: errors {errors:?}");
    }
}

#[test]
fn newmark_is_second_order_on_a_two_dof_chain() {
    // The chain m1 = 8, m2 = 3, k1 = 6e4, k2 = 2e4 with modal damping 5 %, forced at z2.
    // Its modes by hand: (K - λ M) φ = 0 gives m1 m2 λ² - ((k1 + k2) m2 + k2 m1) λ
    // + k1 k2 = 0 and φ ∝ (k2, k1 + k2 - λ m1); each mode is a forced oscillator.
    let (m1, m2, k1, k2, zeta): (f64, f64, f64, f64, f64) = (8.0, 3.0, 6.0e4, 2.0e4, 0.05);
    let damped = DampedSystem::new(&chain2(), Damping::Modal(zeta)).unwrap();
    let (qa, qb, qc) = (m1 * m2, -((k1 + k2) * m2 + k2 * m1), k1 * k2);
    let root = (qb * qb - 4.0 * qa * qc).sqrt();
    let modes: Vec<(f64, [f64; 2])> = [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)]
        .into_iter()
        .map(|lambda: f64| {
            let shape = [k2, k1 + k2 - lambda * m1];
            let norm = (m1 * shape[0] * shape[0] + m2 * shape[1] * shape[1]).sqrt();
            (lambda.sqrt(), [shape[0] / norm, shape[1] / norm])
        })
        .collect();
    let (f, force) = (12.0, 100.0);
    let input = TimeInput::Force {
        coordinate: "z2".into(),
        force: Signal::Sine(Sine::hz(f).amplitude(force)),
    };
    let exact = |t: f64| {
        modes
            .iter()
            .map(|(w, phi)| phi[0] * forced_from_rest(*w, zeta, phi[1] * force, TAU * f, t))
            .sum::<f64>()
    };
    // The upper mode is at 113 rad/s: ω dt from 0.06 down to 0.007.
    let errors: Vec<f64> = (0..4)
        .map(|h| {
            let dt = 5e-4 / f64::from(1 << h);
            max_error(&damped, &input, "m1_z", 1.0, dt, 1 << h, &exact)
        })
        .collect();
    for p in observed_orders(&errors) {
        assert!((p - 2.0).abs() < 0.1, "order {p}: errors {errors:?}");
    }
}

/// A record without a time step is integrated at its own interval, even one coarser than
/// 1/20 of the shortest natural period (chain2's upper mode is 18 Hz: 2.8 ms); a time step
/// given is refused, not clamped, when it exceeds the duration, the record's interval, 1/10
/// of the fastest sine's period, or leaves no step after `settle`.
#[test]
fn a_record_keeps_its_interval_and_a_coarse_step_is_refused() {
    let damped = DampedSystem::new(&chain2(), Damping::Modal(0.1)).unwrap();
    let dt = 0.004;
    let time: Vec<f64> = (0..=250).map(|k| k as f64 * dt).collect();
    let values: Vec<f64> = time.iter().map(|t| (TAU * 5.0 * t).sin()).collect();
    let record = TimeInput::Support {
        excitation: base_z(),
        acceleration: Signal::Record(Record::new(time, values).unwrap()),
    };
    let run = |input: &TimeInput, options: TimeOptions| {
        damped.time_response(input, &["m2_z".into()], &options)
    };
    let out = run(&record, TimeOptions::new(1.0)).unwrap();
    assert!((out.time_step - dt).abs() < 1e-15, "{}", out.time_step);
    let coarse = |input: &TimeInput, time_step: f64, settle: f64| {
        let options = TimeOptions {
            duration: 1.0,
            time_step: Some(time_step),
            settle,
        };
        match run(input, options) {
            Err(ResponseError::TimeStepTooCoarse {
                time_step, limit, ..
            }) => (time_step, limit),
            other => panic!("{other:?}"),
        }
    };
    assert_eq!(coarse(&record, 2.0, 0.0), (2.0, 1.0));
    let (given, limit) = coarse(&record, 0.005, 0.0);
    assert_eq!(given, 0.005);
    assert!((limit - dt).abs() < 1e-15);
    assert_eq!(coarse(&record, 0.004, 0.999), (0.004, 1.0 - 0.999));
    assert_eq!(
        coarse(&support_sine(10.0, 1.0), 0.0101, 0.0),
        (0.0101, 0.01)
    );
    assert!(
        run(
            &record,
            TimeOptions {
                time_step: Some(0.004),
                ..TimeOptions::new(1.0)
            }
        )
        .is_ok()
    );
}
