//! `humanvib fit NAME --data FILE.csv --quantity QUANTITY --input SUPPORT --free P,...`:
//! chosen parameters fitted to measured frequency responses.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::Args;
use humanvib::Model;
use humanvib::fit::{Bounds, DataSet, Fit, FitReport};
use humanvib::measured;
use humanvib::model_file::FileModel;
use humanvib::model_write::with_values;
use humanvib::sensitivity::parameter_indices;
use serde::Serialize;

use crate::calibration::excitation;
use crate::cli::axis::AxisArg;
use crate::cli::format::{JsonFormat, json_help};
use crate::cli::model::{ModelArg, SUPPORTS, known_models_help};
use crate::cli::plot::PlotArgs;
use crate::cli::quantity::QuantityArg;
use crate::cli::values::parse_finite;
use crate::error::CliError;
use crate::fit_points::{self, PointJson};
use crate::html_report::figure_files::unique;
use crate::html_report::fit_page::FitPlot;
use crate::lookup::{lookup_file_model, model_source};
use crate::options::Options;
use crate::output::{write_files, write_json};
use crate::text::count;

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "Print one JSON object instead of the text report";

/// Options of `humanvib fit`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, None)))]
#[command(after_help = known_models_help())]
pub struct FitArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
    /// A measured-data CSV file (`docs/calibration.md`); repeat for several data sets
    #[arg(long, value_name = "FILE.csv", required = true)]
    pub data: Vec<PathBuf>,
    /// The quantity of each data set, in the order of `--data` (one for all, or one each)
    /// [default: the quantity the unit of the file's modulus column names: kg an apparent
    /// mass, 1 or ratio a transmissibility, N*s/m an impedance]
    #[arg(long, value_enum)]
    pub quantity: Vec<QuantityArg>,
    /// The moving supports (e.g. `seat`)
    #[arg(long, value_name = SUPPORTS, value_delimiter = ',', required = true)]
    pub input: Vec<String>,
    /// The output of a transmissibility (e.g. `head_z`): one for every transmissibility data
    /// set, or one each, in the order of their `--data`
    #[arg(long, value_name = "OUTPUT")]
    pub output: Vec<String>,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// The parameters to fit
    #[arg(long, value_name = "P1,P2,...", value_delimiter = ',', required = true)]
    pub free: Vec<String>,
    /// Bounds on fitted parameters, SI: `p=LO:HI` (either side may be empty)
    #[arg(long, value_name = "P=LO:HI,...", value_delimiter = ',')]
    pub bounds: Vec<String>,
    /// Starting values, SI, in place of the model's written ones: `p=VALUE`
    #[arg(long, value_name = "P=VALUE,...", value_delimiter = ',')]
    pub start: Vec<String>,
    /// The weight of a phase residual (in radians) against a relative modulus residual
    #[arg(long, value_name = "W", default_value = "1", allow_negative_numbers = true,
          value_parser = parse_finite)]
    pub phase_weight: f64,
    /// Do not try frequency continuation when the direct fit does not match the data
    /// (`docs/calibration.md`)
    #[arg(long)]
    pub no_continuation: bool,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
    /// Write the model file with the fitted values as its parameters' values
    #[arg(long, value_name = "FITTED.hvm")]
    pub out: Option<PathBuf>,
    /// Write an HTML page of measured against fitted responses into this directory
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Write `--out` and `--report` even when the fit did not converge (it still exits 3)
    #[arg(long)]
    pub keep_unconverged: bool,
    /// How the plots of `--report` are drawn
    #[command(flatten)]
    pub plot: PlotArgs,
}

/// One fitted parameter in the JSON.
#[derive(Debug, Serialize)]
struct ParamJson {
    name: String,
    unit: String,
    start: f64,
    value: f64,
    standard_error: f64,
    interval_95: [f64; 2],
}

/// One data set in the JSON.
#[derive(Debug, Serialize)]
struct SetJson {
    path: String,
    quantity: &'static str,
    unit: &'static str,
    points: usize,
    modulus_rms: f64,
    relative_rms: f64,
    phase_rms_deg: Option<f64>,
    /// Each point: measured beside fitted, and the residuals (measured minus fitted).
    per_point: Vec<PointJson>,
}

/// One stage of the fit in the JSON: the direct fit, or the frequency continuation.
#[derive(Debug, Serialize)]
struct StageJson {
    bands: usize,
    iterations: usize,
    evaluations: usize,
    stop: String,
}

impl From<&humanvib::fit::Stage> for StageJson {
    fn from(s: &humanvib::fit::Stage) -> Self {
        StageJson {
            bands: s.bands,
            iterations: s.iterations,
            evaluations: s.evaluations,
            stop: s.stop.to_string(),
        }
    }
}

/// One finding of the verdict in the JSON.
#[derive(Debug, Serialize)]
struct WarningJson {
    kind: &'static str,
    parameters: Vec<String>,
    message: String,
}

/// The JSON of `humanvib fit --json`. Keys are an interface: add, never rename.
#[derive(Debug, Serialize)]
struct FitJson {
    model: String,
    params: Vec<ParamJson>,
    correlation: Vec<Vec<f64>>,
    data: Vec<SetJson>,
    residuals: usize,
    degrees_of_freedom: usize,
    residual_variance: f64,
    /// In all, of both stages.
    iterations: usize,
    /// In all, of both stages.
    evaluations: usize,
    /// Why the reported fit stopped.
    stop: String,
    /// The direct fit over all the data.
    direct: StageJson,
    /// The frequency continuation, when it was tried.
    continuation: Option<StageJson>,
    /// 1 for the direct fit, more when frequency continuation found a lower minimum.
    bands: usize,
    /// The r.m.s. of the weighted residuals the direct fit stopped at, when continuation
    /// was tried after it.
    direct_rms: Option<f64>,
    /// Whether the reported fit converged (exit 3 when not).
    converged: bool,
    /// One entry per finding: the iteration limit, a parameter at a bound or run off, two
    /// parameters correlated above 0.999, parameters not identifiable at the optimum.
    warnings: Vec<WarningJson>,
    /// The files written (`--out`, `--report`), each path as given.
    files_written: Vec<String>,
}

/// Parses `p=LO:HI` (either side may be empty).
fn bounds(text: &str) -> Result<(String, Bounds), CliError> {
    let bad = || {
        CliError::Usage(format!(
            "--bounds `{text}`: expected P=LO:HI, e.g. k1=10e3:80e3"
        ))
    };
    let (name, range) = text.split_once('=').ok_or_else(bad)?;
    let (lo, hi) = range.split_once(':').ok_or_else(bad)?;
    let side = |s: &str| -> Result<Option<f64>, CliError> {
        let s = s.trim();
        if s.is_empty() {
            return Ok(None);
        }
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(bad()),
        }
    };
    let b = Bounds {
        lo: side(lo)?,
        hi: side(hi)?,
    };
    if let (Some(l), Some(h)) = (b.lo, b.hi)
        && l >= h
    {
        return Err(CliError::Usage(format!(
            "--bounds `{text}`: LO must be below HI"
        )));
    }
    Ok((name.trim().to_string(), b))
}

/// The starting values `--start p=VALUE` in place of the model's, each name checked.
fn starting_values(model: &FileModel, given: &[String]) -> Result<Vec<(String, f64)>, CliError> {
    let mut values = Vec::with_capacity(given.len());
    for text in given {
        let bad = || CliError::Usage(format!("--start `{text}`: expected P=VALUE, e.g. k1=40e3"));
        let (name, value) = text.split_once('=').ok_or_else(bad)?;
        let value: f64 = value.trim().parse().map_err(|_| bad())?;
        if !value.is_finite() {
            return Err(bad());
        }
        parameter_indices(model, &[name.trim()])
            .map_err(|e| CliError::Usage(format!("--start `{text}`: {e}")))?;
        values.push((name.trim().to_string(), value));
    }
    Ok(values)
}

/// Each data set's `--output`: the one given for all, or the transmissibilities' in order.
fn outputs<'a>(
    quantities: &[QuantityArg],
    given: &'a [String],
) -> Result<Vec<Option<&'a str>>, CliError> {
    let wanted = quantities
        .iter()
        .filter(|q| matches!(q, QuantityArg::Transmissibility))
        .count();
    if given.len() > 1 && given.len() != wanted {
        return Err(CliError::Usage(format!(
            "{} --output for {wanted} transmissibility data sets: give one --output for all, \
             or one per transmissibility --data",
            given.len()
        )));
    }
    let mut next = given.iter();
    Ok(quantities
        .iter()
        .map(|q| match q {
            QuantityArg::Transmissibility if given.len() == 1 => Some(given[0].as_str()),
            QuantityArg::Transmissibility => next.next().map(String::as_str),
            _ => None,
        })
        .collect())
}

/// Reads the data, fits, prints, and writes what was asked for.
pub fn run(args: &FitArgs, cli: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup_file_model(&args.model.name)?;
    let name = &*model.info().name;
    if args.quantity.len() > 1 && args.quantity.len() != args.data.len() {
        return Err(CliError::Usage(format!(
            "{} --data but {} --quantity: give one --quantity for all, or one per --data",
            args.data.len(),
            args.quantity.len()
        )));
    }
    if let Some(i) = (1..args.input.len()).find(|&i| args.input[..i].contains(&args.input[i])) {
        return Err(CliError::Usage(format!(
            "--input names `{}` twice: the supports moving are one excitation for every data \
             set, given once (e.g. `--input seat` or `--input seat,floor`)",
            args.input[i]
        )));
    }
    let input = excitation(&model, &args.input, args.axis)?;
    let sets = args
        .data
        .iter()
        .map(|path| measured::from_path(path).map_err(|e| CliError::Failed(e.to_string())))
        .collect::<Result<Vec<_>, _>>()?;
    let quantities: Vec<QuantityArg> = (0..sets.len())
        .map(|i| match args.quantity.len() {
            0 => QuantityArg::of_measured(sets[i].quantity),
            n => args.quantity[i.min(n - 1)],
        })
        .collect();
    let outputs = outputs(&quantities, &args.output)?;
    if args.plot.given() && args.report.is_none() {
        return Err(CliError::Usage(
            "--from, --to, --modulus-axis and --normalize draw the plots of --report: give \
             --report DIR"
                .into(),
        ));
    }
    let plot = FitPlot {
        from: args.plot.from,
        to: args.plot.to,
        modulus_axis: args.plot.modulus_axis.into(),
        normalize: args.plot.normalize,
    };
    let mut data = Vec::with_capacity(sets.len());
    for ((measured, q), output) in sets.into_iter().zip(&quantities).zip(outputs) {
        data.push(DataSet {
            measured,
            input: input.clone(),
            quantity: q.quantity(&model, output)?,
        });
    }
    if args.report.is_some() {
        for set in &data {
            plot.range(set).map_err(CliError::Usage)?;
        }
    }
    let mut request = Fit::new(&model)
        .free(&args.free)
        .phase_weight(args.phase_weight)
        .continuation(!args.no_continuation);
    for b in &args.bounds {
        let (name, b) = bounds(b)?;
        request = request.bounds(name, b);
    }
    for (name, value) in starting_values(&model, &args.start)? {
        request = request.start(name, value);
    }
    for set in data {
        request = request.data(set);
    }
    let result = request
        .run()
        .map_err(|e| CliError::Failed(format!("{name}: {e}")))?;
    let data = request.data_sets();
    // A fit that did not converge writes nothing unless asked to.
    let write = result.converged || args.keep_unconverged;
    // Everything that can fail is done before anything is written.
    let fitted_text = match &args.out {
        Some(_) if write => {
            let (path, source) = model_source(&args.model.name)?;
            Some(
                with_values(&path, &source, &model, &result.values)
                    .map_err(|e| CliError::Failed(e.to_string()))?,
            )
        }
        _ => None,
    };
    let report = match &args.report {
        Some(_) if write => Some(crate::html_report::fit_page::page(
            &model, data, &result, &plot,
        )?),
        _ => None,
    };
    // Whole or not at all: the model file, the page and its figures are renamed into place
    // together.
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    if let (Some(path), Some(text)) = (&args.out, fitted_text) {
        files.push((path.clone(), text.into_bytes()));
    }
    if let (Some(dir), Some((html, figures))) = (&args.report, report) {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Failed(format!("cannot create {}: {e}", dir.display())))?;
        let figures = crate::html_report::figure_files::files(dir, &figures)
            .map_err(|e| CliError::Failed(format!("the fit report: {e}")))?;
        files.push((dir.join("fit.html"), html.into_bytes()));
        files.extend(point_files(dir, data, &result));
        files.extend(figures);
    }
    let refs: Vec<(&Path, &[u8])> = files
        .iter()
        .map(|(p, c)| (p.as_path(), c.as_slice()))
        .collect();
    write_files(&refs)?;
    let mut json = to_json(name, data, &result);
    json.files_written = files.iter().map(|(p, _)| p.display().to_string()).collect();
    if args.format.json {
        write_json(out, &json)?;
    } else {
        write_text(out, &json)?;
        if !cli.quiet {
            for path in &json.files_written {
                writeln!(out, "wrote {path}")?;
            }
        }
    }
    if result.converged {
        return Ok(());
    }
    let held = match (&args.out, &args.report) {
        (None, None) => "",
        _ if args.keep_unconverged => "; the files were written as --keep-unconverged asks",
        _ => "; nothing was written (--keep-unconverged writes the files anyway)",
    };
    Err(CliError::NotConverged(format!(
        "{name}: the fit did not converge ({}){held}",
        result
            .warnings
            .iter()
            .filter(|w| w.finding.unconverged())
            .map(|w| w.message.as_str())
            .collect::<Vec<_>>()
            .join("; ")
    )))
}

/// The CSV of each data set's points beside the fit, `DIR/DATA-fit.csv` (a name met
/// before numbered `-2`, `-3`, ...).
fn point_files(dir: &Path, data: &[DataSet], r: &FitReport) -> Vec<(PathBuf, Vec<u8>)> {
    let mut taken: Vec<String> = Vec::with_capacity(data.len());
    let mut files = Vec::with_capacity(data.len());
    for (set, fitted) in data.iter().zip(&r.sets) {
        let name = unique(&fit_points::file_stem(set), &taken);
        let points = fit_points::points(set, fitted);
        let text = fit_points::csv(set.quantity.unit(), &points);
        files.push((dir.join(format!("{name}.csv")), text.into_bytes()));
        taken.push(name);
    }
    files
}

fn to_json(model: &str, data: &[DataSet], r: &FitReport) -> FitJson {
    let n = r.names.len();
    FitJson {
        model: model.to_string(),
        params: (0..n)
            .map(|i| ParamJson {
                name: r.names[i].clone(),
                unit: r.units[i].clone(),
                start: r.start[i],
                value: r.fitted[i],
                standard_error: r.standard_errors[i],
                interval_95: [r.intervals[i].0, r.intervals[i].1],
            })
            .collect(),
        correlation: (0..n)
            .map(|i| (0..n).map(|j| r.correlation[(i, j)]).collect())
            .collect(),
        data: data
            .iter()
            .zip(&r.sets)
            .map(|(d, s)| SetJson {
                path: d.measured.path.display().to_string(),
                quantity: d.quantity.name(),
                unit: d.quantity.unit(),
                points: d.measured.points.len(),
                modulus_rms: s.modulus_rms,
                relative_rms: s.relative_rms,
                phase_rms_deg: s.phase_rms_deg,
                per_point: fit_points::points(d, s),
            })
            .collect(),
        residuals: r.residuals,
        degrees_of_freedom: r.degrees_of_freedom,
        residual_variance: r.residual_variance,
        iterations: r.iterations,
        evaluations: r.evaluations,
        stop: r.stop.to_string(),
        direct: (&r.direct).into(),
        continuation: r.continuation.as_ref().map(Into::into),
        bands: r.bands,
        direct_rms: r.direct_rms,
        converged: r.converged,
        warnings: r
            .warnings
            .iter()
            .map(|w| WarningJson {
                kind: w.finding.name(),
                parameters: w.parameters.clone(),
                message: w.message.clone(),
            })
            .collect(),
        files_written: Vec::new(),
    }
}

fn write_text(out: &mut dyn Write, j: &FitJson) -> Result<(), CliError> {
    writeln!(
        out,
        "{}: fitted {} to {}",
        j.model,
        count(j.params.len(), "parameter", "parameters"),
        count(j.residuals, "residual", "residuals")
    )?;
    writeln!(
        out,
        "{:<12} {:>10} {:>14} {:>14} {:>12}  {:<29}",
        "parameter", "unit", "start", "fitted", "std. error", "95 % interval"
    )?;
    for p in &j.params {
        writeln!(
            out,
            "{:<12} {:>10} {:>14.6e} {:>14.6e} {:>12.3e}  [{:.6e}, {:.6e}]",
            p.name, p.unit, p.start, p.value, p.standard_error, p.interval_95[0], p.interval_95[1]
        )?;
    }
    writeln!(out, "correlation:")?;
    for (p, row) in j.params.iter().zip(&j.correlation) {
        let cells: Vec<String> = row.iter().map(|c| format!("{c:>7.3}")).collect();
        writeln!(out, "  {:<12} {}", p.name, cells.join(" "))?;
    }
    for d in &j.data {
        let phase = d
            .phase_rms_deg
            .map_or(String::new(), |p| format!(", phase r.m.s. {p:.3} deg"));
        writeln!(
            out,
            "{} ({}, {}): modulus r.m.s. {:.4e} {} ({:.3} %){phase}",
            d.path,
            d.quantity,
            count(d.points, "point", "points"),
            d.modulus_rms,
            d.unit,
            100.0 * d.relative_rms
        )?;
    }
    let d = &j.direct;
    writeln!(
        out,
        "direct fit: {}, {}; stopped: {}",
        count(d.iterations, "iteration", "iterations"),
        count(d.evaluations, "evaluation", "evaluations"),
        d.stop
    )?;
    if let (Some(c), Some(rms)) = (&j.continuation, j.direct_rms) {
        writeln!(
            out,
            "frequency continuation over {} bands: {}, {}; stopped: {}",
            c.bands,
            count(c.iterations, "iteration", "iterations"),
            count(c.evaluations, "evaluation", "evaluations"),
            c.stop
        )?;
        let outcome = if j.bands > 1 {
            "found a lower minimum, reported here"
        } else {
            "found no lower minimum: the direct fit is reported"
        };
        writeln!(
            out,
            "the direct fit stopped at r.m.s. {rms:.3e} of the weighted residuals; frequency \
             continuation {outcome}"
        )?;
    }
    for w in &j.warnings {
        writeln!(out, "warning: {}", w.message)?;
    }
    if !j.converged {
        writeln!(out, "the fit did not converge")?;
    }
    Ok(())
}
