//! `--quantity`: the frequency response of `frf` and `fit`, and the runtime's quantity it
//! means for a model.

use clap::ValueEnum;
use humanvib::response::Quantity;

use crate::error::CliError;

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
    pub fn of_measured(q: humanvib::measured::MeasuredQuantity) -> QuantityArg {
        match q {
            humanvib::measured::MeasuredQuantity::ApparentMass => QuantityArg::ApparentMass,
            humanvib::measured::MeasuredQuantity::Transmissibility => QuantityArg::Transmissibility,
            humanvib::measured::MeasuredQuantity::Impedance => QuantityArg::Impedance,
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
    ) -> Result<Quantity, CliError> {
        Ok(match self {
            QuantityArg::Transmissibility => {
                let output = output.ok_or_else(|| {
                    CliError::Usage(format!(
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
