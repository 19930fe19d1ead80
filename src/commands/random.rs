//! `humanvib random NAME --input SUPPORTS --psd FILE.csv --output OUTPUTS`: the response of a
//! linear model to a random support acceleration.

use std::io::Write;

use clap::Args;
use humanvib::iso2631::Weighting;
use humanvib::random::{PSD_UNITS, RandomResponse, random_response};
use humanvib::response::{DampedSystem, Excitation, Selector};
use serde::Serialize;

use crate::cli::axis::AxisArg;
use crate::cli::damping::{DampingArg, parse_damping};
use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{DrivenArgs, known_models_help};
use crate::cli::spectrum::SpectrumArgs;
use crate::cli::values::parse_weighting;
use crate::error::{CliError, response_error};
use crate::json::ByName;
use crate::lookup::lookup;
use crate::options::Options;
use crate::output::{write_csv, write_json};

/// Long help of `random --json`.
const JSON_LONG_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys:
  model          the model's name
  frequency_hz   the grid, Hz (an array)
  input_psd      the support acceleration's PSD on the grid
  output_psd     each output's acceleration PSD |H|^2 G, by output name
  rms            r.m.s. accelerations over the band, m/s^2: input, and outputs by name
  weighted_rms   the same weighted (null without --weighting)
  weighting      the weighting (null without --weighting)
  psd_units      (m/s^2)^2/Hz
Extra keys: input (the moving supports), axis, damping, damping_label, source (psd with its path),
integration (the rule and the grid).";

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print one JSON object (model, frequency_hz, input_psd, output_psd, rms, weighted_rms, \
weighting, psd_units) instead of the table";

/// The integration rule and the grid, as the output states them.
pub const INTEGRATION: &str = "trapezoidal rule on a grid through every PSD frequency in the \
band, each interval cut into equal steps of at most (to - from)/(points - 1)";

/// Options of `humanvib random`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, Some(JSON_LONG_HELP))))]
#[command(after_help = known_models_help())]
pub struct RandomArgs {
    /// The model and the supports that move it
    #[command(flatten)]
    pub driven: DrivenArgs,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// The support acceleration and the band
    #[command(flatten)]
    pub spectrum: SpectrumArgs,
    /// The outputs (e.g. `head_z,pelvis_z`)
    #[arg(
        long,
        value_name = "OUTPUT[,OUTPUT...]",
        value_delimiter = ',',
        required = true
    )]
    pub output: Vec<String>,
    /// Also give the r.m.s. values weighted by this ISO 2631-1 weighting (Wk, Wd, ...)
    #[arg(long, value_name = "W", value_parser = parse_weighting)]
    pub weighting: Option<Weighting>,
    /// Damping: `none` (the model's own dampers only), `rayleigh:ALPHA,BETA` or
    /// `modal:ZETA` (as for `frf`)
    #[arg(long, value_name = "DAMPING", default_value = "none", value_parser = parse_damping)]
    pub damping: DampingArg,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
    /// Print CSV with the header `frequency_hz,input_psd_m2_s4_per_hz,OUTPUT_psd_m2_s4_per_hz...`
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
}

/// R.m.s. values: the input's, and each output's by name.
#[derive(Debug, Serialize)]
struct RmsJson<'a> {
    input: f64,
    outputs: ByName<f64, &'a str>,
}

/// Where the input's PSD came from.
#[derive(Debug, Serialize)]
struct SourceJson {
    kind: &'static str,
    path: String,
}

/// The JSON of `humanvib random --json`. Keys are an interface: add, never rename.
#[derive(Debug, Serialize)]
struct RandomJson<'a> {
    model: &'a str,
    input: &'a [String],
    axis: &'static str,
    damping: &'a str,
    damping_label: String,
    source: SourceJson,
    integration: &'static str,
    weighting: Option<&'static str>,
    psd_units: &'static str,
    rms: RmsJson<'a>,
    weighted_rms: Option<RmsJson<'a>>,
    frequency_hz: &'a [f64],
    input_psd: &'a [f64],
    output_psd: ByName<&'a [f64], &'a str>,
}

/// Computes the response and prints it as a table, JSON or CSV.
pub fn run(args: &RandomArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.driven.model.name)?;
    let name = &*model.info().name;
    let spectrum = args.spectrum.load()?;
    let system = DampedSystem::new(&model.linear_system(), args.damping.damping.clone())
        .map_err(response_error(name))?;
    let excitation = Excitation::new(&args.driven.input, args.axis.into());
    let outputs: Vec<Selector> = args.output.iter().map(|o| o.as_str().into()).collect();
    let band = args.spectrum.band();
    let response = random_response(
        &system,
        &excitation,
        &outputs,
        &spectrum.psd,
        &band,
        args.weighting,
    )
    .map_err(|e| CliError::Failed(format!("`{name}`: {e}")))?;
    let r = &response;
    let named = |f: &dyn Fn(usize) -> f64| {
        let rows = r.outputs.iter().enumerate();
        ByName(rows.map(|(i, o)| (o.name.as_str(), f(i))).collect())
    };
    let weighted_rms = r.input.weighted_rms.map(|input| RmsJson {
        input,
        outputs: named(&|i| r.outputs[i].weighted_rms.unwrap_or(f64::NAN)),
    });
    let json = RandomJson {
        model: name,
        input: &args.driven.input,
        axis: humanvib::response::Axis::from(args.axis).name(),
        damping: &args.damping.text,
        damping_label: args.damping.label(&*model),
        source: SourceJson {
            kind: "psd",
            path: spectrum.path.display().to_string(),
        },
        integration: INTEGRATION,
        weighting: r.weighting.map(Weighting::name),
        psd_units: PSD_UNITS,
        rms: RmsJson {
            input: r.input.rms,
            outputs: named(&|i| r.outputs[i].rms),
        },
        weighted_rms,
        frequency_hz: &r.frequency_hz,
        input_psd: &r.input.psd,
        output_psd: ByName(
            r.outputs
                .iter()
                .map(|o| (o.name.as_str(), &o.psd[..]))
                .collect(),
        ),
    };
    if args.format.json {
        write_json(out, &json)
    } else if args.csv {
        let mut header = String::from("frequency_hz,input_psd_m2_s4_per_hz");
        let mut columns: Vec<&[f64]> = vec![&r.frequency_hz, &r.input.psd];
        for o in &r.outputs {
            header.push_str(&format!(",{}_psd_m2_s4_per_hz", o.name));
            columns.push(&o.psd);
        }
        write_csv(out, &header, &columns)
    } else {
        write_table(out, options, &json, r)
    }
}

/// The r.m.s. values, the rule, then the PSDs in aligned columns.
fn write_table(
    out: &mut dyn Write,
    options: &Options,
    json: &RandomJson,
    r: &RandomResponse,
) -> Result<(), CliError> {
    writeln!(
        out,
        "random response of {} to {} ({} {}, damping {}), {} to {} Hz, {} frequencies",
        json.model,
        json.source.path,
        json.input.join(","),
        json.axis,
        json.damping_label,
        r.frequency_hz[0],
        r.frequency_hz[r.frequency_hz.len() - 1],
        r.frequency_hz.len()
    )?;
    writeln!(out, "integration: {INTEGRATION}")?;
    let weighted = |w: Option<f64>| match (json.weighting, w) {
        (Some(name), Some(w)) => format!("  {name}-weighted {w:.4} m/s^2"),
        _ => String::new(),
    };
    let width = r.outputs.iter().map(|o| o.name.len()).fold(5, usize::max);
    for s in std::iter::once(&r.input).chain(&r.outputs) {
        let (name, rms) = (&s.name, s.rms);
        let w = weighted(s.weighted_rms);
        writeln!(out, "  {name:<width$}  r.m.s. {rms:.4} m/s^2{w}")?;
    }
    let mut head = format!("{:>14}  {:>14}", "frequency_hz", "input_psd");
    for o in &r.outputs {
        head.push_str(&format!("  {:>14}", format!("{}_psd", o.name)));
    }
    writeln!(out, "{}  [{PSD_UNITS}]", options.bold(&head))?;
    for i in 0..r.frequency_hz.len() {
        let mut row = format!("{:>14.4}  {:>14.6e}", r.frequency_hz[i], r.input.psd[i]);
        for o in &r.outputs {
            row.push_str(&format!("  {:>14.6e}", o.psd[i]));
        }
        writeln!(out, "{row}")?;
    }
    Ok(())
}
