//! `humanvib population --subjects N --seed S --model NAME [--json]`: natural frequencies
//! of a sampled population, with a progress bar on standard error.

use std::io::Write;

use humanvib_models::anthropometry::{PopulationConfig, Spread, run_population};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::args::PopulationArgs;
use crate::error::CliError;
use crate::options::Options;
use crate::output::write_json;
use crate::subject::load_subject;

/// Samples the subjects, computes their frequencies in parallel and prints the per-mode
/// statistics (mean, standard deviation, 5th and 95th percentiles, minimum, maximum).
pub fn run(args: &PopulationArgs, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    let base = load_subject(&args.subject)?;
    let spread = Spread::uniform(args.cv).map_err(|e| CliError::Usage(e.to_string()))?;
    let config = PopulationConfig {
        base,
        subjects: args.subjects,
        seed: args.seed,
        model: args.model,
        spread,
        truncation: args.subject.truncation,
        girth_radii: args.subject.girth_radii,
    };
    let bar = progress_bar(args.subjects as u64, options);
    let summary = run_population(&config, |k| bar.inc(k as u64));
    bar.finish_and_clear();
    if args.json {
        write_json(out, &summary)
    } else {
        write!(out, "{summary}")?;
        Ok(())
    }
}

/// A bar on standard error, or a hidden one under `--quiet` or when standard error is not
/// a terminal.
fn progress_bar(len: u64, options: &Options) -> ProgressBar {
    if !options.progress {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} subjects ({eta} left)",
    ) {
        bar.set_style(style);
    }
    bar
}
