//! The plot options of `report` and `fit --report`: the frequency axis (`--from`, `--to`),
//! the modulus axis's scale (`--modulus-axis`) and `--normalize`.

use clap::{Args, ValueEnum};

use crate::cli::values::parse_positive_frequency;
use crate::html_report::ModulusAxis;

/// How a response plot's modulus axis is scaled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum ModulusAxisArg {
    /// Logarithmic
    #[default]
    Log,
    /// Linear, from 0
    Linear,
}

impl From<ModulusAxisArg> for ModulusAxis {
    fn from(a: ModulusAxisArg) -> Self {
        match a {
            ModulusAxisArg::Log => Self::Log,
            ModulusAxisArg::Linear => Self::Linear,
        }
    }
}

/// The plot options of `report` and `fit --report`.
#[derive(Clone, Copy, Debug, Default, Args)]
pub struct PlotArgs {
    /// The plots' lowest frequency, Hz (> 0) [default: 0.5 for `report`, each data set's
    /// lowest for `fit --report`]
    #[arg(long, value_name = "F", allow_negative_numbers = true,
          value_parser = parse_positive_frequency)]
    pub from: Option<f64>,
    /// The plots' highest frequency, Hz (above --from) [default: 80 for `report`, each data
    /// set's highest for `fit --report`]
    #[arg(long, value_name = "F", allow_negative_numbers = true,
          value_parser = parse_positive_frequency)]
    pub to: Option<f64>,
    /// The scale of the plots' modulus axis
    #[arg(long, value_enum, value_name = "SCALE", default_value = "log")]
    pub modulus_axis: ModulusAxisArg,
    /// Draw an apparent mass over its value at the lowest frequency plotted (each curve,
    /// and each measured set over its own lowest-frequency point on the plot), as the
    /// literature plots it
    #[arg(long)]
    pub normalize: bool,
}

impl PlotArgs {
    /// Whether any plot option was given.
    pub fn given(&self) -> bool {
        self.from.is_some()
            || self.to.is_some()
            || self.modulus_axis != ModulusAxisArg::Log
            || self.normalize
    }
}
