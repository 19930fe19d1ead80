//! `humanvib population --subjects N --seed S --model NAME [--json]`: natural frequencies
//! of a sampled population, with a progress bar on standard error.

use std::io::Write;

use clap::Args;
use clap::builder::RangedU64ValueParser;
use humanvib_models::anthropometry::{ChainModel, PopulationConfig, Spread, run_population};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::cli::format::{JsonFormat, json_help};
use crate::cli::subject::{SubjectArgs, load_subject};
use crate::cli::values::parse_finite;
use crate::error::CliError;
use crate::options::Options;
use crate::output::write_json;

/// The help of `--json` in `-h`.
const JSON_HELP: &str = "\
Print one JSON object (model, base, subjects, seed, spread_cv, truncation, truncation_log, \
girth_radii, succeeded, failed, failures, modes with mode, count, mean_hz, std_dev_hz, \
p5_hz, p95_hz, min_hz, max_hz) instead of the table";

/// Options of `humanvib population`.
#[derive(Debug, Args)]
#[command(mut_arg("json", json_help(JSON_HELP, None)))]
pub struct PopulationArgs {
    /// Number of subjects
    #[arg(long, value_name = "N", default_value = "1000", allow_negative_numbers = true,
          value_parser = RangedU64ValueParser::<usize>::new().range(1..=10_000_000))]
    pub subjects: usize,
    /// Seed of the sampling (the same seed gives the same subjects)
    #[arg(
        long,
        value_name = "S",
        default_value = "0",
        allow_negative_numbers = true
    )]
    pub seed: u64,
    /// The model, one of those the anthropometric chain builds: thesis-9dof, thesis-11dof,
    /// the eight seated-{lumped,pendulum}-{backrest,free}[-damped] variants, standing-15seg,
    /// standing-15seg-planar (not fairley-griffin-1989: its parameters are fitted, not
    /// computed from dimensions)
    #[arg(long, value_name = "NAME", default_value = "thesis-11dof", value_parser = parse_variant)]
    pub model: ChainModel,
    /// Coefficient of variation of every dimension (normal, independent)
    #[arg(long, value_name = "CV", default_value = "0.05", allow_negative_numbers = true,
          value_parser = parse_cv)]
    pub cv: f64,
    /// The subject the population spreads around.
    #[command(flatten)]
    pub subject: SubjectArgs,
    /// `--json`.
    #[command(flatten)]
    pub format: JsonFormat,
}

/// Parses a seated variant's name.
fn parse_variant(text: &str) -> Result<ChainModel, String> {
    text.parse::<ChainModel>().map_err(|e| e.to_string())
}

/// Parses a coefficient of variation in [0, 1).
fn parse_cv(text: &str) -> Result<f64, String> {
    let cv = parse_finite(text)?;
    if (0.0..1.0).contains(&cv) {
        Ok(cv)
    } else {
        Err(format!(
            "a coefficient of variation must be in [0, 1), not {cv}"
        ))
    }
}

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
    if args.format.json {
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

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    /// `population`'s options alone, as the command line parses them.
    #[derive(Debug, Parser)]
    struct Population {
        #[command(flatten)]
        args: PopulationArgs,
    }

    #[test]
    fn subjects_need_one() {
        let population = |subjects: &str| {
            Population::try_parse_from(["population", "--subjects", subjects])
                .map(|p| p.args.subjects)
        };
        assert!(population("0").is_err());
        assert_eq!(population("1").ok(), Some(1));
        assert!(population("10000001").is_err());
    }
}
