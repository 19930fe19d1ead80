//! `humanvib time NAME --input SUPPORTS --output OUTPUT (--sine F,A | --record FILE)`: time
//! responses, r.m.s. values and the ISO 2631-1 evaluation.

use std::io::Write;
use std::path::PathBuf;

use clap::{ArgGroup, Args};
use humanvib::iso2631::{Evaluation, Weighting, comfort_reactions, evaluate};
use humanvib::response::{DampedSystem, Excitation, Record, Signal, Sine, TimeInput, TimeOptions};
use serde::Serialize;

use crate::cli::axis::AxisArg;
use crate::cli::damping::{DampingArg, parse_damping};
use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{DrivenArgs, known_models_help};
use crate::cli::values::{parse_finite, parse_sine_frequency_first, parse_weighting, sine_words};
use crate::error::{CliError, response_error};
use crate::lookup::lookup;
use crate::options::Options;
use crate::output::{write_csv, write_json};
use crate::text::count;

/// Long help of `time --json`.
const JSON_LONG_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys: model, input (array), axis,
output, damping, signal (kind \"sine\" with frequency_hz, amplitude_m_s2, phase_deg: the
sine run, whatever order --sine was given in; or kind \"record\" with path, samples),
duration_s, time_step_s, settle_s, time_s, input_m_s2,
displacement_m, acceleration_m_s2 (arrays, one entry per time), rms (input_m_s2,
displacement_m, acceleration_m_s2: from settle_s on), and evaluation (null without
--weighting; else weighting, a_w_m_s2, mtvv_m_s2, vdv_m_s175, peak_m_s2, crest_factor,
comfort_reactions) of the output's acceleration from settle_s on.";

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "Print one JSON object instead of the summary and table";

/// Options of `humanvib time`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("signal").required(true).args(["sine", "record"])))]
#[command(mut_arg("json", json_help(JSON_HELP, Some(JSON_LONG_HELP))))]
#[command(after_help = known_models_help())]
pub struct TimeArgs {
    /// The model and the supports that move it
    #[command(flatten)]
    pub driven: DrivenArgs,
    /// The output (e.g. `head_z`)
    #[arg(long, value_name = "OUTPUT")]
    pub output: String,
    /// A sine support acceleration: frequency in Hz and amplitude in m/s^2, optionally a
    /// phase in degrees (F,A,PHASE); with units in either order (`5Hz,1m/s^2`,
    /// `1m/s^2,5Hz`, a phase `30deg` or `0.5rad`)
    #[arg(long, value_name = "F,A", allow_hyphen_values = true, value_parser = parse_sine_frequency_first)]
    pub sine: Option<Sine>,
    /// A recorded support acceleration: a CSV file of two columns, time in s and
    /// acceleration in m/s^2 (one header line allowed; `#` starts a comment)
    #[arg(long, value_name = "FILE.csv")]
    pub record: Option<PathBuf>,
    /// Simulated time, s
    #[arg(long, value_name = "T", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub duration: f64,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// Damping: `none` (the model's own dampers only), `rayleigh:ALPHA,BETA` or
    /// `modal:ZETA`
    #[arg(long, value_name = "DAMPING", default_value = "none", value_parser = parse_damping)]
    pub damping: DampingArg,
    /// The r.m.s. values and the evaluation use the response from this time on, s
    #[arg(long, value_name = "S", default_value = "0", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub settle: f64,
    /// Time step, s [default: a record's own sampling interval (its samples as they are,
    /// not resampled); for a sine, 1/20 of the shortest natural period or 1/100 of the
    /// sine's period, whichever is smaller, and at most 0.5 ms with --weighting]. A step
    /// longer than the duration, than 1/10 of the sine's period or than the record's
    /// sampling interval, or one that leaves no step after --settle, is an error (exit 2)
    #[arg(long, value_name = "DT", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub dt: Option<f64>,
    /// Evaluate the output's acceleration with this ISO 2631-1 weighting (a_w, MTVV, VDV,
    /// comfort reactions)
    #[arg(long, value_name = "W", value_parser = parse_weighting)]
    pub weighting: Option<Weighting>,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
    /// Print CSV with the header
    /// `time_s,input_m_s2,displacement_m,acceleration_m_s2`
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
}

/// The longest automatic time step of a sine with `--weighting` (2 kHz: the digital
/// weighting within about 1 % up to 80 Hz). A record keeps its own sampling interval.
const WEIGHTING_TIME_STEP: f64 = 5e-4;

/// The signal, in the JSON.
#[derive(Debug, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum SignalJson {
    Sine {
        frequency_hz: f64,
        amplitude_m_s2: f64,
        phase_deg: f64,
    },
    Record {
        path: String,
        samples: usize,
    },
}

/// R.m.s. values from `settle_s` on.
#[derive(Debug, Serialize)]
struct RmsJson {
    input_m_s2: f64,
    displacement_m: f64,
    acceleration_m_s2: f64,
}

/// The ISO 2631-1 evaluation of the output's acceleration.
#[derive(Debug, Serialize)]
struct EvaluationJson {
    weighting: &'static str,
    duration_s: f64,
    a_w_m_s2: f64,
    mtvv_m_s2: f64,
    vdv_m_s175: f64,
    peak_m_s2: f64,
    crest_factor: f64,
    comfort_reactions: Vec<&'static str>,
}

/// The JSON of `humanvib time --json`.
#[derive(Debug, Serialize)]
struct TimeJson<'a> {
    model: String,
    input: &'a [String],
    axis: &'static str,
    output: &'a str,
    damping: &'a str,
    /// The damping in words: the model's own dampers by name for `none`.
    damping_label: String,
    signal: SignalJson,
    duration_s: f64,
    time_step_s: f64,
    settle_s: f64,
    time_s: &'a [f64],
    input_m_s2: &'a [f64],
    displacement_m: &'a [f64],
    acceleration_m_s2: &'a [f64],
    rms: RmsJson,
    evaluation: Option<EvaluationJson>,
}

/// Integrates the response and prints it.
pub fn run(args: &TimeArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.driven.model.name)?;
    let model: &dyn humanvib::Model = &*model;
    let name = &*model.info().name;
    let err = response_error(name);
    let (signal, signal_json) = match (&args.sine, &args.record) {
        (Some(sine), _) => (
            Signal::Sine(*sine),
            SignalJson::Sine {
                frequency_hz: sine.frequency_hz,
                amplitude_m_s2: sine.amplitude,
                phase_deg: sine.phase_deg,
            },
        ),
        (None, Some(path)) => {
            let record = Record::from_path(path).map_err(|e| match e {
                humanvib::response::RecordError::Read { .. } => CliError::Record(e),
                e => CliError::Invalid {
                    path: path.clone(),
                    message: e.to_string(),
                },
            })?;
            let samples = record.len();
            (
                Signal::Record(record),
                SignalJson::Record {
                    path: path.display().to_string(),
                    samples,
                },
            )
        }
        (None, None) => {
            return Err(CliError::Usage(
                "give the support acceleration: --sine F,A or --record FILE.csv".into(),
            ));
        }
    };
    let system =
        DampedSystem::new(&model.linear_system(), args.damping.damping.clone()).map_err(&err)?;
    let input = TimeInput::Support {
        excitation: Excitation::new(&args.driven.input, args.axis.into()),
        acceleration: signal,
    };
    let outputs = [args.output.as_str().into()];
    let mut time_options = TimeOptions {
        duration: args.duration,
        time_step: args.dt,
        settle: args.settle,
    };
    let mut response = system
        .time_response(&input, &outputs, &time_options)
        .map_err(&err)?;
    let record = matches!(
        input,
        TimeInput::Support {
            acceleration: Signal::Record(_),
            ..
        }
    );
    if args.weighting.is_some()
        && args.dt.is_none()
        && !record
        && response.time_step > WEIGHTING_TIME_STEP
    {
        time_options.time_step = Some(WEIGHTING_TIME_STEP);
        response = system
            .time_response(&input, &outputs, &time_options)
            .map_err(&err)?;
    }
    let evaluation = match args.weighting {
        None => None,
        Some(w) => {
            let first = response.first_settled();
            let history = &response.outputs[0].acceleration[first..];
            let e = evaluate(w, history, response.time_step).map_err(CliError::Weighting)?;
            Some(evaluation_json(&e)?)
        }
    };
    let history = &response.outputs[0];
    let json = TimeJson {
        model: name.to_string(),
        input: &args.driven.input,
        axis: humanvib::response::Axis::from(args.axis).name(),
        output: &history.name,
        damping: &args.damping.text,
        damping_label: args.damping.label(model),
        signal: signal_json,
        duration_s: args.duration,
        time_step_s: response.time_step,
        settle_s: response.settle,
        time_s: &response.time,
        input_m_s2: &response.input,
        displacement_m: &history.displacement,
        acceleration_m_s2: &history.acceleration,
        rms: RmsJson {
            input_m_s2: response.rms_input,
            displacement_m: history.rms_displacement,
            acceleration_m_s2: history.rms_acceleration,
        },
        evaluation,
    };
    if args.format.json {
        write_json(out, &json)
    } else if args.csv {
        write_time_csv(out, &json)
    } else {
        write_text(out, options, &json)
    }
}

/// The evaluation with its comfort reactions.
fn evaluation_json(e: &Evaluation) -> Result<EvaluationJson, CliError> {
    let reactions = comfort_reactions(e.a_w).map_err(CliError::Weighting)?;
    Ok(EvaluationJson {
        weighting: e.weighting.name(),
        duration_s: e.duration,
        a_w_m_s2: e.a_w,
        mtvv_m_s2: e.mtvv,
        vdv_m_s175: e.vdv,
        peak_m_s2: e.peak,
        crest_factor: e.crest_factor,
        comfort_reactions: reactions.into_iter().map(|r| r.description()).collect(),
    })
}

/// `time_s,input_m_s2,displacement_m,acceleration_m_s2`, one line per time.
fn write_time_csv(out: &mut dyn Write, json: &TimeJson) -> Result<(), CliError> {
    write_csv(
        out,
        "time_s,input_m_s2,displacement_m,acceleration_m_s2",
        &[
            json.time_s,
            json.input_m_s2,
            json.displacement_m,
            json.acceleration_m_s2,
        ],
    )
}

/// The settings, the r.m.s. values, the evaluation, then the history as a table.
fn write_text(out: &mut dyn Write, options: &Options, json: &TimeJson) -> Result<(), CliError> {
    writeln!(
        out,
        "{}",
        options.bold(&format!(
            "Time response of {} at {} to {} along {} (damping {})",
            json.model,
            json.output,
            json.input.join("+"),
            json.axis,
            json.damping_label
        ))
    )?;
    match &json.signal {
        SignalJson::Sine {
            frequency_hz,
            amplitude_m_s2,
            phase_deg,
        } => writeln!(
            out,
            "  input: {}",
            sine_words(*frequency_hz, *amplitude_m_s2, *phase_deg)
        )?,
        SignalJson::Record { path, samples } => writeln!(
            out,
            "  input: record {path} ({})",
            count(*samples, "sample", "samples")
        )?,
    }
    writeln!(
        out,
        "  duration {} s, time step {:.6e} s, {}; r.m.s. from {} s on",
        json.duration_s,
        json.time_step_s,
        count(json.time_s.len().saturating_sub(1), "step", "steps"),
        json.settle_s
    )?;
    writeln!(
        out,
        "  r.m.s. input acceleration   {:.6} m/s^2",
        json.rms.input_m_s2
    )?;
    writeln!(
        out,
        "  r.m.s. output displacement  {:.6e} m",
        json.rms.displacement_m
    )?;
    writeln!(
        out,
        "  r.m.s. output acceleration  {:.6} m/s^2",
        json.rms.acceleration_m_s2
    )?;
    if let Some(e) = &json.evaluation {
        writeln!(
            out,
            "  ISO 2631-1, {} weighting of the output acceleration over {:.3} s:",
            e.weighting, e.duration_s
        )?;
        writeln!(out, "    a_w   {:.6} m/s^2", e.a_w_m_s2)?;
        writeln!(out, "    MTVV  {:.6} m/s^2", e.mtvv_m_s2)?;
        writeln!(out, "    VDV   {:.6} m/s^1.75", e.vdv_m_s175)?;
        writeln!(
            out,
            "    peak  {:.6} m/s^2 (crest factor {:.3})",
            e.peak_m_s2, e.crest_factor
        )?;
        writeln!(out, "    comfort: {}", e.comfort_reactions.join(" / "))?;
    }
    writeln!(out)?;
    writeln!(
        out,
        "{}",
        options.bold(&format!(
            "{:>12}  {:>14}  {:>15}  {:>17}",
            "time_s", "input_m_s2", "displacement_m", "acceleration_m_s2"
        ))
    )?;
    for i in 0..json.time_s.len() {
        writeln!(
            out,
            "{:>12.6}  {:>14.6}  {:>15.6e}  {:>17.6}",
            json.time_s[i], json.input_m_s2[i], json.displacement_m[i], json.acceleration_m_s2[i]
        )?;
    }
    Ok(())
}
