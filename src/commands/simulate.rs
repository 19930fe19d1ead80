//! `humanvib simulate NAME [--input SUPPORTS (--sine AMP,FREQ | --record FILE | --pulse
//! AMP,DURATION)] --duration T [--initial COORD=VALUE,...]`: the nonlinear equations of
//! motion integrated in time.

use std::io::Write;

use humanvib::Model;
use humanvib::response::{Axis, Excitation, Record, RecordError};
use humanvib::simulate::{SimulateOptions, Simulation, SupportInput, SupportMotion, simulate};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};

use crate::args::SimulateArgs;
use crate::error::CliError;
use crate::lookup::lookup;
use crate::options::Options;
use crate::output::{write_csv, write_json};
use crate::text::count;
use crate::values::sine_words;

/// Named series in the model's order, as a JSON object `name -> [values]`.
struct Named<'a, T: Serialize> {
    names: &'a [&'static str],
    values: &'a [T],
}

impl<T: Serialize> Serialize for Named<'_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.names.len()))?;
        for (name, v) in self.names.iter().zip(self.values) {
            map.serialize_entry(name, v)?;
        }
        map.end()
    }
}

/// The signal, in the JSON.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum SignalJson {
    Still,
    Sine {
        amplitude_m_s2: f64,
        frequency_hz: f64,
        phase_deg: f64,
    },
    Record {
        path: String,
        samples: usize,
    },
    Pulse {
        amplitude_m_s2: f64,
        duration_s: f64,
    },
}

/// Steps and evaluations, in the JSON.
#[derive(Debug, Serialize)]
struct StatsJson {
    accepted: usize,
    rejected: usize,
    evaluations: usize,
}

/// The JSON of `humanvib simulate --json`.
#[derive(Serialize)]
struct SimulateJson<'a> {
    model: &'static str,
    time_s: &'a [f64],
    outputs: Named<'a, Vec<f64>>,
    coordinates: Named<'a, Vec<f64>>,
    energy_j: &'a [f64],
    work_in_j: &'a [f64],
    dissipated_j: &'a [f64],
    coordinate_units: Named<'a, &'static str>,
    rates: Named<'a, Vec<f64>>,
    input: &'a [String],
    axis: &'static str,
    signal: SignalJson,
    support_displacement_m: &'a [f64],
    support_acceleration_m_s2: &'a [f64],
    duration_s: f64,
    method: &'static str,
    rtol: f64,
    atol: f64,
    stats: StatsJson,
}

/// The support motion the arguments give, and its JSON.
fn support_motion(args: &SimulateArgs) -> Result<(SupportMotion, SignalJson), CliError> {
    if let Some(sine) = args.sine {
        let json = SignalJson::Sine {
            amplitude_m_s2: sine.amplitude,
            frequency_hz: sine.frequency_hz,
            phase_deg: sine.phase_deg,
        };
        return Ok((SupportMotion::Sine(sine), json));
    }
    if let Some(pulse) = args.pulse {
        let json = SignalJson::Pulse {
            amplitude_m_s2: pulse.amplitude,
            duration_s: pulse.duration,
        };
        return Ok((SupportMotion::Pulse(pulse), json));
    }
    if let Some(path) = &args.record {
        let record = Record::from_csv_path(path).map_err(|e| match e {
            RecordError::Io { .. } => CliError::Record(e),
            e => CliError::Invalid {
                path: path.clone(),
                message: e.to_string(),
            },
        })?;
        let json = SignalJson::Record {
            path: path.display().to_string(),
            samples: record.len(),
        };
        return Ok((SupportMotion::Record(record), json));
    }
    Ok((SupportMotion::Still, SignalJson::Still))
}

/// Simulates and prints the run.
pub fn run(args: &SimulateArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.name)?;
    let info = model.info();
    let (motion, signal) = support_motion(args)?;
    let axis = Axis::from(args.axis);
    let input = SupportInput {
        excitation: Excitation::new(&args.input, axis),
        motion,
    };
    let sim_options = SimulateOptions {
        output_step: args.output_step,
        rtol: args.rtol,
        atol: args.atol,
        method: args.method.into(),
        initial: args.initial.clone(),
        ..SimulateOptions::new(args.duration)
    };
    let run = simulate(model, &input, &sim_options).map_err(CliError::Simulate)?;
    let units: Vec<&'static str> = info.kinds.iter().map(|k| k.unit()).collect();
    let json = SimulateJson {
        model: info.name,
        time_s: &run.time,
        outputs: Named {
            names: info.outputs,
            values: &run.outputs,
        },
        coordinates: Named {
            names: info.coordinates,
            values: &run.coordinates,
        },
        energy_j: &run.energy,
        work_in_j: &run.work_in,
        dissipated_j: &run.dissipated,
        coordinate_units: Named {
            names: info.coordinates,
            values: &units,
        },
        rates: Named {
            names: info.coordinates,
            values: &run.rates,
        },
        input: &args.input,
        axis: axis.name(),
        signal,
        support_displacement_m: &run.support_displacement,
        support_acceleration_m_s2: &run.support_acceleration,
        duration_s: args.duration,
        method: sim_options.method.name(),
        rtol: args.rtol,
        atol: args.atol,
        stats: StatsJson {
            accepted: run.stats.accepted,
            rejected: run.stats.rejected,
            evaluations: run.stats.evaluations,
        },
    };
    if args.json {
        write_json(out, &json)
    } else if args.csv {
        write_simulation_csv(out, model, &run)
    } else {
        write_text(out, options, model, &run, &json)
    }
}

/// `time_s,coordinate.NAME...,rate.NAME...,output.NAME...,energy_j,work_in_j,dissipated_j`,
/// one line per time.
fn write_simulation_csv(
    out: &mut dyn Write,
    model: &dyn Model,
    run: &Simulation,
) -> Result<(), CliError> {
    let info = model.info();
    let mut header = vec!["time_s".to_string()];
    header.extend(info.coordinates.iter().map(|c| format!("coordinate.{c}")));
    header.extend(info.coordinates.iter().map(|c| format!("rate.{c}")));
    header.extend(info.outputs.iter().map(|o| format!("output.{o}")));
    header.extend(["energy_j", "work_in_j", "dissipated_j"].map(String::from));
    let mut columns: Vec<&[f64]> = vec![&run.time];
    columns.extend(run.coordinates.iter().map(Vec::as_slice));
    columns.extend(run.rates.iter().map(Vec::as_slice));
    columns.extend(run.outputs.iter().map(Vec::as_slice));
    columns.extend([&run.energy, &run.work_in, &run.dissipated].map(Vec::as_slice));
    write_csv(out, &header.join(","), &columns)
}

/// The signal in words.
fn describe(signal: &SignalJson) -> String {
    match signal {
        SignalJson::Still => "still".to_string(),
        SignalJson::Sine {
            amplitude_m_s2,
            frequency_hz,
            phase_deg,
        } => sine_words(*frequency_hz, *amplitude_m_s2, *phase_deg),
        SignalJson::Record { path, samples } => {
            format!("record {path} ({})", count(*samples, "sample", "samples"))
        }
        SignalJson::Pulse {
            amplitude_m_s2,
            duration_s,
        } => format!("half-sine pulse {amplitude_m_s2} m/s^2 for {duration_s} s"),
    }
}

/// The settings and the cost, then the coordinates and the energy balance as a table.
fn write_text(
    out: &mut dyn Write,
    options: &Options,
    model: &dyn Model,
    run: &Simulation,
    json: &SimulateJson,
) -> Result<(), CliError> {
    let info = model.info();
    let driven = if json.input.is_empty() {
        "released, supports still".to_string()
    } else {
        format!(
            "{} along {}: {}",
            json.input.join("+"),
            json.axis,
            describe(&json.signal)
        )
    };
    writeln!(
        out,
        "{}",
        options.bold(&format!("Simulation of {} ({driven})", info.name))
    )?;
    writeln!(
        out,
        "  {} s by {}, rtol {:e}, atol {:e}: {} ({} rejected), {}",
        json.duration_s,
        json.method,
        json.rtol,
        json.atol,
        count(run.stats.accepted, "step", "steps"),
        run.stats.rejected,
        count(run.stats.evaluations, "evaluation", "evaluations")
    )?;
    writeln!(out)?;
    let mut header = format!("{:>12}", "time_s");
    for (c, unit) in info.coordinates.iter().zip(json.coordinate_units.values) {
        header.push_str(&format!("  {:>16}", format!("{c} ({unit})")));
    }
    for key in ["energy_j", "work_in_j", "dissipated_j"] {
        header.push_str(&format!("  {key:>16}"));
    }
    writeln!(out, "{}", options.bold(&header))?;
    for k in 0..run.time.len() {
        let mut line = format!("{:>12.6}", run.time[k]);
        for series in &run.coordinates {
            line.push_str(&format!("  {:>16.9e}", series[k]));
        }
        for series in [&run.energy, &run.work_in, &run.dissipated] {
            line.push_str(&format!("  {:>16.9e}", series[k]));
        }
        writeln!(out, "{line}")?;
    }
    Ok(())
}
