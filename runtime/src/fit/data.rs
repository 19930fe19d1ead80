//! One measured data set of a fit and what it measures, and the check that the two agree.

use super::FitError;
use crate::measured::{MeasuredQuantity, MeasuredSet};
use crate::response::{Excitation, Quantity, Selector};

/// One measured data set and what it measures.
///
/// [`DataSet::new`] fits a set as the quantity its unit names (an apparent mass, an
/// impedance), [`DataSet::transmissibility`] a transmissibility with its output; the
/// fields may also be written out, and a fit refuses a [`DataSet::quantity`] that is not
/// the one [`MeasuredSet::quantity`] holds ([`FitError::QuantityMismatch`]).
#[derive(Clone, Debug)]
pub struct DataSet {
    /// The measurements.
    pub measured: MeasuredSet,
    /// The support motion they were made under.
    pub input: Excitation,
    /// The quantity (its output, for a transmissibility).
    pub quantity: Quantity,
}

impl DataSet {
    /// `measured`, made under `input`, fitted as the quantity its unit names: an apparent
    /// mass or a mechanical impedance. A transmissibility has an output, so it is refused
    /// here ([`FitError::NoOutput`]): [`DataSet::transmissibility`] names it.
    pub fn new(measured: MeasuredSet, input: Excitation) -> Result<DataSet, FitError> {
        let quantity = match measured.quantity {
            MeasuredQuantity::ApparentMass => Quantity::ApparentMass,
            MeasuredQuantity::Impedance => Quantity::Impedance,
            MeasuredQuantity::Transmissibility => {
                return Err(FitError::NoOutput {
                    path: measured.path.display().to_string(),
                });
            }
        };
        Ok(DataSet {
            measured,
            input,
            quantity,
        })
    }

    /// `measured`, a transmissibility made under `input`, fitted as the transmissibility to
    /// `output`; a set of another quantity is refused ([`FitError::QuantityMismatch`]).
    pub fn transmissibility(
        measured: MeasuredSet,
        input: Excitation,
        output: impl Into<Selector>,
    ) -> Result<DataSet, FitError> {
        let set = DataSet {
            measured,
            input,
            quantity: Quantity::Transmissibility {
                output: output.into(),
            },
        };
        set.check_quantity()?;
        Ok(set)
    }

    /// Refuses a set whose unit says another quantity than it is fitted as.
    pub(super) fn check_quantity(&self) -> Result<(), FitError> {
        let expected = match self.quantity {
            Quantity::ApparentMass => MeasuredQuantity::ApparentMass,
            Quantity::Impedance => MeasuredQuantity::Impedance,
            _ => MeasuredQuantity::Transmissibility,
        };
        if self.measured.quantity == expected {
            return Ok(());
        }
        Err(FitError::QuantityMismatch {
            path: self.measured.path.display().to_string(),
            found: self.measured.quantity,
            expected: self.quantity.name(),
        })
    }
}
