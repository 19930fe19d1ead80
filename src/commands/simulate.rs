//! `humanvib simulate NAME [--input SUPPORTS (--sine AMP,FREQ | --record FILE | --pulse
//! AMP,DURATION)] --duration T [--initial COORD=VALUE,...]`: the nonlinear equations of
//! motion integrated in time.

use std::borrow::Cow;
use std::io::Write;
use std::path::PathBuf;

use clap::{ArgGroup, Args, ValueEnum};
use humanvib::Model;
use humanvib::response::{Axis, Excitation, Record, RecordError, Sine};
use humanvib::simulate::{
    Initial, Integrator, Pulse, SimulateOptions, Simulation, SupportInput, SupportMotion, simulate,
};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};

use crate::cli::axis::AxisArg;
use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{ModelArg, SUPPORTS, known_models_help};
use crate::cli::values::{parse_finite, parse_sine_amplitude_first, sine_words};
use crate::error::CliError;
use crate::lookup::lookup;
use crate::options::Options;
use crate::output::{write_csv, write_json};
use crate::text::count;

/// Long help of `simulate --json`.
const JSON_LONG_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys:
  model        the model's name
  time_s       the reported times (an array)
  outputs      output name -> its values y(q, u) at each time (nonlinear, SI)
  coordinates  coordinate name -> its values at each time (absolute, SI)
  energy_j     the mechanical energy T + V at each time, J
  work_in_j    the work W the moving supports have done on the model
               since the start (the integral of their power), J
  dissipated_j the energy the dampers have dissipated since the start
               (the integral of 2 D), J; energy_j - work_in_j +
               dissipated_j stays at its start value
Extra keys: coordinate_units (name -> \"m\" or \"rad\"), rates (name -> the
coordinate's rate at each time), input (array), axis, signal (kind \"still\",
\"sine\" with frequency_hz, amplitude_m_s2, phase_deg, \"record\" with path, samples, or
\"pulse\" with amplitude_m_s2, duration_s),
support_displacement_m and support_acceleration_m_s2 (arrays), duration_s,
method, rtol, atol, stats (accepted, rejected, evaluations), events (each switching
of a spring with a gap or a contact, in time order: time_s, spring, and kind \"impact\"
or \"separation\"; empty for a model without such springs).";

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "Print one JSON object instead of the summary and table";

/// Options of `humanvib simulate`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("signal").args(["sine", "record", "pulse"]).requires("input")))]
#[command(mut_arg("json", json_help(JSON_HELP, Some(JSON_LONG_HELP))))]
#[command(after_help = known_models_help())]
pub struct SimulateArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// The moving supports, moving together (e.g. `seat`); required with a signal
    #[arg(long, value_name = SUPPORTS, value_delimiter = ',', requires = "signal")]
    pub input: Vec<String>,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// A sine support acceleration: amplitude in m/s^2 and frequency in Hz, optionally a
    /// phase in degrees (AMP,FREQ,PHASE); with units in either order (`1m/s^2,5Hz`,
    /// `5Hz,1m/s^2`, a phase `30deg` or `0.5rad`); the support moves as in `time`
    #[arg(long, value_name = "AMP,FREQ", allow_hyphen_values = true,
          value_parser = parse_sine_amplitude_first)]
    pub sine: Option<Sine>,
    /// A recorded support acceleration: a CSV file of two columns, time in s and
    /// acceleration in m/s^2 (as for `time`)
    #[arg(long, value_name = "FILE.csv")]
    pub record: Option<PathBuf>,
    /// A half-sine pulse of support acceleration: peak in m/s^2 and length in s
    #[arg(long, value_name = "AMP,DURATION", allow_hyphen_values = true,
          value_parser = parse_pulse)]
    pub pulse: Option<Pulse>,
    /// Simulated time, s
    #[arg(long, value_name = "T", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub duration: f64,
    /// Initial values: `COORD=VALUE` (SI: m or rad; `120deg` for degrees) or
    /// `COORD'=VALUE` for a rate; the others start at the equilibrium
    #[arg(long, value_name = "COORD=VALUE[,...]", value_delimiter = ',', value_parser = parse_initial)]
    pub initial: Vec<Initial>,
    /// Relative tolerance of each step
    #[arg(long, value_name = "R", default_value = "1e-10", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub rtol: f64,
    /// Absolute tolerance of each step, SI
    #[arg(long, value_name = "A", default_value = "1e-12", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub atol: f64,
    /// Spacing of the reported times, s [default: duration / 1000]
    #[arg(long, value_name = "S", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub output_step: Option<f64>,
    /// The integration method
    #[arg(long, value_enum, default_value = "dormand-prince")]
    pub method: MethodArg,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
    /// Print CSV with the header `time_s`, then `coordinate.NAME` and `rate.NAME` for each
    /// coordinate, `output.NAME` for each output, and `energy_j`, `work_in_j`,
    /// `dissipated_j`
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
}

/// Parses `--pulse AMP,DURATION`: peak acceleration (m/s^2) and length (s, > 0).
fn parse_pulse(text: &str) -> Result<Pulse, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 2 {
        return Err("expected AMP,DURATION (peak acceleration in m/s^2, length in s)".into());
    }
    let amplitude = parse_finite(parts[0])?;
    let duration = parse_finite(parts[1])?;
    if duration <= 0.0 {
        return Err(format!("the pulse's length must be > 0 s, not {duration}"));
    }
    Ok(Pulse {
        amplitude,
        duration,
    })
}

/// Parses one `--initial` entry: `COORD=VALUE` (the coordinate's value, SI) or
/// `COORD'=VALUE` (its rate, SI); a value may end in `deg` (degrees, or degrees per second
/// for a rate).
fn parse_initial(text: &str) -> Result<Initial, String> {
    let Some((name, value)) = text.split_once('=') else {
        return Err(format!("`{text}`: expected COORD=VALUE or COORD'=VALUE"));
    };
    let name = name.trim();
    let (name, rate) = match name.strip_suffix('\'') {
        Some(n) => (n.trim(), true),
        None => (name, false),
    };
    if name.is_empty() {
        return Err(format!("`{text}`: the coordinate's name is missing"));
    }
    let value = value.trim();
    let value = match value.strip_suffix("deg") {
        Some(v) => parse_finite(v)?.to_radians(),
        None => parse_finite(value)?,
    };
    Ok(Initial {
        coordinate: name.to_string(),
        rate,
        value,
    })
}

/// An integration method of `simulate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Dormand-Prince 5(4), explicit (the default)
    DormandPrince,
    /// The trapezoidal rule, implicit: for stiff models at moderate tolerances
    Trapezoid,
}

impl From<MethodArg> for Integrator {
    fn from(m: MethodArg) -> Integrator {
        match m {
            MethodArg::DormandPrince => Integrator::DormandPrince,
            MethodArg::Trapezoid => Integrator::Trapezoid,
        }
    }
}

/// Named series in the model's order, as a JSON object `name -> [values]`.
struct Named<'a, T: Serialize> {
    names: &'a [Cow<'static, str>],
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
    model: &'a str,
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
    events: Vec<EventJson>,
}

/// One switching of a spring, in `events`.
#[derive(Serialize)]
struct EventJson {
    time_s: f64,
    spring: String,
    kind: &'static str,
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
        let record = Record::from_path(path).map_err(|e| match e {
            RecordError::Read { .. } => CliError::Record(e),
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
    let model = lookup(&args.model.name)?;
    let model: &dyn humanvib::Model = &*model;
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
        model: &info.name,
        time_s: &run.time,
        outputs: Named {
            names: &info.outputs,
            values: &run.outputs,
        },
        coordinates: Named {
            names: &info.coordinates,
            values: &run.coordinates,
        },
        energy_j: &run.energy,
        work_in_j: &run.work_in,
        dissipated_j: &run.dissipated,
        coordinate_units: Named {
            names: &info.coordinates,
            values: &units,
        },
        rates: Named {
            names: &info.coordinates,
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
        events: run
            .events
            .iter()
            .map(|e| EventJson {
                time_s: e.time,
                spring: e.spring.clone(),
                kind: e.switch.name(),
            })
            .collect(),
    };
    if args.format.json {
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
    for e in &json.events {
        writeln!(out, "  {:>12.9} s  {} {}", e.time_s, e.kind, e.spring)?;
    }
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
