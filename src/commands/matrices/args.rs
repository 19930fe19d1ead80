//! The options of `humanvib matrices`: the format, the file, and the inputs, outputs, axis
//! and damping of `--state-space`.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::cli::axis::AxisArg;
use crate::cli::damping::{DampingArg, parse_damping};
use crate::cli::model::{ModelArg, SUPPORTS, known_models_help};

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
#[command(after_help = known_models_help())]
pub struct MatricesArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArg,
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
    #[arg(long, value_name = SUPPORTS, value_delimiter = ',')]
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
