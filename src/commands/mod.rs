//! The subcommands, one file each (its options, their help, its JSON and its `run`), the
//! list of them (`Command`) and the dispatcher that runs the one asked for. Each writes its
//! output to `out` and returns what went wrong; what they share lives outside this folder
//! (the shared options in `cli/`), so nothing here is imported back by the code it calls.

mod anthropometry;
mod equations;
mod fit;
mod frf;
mod list;
mod matrices;
mod modes;
mod population;
mod random;
mod report;
mod sensitivity;
mod simulate;
mod summary;
mod time;
mod weighting;

use std::io::Write;
use std::path::PathBuf;

use clap::Subcommand;

use crate::error::CliError;
use crate::options::Options;

/// A subcommand of `humanvib`.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Write the HTML report of the models named (every built-in model without names) into a
    /// directory (the default command)
    Report(report::ReportArgs),
    /// Every built-in model: coordinates, natural frequencies and mode shapes, as text
    ///
    /// For each built-in model: its name and description, its coordinates (name, kind, SI
    /// unit), its supports and outputs, its natural frequencies in Hz and its mode shapes as
    /// a table (rows are coordinates, columns are modes; each mode scaled so that its
    /// largest entry is +1), and for a model with dampers each mode's damping ratio and
    /// damped natural frequency.
    Summary,
    /// One model's coordinates, supports, outputs, natural frequencies, mode shapes (and
    /// damped modes), as a table or as JSON
    Modes(modes::ModesArgs),
    /// The built-in models: name, number of coordinates and description, one per line, and
    /// under it the model's supports and outputs
    List(list::ListArgs),
    /// Frequency response under support motion: transmissibility, apparent mass, impedance
    Frf(frf::FrfArgs),
    /// Time response to a sine or a recorded support acceleration (Newmark), with r.m.s.
    /// values and the ISO 2631-1 evaluation
    Time(time::TimeArgs),
    /// Time simulation of the nonlinear equations of motion (large motions): released from
    /// initial values, or driven by a sine, a record or a pulse of support acceleration
    Simulate(simulate::SimulateArgs),
    /// Response of a linear model to a random support acceleration given by its PSD: the
    /// outputs' PSDs, r.m.s. and weighted r.m.s. values
    Random(random::RandomArgs),
    /// ISO 2631-1 frequency weighting (Wk, Wd, Wc, We, Wj, Wf) at given frequencies
    Weighting(weighting::WeightingArgs),
    /// Export a model's matrices (M, K, C and the support couplings), or its state-space
    /// form A, B, C, D (--state-space), as JSON, CSV, MATLAB or NumPy
    Matrices(matrices::MatricesArgs),
    /// The thesis's anthropometric chain for one subject: every intermediate table and
    /// the natural frequencies of the seated models and of the standing body
    Anthropometry(anthropometry::AnthropometryArgs),
    /// Natural frequencies of a sampled population of subjects: mean, standard deviation,
    /// 5th and 95th percentiles per mode
    Population(population::PopulationArgs),
    /// Exact derivatives of the natural frequencies or of a frequency response (modulus and
    /// phase) with respect to the model's parameters
    Sensitivity(sensitivity::SensitivityArgs),
    /// Fit chosen parameters of a model to measured frequency responses (CSV), by
    /// Levenberg-Marquardt with exact derivatives
    Fit(fit::FitArgs),
    /// A model's equations for a paper: T, V, D and the linearized M, K, C (or the nonlinear
    /// M(q) and generalized forces) as expressions in its parameters, as text or LaTeX
    Equations(equations::EquationsArgs),
}

impl Default for Command {
    /// What `humanvib` does without a subcommand, the one place that decides it: the
    /// report of every built-in model into `humanvib-report/`.
    fn default() -> Self {
        Command::Report(report::ReportArgs {
            names: Vec::new(),
            measured: Vec::new(),
            out: PathBuf::from(report::DEFAULT_REPORT_DIR),
            plot: crate::cli::plot::PlotArgs::default(),
        })
    }
}

/// Runs `command`, writing its output to `out`.
pub fn run(command: Command, options: &Options, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Report(args) => report::run(&args, options, out),
        Command::Summary => summary::run(out),
        Command::Modes(args) => modes::run(&args, out),
        Command::List(args) => list::run(&args, out),
        Command::Frf(args) => frf::run(&args, options, out),
        Command::Time(args) => time::run(&args, options, out),
        Command::Simulate(args) => simulate::run(&args, options, out),
        Command::Random(args) => random::run(&args, options, out),
        Command::Weighting(args) => weighting::run(&args, options, out),
        Command::Matrices(args) => matrices::run(&args, out),
        Command::Anthropometry(args) => anthropometry::run(&args, out),
        Command::Population(args) => population::run(&args, options, out),
        Command::Sensitivity(args) => sensitivity::run(&args, out),
        Command::Fit(args) => fit::run(&args, options, out),
        Command::Equations(args) => equations::run(&args, out),
    }
}
