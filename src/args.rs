//! The command line: subcommands and their options (clap derive).
//!
//! Subcommand names, option names and the JSON keys documented here are an interface that
//! other people's scripts rely on: options and keys may be added, never renamed.

use std::path::PathBuf;

use clap::builder::RangedU64ValueParser;
use clap::{ArgGroup, Args, Parser, Subcommand, ValueEnum};
use humanvib::iso2631::Weighting;
use humanvib::response::{Axis, Damping, Quantity, Sine};
use humanvib::simulate::{Initial, Method, Pulse};
use humanvib_models::anthropometry::{ChainModel, GirthRadii, Truncation};

use crate::values::{
    SineOrder, parse_finite, parse_frequency_bound, parse_positive_frequency, parse_sine,
    parse_weighting_frequency,
};

/// Long description shown by `humanvib --help`.
const LONG_ABOUT: &str = "\
Natural frequencies, mode shapes, matrices, frequency and time responses of human-body \
vibration models, ISO 2631-1 weightings, and the thesis's anthropometric chain.

Without a subcommand, humanvib writes the HTML report into `humanvib-report/` (the same as \
`humanvib report`); `humanvib summary` prints every built-in model's modes as text.

NAME is a built-in model (`humanvib list`) or a model file `FILE.hvm`, or \
`FILE.hvm:VARIANT` for one variant of a file that declares several.

Exit status: 0 on success, 2 for a usage error, an unknown model, a bad option value, a \
failed analysis or an output path that cannot be written, 1 for an error writing standard \
output.";

/// Long help of `modes --json`: the JSON interface, key by key.
const MODES_JSON_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys:
  model           the model's name
  coordinates     coordinate names, in matrix order
  frequencies_hz  natural frequencies in Hz, ascending
  mass            mass matrix, an array of rows (SI units)
  stiffness       stiffness matrix, an array of rows (SI units)
  mode_shapes     one array per mode, in the order of
                  frequencies_hz, entries in coordinate order;
                  unit-max shapes: each mode scaled so that its
                  entry of largest magnitude is exactly +1
  equilibrium     the static equilibrium the matrices are taken
                  at: coordinate -> value, in coordinate_units
  spring_forces_n each spring's static force k s there, positive
                  in tension: spring -> value, N (N*m for a
                  torsional spring, see spring_force_units)
  damping_ratios  each mode's damping ratio with the model's own
                  dampers (0 without dampers), entry i that of
                  mode i of frequencies_hz; above 1 when overdamped
  damped_frequencies_hz
                  each mode's damped natural frequency, Hz (0 for
                  an overdamped mode)
  decay_rates_per_s
                  each mode's decay rates, 1/s: [zeta w] for an
                  underdamped mode, [slow, fast] (its two real
                  rates) for an overdamped one
  outputs, supports
                  the model's output and support names
Extra keys: description; coordinate_kinds (\"length\" or
\"angle\"); coordinate_units (\"m\" or \"rad\");
spring_force_units (spring -> \"N\" or \"N*m\");
mass_normalized_shapes (the modes scaled so that phi^T M phi = 1);
residuals (each mode's relative residual).
SI units: kg, kg*m, kg*m^2 in M; N/m, N/rad, N*m/rad in K.";

/// Long help of `frf --json`.
const FRF_JSON_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys:
  model         the model's name
  input         the moving supports' names (an array)
  axis          \"x\" or \"z\"
  output        the output's name (null for apparent-mass and impedance)
  quantity      transmissibility, apparent-mass or impedance
  damping       the --damping value
  unit          the unit of magnitude: 1, kg or N*s/m
  frequency_hz  the frequencies (an array)
  magnitude     |H| at each frequency
  phase_deg     arg H in degrees, in (-180, 180]; positive is a lead
Extra keys: label, method (modal or direct), damping_label (the damping
in words: the model's own dampers by name for `none`).";

/// Long help of `frf --damping`: what replaced damping couples to the supports.
const FRF_DAMPING_HELP: &str = "\
Damping: `none` (the model's own dampers only, C, Cu, Cuu as linearized; the thesis's
models have none), `rayleigh:ALPHA,BETA` (C = ALPHA M + BETA K) or `modal:ZETA` (every mode;
`modal:Z1,Z2,...` one per mode). Rayleigh and modal damping replace the model's dampers,
and act on the motion relative to the supports' quasi-static motion q_s = S u
(S = -K^+ Ku): a rigid motion of the supports is not damped, and the support coupling is
Cu = -C S, Cuu = S^T C S. The BETA K part is a damper BETA k beside every spring k, to
the supports too: Cu = BETA Ku, Cuu = BETA Kuu. So for one mass on a spring to the seat,
C = c acts as a damper c between the mass and the seat.";

/// Long help of `time --json`.
const TIME_JSON_HELP: &str = "\
Print exactly one JSON object instead of the table. Keys: model, input (array), axis,
output, damping, signal (kind \"sine\" with frequency_hz, amplitude_m_s2, phase_deg: the
sine run, whatever order --sine was given in; or kind \"record\" with path, samples),
duration_s, time_step_s, settle_s, time_s, input_m_s2,
displacement_m, acceleration_m_s2 (arrays, one entry per time), rms (input_m_s2,
displacement_m, acceleration_m_s2: from settle_s on), and evaluation (null without
--weighting; else weighting, a_w_m_s2, mtvv_m_s2, vdv_m_s175, peak_m_s2, crest_factor,
comfort_reactions) of the output's acceleration from settle_s on.";

/// Long help of `simulate --json`.
const SIMULATE_JSON_HELP: &str = "\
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
method, rtol, atol, stats (accepted, rejected, evaluations).";

/// Long help of `matrices --format`.
const MATRICES_FORMAT_HELP: &str = "\
The export format:
  json    one object: model, coordinates, coordinate_units, support_variables,
          support_variable_units, mass, stiffness, damping, support_mass,
          support_stiffness, support_damping (arrays of rows, SI units), and
          support_mass_uu, support_stiffness_uu, support_damping_uu (the
          supports' own blocks, support variables x support variables)
  csv     one tidy long table (pandas: pd.read_csv(FILE)): the header
          `matrix,row,column,value,unit`, then one line per entry of every matrix
          (mass, stiffness, damping, support_mass, ..., support_damping_uu), rows
          and columns by coordinate or support-variable name, each entry's SI
          unit (kg, kg*m, kg*m^2; N/m, N/rad, N*m/rad; N*s/m, N*s/rad, N*m*s/rad)
  matlab  a runnable .m script assigning M, K, C, Mu, Ku, Cu, Muu, Kuu, Cuu (and
          the names) with
          17 significant digits (%.17g), then [V, D] = eig(K, M);
          f = sqrt(diag(D)) / (2*pi), printing f
  npy     a directory (--out DIR, required; created if missing, its parent must
          exist) of NumPy .npy files (format 1.0, little-endian float64, C order):
          mass.npy, stiffness.npy, damping.npy, support_mass.npy,
          support_stiffness.npy, support_damping.npy, support_mass_uu.npy,
          support_stiffness_uu.npy, support_damping_uu.npy, plus coordinates.txt and
          support_variables.txt (one name per line)
Rows are coordinates; the support matrices' columns are the support variables
(SUPPORT.x, SUPPORT.z for each support, in order). SI units.";

/// Long help of `matrices --state-space`.
const STATE_SPACE_HELP: &str = "\
Export the state-space form x' = A x + B w, y = C x + D w instead of M, K, C, in the
format of --format (json: model, states, inputs, outputs, a, b, c, d; csv: the tidy table
with matrix A, B, C or D; matlab: a script assigning A, B, C, D and the names; npy: a.npy,
b.npy, c.npy, d.npy, states.txt, inputs.txt, outputs.txt). Needs --input.
  states   x = [q; q'; u; u']: the coordinates, their rates, then each input's support
           displacement u[SUPPORT.z] and velocity u'[SUPPORT.z] along --axis (the support
           motion enters through Ku u and Cu u' as well as Mu u'')
  inputs   w: each input's support acceleration a[SUPPORT.z], m/s^2
  outputs  y: each output's acceleration acc[OUTPUT] (D holds the part fed through
           from the support acceleration)
So A = [[0, I, 0, 0], [-M^-1 K, -M^-1 C, -M^-1 Ku e, -M^-1 Cu e], [0, 0, 0, I],
[0, 0, 0, 0]] and B = [0; -M^-1 Mu e; 0; I], with e the influence vector of each input
(1 on its supports' variables along the axis).";

/// The directory `humanvib report` writes to by default.
pub const DEFAULT_REPORT_DIR: &str = "humanvib-report";

/// Natural frequencies, mode shapes and matrices of human-body vibration models.
#[derive(Debug, Parser)]
#[command(name = "humanvib", version, long_about = LONG_ABOUT)]
pub struct Cli {
    /// Print no progress bars and no summary lines
    #[arg(long, short = 'q', global = true)]
    pub quiet: bool,
    /// The subcommand; `None` runs the default, see [`Cli::command_or_default`].
    #[command(subcommand)]
    pub command: Option<Command>,
}

impl Cli {
    /// The subcommand to run: the one given, else the default.
    pub fn command_or_default(self) -> Command {
        self.command.unwrap_or_else(default_command)
    }
}

/// What `humanvib` does without a subcommand. The one place that decides it.
pub fn default_command() -> Command {
    Command::Report(ReportArgs {
        names: Vec::new(),
        measured: Vec::new(),
        out: PathBuf::from(DEFAULT_REPORT_DIR),
    })
}

/// A subcommand of `humanvib`.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Write the HTML report of the models named (every built-in model without names) into a
    /// directory (the default command)
    #[command(after_help = known_models_help())]
    Report(ReportArgs),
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
    #[command(after_help = known_models_help())]
    Modes(ModesArgs),
    /// The built-in models: name, number of coordinates and description, one per line, and
    /// under it the model's supports and outputs
    List(ListArgs),
    /// Frequency response under support motion: transmissibility, apparent mass, impedance
    #[command(after_help = known_models_help())]
    Frf(FrfArgs),
    /// Time response to a sine or a recorded support acceleration (Newmark), with r.m.s.
    /// values and the ISO 2631-1 evaluation
    #[command(after_help = known_models_help())]
    Time(TimeArgs),
    /// Time simulation of the nonlinear equations of motion (large motions): released from
    /// initial values, or driven by a sine, a record or a pulse of support acceleration
    #[command(after_help = known_models_help())]
    Simulate(SimulateArgs),
    /// ISO 2631-1 frequency weighting (Wk, Wd, Wc, We, Wj, Wf) at given frequencies
    Weighting(WeightingArgs),
    /// Export a model's matrices (M, K, C and the support couplings), or its state-space
    /// form A, B, C, D (--state-space), as JSON, CSV, MATLAB or NumPy
    #[command(after_help = known_models_help())]
    Matrices(MatricesArgs),
    /// The thesis's anthropometric chain for one subject: every intermediate table and
    /// the natural frequencies of the seated models and of the standing body
    Anthropometry(AnthropometryArgs),
    /// Natural frequencies of a sampled population of subjects: mean, standard deviation,
    /// 5th and 95th percentiles per mode
    Population(PopulationArgs),
    /// Exact derivatives of the natural frequencies or of a frequency response (modulus and
    /// phase) with respect to the model's parameters
    #[command(after_help = known_models_help())]
    Sensitivity(SensitivityArgs),
    /// Fit chosen parameters of a model to measured frequency responses (CSV), by
    /// Levenberg-Marquardt with exact derivatives
    #[command(after_help = known_models_help())]
    Fit(FitArgs),
    /// A model's equations for a paper: T, V, D and the linearized M, K, C (or the nonlinear
    /// M(q) and generalized forces) as expressions in its parameters, as text or LaTeX
    #[command(after_help = known_models_help())]
    Equations(EquationsArgs),
}

/// What `humanvib sensitivity` differentiates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum OfArg {
    /// The natural frequencies (Hz)
    Frequencies,
    /// An output's acceleration over the support acceleration (1)
    Transmissibility,
    /// The moving supports' total force over their acceleration (kg)
    ApparentMass,
    /// The moving supports' total force over their velocity (N*s/m)
    Impedance,
}

impl OfArg {
    /// The command-line spelling, also the JSON `of`.
    pub fn name(self) -> &'static str {
        match self {
            OfArg::Frequencies => "frequencies",
            OfArg::Transmissibility => "transmissibility",
            OfArg::ApparentMass => "apparent-mass",
            OfArg::Impedance => "impedance",
        }
    }
}

/// Options of `humanvib sensitivity`.
#[derive(Debug, Args)]
pub struct SensitivityArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// What to differentiate
    #[arg(long, value_enum)]
    pub of: OfArg,
    /// The moving supports, for a response (e.g. `seat`)
    #[arg(long, value_name = "SUPPORT[,SUPPORT...]", value_delimiter = ',')]
    pub input: Vec<String>,
    /// The output, for the transmissibility (e.g. `head_z`)
    #[arg(long, value_name = "OUTPUT")]
    pub output: Option<String>,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// The frequencies of a response, Hz (each > 0)
    #[arg(long, value_name = "F1,F2,...", value_delimiter = ',', allow_hyphen_values = true,
          value_parser = parse_positive_frequency)]
    pub at: Vec<f64>,
    /// The parameters to differentiate by, or `all`
    #[arg(
        long,
        value_name = "P1,P2,...|all",
        value_delimiter = ',',
        default_value = "all"
    )]
    pub params: Vec<String>,
    /// Report (p / y) dy/dp instead of dy/dp (for a phase, p dy/dp in degrees)
    #[arg(long)]
    pub normalized: bool,
    /// Print one JSON object (model, of, params, frequency_hz, rows, values, normalized,
    /// units) instead of the table
    #[arg(long)]
    pub json: bool,
}

/// Options of `humanvib fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// A measured-data CSV file (`docs/calibration.md`); repeat for several data sets
    #[arg(long, value_name = "FILE.csv", required = true)]
    pub data: Vec<PathBuf>,
    /// The quantity of each data set, in the order of `--data` (one for all, or one each)
    /// [default: the quantity the unit of the file's modulus column names: kg an apparent
    /// mass, 1 or ratio a transmissibility, N*s/m an impedance]
    #[arg(long, value_enum)]
    pub quantity: Vec<QuantityArg>,
    /// The moving supports (e.g. `seat`)
    #[arg(
        long,
        value_name = "SUPPORT[,SUPPORT...]",
        value_delimiter = ',',
        required = true
    )]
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
    /// Print one JSON object instead of the text report
    #[arg(long)]
    pub json: bool,
    /// Write the model file with the fitted values as its parameters' values
    #[arg(long, value_name = "FITTED.hvm")]
    pub out: Option<PathBuf>,
    /// Write an HTML page of measured against fitted responses into this directory
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Write `--out` and `--report` even when the fit did not converge (it still exits 3)
    #[arg(long)]
    pub keep_unconverged: bool,
}

/// Options of `humanvib report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The models to report on: built-in models (`humanvib list`) or model files
    /// `FILE.hvm` (`FILE.hvm:VARIANT` for one variant of a file that declares several);
    /// without any, every built-in model
    #[arg(value_name = "NAME")]
    pub names: Vec<String>,
    /// Measured data to overlay on the plots of its quantity, told by the unit of its modulus
    /// column: `frequency_hz,modulus_UNIT[,phase_deg][,sd_UNIT|weight][,sd_phase_deg]`, UNIT `kg` (apparent
    /// mass), `1` or `ratio` (transmissibility), `N*s/m` (impedance, drawn on the apparent
    /// mass as Z / (i w)); repeatable. A transmissibility goes on the plot of the model's
    /// vertical output (`head_z`, else the first output ending in `_z`), or on OUTPUT's with
    /// `FILE.csv:OUTPUT`
    #[arg(long, value_name = "FILE.csv[:OUTPUT]", value_parser = parse_measured)]
    pub measured: Vec<MeasuredArg>,
    /// The directory to write the report into (created if missing)
    #[arg(long, value_name = "DIR", default_value = DEFAULT_REPORT_DIR)]
    pub out: PathBuf,
}

/// A `--measured` value of `report`: the file, and the output a transmissibility belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredArg {
    /// The measured-data file.
    pub path: PathBuf,
    /// The output named after the file (`FILE.csv:OUTPUT`), if any.
    pub output: Option<String>,
}

/// Parses `FILE.csv[:OUTPUT]`: a path that is an existing file is the file whole (a name
/// with a colon in it), else the text after the last colon names the output.
fn parse_measured(text: &str) -> Result<MeasuredArg, String> {
    let whole = MeasuredArg {
        path: PathBuf::from(text),
        output: None,
    };
    if std::path::Path::new(text).is_file() {
        return Ok(whole);
    }
    match text.rsplit_once(':') {
        Some((path, output)) if !path.is_empty() && !output.contains(['/', '\\']) => {
            if output.is_empty() {
                return Err(format!("`{text}`: the output after `:` is missing"));
            }
            Ok(MeasuredArg {
                path: PathBuf::from(path),
                output: Some(output.to_string()),
            })
        }
        _ => Ok(whole),
    }
}

/// Options of `humanvib modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// Print one JSON object (model, coordinates, frequencies_hz, mass, stiffness,
    /// mode_shapes as unit-max shapes) instead of the table
    #[arg(long, long_help = MODES_JSON_HELP)]
    pub json: bool,
}

/// Options of `humanvib equations`.
#[derive(Debug, Args)]
pub struct EquationsArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// Print a LaTeX fragment (amsmath's align*) instead of text
    #[arg(long, conflicts_with = "text")]
    pub latex: bool,
    /// Print text: one `NAME = EXPRESSION` line each, under `#` comments (the default)
    #[arg(long)]
    pub text: bool,
    /// Print M, K and C linearized at the operating point (the default)
    #[arg(long, conflicts_with = "nonlinear")]
    pub linear: bool,
    /// Print the nonlinear M(q) and f of M(q) q'' = f(q, q', u, u', u'') instead (models of
    /// at most 12 coordinates)
    #[arg(long)]
    pub nonlinear: bool,
}

/// Options of `humanvib list`.
#[derive(Debug, Args)]
pub struct ListArgs {
    /// Print a JSON array of objects with keys name, dof (number of coordinates),
    /// coordinates (names, in matrix order) and description, instead of lines
    #[arg(long)]
    pub json: bool,
}

/// The quantity of `humanvib frf`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// The output's acceleration over the support acceleration (1)
    Transmissibility,
    /// The moving supports' total force over their acceleration (kg)
    ApparentMass,
    /// The moving supports' total force over their velocity (N*s/m)
    Impedance,
}

impl QuantityArg {
    /// The quantity a measured file holds, told by the unit of its modulus column.
    pub fn of_measured(q: humanvib::measured::Quantity) -> QuantityArg {
        match q {
            humanvib::measured::Quantity::ApparentMass => QuantityArg::ApparentMass,
            humanvib::measured::Quantity::Transmissibility => QuantityArg::Transmissibility,
            humanvib::measured::Quantity::Impedance => QuantityArg::Impedance,
        }
    }

    /// The command-line spelling, also the JSON `quantity`.
    pub fn name(self) -> &'static str {
        match self {
            QuantityArg::Transmissibility => "transmissibility",
            QuantityArg::ApparentMass => "apparent-mass",
            QuantityArg::Impedance => "impedance",
        }
    }

    /// The runtime's quantity of `model`, with `output` for a transmissibility (required
    /// there: refused naming the model's outputs).
    pub fn quantity(
        self,
        model: &dyn humanvib::Model,
        output: Option<&str>,
    ) -> Result<Quantity, crate::error::CliError> {
        Ok(match self {
            QuantityArg::Transmissibility => {
                let output = output.ok_or_else(|| {
                    crate::error::CliError::Usage(format!(
                        "--output is required for the transmissibility; the outputs of `{}` \
                         are: {}",
                        model.info().name,
                        model.info().outputs.join(", ")
                    ))
                })?;
                Quantity::Transmissibility {
                    output: output.into(),
                }
            }
            QuantityArg::ApparentMass => Quantity::ApparentMass,
            QuantityArg::Impedance => Quantity::Impedance,
        })
    }
}

/// The frequency spacing of `humanvib frf`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum GridArg {
    /// Logarithmically spaced
    Log,
    /// Equally spaced
    Linear,
}

/// A direction of support motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AxisArg {
    /// Horizontal, fore-and-aft
    X,
    /// Vertical
    Z,
}

impl From<AxisArg> for Axis {
    fn from(a: AxisArg) -> Axis {
        match a {
            AxisArg::X => Axis::X,
            AxisArg::Z => Axis::Z,
        }
    }
}

/// A `--damping` value: the text as given and the runtime's choice it means.
#[derive(Clone, Debug, PartialEq)]
pub struct DampingArg {
    /// The text given, e.g. `modal:0.2`.
    pub text: String,
    /// What it means.
    pub damping: Damping,
}

impl DampingArg {
    /// What the damping is for `model`, in words: the model's own dampers by name (or that
    /// it has none) for `none`, else the value as given.
    pub fn label(&self, model: &dyn humanvib::Model) -> String {
        if self.damping != Damping::Model {
            return self.text.clone();
        }
        let dampers = crate::model_text::damper_names(model);
        if dampers.is_empty() {
            "none: the model has no dampers".into()
        } else {
            format!("the model's own dampers: {}", dampers.join(", "))
        }
    }
}

/// Parses `--damping`: `none` is the model's own dampers (none in the thesis's models),
/// `rayleigh:ALPHA,BETA` and `modal:ZETA` (or one ratio per mode, `modal:Z1,Z2,...`)
/// replace them.
pub fn parse_damping(text: &str) -> Result<DampingArg, String> {
    let trimmed = text.trim();
    let damping = if trimmed.eq_ignore_ascii_case("none") || trimmed.eq_ignore_ascii_case("model") {
        // The runtime's `Damping::None` zeroes the model's own dampers too; `none` here
        // means "nothing added to the model".
        Damping::Model
    } else {
        match trimmed.parse::<Damping>() {
            Ok(Damping::None) | Err(_) => {
                return Err(
                    "expected `none` (the model's own dampers), `rayleigh:ALPHA,BETA` or \
                     `modal:ZETA`"
                        .to_string(),
                );
            }
            Ok(d) => d,
        }
    };
    Ok(DampingArg {
        text: trimmed.to_string(),
        damping,
    })
}

/// Parses a weighting symbol (`Wk`, `wk` or `k`).
fn parse_weighting(text: &str) -> Result<Weighting, String> {
    text.parse::<Weighting>()
        .map_err(|_| "expected one of Wk, Wd, Wc, We, Wj, Wf".to_string())
}

/// Parses a seated variant's name.
fn parse_variant(text: &str) -> Result<ChainModel, String> {
    text.parse::<ChainModel>().map_err(|e| e.to_string())
}

/// Parses a girth-radius choice.
fn parse_girth_radii(text: &str) -> Result<GirthRadii, String> {
    match text {
        "printed" => Ok(GirthRadii::Printed),
        "exact" => Ok(GirthRadii::Exact),
        other => Err(format!(
            "`{other}` is not a choice; expected printed or exact"
        )),
    }
}

/// Parses a truncation choice.
fn parse_truncation(text: &str) -> Result<Truncation, String> {
    match text.trim().to_ascii_lowercase().as_str() {
        "printed" => Ok(Truncation::Printed),
        "exact" => Ok(Truncation::Exact),
        _ => Err("expected `printed` (I = 3.66) or `exact` (I = ln 39)".into()),
    }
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

/// The model and its moving supports: the first arguments of `frf` and `time`.
#[derive(Debug, Args)]
pub struct DrivenArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// The moving supports, moving together (e.g. `seat` or `seat,floor`)
    #[arg(
        long,
        value_name = "SUPPORT[,SUPPORT...]",
        value_delimiter = ',',
        required = true
    )]
    pub input: Vec<String>,
}

/// Options of `humanvib frf`.
#[derive(Debug, Args)]
pub struct FrfArgs {
    /// The model and the supports that move it
    #[command(flatten)]
    pub driven: DrivenArgs,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// The output (e.g. `head_z`); required for transmissibility, ignored otherwise
    #[arg(long, value_name = "OUTPUT")]
    pub output: Option<String>,
    /// Lowest frequency, Hz
    #[arg(long, value_name = "F0", default_value = "0.5", allow_negative_numbers = true,
          value_parser = parse_frequency_bound)]
    pub from: f64,
    /// Highest frequency, Hz
    #[arg(long, value_name = "F1", default_value = "80", allow_negative_numbers = true,
          value_parser = parse_frequency_bound)]
    pub to: f64,
    /// Number of frequencies (2 or more)
    #[arg(long, value_name = "N", default_value = "200", allow_negative_numbers = true,
          value_parser = RangedU64ValueParser::<usize>::new().range(2..=10_000_000))]
    pub points: usize,
    /// Evaluate at exactly these frequencies, Hz (each > 0, ascending), instead of a grid
    /// from --from to --to
    #[arg(long, value_name = "F1,F2,...", value_delimiter = ',', allow_hyphen_values = true,
          value_parser = parse_positive_frequency,
          conflicts_with_all = ["from", "to", "points", "grid"])]
    pub at: Vec<f64>,
    /// Damping: `none` (the model's own dampers only; the thesis's models have none),
    /// `rayleigh:ALPHA,BETA` (C = ALPHA M + BETA K) or `modal:ZETA` (every mode)
    #[arg(long, value_name = "DAMPING", default_value = "none", value_parser = parse_damping,
          long_help = FRF_DAMPING_HELP)]
    pub damping: DampingArg,
    /// The quantity
    #[arg(long, value_enum, default_value = "transmissibility")]
    pub quantity: QuantityArg,
    /// The frequency spacing
    #[arg(long, value_enum, default_value = "log")]
    pub grid: GridArg,
    /// Print one JSON object (model, input, output, quantity, frequency_hz, magnitude,
    /// phase_deg, axis, damping, unit) instead of the table
    #[arg(long, long_help = FRF_JSON_HELP, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV with the header `frequency_hz,magnitude_UNIT,phase_deg` (UNIT: ratio, kg or
    /// N_s_per_m) instead of the table
    #[arg(long)]
    pub csv: bool,
}

/// Options of `humanvib time`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("signal").required(true).args(["sine", "record"])))]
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
    #[arg(long, value_name = "F,A", allow_hyphen_values = true, value_parser = parse_time_sine)]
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
    /// Print one JSON object instead of the summary and table
    #[arg(long, long_help = TIME_JSON_HELP, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV with the header
    /// `time_s,input_m_s2,displacement_m,acceleration_m_s2`
    #[arg(long)]
    pub csv: bool,
}

/// Parses `--sine` of `time`: plain numbers frequency first (`F,A[,PHASE]`).
fn parse_time_sine(text: &str) -> Result<Sine, String> {
    parse_sine(text, SineOrder::FrequencyFirst)
}

/// Parses `--sine` of `simulate`: plain numbers amplitude first (`AMP,FREQ[,PHASE]`).
fn parse_simulate_sine(text: &str) -> Result<Sine, String> {
    parse_sine(text, SineOrder::AmplitudeFirst)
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

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Method {
        match m {
            MethodArg::DormandPrince => Method::DormandPrince,
            MethodArg::Trapezoid => Method::Trapezoid,
        }
    }
}

/// Options of `humanvib simulate`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("signal").args(["sine", "record", "pulse"]).requires("input")))]
pub struct SimulateArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// The moving supports, moving together (e.g. `seat`); required with a signal
    #[arg(
        long,
        value_name = "SUPPORT[,SUPPORT...]",
        value_delimiter = ',',
        requires = "signal"
    )]
    pub input: Vec<String>,
    /// The direction of the support motion
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// A sine support acceleration: amplitude in m/s^2 and frequency in Hz, optionally a
    /// phase in degrees (AMP,FREQ,PHASE); with units in either order (`1m/s^2,5Hz`,
    /// `5Hz,1m/s^2`, a phase `30deg` or `0.5rad`); the support moves as in `time`
    #[arg(long, value_name = "AMP,FREQ", allow_hyphen_values = true,
          value_parser = parse_simulate_sine)]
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
    /// Print one JSON object instead of the summary and table
    #[arg(long, long_help = SIMULATE_JSON_HELP, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV with the header `time_s`, then `coordinate.NAME` and `rate.NAME` for each
    /// coordinate, `output.NAME` for each output, and `energy_j`, `work_in_j`,
    /// `dissipated_j`
    #[arg(long)]
    pub csv: bool,
}

/// Options of `humanvib weighting`.
#[derive(Debug, Args)]
pub struct WeightingArgs {
    /// The weighting: Wk, Wd, Wc, We, Wj or Wf
    #[arg(value_name = "NAME", value_parser = parse_weighting)]
    pub name: Weighting,
    /// The frequencies, Hz (comma-separated, each >= 0)
    #[arg(long, value_name = "F1,F2,...", value_delimiter = ',', required = true,
          allow_hyphen_values = true, value_parser = parse_weighting_frequency)]
    pub at: Vec<f64>,
    /// Print one JSON object (weighting, frequency_hz, magnitude, phase_deg) instead of
    /// the table
    #[arg(long)]
    pub json: bool,
}

/// The export format of `humanvib matrices`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MatrixFormat {
    /// One JSON object
    Json,
    /// One tidy CSV table: matrix,row,column,value,unit
    Csv,
    /// A runnable MATLAB/Octave script
    Matlab,
    /// A directory of NumPy .npy files (needs --out DIR)
    Npy,
}

/// Options of `humanvib matrices`.
#[derive(Debug, Args)]
pub struct MatricesArgs {
    /// A built-in model (`humanvib list`), or a model file `FILE.hvm` (`FILE.hvm:VARIANT` for
    /// one variant of a file that declares several)
    #[arg(value_name = "NAME")]
    pub name: String,
    /// The export format
    #[arg(long, value_enum, default_value = "json", long_help = MATRICES_FORMAT_HELP)]
    pub format: MatrixFormat,
    /// Write to this file (a directory for npy) instead of standard output
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Export the state-space form x' = A x + B w, y = C x + D w instead (A, B, C, D and
    /// the names of states, inputs and outputs, in the same format); needs --input
    #[arg(long, requires = "input", long_help = STATE_SPACE_HELP)]
    pub state_space: bool,
    /// The inputs of --state-space: each SUPPORT is one input, its acceleration along
    /// --axis (m/s^2); `seat+floor` is one input of supports moving together
    #[arg(long, value_name = "SUPPORT[,SUPPORT...]", value_delimiter = ',')]
    pub input: Vec<String>,
    /// The outputs of --state-space: each model OUTPUT's acceleration [default: every
    /// output of the model]
    #[arg(long, value_name = "OUTPUT[,OUTPUT...]", value_delimiter = ',')]
    pub output: Vec<String>,
    /// The direction of the inputs' support motion (--state-space)
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// Damping of --state-space: `none` (the model's own dampers), `rayleigh:ALPHA,BETA`
    /// or `modal:ZETA`
    #[arg(long, value_name = "DAMPING", default_value = "none", value_parser = parse_damping)]
    pub damping: DampingArg,
}

/// Which subject: a preset or a dimension file.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("subject").args(["preset", "file"])))]
pub struct SubjectArgs {
    /// A preset subject
    #[arg(long, value_name = "NAME", default_value = "indian-male-50")]
    pub preset: String,
    /// A dimension file (TOML, dimensions L1 ... L33 in cm; see docs/anthropometry.md)
    #[arg(long, value_name = "DIMS.toml")]
    pub file: Option<PathBuf>,
    /// The truncation integral I: `printed` (3.66, as the thesis) or `exact` (ln 39)
    #[arg(long, value_name = "I", default_value = "printed", value_parser = parse_truncation)]
    pub truncation: Truncation,
    /// The girth radii L/2pi of neck, arms and legs: `printed` (rounded to 0.01 cm, as
    /// Table 3.2) or `exact`
    #[arg(long, value_name = "R", default_value = "printed", value_parser = parse_girth_radii)]
    pub girth_radii: GirthRadii,
}

/// Options of `humanvib anthropometry`.
#[derive(Debug, Args)]
pub struct AnthropometryArgs {
    /// The subject.
    #[command(flatten)]
    pub subject: SubjectArgs,
    /// Print one JSON object (subject, constants, segments, joint_springs, model_springs,
    /// model_masses, arm_lengths_m, models) instead of the tables
    #[arg(long)]
    pub json: bool,
}

/// Options of `humanvib population`.
#[derive(Debug, Args)]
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
    /// Print one JSON object (model, base, subjects, seed, spread_cv, truncation,
    /// truncation_log, girth_radii, succeeded, failed, failures, modes with mode, count,
    /// mean_hz, std_dev_hz, p5_hz, p95_hz, min_hz, max_hz) instead of the table
    #[arg(long)]
    pub json: bool,
}

/// The help line naming the built-in models.
fn known_models_help() -> String {
    format!("Built-in models: {}", humanvib_models::names().join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn no_subcommand_means_report() {
        let cli = Cli::try_parse_from(["humanvib"]).expect("no arguments parse");
        match cli.command_or_default() {
            Command::Report(args) => assert_eq!(args.out, PathBuf::from(DEFAULT_REPORT_DIR)),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn none_damping_keeps_the_model_dampers() {
        assert_eq!(parse_damping("none").unwrap().damping, Damping::Model);
        assert_eq!(
            parse_damping("modal:0.2").unwrap().damping,
            Damping::Modal(0.2)
        );
        assert!(parse_damping("foo").is_err());
    }

    #[test]
    fn points_need_two() {
        let frf = |points: &str| {
            let argv = [
                "humanvib", "frf", "m", "--input", "seat", "--points", points,
            ];
            Cli::try_parse_from(argv).map(|cli| match cli.command_or_default() {
                Command::Frf(args) => args.points,
                other => panic!("{other:?}"),
            })
        };
        assert!(frf("1").is_err());
        assert_eq!(frf("2").ok(), Some(2));
        assert_eq!(frf("10000000").ok(), Some(10_000_000));
        assert!(frf("10000001").is_err());
    }

    #[test]
    fn subjects_need_one() {
        let population = |subjects: &str| {
            Cli::try_parse_from(["humanvib", "population", "--subjects", subjects]).map(|cli| {
                match cli.command_or_default() {
                    Command::Population(args) => args.subjects,
                    other => panic!("{other:?}"),
                }
            })
        };
        assert!(population("0").is_err());
        assert_eq!(population("1").ok(), Some(1));
        assert!(population("10000001").is_err());
    }
}
